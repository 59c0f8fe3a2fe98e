"""The Snakemake workflow: lint-clean, idempotent, and rerunning exactly what a change touches.

Runs in a copy of the small workflow's scratch repository (tests/conftest.py: built once per
session, with ``--configfile small.yaml``), on the Section 2.1 targets, so that the real
results/ is untouched. The tests edit that copy in file order: an edit that touches a file
leaves its mtime newer, so the raw-data edit comes last.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import copy_of
from scratch import ROOT, planned_rules, scratch_copy, snakemake

# Snakemake on a scratch copy: 3-30 s per test (the notebook job and the SIGINT run longest)
pytestmark = pytest.mark.slow
TARGETS = [
    "results/table1.csv",
    "results/figure3.png",
    "results/notebooks/executed/01_capstan_experiment.ipynb",
]
SECTION_2_1_RULES = {"job_config", "experiment_data", "figures_2_1", "notebook"}


def planned_jobs(workdir: Path) -> set[str]:
    """The rules a dry run would execute for TARGETS."""
    return planned_rules(workdir, *TARGETS, "--configfile", "small.yaml")


@pytest.fixture(scope="module")
def workdir(small_workflow, tmp_path_factory) -> Path:
    return copy_of(small_workflow, tmp_path_factory.mktemp("workflow"))


def test_lint():
    snakemake(ROOT, "--lint")


def test_whole_dag_builds():
    """A dry run of the default target plans every rule (the DAG, params included, resolves:
    the foundation rules' "{figure}" directory once broke it, and --lint does not see that)."""
    planned = planned_rules(ROOT, "--forceall")
    assert {"foundation_data", "foundation_data_a0", "foundation_grid_study",
            "foundation_grid_study_part", "job_config", "membrane_data",
            "membrane_curvature_data", "experiment_data", "figures_2_1", "figures_2_3",
            "figures_2_3_variants", "figures_3_3", "figures_forensics", "notebook",
            "forensics_data", "chart_chunk", "chart_merge",
            "chart_error", "chart_figure"} <= planned, planned  # fmt: skip
    assert "work_precision_data" not in planned  # benchmark data: `snakemake benchmarks`
    assert {"work_precision_data", "figures_work_precision"} <= planned_rules(
        ROOT, "--forceall", "benchmarks")


def test_second_run_has_nothing_to_do(workdir):
    assert planned_jobs(workdir) == set()


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new))


def test_changing_theta_reruns_exactly_section_2_1(workdir):
    config = workdir / "small.yaml"
    edit(config, "contact_angle_deg: 60.0", "contact_angle_deg: 63.5")
    try:
        assert planned_jobs(workdir) == SECTION_2_1_RULES
    finally:
        edit(config, "contact_angle_deg: 63.5", "contact_angle_deg: 60.0")
    assert planned_jobs(workdir) == set()


def test_changing_the_figure_code_reruns_only_the_drawing(workdir):
    style = workdir / "figures" / "figure3.py"
    edit(style, "JITTER_G = 0.6", "JITTER_G = 0.7")
    jobs = planned_jobs(workdir)
    assert "figures_2_1" in jobs and not {"job_config", "experiment_data"} & jobs, jobs


def test_changing_a_raw_reading_reruns_exactly_section_2_1(workdir):
    raw = workdir / "data" / "table1_raw.csv"
    edit(raw, "10,16.0,15.0,15.0,15.0,16.0,15.6", "10,16.0,15.0,15.0,15.0,16.5,15.6")
    assert planned_jobs(workdir) == SECTION_2_1_RULES - {"job_config"}  # same configuration


def test_configuration_values_never_reach_a_shell(tmp_path):
    """A data path with a quote, a semicolon, a command substitution and a space runs the
    rules correctly (each job reads its configuration from a file) and executes nothing."""
    repo = scratch_copy(tmp_path)
    name = "x' ; $(touch PWNED) ; y.csv"
    shutil.copy(repo / "data" / "table1_raw.csv", repo / "data" / name)
    cfg = yaml.safe_load((repo / "config" / "config.yaml").read_text())
    cfg["experiment"]["raw_data"] = f"data/{name}"  # a --configfile is read whole
    (repo / "weird.yaml").write_text(yaml.safe_dump(cfg))
    snakemake(repo, "results/table1.csv", "--configfile", "weird.yaml")
    assert (repo / "results" / "table1.csv").is_file()
    assert not list(repo.rglob("PWNED")), "a configuration value was executed"
    assert name in (repo / "results" / "config" / "table1.json").read_text()


def test_sigint_to_snakemake_alone_ends_its_jobs(tmp_path):
    """SIGINT to the Snakemake process only (not its process group, as a scheduler or a
    `kill -INT` sends it) ends the running job (a grid study of minutes) and removes its
    incomplete output; Snakemake exits."""
    import signal
    import time

    import psutil

    repo = scratch_copy(tmp_path)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    target = "results/foundation_grid_study.csv"
    proc = subprocess.Popen([sys.executable, "-m", "snakemake", "--cores", "1", target],
                            cwd=repo, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)  # fmt: skip

    def command(p):
        """A child's command line; a child that ended meanwhile (or is a zombie) has none."""
        try:
            return " ".join(p.cmdline())
        except psutil.NoSuchProcess:
            return ""

    def job():
        return [p for p in psutil.Process(proc.pid).children(recursive=True)
                if "foundation_grid_study.py" in command(p)]  # fmt: skip

    deadline = time.time() + 120
    while not job():
        assert proc.poll() is None and time.time() < deadline, "the job never started"
        time.sleep(0.5)
    running = job()
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=60) != 0
    gone, alive = psutil.wait_procs(running, timeout=10)
    assert not alive, f"jobs still running after SIGINT: {[p.pid for p in alive]}"
    assert not (repo / target).exists()
