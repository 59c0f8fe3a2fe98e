"""`python -m model run` on bad input and on scenes the models do not admit: every case exits
with its status (2 bad input, 3 inadmissible scene, 4 not converged or not resolved) and one
line on standard error naming the problem, and writes nothing. Each case is one a user met:
a number as text, a misspelt key, a missing key, a grid sequence that does not halve, a
malformed data file, negative friction, a grid that does not resolve the force balance."""

import copy
import json
import logging
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from model import __main__ as cli
from model.core.config import load
from model.core.files import write_csv
from model.core.products import DESCRIPTIONS, PRODUCTS

with open("config/config.yaml") as _f:
    CONFIG = yaml.safe_load(_f)
RAW = open("data/table1_raw.csv").read()
SMALL_MEMBRANE = {"grids": [[17, 5], [33, 9], [65, 17]], "max_refinements": 0}
SMALL_FOUNDATION = {"n_x_contact": 4, "n_theta_contact": 12, "n_r": None,
                    "foundation_stretch": [2.0, 4.0], "theta_width": 0.05,
                    "balance_rtol": 0.2}  # fmt: skip


def run(tmp_path, product, config, capsys):
    """(exit status, stderr lines that are not progress logs) of one CLI run."""
    out = tmp_path / f"{product}.csv"
    status = cli.main(["run", product, "--config-json", json.dumps(config), "--out", str(out)])
    errors = [line for line in capsys.readouterr().err.splitlines() if "error" in line]
    assert status == 0 or not out.exists(), "a failed run wrote its output"
    return status, errors


def edited(section, path, value, drop=False):
    cfg = {section: copy.deepcopy(CONFIG[section])}
    node = cfg[section]
    for key in path[:-1]:
        node = node[key]
    if drop:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return cfg


BAD_INPUT = {  # id: (product, section, path, value, the words the message must hold)
    "number as text": ("figure6", "membrane", ("scene", "E"), "1.5", "membrane.scene.E"),
    "misspelt key": ("figure6", "membrane", ("scene", "rhoo"), 0.01, "rhoo"),
    "g < 0": ("figure6", "membrane", ("scene", "g"), -9.81, "membrane.scene.g"),
    "nu at 1/2": ("figure6", "membrane", ("scene", "nu"), 0.5, "membrane.scene.nu"),
    "max_iter 0": ("figure6", "membrane", ("numerics", "max_iter"), 0, "max_iter"),
    "target NaN": ("figure6", "membrane", ("numerics", "target_error"), float("nan"),
                   "target_error"),
    "equal grids": ("figure6", "membrane", ("numerics", "grids"), [[17, 9]] * 3,
                    "does not add nodes"),
    "decreasing grids": ("figure6", "membrane", ("numerics", "grids"),
                         [[65, 13], [33, 7], [17, 4]], "grids"),
    "fractional grid": ("figure6", "membrane", ("numerics", "grids"),
                        [[17.9, 9], [33, 17], [65, 33]], "grids"),
    "n_r 2": ("figure8", "foundation", ("numerics", "n_r"), 2, "n_r"),
    "n_r 0": ("figure8", "foundation", ("numerics", "n_r"), 0, "n_r"),
    "band 0.6": ("figure8", "foundation", ("numerics", "band_fraction"), 0.6, "band_fraction"),
    "n_x 0": ("figure8", "foundation", ("numerics", "n_x_contact"), 0, "n_x_contact"),
    "n_x 2": ("figure8", "foundation", ("numerics", "n_x_contact"), 2, "n_x_contact"),
    "n_x odd, x-symmetric": ("figure8", "foundation", ("numerics", "n_x_contact"), 5,
                             "x-symmetric"),
    "negative stretch": ("figure8", "foundation", ("numerics", "foundation_stretch"),
                         [-2.0, 4.0], "foundation_stretch"),
    "misspelt variant": ("figure8", "foundation", ("numerics", "limiting_variant"), "printd",
                         "limiting_variant"),
    "no Newton step": ("figure8", "foundation", ("numerics", "newton_max_iterations"), 0,
                       "newton_max_iterations"),
    "tau_max inf": ("figure8", "foundation", ("scene", "tau_max"), float("inf"),
                    "foundation.scene.tau_max"),
    "a0 >= a": ("figure9", "foundation", ("scene", "a0"), 1.0, "a0"),
}  # fmt: skip
MISSING = {  # id: (product, section, path)
    "membrane rho": ("figure6", "membrane", ("scene", "rho")),
    "membrane E": ("figure6", "membrane", ("scene", "E")),
    "foundation a0": ("figure8", "foundation", ("scene", "a0")),
    "figure entry": ("figure6", "membrane", ("figure6",)),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUT))
