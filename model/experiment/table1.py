"""Section 2.1: the tensometer readings of Table 1 and the tension ratios of Figure 3.

The tension ratio of one reading is delta_tau = T_max / T_0 = F / (m g): the recorded
tension F (in gram-force, as Table 1 prints it) over the applied mass m. The capstan
equation (1) turns a ratio into a coefficient of friction mu = ln(delta_tau) / theta.
"""

import csv
import math
from decimal import Decimal
from pathlib import Path

import numpy as np
import pandas as pd

from model.core.config import data_file
from model.core.errors import ParameterError
from model.core.validation import require_finite
from model.experiment.capstan import capstan_mu, capstan_ratio

REPEATS = 5  # readings per applied mass in Table 1
COLUMNS = ("applied_mass_g", *(f"repeat_{k}" for k in range(1, REPEATS + 1)), "printed_mean_g")


def contact_angle(section: dict) -> float:
    """The contact angle theta in radians from the ``experiment`` config section."""
    degrees = require_finite("experiment.contact_angle_deg", section["contact_angle_deg"])
    return math.radians(degrees)


def load_raw_table(path: str | Path) -> pd.DataFrame:
    """Read Table 1's raw repeats: exactly the columns `COLUMNS` in that order, one row per
    applied mass, every reading a positive number (in g; the printed means are kept as text,
    so that their printed precision is known). ParameterError, naming the file, the line and
    the column, for anything else: a missing or extra column, a ragged row, no data row, a
    non-numeric or non-positive reading, a repeated applied mass, a reading that does not
    exceed its applied mass."""
    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"experiment.raw_data: no such file {path}")
    try:
        with open(path, newline="") as f:
            lines = [(n, row) for n, row in enumerate(csv.reader(f), start=1)
                     if row and not row[0].lstrip().startswith("#")]  # fmt: skip
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise ParameterError(f"experiment.raw_data: {path} cannot be read as CSV "
                             f"({type(err).__name__})") from None  # fmt: skip
    if not lines:
        raise ParameterError(f"{path}: no header line")
    (_, header), rows = lines[0], lines[1:]
    header = tuple(c.strip() for c in header)
    if header != COLUMNS:
        missing = [c for c in COLUMNS if c not in header]
        extra = [c for c in header if c not in COLUMNS]
        problem = "; ".join([f"missing column(s) {', '.join(missing)}"] * bool(missing)
                            + [f"extra column(s) {', '.join(extra)}"] * bool(extra)) \
            or f"columns in the order {', '.join(header)}"  # fmt: skip
        raise ParameterError(f"{path}: {problem}; expected {', '.join(COLUMNS)}")
    if not rows:
        raise ParameterError(f"{path}: a header and no data row")
    for n, row in rows:
        if len(row) != len(COLUMNS):
            raise ParameterError(f"{path}, line {n}: {len(row)} fields, the header has "
                                 f"{len(COLUMNS)}")  # fmt: skip
    raw = pd.DataFrame([[v.strip() for v in row] for _, row in rows], columns=COLUMNS,
                       dtype=object)  # fmt: skip
    for column in COLUMNS:
        values = pd.to_numeric(raw[column], errors="coerce").astype(float)
        bad = ~np.isfinite(values) | (values <= 0)
        if bad.any():
            i = int(np.flatnonzero(bad.to_numpy())[0])
            raise ParameterError(
                f"{path}, line {rows[i][0]}: {column} = {raw[column].iloc[i]!r} is not allowed: "
                "masses and tensions must be positive numbers (0, inf) g"
            )
        if column != "printed_mean_g":
            raw[column] = values
    if raw["applied_mass_g"].duplicated().any():
        raise ParameterError(f"{path}: applied_mass_g has repeated values")
    for column in repeat_columns(raw):  # T_max > T_0, as `model.experiment.rig` asks
        low = (raw[column] <= raw["applied_mass_g"]).to_numpy()
        if low.any():
            i = int(np.flatnonzero(low)[0])
            raise ParameterError(
                f"{path}, line {rows[i][0]}: {column} = {raw[column].iloc[i]:g} g does not "
                f"exceed applied_mass_g = {raw['applied_mass_g'].iloc[i]:g} g: friction raises "
                "the tension (the capstan coefficient would be negative)"
            )
    return raw


