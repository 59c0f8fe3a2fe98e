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

The names are imported when first used, so that importing one module of the package (the
belt equation, say) does not import the 2-D solver.
"""

import importlib

_HOME = {"nu_F": "grid_sequence", "configured_numerics": "grid_sequence",
         "Estimate": "grid_sequence", "Plan": "grid_sequence", "Scene": "scene",
         "Numerics": "scene"}  # fmt: skip
__all__ = list(_HOME)


def __getattr__(name: str):
    if name not in _HOME:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{_HOME[name]}"), name)


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
