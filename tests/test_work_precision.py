"""Work against precision (benchmarks/work_precision.py): on small sequences, the error of
every method falls as its grid is refined (where the reference resolves it), and the figure
draws.
Timings are not compared: they are this machine's (benchmarks, not regression data)."""

import copy
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))
import work_precision  # noqa: E402

from figures.work_precision import draw  # noqa: E402

with open("config/config.yaml") as _f:
    CONFIG = yaml.safe_load(_f)


def falls(table, by):
    for key, rows in table.groupby(by):
        err = rows["error"].to_numpy()
        assert np.all(np.diff(err) < 0), f"{key}: errors {err} do not fall with the grid"


@pytest.mark.slow  # the membrane study on a small configuration: 3 s
def test_membrane_errors_fall_with_the_grid():
    cfg = copy.deepcopy(CONFIG)
    cfg["work_precision"].update(repeats=1)
    cfg["work_precision"]["membrane"] = {
        "scenes": {"barrel": {"tau_max": 2.0, "c": 0.1}},
        "methods": {"p2": {"accuracy": 2, "grids": [[17, 5], [33, 9], [65, 17]]},
                    "p4": {"accuracy": 4, "grading": [0.8, 0.95],
                           "grids": [[13, 7], [25, 13], [49, 25]]},
                    "spectral": {"accuracy": "spectral", "grids": [[9, 5], [13, 7], [17, 9]]}},
        "reference": {"accuracy": "spectral", "grids": [[33, 17], [41, 21], [49, 25]]},
    }  # fmt: skip
    table = work_precision.membrane(cfg)
    single = table[~table["method"].str.contains("+", regex=False) & table["resolved"]]
    assert (single.groupby("method").size() >= 2).all(), "the reference resolves too little"
    falls(single, ["scene", "method"])
    assert set(table["method"]) == {"p2", "p4", "spectral", "p2+richardson", "p4+richardson",
                                    "spectral+sequence"}
    assert table["operating_point"].sum() == 0  # 49x25 collocation is not among the methods'
    assert (table["reference_error"] < 1e-7).all()
    assert (table["seconds"] > 0).all() and table["platform"].notna().all()
    draw(table)


@pytest.mark.slow
def test_foundation_errors_fall_with_the_grid():
    cfg = copy.deepcopy(CONFIG)
    cfg["foundation"]["numerics"].update(n_x_contact=4, n_r=None, foundation_stretch=[2.0, 4.0])
    grids = [{"n_theta_contact": n, "theta_width": w} for n, w in ((6, 0.05), (12, 0.0125))]
    cfg["work_precision"].update(repeats=1)
    cfg["work_precision"]["foundation"] = {
        "scenes": {"figure8": {"E_bar": 10.0}},
        "methods": {"clustered": {"grids": grids}},
        "reference": {"grids": [*grids, {"n_theta_contact": 24, "theta_width": 0.003125}]},
    }
    table = work_precision.foundation(cfg)
    falls(table, ["scene", "measure", "method"])
    draw(table)
