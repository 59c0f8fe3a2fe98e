"""The site's "Design decisions" page, from docs/decisions.yaml: one entry per numerical-method
decision, with what was tried, the measurements recorded when it was made, and why it was or
was not adopted. The errata hold only where the printed paper and this reproduction differ;
how the reproduction computes belongs here."""

from pathlib import Path

import yaml

SOURCE = Path(__file__).with_name("decisions.yaml")
FIELDS = ("key", "title", "section", "adopted", "tried", "measured", "why")
MEASURED = ("measure", "result", "against", "how", "when")


def decisions(path: Path = SOURCE) -> list[dict]:
    """The entries of docs/decisions.yaml, each checked to have every field."""
    entries = yaml.safe_load(path.read_text())
    for entry in entries:
        missing = [f for f in FIELDS if f not in entry]
        if missing:
            raise ValueError(f"{path.name}: entry {entry.get('key')!r} lacks {missing}")
        for row in entry["measured"]:
            if set(row) != set(MEASURED):
                raise ValueError(f"{path.name}: {entry['key']}: a measurement needs exactly "
                                 f"{MEASURED}, not {sorted(row)}")  # fmt: skip
    return entries


def cell(value) -> str:
    return str(value).replace("|", "\\|") if value not in (None, "") else "—"


def entry_markdown(entry: dict) -> list[str]:
    verdict = "Adopted" if entry["adopted"] else "Measured, not adopted"
    section = entry["section"]
    where = f"Section {section}" if section[:1].isdigit() else f"the {section}"
    lines = [f"(decision-{entry['key']})=", f"## {entry['title']}", "",
             f"*{verdict}* ({where}).", "", f"**Tried.** {entry['tried'].strip()}", ""]
    if entry["measured"]:
        lines += ["| measured | result | against | how | when |", "|---|---|---|---|---|"]
        lines += ["| " + " | ".join(cell(row[k]) for k in MEASURED) + " |"
                  for row in entry["measured"]]  # fmt: skip
        lines.append("")
    return lines + [f"**Why.** {entry['why'].strip()}", ""]


def decisions_page(path: Path = SOURCE) -> str:
    """The page's Markdown."""
    entries = decisions(path)
    adopted = sum(bool(e["adopted"]) for e in entries)
    lines = ["(design)=", "# Design decisions", "",
             "How the reproduction computes, one decision per entry: what was tried, what was "
             "measured and why it was adopted or not. The measurements are recorded as they "
             "were made (the command, grid and repeats in *how*, the date in *when*); most "
             "compare code the pipeline no longer runs, so they are not recomputed from "
             "`results/`. What it runs today is measured on the "
             "[Performance](performance.md) page; where the printed paper and the "
             "reproduction differ is in the [errata](errata.md).", "",
             f"{len(entries)} decisions, {adopted} adopted and {len(entries) - adopted} "
             "measured and not adopted.", ""]  # fmt: skip
    for entry in entries:
        lines += entry_markdown(entry)
    return "\n".join(lines) + "\n"
