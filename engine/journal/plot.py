"""The journal's pictures: a failure's trace against the operation's nominal band (as Fig. 19).

matplotlib is imported inside the functions, so reading a journal does not pay for it.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import numpy as np

from kb.fileio import save_figure
from kb.model import CHANNELS

from .explain import explain_event
from .schema import JournalError

__all__ = ["plot_event", "plot_trace_band", "trace_figure"]


def plot_event(journal_path: str | Path, event_id: int, png: str | Path) -> Path:
    """Plot the failure's trace against the operation's nominal band (as Fig. 19) to ``png``.

    The title says the diagnosis and its most plausible cause; the monitor's limit,
    the detection sample (where the move was stopped) and the samples recorded
    after the stop are drawn and named in the legend.
    Raises :class:`JournalError` (``JN104``) when the event's episode has no trace.
    """
    ex = explain_event(journal_path, event_id, include_trace=True)
    tr = ex.get("trace")
    if not tr or not tr.get("trace"):
        raise JournalError(f"event {event_id} has no recorded trace to plot", path=str(journal_path), code="JN104")
    diag = ex.get("diagnosis") or {}
    causes = ex.get("causes") or []
    title = f"event {event_id} at {ex.get('node')}: {diag.get('summary') or diag.get('failure') or 'failure'}"
    if causes and causes[0].get("nodes"):
        title += f", caused by {causes[0]['nodes'][0]}"
    return plot_trace_band(tr, png, detection=ex.get("detection"), title=title)


def _limit_lines(detection: Mapping | None, channels: list[str], trace) -> dict[int, list[float]]:
    """Where the monitor's condition would hold, per channel index (tare: the move's first sample)."""
    if not detection or detection.get("kind") != "condition" or detection.get("high") is None:
        return {}
    ch, high = str(detection.get("channel")), float(detection["high"])
    tare = trace[0] if len(trace) else None
    if ch in ("any_force", "any_torque"):
        idx = [i for i, c in enumerate(channels) if c.startswith("F" if ch == "any_force" else "T")]
    elif ch in channels:
        idx = [channels.index(ch)]
    else:
        return {}
    return {i: [float(tare[i]) - high, float(tare[i]) + high] if tare is not None else [-high, high] for i in idx}


def plot_trace_band(tr: Mapping[str, Any], png: str | Path, *, detection: Mapping | None = None,
                    title: str = "") -> Path:
    """Draw :func:`trace_figure` to ``png``."""
    import matplotlib.pyplot as plt  # deliberate: matplotlib (heavy) loads only when a picture is drawn

    fig = trace_figure(tr, detection=detection, title=title)
    out = Path(png)
    out.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, out, dpi=90)
    plt.close(fig)
    return out


def trace_figure(tr: Mapping[str, Any], *, detection: Mapping | None = None, title: str = ""):
    """Each channel's trace with its nominal band shaded, the detection marked (a matplotlib figure).

    The detection sample is where the low-level monitor stopped the move; the
    samples after it (recorded while the stop takes effect and the arm holds)
    are shaded. A condition's limit (e.g. ``any_force > 30 N`` from the move's
    start) is drawn as dotted lines on the channels it watches.
    """
    import matplotlib  # deliberate: matplotlib (heavy) loads only when a picture is drawn

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    trace = np.asarray(tr["trace"], dtype=float)
    channels = list(tr.get("channels") or CHANNELS)
    low = np.asarray(tr["band_low"], dtype=float) if tr.get("band_low") is not None else None
    high = np.asarray(tr["band_high"], dtype=float) if tr.get("band_high") is not None else None
    stop = int(detection["sample"]) if detection and detection.get("sample") is not None else None
    limits = _limit_lines(detection, channels, trace)
    limit_name = (f"monitor limit: {detection.get('channel')} > {float(detection['high']):g} "
                  f"{'N' if str(detection.get('channel')).endswith('force') else 'N·m'} from the move's start"
                  if limits else None)
    marked = None  # the channel that tripped the monitor
    if stop is not None and 0 <= stop < len(trace):
        if limits:
            marked = max(limits, key=lambda i: abs(trace[stop, i] - trace[0, i]))
        elif str(detection.get("channel")) in channels:
            marked = channels.index(str(detection.get("channel")))
    fig, axes = plt.subplots(2, 3, figsize=(12, 6), sharex=True)
    t = np.arange(len(trace))
    handles: dict[str, Any] = {}
    for c, ax in enumerate(axes.ravel()):
        if c >= trace.shape[1]:
            ax.axis("off")
            continue
        if low is not None and high is not None and low.ndim == 2:
            n = min(len(low), len(trace))
            handles["nominal band (mean ± k·std)"] = ax.fill_between(
                np.arange(n), low[:n, c], high[:n, c], color="tab:green", alpha=0.25)
        if stop is not None and stop < len(trace) - 1:
            handles[f"recorded after the stop (samples {stop + 1}–{len(trace) - 1})"] = ax.axvspan(
                stop + 0.5, len(trace) - 1, color="0.85", alpha=0.6, lw=0)
        (handles["trace"],) = ax.plot(t, trace[:, c], color="tab:blue", lw=1.2)
        for y in limits.get(c, []):
            (handles[limit_name],) = ax.plot([0, len(trace) - 1], [y, y], color="tab:orange", ls=":", lw=1.2)
        ch = channels[c] if c < len(channels) else str(c)
        if stop is not None:
            handles[f"detection: move stopped at sample {stop}"] = ax.axvline(stop, color="tab:red", lw=1.0,
                                                                              ls="--")
            if 0 <= stop < len(trace) and c == marked:
                (handles["detected value"],) = ax.plot([stop], [trace[stop, c]], "o", color="tab:red")
        ax.set_title(ch + (" (N)" if ch.startswith("F") else " (N·m)"), fontsize=9)
        ax.tick_params(labelsize=8)
    from matplotlib.ticker import MaxNLocator  # deliberate: matplotlib (heavy) loads only when a picture is drawn

    for ax in axes[1]:
        ax.set_xlabel("sample", fontsize=9)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    return fig
