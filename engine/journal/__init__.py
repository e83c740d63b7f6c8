"""The supervision journal: every step of a supervised run, in SQLite, and "why?" queries over it.

- :mod:`.schema`: the tables, :class:`JournalError`, reading rows;
- :mod:`.store`: :class:`Journal`, which the supervisor writes (one transaction per event);
- :mod:`.explain`: :func:`explain_event` (any event of a failure episode, answered across all
  layers at once), :func:`truth_rows`, :func:`failure_events`;
- :mod:`.render`: the answers as text; :mod:`.plot`: a trace against its band (Fig. 19).

>>> import tempfile, os
>>> path = os.path.join(tempfile.mkdtemp(), "j.db")
>>> with Journal(path) as j:
...     run = j.start_run("demo-plan", seed=1)
...     ev = j.record("deviation", run=run, node="approach-ungrasp", episode="e1",
...                   deviation={"operation": "approach-ungrasp", "channel": "Fy",
...                              "sample": 7, "value": -40.0, "low": -12.0,
...                              "high": 10.0, "amount": 28.0})
>>> explain_event(path, ev)["detection"]["channel"]
'Fy'
"""
from kb.model import CHANNELS

from .explain import explain_event, failure_events, truth_rows
from .plot import plot_event, plot_trace_band, trace_figure
from .render import render_explanation, render_truth
from .schema import SCHEMA_VERSION, JournalError, open_readonly, read_truth
from .store import Journal

__all__ = ["Journal", "JournalError", "SCHEMA_VERSION", "explain_event", "render_explanation",
           "plot_event", "plot_trace_band", "trace_figure", "CHANNELS", "truth_rows", "render_truth",
           "failure_events", "open_readonly", "read_truth"]
