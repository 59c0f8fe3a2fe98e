"""The paper's claims of Sections 2.1, 2.3, 3.3 and 4 (the conclusions), each judged against the
workflow's results.

A ``Claim`` quotes the paper briefly and links the figure, the notebook section and the errata
entry; its ``assess`` reads ``Results`` and returns an ``Outcome``: the reproduced value with
its error estimate and the verdict, one of "reproduced", "not reproduced", "reproduced only by
variant X" (or "not assessed" where the workflow computes nothing to hold the claim against).
A claim judged on several measures (Section 3.3) gets a verdict per measure: "reproduced by A
and B; not by C, whose grid error exceeds its change over the scan" (`per_measure`), a single
word only where every measure agrees. A claim of Figures 6–7 that neither the default nor a
variant reproduces reads "reproduced only by reading …" where a reading of the forensic study
reproduces the paper (`by_reading`). A printed number that the paper's own data contradict is
a "misprint in the paper". Every verdict is computed when the site is built, so it changes
when the results do.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from docs.values import Results, number, parameter, span, with_error
from figures.reading_names import closure_name, reading_phrase
from model.core.grid_error import at_figure_grid, grid_error

REPRODUCED, NOT_REPRODUCED, NOT_ASSESSED = "reproduced", "not reproduced", "not assessed"
MISPRINT = "misprint in the paper"  # a printed number that the paper's own data contradict
# "no significant change" (Section 2.3, sensitivity): the spread of ν_F over a parameter's
# scan stays below this fraction of the baseline ν_F. The paper quotes ν_F to three
# significant figures, i.e. to about 0.3 %; 1 % allows for its grid.
INSIGNIFICANT = 0.01
# "observed around c = 1/8": the minimum over the scan lies within one step of the paper's c.
NEAR_C = 1 / 40
SYMBOLS = {"nu": "ν", "E": "E", "V": "V"}
MEMBRANE_SCANS = ("figure4", "figure5", "figure6", "figure7", "sensitivity")


@dataclass(frozen=True)
class Outcome:
    value: str  # the reproduced value with its error estimate (default reading)
    verdict: str
    variants: tuple[tuple[str, str], ...] = ()  # (variant, its value) where it was run

    def text(self) -> str:
        """The value with the variants' values, as one line of prose."""
        notes = "; ".join(f"{v}: {text}" for v, text in self.variants)
        return f"{self.value} ({notes})" if notes else self.value


@dataclass(frozen=True)
class Claim:
    key: str  # the row's anchor and substitution name (claim_<key>)
    section: str
    says: str  # what the paper says, quoted briefly
    assess: Callable[[Results], Outcome]
    figure: str | None = None  # results/<figure>.png
    notebook: str | None = None  # "<notebook>#<label>"
    errata: str | None = None  # the errata page's heading anchor
    forensics: str | None = None  # results/forensics/<forensics>.png: the readings behind it


def by_variant(results: Results, check: Callable[[str | None], tuple[bool, str]]) -> Outcome:
    """Run ``check`` on the default results and on each variant's (law8, printed): the value
    is the default's (with the variants that differ), the verdict names the variants that
    reproduce the claim when the default does not."""
    ok, value = check(None)
    others = {v: check(v) for v in results.variants()}
    failing = [v for v, (good, _) in others.items() if not good]
    passing = [v for v, (good, _) in others.items() if good]
    variants = tuple((v, text) for v, (_, text) in others.items())
    if ok:
        verdict = f"{REPRODUCED} (not by {', '.join(failing)})" if failing else REPRODUCED
    elif passing:
        verdict = f"reproduced only by variant {', '.join(passing)}"
    else:
        verdict = NOT_REPRODUCED
    return Outcome(value, verdict, variants)


def trend(values) -> str:
    """'increases', 'decreases' or 'is not monotone' along a scan."""
    d = np.diff(np.asarray(values, float))
    if not len(d):
        return "has one point"
    return "increases" if (d > 0).all() else "decreases" if (d < 0).all() else "is not monotone"


# --- Section 2.1 --------------------------------------------------------------------------