def test_bad_input_exits_2_naming_the_key(case, tmp_path, capsys):
    product, section, path, value, words = BAD_INPUT[case]
    status, errors = run(tmp_path, product, edited(section, path, value), capsys)
    assert status == 2 and len(errors) == 1 and words in errors[0], errors


@pytest.mark.parametrize("case", sorted(MISSING))
def test_a_missing_key_is_an_error_not_a_default(case, tmp_path, capsys):
    product, section, path = MISSING[case]
    status, errors = run(tmp_path, product, edited(section, path, None, drop=True), capsys)
    assert status == 2 and len(errors) == 1 and path[-1] in errors[0], errors


RAW_FILES = {  # id: (file text, the words the message must hold)
    "extra field in a row": (RAW.replace("10,16.0,15.0", "10,16.0,1,15.0"), "fields"),
    "header only": ("\n".join(RAW.splitlines()[:6]) + "\n", "no data row"),
    "empty": ("", "no header"),
    "repeat_3 deleted": (RAW.replace(",repeat_3", ""), "repeat_3"),
    "extra column": (RAW.replace("printed_mean_g", "printed_mean_g,note"), "note"),
    "text reading": (RAW.replace("51.0,54.0", "51.0,fifty"), "repeat_2"),
    "zero reading": (RAW.replace("51.0,54.0", "51.0,0"), "repeat_2"),
    "reading below its mass": (RAW.replace("51.0,54.0", "51.0,29.0"),
                               "repeat_2 = 29 g does not exceed applied_mass_g = 30 g"),
}


@pytest.mark.parametrize("case", sorted(RAW_FILES))
def test_malformed_table1_data_exits_2(case, tmp_path, capsys):
    text, words = RAW_FILES[case]
    raw = tmp_path / "raw.csv"
    raw.write_text(text)
    cfg = edited("experiment", ("raw_data",), str(raw))
    status, errors = run(tmp_path, "table1", cfg, capsys)
    assert status == 2 and len(errors) == 1 and words in errors[0], errors


def membrane_scene(tmp_path, capsys, c_over_40, **scene):
    """`run figure6` on the scenes of ``c_over_40`` alone: Figure 7's scenes, which the scan
    solves first (`model.membrane.products.curvature_scan`), set to Figure 6's, so that the
    scene solved is the case's (c = 0: the belt equation), not Figure 7's first."""
    cfg = {"membrane": copy.deepcopy(CONFIG["membrane"])}
    cfg["membrane"]["scene"].update(scene)
    cfg["membrane"]["numerics"].update(SMALL_MEMBRANE)
    cfg["membrane"]["figure6"] = {"tau_max": [scene.pop("tau_max", 1.5)], "c_over_40": c_over_40}
    cfg["membrane"]["figure7"] = cfg["membrane"]["figure6"]
    return run(tmp_path, "figure6", cfg, capsys)


@pytest.mark.parametrize("scene", [dict(rho=0.1), dict(tau_max=1.05), dict(V=30.0)],
                         ids=["heavy", "tau_max 1.05", "fast"])
def test_negative_friction_is_inadmissible(scene, tmp_path, capsys):
    """The weight or the inertia alone carries the strip from τ₀ to τ_max: ν_F would be
    negative (measured −0.149 at ϱ = 0.1, c = 1/40), on the 2-D path (c ≠ 0) as on the belt
    path (c = 0)."""
    for c_over_40 in ([1], [0]):
        status, errors = membrane_scene(tmp_path, capsys, c_over_40, **scene)
        assert status == 3 and len(errors) == 1 and "nu_F" in errors[0], errors


