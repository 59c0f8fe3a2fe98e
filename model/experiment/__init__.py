"""Section 2.1: the capstan-rig experiment (Table 1, Figure 3) and what a measurement implies.

Public API (the rest of the package is internal)::

    from model import experiment
    m = experiment.Measurement(t0=0.098, tmax=(0.157, 0.147), arc=1.108, width=0.03,
                               density=0.05, r0=0.05)
    experiment.infer(m)["belt"].mean

- `infer` (measurement, ...): ν_F by the capstan equation (1), the belt equation with the
  fabric's weight and (c ≠ 0) the membrane model, each with its standard error and
  bootstrap interval over the repeats;
- `Measurement`: one rig measurement in SI units, by keyword.

The names are imported when first used (`model.core.public`).
"""

from model.core.public import lazy_names

HOMES = {"infer": "api", "Measurement": "rig"}  # name -> its module
__all__ = list(HOMES)
__getattr__, __dir__ = lazy_names(__name__, HOMES)
