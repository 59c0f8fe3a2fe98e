"""Section 2.1 read through Section 2.3: the coefficient of friction a rig measurement implies.

Three readings of one measurement (`model.experiment.rig.Measurement`, SI units), each giving
ν_F per T_max repeat:

- ``capstan``: eq. (1), ν_F = ln(T_max/T_0)/θ;
- ``belt``: the belt equation of Section 2 (`model.membrane.belt`) over the arc θ,
  dT/dx² = ν_F (T + β cos x² − β Fr²) − β sin x², T(−π/2) = 1, T(−π/2 + θ) = T_max/T_0, in
  the non-dimensional form of `model.experiment.rig` (β = ϱ_A g r_0 w/T_0, Fr = V/√(g r_0)). At
  ϱ_A = 0 it is dT/dθ = ν_F T, the capstan equation, and is answered by eq. (1) itself;
- ``membrane``: the 2-D membrane model of Section 2.3 on the surface φ = r_0 − 16c(x¹/l − ½)⁴,
  l = w, by `model.membrane.grid_sequence.nu_F_estimate` (the belt equation at c = 0 unless
  asked for the 2-D solve), with its Richardson error. The fabric's E and ν are not measured: the
  configuration's ``membrane.scene`` values are assumed (Section 2.3 finds ν_F insensitive to
  them), with its gravity g_s (ϱ = β/g_s, V = Fr √g_s).

Each method reports the mean of the repeats' ν_F, its standard error, and a percentile
bootstrap interval of the mean (one seeded set of resamples of the repeats, shared by the
methods). Table 1's μ is eq. (1) on the mean reading instead: 1e-4 to 5e-4 above the mean of
the repeats' μ for its four masses.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from model.core import resources
from model.core.errors import ParameterError
from model.experiment.capstan import capstan_mu
from model.experiment.rig import G_N, Measurement
from model.membrane.admissibility import admit_belt
from model.membrane.belt import XTOL, belt_nu_F
from model.membrane.grid_sequence import Plan, nu_F_estimate
from model.membrane.scene import Scene

METHODS = ("capstan", "belt", "membrane")


@dataclass(frozen=True)
class Estimate:
    """ν_F of one method: per reading (with its numerical error), their mean, standard error
    and bootstrap interval (None with one reading), and the time the readings took."""

    method: str
    values: tuple[float, ...]
    errors: tuple[float, ...]
    mean: float
    se: float | None
    interval: tuple[float, float] | None
    seconds: float

    def as_dict(self) -> dict:
        return {"nu_F": self.mean, "se": self.se,
                "ci_low": None if self.interval is None else self.interval[0],
                "ci_high": None if self.interval is None else self.interval[1],
                "n": len(self.values), "values": list(self.values),
                "errors": list(self.errors), "seconds": self.seconds}  # fmt: skip


def capstan_values(m: Measurement) -> tuple[np.ndarray, np.ndarray]:
    """ν_F = ln(T_max/T_0)/θ per reading (eq. (1)); exact."""
    return capstan_mu(m.ratio, m.arc), np.zeros(len(m.tmax))


def belt_values(m: Measurement) -> tuple[np.ndarray, np.ndarray]:
    """ν_F of the belt equation per reading, in units with g = 1 (ϱ = β, V = Fr), each checked
    as the membrane model's answers are (`admit_belt`: ν_F > 0 and the strip pressing on the
    cylinder along the whole arc); ϱ_A = 0 is the capstan equation (1). Errors: the
    root-find's tolerance."""
    if m.density == 0:
        return capstan_values(m)
    values = []
    for k, t in enumerate(m.ratio):
        nu_F = belt_nu_F(t, 1.0, 1.0, m.beta, 1.0, m.froude, arc=m.arc)
        admit_belt(Scene(**m.scene_parameters(k, 1.0)).check(), nu_F,
                   f"belt equation, T_max reading {k + 1}")
        values.append(nu_F)
    return np.array(values), np.full(len(values), XTOL)


def scene(m: Measurement, k: int, material: dict) -> Scene:
    """The membrane Scene of reading ``k``: E, ν and g of ``material`` (membrane.scene)."""
    return Scene(E=material["E"], nu=material["nu"],
                 **m.scene_parameters(k, material["g"])).check()  # fmt: skip


