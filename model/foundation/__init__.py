"""Section 3: the shell-membrane frictionally coupled to an elastic foundation.

Public API (the rest of the package is internal)::

    from model import foundation
    solution = foundation.solve(foundation.Scene(E_bar=50.0))
    foundation.measures(solution)["shear_l2"]

- `solve` (scene, numerics=None): the fields on r = a (a `Solution`), solved and admitted;
  the numerics default to the configured ones (`configured_numerics`: the grid of Figures
  8–10);
- `measures` (solution): every number a figure table reports for it;
- `Scene`: the physical parameters, by keyword (the paper's by default);
- `configured_numerics` (**changes): the configured `Numerics`, with changes by keyword.

The names are imported when first used (`model.core.public`).
"""

from model.core.public import lazy_names

HOMES = {"solve": "api", "configured_numerics": "api", "Scene": "scene", "Numerics": "scene",
         "Solution": "contact", "measures": "products"}  # name -> its module
__all__ = list(HOMES)
__getattr__, __dir__ = lazy_names(__name__, HOMES)
