"""The hold after a stop is read once (ExecutionMonitor.hold): the probe's choice and the
diagnosis's contact evidence come from that one reading, as they did when each made it."""
from __future__ import annotations

import numpy as np

from engine.plans import PlanNode
from engine.supervisor.monitor import Symptom, hold_evidence, object_motion


def _symptom(trace, hold=None, probe=None):
    return Symptom(kind="deviation", node=PlanNode(id="n1", operator="transfer"), operation="transfer",
                   breach={"channel": "Fz", "sample": 8, "amount": 40.0}, trace=trace,
                   sensors={"gripper-state": "closed"}, direction=np.array([0.0, 0.0, 1.0]), hold=hold,
                   probe=probe)


def test_the_evidence_from_a_reading_made_before_is_the_evidence_made_afresh():
    trace = np.zeros((30, 6))
    trace[12:, 2] = np.linspace(80.0, 95.0, 18)
    trace[12:, 0] = 6.0
    probe = {"trace": np.full((12, 6), 78.0), "backoff_samples": 6}
    for p in (None, probe):
        fresh = hold_evidence(_symptom(trace, probe=p))
        reading = object_motion(trace, 8, np.array([0.0, 0.0, 1.0]))
        assert reading[0] in ("still", "moving")
        kept = dict(reading[1])
        given = hold_evidence(_symptom(trace, hold=reading, probe=p))
        assert given == fresh
        # the diagnosis writes into its contact record: the reading it was given stays as it was
        given[1]["end_force"] = 1.0
        assert reading[1] == kept
