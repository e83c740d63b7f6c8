"""Ground truth against the supervisor's reports: which failure event reported which real failure.

The harness labels every node run with what really happened in the simulation
(:class:`~engine.supervisor.harness.SimHarness`); after the run,
:func:`link_failures` links each labelled node run to the ``failure`` event the
supervisor journalled for it, or to none (a missed failure), before the rows go
to the journal's ``truth`` table.
"""
from __future__ import annotations

__all__ = ["link_failures"]


def link_failures(truth: list[dict], events: list[dict]) -> list[dict]:
    """The run's truth rows (``truth``), each with the failure event (of ``events``, the run's
    journalled ``failure`` events) the supervisor reported for it.

    A failure event recorded while a node ran is that node run's report. One recorded
    where nothing really failed goes to the latest earlier real failure of the run not
    yet reported (a part lost in the transfer and found missing at the next check:
    ``link`` is then ``later``); with none, it stays a false stop (no truth row names it).
    """
    events = list(events)
    rows = [dict(r, event=None, link=None, events=[]) for r in truth]
    loose = []
    for e in events:
        home = next((r for r in rows if r["first_event"] < e["id"] <= r["last_event"]), None)
        if home is not None and (home["failure"] or home["in_recovery"]):
            # a recovery step's own failure belongs to that step (its sub-plan failed);
            # of several failure events in one node run, the last is the supervisor's
            # final word on it (a band breach, then the signal found bad)
            home["events"].append(e["id"])
            home["event"], home["link"] = e["id"], "same-node"
        else:
            loose.append((e, home))
    for e, home in loose:
        earlier = [r for r in rows if r["failure"] and r["event"] is None and r["last_event"] < e["id"]]
        faulty = [r for r in rows if r["faults"] and r["last_event"] < e["id"]] \
            if home is not None and home["faults_active"] else []
        if faulty:
            # an injected fault lasts: what the supervisor says of it on a later try (the
            # signal found bad after a retry) is its last word on that fault
            r = faulty[-1]
            r["event"], r["link"] = e["id"], r["link"] or "later"
            r["events"].append(e["id"])
        elif earlier:
            r = earlier[-1]
            r["event"], r["link"] = e["id"], "later"
            r["events"].append(e["id"])
        elif home is not None:
            home["events"].append(e["id"])
            if home["event"] is None:
                home["event"], home["link"] = e["id"], "same-node"
    return rows