def table1_mean(mass: float) -> Callable[[Results], Outcome]:
    def assess(results: Results) -> Outcome:
        t1 = results.table("table1")
        row = t1[t1["applied_mass_g"] == mass].iloc[0]
        stderr = row["std_g"] / math.sqrt(row["n_repeats"])
        value = (f"mean of the {int(row['n_repeats'])} printed readings "
                 f"{with_error(row['mean_g'], stderr)} g (standard error)")  # fmt: skip
        agrees = bool(row["mean_agrees_with_printed"])
        if not agrees:
            value += f", not the printed {row['printed_mean_g']:g} g"
        return Outcome(value, REPRODUCED if agrees else MISPRINT)

    return assess


def figure3_slope(results: Results) -> tuple[float, float]:
    """Least-squares slope (per g) of the per-repeat tension ratios against the applied mass,
    and its standard error."""
    f3 = results.table("figure3")
    repeats = f3[f3["kind"] == "repeat"]
    (slope, _), cov = np.polyfit(repeats["applied_mass_g"], repeats["tension_ratio"], 1, cov=True)
    return slope, math.sqrt(cov[0, 0])


def figure3_rise(results: Results) -> Outcome:
    slope, stderr = figure3_slope(results)
    means = results.table("figure3").query("kind == 'mean'")["tension_ratio"]
    value = (f"slope of δτ against m: {with_error(slope * 1e3, stderr * 1e3)} per kg "
             f"({slope / stderr:.1f} standard errors); the mean ratio {trend(means)}")  # fmt: skip
    return Outcome(value, REPRODUCED if slope > 2 * stderr else NOT_REPRODUCED)


def weight_overestimate(results: Results) -> Outcome:
    """Table 1 read by the belt equation with the fabric's weight (assumed densities and
    radii): the capstan μ overestimates ν_F where every relative change ν_F/μ − 1 < 0."""
    t = results.table("table1_extended")
    weighed = t[t["density_gsm"] > 0]
    change = -100 * weighed["relative_change"]
    value = (f"Table 1's μ above the belt ν_F by {span(change, lambda x: f'{x:.2g}')} % over "
             f"{span(weighed['density_gsm'], parameter)} g/m² and "
             f"{span(100 * weighed['radius_m'], parameter)} cm (assumed)")  # fmt: skip
    return Outcome(value, REPRODUCED if (change > 0).all() else NOT_REPRODUCED)


# --- Section 2.3 --------------------------------------------------------------------------


def nu_F(table: pd.DataFrame, **where) -> pd.Series:
    """The row of ``table`` where every column equals the given value (floats compared to
    1e-9)."""
    mask = np.ones(len(table), bool)
    for column, value in where.items():
        mask &= np.isclose(table[column].to_numpy(float), value, atol=1e-9)
    return table[mask].iloc[0]


def matches_printed(value: float, error: float, printed: float, printed_error: float) -> bool:
    """``value`` agrees with a printed value (its rounding ``printed_error``)."""
    return abs(value - printed) <= printed_error + error


def baseline(results: Results) -> Outcome:
    values = results.values()
    paper = values["baseline_nu_F_paper"]

    def check(variant):
        row = values["baseline_nu_F" + (f"_{variant}" if variant else "")]
        ok = matches_printed(row["value"], row["error"], paper["value"], paper["error"])
        return ok, with_error(row["value"], row["error"])

    outcome = by_variant(results, check)
    grid = values["baseline_nu_F_paper_grid"]
    return replace(outcome, value=f"{outcome.value}; on the paper's grid "
                                  f"{with_error(grid['value'], grid['error'])}")  # fmt: skip


def capstan_limit(results: Results) -> Outcome:
    values = results.values()
    capstan, paper = values["baseline_nu_F_capstan"]["value"], values["baseline_nu_F_paper"]
    tau = results.table("figure5")["tau_max"].min()

    def check(variant):
        row = nu_F(results.table("figure5", variant), rho=0.0, tau_max=tau)
        ok = abs(row["nu_F"] - capstan) <= row["nu_F_error"] + paper["error"]
        return ok, f"ν_F(ϱ = 0) = {with_error(row['nu_F'], row['nu_F_error'])}"

    outcome = by_variant(results, check)
    return replace(outcome, value=f"{outcome.value}; capstan {number(capstan, 6)} "
                                  f"(τ_max = {tau:g})")  # fmt: skip


