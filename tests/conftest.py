"""Shared by the test modules: every product made once per pytest run, by the workflow.

- ``product_table``: the data products of the default configuration, read from this
  repository's results/ (`workflow_files`) after one Snakemake run on both cores makes the
  ones the selected tests read (the ``products`` mark); nothing to do when Snakemake reports
  them up to date (after `scripts/reproduce`). Snakemake, not the tests, decides what is
  stale: a product is remade when its code, configuration or inputs changed (the rules'
  inputs, rules/code.py).
- ``small_workflow``: a scratch copy of the repository with the whole workflow and the site
  built on the small configuration (tests/small_config.py, ``--configfile small.yaml``), for
  the site, report, cluster and workflow tests; a test that changes files works on its own
  copy (`copy_of`).

Each is built by the first worker that asks for it, under a lock, and read by the others.
The small workflow, the longest setup of the suite (every job of the workflow, on both
cores), is started in the background as soon as a worker's first test sets up (after the
products' run), when a selected test reads it (`small_workflow_started`): the workers run
the tests that do not read it meanwhile and fill the core its jobs leave idle (its local job
configurations at the start, the site build at the end run alone), instead of one worker
building it and the other waiting for it from its first test that reads it.

The xdist groups (scripts/test runs ``pytest -n 2 --dist loadgroup``) are computed: a test
runs in the group of its ``xdist_group`` mark, the tests reading ``product_table`` in one group
(the worker waiting for the Snakemake run would be idle otherwise), else its module's, the
modules of `EQUATION_MODULES` in one (each SymPy equation set is then built once); a module's
tests that read the small workflow are a group of their own (`SMALL_GROUP`, in file order:
test_workflow.py edits its copy test after test). The products' group is scheduled first (its
Snakemake run takes seconds when the products are up to date, more when a change of the code
made them stale), the groups reading the small workflow last (by then it is built), each part
longest first by its durations in the last run (pytest's cache), groups never timed by their
number of slow tests.
"""

from __future__ import annotations

import fcntl
import io
import os
import shutil
import signal
import subprocess
import sys
import threading
from collections import Counter
from pathlib import Path

import pandas as pd
import pytest
import yaml

ROOT = Path(__file__).parents[1]
PRODUCTS_GROUP = "the workflow's products"
EQUATIONS_GROUP = "the derived equation sets"
# the modules that build the same SymPy equation sets (derivations/ caches them per process)
EQUATION_MODULES = {f"tests/test_{name}.py" for name in (
    "manufactured", "codegen", "membrane_derivation", "readings", "shell_derivation",
    "foundation_derivation")}  # fmt: skip
DURATIONS = "skin_fabric_friction/group_durations"  # pytest's cache: seconds per group
SMALL_GROUP = "{module} on the small workflow"


def load_config() -> dict:
    with open(ROOT / "config" / "config.yaml") as f:
        return yaml.safe_load(f)


def pytest_configure(config):
    config.addinivalue_line("markers", "products(*names): the tests reads these products of "
                            "the default configuration through product_table")  # fmt: skip
    # xdist hands out the groups in the order of the items (pytest_collection_modifyitems:
    # longest first) only without its own reordering, by number of tests per group
    if hasattr(config.option, "loadscopereorder"):
        config.option.loadscopereorder = False


