"""The fresh-clone benchmark (benchmarks/fresh_clone.py) reads what the README's two commands
leave behind: pytest's summary and durations, the Snakemake benchmark files, and the grid
study's change from the figure grid. The timed run itself is the benchmark, not a test."""

import sys
from pathlib import Path

import pandas as pd
import pytest

sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))
import fresh_clone  # noqa: E402

PYTEST_OUTPUT = """\
============================= slowest 10 durations =============================
126.85s setup    tests/test_site.py::test_front_page_has_one_row_per_claim_with_a_verdict
74.87s call     tests/test_regression.py::test_product_matches_reference[forensics/membrane]
0.01s teardown tests/test_a.py::test_b
=========== 539 passed, 2 skipped, 1 failed, 3 warnings in 402.10s (0:06:42) ===========
"""


def test_pytest_summary_and_durations_are_read():
    summary = fresh_clone.pytest_summary(PYTEST_OUTPUT)
    assert summary == {"passed": 539, "skipped": 2, "failed": 1, "warnings": 3,
                       "seconds": 402.10}  # fmt: skip
    slowest = fresh_clone.slowest_tests(PYTEST_OUTPUT, 2)
    assert [s for s, _ in slowest] == [126.85, 74.87]
    assert slowest[1][1] == ("call tests/test_regression.py::"
                             "test_product_matches_reference[forensics/membrane]")  # fmt: skip
    with pytest.raises(ValueError, match="no pytest summary"):
        fresh_clone.pytest_summary("collected 0 items\n")


def test_job_times_come_from_every_benchmark_file(tmp_path):
    header = "s\th:m:s\tmax_rss\n"
    for name, seconds in (("figure/figure3_figure", 2.5), ("foundation_data/figure8", 19.6)):
        path = tmp_path / "logs" / "benchmarks" / f"{name}.tsv"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(f"{header}{seconds}\t0:00:02\t100.0\n")
    times = fresh_clone.job_times(tmp_path)
    assert list(times.index) == ["foundation_data/figure8", "figure/figure3_figure"]
    assert times.sum() == pytest.approx(22.1)


def grid_study() -> pd.DataFrame:
    """Rows of a grid study as benchmarks/foundation_grid_study.py writes them: per figure,
    sequences through the figure grid 16 × 60 (w 1e-5, x 256 : 1, N_r 61), the change of
    ‖u‖ to the next finer grid on every row but the finest."""
    fig, nan = (16, 60, 1e-5, 256.0, 61), float("nan")
    sequences = {
        "theta": [((16, 30, 4e-5, 256.0, 61), 0.016), (fig, -0.0047),
                  ((16, 120, 2.5e-6, 256.0, 61), nan)],
        "x_edge": [(fig, 0.0078), ((24, 60, 1e-5, 4096.0, 61), 0.0014),
                   ((32, 60, 1e-5, 65536.0, 61), nan)],
        "r": [((16, 60, 1e-5, 256.0, 41), 0.0014), (fig, 0.0006),
              ((16, 60, 1e-5, 256.0, 81), nan)],
    }  # fmt: skip
    keys = ["n_x_contact", "n_theta_contact", "theta_width", "stretch_x", "n_r"]
    return pd.DataFrame([{"figure": figure, "sequence": name, **dict(zip(keys, grid, strict=True)),
                          "displacement_l2_change": change}
                         for figure in ("figure8", "figure9")
                         for name, rows in sequences.items() for grid, change in rows])  # fmt: skip


def test_figure_grid_change_is_read_from_the_grid_shared_by_every_sequence():
    changes = fresh_clone.figure_grid_changes(grid_study())
    assert changes.to_dict("records") == [
        {"figure": figure, "sequence": sequence, "change": change}
        for figure in ("figure8", "figure9")
        for sequence, change in (("theta", 0.0047), ("x_edge", 0.0078), ("r", 0.0006))
    ]


def test_a_grid_study_without_one_shared_grid_is_refused():
    table = grid_study()
    table.loc[(table["sequence"] == "r") & (table["figure"] == "figure8"), "n_x_contact"] += 1
    with pytest.raises(ValueError, match="figure8: the sequences share 0 grids"):
        fresh_clone.figure_grid_changes(table)


def test_a_failing_command_names_its_log(tmp_path):
    with pytest.raises(fresh_clone.Failed, match=r"false failed \(exit 1\); see .*false.log"):
        fresh_clone.timed(["false"], tmp_path, {"PATH": "/usr/bin:/bin"}, tmp_path / "false.log")


def test_the_clone_does_not_run_in_the_callers_environment(monkeypatch):
    monkeypatch.setenv("VIRTUAL_ENV", "/somewhere/.venv")
    monkeypatch.setenv("PYTHONPATH", ".")
    monkeypatch.setenv("PATH", "/somewhere/.venv/bin:/usr/bin")
    env = fresh_clone.clean_environment()
    assert "VIRTUAL_ENV" not in env and "PYTHONPATH" not in env
    assert env["PATH"] == "/usr/bin"
