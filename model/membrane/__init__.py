"""Section 2: the membrane dragged over a rigid surface of revolution.

Public API (the rest of the package is internal)::

    from model import membrane
    estimate = membrane.nu_F(membrane.Scene(tau_max=1.75, c=0.05))
    estimate.value, estimate.error, estimate.grids, estimate.method, estimate.observed_order

- `nu_F` (scene, numerics=None): ν_F with its error estimate (an `Estimate`); the numerics
  default to the configured ones (`configured_numerics`: Chebyshev collocation on the
  configured grid sequence, the belt equation at c = 0), those of every reported value;
- `Scene`: the physical parameters, by keyword (the paper's baseline by default);
- `configured_numerics` (**changes): the configured `Plan`, with changes by keyword;
- `Plan`, `Numerics`, `Estimate`: the numerics of a ν_F, of one grid, and the result.

The names are imported when first used (`model.core.public`).
"""

from model.core.public import lazy_names

HOMES = {"nu_F": "grid_sequence", "configured_numerics": "grid_sequence",
         "Estimate": "grid_sequence", "Plan": "grid_sequence", "Scene": "scene",
         "Numerics": "scene"}  # name -> its module
__all__ = list(HOMES)
__getattr__, __dir__ = lazy_names(__name__, HOMES)