def shared_dir(tmp_path_factory) -> Path:
    """A folder of this pytest run shared by its xdist workers."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def once(tmp_path_factory, name: str, build) -> str:
    """``build()`` (returning "ok" or what failed) run once per pytest run whatever the
    number of workers (and threads: `small_workflow_started`); its result, when it is done."""
    shared = shared_dir(tmp_path_factory)
    done = shared / f"{name}.done"
    with open(shared / f"{name}.lock", "w") as lock:  # a lock per open file: per thread
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            done.write_text(build())
    return done.read_text()


_running: list[subprocess.Popen] = []  # the Snakemake runs of this process, while they run


def snakemake(workdir: Path, *args: str, environ=None) -> subprocess.CompletedProcess:
    """Snakemake on 2 cores in ``workdir``, in ``environ`` (default: this process's)."""
    environ = dict(os.environ if environ is None else environ)
    env = {**environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{environ['PATH']}"}
    command = [sys.executable, "-m", "snakemake", "--cores", "2", *args]
    with subprocess.Popen(command, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, env=env) as proc:  # fmt: skip
        _running.append(proc)
        try:
            out, err = proc.communicate()
        finally:
            _running.remove(proc)
    return subprocess.CompletedProcess(command, proc.returncode, out, err)


def outcome(result: subprocess.CompletedProcess, what: str) -> str:
    if result.returncode == 0:
        return "ok"
    return f"{what} failed:\n{result.stdout[-4000:]}{result.stderr[-4000:]}"


def workflow_files(name: str) -> list[str]:
    """The files the workflow writes product ``name`` to: results/<name>.csv, except the
    chart's nodes, one table per arc (results/chart/arc<deg>.csv, in ``chart.arcs_deg``'s
    order, rules/chart.smk)."""
    if name == "chart/nodes":
        from model.membrane.job_layout import arc_name

        return [f"results/chart/arc{arc_name(a)}.csv" for a in load_config()["chart"]["arcs_deg"]]
    return [f"results/{name}.csv"]


def read_product(name: str) -> pd.DataFrame:
    """Product ``name`` as the workflow wrote it (its tables joined, read as one CSV)."""
    tables = [pd.read_csv(ROOT / f) for f in workflow_files(name)]
    if len(tables) == 1:
        return tables[0]
    joined = pd.concat(tables, ignore_index=True).to_csv(index=False)
    return pd.read_csv(io.StringIO(joined))


def products_read(items) -> list[str]:
    """The products the selected tests read (their ``products`` marks)."""
    names = {n for item in items for mark in item.iter_markers("products") for n in mark.args}
    return sorted(names)


@pytest.fixture(scope="session")
def product_table(request, tmp_path_factory):
    """``product_table(name)``: product ``name`` on config/config.yaml, read from results/
    (a table the test must not modify)."""
    from model.core.products import PRODUCTS

    names = products_read(request.session.items)
    unknown = sorted(set(names) - set(PRODUCTS))
    assert not unknown, f"products marks name no product: {unknown}"
    targets = [f for n in names for f in workflow_files(n)]
    status = once(tmp_path_factory, "products",
                  lambda: outcome(snakemake(ROOT, *targets), "snakemake " + " ".join(targets)))
    if status != "ok":
        pytest.fail(status)
    tables = {}

    def table(name):
        assert name in names, f"{name}: read by a test without its products mark"
        if name not in tables:
            tables[name] = read_product(name)
        return tables[name]

    return table


SMALL_TARGETS = ("all", "docs", "benchmarks")


def small_repo(tmp_path_factory) -> Path:
    return shared_dir(tmp_path_factory) / "small_workflow" / "repo"


def build_small_workflow(repo: Path, environ=None) -> str:
    """The small workflow built in a scratch copy ``repo`` (Snakemake run in ``environ``):
    "ok" or what failed."""
    from scratch import scratch_copy
    from small_config import CONTACT_ANGLE_DEG, small_config

    scratch_copy(repo.parent)
    cfg = small_config()
    cfg["experiment"]["contact_angle_deg"] = CONTACT_ANGLE_DEG
    (repo / "small.yaml").write_text(yaml.safe_dump(cfg))
    done = snakemake(repo, *SMALL_TARGETS, "--configfile", "small.yaml", environ=environ)
    return outcome(done, "the small workflow")


def reads_small_workflow(item) -> bool:
    return "small_workflow" in getattr(item, "fixturenames", ())


_background: list[threading.Thread] = []
_stop = threading.Event()  # set when the pytest run ends: a build not started is not started


@pytest.fixture(scope="session", autouse=True)
def small_workflow_started(request, tmp_path_factory):
    """The small workflow's build started in a thread of this worker when a selected test
    reads it (the other worker's thread, started too, finds it built or waits for it under the
    lock and returns), once the products' Snakemake run is done when a selected test reads
    them (on a fresh clone that run is the whole workflow, on both cores: the two would only
    slow each other); `small_workflow` waits for it. Snakemake runs in the environment of
    now, before any test (a test's monkeypatched variables do not reach it). A build running
    when the run is interrupted is interrupted (Snakemake ends its jobs on SIGINT, the
    Snakefile), else waited for (`pytest_sessionfinish`)."""
    if any(reads_small_workflow(item) for item in request.session.items):
        repo, environ = small_repo(tmp_path_factory), dict(os.environ)
        products = shared_dir(tmp_path_factory) / "products.done"
        waits = any("product_table" in getattr(i, "fixturenames", ())
                    for i in request.session.items)  # fmt: skip

        def start():
            while waits and not products.exists():  # the products' run first, alone
                if _stop.wait(1.0):
                    return
            once(tmp_path_factory, "small_workflow", lambda: build_small_workflow(repo, environ))

        thread = threading.Thread(target=start, daemon=True, name="the small workflow")
        thread.start()
        _background.append(thread)


@pytest.fixture(scope="session")
def small_workflow(tmp_path_factory) -> Path:
    """A scratch repository whose workflow (rule all), site and benchmark data were built on
    the small configuration, given as ``--configfile small.yaml`` (read it, do not change
    it)."""
    repo = small_repo(tmp_path_factory)
    status = once(tmp_path_factory, "small_workflow", lambda: build_small_workflow(repo))
    if status != "ok":
        pytest.fail(status)
    return repo


def copy_of(repo: Path, parent: Path) -> Path:
    """A copy of a built scratch repository (modification times kept: Snakemake finds it as
    up to date as the original) under ``parent``."""
    copy = parent / "repo"
    shutil.copytree(repo, copy, symlinks=True)
    return copy


# -- two workers: the groups, longest first ---------------------------------------------------
def group(item) -> str:
    """The xdist group of a test (module docstring)."""
    mark = item.get_closest_marker("xdist_group")
    if mark is not None:
        return mark.args[0]
    if item.get_closest_marker("products") is not None:
        return PRODUCTS_GROUP
    module = item.nodeid.split("::")[0]
    if reads_small_workflow(item):
        return SMALL_GROUP.format(module=module)
    return EQUATIONS_GROUP if module in EQUATION_MODULES else module


def pytest_collection_modifyitems(config, items):
    groups = {id(item): group(item) for item in items}
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(groups[id(item)]))
        item.user_properties.append(("group", groups[id(item)]))
    cache = getattr(config, "cache", None)  # None with -p no:cacheprovider
    durations = cache.get(DURATIONS, {}) if cache is not None else {}
    slow = Counter(groups[id(i)] for i in items if i.get_closest_marker("slow") is not None)
    small = {groups[id(i)] for i in items if reads_small_workflow(i)}
    first = {g: i for i, g in enumerate(dict.fromkeys(groups.values()))}
    rank = {g: (g != PRODUCTS_GROUP, g in small, g not in durations,
                -durations.get(g, slow[g]), first[g]) for g in first}  # fmt: skip
    items.sort(key=lambda item: rank[groups[id(item)]])


_timed: Counter = Counter()


def pytest_runtest_logreport(report):
    """The seconds of every group in this run (the controller's reports, with xdist)."""
    group_name = dict(report.user_properties).get("group")
    if group_name is not None:
        _timed[group_name] += report.duration


def pytest_sessionfinish(session, exitstatus):
    _stop.set()
    if exitstatus == pytest.ExitCode.INTERRUPTED or session.shouldstop or session.shouldfail:
        for proc in list(_running):
            proc.send_signal(signal.SIGINT)
    for thread in _background:
        thread.join()
    cache = getattr(session.config, "cache", None)
    if _timed and cache is not None and not os.environ.get("PYTEST_XDIST_WORKER"):
        durations = cache.get(DURATIONS, {})
        durations.update({g: round(s, 1) for g, s in _timed.items()})
        cache.set(DURATIONS, durations)
