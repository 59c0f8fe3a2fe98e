"""The notebooks in paper/. Each is executed top to bottom by the workflow (rule notebook),
and `tests/test_site.py` builds the site through that rule on the small configuration, so a
notebook that fails fails the site's tests; a second execution here on the full configuration
(140 s, most of it notebook 05's scenes) would repeat that on the figure grids, which
`bash scripts/reproduce` runs."""

from pathlib import Path

ROOT = Path(__file__).parents[1]
NOTEBOOKS = sorted((ROOT / "paper").glob("[0-9][0-9]_*.py"))


def test_there_are_notebooks():
    assert NOTEBOOKS