def below_capstan(results: Results) -> Outcome:
    def check(variant):
        f4 = results.table("figure4", variant)
        gap = f4["nu_F_capstan"] - f4["nu_F"]
        ok = bool((gap > f4["nu_F_error"]).all())
        return ok, f"capstan − ν_F = {span(gap)} over τ_max = {span(f4['tau_max'], parameter)}"

    return by_variant(results, check)


def insignificant(results: Results) -> Outcome:
    base = results.values()["baseline_nu_F"]["value"]

    def check(variant):
        s = results.table("sensitivity", variant)
        spread = s.groupby("parameter")["nu_F"].agg(lambda v: v.max() - v.min()) / base
        error = s["nu_F_error"].max()
        text = ", ".join(f"{SYMBOLS.get(p, p)}: {100 * r:.2g} %" for p, r in spread.items())
        return bool((spread < INSIGNIFICANT).all()), f"spread/ν_F {text} (errors ≤ {error:.1e})"

    return by_variant(results, check)


def by_reading(results: Results, outcome: Outcome, criterion: str, detail) -> Outcome:
    """``outcome``, or where neither the default nor a variant reproduces the claim and the
    forensic study (results/forensics/membrane_summary.csv) has readings of the tangential
    operator that reproduce the paper (all four criteria of `model.membrane.forensics`, the
    claim's ``criterion`` among them): "reproduced only by reading …", the readings named in
    words (one whose name extends another's is left to the value), and per reading and closure
    ``detail(row)`` of its summary row."""
    if outcome.verdict != NOT_REPRODUCED or not results.has("forensics/membrane_summary"):
        return outcome
    summary = results.table("forensics/membrane_summary")
    good = summary[summary["reproduces_paper"] & summary[criterion]]
    if not len(good):
        return outcome
    phrases = [reading_phrase(r) for r in dict.fromkeys(good["candidate"])]
    shortest = [p for p in phrases if not any(p != q and p.startswith(q) for q in phrases)]
    readings = tuple((f"reading {reading_phrase(row['candidate'])}, "
                      f"{closure_name(row['closure'])}", detail(row))
                     for _, row in good.iterrows())  # fmt: skip
    verdict = f"{REPRODUCED} only by reading {names(shortest, 'or')}"
    return replace(outcome, verdict=verdict, variants=outcome.variants + readings)


def at_minimum(row: pd.Series) -> str:
    """Where a forensic summary row has its least ν_F, per τ_max."""
    columns = [c for c in row.index if c.startswith("c_at_min_tau_")]
    taus = ", ".join(c.removeprefix("c_at_min_tau_").replace("_", ".") for c in columns)
    return (f"smallest ν_F at c = {', '.join(parameter(row[c]) for c in columns)} "
            f"(τ_max = {taus})")  # fmt: skip


def minimum_near_eighth(results: Results) -> Outcome:
    def check(variant):
        f6 = results.table("figure6", variant)
        c_min = {tau: part.loc[part["nu_F"].idxmin(), "c"] for tau, part in f6.groupby("tau_max")}
        interior = all(f6["c"].min() < c < f6["c"].max() for c in c_min.values())
        ok = interior and all(abs(c - 1 / 8) <= NEAR_C + 1e-12 for c in c_min.values())
        if len(set(c_min.values())) == 1:
            where = f"c = {parameter(next(iter(c_min.values())))} for every τ_max"
        else:
            where = ", ".join(f"c = {parameter(c)} (τ_max = {tau:g})" for tau, c in c_min.items())
        return ok, (f"smallest ν_F at {where} of the scan c = {span(f6['c'], parameter)} "
                    f"(errors ≤ {f6['nu_F_error'].max():.1e})")  # fmt: skip

    return by_reading(results, by_variant(results, check), "minimum_near_1_8", at_minimum)


