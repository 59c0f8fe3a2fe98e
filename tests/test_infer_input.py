"""``python -m model infer``'s lengths: a number with an exponent (1e-9, 2.5e-3m), a negative
curvature written either way (``--curvature -2mm``, ``--curvature=-2mm``), and a refused
answer naming the unit a length given without one was read in."""

import json

import pytest

from model import __main__ as cli
from model.core.errors import ParameterError
from model.experiment import rig

RIG = ["infer", "--mass-g", "10", "--tmax-g", "16", "15", "15", "15", "16", "--arc-deg", "63.5",
       "--width", "30mm", "--density-gsm", "50"]  # fmt: skip


@pytest.mark.parametrize(("text", "metres"), [
    ("1e-9", 1e-9), ("2.5e-3m", 2.5e-3), ("2.5E-3 mm", 2.5e-6), ("-20cm", -0.2), (".5", 0.5),
    ("3", 3.0), ("30mm", 0.03),
])  # fmt: skip
def test_a_length_reads_exponents_and_signs(text, metres):
    assert rig.length("--radius", text) == pytest.approx(metres, rel=1e-15)


@pytest.mark.parametrize("text", ["1e", "5 km", "nan", "inf", "1,5", "", "--5"])
def test_a_length_that_is_not_one_is_refused(text):
    with pytest.raises(ParameterError, match="a length is a number"):
        rig.length("--radius", text)


def result(argv, tmp_path) -> dict:
    out = tmp_path / "o.json"
    assert cli.main([*argv, "--json", str(out)]) == 0
    return json.loads(out.read_text())


def test_small_lengths_with_exponents_are_answered(tmp_path):
    """--radius 1e-9 was refused by the length pattern (no exponents)."""
    got = result([*RIG, "--radius", "1e-9"], tmp_path)
    assert got["inputs"]["r0_m"] == 1e-9 and got["methods"]["belt"]["nu_F"] > 0


def test_a_negative_curvature_reads_the_same_either_way(capsys):
    """``--curvature -2mm`` (argparse took it for an option: "expected one argument") as
    ``--curvature=-2mm``: both reach the check of --level, after the lengths are read."""
    messages = []
    for curvature in (["--curvature", "-2mm"], ["--curvature=-2mm"], ["--curvature", "-2e-3"]):
        assert cli.main([*RIG, "--radius", "5cm", *curvature, "--level", "2"]) == 2
        messages.append(capsys.readouterr().err)
    assert messages[0] == messages[1] == messages[2] and "--level = 2" in messages[0], messages


def test_a_refused_answer_names_the_unit_assumed(capsys):
    """A length without a unit is metres: a refusal it leads to says so."""
    assert cli.main([*RIG, "--radius", "5", "--curvature", "6"]) == 2
    err = capsys.readouterr().err
    assert "curvature c = 6.0 m must be below r0 = 5.0 m" in err
    assert "(--radius 5 read as 5 m; --curvature 6 read as 6 m)" in err
    assert cli.main([*RIG, "--radius", "5cm", "--resamples", "0"]) == 2  # not a length's fault
    assert "read as" not in capsys.readouterr().err
