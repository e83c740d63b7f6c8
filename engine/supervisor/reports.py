"""What a supervised run reports to the user: the run and failure reports and their JSON.

A :class:`RunReport` is what :meth:`~engine.supervisor.dispatcher.Supervisor.run_plan`
returns (``report.json``, ``cellsup run --json``); each failure episode in it is a
:class:`FailureReport`. :func:`trace_record` is the journal's record of a guarded
motion's force/torque trace with the band it was checked against.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["FailureReport", "RunReport", "trace_record"]


@dataclass
class FailureReport:
    """One failure episode as the user sees it (``report.json``, ``--json``)."""

    episode: str
    node: str
    operation: str | None
    kind: str
    event: int                        # journal event id: `cellsup explain --event ID`
    detection: dict | None
    diagnosis: dict
    recoveries: list[dict] = field(default_factory=list)
    outcome: str = "pending"          # recovered | escalated | not-confirmed
    operator: dict | None = None      # the human operator's classification, when asked for one
    escalated_from: str | None = None
    requests: list[dict] = field(default_factory=list)   # "clear the cell", "replan" and the answers

    def to_dict(self) -> dict:
        return {"episode": self.episode, "node": self.node, "operation": self.operation,
                "kind": self.kind, "event": self.event, "detection": self.detection,
                "classification": self.diagnosis.get("levels"),
                "failure": self.diagnosis.get("failure"), "also": self.diagnosis.get("also") or [],
                "family": self.diagnosis.get("family"),
                "attributes": self.diagnosis.get("attributes"), "source": self.diagnosis.get("source"),
                "support": self.diagnosis.get("support"),
                "explanation": self.diagnosis.get("causes", [])[:3],
                "recoveries": self.recoveries, "outcome": self.outcome, "operator": self.operator,
                "requests": self.requests, "escalated_from": self.escalated_from}


@dataclass
class RunReport:
    """What happened in one supervised run of a plan."""

    plan: str
    run: int
    status: str                        # succeeded | recovered | escalated
    states: dict[str, str]
    failures: list[FailureReport]
    journal: str
    duration_s: float
    escalation: dict | None = None
    relearned: list[dict] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"plan": self.plan, "run": self.run, "status": self.status, "states": self.states,
                "failures": [f.to_dict() for f in self.failures], "journal": self.journal,
                "duration_s": round(self.duration_s, 3), "escalation": self.escalation,
                "relearned": self.relearned}


def trace_record(operation: str, execution: Any, band: Any) -> dict:
    """The journal's record of ``execution``'s trace (or its window), with the part of
    ``band`` it covers."""
    trace = execution.trace if execution.trace is not None else execution.window
    rec: dict = {"operation": operation, "trace": trace}
    if band is not None and trace is not None and getattr(band, "low", None) is not None:
        n = min(len(band.low), len(trace))
        rec.update(band_low=band.low[:n], band_high=band.high[:n], band_mean=band.mean[:n])
    return rec