def repeat_columns(raw: pd.DataFrame) -> list[str]:
    """The columns holding repeat readings, in order."""
    return [c for c in raw.columns if c.startswith("repeat_")]


def agrees_at_printed_precision(value: float, printed: str) -> bool:
    """True if ``value`` rounds (half up) to ``printed`` at the number of decimals printed."""
    exponent = Decimal(printed).as_tuple().exponent
    rounded = Decimal(repr(value)).quantize(Decimal(1).scaleb(exponent), rounding="ROUND_HALF_UP")
    return rounded == Decimal(printed)


def readings(config: dict) -> tuple[pd.DataFrame, float, np.ndarray, np.ndarray]:
    """The raw table, theta (rad), the applied masses and the (mass x repeat) readings, from
    the ``experiment`` config section: what Table 1 and Figure 3 both start from."""
    section = config["experiment"]
    theta = contact_angle(section)
    raw = load_raw_table(data_file(section["raw_data"]))
    return raw, theta, raw["applied_mass_g"].to_numpy(), raw[repeat_columns(raw)].to_numpy()


def table1(config: dict) -> pd.DataFrame:
    """Table 1 recomputed from its raw repeats: one row per applied mass.

    Columns: the recomputed mean and its sample standard deviation, the printed mean and
    whether the recomputation agrees with it at the printed precision, the tension ratio of
    every repeat and of the mean, and the capstan coefficient of friction of the mean.
    """
    raw, theta, mass, tension = readings(config)
    out = pd.DataFrame({"applied_mass_g": mass, "n_repeats": tension.shape[1]})
    out["mean_g"] = tension.mean(axis=1)
    out["std_g"] = tension.std(axis=1, ddof=1)
    out["printed_mean_g"] = raw["printed_mean_g"].astype(float)
    pairs = zip(out["mean_g"], raw["printed_mean_g"], strict=True)
    out["mean_agrees_with_printed"] = [agrees_at_printed_precision(m, p) for m, p in pairs]
    for k in range(1, tension.shape[1] + 1):
        out[f"tension_ratio_repeat_{k}"] = tension[:, k - 1] / mass
    out["tension_ratio"] = out["mean_g"] / mass
    out["mu_capstan"] = capstan_mu(out["tension_ratio"].to_numpy(), theta)
    out["theta_rad"] = theta
    return out


def figure3_data(config: dict) -> pd.DataFrame:
    """Figure 3: the tension ratio of every repeat and of each mean, against applied mass.

    Rows of kind ``repeat`` and ``mean`` hold measured ratios and the coefficient of
    friction each implies through eq. (1); rows of kind ``capstan_fit`` hold the constant
    ratio exp(mu_bar theta) that eq. (1) predicts for one coefficient mu_bar fitted to all
    repeats (least squares in ln(delta_tau), i.e. the mean of ln(delta_tau) / theta).
    """
    _, theta, mass, tension = readings(config)
    ratios = tension / mass[:, None]
    mu_bar = float(np.mean(capstan_mu(ratios, theta)))
    frames = [
        pd.DataFrame(
            {
                "applied_mass_g": mass,
                "kind": "repeat",
                "repeat": k,
                "tension_ratio": ratios[:, k - 1],
            }
        )
        for k in range(1, ratios.shape[1] + 1)
    ]
    frames.append(
        pd.DataFrame(
            {"applied_mass_g": mass, "kind": "mean", "repeat": 0, "tension_ratio": ratios.mean(1)}
        )
    )
    frames.append(
        pd.DataFrame(
            {
                "applied_mass_g": mass,
                "kind": "capstan_fit",
                "repeat": 0,
                "tension_ratio": float(capstan_ratio(mu_bar, theta)),
            }
        )
    )
    out = pd.concat(frames, ignore_index=True)
    out["mu_capstan"] = capstan_mu(out["tension_ratio"].to_numpy(), theta)
    return out.sort_values(["applied_mass_g", "kind", "repeat"], ignore_index=True)
