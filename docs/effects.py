"""The numbers the errata's entries quote (paper/errata.md): what each difference between the
printed paper and the derivation does to the results, computed from results/ when the site is
built, as substitutions (`docs.prose.substitutions` merges them). A scan the configuration
leaves out is said to be missing rather than failing the build (the site's test builds a small
configuration)."""

import math

import numpy as np
import pandas as pd

from docs.claims import extension_c
from docs.values import Results, number, parameter, span, with_error

SCAN_KEYS = ("tau_max", "rho", "c", "parameter", "value")
FIGURES_2_3 = ("figure4", "figure5", "figure6", "figure7", "sensitivity")
NOT_RUN = "not computed in this configuration"


def percent(value: float) -> str:
    return f"{100 * value:.2g} %".replace("-", "−")


def signed(value: float) -> str:
    return f"{value:+.2g}".replace("-", "−")


def percents(values, digits: int = 2) -> str:
    return f"{span(100 * values, lambda x: f'{x:.{digits}g}')} %"


def fraction(c: float) -> str:
    """A curvature of the figures' scans (multiples of 1/40) as the paper writes it, for math."""
    k = round(c * 40)
    if not math.isclose(c * 40, k, abs_tol=1e-9):
        return parameter(c)
    g = math.gcd(abs(k), 40) or 1
    return "0" if k == 0 else f"{k // g}/{40 // g}"


def paired(results: Results, name: str, variant: str) -> pd.DataFrame:
    """A Section 2.3 scan of the default and of ``variant``, row by row (``nu_F`` and
    ``nu_F_variant``)."""
    default, other = results.table(name), results.table(name, variant)
    keys = [k for k in SCAN_KEYS if k in default.columns and k in other.columns]
    return default.merge(other[[*keys, "nu_F"]], on=keys, suffixes=("", "_variant"))


def table1(results: Results) -> dict[str, str]:
    """``table1_mM_printed_{ratio,mu}``: Table 1's tension ratio and capstan μ from the printed
    mean; ``weight_*``: Table 1 read with the fabric's weight (table1_extended)."""
    subs = {}
    for _, row in results.table("table1").iterrows():
        mass = f"table1_m{row['applied_mass_g']:g}"
        ratio = row["printed_mean_g"] / row["applied_mass_g"]
        subs[f"{mass}_printed_ratio"] = number(ratio)
        subs[f"{mass}_printed_mu"] = number(math.log(ratio) / row["theta_rad"])
    extended = results.table("table1_extended")
    weighed = extended[extended["density_gsm"] > 0]
    over = -weighed["relative_change"]
    subs["weight_overestimate"] = percents(over)
    subs["weight_most_mass"] = parameter(weighed.loc[over.idxmax(), "applied_mass_g"])
    subs["weight_densities"] = span(weighed["density_gsm"], parameter)
    subs["weight_radii"] = span(100 * weighed["radius_m"], parameter)
    subs["weight_width"] = span(1000 * weighed["width_m"], parameter)
    return subs


def curvature_terms(config: dict) -> dict[str, str]:
    """``curvature_terms``: the largest |K| and |Γ²₂₁| over the profile
    φ = r₀ − 16c(x¹/l − ½)⁴ at the extreme curvatures of Figures 6–7 and at c = 1/8, which the
    printed tangential equations leave out (K = −φ''/(φψ₁⁴), Γ²₂₁ = φ'/φ, ψ₁² = 1 + φ'²);
    ``membrane_mu``: the membrane's Lamé μ = E/(2(1 + ν))."""
    if "membrane" not in config:
        return {}
    m = config["membrane"]
    scene = m["scene"]
    r0, ell = scene["r0"], scene["l"]
    cs = sorted({min(m["figure7"]["c_over_40"]) / 40, 1 / 8, max(m["figure6"]["c_over_40"]) / 40})
    s = np.linspace(0.0, 1.0, 4001) - 0.5
    parts = []
    for c in cs:
        phi, d1, d2 = r0 - 16 * c * s**4, -64 * c * s**3 / ell, -192 * c * s**2 / ell**2
        K, gamma = -d2 / (phi * (1 + d1**2) ** 2), d1 / phi
        parts.append(f"$c = {fraction(c)}$: {number(np.abs(K).max(), 3)} and "
                     f"{number(np.abs(gamma).max(), 3)}")  # fmt: skip
    return {"curvature_terms": "; ".join(parts),
            "membrane_mu": parameter(scene["E"] / (2 * (1 + scene["nu"])))}  # fmt: skip


