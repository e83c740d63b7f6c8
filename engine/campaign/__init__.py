"""Campaigns: many supervised runs on the simulated cell, scored against the ground truth.

:func:`run_campaign` runs a plan ``runs`` times under the supervisor. Each run
draws, from its own seed, what to provoke and which system faults to inject at
which nodes (a :class:`Mix`), runs the plan through the simulation harness,
and leaves in one journal what the supervisor did (its events) and what really
happened (the harness's ``truth`` table). :func:`score_journal` then computes
every figure from those two tables alone, never from the supervisor's own run
reports:

- **detection**: recall (real failures whose failure event the supervisor
  confirmed), missed failures, false stops (deviations raised where nothing
  really failed, confirmed or not) per 100 nominal motions, detection delay
  in samples (breach sample minus the first contact of the real failure);
- **classification**: failure type and affected body against the labels, a
  confusion matrix per operation, system faults named as system faults;
- **cause**: top-1/top-3 of the explanation's root causes against the
  provoked cause (:data:`engine.supervisor.harness.TRUE_CAUSE`), and moving
  versus still objects;
- **recovery**: recovered (with a strategy that suits the real cause, or
  not), escalated rightly (a system fault, or no strategy that suits the
  cause is listed anywhere from the failed node up), escalated wrongly, left
  unresolved; retries used; simulated time lost per failure.

With several ``band_k`` values the whole campaign is run once per value, on
the same draws, giving one point of the monitor's operating curve (recall
against false stops) per value. Same arguments, same report.
"""
from .mix import CampaignError, Mix, MixItem, default_mix
from .report import render_summary
from .runner import OUTPUTS, check_campaign, progress_printer, run_campaign
from .scoring import ACCEPTED_CAUSES, SUITABLE, score_journal

__all__ = ["run_campaign", "check_campaign", "score_journal", "Mix", "MixItem", "CampaignError", "default_mix",
           "SUITABLE", "ACCEPTED_CAUSES", "render_summary", "progress_printer", "OUTPUTS"]
