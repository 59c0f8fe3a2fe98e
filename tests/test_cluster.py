"""The workflow on a cluster: Snakemake's real cluster-generic executor with a faked queue
(profiles/fake-cluster: submit.sh runs each job on this machine in the background), on the
small configuration's chart in a scratch copy of the repository. One submission per chunk,
the executor polls the queue's status, a job the queue kills is submitted again (--retries),
and the chart made so equals the local run's (the small workflow of tests/conftest.py). And the
SLURM profile gives every rule a runtime and a memory."""

import re
from pathlib import Path

import pytest
import yaml
from scratch import ROOT, scratch_copy, snakemake
from small_config import small_config

from model.membrane.job_layout import chunk_count

OUTPUTS = ("results/chart/arc90.csv", "results/chart/interpolation_error.csv")
KILLED = "results/chart/chunks/arc90_1.csv"


def small_copy(parent: Path) -> Path:
    repo = scratch_copy(parent)
    with open(repo / "config" / "config.yaml", "w") as f:
        yaml.safe_dump(small_config(), f)
    return repo


def submissions(queue: Path) -> list[tuple[str, int, str, str]]:
    """(id, attempt, rule, outputs) per line of the fake queue's record."""
    rows = [line.split(" ") for line in (queue / "submissions").read_text().splitlines()]
    return [(i, int(attempt), rule, outputs) for i, attempt, rule, outputs in rows]


@pytest.mark.slow  # about 25 s: the chart on the fake cluster
def test_chart_on_a_cluster_equals_the_local_run(small_workflow, tmp_path, monkeypatch):
    local = small_workflow
    remote = small_copy(tmp_path / "cluster")
    queue = tmp_path / "queue"
    monkeypatch.setenv("FAKE_CLUSTER_QUEUE", str(queue))
    monkeypatch.setenv("FAKE_CLUSTER_KILL", KILLED)
    out = snakemake(remote, "--workflow-profile", "none", "--profile", "profiles/fake-cluster",
                    "chart")  # fmt: skip
    jobs = submissions(queue)
    chunks = [f"results/chart/chunks/arc90_{i}.csv" for i in range(chunk_count(small_config()))]
    by_output = {o: sorted(a for _, a, rule, o2 in jobs if o2 == o and rule == "chart_chunk")
                 for o in chunks}  # fmt: skip
    assert by_output == {o: [1, 2] if o == KILLED else [1] for o in chunks}, jobs
    assert sorted(rule for _, a, rule, _ in jobs if rule != "chart_chunk") == [
        "chart_error", "chart_merge"]  # job_config, chart_figure and chart are local rules
    killed = (queue / "killed").read_text().strip()
    assert (queue / f"{killed}.exit").read_text().strip() == "137"  # SIGKILL
    polled = (queue / "status_calls").read_text().split()
    assert killed in polled and {i for i, *_ in jobs} <= set(polled)
    assert re.search(r"Trying to restart job", out)
    for path in OUTPUTS:
        assert (remote / path).read_bytes() == (local / path).read_bytes(), path


def rules_of_the_workflow() -> set[str]:
    out = snakemake(ROOT, "--list-rules")
    return {line.strip() for line in out.splitlines()
            if re.fullmatch(r"\s*[a-z][a-z0-9_]*\s*", line)} - {"all"}  # fmt: skip


@pytest.mark.slow  # a Snakemake dry run per rule list: 4 s
def test_every_rule_has_a_slurm_runtime_and_memory():
    with open(ROOT / "profiles" / "slurm" / "config.yaml") as f:
        profile = yaml.safe_load(f)
    assert profile["default-resources"]["slurm_account"]
    resources = profile["set-resources"]
    missing = {rule for rule in rules_of_the_workflow()
               if not {"runtime", "mem_mb"} <= set(resources.get(rule, {}))}  # fmt: skip
    assert not missing, f"rules without runtime and mem_mb in profiles/slurm: {sorted(missing)}"
    assert all(r["runtime"] >= 1 and r["mem_mb"] >= 100 for r in resources.values())
