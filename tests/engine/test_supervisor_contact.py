"""The learned moving/still reading of a contact: learned from a campaign's journal, applied by the supervisor.

On the real cell, CLIPS engine and SQLite journals: a campaign with moving and still objects
leaves the contact features and the objects' real motion in its journal; the reading learned
from them (CONDIS) is written, read back and applied the same; the shipped model reads every
probed contact of a supervised run, and the hand reading stays in the record.
"""
from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from engine.campaign import Mix, run_campaign
from engine.campaign.contact import learn_contact_model, rows_from_journal, write_contact_model
from engine.journal import open_readonly, read_truth
from engine.supervisor.contact import (FEATURES, FRONT_OPERATIONS, OBSTRUCTION_PRESS_N, TYPED_OPERATIONS, ContactModel,
                                       blocked,
                                       contact_vector, default_model, end_press, end_push, push_cos)
from engine.supervisor.monitor import learned_motion

MOVING_AND_STILL = """\
nominal: 0.0
provoke:
  - {kind: object-moving, nodes: [approach-grasp, transfer, approach-ungrasp]}
  - {kind: object-still, nodes: [approach-grasp, transfer, approach-ungrasp]}
"""


@pytest.fixture(scope="module")
def journal(tmp_path_factory, plan):
    out = tmp_path_factory.mktemp("contacts")
    run_campaign(runs=8, seed=11, mix=Mix.parse(MOVING_AND_STILL, path="mix.yaml", plan=plan), nominal_runs=3,
                 out=out / "c")
    return out / "c" / "journal.db"


def test_a_learned_reading_replaces_the_hand_one_and_the_record_keeps_both():
    model = ContactModel({"rules": [{"if": {"onset_cos": [None, 0.6]}, "then": "moving", "support": 9, "error": 0},
                                    {"if": {"onset_cos": [0.6, None]}, "then": "still", "support": 7, "error": 0}]})
    contact = {"force": 80.0, "onset_cos": 0.1, "probe_first": 78.0}
    assert learned_motion("still", contact, "approach-grasp", model) == "moving"
    assert (contact["hand"], contact["learned_rule"], contact["probe"]) == ("still", 1, "moving")
    # not probed (no probe features) or an operation the model does not know: the hand reading stands
    assert learned_motion("still", {"force": 80.0, "onset_cos": 0.1}, "approach-grasp", model) == "still"
    assert learned_motion("still", {"onset_cos": 0.1, "probe_first": 78.0}, "peg-into-hole", model) == "still"


def test_a_vote_of_trees_reads_the_value_with_the_most_weight():
    vote = ContactModel({"features": ["force"], "vote": True, "rules": [
        {"if": {"force": [None, 50.0]}, "votes": {"moving": 900, "still": 100}},
        {"if": {"force": [50.0, None]}, "votes": {"still": 1000}},
        {"if": {"onset_cos": [None, 0.5]}, "votes": {"still": 700, "moving": 300}},
        {"if": {"onset_cos": [0.5, None]}, "votes": {"moving": 1000}}]})
    # one leaf of each tree holds: 900 + 300 for moving against 100 + 700 for still
    assert vote.judge({"force": 20.0, "onset_cos": 0.1}, "transfer") == ("moving", 1)
    assert vote.judge({"force": 80.0, "onset_cos": 0.1}, "transfer") == ("still", 2)
    assert vote.judge({"force": 80.0, "onset_cos": 0.9}, "transfer") == ("moving", 4)   # a tie: moving first
    assert vote.judge({"force": 80.0}, "peg-into-hole") == (None, None)


def test_the_reading_is_learned_from_a_campaign_and_read_back_the_same(journal, tmp_path):
    rows = rows_from_journal(journal)
    db = open_readonly(journal)
    try:
        causes = {t["event"]: t["cause"] for t in read_truth(db) if t["failure"] and not t["in_recovery"]}
    finally:
        db.close()
    assert rows and {r["truth"] for r in rows} <= {"moving", "still"}
    assert len(rows) <= sum(c in ("unexpected-moving-object", "unexpected-stopped-object") for c in causes.values())
    # every probed contact carries the features the model reads
    assert all(contact_vector(r["contact"], r["operation"])[FEATURES.index("probe_kept")] >= 0 for r in rows)
    spec = learn_contact_model(rows)
    write_contact_model(spec, tmp_path / "m.yaml", source=str(journal))
    back = ContactModel.load(tmp_path / "m.yaml")
    right = sum(back.judge(r["contact"], r["operation"])[0] == r["truth"] for r in rows)
    assert right / len(rows) == pytest.approx(spec["trained"]["accuracy"], abs=1e-3)
    assert spec["trained"]["examples"] == len(rows)


def test_learning_from_a_journal_that_is_not_there_is_a_clear_error(tmp_path):
    for cmd in (["-m", "engine.campaign.contact"], ["-m", "engine", "learn-contact"]):
        out = subprocess.run([sys.executable, *cmd, str(tmp_path / "none.db"), "--out", str(tmp_path / "m.yaml")],
                             capture_output=True, text=True)
        assert out.returncode == 1 and "none.db: [JN100]" in out.stderr and "Traceback" not in out.stderr, cmd
        assert not (tmp_path / "m.yaml").exists()


