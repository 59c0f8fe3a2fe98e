"""Section 3.3: one scene of the shell on the elastic foundation, solved and admitted: the
public entry point `solve`, with the configured numerics (the figures' grid) by default."""

from __future__ import annotations

from model.core.config import load
from model.foundation.contact import Solution, solve_scene
from model.foundation.products import check
from model.foundation.scene import Numerics, Scene


def configured_numerics(**changes) -> Numerics:
    """The numerics of the project's configuration (``foundation.numerics`` of the
    configuration the package ships: the grid of Figures 8–10), with ``changes`` by keyword,
    e.g. ``n_x_contact=24``."""
    return Numerics.from_config(load()["foundation"]["numerics"], **changes)


def solve(scene: Scene, numerics: Numerics | None = None) -> Solution:
    """The fields of ``scene`` on r = a and how they were obtained (`Solution`; its measures:
    `model.foundation.products.measures`), by ``numerics`` (None: `configured_numerics()`).
    InadmissibleScene if the friction condition (11) fails, ResolutionError if the grid does
    not close the force balance to ``balance_rtol``, ConvergenceError if Newton does not
    converge. A scene is solved once per process for given numerics (the same Solution is
    returned again: do not modify it)."""
    numerics = configured_numerics() if numerics is None else numerics
    return check(solve_scene(scene, numerics), numerics, f"scene {scene}")
