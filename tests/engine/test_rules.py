"""The hand-written rules of kb/rules/*.clp, run in the real engine with the built-in KB.

Each test asserts the situation the supervisor would (plan node, sensors,
world, deviation, classifications), runs, and reads the facts back.
"""
from __future__ import annotations

import re

import pytest

from engine.clips import Engine, builtin_rule_files
from engine.supervisor.recovery import STILL_BY_PROBE




@pytest.fixture
def eng(kb):
    return Engine(kb, record=True)


def situation(eng, *, node="n1", operator="transfer", state="running", sensors=None, world=(),
              deviation=True, episode=1, classes=None):
    eng.assert_fact("plan-node", id=node, operator=operator, state=state)
    for name, value in (sensors or {}).items():
        eng.assert_fact("sensor", name=name, value=value)
    for rel, *args in world:
        eng.assert_fact("world", relation=rel, args=list(args))
    if deviation:
        eng.assert_fact("deviation", episode=episode, node=node, operation=operator,
                        channel="Fz", sample=40, amount=12.0)
    for attribute, value in (classes or {}).items():
        eng.assert_fact("classification", episode=episode, attribute=attribute, value=value,
                        rule="learned-test", support=5, error=0.0)
    eng.run()


def diagnoses(eng, episode=1, source=None):
    return {f["failure"] for f in eng.facts("diagnosis")
            if f["episode"] == episode and (source is None or f["source"] == source)}


def proposals(eng, episode=1):
    return sorted(((f["priority"], f["strategy"]) for f in eng.facts("recovery-proposal")
                   if f["episode"] == episode), reverse=True)


def state(eng, node="n1"):
    return [f["state"] for f in eng.facts("plan-node") if f["id"] == node][0]


# -- the rule files ---------------------------------------------------------------

def test_rule_files_are_split_by_concern_with_prefixed_names(eng):
    names = [p.name for p in builtin_rule_files()]
    assert names == ["00-templates.clp", "10-salience.clp", "20-monitoring.clp",
                     "30-diagnosis.clp", "40-recovery.clp", "50-concurrency.clp"]
    for path, rules in eng.rules_by_file.items():
        prefix = {"20-monitoring.clp": "mon-", "30-diagnosis.clp": "diag-", "40-recovery.clp": "rec-",
                  "50-concurrency.clp": "conc-"}.get(
            path.rsplit("/", 1)[-1])
        if prefix:
            assert rules and all(r.startswith(prefix) for r in rules), (path, rules)
    for path in builtin_rule_files():
        assert path.read_text().startswith(f";;; {path.name} --"), f"{path.name} lacks its header comment"


def test_rules_name_only_taxonomy_nodes_and_known_strategies(kb):
    """A misspelt failure or strategy in a rule would never fire; catch it here."""
    text = "\n".join(p.read_text() for p in builtin_rule_files())
    failures = set(re.findall(r"\(failure ([a-z][\w-]*)\)", text))
    failures |= set(re.findall(r"\(taxonomy-node \(name ([a-z][\w-]*)\)", text))
    for alt in re.findall(r"\(failure \?f&([a-z|-]+)\)", text):
        failures |= set(alt.split("|"))
    assert failures and failures <= set(kb.taxonomy.nodes), failures - set(kb.taxonomy.nodes)
    strategies = set(re.findall(r"\(strategy ([a-z][\w-]*)\)", text)) - {"none"}
    assert strategies and strategies <= set(kb.strategies), strategies - set(kb.strategies)


def test_plan_node_state_is_a_checked_lifecycle(eng):
    with pytest.raises(ValueError):
        eng.assert_fact("plan-node", id="n9", operator="grasp", state="finished")


# -- monitoring -------------------------------------------------------------------

def test_mon_precondition_not_met_fails_the_pending_node(eng):
    eng.assert_fact("plan-node", id="g1", operator="grasp", state="pending")
    eng.assert_fact("condition", node="g1", kind="precondition", relation="at", args=["robot-1", "feeder-1"])
    eng.assert_fact("condition", node="g1", kind="precondition", relation="holding", args=["robot-1", "part-1"],
                    holds="FALSE")
    eng.assert_fact("world", relation="holding", args=["robot-1", "part-1"])
    eng.assert_fact("monitor-request", node="g1", phase="before")
    eng.run()
    devs = sorted(tuple(f["literal"]) for f in eng.facts("deviation"))
    assert devs == [("at", "robot-1", "feeder-1"), ("not", "holding", "robot-1", "part-1")]
    assert {f["kind"] for f in eng.facts("deviation")} == {"precondition"}
    assert state(eng, "g1") == "failed"
    assert eng.facts("monitor-request") == []            # the request is answered
    assert "precondition-not-met" in diagnoses(eng, "g1-before")


