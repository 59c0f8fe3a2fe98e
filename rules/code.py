"""The project code each rule imports, listed as its input (Snakemake does not track imports):
read by the rules files and by tests/test_layout.py, which checks that every list covers what
its job actually imports."""

from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parent.parent


def package_code(package: str) -> list[str]:
    """Every Python source file of a project package (relative to the repository)."""
    return sorted(str(p.relative_to(ROOT)) for p in (ROOT / package).rglob("*.py"))


CLI = ["model/__init__.py", "model/__main__.py", "model/generated/__init__.py",
       "model/generated/stencils.py", *package_code("model/core")]
SECTION_CODE = {
    "experiment": [*CLI, *package_code("model/experiment")],
    "membrane": [
        *CLI,
        *package_code("model/membrane"),
        *[f"model/generated/{m}.py" for m in (
            "belt", "elastic_moduli", "membrane_derived_regularised",
            "membrane_printed_regularised", "membrane_derived_kinetic",
            "membrane_printed_kinetic")],
    ],  # fmt: skip
    "foundation": [
        *CLI,
        *package_code("model/foundation"),
        *[f"model/generated/{m}.py" for m in (
            "elastic_moduli", "foundation", "shell_bonded_derived", "shell_limiting_derived",
            "shell_limiting_printed")],
    ],  # fmt: skip
}


SECTION_CODE["experiment_extended"] = sorted({*SECTION_CODE["experiment"],
                                              *SECTION_CODE["membrane"]})  # fmt: skip
SECTION_CODE["forensics_membrane"] = sorted({
    *SECTION_CODE["membrane"], "model/core/parallel.py",
    *[f"model/generated/membrane_{m}_kinetic.py" for m in (
        "no_curvature", "hodge", "componentwise_lb", "componentwise_lb_lower", "typo_only")],
})  # fmt: skip
SECTION_CODE["forensics_foundation"] = sorted({*SECTION_CODE["foundation"],
                                               "model/core/parallel.py"})  # fmt: skip


# the model's input checks, the results' declared columns and the argument parser
# (`model.core.files`, `model.core.results`, `model.core.columns`, `model.core.command_line`),
# imported by the figure scripts, the notebook runner and the site's build
INPUT_CHECKS = ["model/__init__.py", "model/core/__init__.py", "model/core/columns.py",
                "model/core/command_line.py", "model/core/errors.py", "model/core/files.py",
                "model/core/results.py"]  # fmt: skip


# what a figure script imports besides the shared drawing module and the input checks
FIGURE_IMPORTS = {"figure10": ["figures/figure9.py"],
                  "forensics_membrane": ["figures/reading_names.py"]}  # fmt: skip


def figure_code(name: str) -> list[str]:
    """A figure script, the shared drawing module (with the grid errors it draws), the input
    checks and the script's own further imports."""
    return [f"figures/{name}.py", "figures/common.py", "model/core/grid_error.py",
            *INPUT_CHECKS, *FIGURE_IMPORTS.get(name, [])]  # fmt: skip


class Drawing(NamedTuple):
    """How rule figure draws results/<job>.csv: the script figures/<script>.py, the report's
    section, the data job whose configuration (results/config/<config>.json) holds the
    scene the title states (None: a figure without a scene), and further tables the script
    reads ((keyword, path) pairs, given as ``--table keyword=path``)."""

    script: str
    section: str
    config: str | None
    tables: tuple[tuple[str, str], ...] = ()
