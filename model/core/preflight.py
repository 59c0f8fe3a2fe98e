"""The memory of every product of one command estimated before any is computed
(`model.core.resources`), so that ``python -m model run figure6 figure8 ...`` with a Figure 8
grid that does not fit is refused before Figure 6 is solved, not after it. Each solver checks
its own grid again when it starts (`model.membrane.scene.Numerics.check`,
`model.foundation.reduction.ReducedProblem`); this is the same estimate, made earlier:

- a product reading ``membrane.numerics``: every grid of its sequence (`plan_from`);
- Figures 8–10: the figure's grid at each scene of its scan;
- the foundation's forensic study: every grid it solves (`forensics.require_memory`).

The stress suites and the chart vary the grids per scene and check each as they go."""

from model.core import resources
from model.core.products import PRODUCTS

FIGURES = ("figure8", "figure9", "figure10")


def require_memory(names, config: dict) -> None:
    """ParameterError (exit 2) naming the first grid of the products ``names`` whose memory
    estimate does not fit (`resources.require`)."""
    for name in names:
        product = PRODUCTS[name]
        cfg = product.config(config)
        if name.startswith(("stress/", "chart/")):
            continue
        if "membrane.numerics" in product.reads:
            from model.membrane.grid_sequence import plan_from

            plan_from(cfg)
        if name in FIGURES:
            from model.foundation.grid import numerics_shape
            from model.foundation.products import numerics, scenes

            num = numerics(cfg, name)
            for _, scene in scenes(cfg, name):
                resources.require_foundation(numerics_shape(scene, num), num)
        if name.startswith("forensics/foundation"):
            from model.foundation import forensics

            forensics.require_memory(cfg)
