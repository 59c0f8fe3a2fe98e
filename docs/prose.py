"""Every number the site's prose quotes, read from results/ when the site is built (as
showyourwork does for a paper's LaTeX): the pages write ``{{ name }}`` (MyST substitutions) and
type no number themselves. ``substitutions`` is the table of names."""

import math

from docs.claims import (
    MEASURES,
    MEMBRANE_SCANS,
    figure3_slope,
    figure_grid_changes,
    measure_name,
    outcomes,
)
from docs.effects import effects
from docs.values import Results, number, parameter, with_error


def substitutions(results: Results, config: dict) -> dict[str, str]:
    """Every named number of the site, formatted:

    - ``NAME`` (value ± error) and ``NAME_value`` for each row of values.json, e.g.
      ``baseline_nu_F``, ``extension_nu_F_tau1_5_c_5_40``;
    - ``table1_mM_{mean,printed,ratio,mu}`` for Table 1's applied mass M g;
    - ``figure3_{slope,sigmas,mu_bar}``: the rise of the tension ratio with the mass;
    - ``claim_KEY_{says,value,verdict}`` for each claim of the front page;
    - ``config_*``: the grids and gradings of the configuration the results were made with;
    - ``robust_*``: the signs of the trends with thickness on every grid (`robustness`);
    - the errata's effects of each difference (`docs.effects`).
    """
    subs = {}
    for name, row in results.values().items():
        subs[key(name)] = with_error(row["value"], row["error"])
        printed = row["method"] == "printed"  # the paper's value, as printed
        subs[f"{key(name)}_value"] = f"{row['value']:g}" if printed else number(row["value"])
    for _, row in results.table("table1").iterrows():
        mass = f"table1_m{row['applied_mass_g']:g}"
        subs[f"{mass}_mean"] = f"{row['mean_g']:g}"
        subs[f"{mass}_printed"] = f"{row['printed_mean_g']:g}"
        subs[f"{mass}_ratio"] = number(row["tension_ratio"])
        subs[f"{mass}_mu"] = number(row["mu_capstan"])
    slope, stderr = figure3_slope(results)
    f3 = results.table("figure3")
    subs["figure3_slope"] = with_error(slope * 1e3, stderr * 1e3)
    subs["figure3_sigmas"] = f"{slope / stderr:.1f}"
    subs["figure3_mu_bar"] = number(f3.loc[f3["kind"] == "capstan_fit", "mu_capstan"].iloc[0])
    for name, (claim, outcome) in outcomes(results).items():
        subs[f"claim_{name}_says"] = claim.says
        subs[f"claim_{name}_value"] = outcome.text()
        subs[f"claim_{name}_verdict"] = outcome.verdict
    subs.update(grid_study(results))
    subs.update(robustness(results))
    subs.update(membrane_errors(results))
    subs.update(config_numbers(config))
    subs.update(effects(results, config))
    return subs


def grid_study(results: Results) -> dict[str, str]:
    """``grid_MEASURE_SEQUENCE``: the largest relative change (in %) of a Section 3.3 measure
    when the figure grid is refined in one direction (theta, x, r, width), over the figures;
    ``grid_MEASURE``: the largest over the directions."""
    changes = figure_grid_changes(results)
    if changes is None:
        return {}
    subs = {}
    for column in (c for c in changes.columns if c.endswith("_change")):
        measure = column.removesuffix("_change")
        by_sequence = changes.groupby("sequence")[column].agg(lambda v: v.abs().max())
        for sequence, change in by_sequence.items():
            subs[f"grid_{measure}_{sequence}"] = f"{100 * change:.2g} %"
        subs[f"grid_{measure}"] = f"{100 * by_sequence.max():.2g} %"
    return subs


QUANTITY_NAMES = {"displacement": "displacement", "shear": "shear part",
                  "normal": "normal part", "stress": "total stress"}  # fmt: skip