def test_mon_sensor_precondition_is_checked_against_the_sensor_reading(eng, kb):
    """(sensor tool-attached gripper-1) before a grasp: the tool sensor reads gripper-2, so the
    node fails before it runs and the hand rule calls it a wrong tool (no world literal needed)."""
    eng.assert_fact("plan-node", id="g1", operator="grasp", state="pending")
    eng.assert_fact("sensor", name="tool-attached", value="gripper-2")
    eng.assert_fact("sensor", name="jig-present", value="true")
    eng.assert_fact("condition", node="g1", kind="precondition", relation="sensor",
                    args=["tool-attached", "gripper-1"])
    eng.assert_fact("condition", node="g1", kind="precondition", relation="sensor", args=["jig-present", "true"])
    eng.assert_fact("monitor-request", node="g1", phase="before")
    eng.run()
    devs = [tuple(f["literal"]) for f in eng.facts("deviation")]
    assert devs == [("sensor", "tool-attached", "gripper-1")]      # the jig reading holds
    assert state(eng, "g1") == "failed"
    found = {f["failure"]: f for f in eng.facts("diagnosis") if f["episode"] == "g1-before"}
    assert found["wrong-tool-attached"]["source"] == "hand"
    assert set(kb.taxonomy.path("wrong-tool-attached")) <= set(found)
    assert proposals(eng, "g1-before")[0] == (90, "exchange-tool")


def test_mon_preconditions_met_gives_no_deviation(eng):
    eng.assert_fact("plan-node", id="g1", operator="grasp", state="pending")
    eng.assert_fact("condition", node="g1", kind="precondition", relation="at", args=["robot-1", "feeder-1"])
    eng.assert_fact("world", relation="at", args=["robot-1", "feeder-1"])
    eng.assert_fact("monitor-request", node="g1", phase="before")
    eng.run()
    assert eng.facts("deviation") == [] and state(eng, "g1") == "pending"


def test_mon_intended_effect_not_confirmed_after_success(eng):
    eng.assert_fact("plan-node", id="p1", operator="grasp", state="succeeded")
    eng.assert_fact("condition", node="p1", kind="intended-effect", relation="holding", args=["robot-1", "part-1"])
    eng.assert_fact("monitor-request", node="p1", phase="after")
    eng.run()
    (dev,) = eng.facts("deviation")
    assert (dev["kind"], dev["episode"], dev["literal"]) == ("intended-effect", "p1-after",
                                                          ["holding", "robot-1", "part-1"])
    assert state(eng, "p1") == "failed"
    assert "intended-effect-not-achieved" in diagnoses(eng, "p1-after")


def test_mon_ft_signal_fault_during_a_primitive(eng):
    situation(eng, sensors={"ft-signal": "frozen"}, deviation=False)
    (dev,) = eng.facts("deviation")
    assert (dev["kind"], dev["channel"], dev["literal"]) == ("signal", "ft-signal", ["ft-signal", "frozen"])
    assert state(eng) == "failed"
    assert "ft-frozen" in diagnoses(eng, "n1-ft-signal")


def test_mon_sensory_deviation_fails_running_node(eng):
    situation(eng, sensors={"ft-signal": "ok"})
    assert state(eng) == "failed"
    assert "deviation-detected" in diagnoses(eng)


# -- hand diagnosis -----------------------------------------------------------------

