"""How the membrane's products are laid out in workflow jobs: the configuration of each
variant job (``membrane.variants``, Section 2.3) and of each chart job (``chart``), and the
chart's arcs and chunks. Pure functions of the configuration dictionary, with no numerical
imports, because the Snakefile calls them each time it is read."""

from __future__ import annotations

from model.core.errors import ParameterError


def variant_config(cfg: dict, variant: str) -> dict:
    """The configuration with ``membrane.variants[variant]`` merged into the numerics (the
    workflow's results/variants/<variant>/ products use exactly this)."""
    m = cfg["membrane"]
    if variant not in m.get("variants", {}):
        raise ParameterError(f"membrane.variants has no {variant!r}: {sorted(m['variants'])}")
    numerics = {**m["numerics"], **m["variants"][variant]}
    return {**cfg, "membrane": {**m, "numerics": numerics}}


def arc_name(arc_deg: float) -> str:
    """The arc as it appears in file names (results/chart/arc<name>.csv): 90, 63.5."""
    return f"{float(arc_deg):g}"


def level(cfg: dict) -> dict:
    """The axes, chunk size and holdouts of ``chart.level``."""
    chart = cfg["chart"]
    if chart["level"] not in chart:
        raise ParameterError(f"chart lacks {chart['level']!r} (named by chart.level)")
    return chart[chart["level"]]


def chart_config(cfg: dict, arcs_deg: list[float]) -> dict:
    """The configuration of a chart job: ``chart`` cut to the arcs ``arcs_deg`` and the chosen
    level (so that adding an arc or editing the other level reruns none of the other jobs)."""
    chart = cfg["chart"]
    return {**cfg, "chart": {"arcs_deg": [float(a) for a in arcs_deg], "level": chart["level"],
                             "safety_factor": chart["safety_factor"],
                             "numerics": chart["numerics"],
                             chart["level"]: level(cfg)}}  # fmt: skip


def nodes(cfg: dict) -> list[tuple[float, float, float]]:
    """The chart's (R, β, c) nodes, in the order of the table: c, then β, then R."""
    lv = level(cfg)
    return [(r, b, c) for c in lv["c"] for b in lv["beta"] for r in lv["ratio"]]


def chunk_count(cfg: dict) -> int:
    """The number of chunks of ``chunk_size`` nodes an arc's chart is cut into."""
    return -(-len(nodes(cfg)) // level(cfg)["chunk_size"])