def test_an_odd_uniform_x_grid_with_ell_off_the_nodes_exits_2(tmp_path, capsys):
    """n_x_contact = 3 on a uniform x-grid (L/ell = 2): ±ell fell between nodes and the
    contact grid raised a ValueError (a traceback); now one line naming n_x_contact."""
    cfg = {"foundation": copy.deepcopy(CONFIG["foundation"])}
    cfg["foundation"]["numerics"].update({**SMALL_FOUNDATION, "n_x_contact": 3,
                                          "foundation_stretch": [1.0, 1.0],
                                          "x_symmetric": False})  # fmt: skip
    cfg["foundation"]["figure8"]["E_bar"] = [10.0]
    status, errors = run(tmp_path, "figure8", cfg, capsys)
    assert status == 2 and len(errors) == 1 and "n_x_contact" in errors[0], errors


def test_a_grid_that_does_not_resolve_the_force_balance_is_refused(tmp_path, capsys):
    """3 intervals across ω in θ: the shear resultant was 100× the edge load; the balance
    check refuses the grid (exit 4)."""
    cfg = {"foundation": copy.deepcopy(CONFIG["foundation"])}
    cfg["foundation"]["numerics"].update({**SMALL_FOUNDATION, "n_theta_contact": 3})
    cfg["foundation"]["figure8"]["E_bar"] = [10.0]
    status, errors = run(tmp_path, "figure8", cfg, capsys)
    assert status == 4 and len(errors) == 1 and "balance" in errors[0], errors


def test_a_job_configuration_file_reads_back_exactly(tmp_path):
    """A rule's results/config/<job>.json (json.dumps of the config entries) loads with every
    number a number: YAML 1.1 had read 1e-11 and 1e-05 as strings, and every membrane and
    foundation job refused its own configuration (exit 2)."""
    path = tmp_path / "job.json"
    path.write_text(json.dumps({"membrane": CONFIG["membrane"]}, indent=1))
    assert "1e-11" in path.read_text()
    assert load(path) == {"membrane": CONFIG["membrane"]}


def test_results_are_written_readable_by_all(tmp_path):
    """A CSV gets the permissions of any new file (the figures'), not owner-only."""
    path = tmp_path / "t.csv"
    write_csv(__import__("pandas").DataFrame({"a": [1.0]}), path)
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~mask


def test_a_json_configuration_file_keeps_its_numbers(tmp_path):
    """A job's configuration file (results/config/<job>.json) is read as JSON: 1e-11 is a
    number (YAML 1.1 would read it as text and the schema refuse it)."""
    from model.core.config import load

    path = tmp_path / "job.json"
    cfg = {"membrane": copy.deepcopy(CONFIG["membrane"])}
    cfg["membrane"]["numerics"]["newton_tol"] = 1e-11
    path.write_text(json.dumps(cfg))
    assert path.read_text().count("1e-11") == 1
    assert load(path)["membrane"]["numerics"]["newton_tol"] == 1e-11


def files(tmp_path) -> dict:
    """Bad files a user may name: a folder, a plain file (as a folder), binary bytes, an empty
    file, a table that is not the command's."""
    (tmp_path / "plain").write_text("x\n")
    (tmp_path / "binary").write_bytes(b"\xff\xfe\x00bad")
    (tmp_path / "empty").write_text("")
    (tmp_path / "other.csv").write_text("k,v\na,1\na,2\n")
    (tmp_path / "empty.json").write_text("{}")
    names = {"plain": "plain", "binary": "binary", "empty": "empty", "other": "other.csv",
             "empty_json": "empty.json"}  # fmt: skip
    return {key: str(tmp_path / name) for key, name in names.items()} | {"dir": str(tmp_path)}


RIG = ["infer", "--mass-g", "10", "--tmax-g", "16", "--width", "3cm", "--density-gsm", "50",
       "--radius", "5cm"]  # fmt: skip
