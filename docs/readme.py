"""The README's table of headline verdicts, generated from the claims (docs/claims.py) judged on
the regression suite's reference copies of the results (tests/reference/), so that it needs no
run and a fresh clone's test holds it (tests/test_readme.py: the README's table must be what
this module writes).

    python -m docs.readme [--results tests/reference] [--readme README.md]

rewrites the table between the README's ``<!-- verdicts -->`` markers. The reference copies
hold the default reading only (no variant), so the table gives its verdict; the site's front
page gives every claim with its value, error estimate and the variants' verdicts.
"""

import json
import re
import sys
from pathlib import Path

from docs.claims import outcomes
from docs.values import Results
from model.core.command_line import Parser
from model.core.errors import ParameterError

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "tests" / "reference"
START, END = "<!-- verdicts -->", "<!-- /verdicts -->"
# the headline claims, in the README's order, with a short name for each
HEADLINES = {
    "table1_m10": "Table 1's printed mean for 10 g",
    "figure3": "the tension ratio rises with the mass (Figure 3)",
    "weight_overestimate": "the capstan μ overestimates (Table 1, conclusions)",
    "baseline": "the baseline ν_F (Section 2.3)",
    "capstan_limit": "the capstan value as ϱ → 0 (Figure 5)",
    "minimum": "a minimum of ν_F near c = 1/8 (Figure 6)",
    "saddles": "saddles give higher ν_F (Figure 7)",
    "printed_relation": "relation (10) as printed gives the paper's ν_F",
    "conclusion_i": "(i) a stiffer body, less displacement (Figure 8)",
    "conclusion_ii": "(ii) a stiffer body, more shear (Figure 8)",
    "conclusion_iii": "(iii) a thicker body, more displacement (Figure 9)",
    "conclusion_iv": "(iv) a thicker body, more shear (Figure 9)",
    "figure10_shear": "a thicker body, higher shear stresses (Figure 10)",
    "normal_stresses": "a thicker body, higher normal stresses (Figure 10)",
}


class Reference(Results):
    """The reference copies read as results/: values.json is the reference values.csv keyed by
    its first column, as the workflow's values_json rule writes it."""

    def values(self) -> dict[str, dict]:
        if "values.json" not in self._cache and not (self.root / "values.json").is_file():
            table = self.table("values")  # checked, as every table of results/
            self._cache["values.json"] = json.loads(
                table.set_index(table.columns[0]).to_json(orient="index"))
        return super().values()


def verdict_table(results: Results) -> str:
    """The headline claims with their verdicts, as a Markdown table."""
    judged = outcomes(results)
    missing = [key for key in HEADLINES if key not in judged]
    if missing:
        raise ParameterError(f"docs.readme.HEADLINES names claims docs/claims.py lacks: "
                             f"{missing}")  # fmt: skip
    rows = [f"| {name} | {judged[key][1].verdict} |" for key, name in HEADLINES.items()]
    return "\n".join(["| the paper's claim | verdict |", "|---|---|", *rows])


def block(results: Results) -> str:
    return f"{START}\n{verdict_table(results)}\n{END}"


def current_block(readme: str) -> str:
    """The README's verdicts block as it stands (ParameterError without the markers)."""
    match = re.search(re.escape(START) + ".*?" + re.escape(END), readme, re.S)
    if not match:
        raise ParameterError(f"README: no {START} … {END} block")
    return match.group(0)


def main(argv: list[str] | None = None) -> int:
    parser = Parser(prog="python -m docs.readme", description=__doc__)
    parser.add_argument("--results", default=str(REFERENCE))
    parser.add_argument("--readme", default=str(ROOT / "README.md"))
    args = parser.parse_args(argv)
    path = Path(args.readme)
    if not path.is_file():
        parser.error(f"--readme = {args.readme!r}: no such file")
    if not Path(args.results).is_dir():
        parser.error(f"--results = {args.results!r}: not a folder")
    text = path.read_text()
    old = parser.checked(current_block, text)
    path.write_text(text.replace(old, parser.checked(block, Reference(Path(args.results)))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
