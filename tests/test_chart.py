"""The correction chart (model/membrane/chart.py) on the small configuration's chart: its
stated interpolation error holds at points off the nodes and off the holdouts, its c = 0 rows
are the belt equation, its chunks cover each node once and merge into the chart computed in
one piece, and bad queries and refused nodes are named, never NaN."""

import itertools
import json
import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from small_config import small_config

from model.__main__ import main
from model.core.errors import InadmissibleScene, ParameterError
from model.core.products import compute
from model.membrane import chart, job_layout
from model.membrane.belt import belt_nu_F
from model.membrane.grid_sequence import nu_F_estimate

ARC = 90.0
REFERENCE = Path(__file__).parent / "reference" / "chart"
# off the nodes (R in {1.2, 1.6, 2}, beta in {0, 0.1}, c in {0, 0.1}) and off the holdouts
# (R = 1.4, 1.8 at beta = c = 0.05), inside every cell of the chart
PROBES = [(1.3, 0.03, 0.02), (1.5, 0.08, 0.09), (1.7, 0.02, 0.07), (1.95, 0.09, 0.03)]


@pytest.fixture(scope="module")
def cfg():
    return small_config()


@pytest.fixture(scope="module")
def nodes(cfg):
    """The arc's chart as written and read back."""
    return roundtrip(chart.arc_chart(cfg, ARC))


@pytest.fixture(scope="module")
def stated(cfg, nodes):
    return chart.interpolation_error(cfg, {ARC: nodes}).set_index("arc_deg").loc[ARC]


def roundtrip(table: pd.DataFrame) -> pd.DataFrame:
    return chart.read(pd.io.common.StringIO(table.to_csv(index=False)))


def test_interpolation_is_within_its_stated_error_off_the_nodes(cfg, nodes, stated):
    """ν_F/μ_capstan interpolated at points that are neither nodes nor holdouts, against a
    direct solve there: within the stated error (measured at the holdouts)."""
    table = chart.Chart(nodes, stated["stated_error_nu_F"])
    assert stated["compared"] == stated["holdouts"] == 2
    naive_misses = 0  # the nearest node's correction outside the bound: the bound has teeth
    for R, beta, c in PROBES:
        value, error = chart.interpolate(table, R, beta, c)
        scene = chart.chart_scene(R, beta, c, math.radians(ARC), cfg)
        direct = nu_F_estimate(scene, chart.chart_plan(cfg)).value / chart.mu_capstan(R, ARC)
        assert abs(value - direct) <= error, (R, beta, c, value, direct, error)
        distance = (np.log(nodes["ratio"] / R) ** 2 + (nodes["beta"] - beta) ** 2
                    + (nodes["c"] - c) ** 2)  # fmt: skip
        nearest = float(nodes.loc[distance.idxmin(), "correction"])
        naive_misses += abs(nearest - direct) > error
    assert naive_misses >= 2
    # the bound is the stated error of nu_F over mu_capstan
    assert error == pytest.approx(stated["stated_error_nu_F"] / chart.mu_capstan(R, ARC))


def test_interpolation_reproduces_the_nodes_and_answers_fast(nodes, stated):
    table = chart.Chart(nodes, stated["stated_error_nu_F"])
    start = time.perf_counter()
    for row in nodes.itertuples():
        value, _ = chart.interpolate(table, row.ratio, row.beta, row.c)
        assert value == pytest.approx(float(row.correction), rel=1e-12, abs=1e-12)
    assert (time.perf_counter() - start) / len(nodes) < 0.1  # the first call builds the grid


def test_interpolation_does_not_depend_on_numpy_s_global_random_state():
    """SciPy computes barycentric weights in a random order of the nodes unless given a
    generator. The same query must give the same bits whatever numpy's global state. The
    chart has the axes of the configured 63.5° chart; unseeded, 20 seeds gave 6 different
    results here."""
    axes = {"ratio": [1.2, 1.5, 2.0, 3.0], "beta": [0.0, 0.05, 0.1, 0.15], "c": [-0.1, 0.0, 0.1]}
    rows = [{"arc_deg": 63.5, "ratio": r, "beta": b, "c": c, "status": "result",
             "nu_F": repr(math.log(r) / 1.1 * (1 + 0.2 * b) - 0.01 * c)}
            for r, b, c in itertools.product(*axes.values())]  # fmt: skip
    table = chart.Chart(pd.DataFrame(rows), 0.0)
    probes = [(1.75, 0.125, 0.05), (1.35, 0.025, -0.05), (2.5, 0.075, -0.05), (1.3, 0.03, 0.02)]
    values = set()
    for seed in range(20):
        np.random.seed(seed)
        values.add(tuple(chart.interpolate(table, *point)[0] for point in probes))
    assert len(values) == 1, values