def saddles_higher(results: Results) -> Outcome:
    def check(variant):
        f7 = results.table("figure7", variant)
        differences = pd.concat([part.loc[part["c"] < 0, "nu_F"] - nu_F(part, c=0.0)["nu_F"]
                                 for _, part in f7.groupby("tau_max")])  # fmt: skip
        ok = bool((differences > 0).all())
        return ok, (f"ν_F(c < 0) − ν_F(c = 0) = {span(differences)} over every τ_max "
                    f"(errors ≤ {f7['nu_F_error'].max():.1e})")  # fmt: skip

    def detail(row):
        return ("ν_F above the cylinder's at every c < 0 and rising as c falls, beyond the "
                "errors, at every τ_max")

    return by_reading(results, by_variant(results, check), "saddles_higher", detail)


def no_maximum(results: Results) -> Outcome:
    values = results.values()
    rows = sorted(((name, row) for name, row in values.items() if name.startswith("extension_")),
                  key=lambda item: -extension_c(item[0]))  # fmt: skip
    cs = [extension_c(name) for name, _ in rows]
    nu = [row["value"] for _, row in rows]
    error = max(row["error"] for _, row in rows)
    value = (f"ν_F {trend(nu)} as c falls from {parameter(cs[0])} to {parameter(cs[-1])}: "
             f"{span(nu)} (errors ≤ {error:.1e})")  # fmt: skip
    return Outcome(value, REPRODUCED if trend(nu) == "increases" else NOT_REPRODUCED)


def extension_c(name: str) -> float:
    """c of a values.json row extension_nu_F_tau<τ>_c<k>/40."""
    k, over = name.rsplit("_c", 1)[1].split("/")
    return float(k) / float(over)


# --- printed equations (Sections 2.3, 3.3) --------------------------------------------------


def printed_relation(results: Results) -> Outcome:
    values = results.values()
    printed, paper = values["baseline_nu_F_printed"], values["baseline_nu_F_paper"]
    ok = matches_printed(printed["value"], printed["error"], paper["value"], paper["error"])
    value = ("baseline ν_F with the printed equations "
             f"{with_error(printed['value'], printed['error'])}")
    return Outcome(value, REPRODUCED if ok else NOT_REPRODUCED)


def printed_curvature_terms(results: Results) -> Outcome:
    if "printed" not in results.variants():
        return Outcome("the printed variant was not run", NOT_ASSESSED)
    ratios = pd.concat([
        results.table(name, "printed")["nu_F"] / results.table(name)["nu_F"]
        for name in ("figure6", "figure7")
    ])  # fmt: skip
    root2 = 1 / math.sqrt(2)
    value = (f"ν_F(printed) / ν_F(derived) = {span(ratios)} over Figures 6–7, against "
             f"{number(root2)} (1/√2) from relation (10) alone")  # fmt: skip
    ok = bool(np.allclose(ratios, 1.0, atol=0.01))
    return Outcome(value, REPRODUCED if ok else NOT_REPRODUCED)


def printed_limiting(results: Results) -> Outcome:
    del results  # the workflow runs the derived rows only
    return Outcome("the figures use the derived rows: with the printed rows the active-set "
                   "iteration does not converge (errata)", NOT_ASSESSED)  # fmt: skip


# --- Section 3.3 and the Conclusions --------------------------------------------------------

# the measures of a Section 3.3 quantity: the paper's grid sum, the L² norm over ω, the norm
# over ω less the edge band (which converges for the shear), the resultant force
MEASURES = {
    "displacement": ("total_displacement", "displacement_l2", "displacement_l2_band"),
    "shear": ("total_shear", "shear_l2", "shear_l2_band", "shear_resultant"),
    "normal": ("total_normal", "normal_l2", "normal_l2_band", "normal_resultant"),
    "stress": ("total_stress", "stress_l2", "stress_l2_band"),
}