@pytest.mark.parametrize("operator, sensors, world, failure", [
    ("approach-grasp", {"tool-attached": "gripper-2"}, [("tool-required", "gripper-1")], "wrong-tool-attached"),
    ("approach-grasp", {"feeder-stock": "false"}, [], "feeder-empty"),
    ("grasp", {"part-in-feeder": "false", "feeder-stock": "true"}, [], "part-missing"),
    ("approach-grasp", {"feeder-problem": "true"}, [], "feeder-faulty"),
    ("approach-ungrasp", {"jig-present": "false"}, [], "jig-missing"),
    ("grasp", {"gripper-state": "open"}, [], "gripper-does-not-close"),
    ("grasp", {"gripper-state": "closed"}, [], "part-not-grasped"),
    ("transfer", {"gripper-state": "closed"}, [("holding", "robot-1", "part-1")], "part-lost"),
    ("transfer", {"controller": "timeout"}, [], "controller-not-answering"),
    ("transfer", {"controller": "disconnected"}, [], "connection-lost"),
    ("transfer", {"ft-signal": "dropout"}, [], "ft-dropout"),
])
def test_diag_from_discrete_sensors(eng, kb, operator, sensors, world, failure):
    situation(eng, operator=operator, sensors=sensors, world=world)
    found = diagnoses(eng, source="hand")
    assert failure in found
    # ... at every level of detail up to the family root.
    assert set(kb.taxonomy.path(failure)) <= found
    levels = {f["failure"]: f["level"] for f in eng.facts("diagnosis") if f["episode"] == 1}
    assert levels[failure] == kb.taxonomy.nodes[failure].level


def test_diag_nominal_sensors_say_nothing(eng):
    situation(eng, operator="grasp", sensors={"gripper-state": "clamping", "feeder-stock": "true",
                                              "jig-present": "true", "ft-signal": "ok", "controller": "ok"})
    assert diagnoses(eng) == {"deviation-detected", "execution-failure"}


def test_diag_learned_classification_maps_onto_the_taxonomy(eng, kb):
    situation(eng, operator="approach-ungrasp",
              classes={"behavior": "failure", "failure_type": "collision", "collision_type": "front"})
    found = diagnoses(eng, source="learned")
    assert "front-collision" in found
    assert set(kb.taxonomy.path("front-collision")) <= diagnoses(eng)
    fired = {f.rule for f in eng.firings}
    assert {"diag-from-classification", "diag-generalise"} <= fired
    # The firing record says which classification facts the diagnosis came from.
    from_class = [f for f in eng.firings if f.rule == "diag-from-classification"
                  and f.asserted and f.asserted[0]["failure"] == "front-collision"]
    assert from_class and from_class[0].matched[0]["__template"] == "classification"


def test_diag_ft_sensor_fault_is_never_a_collision(eng):
    situation(eng, sensors={"ft-signal": "saturated"},
              classes={"behavior": "failure", "failure_type": "collision", "collision_type": "front"})
    found = diagnoses(eng)
    assert "ft-saturated" in found and "system-fault" in found
    assert not any("collision" in f for f in found), found
    assert proposals(eng)[0] == (100, "none")


def test_diag_late_system_fault_withdraws_learned_diagnosis(eng):
    situation(eng, classes={"behavior": "failure", "failure_type": "collision", "collision_type": "front"})
    assert "front-collision" in diagnoses(eng)
    eng.assert_fact("sensor", name="controller", value="late")
    eng.run()
    found = diagnoses(eng)
    assert "controller-late" in found and "front-collision" not in found


# -- recovery ---------------------------------------------------------------------

@pytest.mark.parametrize("operator, sensors, world, classes, expected", [
    ("transfer", {"gripper-state": "clamping"}, [("holding", "robot-1", "part-1")],
     {"behavior": "failure", "failure_type": "collision", "part_status": "moved"},
     (80, "regrasp-after-calibration")),
    ("transfer", {"gripper-state": "closed"}, [("holding", "robot-1", "part-1")], {},
     (70, "repick-from-feeder")),
    ("approach-grasp", {"tool-attached": "gripper-3"}, [("tool-required", "gripper-1")], {},
     (90, "exchange-tool")),
    ("approach-grasp", {"feeder-stock": "false"}, [], {}, (90, "wait-for-feeder")),
    ("transfer", {"controller": "timeout"}, [], {}, (100, "none")),
    ("transfer", {}, [], {}, (0, "none")),
])
def test_rec_proposals(eng, kb, operator, sensors, world, classes, expected):
    if classes:
        missing = [n for n in ("part-moved",) if n not in kb.taxonomy.nodes]
        assert not missing
    situation(eng, operator=operator, sensors=sensors, world=world, classes=classes)
    got = proposals(eng)
    assert got[0] == expected, got
    assert all(p[1] in set(kb.strategies) | {"none"} for p in got)