BAD_FILES = {  # id: (argv with {name} for files(), the words the message must hold)
    "config a folder": ("run table1 --out {dir}/o.csv --config {dir}", "cannot be read"),
    "config binary": ("run table1 --out {dir}/o.csv --config {binary}", "cannot be read"),
    "out under a file": ("run table1 --out {plain}/o.csv", "--out = "),
    "out a folder": ("run table1 --out {dir}", "a folder, not a file"),
    "out empty": ("run table1 --out=", "--out = '': an empty path"),
    "out unwritable": ("run table1 --out /proc/o.csv", "cannot write in /proc"),
    "json missing": ("json {dir}/missing.csv {dir}/o.json", "IN.csv = "),
    "json empty": ("json {empty} {dir}/o.json", "not a CSV table"),
    "json binary": ("json {binary} {dir}/o.json", "not a CSV table"),
    "json keys repeat": ("json {other} {dir}/o.json", "is not unique"),
    "json target": ("json {other} {plain}/o.json", "OUT.json = "),
    "infer section": (" ".join(RIG) + " --2d --config {empty_json}", "lacks 'membrane'"),
    "infer json": (" ".join(RIG) + " --json {plain}/o.json", "--json = "),
    "chart section": ("chart-chunk 90 0 --config {empty_json} --out {dir}/c.csv",
                      "lacks 'chart'"),
    "chart table": ("chart-merge 90 {other} --config config/config.yaml --out {dir}/m.csv",
                    "no column node"),
    "chart missing": ("chart-error {dir}/x.csv --config config/config.yaml --out {dir}/e.csv",
                      "no such file"),
    "chart out": ("chart-chunk 90 0 --config config/config.yaml --out {plain}/c.csv", "--out = "),
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_files_exit_2_in_one_line_before_any_work(case, tmp_path, capsys):
    """A path that cannot be read or written is refused by name before anything is computed
    (an output path included), and nothing is left behind."""
    argv, words = BAD_FILES[case]
    named = files(tmp_path)
    before = sorted(p.name for p in tmp_path.iterdir())
    assert cli.main(argv.format(**named).split()) == 2
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if "[model] error" in line]
    assert len(lines) == 1 and words in lines[0], err
    assert "Traceback" not in err and "computing" not in err and "solved" not in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_a_raw_data_file_that_is_not_text_exits_2(tmp_path, capsys):
    (tmp_path / "raw.csv").write_bytes(b"\xff\xfe\x00bad")
    cfg = {"experiment": {**CONFIG["experiment"], "raw_data": str(tmp_path / "raw.csv")}}
    status, errors = run(tmp_path, "table1", cfg, capsys)
    assert status == 2 and len(errors) == 1 and "experiment.raw_data" in errors[0], errors


def test_a_fields_folder_that_is_a_file_exits_2_before_the_solves(tmp_path, capsys):
    (tmp_path / "plain").write_text("x\n")
    cfg = {"foundation": {**copy.deepcopy(CONFIG["foundation"]),
                          "fields_dir": str(tmp_path / "plain")}}  # fmt: skip
    cfg["foundation"]["numerics"].update(SMALL_FOUNDATION)
    status, errors = run(tmp_path, "figure8", cfg, capsys)
    assert status == 2 and len(errors) == 1 and "foundation.fields_dir" in errors[0], errors


# -- the command line as a user meets it: list, pipes, outputs, help, any folder, progress ----
ROOT = Path(__file__).parents[1]


def test_list_names_every_product_in_paper_order_with_what_it_is(capsys):
    assert cli.main(["list"]) == 0
    lines = capsys.readouterr().out.splitlines()
    names = [line.split()[0] for line in lines]
    assert sorted(names) == sorted(PRODUCTS) and names == list(DESCRIPTIONS)
    assert names.index("figure3") < names.index("figure4") < names.index("figure10")
    assert all(len(line.split(None, 1)) == 2 and len(line) <= 100 for line in lines), lines


