"""The execution supervisor (paper §II): dispatcher, execution monitor, diagnoser, recovery.

- :mod:`.dispatcher`: :class:`Supervisor`, the plan walk and the execution of nodes and stages;
- :mod:`.monitor`: the execution monitor (preconditions, intended effects, a deviation's evidence);
- :mod:`.diagnoser`: classification by the learned and hand rules, failure confirmation;
  :mod:`.abstention` (stopping at the level the evidence supports), :mod:`.explanation`
  (causal chains);
- :mod:`.recovery`: recovery choice, sub-plans, escalation up the plan and to the human operator;
- :mod:`.questions`: the questions to the human operator and what the answers change;
- :mod:`.world`: the world model; :mod:`.reports`: the run and failure reports;
- :mod:`.cellport`: the cell port protocol; :mod:`.frameport`: the port over the frame system;
- :mod:`.harness`: the simulated cell as a bench (the only supervisor-side user of ``cell.sim``),
  :mod:`.truth`: its ground truth linked to the reports; :mod:`.remote`: a cell served over OPC UA.
"""
from engine.supervisor.dispatcher import Supervisor
from engine.supervisor.reports import FailureReport, RunReport

__all__ = ["Supervisor", "RunReport", "FailureReport"]
