"""Draw a small directed graph (causal graph, taxonomy, learned tree) to PNG.

With Graphviz's ``dot`` on the PATH the picture is Graphviz's; otherwise a
built-in layered layout drawn with matplotlib: nodes in columns by their
longest path from a source (edges that close a cycle are drawn but do not
count), in order within a column to keep edges short.

>>> import tempfile, pathlib
>>> out = pathlib.Path(tempfile.mkdtemp()) / "g.png"
>>> draw_png({"a": {}, "b": {"label": "b\\nsupport 3"}}, [("a", "b", {"label": "0.5"})], out,
...          engine="builtin").name
'g.png'
"""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path
from typing import Mapping, Sequence

from kb.fileio import replace_file, save_figure

__all__ = ["draw_causal", "draw_explanation", "draw_learned_tree", "draw_png", "draw_taxonomy", "graphviz_available",
           "layers", "learned_tree_graph", "to_dot"]

Edge = tuple[str, str, Mapping]


def graphviz_available() -> bool:
    return shutil.which("dot") is not None


def _q(s: str) -> str:
    return '"' + str(s).replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def to_dot(nodes: Mapping[str, Mapping], edges: Sequence[Edge], *, title: str = "", rankdir: str = "LR") -> str:
    lines = [f"digraph G {{", f"  rankdir={rankdir}; node [shape=box, style=\"rounded,filled\", fontsize=10];"]
    if title:
        lines.append(f"  labelloc=t; label={_q(title)};")
    for n, attrs in nodes.items():
        lines.append(f"  {_q(n)} [label={_q(attrs.get('label', n))}, fillcolor={_q(attrs.get('color', '#e8eef7'))}];")
    for u, v, attrs in edges:
        style = "dashed" if attrs.get("style") == "dashed" else "solid"
        lab = f", label={_q(attrs['label'])}" if attrs.get("label") else ""
        lines.append(f"  {_q(u)} -> {_q(v)} [style={style}{lab}, fontsize=9];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def layers(nodes: Sequence[str], edges: Sequence[tuple[str, str]]) -> dict[str, int]:
    """Column of each node: the longest path to it from a source, back edges left out."""
    succ: dict[str, list[str]] = {n: [] for n in nodes}
    for u, v in edges:
        succ.setdefault(u, []).append(v)
        succ.setdefault(v, [])
    # depth-first search marks the edges that close a cycle
    state: dict[str, int] = {}
    forward: list[tuple[str, str]] = []
    for root in succ:
        if root in state:
            continue
        stack = [(root, iter(succ[root]))]
        state[root] = 1
        while stack:
            node, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                state[node] = 2
                stack.pop()
                continue
            if state.get(nxt) == 1:
                continue  # back edge
            forward.append((node, nxt))
            if nxt not in state:
                state[nxt] = 1
                stack.append((nxt, iter(succ[nxt])))
    indeg = {n: 0 for n in succ}
    for _, v in forward:
        indeg[v] += 1
    col = {n: 0 for n in succ}
    ready = [n for n in succ if indeg[n] == 0]
    fsucc: dict[str, list[str]] = {n: [] for n in succ}
    for u, v in forward:
        fsucc[u].append(v)
    while ready:
        n = ready.pop()
        for v in fsucc[n]:
            col[v] = max(col[v], col[n] + 1)
            indeg[v] -= 1
            if indeg[v] == 0:
                ready.append(v)
    return col


def _builtin(nodes: Mapping[str, Mapping], edges: Sequence[Edge], out: Path, title: str, rankdir: str) -> None:
    import matplotlib  # deliberate: matplotlib (heavy) loads only when a picture is drawn

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyArrowPatch

    names = list(nodes)
    col = layers(names, [(u, v) for u, v, _ in edges])
    columns: dict[int, list[str]] = {}
    for n in names:
        columns.setdefault(col[n], []).append(n)
    # a spanning forest (each node under its predecessor in the column before, if any):
    # leaves take consecutive slots, a parent sits at the middle of its children
    preds: dict[str, list[str]] = {n: [] for n in names}
    for u, v, _ in edges:
        preds[v].append(u)
    kids: dict[str, list[str]] = {n: [] for n in names}
    roots = []
    for n in names:
        before = [p for p in preds[n] if col[p] < col[n]]
        if before:
            kids[max(before, key=lambda p: col[p])].append(n)
        else:
            roots.append(n)
    pos_in: dict[str, float] = {}
    counter = [0.0]

    def place(n: str) -> float:
        if kids[n]:
            ys = [place(k) for k in kids[n]]
            pos_in[n] = sum(ys) / len(ys)
        else:
            pos_in[n] = counter[0]
            counter[0] += 1
        return pos_in[n]

    for r in roots:
        place(r)
    n_cols = max(columns) + 1
    n_rows = max(counter[0], 1)
    lines_per_node = max(len(str(a.get("label", n)).split("\n")) for n, a in nodes.items())
    if rankdir == "TB":
        xy = {n: (pos_in[n] * 3.2, -col[n] * (0.9 + 0.16 * lines_per_node)) for n in names}
        size = (max(6, 2.2 * n_rows), max(3, (0.9 + 0.16 * lines_per_node) * n_cols + 1))
    else:
        xy = {n: (col[n] * 3.6, -pos_in[n] * (0.6 + 0.3 * lines_per_node)) for n in names}
        size = (max(6, 3.1 * n_cols), max(3, (0.45 + 0.22 * lines_per_node) * n_rows + 1))
    fig, ax = plt.subplots(figsize=(min(size[0], 40), min(size[1], 40)))
    ax.axis("off")
    boxes = {}
    for n in names:
        a = nodes[n]
        x, y = xy[n]
        boxes[n] = ax.text(x, y, str(a.get("label", n)), ha="center", va="center", fontsize=7, zorder=3,
                           bbox=dict(boxstyle="round,pad=0.3", fc=a.get("color", "#e8eef7"), ec="#445"))
    for u, v, a in edges:
        arrow = FancyArrowPatch(xy[u], xy[v], arrowstyle="-|>", mutation_scale=9, lw=0.8,
                                ls="--" if a.get("style") == "dashed" else "-", color="#555",
                                connectionstyle="arc3,rad=0.25" if col[v] <= col[u] else "arc3,rad=0.0",
                                patchA=boxes[u], patchB=boxes[v], zorder=2)
        ax.add_patch(arrow)
        if a.get("label"):
            mx, my = (xy[u][0] + xy[v][0]) / 2, (xy[u][1] + xy[v][1]) / 2
            ax.text(mx, my, str(a["label"]), fontsize=6, color="#333", ha="center", va="center", zorder=4,
                    bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none", alpha=0.8))
    xs = [p[0] for p in xy.values()]
    ys = [p[1] for p in xy.values()]
    ax.set_xlim(min(xs) - 1.8, max(xs) + 1.8)
    ax.set_ylim(min(ys) - 0.8, max(ys) + 0.8)
    if title:
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    save_figure(fig, out, dpi=90)
    plt.close(fig)


def draw_png(nodes: Mapping[str, Mapping], edges: Sequence[Edge], png: str | Path, *, title: str = "",
             rankdir: str = "LR", engine: str = "auto") -> str:
    """Draw to ``png``; returns the engine used (``graphviz`` or ``builtin``).

    ``nodes``: name -> {label, color}; ``edges``: (from, to, {label, style}) with style
    ``solid`` or ``dashed``; ``rankdir`` ``LR`` (left to right) or ``TB`` (top down).
    """
    out = Path(png)
    out.parent.mkdir(parents=True, exist_ok=True)
    if engine == "graphviz" or (engine == "auto" and graphviz_available()):
        drawn = subprocess.run(["dot", "-Tpng"], input=to_dot(nodes, edges, title=title, rankdir=rankdir).encode(),
                               check=True, capture_output=True, timeout=60)
        replace_file(out, drawn.stdout)
        return "graphviz"
    _builtin(nodes, edges, out, title, rankdir)
    return "builtin"


# ---------------------------------------------------------------- pictures of the KB

FAMILY_COLOURS = {"system-fault": "#f6d5d5", "external-exception": "#fbe8c8", "execution-failure": "#d9e8f6"}


def draw_causal(kb, png: str | Path, **kw) -> str:
    """The KB's causal graph: one box per node in a link (coloured by family), weights on the edges."""
    names: dict[str, dict] = {}
    for link in kb.causal:
        for n in (link.cause, link.effect):
            fam = kb.taxonomy[n].family if n in kb.taxonomy else ""
            names.setdefault(n, {"label": n, "color": FAMILY_COLOURS.get(fam, "#eeeeee")})
    edges = [(l.cause, l.effect, {"label": f"{l.weight:g}"}) for l in kb.causal]
    return draw_png(names, edges, png, title=f"causal graph: {len(edges)} links", **kw)


def draw_taxonomy(kb, png: str | Path, **kw) -> str:
    """The error taxonomy as a tree, top down."""
    nodes = {n.name: {"label": f"{n.name}\n[{n.level}]", "color": FAMILY_COLOURS.get(n.family, "#eeeeee")}
             for n in kb.taxonomy}
    edges = [(n.parent, n.name, {}) for n in kb.taxonomy if n.parent]
    return draw_png(nodes, edges, png, title=f"taxonomy: {len(nodes)} nodes", rankdir="LR", **kw)


def draw_explanation(answer, png: str | Path, top: int | None = None, **kw) -> str:
    """The chains of an explanation: causes left, the failure right; each edge its judgement."""
    chains = answer.chains[:top] if top else answer.chains
    nodes: dict[str, dict] = {}
    edges: dict[tuple[str, str], dict] = {}
    roots: set[str] = set()
    for ch in chains:  # most plausible first: a root keeps the score of its best chain
        for n in ch.nodes:
            nodes.setdefault(n, {"label": n, "color": "#d9e8f6"})
        if ch.nodes[0] not in roots:
            roots.add(ch.nodes[0])
            nodes[ch.nodes[0]] = {"label": f"{ch.nodes[0]}\nscore {ch.score:.3f}", "color": "#fbe8c8"}
        for (u, v), lj in zip(zip(ch.nodes, ch.nodes[1:]), ch.links):
            weight = getattr(lj, "weight", None)
            edges.setdefault((u, v), {"label": lj.status + (f" w={weight:g}" if weight is not None else ""),
                                      "style": "dashed" if lj.status == "unknown" else "solid"})
    nodes[answer.failure] = {"label": answer.failure, "color": "#f6d5d5"}
    return draw_png(nodes, [(u, v, a) for (u, v), a in edges.items()], png,
                    title=f"what could have caused {answer.failure}? ({len(chains)} chains)", **kw)


def _interval(cuts, k: int) -> str:
    cuts = [float(c) for c in cuts]
    if k == 0:
        return f"< {cuts[0]:.3g}"
    if k >= len(cuts):
        return f"≥ {cuts[-1]:.3g}"
    return f"[{cuts[k - 1]:.3g}, {cuts[k]:.3g}["


def draw_learned_tree(model, png: str | Path, *, title: str = "", feature_names=None, **kw) -> str:
    """A fitted CONDIS or SKIL model as a tree: each test node its feature and support, each
    edge its interval, each leaf (or SKIL concept) the values it closes, its support and error."""
    nodes, edges = learned_tree_graph(model, feature_names)
    return draw_png(nodes, edges, png, title=title, rankdir="TB", **kw)


def learned_tree_graph(model, feature_names=None) -> tuple[dict[str, dict], list[Edge]]:
    """The nodes (with labels) and edges (with intervals) :func:`draw_learned_tree` draws."""
    root = model.tree_
    names = list(feature_names) if feature_names is not None else model._feature_names()
    nodes: dict[str, dict] = {}
    edges: list[Edge] = []

    def values(d: Mapping[str, str]) -> str:
        return "\n".join(f"{a} = {v}" for a, v in d.items())

    def rec(node) -> str:
        key = f"n{node.id}"
        concept = values(node.closed) if node.closed else ""
        if node.children:
            feat = names[node.feature] if node.feature is not None and node.feature < len(names) else "?"
            label = (concept + "\n" if concept else "") + f"test: {feat}\nsupport {node.n}"
            nodes[key] = {"label": label, "color": "#fbe8c8" if concept else "#e8eef7"}
            for k, child in enumerate(node.children):
                edges.append((key, rec(child), {"label": _interval(node.cuts, k) if node.cuts is not None else ""}))
        else:
            shown = concept or values(node.description)
            nodes[key] = {"label": f"{shown}\nsupport {node.n}, error {node.error:.2f}",
                          "color": "#d9f0d9" if concept else "#eeeeee"}
        return key

    rec(root)
    return nodes, edges