def test_rec_part_moved_is_the_fig3_case(eng, kb):
    """Fig. 3: an object hits the gripper in Transfer and the part moves without falling."""
    node = kb.taxonomy.nodes["part-moved"]
    attrs = dict(node.attribute_sets[0]) if node.attribute_sets else {}
    assert attrs, "part-moved needs classification attributes in taxonomy.yaml"
    situation(eng, operator="transfer", sensors={"gripper-state": "clamping"},
              world=[("holding", "robot-1", "part-1")], classes={"behavior": "failure", **attrs})
    (top, *_rest) = proposals(eng)
    assert top == (80, "regrasp-after-calibration")
    prop = [f for f in eng.facts("recovery-proposal") if f["strategy"] == "regrasp-after-calibration"][0]
    assert prop["node"] == "n1"


@pytest.mark.parametrize("kept, ladder", [
    # the push eased over the hold: the part slid in the fingers, the regrasp comes first
    (0.82, [(80, "regrasp-after-calibration"), (60, "retract-wait-retry"), (50, "retract-ask-operator")]),
    # the push stayed steady: the learned "part moved" is not confirmed, the object strategies first
    (0.99, [(60, "retract-wait-retry"), (50, "retract-ask-operator"), (45, "regrasp-after-calibration")]),
])
def test_rec_learned_part_moved_is_confirmed_by_the_hold_before_the_regrasp(eng, kept, ladder):
    eng.assert_fact("feature", episode=1, name="hold-push-kept", value=kept)
    situation(eng, operator="transfer", sensors={"gripper-state": "clamping"},
              world=[("holding", "robot-1", "part-1")],
              classes={"behavior": "failure", "failure_type": "collision", "collision_type": "front",
                       "part_status": "moved"})
    assert "part-moved" in diagnoses(eng, source="learned")
    assert proposals(eng) == ladder


def test_rec_part_moved_said_by_a_hand_rule_needs_no_confirmation_from_the_hold(eng):
    eng.assert_fact("feature", episode=1, name="hold-push-kept", value=0.99)
    eng.assert_fact("diagnosis", episode=1, failure="part-moved", level=2, source="hand", reason="diag-test")
    situation(eng, operator="transfer", classes={"behavior": "failure", "failure_type": "collision",
                                                 "collision_type": "front", "part_status": "moved"})
    assert proposals(eng)[0] == (80, "regrasp-after-calibration")


@pytest.mark.parametrize("failures, escalated, repick", [
    (("obstruction", "part-moved"), True, True),
    (("collision-in-tool",), True, True),
    (("obstruction", "part-moved"), False, False),
])
def test_rec_part_not_placed_below_takes_a_new_part(eng, failures, escalated, repick):
    """At the node above (place), a part that could not be placed, escalated from its child (the
    regrasp there failed) is left aside and a new one taken from the feeder, after the regrasp;
    a failure found at the node itself keeps to its own strategies."""
    why = "escalated from approach-ungrasp" if escalated else "diag-test"
    for failure in failures:
        eng.assert_fact("diagnosis", episode=1, failure=failure, level=3, source="hand", reason=why)
    situation(eng, node="place", operator="place")
    got = proposals(eng)
    assert ((30, "repick-from-feeder") in got) == repick, got
    if "part-moved" in failures:
        assert got[0] == (80, "regrasp-after-calibration")


@pytest.mark.parametrize("failure, ladder", [
    ("obstruction", [(50, "retract-ask-operator"), (30, "repick-from-feeder")]),
    ("collision", [(60, "retract-wait-retry"), (50, "retract-ask-operator"), (30, "repick-from-feeder")]),
])
def test_rec_fingers_blocked_on_the_way_to_the_part_have_it_presented_again_after_retracting(
        eng, kb, failure, ladder):
    """At approach-grasp the retract strategies come first; when they are spent, the part itself,
    off its nest, is what blocks the fingers: the feeder presents it again (repick-from-feeder,
    which the operator lists)."""
    eng.assert_fact("diagnosis", episode=1, failure=failure, level=2, source="hand", reason="diag-test")
    situation(eng, operator="approach-grasp")
    assert proposals(eng) == ladder
    assert "repick-from-feeder" in kb.operators["approach-grasp"].recovery


def test_rec_collision_with_moving_object_retracts_and_retries(eng):
    eng.assert_fact("diagnosis", episode=1, failure="unexpected-moving-object", level=2, source="operator")
    situation(eng, classes={"behavior": "failure", "failure_type": "collision", "collision_type": "front"})
    strategies = [s for _, s in proposals(eng)]
    assert strategies[:2] == ["retract-wait-retry", "retract-ask-operator"]


