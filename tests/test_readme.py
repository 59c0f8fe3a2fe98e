"""The README is one screen for a newcomer: short, its verdicts table the claims' own
(docs/claims.py judged on the reference copies, docs/readme.py), one cluster section that says
what the project's files say, and no measurement history."""

import re
import tomllib
from pathlib import Path

import yaml

from docs.readme import HEADLINES, REFERENCE, Reference, block, current_block, verdict_table

ROOT = Path(__file__).parents[1]
README = (ROOT / "README.md").read_text()
MAX_LINES = 150


def test_readme_is_one_screen():
    lines = README.count("\n")
    assert lines <= MAX_LINES, f"README.md has {lines} lines, more than {MAX_LINES}"


def test_verdicts_table_is_what_the_claims_give():
    """Fails when docs/claims.py (or the reference results) and the README disagree: rerun
    `python -m docs.readme`."""
    assert current_block(README) == block(Reference(REFERENCE)), (
        "README.md's verdicts differ from docs/claims.py on tests/reference: run "
        "`python -m docs.readme`")


def test_verdicts_table_names_every_headline():
    table = verdict_table(Reference(REFERENCE))
    assert len(table.splitlines()) == len(HEADLINES) + 2
    # a verdict changed on the reference copies would change the block: the check can fail
    changed = README.replace("| reproduced |", "| not reproduced |", 1)
    assert current_block(changed) != block(Reference(REFERENCE))


def test_the_commands_and_their_times():
    for command in ("bash scripts/reproduce", "bash scripts/test", "bash scripts/reproduce docs"):
        assert re.search(rf"^{re.escape(command)}\s+#", README, re.M), command
    assert "(about" in README


def test_no_measurement_history():
    hashes = re.findall(r"\b(?=[0-9a-f]*\d)(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}\b", README)
    assert not hashes, f"commit hashes in README.md: {hashes}"
    timings = re.findall(r"\d+ min \d+ s|\d+\.\d+ s\b|\d{4}-\d\d-\d\d", README)
    assert not timings, f"timings or dates in README.md: {timings}"


def test_one_cluster_section_and_it_is_true():
    sections = [h for h in re.findall(r"^## (.+)$", README, re.M) if "cluster" in h.lower()]
    assert len(sections) == 1, sections
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"]  # fmt: skip
    assert any("snakemake-executor-plugin-slurm" in d for d in extras["cluster"])
    assert "pip install -e '.[cluster]'" in README
    profile = yaml.safe_load((ROOT / "profiles" / "slurm" / "config.yaml").read_text())
    for key in ("slurm_account", "slurm_partition"):
        assert key in profile["default-resources"], key
        assert f"`{key}`" in README, key
    assert "snakemake --profile profiles/slurm --workflow-profile none" in README
    assert (ROOT / "profiles" / "fake-cluster").is_dir() and "profiles/fake-cluster" in README


def test_places_for_the_python_example_and_the_guarantees():
    assert "<!-- example: use it from Python -->" in README  # tests/test_api.py holds the block
    guarantees = README[README.index("## Bad input"):].split("\n## ")[0]
    for words in ("exit 2", "snakemake --configfile FILE", "memory estimate", "results/",
                  "row and column", "NaN or inf", "snakemake --unlock"):
        assert words in guarantees, words


def test_links_resolve():
    for target in re.findall(r"\]\(([^)#]+)\)", README):
        if not re.match(r"^[a-z]+:", target):
            assert (ROOT / target).exists(), target
