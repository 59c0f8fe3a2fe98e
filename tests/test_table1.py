"""Section 2.1: Table 1 recomputed from its raw repeats, and the checks on bad input."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from model.core.errors import ParameterError
from model.experiment.capstan import capstan_mu, capstan_ratio
from model.experiment.extended import table1_extended
from model.experiment.table1 import agrees_at_printed_precision, figure3_data, table1

RAW = "data/table1_raw.csv"
HEADER = "applied_mass_g,repeat_1,repeat_2,repeat_3,repeat_4,repeat_5,printed_mean_g\n"


def config(raw=RAW, angle=63.5):
    return {"experiment": {"raw_data": str(raw), "contact_angle_deg": angle}}


def test_means_ratios_and_mu_from_the_raw_repeats():
    t = table1(config()).set_index("applied_mass_g")
    assert t.loc[30.0, "mean_g"] == pytest.approx(257 / 5, rel=1e-15)
    assert t.loc[70.0, "tension_ratio"] == pytest.approx(623 / 5 / 70, rel=1e-15)
    theta = 127 * math.pi / 360
    assert t.loc[50.0, "mu_capstan"] == pytest.approx(math.log(441 / 5 / 50) / theta, rel=1e-14)


def test_printed_means_checked_at_printed_precision():
    t = table1(config()).set_index("applied_mass_g")
    # 16, 15, 15, 15, 16 average to 15.4, printed 15.6 (paper/errata.md); 124.6 prints as 125.
    assert list(t["mean_agrees_with_printed"]) == [False, True, True, True]
    assert agrees_at_printed_precision(124.6, "125")
    assert not agrees_at_printed_precision(124.4, "125")
    assert agrees_at_printed_precision(88.25, "88.3")


def test_capstan_equation_round_trip():
    theta = 127 * math.pi / 360
    assert capstan_ratio(capstan_mu(1.7, theta), theta) == pytest.approx(1.7, rel=1e-15)


def test_capstan_fit_is_the_mean_log_ratio():
    f = figure3_data(config())
    repeats = f[f["kind"] == "repeat"]
    fit = f[f["kind"] == "capstan_fit"]
    assert len(repeats) == 20 and len(fit) == 4
    assert fit["mu_capstan"].iloc[0] == pytest.approx(repeats["mu_capstan"].mean(), rel=1e-14)


@pytest.mark.parametrize("angle", [0.0, -10.0, 360.0, 400.0])
def test_contact_angle_outside_range_is_refused(angle):
    with pytest.raises(ParameterError, match=r"contact angle theta .* outside the allowed range"):
        table1(config(angle=angle))


def test_negative_mass_is_refused(tmp_path):
    bad = tmp_path / "raw.csv"
    bad.write_text(HEADER + "-10,16,15,15,15,16,15.6\n")
    with pytest.raises(ParameterError, match=r"applied_mass_g = .*-10.* must be positive"):
        table1(config(raw=bad))


def test_missing_column_is_refused(tmp_path):
    bad = tmp_path / "raw.csv"
    bad.write_text("applied_mass_g,repeat_1,repeat_2\n10,16,15\n")
    with pytest.raises(ParameterError, match="missing column.*printed_mean_g"):
        table1(config(raw=bad))


def test_cli_writes_nothing_on_bad_input(tmp_path):
    out = tmp_path / "table1.csv"
    cmd = [sys.executable, "-m", "model", "run", "table1", "--out", str(out),
           "--config-json", '{"experiment": {"raw_data": "data/table1_raw.csv", '
           '"contact_angle_deg": 400}}']
    result = subprocess.run(cmd, capture_output=True, text=True)
    assert result.returncode == 2
    assert "experiment.contact_angle_deg" in result.stderr and len(result.stderr.splitlines()) == 1
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_json_rewrite_is_keyed_by_the_first_column(tmp_path):
    source, target = tmp_path / "v.csv", tmp_path / "v.json"
    source.write_text("name,value,error\nbaseline,0.19,1e-6\ncapstan,0.258,0.0\n")
    cmd = [sys.executable, "-m", "model", "json", str(source), str(target)]
    assert subprocess.run(cmd, capture_output=True).returncode == 0
    assert json.loads(target.read_text()) == {
        "baseline": {"value": 0.19, "error": 1e-6},
        "capstan": {"value": 0.258, "error": 0.0},
    }


def test_table1_extended_at_zero_density_is_table1_and_weight_lowers_nu_F():
    """At ϱ_A = 0 the belt equation is eq. (1): relative change 0 exactly; with weight, ν_F is
    below μ, by more for the lighter mass and the larger radius (β = ϱ_A g r0 w/T0)."""
    cfg = config()
    cfg["experiment"]["extended"] = {"densities_gsm": [0.0, 50.0], "radii_m": [0.03, 0.08],
                                     "width_m": 0.03, "speed_m_s": 0.0}  # fmt: skip
    t = table1_extended(cfg)
    assert len(t) == 4 * 2 * 2
    dry = t[t["density_gsm"] == 0]
    assert (dry["relative_change"] == 0).all() and (dry["nu_F_belt"] == dry["mu_capstan"]).all()
    wet = t[t["density_gsm"] == 50].set_index(["applied_mass_g", "radius_m"])["relative_change"]
    assert (wet < 0).all()
    assert wet[(10.0, 0.08)] < wet[(10.0, 0.03)] and wet[(10.0, 0.08)] < wet[(70.0, 0.08)]
    per_repeat = [math.log(r / 10) / (127 * math.pi / 360) for r in (16, 15, 15, 15, 16)]
    assert dry["mu_capstan"].iloc[0] == pytest.approx(sum(per_repeat) / 5, rel=1e-13)


def test_weight_claim_follows_the_extended_table(tmp_path):
    """The front page's verdict on the conclusions' overestimate is read from the table: one
    row where the weight raises the coefficient turns it to not reproduced."""
    import pandas as pd

    from docs.claims import NOT_REPRODUCED, REPRODUCED, weight_overestimate
    from docs.values import Results

    table = pd.read_csv(Path(__file__).parent / "reference" / "table1_extended.csv")
    table.to_csv(tmp_path / "table1_extended.csv", index=False)
    assert weight_overestimate(Results(tmp_path)).verdict == REPRODUCED
    table.loc[table["density_gsm"] > 0, "relative_change"] = table["relative_change"].abs()
    table.to_csv(tmp_path / "table1_extended.csv", index=False)
    assert weight_overestimate(Results(tmp_path)).verdict == NOT_REPRODUCED
