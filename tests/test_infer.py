"""`python -m model infer` and `model.experiment.inference`: ν_F of a rig measurement by the capstan
equation (1), the belt equation with the fabric's weight and the membrane model; its
invariances (forces and density scaled together, units), the capstan limit, bad input, the
JSON output and the seeded bootstrap."""

import json
import math

import pytest
from small_config import small_config

from model import __main__ as cli
from model.core.errors import ParameterError
from model.experiment.inference import infer
from model.experiment.rig import G_N, Measurement, gram_force
from model.experiment.table1 import load_raw_table, repeat_columns
from model.membrane.belt import belt_nu_F, capstan_nu_F
from model.membrane.grid_sequence import plan_from

TABLE1_ARC = 127 * math.pi / 360
ARCS = (math.pi / 4, TABLE1_ARC, math.pi / 2, 3 * math.pi / 4, math.pi)
MADE_UP = Measurement(t0=2.0, tmax=(3.1, 3.3, 3.2, 3.4), arc=math.radians(120), width=0.05,
                      density=0.08, r0=0.04, V=0.02)  # fmt: skip
SMALL = small_config()


def scaled(m: Measurement, k: float) -> Measurement:
    return Measurement(m.t0 * k, tuple(t * k for t in m.tmax), m.arc, m.width, m.density * k,
                       m.r0, m.c, m.V)  # fmt: skip


def cli_json(argv, tmp_path, capsys):
    """(status, the JSON written, the error lines) of one ``infer`` run."""
    out = tmp_path / "infer.json"
    status = cli.main(["infer", *argv, "--json", str(out)])
    errors = [line for line in capsys.readouterr().err.splitlines() if "error" in line]
    return status, json.loads(out.read_text()) if status == 0 else None, errors


TABLE1_10G = ["--mass-g", "10", "--tmax-g", "16", "15", "15", "15", "16", "--arc-deg", "63.5",
              "--width", "30mm", "--density-gsm", "50", "--radius", "5cm"]  # fmt: skip


@pytest.mark.parametrize("k", [1e-3, 7.0, 250.0])
def test_forces_and_density_scaled_together_leave_nu_F_unchanged(k):
    base = infer(MADE_UP)
    other = infer(scaled(MADE_UP, k))
    for method in ("capstan", "belt"):
        assert other[method].mean == pytest.approx(base[method].mean, rel=1e-12), method
        assert other[method].se == pytest.approx(base[method].se, rel=1e-9), method
    assert base["belt"].mean < base["capstan"].mean  # the weight is felt at all


def test_membrane_model_is_scale_invariant_too():
    curved = Measurement(**{**MADE_UP.__dict__, "c": 0.002})
    material, plan = SMALL["membrane"]["scene"], plan_from(SMALL)
    base = infer(curved, ("membrane",), material, plan)["membrane"]
    other = infer(scaled(curved, 3.0), ("membrane",), material, plan)["membrane"]
    assert other.mean == pytest.approx(base.mean, rel=1e-9)


def test_units_do_not_change_the_answer(tmp_path, capsys):
    _, grams, _ = cli_json(TABLE1_10G, tmp_path, capsys)
    newtons = ["--t0", repr(gram_force(10)), "--tmax", *(repr(gram_force(t)) for t in
               (16, 15, 15, 15, 16)), "--arc-deg", "63.5", "--width", "0.03",
               "--density-gsm", "50", "--radius", "0.05"]  # fmt: skip
    _, si, _ = cli_json(newtons, tmp_path, capsys)
    _, cm, _ = cli_json([*TABLE1_10G[:-4], "--width", "3cm", "--density-gsm", "50",
                         "--radius", "50mm"], tmp_path, capsys)  # fmt: skip
    for other in (si, cm):
        for method in ("capstan", "belt"):
            assert other["methods"][method]["nu_F"] == pytest.approx(
                grams["methods"][method]["nu_F"], rel=1e-12)
    assert grams["nondimensional"]["beta"] == pytest.approx(0.05 * 0.05 * 0.03 / 0.010,
                                                            rel=1e-12)


