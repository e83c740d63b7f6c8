"""A campaign's report as people read it: ``summary.md`` and the PNGs (confusion matrices, operating curve)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from kb.fileio import save_figure

__all__ = ["render_summary", "write_plots"]


def _f(v: Any) -> str:
    return "-" if v is None else (f"{v:g}" if isinstance(v, (int, float)) else str(v))


def render_summary(report: dict) -> str:
    """``summary.md``: the campaign's tables."""
    lines = [f"# Campaign: {report['plan']}, {report['runs']} runs, seed {report['seed']}", ""]
    lines += ["Figures from the journal's ground truth (what the simulation labelled) against the "
              "supervisor's events.", ""]
    lines += ["| band k | recall % | missed | false stops /100 motions | failure type % | system faults named % "
              "| cause top-1 % | top-3 % | moving vs still % | recovered or rightly escalated % |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for k, r in report["results"].items():
        d, c, ca, rc = r["detection"], r["classification"], r["cause"], r["recovery"]
        lines.append(f"| {k} | {_f(d['recall_pct'])} | {d['missed']} | {_f(d['false_stops_per_100_motions'])} | "
                     f"{_f(c['failure_type_pct'])} | {_f(c['system_fault_named_pct'])} | {_f(ca['top1_pct'])} | "
                     f"{_f(ca['top3_pct'])} | {_f(ca['moving_vs_still_pct'])} | "
                     f"{_f(rc['recovered_or_rightly_escalated_pct'])} |")
    k0, r = next(iter(report["results"].items()))
    d, rc = r["detection"], r["recovery"]
    lines += ["", f"## Detection (band k {k0})", "",
              f"- real failures {d['real_failures']}: confirmed {d['confirmed']} (of which found at a later node "
              f"{d['detected_later']}), stopped but not confirmed {d['stopped_not_confirmed']}, missed {d['missed']}",
              f"- provoked but nothing really failed (no contact above the labeller's threshold): "
              f"{d['provoked_without_failure']}",
              f"- false stops {d['false_stops']} (confirmed {d['false_stops_confirmed']}) in {d['nominal_motions']} "
              f"nominal motions; other false alarms {d['other_false_alarms']}",
              f"- detection delay: mean {_f(d['delay_samples_mean'])} samples, max {_f(d['delay_samples_max'])}",
              "", f"## Recovery (band k {k0})", "",
              "| recovered | recovered, unsuitable strategy | escalated rightly | escalated wrongly | unresolved "
              "| retries (mean) | simulated time lost per failure (s) |", "|---|---|---|---|---|---|---|",
              f"| {rc['recovered']} | {rc['recovered_unsuitable']} | {rc['escalated_rightly']} | "
              f"{rc['escalated_wrongly']} | {rc['unresolved']} | {_f(rc['retries_mean'])} | "
              f"{_f(rc['sim_time_lost_per_failure_s'])} |",
              "", f"## Per kind of truth (band k {k0})", "",
              "| kind | real failures | confirmed | missed | failure type right | cause top-1 |",
              "|---|---|---|---|---|---|"]
    for kind, x in r["per_kind"].items():
        lines.append(f"| {kind} | {x['real']} | {x['confirmed']} | {x['missed']} | "
                     f"{x['type_right']}/{x['type_n']} | {x['cause_top1']}/{x['cause_n']} |")
    lines += ["", f"## Confusion per operation (band k {k0}; rows: real, columns: the supervisor's class)", ""]
    for op, m in sorted(r["classification"]["confusion"].items(), key=lambda x: str(x[0])):
        cols = sorted({c for row in m.values() for c in row})
        lines += [f"### {op}", "", "| real \\ supervisor | " + " | ".join(cols) + " |",
                  "|---" * (len(cols) + 1) + "|"]
        for real_c in sorted(m):
            lines.append(f"| {real_c} | " + " | ".join(str(m[real_c].get(c, 0)) for c in cols) + " |")
        lines.append("")
    return "\n".join(lines) + "\n"


def write_plots(report: dict, out: Path) -> list[str]:
    """The confusion matrix of each operation and the operating curve as PNGs in ``out``; their names."""
    import matplotlib  # deliberate: matplotlib (heavy) loads only when a picture is drawn

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    r = next(iter(report["results"].values()))
    for op, m in sorted(r["classification"]["confusion"].items(), key=lambda x: str(x[0])):
        rows_ = sorted(m)
        cols = sorted({c for row in m.values() for c in row})
        a = np.array([[m[i].get(j, 0) for j in cols] for i in rows_], dtype=float)
        fig, ax = plt.subplots(figsize=(1.2 + 1.1 * len(cols), 1.2 + 0.6 * len(rows_)))
        ax.imshow(a, cmap="Blues")
        ax.set_xticks(range(len(cols)), cols, rotation=35, ha="right", fontsize=8)
        ax.set_yticks(range(len(rows_)), rows_, fontsize=8)
        for i in range(len(rows_)):
            for j in range(len(cols)):
                ax.text(j, i, int(a[i, j]), ha="center", va="center", fontsize=8)
        ax.set_xlabel("supervisor's class", fontsize=8)
        ax.set_ylabel("real", fontsize=8)
        ax.set_title(f"{op}", fontsize=9)
        fig.tight_layout()
        png = out / f"confusion-{op}.png"
        save_figure(fig, png, dpi=80)
        plt.close(fig)
        written.append(png.name)
    curve = [c for c in report["operating_curve"] if c["recall"] is not None]
    fig, ax = plt.subplots(figsize=(4.5, 3.5))
    ax.plot([c["false_stops_per_100"] or 0 for c in curve], [c["recall"] for c in curve], "o-")
    for c in curve:
        ax.annotate(f"k={c['band_k']}", (c["false_stops_per_100"] or 0, c["recall"]), fontsize=7)
    ax.set_xlabel("false stops per 100 nominal motions")
    ax.set_ylabel("detection recall (%)")
    ax.set_title("monitor operating curve", fontsize=9)
    fig.tight_layout()
    save_figure(fig, out / "operating-curve.png", dpi=80)
    plt.close(fig)
    written.append("operating-curve.png")
    return written
