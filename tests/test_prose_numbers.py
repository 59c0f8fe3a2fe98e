"""No number typed into prose: the errata (paper/errata.md and paper/errata.d/), the notebooks'
markdown (paper/NN_*.py), the site's pages (docs/pages/) and the design decisions' prose
(docs/decisions.yaml) write ``{{ name }}``, which docs/prose.py fills in from results/ when the
site is built. A decimal, a power of ten written as ``1e-4``, a percentage or a grid size
(``33×17``) typed into prose fails.

Not prose, and not checked:
- code: fenced code blocks and inline code (commands, configuration keys and values);
- the constants of equations: math ($…$, $$…$$, amsmath environments, ``{math}``) may hold
  integers, fractions and powers of ten, and no decimal (``tfrac{1}{4}``, not ``0.25``);
- quoted printed values, marked ``{printed}`0.195``` (docs/roles.py);
- section, equation and figure numbers ("Section 2.3", "**3.1."), labels ``(name)=``, link
  targets, HTML comments, substitutions and the other MyST roles (``{ref}``, ``{glue:text}``);
- a directive's options (``:name: …``); its body (a caption) is prose.
"""

import re
from pathlib import Path

import jupytext
import pytest
import yaml

ROOT = Path(__file__).parents[1]

CODE_BLOCK = re.compile(r"^(`{3,}|~{3,})(?!\{)[^\n]*\n.*?^\1[ \t]*$", re.S | re.M)
MATH_BLOCK = re.compile(r"^(`{3,}|:{3,})\{math\}[^\n]*\n(.*?)^\1[ \t]*$", re.S | re.M)
FENCE_LINE = re.compile(r"^(`{3,}|:{3,}).*$|^:[\w-]+:.*$", re.M)
MATH = re.compile(r"\$\$.*?\$\$|\$[^$\n]+\$|\\begin\{(\w+\*?)\}.*?\\end\{\1\}|\{math\}`[^`]*`",
                  re.S)  # fmt: skip
NOT_PROSE = re.compile(
    r"\{printed\}`[^`]*`|\{[\w:-]+\}`[^`]*`|``.*?``|`[^`]*`|\{\{[^}]*\}\}|^\(\S+\)=$|<!--.*?-->|"
    r"\]\([^)]*\)|Sections? \d+\.\d+((–|, | and )\d+\.\d+)*|\*\*\d+\.\d+(–\d+\.\d+)?\.",
    re.S | re.M,
)
TYPED_NUMBER = re.compile(r"(?<![\w.])(\d+\.\d+|\d+e[−-]?\d+|\d+\s?%|\d+\s?[×x]\s?\d+)")
DECIMAL = re.compile(r"(?<![\w.])(\d+\.\d+|\d+e[−-]?\d+)")


def typed_numbers(markdown: str) -> list[str]:
    """The numbers typed into the prose of ``markdown``, and the decimals in its math."""
    text = CODE_BLOCK.sub(" ", markdown)
    math = [m.group(2) for m in MATH_BLOCK.finditer(text)]
    text = MATH_BLOCK.sub(" ", text)
    math += [m.group(0) for m in MATH.finditer(text)]
    text = FENCE_LINE.sub(" ", MATH.sub(" ", text))
    prose = NOT_PROSE.sub(" ", text)
    return TYPED_NUMBER.findall(prose) + [n for m in math for n in DECIMAL.findall(m)]


def test_the_check_finds_typed_numbers():
    assert typed_numbers("ν_F = 0.195 on a 160×250 grid, 5 % off, 1e-4") == [
        "0.195", "160×250", "5 %", "1e-4"]  # fmt: skip
    assert typed_numbers("$\\nu_F = 0.1953$ and $$\\Lambda = 266.7$$") == ["0.1953", "266.7"]
    assert typed_numbers("Printed: {printed}`15.6 g`, derived {{ table1_m10_mean }} g") == []
    assert typed_numbers("Section 2.3: ν_F = {{ baseline_nu_F }}, $x = \\tfrac{1}{2}$, `1e-4`,"
                         " $h = 10^{-3}$, [doi](https://doi.org/10.3389/fphys.2017.00107)") == []
    assert typed_numbers("Sections 2.1, 2.3 and 3.3, Sections 3.1–3.3\n(errata-2.3)=\n") == []
    assert typed_numbers("```python\nx = 0.5\n```\n```{glue:figure} f\n:name: a.1\n"
                         "caption 0.25\n```") == ["0.25"]  # fmt: skip


def markdown_files() -> list[Path]:
    errata = [ROOT / "paper" / "errata.md", *sorted((ROOT / "paper" / "errata.d").glob("*.md"))]
    return [*errata, *sorted((ROOT / "docs" / "pages").glob("*.md"))]


def prose_of(path: Path) -> list[str]:
    """The Markdown of a file: a notebook's markdown cells, the prose fields of the design
    decisions, or a Markdown file."""
    if path.suffix == ".py":
        return [c.source for c in jupytext.read(path).cells if c.cell_type == "markdown"]
    if path.suffix == ".yaml":
        entries = yaml.safe_load(path.read_text())
        return [str(e[k]) for e in entries for k in ("title", "tried", "why")]
    return [path.read_text()]


@pytest.mark.parametrize("path", [*sorted((ROOT / "paper").glob("[0-9][0-9]_*.py")),
                                  *markdown_files(), ROOT / "docs" / "decisions.yaml"],
                         ids=lambda p: str(p.relative_to(ROOT)))  # fmt: skip
def test_no_number_typed_into_prose(path):
    typed = [n for text in prose_of(path) for n in typed_numbers(text)]
    assert not typed, f"numbers typed into the prose of {path.name}: {typed}"
