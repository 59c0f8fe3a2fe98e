"""The package where it is installed: the files it ships are the repository's, the conda
environment of ``--sdm conda`` installs the project by a path right where Snakemake puts the
file, and a wheel installed into a fresh virtual environment runs ``skin-friction list``,
``infer``, ``run figure3`` and a figure command from a temporary folder without the workflow's
packages."""

import os
import re
import subprocess
import sys
import sysconfig
import tomllib
from pathlib import Path

import pytest
import yaml

from model.core.config import SHIPPED, shipped

ROOT = Path(__file__).parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())


@pytest.mark.parametrize("name", SHIPPED)
def test_the_shipped_files_are_the_repositorys(name):
    """model/resources/ links to config/ and data/: one copy in the repository, found through
    importlib.resources (a wheel holds copies: test_a_wheel_works_outside_the_repository)."""
    assert shipped(name).read_bytes() == (ROOT / name).read_bytes()
    assert shipped(name).resolve() == (ROOT / name).resolve()


def test_the_conda_environment_installs_the_project_where_snakemake_puts_the_file(tmp_path,
                                                                                   monkeypatch):
    """Snakemake copies envs/paper.yaml into its conda prefix and conda runs pip there: the
    pip line's path must lead from that folder back to the working directory (the
    repository), with extras pyproject.toml defines; every conda package is bounded."""
    from snakemake.persistence.file import FilePersistence

    env = yaml.safe_load((ROOT / "envs" / "paper.yaml").read_text())
    pip = [d["pip"] for d in env["dependencies"] if isinstance(d, dict)]
    assert len(pip) == 1 and len(pip[0]) == 1
    line = re.fullmatch(r"-e (?P<path>[./]+)\[(?P<extras>[\w,]+)\]", pip[0][0])
    assert line, pip[0][0]
    assert set(line["extras"].split(",")) <= set(PYPROJECT["project"]["optional-dependencies"])
    monkeypatch.chdir(tmp_path)
    prefix = Path(FilePersistence(nolock=True).conda_env_path)  # Snakemake's default
    assert (prefix / line["path"]).resolve() == tmp_path.resolve()
    for spec in (d for d in env["dependencies"] if isinstance(d, str)):
        assert re.fullmatch(r"[\w-]+>=[\d.]+,<[\d.]+", spec.split("#")[0].strip()), spec


def test_the_run_time_dependencies_leave_out_the_workflow():
    run_time = " ".join(PYPROJECT["project"]["dependencies"])
    for tool in ("snakemake", "jupytext", "nbclient", "nbconvert", "ipykernel", "sphinx"):
        assert tool not in run_time
    assert PYPROJECT["project"]["scripts"]["skin-friction"] == "model.__main__:main"


# the workflow's, the documentation's and the tests' packages: the installed model must not
# import them (each import of one fails in the fresh environment's commands)
NOT_RUN_TIME = ("snakemake", "sympy", "jupytext", "nbclient", "nbconvert", "ipykernel",
                "sphinx", "myst_nb", "pytest", "derivations")  # fmt: skip
BLOCKED = ("import runpy, sys; sys.modules.update(dict.fromkeys({names})); "
           "sys.argv = ['model', *sys.argv[1:]]; runpy.run_module({module!r}, "
           "run_name='__main__', alter_sys=True)")  # fmt: skip


@pytest.mark.slow  # a wheel built and installed: about 20 s
def test_a_wheel_works_outside_the_repository(tmp_path):
    """The wheel installed (without dependencies, offline) into a fresh environment that
    borrows this one's packages through a .pth file, run from an empty folder."""
    wheels, venv, work = tmp_path / "wheels", tmp_path / "venv", tmp_path / "work"
    work.mkdir()
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "--quiet", "-w", str(wheels), str(ROOT)], check=True)  # fmt: skip
    (wheel,) = wheels.glob("*.whl")
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet",
                    "--no-deps", "--no-index", str(wheel)], check=True)  # fmt: skip
    site = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                          capture_output=True, text=True, check=True).stdout.strip()
    (Path(site) / "borrowed.pth").write_text(sysconfig.get_path("purelib") + "\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}

    def run(*argv, module="model"):
        code = BLOCKED.format(names=NOT_RUN_TIME, module=module)
        done = subprocess.run([python, "-c", code, *argv], cwd=work, env=env,
                              capture_output=True, text=True)  # fmt: skip
        assert done.returncode == 0, done.stderr
        return done.stdout

    located = subprocess.run([python, "-c", "import model; print(model.__file__)"], cwd=work,
                             env=env, capture_output=True, text=True, check=True).stdout
    assert Path(located).is_relative_to(venv), located
    listed = subprocess.run([venv / "bin" / "skin-friction", "list"], cwd=work, env=env,
                            capture_output=True, text=True, check=True).stdout  # fmt: skip
    assert listed.split()[0] == "table1" and "figure10" in listed
    run("run", "figure3", "--out", "f3.csv")
    assert (work / "f3.csv").read_text() == (ROOT / "tests/reference/figure3.csv").read_text()
    run("f3.csv", "f3.png", module="figures.figure3")
    assert (work / "f3.png").stat().st_size > 0
    out = run("infer", "--mass-g", "10", "--tmax-g", "16", "15", "--width", "30mm",
              "--density-gsm", "50", "--radius", "5cm", "--curvature", "2mm")
    assert "membrane" in out and "capstan" in out
    assert sorted(p.name for p in work.iterdir()) == ["f3.csv", "f3.png"]
