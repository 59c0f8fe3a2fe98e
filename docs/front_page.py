"""The front page's table: one row per claim, with what the paper says, the reproduced value,
the verdict, and links to the figure, the notebook section, the errata entry and the forensic
figure; and the tally of the verdicts above it."""

from collections import Counter
from html import escape

from docs.claims import MISPRINT, NOT_ASSESSED, NOT_REPRODUCED, REPRODUCED, outcomes
from docs.values import Results

# the kinds of verdict, in the tally's order: (CSS class, how the tally names it)
KINDS = {
    "verdict-reproduced": REPRODUCED,
    "verdict-partly": "reproduced in part (by some measures, a variant or a reading only)",
    "verdict-not": NOT_REPRODUCED,
    "verdict-misprint": MISPRINT,
    "verdict-unassessed": NOT_ASSESSED,
}


def verdict_class(verdict: str) -> str:
    """A CSS class per kind of verdict."""
    if verdict == REPRODUCED:
        return "verdict-reproduced"
    if verdict.startswith(REPRODUCED):  # "(not by …)", "only by …", "by A; not by B"
        return "verdict-partly"
    return {NOT_REPRODUCED: "verdict-not", MISPRINT: "verdict-misprint",
            NOT_ASSESSED: "verdict-unassessed"}[verdict]  # fmt: skip


def links(claim) -> str:
    parts = []
    if claim.figure:
        parts.append(f'<a href="figures/{claim.figure}.png">figure</a>')
    if claim.notebook:
        page, label = claim.notebook.split("#")
        parts.append(f'<a href="{page}.html#{label}">notebook</a>')
    if claim.errata:
        parts.append(f'<a href="errata.html#{claim.errata}">errata</a>')
    if claim.forensics:
        parts.append(f'<a href="figures/forensics/{claim.forensics}.png">forensic figure</a>')
    return " · ".join(parts)


def value_cell(outcome) -> str:
    """The default reading's value, then each variant's on a line of its own."""
    lines = [escape(outcome.value)]
    lines += [f'<span class="variant">{escape(v)}: {escape(text)}</span>'
              for v, text in outcome.variants]  # fmt: skip
    return "<br>".join(lines)


def claims_table(results: Results) -> str:
    """The claims as an HTML table."""
    rows = []
    for key, (claim, outcome) in outcomes(results).items():
        rows.append(
            f'<tr id="claim-{key}"><td>{escape(claim.says)} <span class="section">'
            f"(Section {escape(claim.section)})</span></td><td>{value_cell(outcome)}</td>"
            f'<td class="{verdict_class(outcome.verdict)}">{escape(outcome.verdict)}</td>'
            f"<td>{links(claim)}</td></tr>"
        )
    head = ("<tr><th>what the paper says</th><th>reproduced (error estimate)</th>"
            "<th>verdict</th><th>see</th></tr>")  # fmt: skip
    return (f'<table class="claims">\n<thead>{head}</thead>\n<tbody>\n' + "\n".join(rows)
            + "\n</tbody>\n</table>")  # fmt: skip


def tally(results: Results) -> dict[str, int]:
    """How many claims have each kind of verdict (`KINDS`; kinds without one left out)."""
    counts = Counter(verdict_class(o.verdict) for _, o in outcomes(results).values())
    return {kind: counts[kind] for kind in KINDS if counts[kind]}


def tally_html(results: Results) -> str:
    """The tally as one line of HTML: "Of the N claims of the paper: …"."""
    counts = tally(results)
    parts = [f'<span class="{kind}">{n} {escape(KINDS[kind])}</span>'
             for kind, n in counts.items()]  # fmt: skip
    return (f'<p class="tally" id="claims-tally">Of the {sum(counts.values())} claims below: '
            + ", ".join(parts) + ".</p>")  # fmt: skip
