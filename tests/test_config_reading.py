"""One reading of a configuration file (`model.core.config.read`), for ``python -m model`` and the
workflow alike: a repeated key, a value YAML 1.1 and YAML 1.2 read differently, nesting too
deep and a path template the code cannot fill are refused with exit 2 and one line naming
them; ``snakemake --configfile FILE`` reads FILE whole and alone, as ``python -m model run
--config FILE`` does; a job's configuration file that is out of date is rewritten whether or
not Snakemake's metadata remembers it."""

import json
import shutil
from pathlib import Path

import pytest
import yaml
from scratch import planned_rules, scratch_copy, snakemake
from small_config import small_config

from model import __main__ as cli
from model.core.config import load, parse_yaml, read
from model.core.errors import ParameterError
from model.core.products import PRODUCTS

ROOT = Path(__file__).parents[1]
TEXT = (ROOT / "config" / "config.yaml").read_text()


def test_the_project_s_configuration_reads_as_yaml_1_1_read_it():
    """config/config.yaml holds no form the two versions read differently."""
    assert parse_yaml(TEXT) == yaml.safe_load(TEXT)


BAD_YAML = {  # id: (the edit of config/config.yaml, the words of the one line)
    "repeated key": (("contact_angle_deg: 63.5",
                      "contact_angle_deg: 63.5\n  contact_angle_deg: 60.0"),
                     "key 'contact_angle_deg' is given twice in one mapping (first on line"),
    "repeated section": (("\nmembrane:\n", "\nexperiment: {}\nmembrane:\n"),
                         "key 'experiment' is given twice"),
    "sexagesimal": (("contact_angle_deg: 63.5", "contact_angle_deg: 1:03"),
                    "'1:03' is 63 in YAML 1.1 but '1:03' in YAML 1.2"),
    "yes as a boolean": (("    symmetric: true", "    symmetric: yes"),
                         "'yes' is True in YAML 1.1 but 'yes' in YAML 1.2"),
    "octal": (("max_iter: 30", "max_iter: 030"), "'030' is 24 in YAML 1.1 but 30 in YAML 1.2"),
    "deep nesting": (("\nmembrane:\n", "\nextra: " + "[" * 500 + "]" * 500 + "\nmembrane:\n"),
                     "nested deeper than 32 levels"),
    "fields_dir template": (("fields_dir: null", "fields_dir: x/{0}"),
                            "foundation.fields_dir = 'x/{0}': a path template holds {figure}"),
    "fields_dir brace": (("fields_dir: null", "fields_dir: 'x/{figure'"),
                         "a path template holds {figure} only"),
    "fields_dir attribute": (("fields_dir: null", "fields_dir: 'x/{figure.__class__}'"),
                             "a path template holds {figure} only"),
    "fields_dir format spec": (("fields_dir: null", "fields_dir: 'x/{figure!r:>99999999}'"),
                               "a path template holds {figure} only"),
    "grid study figure": (("    figure10:             # the", "    figure11:             # the"),
                          "foundation.grid_study: 'figure11' is not one of"),
}  # fmt: skip


@pytest.mark.parametrize("case", sorted(BAD_YAML))
def test_a_surprising_configuration_file_exits_2_naming_it(case, tmp_path, capsys):
    (old, new), words = BAD_YAML[case]
    assert old in TEXT
    path = tmp_path / "c.yaml"
    path.write_text(TEXT.replace(old, new, 1))
    status = cli.main(["run", "table1", "--config", str(path), "--out", str(tmp_path / "t.csv")])
    err = capsys.readouterr().err
    assert status == 2 and err.count("\n") == 1 and words in err, err
    assert not (tmp_path / "t.csv").exists()


def test_yaml_1_2_numbers_are_numbers():
    """1e-11 without a dot is a number (YAML 1.1 read it as text, and the schema refused it)."""
    assert parse_yaml("a: 1e-11\nb: 0x1F\nc: .inf\nd: '1:03'\n") == {
        "a": 1e-11, "b": 31, "c": float("inf"), "d": "1:03"}


def test_json_text_with_a_repeated_key_or_deep_nesting_is_refused(tmp_path):
    with pytest.raises(ParameterError, match="key 'membrane' is given twice"):
        read(text='{"membrane": {}, "membrane": {}}')
    with pytest.raises(ParameterError, match="nested deeper than 32"):
        read(text="[" * 5000 + "]" * 5000)
    (tmp_path / "c.json").write_text('{"a": 1, "a": 2}')
    with pytest.raises(ParameterError, match="c.json, key 'a' is given twice"):
        load(tmp_path / "c.json")


# --- the workflow ----------------------------------------------------------------------------


@pytest.mark.slow
def test_snakemake_reads_a_configfile_alone_as_python_m_model_does(tmp_path):
    """The small configuration as a --configfile: the stress suite's job reads the small suite
    (one sweep), not the full one merged back in (the tables differed: 69 rows against 3)."""
    repo = scratch_copy(tmp_path)
    cfg = small_config()
    (repo / "small.yaml").write_text(yaml.safe_dump(cfg))
    job = "results/config/stress/membrane.json"
    snakemake(repo, job, "--configfile", "small.yaml")
    written = json.loads((repo / job).read_text())
    assert written == PRODUCTS["stress/membrane"].config(load(repo / "small.yaml"))
    partial = {"experiment": cfg["experiment"]}  # a partial file is refused, not completed
    (repo / "partial.yaml").write_text(yaml.safe_dump(partial))
    with pytest.raises(AssertionError, match="partial.yaml lacks the section"):
        snakemake(repo, "-n", "results/table1.csv", "--configfile", "partial.yaml")


@pytest.mark.slow
def test_a_stale_job_configuration_is_rewritten_without_snakemake_s_metadata(tmp_path):
    """A checkout holding results/ but no .snakemake/metadata: after a change of Figure 8's
    scan, any run rewrites results/config/figure8.json, and Figure 8's data job is planned
    (Snakemake had reported "Nothing to be done", the file keeping the old scan); a dry run
    writes nothing."""
    repo = scratch_copy(tmp_path)
    job = repo / "results" / "config" / "figure8.json"
    snakemake(repo, "results/config/figure8.json")
    (repo / "results" / "figure8.csv").write_text("E_foundation\n10.0\n")  # its old table
    shutil.rmtree(repo / ".snakemake")
    config = repo / "config" / "config.yaml"
    scan = "E_bar: [10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0]"
    text = config.read_text()
    assert scan in text
    config.write_text(text.replace(scan, "E_bar: [10.0, 20.0]"))
    before = job.read_text()
    said = snakemake(repo, "-n", "results/figure8.csv")  # a dry run: nothing written, but it
    assert job.read_text() == before  # names what a run will rerun
    assert "results/config/figure8.json holds another configuration" in said
    snakemake(repo, "results/config/figure8.json")  # a run (of anything) rewrites it
    assert json.loads(job.read_text())["foundation"]["figure8"]["E_bar"] == [10.0, 20.0]
    assert "foundation_data" in planned_rules(repo, "results/figure8.csv")