def test_c0_rows_are_the_belt_equation(cfg, nodes):
    s = cfg["membrane"]["scene"]
    at_c0 = nodes[nodes["c"] == 0.0]
    assert len(at_c0) == 6 and (at_c0["method"] == "belt").all()
    for row in at_c0.itertuples():
        belt = belt_nu_F(row.ratio, 1.0, 1.0, row.beta / s["g"], s["g"], s["V"], math.pi / 2)
        assert float(row.nu_F) == belt
        assert float(row.correction) == belt / (math.log(row.ratio) / (math.pi / 2))
    weightless = at_c0[at_c0["beta"] == 0.0]  # the capstan equation exactly (V enters as rho V^2)
    np.testing.assert_allclose(weightless["correction"].astype(float), 1.0, rtol=1e-12)


def test_chunks_cover_each_node_exactly_once(cfg):
    count = job_layout.chunk_count(cfg)
    k = cfg["chart"]["coarse"]["chunk_size"]
    assert count == 3 and len(job_layout.nodes(cfg)) == 12
    covered = [i for n in range(count)
               for i in range(n * k, min((n + 1) * k, len(job_layout.nodes(cfg))))]  # fmt: skip
    assert sorted(covered) == list(range(12))
    chunks = [chart.chunk(cfg, ARC, n) for n in range(count)]
    assert sorted(pd.concat(chunks)["node"]) == list(range(12))
    with pytest.raises(ParameterError, match=r"missing \[4, 5, 6, 7\]"):
        chart.merge(cfg, ARC, [chunks[0], chunks[2]])
    with pytest.raises(ParameterError, match=r"repeated \[0, 1, 2, 3\]"):
        chart.merge(cfg, ARC, [*chunks, chunks[0]])
    with pytest.raises(ParameterError, match="chunk 3 of arc 90"):
        chart.chunk(cfg, ARC, 3)


def test_merged_chunks_equal_the_chart_in_one_piece(cfg, tmp_path):
    """The workflow's path (chart-chunk per chunk, chart-merge) against the product."""
    config = tmp_path / "cfg.json"
    config.write_text(json.dumps(cfg))
    paths = []
    for n in range(job_layout.chunk_count(cfg)):
        paths.append(str(tmp_path / f"arc90_{n}.csv"))
        assert main(["chart-chunk", "90", str(n), "--config", str(config), "--out", paths[-1]]) == 0
    merged = tmp_path / "arc90.csv"
    assert main(["chart-merge", "90", *reversed(paths), "--config", str(config),
                 "--out", str(merged)]) == 0  # fmt: skip
    pd.testing.assert_frame_equal(chart.read(merged), roundtrip(compute("chart/nodes", cfg)))