def measure_name(column: str) -> str:
    """How a Section 3.3 column measures its quantity, as the verdicts name it."""
    if column.startswith("total_"):
        return "the paper's grid sum"
    if column.endswith("_resultant"):
        return f"the resultant {column.removesuffix('_resultant')} force"
    for suffix, name in (("_l2_band", "the banded L² norm"), ("_l2", "the L² norm")):
        if column.endswith(suffix):
            return name
    raise ValueError(column)


def study(results: Results) -> pd.DataFrame | None:
    """results/foundation_grid_study.csv, or None when the study is absent."""
    if not results.has("foundation_grid_study"):
        return None
    return results.table("foundation_grid_study")


def figure_grid_changes(results: Results) -> pd.DataFrame | None:
    """The grid study at each figure's own grid (`model.core.grid_error.at_figure_grid`):
    for every figure and refinement sequence, the relative change of each measure from the
    figure grid to the next finer one. None when the study is absent."""
    table = study(results)
    return None if table is None else at_figure_grid(table)


def robustness(results: Results) -> pd.Series | None:
    """Per measure, whether its trend with thickness has the same sign on every grid of the
    forensic study (results/forensics/foundation_summary.csv), or None when it is absent."""
    if not results.has("forensics/foundation_summary"):
        return None
    summary = results.table("forensics/foundation_summary")
    if "robust" not in summary.columns:
        return None
    grids = summary[summary["grid_kind"] != "reading"]
    return grids.groupby("measure")["robust"].all()


def trend_within(values, error: float | None, robust: bool | None = None) -> str:
    """`trend` of a measure with a relative grid ``error``: steps smaller than the error are
    not resolved, so 'increases' / 'decreases' when every resolved step goes the way of the
    change over the scan and that change is resolved: larger than the error, or ``robust``
    (its sign is the same on every grid of the forensic study, so the trend is the model's,
    whatever the error of the level); 'is flat within the grid error' when it is not
    resolved, else 'is not monotone'. Without an error, `trend`."""
    if error is None:
        return trend(values)
    v = np.asarray(values, float)
    steps = np.diff(v) / np.abs(v[:-1])
    up, down = (steps > error).any(), (steps < -error).any()
    change = v[-1] / v[0] - 1
    if not (robust or abs(change) > error):
        return "is flat within the grid error"
    if change > 0 and not down:
        return "increases"
    if change < 0 and not up:
        return "decreases"
    return "is not monotone"


def percent(fraction: float) -> str:
    """A signed relative change in %, two significant figures (``+6.4 %``, ``−0.80 %``)."""
    return ("+" if fraction > 0 else "") + number(100 * fraction, 2) + " %"


@dataclass(frozen=True)
class Measured:
    """One measure's trend along a scan: its column, the trend (`trend_within` its grid
    error), the change from the first to the last scene (relative), its grid error (relative;
    None: not studied) and whether its sign is the same on every grid of the forensic study
    (None: not studied)."""

    column: str
    trend: str
    change: float
    grid_error: float | None
    robust: bool | None

    def text(self) -> str:
        notes = [f"{percent(self.change)} over the scan"]
        if self.grid_error is not None:
            notes.append(f"grid error {100 * self.grid_error:.2g} %")
        if self.robust is not None:
            notes.append("the same sign on every grid" if self.robust
                         else "its sign changes with the grid")  # fmt: skip
        return f"{measure_name(self.column)} {self.trend} ({'; '.join(notes)})"

    @property
    def resolved(self) -> bool:
        """The change over the scan exceeds the grid error (or no grid error is known), or its
        sign is the same on every grid."""
        return bool(self.grid_error is None or abs(self.change) > self.grid_error
                    or self.robust)  # fmt: skip


def names(items: list[str], conjunction: str = "and") -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    return items[0] if len(items) == 1 else f"{', '.join(items[:-1])} {conjunction} {items[-1]}"


