"""How Section 3.3's grid study is laid out in workflow jobs: which figures' studies share a
job. Pure functions of the configuration dictionary, with no numerical imports, because the
Snakefile calls them each time it is read.

The studies of two figures whose study scenes stand on the same foundation are one job: the
foundation's mode responses depend on the foundation alone (its a₀ and ``foundation.scene``'s
ν̄, a, L, ℓ; not on Ē or the shell, `model.foundation.responses.mode_responses`), so the second
figure's solves read the first's responses from the process's cache instead of solving them
again. In the paper's configuration Figure 8's study scene (Ē = 100) and Figure 9's (a₀ = 1/4)
share the foundation a₀ = 1/4.
"""

from __future__ import annotations

import json

# the scene entry each figure scans (`model.foundation.products.scenes`)
SCANNED = {"figure8": "E_bar", "figure9": "a0", "figure10": "a0"}
# the grid study's scene of each figure, by its place in the figure's scan: Figure 8's stiffest
# foundation (its last Ē); the two ends of the a₀ sweep that Figures 9 and 10 share, the thickest
# foundation for Figure 9 and the thinnest for Figure 10, whose solves the forensic study's
# trends with thickness read (`model.foundation.forensics`)
STUDY_SCENE = {"figure8": -1, "figure9": 0, "figure10": -1}


def study_foundation(foundation: dict, figure: str) -> tuple:
    """What the mode responses of ``figure``'s study scene depend on and may differ between
    figures: its a₀ (the figures' scenes are ``foundation.scene`` with the scanned entry
    replaced) and the figure's own numerics overrides (its grids)."""
    scanned = foundation[figure][SCANNED[figure]][STUDY_SCENE[figure]]
    a0 = scanned if SCANNED[figure] == "a0" else foundation["scene"]["a0"]
    return float(a0), json.dumps(foundation[figure].get("numerics", {}), sort_keys=True)


def grid_study_jobs(foundation: dict) -> list[list[str]]:
    """The figures of ``foundation.grid_study`` in its order, cut into jobs: a run of
    consecutive figures whose study scenes share the foundation (`study_foundation`) is one
    job (module docstring), so that the jobs' tables joined in order are the study's."""
    jobs: list[list[str]] = []
    for figure in foundation["grid_study"]:
        if jobs and study_foundation(foundation, jobs[-1][-1]) == study_foundation(
                foundation, figure):  # fmt: skip
            jobs[-1].append(figure)
        else:
            jobs.append([figure])
    return jobs


def job_name(figures: list[str]) -> str:
    """The name of a grid-study job (results/grid_study/<name>.csv): its figures, joined."""
    return "_".join(figures)
