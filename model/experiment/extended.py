"""Section 2.1 under Section 2's belt equation: Table 1 with the fabric's weight.

Each applied mass's repeats are read by the capstan equation (1) and by the belt equation over
the rig's arc θ = ``experiment.contact_angle_deg`` with the weight parameter
β = ϱ_A g r_0 w/T_0 (`model.experiment.inference`). The source gives neither the fabric's areal
density ϱ_A nor the phantom's radius r_0: both are swept over ``experiment.extended``, with
the strip width w and the speed V assumed there.
"""

import pandas as pd

from model.experiment.inference import belt_values, capstan_values, standard_error
from model.experiment.rig import Measurement, gram_force
from model.experiment.table1 import readings


def table1_extended(config: dict) -> pd.DataFrame:
    """One row per applied mass × density × radius: β, the capstan μ and the belt ν_F (means
    over the repeats, with their standard errors) and the relative change ν_F/μ − 1."""
    _, theta, mass, tension = readings(config)
    ext = config["experiment"]["extended"]
    rows = []
    for m, repeats in zip(mass, tension, strict=True):
        for gsm in ext["densities_gsm"]:
            for r0 in ext["radii_m"]:
                rig = Measurement(t0=gram_force(m), tmax=tuple(gram_force(repeats)), arc=theta,
                                  width=ext["width_m"], density=gsm * 1e-3, r0=r0,
                                  V=ext["speed_m_s"]).check()  # fmt: skip
                mu, nu = capstan_values(rig)[0], belt_values(rig)[0]
                rows.append({"applied_mass_g": m, "density_gsm": gsm, "radius_m": r0,
                             "width_m": rig.width, "beta": rig.beta,
                             "mu_capstan": mu.mean(), "mu_capstan_se": standard_error(mu),
                             "nu_F_belt": nu.mean(), "nu_F_belt_se": standard_error(nu),
                             "relative_change": nu.mean() / mu.mean() - 1})  # fmt: skip
    return pd.DataFrame(rows)