def per_measure(measured: list[Measured], expected: str) -> str:
    """The verdict on several measures: one word where every measure agrees, else which
    measures reproduce the trend and which do not (those whose grid error exceeds their
    change over the scan said so)."""
    passing = [m for m in measured if m.trend == expected]
    if len(passing) == len(measured):
        return REPRODUCED
    if not passing:
        return NOT_REPRODUCED
    contrary = [measure_name(m.column) for m in measured if m not in passing and m.resolved]
    unresolved = [measure_name(m.column) for m in measured
                  if m not in passing and not m.resolved]  # fmt: skip
    verdict = f"{REPRODUCED} by {names([measure_name(m.column) for m in passing])}; not by "
    if contrary:
        verdict += names(contrary, "or")
    if unresolved:
        whose = "whose grid error exceeds its" if len(unresolved) == 1 else \
            "whose grid errors exceed their"
        verdict += (", nor by " if contrary else "") + (
            f"{names(unresolved, 'or')}, {whose} change over the scan")
    return verdict


def scan_trend(figure: str, scan: str, quantity: str, expected: str, by_thickness: bool):
    """A conclusion "as <scan> increases, <quantity> <expected>", judged on each measure of
    the quantity (`per_measure`). ``by_thickness``: the scan is a₀, and the thickness a − a₀
    grows as a₀ falls."""

    def assess(results: Results) -> Outcome:
        table = results.table(figure).sort_values(scan)
        if by_thickness:
            table = table.iloc[::-1]  # thickness increasing
        robust = robustness(results) if by_thickness else None
        measured = []
        for column in MEASURES[quantity]:
            values, error = table[column], grid_error(study(results), figure, column)
            sign = None if robust is None or column not in robust.index else robust[column]
            sign = None if sign is None else bool(sign)
            measured.append(Measured(column, trend_within(values, error, sign),
                                     float(values.iloc[-1] / values.iloc[0] - 1), error,
                                     sign))  # fmt: skip
        value = "; ".join(m.text() for m in measured)
        return Outcome(value, per_measure(measured, expected))

    return assess


M1, M4, M5 = "01_capstan_experiment", "04_membrane_results", "05_foundation_results"
ERRATA_2_1, ERRATA_2_2 = "errata-table1", "errata-membrane-derivation"
ERRATA_2_3, ERRATA_3_2 = "errata-membrane-numerics", "errata-foundation-derivation"
ERRATA_3_3 = "errata-foundation-numerics"


def table1_claims(results: Results) -> list[Claim]:
    """One claim per applied mass of Table 1: its printed mean."""
    return [
        Claim(f"table1_m{row['applied_mass_g']:g}", "2.1",
              f"Table 1: mean {row['printed_mean_g']:g} g for m = {row['applied_mass_g']:g} g",
              table1_mean(row["applied_mass_g"]), "figure3", f"{M1}#table1", ERRATA_2_1)
        for _, row in results.table("table1").iterrows()
    ]  # fmt: skip


def foundation_claim(key: str, section: str, says: str, figure: str, quantity: str,
                     expected: str) -> Claim:
    """A Section 3.3 trend: Figure 8 scans Ē, Figures 9-10 the thickness (a₀ falling)."""
    scan, by_thickness = ("E_foundation", False) if figure == "figure8" else ("a0", True)
    return Claim(key, section, says, scan_trend(figure, scan, quantity, expected, by_thickness),
                 figure, f"{M5}#conclusions", ERRATA_3_3)


