"""The configuration cut down to cheap scenes, for tests that run products or the workflow:
every scan three points (enough for a trend), coarse grids, a small grid study, a small
forensic study, a small work-precision study, a stress suite of one scene per sweep and a
correction chart of one arc, 12 nodes in 3 chunks."""

import copy
from pathlib import Path

import yaml

ROOT = Path(__file__).parents[1]
# the shared small workflow's (tests/conftest.py), against the paper's 63.5: the site's tests
# see that a --configfile reaches the jobs
CONTACT_ANGLE_DEG = 60.0


def small_config() -> dict:
    with open(ROOT / "config" / "config.yaml") as f:
        cfg = copy.deepcopy(yaml.safe_load(f))
    m = cfg["membrane"]
    m["numerics"].update(grids=[[17, 9], [25, 13], [33, 17]], max_refinements=0)
    m["paper_grid"] = [33, 49]
    m["figure4"] = {"tau_max": [1.25, 1.5, 2.0]}
    m["figure5"] = {"tau_max": [1.5, 2.0], "rho": [0.0, 0.015, 0.03]}
    m["figure6"] = {"tau_max": [1.5], "c_over_40": [0, 5, 9]}
    m["figure7"] = {"tau_max": [1.5], "c_over_40": [-4, 0, 4]}
    m["sensitivity"] = {"nu": [0.0, 0.25, 0.45], "E": [500.0, 1000.0, 2000.0],
                        "V": [0.0, 0.01, 0.1]}  # fmt: skip
    m["extension"]["c_over_40"] = [-5, -6, -8]
    f = cfg["foundation"]
    # the force balance such a coarse grid closes: 7-9 % (0.13-0.40 % on the figure grid)
    f["numerics"].update(n_x_contact=4, n_theta_contact=12, n_r=9,
                         foundation_stretch=[2.0, 4.0], theta_width=0.05,
                         balance_rtol=0.2)  # fmt: skip
    f["figure8"]["E_bar"] = [10.0, 50.0, 100.0]
    f["figure9"]["a0"] = f["figure10"]["a0"] = [0.25, 0.5, 0.75]
    sequences = {
        "theta": [{"n_theta_contact": n} for n in (12, 18, 24)],  # multiples of 3
        "x": [[4, 12], [6, 12], [8, 12]],
        "r": [{"n_r": n} for n in (9, 11, 13)],
        # through the small grid (every sequence of the full study named)
        "x_edge": [{"n_x_contact": n, "foundation_stretch": [s, 4.0]}
                   for n, s in ((4, 2.0), (6, 4.0), (8, 8.0))],
    }
    f["grid_study"] = {name: copy.deepcopy(sequences) for name in f["grid_study"]}
    for figure in ("figure9", "figure10"):  # the same grids at both ends of the a0 sweep
        f["grid_study"][figure]["width"] = [{"theta_width": w} for w in (0.1, 0.05, 0.025)]
    fm = cfg["forensics"]["membrane"]
    fm.update(readings=["derived", "hodge"], closures=["derived_balance"],
              own_compatibility=["derived"],
              numerics={"accuracy": 2, "grids": [[9, 5], [17, 9], [33, 17]]},
              closure_numerics={})
    fm["gauge"].update(grid=[9, 5], c_over_40=[1])
    cfg["forensics"]["foundation"]["uniform_grids"] = [[4, 12]]
    wp = cfg["work_precision"]
    wp["repeats"] = 1
    # every scene and method of the full study, on small grids
    m_wp = wp["membrane"]
    small = {2: [[9, 5], [17, 9], [33, 17]], 4: [[13, 7], [25, 13], [49, 25]],
             "spectral": [[9, 5], [13, 7], [17, 9]]}  # fmt: skip
    for method in m_wp["methods"].values():
        method["grids"] = small[method["accuracy"]]
    m_wp["reference"] = {"accuracy": "spectral", "grids": [[33, 17], [41, 21], [49, 25]]}
    for scene in m_wp["scenes"].values():
        if "reference" in scene:
            scene["reference"]["grids"] = [[33, 17], [65, 33], [129, 65]]
    theta = [{"n_theta_contact": n, "theta_width": w} for n, w in ((6, 0.05), (12, 0.0125))]
    wp["foundation"] = {
        "scenes": {"figure8": {"E_bar": 10.0}},
        "methods": {"clustered": {"grids": theta}},
        "reference": {"grids": [*theta, {"n_theta_contact": 24, "theta_width": 0.003125}]},
    }
    s = cfg["stress"]
    s["membrane"].update(sweeps={"tau_max": [1.5]}, capstan_tau_max=[], grids=[], c=[])
    s["foundation"].update(refinement=[{}], sweeps={"E_bar": [10.0]}, grids=[])
    cfg["chart"].update(arcs_deg=[90.0], level="coarse", coarse={
        "ratio": [1.2, 1.6, 2.0], "beta": [0.0, 0.1], "c": [0.0, 0.1], "chunk_size": 4,
        "holdouts": [[1.4, 0.05, 0.05], [1.8, 0.05, 0.05]]})  # fmt: skip
    return cfg