def chart_values(m: Measurement, material: dict, chart_dir: Path) -> tuple[np.ndarray,
                                                                          np.ndarray]:
    """ν_F of the membrane model per reading, interpolated on the precomputed chart of
    ``chart_dir`` (results/chart/, `model.membrane.chart`) instead of solved: ν_F =
    (ν_F/μ_capstan)(R, β, c/r_0) · ln(R)/θ. Its error: the chart's stated error of ν_F, plus
    the belt equation's change of ν_F between the chart's inertia ϱV²/τ_0 (``material``'s V
    and g) and the measurement's β Fr² (the chart is built at one speed). The chart holds one
    width l and one E, ν: ParameterError unless l = w/r_0 is ``material``'s l."""
    from model.membrane.chart import Chart, interpolate, mu_capstan, read, read_errors
    from model.membrane.job_layout import arc_name

    arc_deg = math.degrees(m.arc)
    path = chart_dir / f"arc{arc_name(arc_deg)}.csv"
    errors_path = chart_dir / "interpolation_error.csv"
    if not (path.is_file() and errors_path.is_file()):
        raise ParameterError(f"--chart: {path} or {errors_path} is missing: add {arc_deg:g} to "
                             "chart.arcs_deg and run `snakemake --cores 2 chart`")
    if not math.isclose(m.width / m.r0, material["l"], rel_tol=1e-9):
        raise ParameterError(f"--width/--radius: w/r0 = {m.width / m.r0:.6g} but the chart is "
                             f"for l = {material['l']:g} (membrane.scene.l); leave out --chart "
                             "for the 2-D solve")  # fmt: skip
    stated = read_errors(errors_path, "--chart")
    stated = stated[np.isclose(stated["arc_deg"].astype(float), arc_deg)]
    if stated.empty:
        raise ParameterError(f"--chart: {errors_path} states no error for arc {arc_deg:g}: "
                             "rerun `snakemake --cores 2 chart`")
    nodes = read(path, "--chart")
    check_belt_nodes(nodes, material, f"--chart = {str(path)!r}")
    chart = Chart(nodes, float(stated["stated_error_nu_F"].iloc[0]))
    chart_speed = material["V"] / math.sqrt(material["g"])  # the chart's Froude number
    values, errors = [], []
    for R in m.ratio:
        correction, _ = interpolate(chart, float(R), m.beta, m.c / m.r0)
        speed_effect = abs(belt_nu_F(R, 1.0, 1.0, m.beta, 1.0, m.froude, arc=m.arc)
                           - belt_nu_F(R, 1.0, 1.0, m.beta, 1.0, chart_speed, arc=m.arc))
        values.append(correction * mu_capstan(float(R), chart.arc_deg))
        errors.append(chart.stated_error_nu_F + speed_effect)
    return np.array(values), np.array(errors)


BELT_AGREES = 1e-9  # a c = 0 node against the belt equation solved again (Brent to 1e-14)


def check_belt_nodes(nodes, material: dict, where: str) -> None:
    """ParameterError naming the first result node at c = 0 of the chart ``nodes`` whose ν_F
    is not the belt equation's for the chart's scene (τ₀ = r₀ = 1, ϱ = β/g, E, ν, V, g of
    ``material``, `model.membrane.chart.chart_scene`): the chart was edited, or made with
    another configuration than ``--config``."""
    for i, row in enumerate(nodes.itertuples(index=False), start=1):
        if row.status != "result" or float(row.c) != 0:
            continue
        belt = belt_nu_F(float(row.ratio), 1.0, 1.0, float(row.beta) / material["g"],
                         material["g"], material["V"], arc=math.radians(float(row.arc_deg)))
        if abs(float(row.nu_F) - belt) > BELT_AGREES + 10 * float(row.nu_F_error):
            raise ParameterError(f"{where}: row {i} (node {row.node}), column 'nu_F': "
                                 f"{row.nu_F} at c = 0, but the belt equation gives "
                                 f"{belt!r} for membrane.scene of --config: the chart was "
                                 "edited or made with another configuration")  # fmt: skip