FIXED_CLAIMS = [
    Claim("figure3", "2.1", "“as the applied mass increases, the tension ratio increases also”",
          figure3_rise, "figure3", f"{M1}#figure3-rise", ERRATA_2_1),
    Claim("weight_overestimate", "4", "“Even a remarkably small mass density of the fabric … "
          "leads to the capstan model overestimating the actual coefficient of friction”, "
          "read on Table 1", weight_overestimate, "table1_extended", f"{M1}#table1-extended",
          ERRATA_2_1),
    Claim("baseline", "2.3", "“ν_F = 0.195 to three significant figures” (τ_max = 3/2, c = 0)",
          baseline, None, f"{M4}#values", ERRATA_2_3),
    Claim("capstan_limit", "2.3", "“As ρ → 0 the coefficient of friction obtained from "
          "Equation (1), e.g., (2/π) ln(3/2) = 0.258…, is attained” (Figure 5)",
          capstan_limit, "figure5", f"{M4}#belt", ERRATA_2_3),
    Claim("below_capstan", "2.3", "Figure 4: “the numerical code produces consistently lower "
          "values” than the capstan equation", below_capstan, "figure4", f"{M4}#figures-4-7",
          ERRATA_2_3),
    Claim("insignificant", "2.3", "“Varying Poisson's ratio ν, the Young's modulus E and the "
          "speed of the membrane V do not lead to any significant changes”", insignificant,
          "sensitivity", f"{M4}#figures-4-7", ERRATA_2_3),
    Claim("minimum", "2.3", "Figure 6: “there exists an optimum value of c, where the "
          "coefficient of friction is at a minimum … observed around c = 1/8”",
          minimum_near_eighth, "figure6", f"{M4}#figures-4-7", ERRATA_2_3, "membrane"),
    Claim("saddles", "2.3", "Figure 7: “saddle-type contact regions lead to significantly "
          "higher values of ν_F than for the zero-curvature case”", saddles_higher, "figure7",
          f"{M4}#figures-4-7", ERRATA_2_3, "membrane"),
    Claim("no_maximum", "2.3", "“Extending that range yet further to c = −0.02 (not shown) "
          "suggests that no maximum … is attained” (read as c = −0.2)", no_maximum, None,
          f"{M4}#values", ERRATA_2_3),
    foundation_claim("conclusion_i", "3.3, 4", "(i) “as the Young's modulus of the elastic body "
                     "increases, the magnitude of the displacement of the body surface "
                     "decreases” (Figure 8)", "figure8", "displacement", "decreases"),
    foundation_claim("conclusion_ii", "3.3, 4", "(ii) “as the Young's modulus of the elastic "
                     "body increases, the magnitude of the tangential shear stresses … "
                     "increases” (Figure 8)", "figure8", "shear", "increases"),
    foundation_claim("conclusion_iii", "3.3, 4", "(iii) “as the thickness of the elastic body "
                     "increases, the magnitude of the surface displacements of the body "
                     "increases” (Figure 9)", "figure9", "displacement", "increases"),
    foundation_claim("conclusion_iv", "3.3, 4", "(iv) as the thickness increases, the surface "
                     "shear increases: “both the total displacement and the shearing stress on "
                     "the surface of the body increases” (Figure 9)", "figure9", "shear",
                     "increases"),
    foundation_claim("figure10", "3.3", "Figure 10: the total surface stress (shear and "
                     "normal) rises with the thickness", "figure10", "stress", "increases"),
    foundation_claim("figure10_shear", "3.3", "Figure 10: “not only does a thicker foundation "
                     "experience higher shear stresses …”", "figure10", "shear", "increases"),
    foundation_claim("normal_stresses", "3.3", "“… but increasingly higher normal stresses” "
                     "(Figure 10)", "figure10", "normal", "increases"),
    Claim("printed_relation", "2.3", "Integral relation (10) as printed, with √2 ν_F in the "
          "friction term, gives the paper's ν_F", printed_relation, None, f"{M4}#values",
          ERRATA_2_2),
    Claim("printed_equations", "2.3", "The tangential equations and ∇₂u² as printed (no "
          "curvature term μKu^β) with (10) as printed", printed_curvature_terms, "figure7",
          f"{M4}#variants", ERRATA_2_2),
    Claim("printed_limiting", "3.3", "The limiting-equilibrium equations as printed in "
          "Section 3.3", printed_limiting, None, f"{M5}#figures-8-10", ERRATA_3_2),
]  # fmt: skip


def claims(results: Results) -> list[Claim]:
    """Every claim of the front page, in paper order."""
    return table1_claims(results) + FIXED_CLAIMS


def outcomes(results: Results) -> dict[str, tuple[Claim, Outcome]]:
    """Each claim (by key) with its outcome on ``results``."""
    return {c.key: (c, c.assess(results)) for c in claims(results)}