def printed_variant(results: Results) -> dict[str, str]:
    """``printed_ratio_*``: ν_F(printed)/ν_F(derived) over Figures 6–7, at c = 0 (where only
    relation (10)'s √2 acts) and over 1/√2 (what the curvature terms add); ``root2_*``: the
    belt value divided by √2."""
    root2 = math.sqrt(2)
    belt = results.values()["baseline_nu_F_belt"]["value"]
    subs = {"one_over_root2": number(1 / root2), "belt_over_root2": number(belt / root2)}
    if "printed" not in results.variants():
        return subs | {k: NOT_RUN for k in ("printed_ratio_span", "printed_ratio_c0",
                                            "printed_curvature_span", "printed_ratio_low_at",
                                            "printed_ratio_high_at")}  # fmt: skip
    both = pd.concat([paired(results, n, "printed") for n in ("figure6", "figure7")])
    both = both.drop_duplicates(["tau_max", "c"]).reset_index(drop=True)
    ratio = both["nu_F_variant"] / both["nu_F"]
    at_c0 = ratio[np.isclose(both["c"], 0.0)]
    low, high = int(ratio.idxmin()), int(ratio.idxmax())

    def at(i):
        return f"$c = {fraction(both.loc[i, 'c'])}$, $\\tau_{{\\max}} = {both.loc[i, 'tau_max']:g}$"

    subs |= {
        "printed_ratio_span": span(ratio),
        "printed_ratio_c0": span(at_c0) if len(at_c0) else NOT_RUN,
        "printed_curvature_span": f"{percent(ratio.min() * root2 - 1)} to "
                                  f"{percent(ratio.max() * root2 - 1)}",
        "printed_ratio_low_at": at(low),
        "printed_ratio_high_at": at(high),
    }  # fmt: skip
    return subs


def law8_variant(results: Results) -> dict[str, str]:
    """``law8_minus_kinetic_NAME``: law (8)'s ν_F less the kinetic reading's over each Section
    2.3 scan; ``law8_always_higher``: whether law (8) is higher in every row."""
    if "law8" not in results.variants():
        return {f"law8_minus_kinetic_{n}": NOT_RUN for n in FIGURES_2_3} | {
            "law8_always_higher": NOT_RUN}  # fmt: skip
    subs, higher = {}, True
    for name in FIGURES_2_3:
        rows = paired(results, name, "law8")
        difference = rows["nu_F_variant"] - rows["nu_F"]
        higher &= bool((difference > 0).all())
        subs[f"law8_minus_kinetic_{name}"] = span(difference, signed)
    subs["law8_always_higher"] = "higher in every row" if higher else "not higher in every row"
    return subs


def membrane_claims(results: Results) -> dict[str, str]:
    """``figure6_fall``: ν_F over Figure 6's scan at its lowest τ_max, from c = 0 to its largest
    c; ``figure7_saddles``: ν_F(c < 0) − ν_F(0) over Figure 7."""
    f6 = results.table("figure6")
    tau = f6["tau_max"].min()
    scan = f6[f6["tau_max"] == tau].sort_values("c")
    first, last = scan.iloc[0], scan.iloc[-1]
    subs = {"figure6_fall": f"at $\\tau_{{\\max}} = {tau:g}$, {number(first['nu_F'])} at "
                            f"$c = {fraction(first['c'])}$ to {number(last['nu_F'])} at "
                            f"$c = {fraction(last['c'])}$"}  # fmt: skip
    f7 = results.table("figure7")
    changes = []
    for _, part in f7.groupby("tau_max"):
        at0 = part.loc[np.isclose(part["c"], 0.0), "nu_F"]
        if len(at0):
            changes += list(part.loc[part["c"] < 0, "nu_F"] - at0.iloc[0])
    subs["figure7_saddles"] = span(changes, signed) if changes else NOT_RUN
    extension = sorted(((extension_c(name), row) for name, row in results.values().items()
                        if name.startswith("extension_")), key=lambda item: -item[0])
    subs["extension_scan"] = ", ".join(
        f"{with_error(row['value'], row['error'])} at $c = {fraction(c)}$" for c, row in extension)
    subs["extension_tau_max"] = ", ".join(sorted({
        name.split("_tau")[1].split("_c")[0] for name in results.values()
        if name.startswith("extension_")})) or NOT_RUN  # fmt: skip
    return subs


def foundation_rows(results: Results) -> dict[str, str]:
    """Over Figures 8–10's scenes (Figure 10's are Figure 9's): ``limiting_fraction_span`` (of
    ω at limiting equilibrium), ``force_imbalance_span`` (the global balance's residual, of the
    edge forces), ``cycle_scenes`` (scenes with a frozen two-cycle) and
    ``multiplier_violation_max``."""
    tables = [results.table(n) for n in ("figure8", "figure9")]
    rows = pd.concat(tables)
    cycles = rows[rows["cycle_nodes"] > 0]
    return {
        "limiting_fraction_span": percents(rows["limiting_fraction"], 3),
        "force_imbalance_span": percents(rows["force_imbalance"]),
        "cycle_scenes": f"{len(cycles)} of the {len(rows)}",
        "multiplier_violation_max": (f"{cycles['multiplier_violation'].max():.1e}"
                                     if len(cycles) else "none"),
    }  # fmt: skip


READINGS = {"omega": "sums over ω̄ (the figures)", "whole_surface": "over all of r = a",
            "covariant_squares": "Σ(T³_i)², no metric of r = a",
            "limiting_printed": "the printed limiting rows"}  # fmt: skip
