"""Section 2.1 read through Section 2.3: the public entry point `infer`, ν_F of one capstan-rig
measurement, with the configured material and numerics by default (as ``python -m model
infer``)."""

from __future__ import annotations

from pathlib import Path

from model.core.config import load
from model.experiment import inference
from model.experiment.rig import Measurement
from model.membrane.grid_sequence import Plan, plan_from


def infer(measurement: Measurement, methods=None, numerics: Plan | None = None,
          chart: str | Path | None = None, force_2d: bool = False, level: float = 0.95,
          resamples: int = 2000, seed: int = 0) -> dict[str, inference.Estimate]:
    """ν_F of ``measurement`` (a `Measurement`, SI units) by each of ``methods``
    (`model.experiment.inference.METHODS`; None: the capstan equation (1) and the belt
    equation, and the membrane model too if the lateral curvature c is not 0, ``force_2d``
    or a ``chart`` is given), as method -> `model.experiment.inference.Estimate` (the mean
    over the repeats, its standard error and the seeded bootstrap interval at ``level``).
    The membrane model takes E, ν and g of the configured ``membrane.scene`` (not measured)
    and the ``numerics`` (None: `model.membrane.configured_numerics()`), or is interpolated
    on the correction chart in the folder ``chart`` (results/chart)."""
    if methods is None:
        methods = ["capstan", "belt"]
        if measurement.c != 0 or force_2d or chart is not None:
            methods.append("membrane")
    material = None
    if "membrane" in methods:
        config = load()
        material = config["membrane"]["scene"]
        numerics = plan_from(config) if numerics is None else numerics
    return inference.infer(measurement, tuple(methods), material, numerics, force_2d, level,
                           resamples, seed, None if chart is None else Path(chart))
