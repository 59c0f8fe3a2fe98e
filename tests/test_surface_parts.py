"""Figure 10's total surface stress and its two parts (model/foundation/products.py): on r = a,
T³_i T^i_3 = T³_α T^α_3 + (T³_3)² node by node (the generated stress and shear against the
third traction row, T³_3 = n_i T^i_3 with g_33 = 1), so every measure of the total squared is
the shear's squared plus the normal part's: the grid sums and the L² norms, over ω and over ω
less the edge band. On the small configuration (coarse grid, three scenes)."""

import numpy as np
import pytest
from small_config import small_config

from model.foundation.contact import solve_scene
from model.foundation.products import figure_table, numerics, scenes, surface_parts


@pytest.fixture(scope="module")
def config():
    return small_config()


def test_total_stress_is_shear_plus_normal_at_every_node(config):
    for _, scene in scenes(config, "figure10"):
        sol = solve_scene(scene, numerics(config, "figure10"))
        parts = surface_parts(sol)
        scale = parts["stress"].max()
        gap = np.abs(parts["stress"] - parts["shear"] - parts["normal"]).max() / scale
        assert gap < 1e-13, f"a0 = {scene.a0}: stress - shear - normal = {gap:.2e} of max"
        assert (parts["normal"] > 0).any() and (parts["shear"] > 0).any()


def test_every_measure_of_the_total_squared_is_the_sum_of_the_parts(config):
    table = figure_table(config, "figure10")
    for prefix, suffix in (("total_", ""), ("", "_l2"), ("", "_l2_band")):
        total, shear, normal = (table[f"{prefix}{k}{suffix}"].to_numpy() ** 2
                                for k in ("stress", "shear", "normal"))  # fmt: skip
        np.testing.assert_allclose(total, shear + normal, rtol=1e-12,
                                   err_msg=f"{prefix}stress{suffix}")  # fmt: skip
    # the parts are not degenerate: the normal part is a visible share of the total
    assert (table["normal_l2"] > 0.1 * table["stress_l2"]).all()


def test_normal_resultant_is_the_integral_of_the_normal_traction(config):
    """|∫_ω T³_3 dω| by the trapezoidal weights of ω, and T³_3 < 0 (compression) there."""
    table = figure_table(config, "figure10")
    for (_, scene), row in zip(scenes(config, "figure10"), table.itertuples(), strict=True):
        sol = solve_scene(scene, numerics(config, "figure10"))
        t3 = sol.traction[2]
        assert (t3 < 0).all(), f"a0 = {scene.a0}: T33 > 0 at {int((t3 >= 0).sum())} nodes"
        assert row.normal_resultant == pytest.approx(-(sol.weights @ t3), rel=1e-12)