CLOSURES = {"derived_balance": "the derived balance", "eq10_sqrt2": "(10) with its √2",
            "own_compatibility": "its own compatibility"}  # fmt: skip
MEASURE_NAMES = {"total_displacement": "displacement", "total_shear": "shear",
                 "total_normal": "normal stress", "total_stress": "stress"}  # fmt: skip


def mark(flag) -> str:
    return "yes" if str(flag) == "True" else "no"


def table(rows: list[list[str]], head: list[str]) -> str:
    """A Markdown table (a block substitution: it stands alone in its paragraph)."""
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in rows])


def forensics_membrane(results: Results, config: dict) -> dict[str, str]:
    """``forensic_membrane_table``: per reading and closure, the paper's four criteria;
    ``forensic_membrane_reproducing``: those meeting all four; ``forensic_membrane_numerics``."""
    summary = results.table("forensics/membrane_summary")
    minima = [c for c in summary.columns if c.startswith("c_at_min_tau_")]
    taus = ", ".join(c.removeprefix("c_at_min_tau_").replace("_", ".") for c in minima)
    rows = [[f"`{r['candidate']}`", CLOSURES.get(r["closure"], r["closure"]),
             with_error(r["baseline_nu_F"], r["baseline_nu_F_error"]),
             with_error(r["rho0_nu_F"], r["rho0_nu_F_error"]),
             ", ".join(f"${fraction(r[c])}$" for c in minima),
             mark(r["minimum_near_1_8"]), mark(r["saddles_higher"]), mark(r["reproduces_paper"]),
             f"{r['gauge_spread']:.1e}", f"{r['max_abs_slack']:.1e}"]
            for _, r in summary.iterrows()]  # fmt: skip
    head = ["reading", "closure", "baseline ν_F", "ν_F as ϱ → 0",
            f"smallest ν_F at c (τ_max = {taus})", "minimum near 1/8", "saddles higher",
            "all four", "gauge spread", "largest slack"]  # fmt: skip
    good = summary[summary["reproduces_paper"].astype(str) == "True"]
    named = [f"`{r['candidate']}` with {CLOSURES.get(r['closure'], r['closure'])}"
             for _, r in good.iterrows()]  # fmt: skip
    numerics = config.get("forensics", {}).get("membrane", {}).get("numerics", {})
    grids = " → ".join(f"{a}×{b}" for a, b in numerics.get("grids", []))
    return {
        "forensic_membrane_table": table(rows, head),
        "forensic_membrane_reproducing": ", ".join(named) if named else "no reading",
        "forensic_membrane_numerics": (f"{grids}, refined where the error estimate exceeds "
                                       f"{numerics.get('target_error', 0):.0e}; errors "
                                       f"≤ {summary['max_nu_F_error'].max():.1e}").replace(
                                           "e-0", "e-"),
    }  # fmt: skip


def forensics_foundation(results: Results) -> dict[str, str]:
    """``forensic_foundation_table``: per reading and measure, the trend with thickness over
    Figure 9's scan; ``limiting_printed_change``: the largest relative change of a grid sum
    with the printed limiting rows."""
    summary = results.table("forensics/foundation_summary")
    # the paper's measures (the grid sums) under each reading and on the uniform grids; the
    # grid study's grids are the robustness rows (paper/errata.md, Figure 10's entry)
    kinds = summary["grid_kind"] if "grid_kind" in summary else pd.Series("", summary.index)
    summary = summary[summary["measure"].str.startswith("total_") & (kinds != "grid study")]
    rows = [[READINGS.get(r["reading"], r["reading"].replace("_", " ").replace("x", " × ")),
             r["grid"].replace("x", "×"),
             MEASURE_NAMES.get(r["measure"], r["measure"]),
             f"{number(r['value_thin'])} → {number(r['value_thick'])}",
             percent(r["change"]), r["trend"], mark(r["agrees"])]
            for _, r in summary.iterrows()]  # fmt: skip
    a0 = summary.iloc[0]
    head = ["reading", "grid", "measure", f"a₀ = {a0['a0_thin']:g} → {a0['a0_thick']:g}",
            "change", "trend", "as the paper"]  # fmt: skip
    scans = results.table("forensics/foundation")
    keys = ["a0", "measure"]
    both = scans[scans["reading"] == "omega"].merge(
        scans[scans["reading"] == "limiting_printed"], on=keys, suffixes=("", "_printed"))
    if len(both):
        moved = (both["value_printed"] / both["value"] - 1).abs()
        change = percent(moved.max())
    else:
        change = NOT_RUN
    return {"forensic_foundation_table": table(rows, head), "limiting_printed_change": change}


def effects(results: Results, config: dict) -> dict[str, str]:
    """Every substitution of the errata's entries."""
    subs = table1(results) | curvature_terms(config) | printed_variant(results)
    subs |= law8_variant(results) | membrane_claims(results) | foundation_rows(results)
    subs |= forensics_membrane(results, config) | forensics_foundation(results)
    return subs