@pytest.mark.parametrize("arc", ARCS)
def test_zero_density_belt_is_the_capstan_equation(arc):
    """At ϱ_A = 0 the belt equation is dT/dθ = ν_F T: method (b) is eq. (1) exactly, and the
    belt root-find meets it to its tolerance."""
    m = Measurement(t0=1.0, tmax=(1.3, 1.7, 2.6), arc=arc, width=0.03, density=0.0, r0=0.05,
                    V=0.05)  # fmt: skip
    out = infer(m)
    assert out["belt"].values == out["capstan"].values
    for t in m.ratio:
        assert belt_nu_F(t, 1.0, 1.0, 0.0, 1.0, 0.3, arc=arc) == pytest.approx(
            capstan_nu_F(t, 1.0, arc), abs=1e-12)


def test_the_paper_scene_in_si_units_gives_the_belt_baseline():
    """τ_max = 3/2, ϱ g r0 = 0.01 × 9.81, ϱ V² = 0.01 × 0.01² at θ = π/2 (Section 2.3) as an SI
    measurement: the non-dimensional form keeps the belt equation's ν_F."""
    m = Measurement(t0=1.0, tmax=(1.5,), arc=math.pi / 2, width=1.0, density=0.01 * 9.81 / G_N,
                    r0=1.0, V=0.01 * math.sqrt(G_N / 9.81))  # fmt: skip
    assert infer(m)["belt"].mean == pytest.approx(belt_nu_F(1.5, 1.0, 1.0, 0.01, 9.81, 0.01),
                                                  abs=1e-13)  # fmt: skip


def test_two_d_model_at_c0_meets_the_belt_equation(tmp_path, capsys):
    config = tmp_path / "small.json"
    config.write_text(json.dumps(SMALL))
    status, out, _ = cli_json([*TABLE1_10G, "--2d", "--config", str(config)], tmp_path, capsys)
    assert status == 0
    two_d, belt = out["methods"]["membrane"], out["methods"]["belt"]
    for v, e, b in zip(two_d["values"], two_d["errors"], belt["values"], strict=True):
        assert abs(v - b) <= 2 * e
    assert any("E = 1000" in a for a in out["assumptions"])


BAD = {  # id: (the arguments changed, the words the one error line must hold)
    "negative mass": (["--mass-g", "-10"], "--mass-g"),
    "text mass": (["--mass-g", "ten"], "--mass-g"),
    "T_max below T0": (["--tmax-g", "16", "9.5"], "T_max reading 2"),
    "arc 0": (["--arc-deg", "0"], "arc"),
    "arc above 180": (["--arc-deg", "190"], "arc"),
    "negative density": (["--density-gsm", "-1"], "density"),
    "zero radius": (["--radius", "0"], "radius r0"),
    "negative width": (["--width", "-0.03"], "width w"),
    "unknown unit": (["--width", "3in"], "--width"),
    "degenerate surface": (["--curvature", "5cm"], "curvature c"),
    "NaN speed": (["--speed", "nan"], "--speed"),
    "negative speed": (["--speed", "-0.02"], "speed V"),
    "empty chart path": (["--chart", ""], "--chart = ''"),
}


def with_option(argv: list[str], flag: str, values: list[str]) -> list[str]:
    """``argv`` with ``flag``'s values replaced (or the option added)."""
    if flag not in argv:
        return [*argv, flag, *values]
    at = end = argv.index(flag)
    while end + 1 < len(argv) and not argv[end + 1].startswith("--"):
        end += 1
    return [*argv[:at], flag, *values, *argv[end + 1:]]