def test_bad_queries_name_the_parameter(nodes, stated, cfg, capsys):
    table = chart.Chart(nodes, stated["stated_error_nu_F"])
    for point, name in (((2.5, 0.05, 0.05), "ratio R = 2.5"), ((1.5, 0.2, 0.05), "beta = 0.2"),
                        ((1.5, 0.05, -0.01), "c = -0.01")):  # fmt: skip
        with pytest.raises(ParameterError, match=name):
            chart.interpolate(table, *point)
    out = "/nonexistent/never-written.csv"
    assert main(["chart-chunk", "45", "0", "--config", "config/config.yaml", "--out", out]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("[model] error: arc 45 is not in chart.arcs_deg")


def test_refused_nodes_are_rows_with_their_error_and_no_value(cfg):
    """R = 1.05 at beta = 0.1: the weight alone carries the tension (T > 1 + 0.1 > R without
    friction). The rows say InadmissibleScene with the value columns `none`; a query whose
    interpolation needs them is refused by name; nothing is NaN."""
    refused = {**cfg, "chart": {**cfg["chart"], "coarse": {
        **cfg["chart"]["coarse"], "ratio": [1.05, 1.2, 1.6, 2.0]}}}  # fmt: skip
    table = roundtrip(compute("chart/nodes", refused))
    bad = table[(table["ratio"] == 1.05) & (table["beta"] == 0.1)]
    assert list(bad["status"]) == ["InadmissibleScene"] * 2
    assert (bad[list(chart.VALUE_COLUMNS)] == "none").all().all()
    assert bad["message"].str.contains("alone carr").all()  # the weight carries the tension
    assert (table.drop(bad.index)["status"] == "result").all()
    with pytest.raises(InadmissibleScene, match="InadmissibleScene"):
        chart.interpolate(chart.Chart(table, 0.0), 1.1, 0.05, 0.05)


@pytest.mark.slow  # draws the chart figure twice: 6 s
def test_figure_is_the_same_bytes_on_every_run_with_a_panel_per_arc_and_c(tmp_path):
    """Drawn from the reference copies as rule chart_figure does (one CSV per arc)."""
    from figures.chart import draw, main

    reference = chart.read(REFERENCE / "nodes.csv")
    paths = []
    for arc, part in reference.groupby("arc_deg", sort=False):
        paths.append(str(tmp_path / f"arc{job_layout.arc_name(arc)}.csv"))
        part.to_csv(paths[-1], index=False)
    error = str(REFERENCE / "interpolation_error.csv")
    for out in ("a", "b"):
        assert main([error, *paths, "--out", str(tmp_path / f"{out}.pdf"),
                     str(tmp_path / f"{out}.png")]) == 0  # fmt: skip
    first = (tmp_path / "a.pdf").read_bytes()
    assert b"/CreationDate" not in first and first == (tmp_path / "b.pdf").read_bytes()
    fig = draw([chart.Chart(chart.read(p), 0.0) for p in paths])
    assert len(fig.axes) == len(paths) * reference["c"].nunique()


@pytest.mark.parametrize(("holdout", "words"), [([1.6, 0.1, 0.1], "is a node of the chart"),
                                                ([2.5, 0.05, 0.05], "ratio R = 2.5")])
def test_a_holdout_on_a_node_or_outside_the_chart_is_refused(cfg, nodes, holdout, words):
    bad = {**cfg, "chart": {**cfg["chart"], "coarse": {**cfg["chart"]["coarse"],
                                                       "holdouts": [holdout]}}}  # fmt: skip
    with pytest.raises(ParameterError, match=words):
        chart.interpolation_error(bad, {ARC: nodes})


def test_infer_reads_the_chart_within_its_stated_error(cfg, nodes, stated, tmp_path):
    """`infer`'s membrane method on the chart (results/chart/ as written) against its direct
    solve, for a rig measurement inside the chart: R = 1.5, β = 0.05, c/r0 = 0.05."""
    from model.experiment.inference import infer
    from model.experiment.rig import G_N, Measurement, gram_force

    nodes.to_csv(tmp_path / f"arc{job_layout.arc_name(ARC)}.csv", index=False)
    pd.DataFrame([{**stated.to_dict(), "arc_deg": ARC}]).to_csv(
        tmp_path / "interpolation_error.csv", index=False)
    t0, r0 = gram_force(10.0), 0.05
    m = Measurement(t0=t0, tmax=(1.5 * t0,), arc=math.radians(ARC), width=r0,
                    density=0.05 * t0 / (G_N * r0 * r0), r0=r0, c=0.05 * r0)
    material = cfg["membrane"]["scene"]
    read = infer(m, ("membrane",), material, chart.chart_plan(cfg), chart_dir=tmp_path)
    solved = infer(m, ("membrane",), material, chart.chart_plan(cfg))
    assert m.beta == pytest.approx(0.05)
    error = read["membrane"].errors[0]
    assert error >= stated["stated_error_nu_F"]
    assert abs(read["membrane"].mean - solved["membrane"].mean) <= error
    with pytest.raises(ParameterError, match="w/r0"):
        infer(replace(m, width=0.6 * r0), ("membrane",), material, chart_dir=tmp_path,
              plan=chart.chart_plan(cfg))
    with pytest.raises(ParameterError, match="chart.arcs_deg"):
        infer(replace(m, arc=math.radians(63.5)), ("membrane",), material, chart_dir=tmp_path,
              plan=chart.chart_plan(cfg))
