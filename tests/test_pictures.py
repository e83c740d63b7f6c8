"""The pictures an engineer reads: causal graph, taxonomy, learned tree, trace plot, cell snapshot."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from engine import graphdraw

CELLSUP = str(Path(sys.executable).parent / "cellsup")


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def test_layers_put_causes_before_effects_and_survive_cycles():
    col = graphdraw.layers(["a", "b", "c", "d"], [("a", "b"), ("b", "c"), ("c", "b"), ("a", "d"), ("d", "c")])
    assert col["a"] == 0 and col["b"] == 1 and col["d"] == 1 and col["c"] == 2


def test_builtin_layout_draws_a_graph(tmp_path):
    out = tmp_path / "g.png"
    how = graphdraw.draw_png({"a": {}, "b": {"label": "b\nsupport 3"}, "c": {}},
                             [("a", "b", {"label": "0.5"}), ("b", "c", {"style": "dashed"})], out, engine="builtin")
    assert how == "builtin"
    w, h = png_size(out)
    assert w >= 400 and h >= 200


@pytest.mark.parametrize("engine", ["builtin", "graphviz"])
def test_a_picture_replaces_a_planted_link_instead_of_writing_through_it(tmp_path, engine):
    """A PNG name that was a link to another file once had that file overwritten with the picture."""
    if engine == "graphviz" and not graphdraw.graphviz_available():
        pytest.skip("Graphviz's dot is not installed")
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    out = tmp_path / "g.png"
    out.symlink_to(victim)
    graphdraw.draw_png({"a": {}, "b": {}}, [("a", "b", {})], out, engine=engine)
    assert victim.read_text() == "precious"
    assert not out.is_symlink()
    png_size(out)


def test_a_risk_coverage_plot_replaces_a_planted_link(tmp_path):
    from learning.evaluate import plot_risk_coverage

    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    out = tmp_path / "risk.png"
    out.symlink_to(victim)
    rows = [{"target_coverage": 1.0, "coverage": 1.0, "error_rate": 0.1},
            {"target_coverage": 0.8, "coverage": 0.8, "error_rate": 0.05}]
    plot_risk_coverage(rows, out)
    assert victim.read_text() == "precious" and not out.is_symlink()
    png_size(out)


def test_dot_text_of_a_graph():
    dot = graphdraw.to_dot({"a": {"label": 'say "hi"'}}, [("a", "a", {"label": "w"})])
    assert '"a" [label="say \\"hi\\""' in dot and '"a" -> "a" [style=solid, label="w"' in dot


@pytest.mark.parametrize("what,count", [("causal", "47 links"), ("taxonomy", "69 nodes")])
def test_kb_show_png(tmp_path, what, count):
    out = tmp_path / f"{what}.png"
    r = subprocess.run([CELLSUP, "kb", "show", what, "--format", "png", "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    engine = "Graphviz" if graphdraw.graphviz_available() else "the built-in layout"
    assert r.stdout.strip() == f"wrote {out} ({'causal graph' if what == 'causal' else 'taxonomy'}: {count}, " \
                               f"drawn with {engine})"
    w, h = png_size(out)
    assert w > 800 and h > 800


def test_explain_png_draws_the_chains(tmp_path):
    out = tmp_path / "why.png"
    r = subprocess.run([CELLSUP, "explain", "part-lost", "-e", "gripper-state=closed", "--top", "3", "--png", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert f"chains drawn to {out}" in r.stderr
    png_size(out)


def test_explanation_graph_has_each_chain():
    from engine.causal import CausalGraph, explain
    from kb.loader import load_kb

    answer = explain(CausalGraph.from_kb(load_kb()), "part-lost", {"gripper-state": "closed"})
    nodes = {}
    edges = []

    def capture(n, e, png, **kw):
        nodes.update(n)
        edges.extend(e)
        return "builtin"

    orig = graphdraw.draw_png
    graphdraw.draw_png = capture
    try:
        graphdraw.draw_explanation(answer, "unused.png", top=3)
    finally:
        graphdraw.draw_png = orig
    for chain in answer.chains[:3]:
        assert f"score {chain.score:.3f}" in nodes[chain.nodes[0]]["label"]
        for u, v in zip(chain.nodes, chain.nodes[1:]):
            assert any(e[0] == u and e[1] == v for e in edges)


def test_learned_tree_shows_test_support_and_intervals():
    from learning.skil import Skil
    import kb

    spec = kb.load_kb().domains["approach-ungrasp"]
    rng = np.random.default_rng(0)
    X = np.concatenate([rng.normal(-5, 1, (20, 2)), rng.normal(5, 1, (20, 2))])
    attrs = [{"behavior": "failure", "failure_type": "collision"}] * 20 + [{"behavior": "normal"}] * 20
    model = Skil(spec).fit(X, attributes=attrs)
    nodes, edges = graphdraw.learned_tree_graph(model, ["slope_Fz", "mean_Fx"])
    labels = [a["label"] for a in nodes.values()]
    assert any(lab.startswith("test: slope_Fz") or "\ntest: slope_Fz" in lab for lab in labels)
    assert any("support 40" in lab for lab in labels)
    assert sum("error" in lab for lab in labels) >= 2  # the leaves
    intervals = sorted(e[2]["label"][0] for e in edges)
    assert intervals[0] == "<" and intervals[-1] == "≥"


def test_trace_plot_says_what_an_engineer_needs():
    from engine.journal import trace_figure

    n = 21
    trace = np.tile([0.0, 0.0, 20.0, 0.0, 0.0, 0.0], (n, 1))
    trace[6:15, 2] = np.linspace(-35, -318, 9)
    tr = {"trace": trace.tolist(), "channels": ["Fx", "Fy", "Fz", "Tx", "Ty", "Tz"],
          "band_low": (trace * 0 - 10 + [0, 0, 20, 0, 0, 0]).tolist(),
          "band_high": (trace * 0 + 10 + [0, 0, 20, 0, 0, 0]).tolist()}
    det = {"kind": "condition", "name": "collision-guard", "channel": "any_force", "sample": 6, "high": 30.0}
    fig = trace_figure(tr, detection=det, title="event 77 at approach-ungrasp: collision in tool, caused by x")
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "nominal band (mean ± k·std)" in legend
    assert "trace" in legend
    assert "monitor limit: any_force > 30 N from the move's start" in legend
    assert "detection: move stopped at sample 6" in legend
    assert "recorded after the stop (samples 7–20)" in legend
    assert fig._suptitle.get_text() == "event 77 at approach-ungrasp: collision in tool, caused by x"
    fz = fig.axes[2]
    limit_ys = sorted({round(y, 3) for line in fz.get_lines() if line.get_linestyle() == ":"
                       for y in line.get_ydata()})
    assert limit_ys == [-10.0, 50.0]  # the tare (20 N) ± 30 N
    assert fz.get_xlabel() == "" and fig.axes[4].get_xlabel() == "sample"
    import matplotlib.pyplot as plt

    plt.close(fig)


def test_snapshot_labels_and_rings_the_provoked_object(tmp_path):
    from matplotlib.image import imread

    out = tmp_path / "cell.png"
    r = subprocess.run([CELLSUP, "cell", "snapshot", "--png", str(out), "--operation", "approach-ungrasp",
                        "--provoke", "object-moving", "--labels"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "devices labelled; the provoked object ringed in red" in r.stdout
    assert png_size(out) == (640, 480)
    img = imread(out)[:, :, :3]
    red = (img[:, :, 0] > 0.9) & (img[:, :, 1] < 0.15) & (img[:, :, 2] < 0.15)
    assert red.sum() > 100  # the ring and its label
    plain = tmp_path / "plain.png"
    r = subprocess.run([CELLSUP, "cell", "snapshot", "--png", str(plain), "--labels"], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0 and "ringed" not in r.stdout and "devices labelled" in r.stdout


def test_explain_event_png_draws_the_recorded_causes(tmp_path):
    journal = tmp_path / "run.db"
    r = subprocess.run([CELLSUP, "-q", "run", str(Path(__file__).resolve().parent.parent / "examples" / "plans"
                                                  / "pick-and-place.yaml"),
                        "--provoke", "slippage@transfer", "--nominal-runs", "0", "--journal", str(journal)],
                       capture_output=True, text=True, timeout=180, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    event = int(r.stdout.split("event ")[1].split(":")[0])
    out = tmp_path / "why.png"
    r = subprocess.run([CELLSUP, "explain", "--event", str(event), "--journal", str(journal), "--png", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert f"chains drawn to {out}" in r.stderr and "cause: gripper-weak-grip" in r.stdout
    png_size(out)