def test_cellsup_learn_contact_writes_the_model_the_supervisor_reads(journal, tmp_path):
    out = subprocess.run([sys.executable, "-m", "engine", "learn-contact", str(journal), "--out",
                          str(tmp_path / "m.yaml"), "--source", "a test campaign", "--json"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    figures = json.loads(out.stdout)
    rows = rows_from_journal(journal)
    assert figures["examples"] == len(rows) and figures["rules"] >= 1
    text = (tmp_path / "m.yaml").read_text(encoding="utf-8")
    assert "# Trained on: a test campaign" in text
    back = ContactModel.load(tmp_path / "m.yaml")
    right = sum(back.judge(r["contact"], r["operation"])[0] == r["truth"] for r in rows)
    assert right / len(rows) == pytest.approx(figures["accuracy"], abs=1e-3)


def test_learning_from_a_journal_without_probed_contacts_is_refused(tmp_path):
    # a campaign of nominal runs only: no collision, nothing to learn from
    run_campaign(runs=1, seed=3, mix=Mix(nominal=1.0), nominal_runs=2, out=tmp_path / "c")
    out = subprocess.run([sys.executable, "-m", "engine", "learn-contact", str(tmp_path / "c" / "journal.db"),
                          "--out", str(tmp_path / "m.yaml")], capture_output=True, text=True)
    assert out.returncode == 1 and "[CP130] no probed contacts" in out.stderr and "Traceback" not in out.stderr
    assert not (tmp_path / "m.yaml").exists()


def test_every_contact_is_probed_and_read_by_the_shipped_model(journal, plan):
    model = default_model()
    assert model is not None and model.rules
    operator = {n.id: n.operator for n in plan.walk()}
    db = open_readonly(journal)
    try:
        failures = db.execute("SELECT e.node, d.data FROM events e JOIN diagnoses d ON d.run = e.run AND "
                              "d.episode = e.episode WHERE e.kind = 'failure'").fetchall()
        probes = db.execute("SELECT COUNT(*) FROM events WHERE kind='contact-probe'").fetchone()[0]
    finally:
        db.close()
    read = []
    for node, data in failures:
        contact = json.loads(data).get("contact") or {}
        if contact.get("hold") in ("still", "moving") and node in operator:
            # a contact the hold found, moving or still, was probed, and the learned rules read it
            assert "probe_first" in contact and contact.get("learned_rule"), contact
            assert contact["probe"] == model.judge(contact, operator[node])[0], contact
            assert contact["hand"] in ("still", "moving")
            read.append(contact)
    assert read and probes >= len(read)


def _pushes_read(journal, plan, operations):
    """``(node, failure, diagnosis, contact)`` of the journal's diagnoses at ``operations`` whose
    contact record has the push at the end of the hold."""
    operator = {n.id: n.operator for n in plan.walk()}
    db = open_readonly(journal)
    try:
        rows = db.execute("SELECT node, failure, data FROM diagnoses").fetchall()
    finally:
        db.close()
    for node, failure, data in rows:
        d = json.loads(data)
        c = d.get("contact") or {}
        if operator.get(node) in operations and "end_press" in c:
            yield node, failure, d, c


def test_a_collision_is_head_on_when_the_push_came_within_50_degrees_of_the_motion(journal, plan, kb):
    # the labels' front collision (cell.sim.labels): the push summed over the contact within
    # 50 degrees of the motion
    checked = []
    for node, failure, d, c in _pushes_read(journal, plan, FRONT_OPERATIONS):
        if "push_cos" not in c or blocked(c["end_press"], c):
            continue
        head_on = c["push_cos"] >= math.cos(math.radians(50))
        assert d["attributes"]["failure_type"] == ("fr_collision" if head_on else "collision"), (node, c)
        assert ("front-collision" in kb.taxonomy.path(failure)) == head_on, (node, failure, c)
        checked.append(head_on)
    assert checked


def test_the_push_s_axis_is_the_sum_over_the_whole_contact_not_its_peak():
    """The labels weigh every contact normal of the episode by its force: a blow that peaks
    head-on but pushes from the side for the rest of the contact is not head-on, and one that
    pushes head-on throughout is, whatever its peak does; no contact, or no direction, no axis."""
    ahead = np.array([1.0, 0.0, 0.0])
    rest = [[3.0, -2.0, 12.0, 0.0, 0.0, 0.0]] * 3
    glancing = np.array(rest + [[3.0 + 90.0, -2.0, 12.0, 0, 0, 0]] + [[3.0 + 10.0, -2.0 + 45.0, 12.0, 0, 0, 0]] * 10)
    mag = np.linalg.norm(glancing[:, :3] - glancing[:2, :3].mean(axis=0), axis=1)
    peak = glancing[int(np.argmax(mag)), :3] - glancing[:2, :3].mean(axis=0)
    assert peak @ ahead / np.linalg.norm(peak) > math.cos(math.radians(50))    # the peak alone: head-on
    assert push_cos(glancing, ahead) < math.cos(math.radians(50))
    head_on = np.array(rest + [[3.0 + 60.0, -2.0 + 20.0, 12.0, 0, 0, 0]] * 6 + [[3.0 + 5.0, -2.0 + 40.0, 12.0, 0, 0, 0]])
    assert push_cos(head_on, ahead) > math.cos(math.radians(50))
    # the arm's recoil once stopped (a reading that pushes it along its motion) is no push of the object
    recoil = np.array(rest + [[3.0 + 60.0, -2.0 + 20.0, 12.0, 0, 0, 0]] * 3 + [[3.0 - 70.0, -2.0 + 5.0, 12.0, 0, 0, 0]] * 8)
    assert push_cos(recoil, ahead) == pytest.approx(push_cos(recoil[:6], ahead))
    assert push_cos(recoil, ahead) > math.cos(math.radians(50))
    # pushed only along the motion (from behind): not head-on at all
    assert push_cos(head_on, -ahead) == -1.0
    # a reading under the contact bound (sensor noise) adds nothing; no contact, or no direction: no axis
    assert push_cos(np.array(rest * 4), ahead) is None
    assert push_cos(head_on, None) is None and push_cos(None, ahead) is None


def test_a_push_near_the_bound_still_growing_into_the_probe_is_an_obstruction():
    """A moving object that keeps driving into the gripper while it presses on something on the
    other side: the pushes partly cancel on the sensor, so the press sits under the bound, but
    it is still growing and the back-off meets it harder than the bound; a push that has settled,
    one far under the bound, or one the back-off finds eased, is not."""
    driving = {"trend": 0.78, "probe_first": 165.0}
    assert blocked(OBSTRUCTION_PRESS_N + 1.0, {}) and blocked(97.7, driving)
    assert not blocked(97.7, {"trend": 0.05, "probe_first": 165.0})     # settled
    assert not blocked(60.7, {"trend": 1.56, "probe_first": 130.0})     # far under the bound
    assert not blocked(97.7, {"trend": 0.78, "probe_first": 99.0})      # eased by the back-off
    assert not blocked(97.7, {"trend": 0.78})                           # not probed


def test_an_object_wedged_under_and_beside_the_gripper_presses_what_both_faces_take():
    """The labels add up the pushes on each face; the sensor's vector sum of a push on the
    bottom (Fz) and one on a side (Fy) is only about 70 % of that: the press reads their sum,
    and a single push along or across the tool's axis reads the same both ways."""
    rest = [[-2.0, 1.0, 15.0, 0.5, -0.5, 0.0]] * 2
    wedged = np.array(rest + [[-2.0, -50.0, 66.0, 0.5, -0.5, 0.0]] * 6)
    assert end_push(wedged) == pytest.approx(72.1, abs=0.1)
    assert end_press(wedged) == pytest.approx(102.0)
    assert end_press(wedged) > 100.0 > end_push(wedged)
    for push in ([-2.0, 1.0, 135.0], [88.0, 1.0, 15.0]):
        single = np.array(rest + [push + [0.5, -0.5, 0.0]] * 6)
        assert end_press(single) == pytest.approx(end_push(single))
    assert end_press(wedged[:4]) is None      # too short to have a rest reading and an end


def test_an_obstruction_is_named_when_the_push_along_and_across_the_tool_stays_above_the_bound(journal, plan, kb):
    """On the real cell: every typed failure whose press at the end of the hold exceeds the bound
    is an obstruction, every other one is not, and the record keeps both readings."""
    seen = []
    for node, failure, d, c in _pushes_read(journal, plan, TYPED_OPERATIONS):
        assert c["end_press"] >= c["end_force"] - 1e-6, c
        stuck = blocked(c["end_press"], c)
        assert (d["attributes"]["failure_type"] == "obstruction") == stuck, (node, c)
        assert ("obstruction" in kb.taxonomy.path(failure)) == stuck, (node, failure, c)
        seen.append(stuck)
    assert seen


def test_the_vote_read_all_at_once_holds_the_rules_a_rule_at_a_time_check_holds():
    """The shipped vote's rules are checked as arrays; a contact on or beside every bound, or
    lacking a feature, is read as checking each rule's intervals one by one reads it."""
    import random

    from engine.supervisor.contact import FEATURES, OPERATIONS, contact_vector, default_model

    model = default_model()
    bounds = {}
    for rule in model.rules:
        for f, pair in rule["if"].items():
            bounds.setdefault(f, []).extend(t for t in pair if t is not None)
    rng = random.Random(7)
    for _ in range(300):
        info = {f: rng.choice([t, t + 1e-9, t - 1e-9, None, float("nan")])
                for f in FEATURES if f != "operation" for t in [rng.choice(bounds.get(f) or [0.0])]}
        op = rng.choice(OPERATIONS)
        x = dict(zip(FEATURES, contact_vector(info, op)))
        held = [k for k, rule in enumerate(model.rules, 1)
                if all((lo is None or x.get(f, -1.0) >= lo) and (hi is None or x.get(f, -1.0) < hi)
                       for f, (lo, hi) in rule["if"].items())]
        assert model._held(x) == held