def test_a_reader_that_stops_ends_the_command_quietly():
    """``python -m model list | head -1``: stdout a pipe whose reader has gone. No traceback,
    the status a shell gives a command stopped by SIGPIPE."""
    read, write = os.pipe()
    os.close(read)
    done = subprocess.run([sys.executable, "-m", "model", "list"], stdout=write,
                          stderr=subprocess.PIPE, text=True, cwd=ROOT)  # fmt: skip
    os.close(write)
    assert done.returncode == cli.PIPE_CLOSED and done.stderr == "", done.stderr


def test_out_refuses_a_suffix_it_does_not_write(tmp_path, capsys):
    """``--out f3.png`` wrote CSV into a .png: exit 2, one line, nothing computed or written."""
    for argv in (["run", "figure3", "--out", str(tmp_path / "f3.png")],
                 ["json", "tests/reference/table1.csv", str(tmp_path / "t.csv")]):
        assert cli.main(argv) == 2
        err = capsys.readouterr().err
        lines = [line for line in err.splitlines() if "error" in line]
        assert len(lines) == 1 and "must end in" in lines[0] and "computing" not in err, err
    assert list(tmp_path.iterdir()) == []


def test_run_help_names_no_wall_of_products(capsys):
    with pytest.raises(SystemExit):
        cli.main(["run", "--help"])
    out = capsys.readouterr().out
    assert "NAME" in out and "figure10" not in out and "model list" in out


def test_the_shipped_configuration_works_from_any_folder(tmp_path, monkeypatch):
    """No config/config.yaml and no data/ in the working directory: ``run figure3`` and
    ``infer`` read the configuration and Table 1's raw data the package ships."""
    monkeypatch.chdir(tmp_path)
    assert cli.main(["run", "figure3", "--out", "f3.csv"]) == 0
    assert (tmp_path / "f3.csv").read_text() == (ROOT / "tests/reference/figure3.csv").read_text()
    assert cli.main(["infer", "--mass-g", "10", "--tmax-g", "16", "15", "--width", "30mm",
                     "--density-gsm", "50", "--radius", "5cm"]) == 0  # fmt: skip


@pytest.mark.parametrize("figure", ["figure4", "figure8"])
def test_a_figure_draws_the_csv_of_run_with_the_plain_configuration(figure, tmp_path):
    """``python -m model run figureN --out f.csv`` then ``python -m figures.figureN f.csv
    f.png --config config/config.yaml``: the title's scene from the configuration's section
    of the figure (Figure 8's is the foundation's, not the first scene in the file)."""
    import importlib

    from figures.common import read_scene

    data = tmp_path / f"{figure}.csv"
    if figure == "figure4":  # the belt equation: seconds
        assert cli.main(["run", figure, "--out", str(data)]) == 0
    else:  # the same file as `run figure8` writes (40 s of solves)
        data.write_text((ROOT / "tests/reference/figure8.csv").read_text())
    module = importlib.import_module(f"figures.{figure}")
    section = "membrane" if figure == "figure4" else "foundation"
    argv = [str(data), str(tmp_path / f"{figure}.png"), "--config", "config/config.yaml"]
    assert module.run(module.draw, argv, section=section) == 0
    assert (tmp_path / f"{figure}.png").stat().st_size > 0
    assert read_scene("config/config.yaml", section) == CONFIG[section]["scene"]


def test_a_scan_reports_scene_k_of_n_and_the_time_left(tmp_path, caplog):
    caplog.set_level(logging.INFO)
    assert cli.main(["run", "figure4", "--out", str(tmp_path / "f4.csv")]) == 0
    lines = [r.getMessage() for r in caplog.records if "scene" in r.getMessage()
             and " of " in r.getMessage()]  # fmt: skip
    n = len(CONFIG["membrane"]["figure4"]["tau_max"])
    assert lines[0].startswith(f"figure4: scene 1 of {n} (tau_max = 1.25)") and "left" in lines[0]
    assert lines[-1].startswith(f"figure4: scene {n} of {n}") and lines[-1].endswith("done")