def test_rec_obstruction_asks_the_operator(eng, kb):
    attrs = kb.taxonomy.nodes["obstruction"].attribute_sets
    assert attrs
    situation(eng, operator="approach-ungrasp", classes={"behavior": "failure", **attrs[0]})
    assert proposals(eng)[0] == (50, "retract-ask-operator")
    # an obstruction is not a collision: nothing will have moved away, no wait-and-retry
    assert [s for _, s in proposals(eng)] == ["retract-ask-operator"]


FRONT = {"behavior": "failure", "failure_type": "collision", "collision_type": "front"}


def test_rec_collision_of_unknown_motion_retries_before_asking(eng):
    """Paper's list: moving object -> retract, wait, retry; the trace cannot tell moving from stopped."""
    situation(eng, classes=FRONT)
    assert "front-collision" in diagnoses(eng)
    assert not {"unexpected-moving-object", "unexpected-stopped-object"} & diagnoses(eng)
    assert proposals(eng)[:2] == [(60, "retract-wait-retry"), (50, "retract-ask-operator")]


def test_rec_collision_guessed_stopped_by_causal_ranking_still_retries(eng):
    # the supervisor asserts the causal ranking's best root like this (dispatch._root_cause)
    eng.assert_fact("diagnosis", episode=1, failure="unexpected-stopped-object", level=2, source="hand",
                    reason="root cause of the best causal chain")
    situation(eng, classes=FRONT)
    assert proposals(eng)[:2] == [(60, "retract-wait-retry"), (50, "retract-ask-operator")]


@pytest.mark.parametrize("source, reason", [("hand", "diag-test: object seen standing in the path"),
                                            ("hand", STILL_BY_PROBE),
                                            ("operator", "cause given by the operator")])
def test_rec_collision_with_established_stopped_object_asks_the_operator(eng, source, reason):
    eng.assert_fact("diagnosis", episode=1, failure="unexpected-stopped-object", level=2, source=source,
                    reason=reason)
    situation(eng, classes=FRONT)
    # the operator clears the cell first; a retry after a wait is only the fallback
    assert proposals(eng) == [(50, "retract-ask-operator"), (40, "retract-wait-retry")]


def test_rec_stopped_object_told_after_the_proposal_withdraws_the_retry(eng):
    """The operator's cause arrives after the diagnosis run has already proposed a retry."""
    situation(eng, classes=FRONT)
    assert (60, "retract-wait-retry") in proposals(eng)
    eng.assert_fact("diagnosis", episode=1, failure="unexpected-stopped-object", level=2, source="operator",
                    reason="cause given by the operator")
    eng.run()
    assert proposals(eng) == [(50, "retract-ask-operator"), (40, "retract-wait-retry")]


@pytest.mark.parametrize("gripper, lost", [("closed", True), ("clamping", False), ("open", False)])
def test_diag_part_lost_before_a_node_that_needs_it_held(eng, gripper, lost):
    # A transfer that must start holding the part finds none in the world model:
    # with the gripper closed on nothing the part fell (repick), otherwise it is
    # only a precondition not met.
    eng.assert_fact("plan-node", id="t1", operator="transfer", state="pending")
    eng.assert_fact("condition", node="t1", kind="precondition", relation="holding", args=["robot-1", "part-1"])
    eng.assert_fact("sensor", name="gripper-state", value=gripper)
    eng.assert_fact("monitor-request", node="t1", phase="before")
    eng.run()
    found = diagnoses(eng, "t1-before")
    assert "precondition-not-met" in found
    assert ("part-lost" in found) is lost
    if lost:
        assert "repick-from-feeder" in [s for _, s in proposals(eng, "t1-before")]


@pytest.mark.parametrize("operator, unsure, first", [
    ("approach-ungrasp", True, (65, "regrasp-after-calibration")),
    ("approach-ungrasp", False, (60, "retract-wait-retry")),
    # while carrying the part, the collision itself is the impact: no regrasp before the retry
    ("transfer", True, (60, "retract-wait-retry"))])
def test_rec_collision_where_the_part_is_placed_regrasps_a_part_made_unsure(eng, operator, unsure, first):
    """An earlier collision left the held part's position unsure (world model): a collision where
    the part is placed is put right by the positioning device before any retry."""
    world = [("holding", "robot-1", "part-1")] + ([("part-position-unsure", "part-1")] if unsure else [])
    situation(eng, operator=operator, world=world, classes=FRONT)
    assert proposals(eng)[0] == first
    assert (60, "retract-wait-retry") in proposals(eng)
