"""The workflow's results as the site reads them (``Results``, every table through the checked
reader `model.core.results.read_results_table`: a missing, non-finite or text value where the
table promises a number, or a truncated file, is a ParameterError naming the file, row and
column, and no page is built from it) and how the site writes a number (``number``,
``with_error``, ``span``)."""

import math
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from model.core.errors import ParameterError
from model.core.results import read_results_json, read_results_table


@dataclass
class Results:
    """The workflow's outputs in one results directory (default variant, or one of
    results/variants/<name>/), read once each."""

    root: Path
    _cache: dict = field(default_factory=dict, repr=False)

    def table(self, name: str, variant: str | None = None) -> pd.DataFrame:
        """results/[variants/<variant>/]<name>.csv, checked against its declared columns."""
        key = (name, variant)
        if key not in self._cache:
            folder = self.root / "variants" / variant if variant else self.root
            path = folder / f"{name}.csv"
            if not path.is_file():
                raise ParameterError(f"{path} is missing: run `snakemake --cores 2 {path}`")
            self._cache[key] = read_results_table(path, name)
        return self._cache[key]

    def has(self, name: str, variant: str | None = None) -> bool:
        folder = self.root / "variants" / variant if variant else self.root
        return (folder / f"{name}.csv").is_file()

    def values(self) -> dict[str, dict]:
        """results/values.json: every Section 2.3 number, keyed by name."""
        if "values.json" not in self._cache:
            path = self.root / "values.json"
            if not path.is_file():
                raise ParameterError(f"{path} is missing: run `snakemake --cores 2 {path}`")
            self._cache["values.json"] = read_results_json(path, "values")
        return self._cache["values.json"]

    def variants(self) -> list[str]:
        """The variants the workflow ran (results/variants/<name>/)."""
        folder = self.root / "variants"
        return sorted(p.name for p in folder.iterdir() if p.is_dir()) if folder.is_dir() else []


def number(value: float, digits: int = 4) -> str:
    """``value`` to ``digits`` significant figures (a true minus sign), fixed-point for
    magnitudes from 1e-4 to 1e5; a NaN or an infinity is refused (ParameterError), never
    printed."""
    if not math.isfinite(value):
        raise ParameterError(f"{value} reached the site as a number: a value computed from "
                             "results/ is not finite")  # fmt: skip
    if value == 0:
        return f"{value:g}"
    if 1e-4 <= abs(value) < 1e5:
        decimals = max(digits - 1 - math.floor(math.log10(abs(value))), 0)
        text = f"{value:.{decimals}f}"
    else:
        text = f"{value:.{digits - 1}e}"
    return text.replace("-", "−")


def with_error(value: float, error: float) -> str:
    """``value ± error``, the value to the decimal place of the error's second significant
    figure; an error below 1e-12 (a closed form) is left out; a negative or non-finite error
    is refused (ParameterError)."""
    if not (math.isfinite(error) and error >= 0):
        raise ParameterError(f"error estimate {error} of the value {value}: not a finite "
                             "non-negative number")  # fmt: skip
    if not error or error < 1e-12:
        return number(value, 7)
    decimals = max(1 - math.floor(math.log10(error)), 0)
    shown = f"{error:.{decimals}f}" if error >= 1e-3 else f"{error:.1e}"
    return f"{value:.{decimals}f} ± {shown}".replace("-", "−").replace("e−", "e-")


def parameter(value: float) -> str:
    """A scan parameter as the config gives it (shortest form)."""
    return f"{value:g}".replace("-", "−")


def span(values, fmt=number) -> str:
    """The range of ``values``, ``low to high`` (one value if they agree when formatted)."""
    low, high = fmt(min(values)), fmt(max(values))
    return low if low == high else f"{low} to {high}"

