"""Section 2.3, the forensic study of Figures 6–7 (`model.membrane.forensics`): each reading of
the printed tangential operator (Λ+μ)∂^β(∇_αu^α) + μΔu^β and each closure named in words, for
the forensic figure (mathtext) and the front page (plain text). A reading's name completes
"reading …" (`reading_phrase`) and "… read as …" (`read_as`); the readings themselves are
derived in derivations/readings.py."""

# reading -> (what is read, as what), each as plain text and as matplotlib mathtext
READINGS = {
    "derived": (("∇_ατ^αβ", r"$\nabla_\alpha\tau^{\alpha\beta}$"),
                ("derived (with the curvature term μKu^β)",
                 r"derived (with the curvature term $\mu K u^\beta$)")),
    "no_curvature": (("Δu^β", r"$\Delta u^\beta$"),
                     ("the rough Laplacian, without μKu^β (the printed form)",
                      r"the rough Laplacian, without $\mu K u^\beta$ (the printed form)")),
    "hodge": (("Δ", r"$\Delta$"), ("minus the Hodge–de Rham Laplacian (−μKu^β)",
                                   r"minus the Hodge–de Rham Laplacian ($-\mu K u^\beta$)")),
    "componentwise_lb": (("Δu^β", r"$\Delta u^\beta$"),
                         ("the Laplace–Beltrami operator of each component",) * 2),
    "componentwise_lb_lower": (("Δu^β", r"$\Delta u^\beta$"),
                               ("the Laplace–Beltrami operator of each component, with ∂_β "
                                "for ∂^β", r"the Laplace–Beltrami operator of each component, "
                                r"with $\partial_\beta$ for $\partial^\beta$")),
    "typo_only": (("∇₂u²", r"$\nabla_2 u^2$"), ("printed (Γ²₂₁u¹ missing)",
                                               r"printed ($\Gamma^2_{21}u^1$ missing)")),
    "printed": (("the component forms",) * 2, ("printed",) * 2),
}  # fmt: skip
CLOSURES = {
    "derived_balance": "with the derived balance (5)",
    "eq10_sqrt2": "with relation (10) as printed (√2)",
    "own_compatibility": "with its own compatibility (no balance row)",
}


def read_as(reading: str, tex: bool = False) -> str:
    """``Δu^β read as the Laplace–Beltrami operator of each component`` (``tex``: mathtext)."""
    (what, what_tex), (how, how_tex) = READINGS[reading]
    return f"{what_tex} read as {how_tex}" if tex else f"{what} read as {how}"


def reading_phrase(reading: str) -> str:
    """``Δu^β as the Laplace–Beltrami operator of each component`` (after "reading")."""
    (what, _), (how, _) = READINGS[reading]
    return f"{what} as {how}"


def closure_name(closure: str) -> str:
    return CLOSURES.get(closure, closure)