def membrane_values(m: Measurement, material: dict, plan: Plan,
                    force_2d: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """ν_F of the membrane model per reading, each distinct T_max/T_0 solved once, seeded by
    the previous one's solution; ``force_2d``: the 2-D solve at c = 0 too, not the belt
    equation it reduces to."""
    if force_2d:
        plan = replace(plan, belt_at_c0=False)
    solved, seeds = {}, ()
    for k, ratio in enumerate(m.ratio):
        if ratio not in solved:
            solved[ratio] = nu_F_estimate(scene(m, k, material), plan, seeds)
            seeds = solved[ratio].solutions
    results = [solved[ratio] for ratio in m.ratio]
    return np.array([r.value for r in results]), np.array([r.error for r in results])


def standard_error(values) -> float | None:
    """s/√n of the readings (None for one reading)."""
    values = np.asarray(values, dtype=float)
    return float(values.std(ddof=1) / math.sqrt(len(values))) if len(values) > 1 else None


MAX_RESAMPLES = 10**7  # a percentile interval settles long before (2000 by default)


def resample(n: int, resamples: int, seed: int) -> np.ndarray:
    """Indices (resamples × n) of bootstrap resamples of n repeats, from ``seed``;
    ParameterError for more than `MAX_RESAMPLES` or more than the memory available
    (`model.core.resources`)."""
    if not 1 <= resamples <= MAX_RESAMPLES:
        raise ParameterError(f"--resamples = {resamples}: must be in 1 ... {MAX_RESAMPLES:.0e} "
                             "(a percentile interval settles long before)")  # fmt: skip
    resources.require(f"--resamples = {resamples} of {n} repeats",
                      resources.bootstrap_bytes(resamples, n))
    return np.random.default_rng(seed).integers(0, n, size=(resamples, n))


def summarise(method: str, values, errors, indices, level: float, seconds: float) -> Estimate:
    """Mean, standard error and the ``level`` percentile interval of the bootstrap means."""
    values = np.asarray(values, dtype=float)
    interval = None
    if len(values) > 1:
        means = values[indices].mean(axis=1)
        tail = 100 * (1 - level) / 2
        interval = tuple(float(q) for q in np.percentile(means, [tail, 100 - tail]))
    return Estimate(method, tuple(map(float, values)), tuple(map(float, errors)),
                    float(values.mean()), standard_error(values), interval, seconds)


def infer(m: Measurement, methods=("capstan", "belt"), material: dict | None = None,
          plan: Plan | None = None, force_2d: bool = False, level: float = 0.95,
          resamples: int = 2000, seed: int = 0,
          chart_dir: Path | None = None) -> dict[str, Estimate]:
    """ν_F of measurement ``m`` by each of ``methods`` (`METHODS`); ``material`` (E, ν, g of
    membrane.scene) and ``plan`` (`model.membrane.grid_sequence.plan_from`) for ``membrane``,
    interpolated on the chart of ``chart_dir`` if given (`chart_values`), else solved."""
    m = m.check()
    readings = {"capstan": lambda: capstan_values(m), "belt": lambda: belt_values(m),
                "membrane": (lambda: chart_values(m, material, chart_dir)) if chart_dir
                else (lambda: membrane_values(m, material, plan, force_2d))}
    unknown = [k for k in methods if k not in METHODS]
    if unknown:
        raise ParameterError(f"methods {unknown} not among {METHODS}")
    if "membrane" in methods and (material is None or plan is None):
        raise ParameterError("the membrane method needs the material and the plan")
    indices = resample(len(m.tmax), resamples, seed)
    out = {}
    for method in methods:
        start = time.perf_counter()
        values, errors = readings[method]()
        out[method] = summarise(method, values, errors, indices, level,
                                time.perf_counter() - start)
    return out


def nondimensional(m: Measurement) -> dict:
    """The non-dimensional parameters of ``m`` (`model.experiment.rig`)."""
    return {"tau_max": [float(t) for t in m.ratio], "beta": m.beta, "froude": m.froude,
            "inertia": m.beta * m.froude**2, "l": m.width / m.r0, "c": m.c / m.r0,
            "arc": m.arc}  # fmt: skip


def assumptions(methods, material: dict | None, chart_dir: Path | None = None) -> list[str]:
    """What the answer assumes beyond the measurement, in words."""
    out = [f"gram-force and the fabric's weight with standard gravity g = {G_N} m/s^2",
           "belt and membrane: the weight of the fabric on the arc of contact only (not of the "
           "hanging strip), the strip leaving the hanging side vertically"]
    if "membrane" in methods:
        out.append(f"membrane: E = {material['E']:g} and nu = {material['nu']:g} (per unit "
                   "tau0) from the configuration's membrane.scene, not measured; Section 2.3 "
                   "finds nu_F insensitive to them")
        if chart_dir:
            out.append(f"membrane: interpolated on the chart in {chart_dir} (its stated error, "
                       "plus the belt equation's change between its speed and the measured "
                       "one), not solved")  # fmt: skip
    return out


def report(m: Measurement, estimates: dict[str, Estimate], level: float) -> str:
    """The estimates as a text table, after the non-dimensional parameters."""
    nd = nondimensional(m)
    lines = [f"tau_max = T_max/T0: {', '.join(f'{t:.6g}' for t in nd['tau_max'])}",
             f"beta = rho_A g r0 w/T0 = {nd['beta']:.6g}, rho_A V^2 w/T0 = {nd['inertia']:.3g}, "
             f"l = w/r0 = {nd['l']:.6g}, c/r0 = {nd['c']:.6g}, arc = {nd['arc']:.6g} rad",
             f"{'method':<10}{'nu_F':>12}{'SE':>12}{f'{level:.0%} interval':>26}{'n':>4}"
             f"{'num. error':>12}{'time (s)':>10}"]  # fmt: skip
    for e in estimates.values():
        se = "-" if e.se is None else f"{e.se:.6f}"
        ci = "-" if e.interval is None else f"[{e.interval[0]:.6f}, {e.interval[1]:.6f}]"
        lines.append(f"{e.method:<10}{e.mean:>12.6f}{se:>12}{ci:>26}{len(e.values):>4}"
                     f"{max(e.errors):>12.1e}{e.seconds:>10.3f}")  # fmt: skip
    return "\n".join(lines)