def test_an_empty_json_path_exits_2(capsys):
    assert cli.main(["infer", *TABLE1_10G, "--json", ""]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--json = '': an empty path" in err, err


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_exits_2_with_one_line_naming_it(case, tmp_path, capsys):
    (flag, *values), words = BAD[case]
    status, _, errors = cli_json(with_option(TABLE1_10G, flag, values), tmp_path, capsys)
    assert status == 2 and len(errors) == 1 and words in errors[0], errors


def test_weight_alone_carrying_the_strip_exits_3(tmp_path, capsys):
    status, _, errors = cli_json(["--mass-g", "10", "--tmax-g", "10.1", "--width", "3cm",
                                  "--density-gsm", "500", "--radius", "5cm"], tmp_path,
                                 capsys)  # fmt: skip
    assert status == 3 and len(errors) == 1 and "weight alone" in errors[0]


def test_json_output(tmp_path, capsys):
    status, out, _ = cli_json(TABLE1_10G, tmp_path, capsys)
    assert status == 0
    assert set(out) == {"inputs", "nondimensional", "assumptions", "bootstrap", "methods"}
    assert set(out["methods"]) == {"capstan", "belt"}
    for e in out["methods"].values():
        assert set(e) == {"nu_F", "se", "ci_low", "ci_high", "n", "values", "errors", "seconds"}
        assert e["n"] == 5 and e["ci_low"] < e["nu_F"] < e["ci_high"]
    assert out["bootstrap"] == {"level": 0.95, "resamples": 2000, "seed": 0}
    assert cli.main(["infer", *TABLE1_10G, "--json", "-"]) == 0  # stdout: the JSON alone
    printed = json.loads(capsys.readouterr().out)
    assert printed["methods"]["belt"]["nu_F"] == out["methods"]["belt"]["nu_F"]


def test_table1_data():
    """Every applied mass of Table 1: the capstan mean is the mean of the repeats' ln δτ / θ,
    the fabric's weight lowers ν_F, by less at a heavier mass (β ∝ 1/m)."""
    raw = load_raw_table("data/table1_raw.csv")
    drops = []
    for _, row in raw.iterrows():
        m = Measurement(t0=gram_force(row["applied_mass_g"]),
                        tmax=tuple(gram_force(row[c]) for c in repeat_columns(raw)),
                        arc=TABLE1_ARC, width=0.03, density=0.05, r0=0.05).check()
        out = infer(m)
        mu = [math.log(row[c] / row["applied_mass_g"]) / TABLE1_ARC for c in repeat_columns(raw)]
        assert out["capstan"].mean == pytest.approx(sum(mu) / len(mu), rel=1e-13)
        drops.append(out["capstan"].mean - out["belt"].mean)
    assert all(d > 0 for d in drops) and drops == sorted(drops, reverse=True)


def test_made_up_measurement_with_curvature(tmp_path, capsys):
    config = tmp_path / "small.json"
    config.write_text(json.dumps(SMALL))
    status, out, _ = cli_json(["--t0", "2", "--tmax", "3.1", "3.3", "--arc-deg", "120",
                               "--width", "5cm", "--density-gsm", "80", "--radius", "4cm",
                               "--curvature", "2mm", "--speed", "0.02", "--config",
                               str(config)], tmp_path, capsys)  # fmt: skip
    assert status == 0 and set(out["methods"]) == {"capstan", "belt", "membrane"}
    membrane = out["methods"]["membrane"]
    assert all(0 < e < 0.01 for e in membrane["errors"])
    assert membrane["nu_F"] != out["methods"]["belt"]["nu_F"]


def test_bootstrap_is_seeded():
    """The same seed, the same interval; another seed, another (twelve distinct readings: with
    four, the percentiles of the few distinct resample means can coincide)."""
    many = Measurement(**{**MADE_UP.__dict__, "tmax": tuple(3.0 + 0.037 * k for k in range(12))})
    a, b = infer(many, seed=3), infer(many, seed=3)
    c = infer(many, seed=4)
    assert a["belt"].interval == b["belt"].interval
    assert a["belt"].interval != c["belt"].interval
    assert a["belt"].interval[0] < a["belt"].mean < a["belt"].interval[1]


def test_one_reading_has_no_standard_error():
    one = infer(Measurement(**{**MADE_UP.__dict__, "tmax": (3.2,)}))["capstan"]
    assert one.se is None and one.interval is None


def test_measurement_checks_its_own_parameters():
    with pytest.raises(ParameterError, match="T0"):
        Measurement(**{**MADE_UP.__dict__, "t0": 0.0}).check()


@pytest.mark.parametrize("flag, text", [("--seed", "-1"), ("--seed", "1.5"),
                                        ("--resamples", "0")])
def test_bootstrap_options_are_counts(flag, text, tmp_path, capsys):
    status, _, errors = cli_json([*TABLE1_10G, flag, text], tmp_path, capsys)
    assert status == 2 and len(errors) == 1 and flag in errors[0], errors


def test_an_unknown_method_is_refused():
    with pytest.raises(ParameterError, match="not among"):
        infer(MADE_UP, ("capstan", "chart"))
