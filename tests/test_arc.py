"""The general arc of contact θ (Scene.arc): the membrane covers x² ∈ (−π/2, −π/2 + θ).

θ = π/2 is the paper's Section 2.3, bit for bit (the regression suite holds its products); for
other θ the belt equation and the 2-D model at c = 0 agree within the 2-D error estimate."""

import math
from dataclasses import replace

import pytest
import sympy as sp

from derivations import belt as dbelt
from model.core.errors import ParameterError
from model.membrane.belt import belt_nu_F, capstan_nu_F
from model.membrane.grid_sequence import nu_F_on_grids, plan_from, scene_from
from model.membrane.scene import Numerics, Scene
from model.membrane.solver import MembraneProblem
from tests.conftest import load_config

ARCS = (math.pi / 4, 127 * math.pi / 360, 3 * math.pi / 4, math.pi)


@pytest.mark.slow  # 3.5 s of SymPy
def test_symbolic_capstan_limit_over_any_arc():
    capstan = sp.log(dbelt.tau_max / dbelt.tau0) / dbelt.arc
    assert sp.simplify(dbelt.capstan_limit() - capstan) == 0


def test_quarter_arc_is_the_papers_domain_exactly():
    assert Scene().end == 0.0
    problem = MembraneProblem(Scene(), Numerics())
    assert problem.grid.axes[1][-1] == 0.0 and problem.grid.axes[1][0] == -math.pi / 2
    base = dict(tau_max=1.5, tau0=1.0, r0=1.0, rho=0.01, g=9.81, V=0.01)
    assert belt_nu_F(**base) == belt_nu_F(**base, arc=math.pi / 2)


@pytest.mark.parametrize("arc", ARCS)
def test_belt_equation_is_the_2d_model_at_c0(arc):
    """ν_F of the 2-D model (the configured grids, Richardson) against the belt equation's."""
    config = load_config()
    plan = replace(plan_from(config), belt_at_c0=False)
    scene = scene_from(config, arc=arc)
    r = nu_F_on_grids(scene, plan)
    belt = belt_nu_F(scene.tau_max, scene.tau0, scene.r0, scene.rho, scene.g, scene.V, arc)
    assert abs(r.value - belt) <= r.error
    assert r.value < capstan_nu_F(scene.tau_max, scene.tau0, arc)  # the weight lowers it


@pytest.mark.parametrize("arc", (0.0, -0.1, 3.2, math.inf))
def test_arc_outside_zero_to_pi_is_refused(arc):
    with pytest.raises(ParameterError, match="arc"):
        Scene(arc=arc).check()
    with pytest.raises(ParameterError, match="arc"):
        belt_nu_F(1.5, arc=arc)