def measure_words(column: str) -> str:
    """``the banded L² norm of the shear part`` (a resultant names its quantity itself)."""
    if column.endswith("_resultant"):
        return measure_name(column)
    quantity = next(q for q, columns in MEASURES.items() if column in columns)
    return f"{measure_name(column)} of the {QUANTITY_NAMES[quantity]}"


def listed(items: list[str]) -> str:
    if not items:
        return "none"
    return items[0] if len(items) == 1 else f"{'; '.join(items[:-1])}; and {items[-1]}"


def robustness(results: Results) -> dict[str, str]:
    """The signs of the trends with thickness over the grids of the forensic study
    (results/forensics/foundation_summary.csv: the figure grid, the grid study's grids, the
    uniform grids): ``robust_grids`` (how many), ``robust_rising`` / ``robust_falling`` (the
    measures that rise / fall with thickness on every grid), ``robust_none`` (those whose sign
    depends on the grid, each with its count), ``robust_MEASURE`` (one measure: "rises on 14
    of 14 grids"), and ``robust_MEASURE_figure`` (its change on the figure grid)."""
    if not results.has("forensics/foundation_summary"):
        return {}
    summary = results.table("forensics/foundation_summary")
    if "sign" not in summary.columns:
        return {}
    grids = summary[summary["grid_kind"] != "reading"]
    n = grids["reading"].nunique()
    subs, rising, falling, varying = {"robust_grids": str(n)}, [], [], []
    for column in (c for columns in MEASURES.values() for c in columns):
        part = grids[grids["measure"] == column]
        if not len(part):
            continue
        up, down = int((part["sign"] > 0).sum()), int((part["sign"] < 0).sum())
        figure = part[part["grid_kind"] == "figure grid"]["change"]
        if len(figure):
            subs[f"robust_{column}_figure"] = f"{100 * figure.iloc[0]:+.2g} %".replace("-", "−")
        if up == len(part):
            text = f"rises on all {n} grids"
            rising.append(measure_words(column))
        elif down == len(part):
            text = f"falls on all {n} grids"
            falling.append(measure_words(column))
        else:
            text = f"rises on {up} and falls on {down} of the {len(part)} grids"
            varying.append(f"{measure_words(column)} ({text})")
        subs[f"robust_{column}"] = text
    subs.update(robust_rising=listed(rising), robust_falling=listed(falling),
                robust_none=listed(varying))  # fmt: skip
    return subs


def membrane_errors(results: Results) -> dict[str, str]:
    """``errors_VARIANT``: the largest error estimate of ν_F over Figures 4–7 and the
    sensitivity scan, for the default (``errors_default``) and each variant."""
    subs = {}
    for variant in (None, *results.variants()):
        largest = max(results.table(n, variant)["nu_F_error"].max() for n in MEMBRANE_SCANS)
        subs[f"errors_{variant or 'default'}"] = f"{largest:.1e}"
    return subs


def config_numbers(config: dict) -> dict[str, str]:
    """The numerics of the configuration, as the prose quotes them."""
    subs = {}
    if "experiment" in config:
        theta = math.radians(config["experiment"]["contact_angle_deg"])
        subs["config_theta"] = f"{number(theta)} rad"
    if "membrane" in config:
        grids = config["membrane"]["numerics"]["grids"]
        subs["config_membrane_grids"] = " → ".join(f"{n1}×{n2}" for n1, n2 in grids)
        n1, n2 = config["membrane"]["paper_grid"]
        subs["config_paper_grid"] = f"{n1}×{n2}"
        subs["config_target_error"] = parameter(config["membrane"]["numerics"]["target_error"])
    if "foundation" in config:
        numerics = config["foundation"]["numerics"]
        x, r = numerics["foundation_stretch"]
        subs["config_stretch_x"], subs["config_stretch_r"] = parameter(x), parameter(r)
        subs["config_theta_width"] = parameter(numerics["theta_width"] or 0)
        subs["config_band_fraction"] = parameter(numerics["band_fraction"])
    return subs


def key(name: str) -> str:
    """A substitution name from a results name (letters, digits and underscores)."""
    return "".join(ch if ch.isalnum() else "_" for ch in name).strip("_")
