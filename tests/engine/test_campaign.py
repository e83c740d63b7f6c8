"""Ground truth in supervised runs, and campaigns scored against it.

On the real KB, CLIPS engine, PyBullet cell and SQLite journals: the harness
labels every node run and writes the labels to the journal's own table after
the run, where no supervisor module can read them; a campaign's figures come
from that table and the journal's events, not from the supervisor's reports;
the same arguments give the same report.
"""
from __future__ import annotations

import ast
import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest

from engine.campaign import Mix, CampaignError, default_mix, run_campaign, score_journal
from engine.clips import Engine
from engine.journal import Journal, explain_event, truth_rows
from engine.supervisor.dispatcher import Supervisor
from engine.supervisor.harness import SimHarness
from engine.tutor import Trainer

ROOT = Path(__file__).resolve().parents[2]

MIX = """\
nominal: 0.3
provoke:
  - {kind: object-still, nodes: [approach-ungrasp], weight: 2}
  - {kind: slippage, nodes: [transfer]}
faults:
  - {kind: ft-dropout, nodes: [approach-grasp]}
"""


@pytest.fixture(scope="module")
def campaign(tmp_path_factory, plan):
    out = tmp_path_factory.mktemp("campaign")
    mix = Mix.parse(MIX, path="mix.yaml", plan=plan)
    report = run_campaign(runs=6, seed=7, mix=mix, nominal_runs=3, out=out / "a")
    return out, mix, report


# ------------------------------------------------------------------ truth is hidden from the supervisor

# Every module of the supervisor and the tutor, except the harness side: the harness, the
# truth linking it does (truth.py) and the remote harness for a served cell.
HARNESS_SIDE = {"supervisor/harness", "supervisor/truth", "supervisor/remote"}
SUPERVISOR_MODULES = sorted(
    f"{p.parent.name}/{p.stem}" for d in ("supervisor", "tutor") for p in (ROOT / "engine" / d).glob("*.py")
    if f"{d}/{p.stem}" not in HARNESS_SIDE and p.stem != "__init__")


#: Names no supervisor module uses: the truth, and what reaches it over OPC UA (a served
#: simulated cell labels it in the server; its simulation control object hands it over).
HIDDEN = ("truth", "simulation", "remotesim", "remotecell", "node_run")


@pytest.mark.parametrize("name", SUPERVISOR_MODULES)
def test_no_supervisor_module_can_read_the_truth(name):
    # Nothing in the supervisor names the truth table, its reader or writer, the harness's
    # labels, or the labeller; nor imports the campaign, the harness or the simulation, nor
    # reaches a served cell's control object (tests/engine/test_remote_truth.py: the link).
    tree = ast.parse((ROOT / "engine" / f"{name}.py").read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            mods = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
            for m in mods:
                assert not m.startswith(("cell.sim", "engine.campaign", "engine.supervisor.harness",
                                         "engine.supervisor.remote", "cell.opcua.control")), (name, m)
            for a in node.names:
                assert not any(w in a.name.lower() for w in HIDDEN), (name, a.name)
        if isinstance(node, ast.Attribute):
            assert not any(w in node.attr.lower() for w in HIDDEN), (name, node.attr)
        if isinstance(node, ast.Name):
            assert not any(w in node.id.lower() for w in HIDDEN), (name, node.id)
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            assert "from truth" not in node.value.lower() and "label_episode" not in node.value, name


@pytest.mark.slow
def test_truth_is_written_after_the_run_and_the_supervisor_acts_the_same_without_it(kb, plan, tmp_path):
    engine = Engine(kb)
    seen_during_run = []
    reports = []
    with SimHarness(seed=3) as h:
        h.sim.reseed(1000)
        traces = h.nominal_traces(plan, lambda: Supervisor(kb, engine, port=h.new_port(plan),
                                                           before_node=h.before_node), 8)
        bands = Trainer(kb, engine, None, ".", k=6.0).fit_bands(traces)
        for i, record in enumerate((True, False)):
            path = tmp_path / f"j{i}.db"
            with Journal(path) as j:
                def peek(kind, text, data, j=j):
                    # what a supervisor could find in its own journal while it runs
                    seen_during_run.append(j._db.execute("SELECT count(*) FROM truth").fetchone()[0])
                h.arm([("object-still", "approach-ungrasp", {"size": "large", "hardness": "hard",
                                                             "weight": "high", "at": 0.5})])
                h.reset(plan, seed=[5, 5])
                sup = Supervisor(kb, engine, journal=j, port=h.new_port(plan), before_node=h.before_node,
                                 bands=bands, observer=peek)
                rep = h.supervise(sup, plan) if record else sup.run_plan(plan)
                reports.append(rep)
    assert seen_during_run and set(seen_during_run) == {0}
    rows = truth_rows(tmp_path / "j0.db")
    assert rows and truth_rows(tmp_path / "j1.db") == []
    # the same decisions with and without the truth being recorded
    a, b = (dict(r.to_dict(), duration_s=None, journal=None) for r in reports)
    assert a == b
    hit = next(r for r in rows if r["node"] == "approach-ungrasp" and r["attempt"] == 0)
    assert hit["failure"] and hit["failure_type"] == "obstruction" and hit["cause"] == "unexpected-stopped-object"
    assert hit["provoked"][0]["kind"] == "object-still" and hit["provoked"][0]["onset"] is not None
    assert hit["attributes"]["obj_size"] == "large" and hit["attributes"]["obj_hardness"] == "hard"
    assert hit["event"] == reports[0].failures[0].event and hit["link"] == "same-node"
    # a nominal node run before it is labelled normal and names no event
    move = next(r for r in rows if r["node"] == "move-to-feeder")
    assert not move["failure"] and move["label"] == "normal" and move["event"] is None


@pytest.mark.slow
def test_explain_shows_the_truth_beside_the_conclusion(campaign):
    out, _, report = campaign
    journal = out / "a" / "journal.db"
    row = next(t for t in truth_rows(journal) if t["failure"] and t["event"] is not None)
    ex = explain_event(journal, row["event"])
    assert ex["truth"]["seq"] == row["seq"] and ex["truth"]["label"] == row["label"]
    cp = subprocess.run([sys.executable, "-m", "engine", "explain", "--event", str(row["event"]), "--journal",
                         str(journal)], capture_output=True, text=True, cwd=ROOT)
    assert cp.returncode == 0, cp.stderr
    assert "truth (simulation" in cp.stdout and f"a real failure, {row['label']}" in cp.stdout


# ------------------------------------------------------------------ scoring

def _crafted_journal(path: Path) -> None:
    """Two runs by hand: a real collision the supervisor never reported, and a deviation
    raised where nothing happened (the figures must call them a miss and a false stop)."""
    with Journal(path) as j:
        for run_i in range(2):
            run = j.start_run("p", seed=0)
            j.record("campaign-run", run=run, index=run_i, band_k=6.0)
            first = j.last_event_id()
            ev = None
            if run_i == 1:
                ev = j.record("failure", run=run, node="transfer", episode="e1", symptom="deviation",
                              detection={"sample": 5})
                j.record("diagnosis", run=run, node="transfer", episode="e1",
                         diagnosis={"failure": "collision", "confirmed": True})
                j.record("outcome", run=run, episode="e1", outcome="recovered")
            last = j.last_event_id()
            base = {"operation": "transfer", "attempt": 0, "in_recovery": False, "first_event": first,
                    "last_event": last, "motion": True, "provoked": [], "faults": [], "faults_active": [],
                    "onset": None, "sim_t0": 0.0, "sim_t1": 1.0}
            rows = [dict(base, seq=0, node="move", failure=False, label="normal", attributes={"behavior": "normal"},
                         events=[])]
            if run_i == 0:
                rows.append(dict(base, seq=1, node="transfer", failure=True, label="collision",
                                 failure_type="collision", cause="unexpected-moving-object", onset=3, events=[],
                                 provoked=[{"kind": "object-moving", "motion": "moving", "onset": 3}],
                                 attributes={"behavior": "failure", "failure_type": "collision"}))
            else:
                rows.append(dict(base, seq=1, node="transfer", failure=False, label="normal", events=[ev],
                                 attributes={"behavior": "normal"}))
            j.record_truth(run, rows)
            j.finish_run(run, "succeeded")


def test_a_missed_failure_and_a_false_stop_are_counted_as_such(tmp_path):
    path = tmp_path / "crafted.db"
    _crafted_journal(path)
    r = score_journal(path)["results"]["6"]
    d = r["detection"]
    assert d["real_failures"] == 1 and d["missed"] == 1 and d["confirmed"] == 0 and d["recall_pct"] == 0.0
    assert d["missed_examples"][0]["kind"] == "object-moving"
    # 3 nominal motions (two "move", one "transfer" where nothing happened), one false stop there
    assert d["nominal_motions"] == 3 and d["false_stops"] == 1 and d["false_stops_confirmed"] == 1
    assert d["false_stops_per_100_motions"] == pytest.approx(100 / 3, abs=0.01)


def test_false_stops_of_a_tight_band_are_counted_in_a_real_campaign(tmp_path, plan):
    # nothing provoked, a band of one standard deviation: every stop is a false stop
    mix = Mix.parse("nominal: 1\n", path="m.yaml", plan=plan)
    rep = run_campaign(runs=2, seed=3, mix=mix, band_k=[1.0], nominal_runs=3, out=tmp_path / "c")
    d = rep["results"]["1"]["detection"]
    db = sqlite3.connect(tmp_path / "c" / "journal.db")
    raised = db.execute("SELECT count(*) FROM events WHERE kind='failure' AND data LIKE '%\"deviation\"%'").fetchone()[0]
    assert raised > 0 and d["real_failures"] == 0
    assert d["false_stops"] == raised and d["false_stops_per_100_motions"] > 0


@pytest.mark.slow
def test_the_report_is_computed_from_the_journal(campaign, plan, kb, tmp_path):
    out, _, report = campaign
    journal = out / "a" / "journal.db"
    again = score_journal(journal, plan=plan, kb=kb)
    assert again["results"] == report["results"]
    # change what the truth says: the figures follow the journal, not the supervisor's reports
    copy = tmp_path / "j.db"
    copy.write_bytes(journal.read_bytes())
    db = sqlite3.connect(copy)
    n_real = db.execute("SELECT count(*) FROM truth WHERE failure=1 AND in_recovery=0").fetchone()[0]
    assert n_real > 0
    db.execute("UPDATE truth SET failure=0 WHERE failure=1")
    db.commit()
    db.close()
    changed = score_journal(copy, plan=plan, kb=kb)["results"]["6"]["detection"]
    assert report["results"]["6"]["detection"]["real_failures"] == n_real
    assert changed["real_failures"] == 0


@pytest.mark.slow
def test_a_campaign_is_reproducible(campaign, tmp_path):
    out, mix, report = campaign
    run_campaign(runs=6, seed=7, mix=mix, nominal_runs=3, out=tmp_path / "b")
    assert (tmp_path / "b" / "report.json").read_bytes() == (out / "a" / "report.json").read_bytes()
    assert (tmp_path / "b" / "summary.md").read_text() == (out / "a" / "summary.md").read_text()
    files = {p.name for p in (out / "a").iterdir()}
    assert {"report.json", "summary.md", "journal.db", "operating-curve.png"} <= files
    assert any(n.startswith("confusion-") for n in files)


def test_default_mix_covers_every_kind(plan):
    mix = default_mix(plan)
    assert {i.kind for i in mix.provoke} == set(SimHarness.provoke_kinds()) - {"object", "defective-part"}
    assert {i.kind for i in mix.faults} == set(SimHarness.fault_kinds())
    assert 0 < mix.nominal < 1


@pytest.mark.parametrize("text,code,line", [
    ("nominal: 2\n", "CP103", 1),
    ("nominal: 0.5\nprovoke:\n  - {kind: object-sideways, nodes: [transfer]}\n", "CP110", 3),
    ("provoke:\n  - kind: slippage\n    nodes: [nowhere]\n", "CP111", 3),
    ("provoke:\n  - {kind: object-still, nodes: [grasp]}\n", "CP112", 2),
    ("nominal: 0.1\nrate: 3\n", "CP102", 2),
    ("nominal: 0.5\n", "CP101", 1),
    ("provoke: [\n", "CP100", None),
])
def test_a_bad_mix_file_names_file_line_and_code(plan, tmp_path, text, code, line):
    path = tmp_path / "mix.yaml"
    path.write_text(text)
    with pytest.raises(CampaignError) as e:
        Mix.load(path, plan)
    d = e.value.diagnostics[0]
    assert d.code == code and (line is None or d.line == line), str(e.value)
    cp = subprocess.run([sys.executable, "-m", "engine", "campaign", "--runs", "1", "--mix", str(path),
                         "--out", str(tmp_path / "o")], capture_output=True, text=True, cwd=ROOT)
    assert cp.returncode == 1 and f"[{code}]" in cp.stderr and "Traceback" not in cp.stderr
    assert not (tmp_path / "o").exists()      # nothing ran


BAD_MIX = sorted((ROOT / "tests" / "engine" / "bad" / "mix").glob("*.yaml"))


@pytest.mark.parametrize("path", BAD_MIX, ids=[p.stem for p in BAD_MIX])
def test_each_bad_mix_file_gives_its_code_at_its_line(plan, path):
    code, line = path.read_text().splitlines()[0].split()[2:4]   # "# expect: CODE LINE"
    with pytest.raises(CampaignError) as e:
        Mix.load(path, plan)
    d = e.value.diagnostics[0]
    assert (d.code, d.line) == (code, int(line)), str(e.value)
    assert str(e.value).startswith(f"{path}:{line}: [{code}] ")


@pytest.mark.parametrize("text,value", [("1e3", 1000.0), ("5e-1", 0.5), ("+.5", 0.5), ("!!float '2'", 2.0),
                                        ("1_0", 10.0), ('"0.5"', None), ("'1'", None), ("!!str 0.5", 0.5),
                                        ("0x10", None), ("true", None), ("~", None), (".inf", None)])
def test_a_mix_weight_is_read_from_its_text_and_quoted_text_is_no_number(plan, text, value):
    doc = f"faults:\n  - kind: ft-dropout\n    nodes: [transfer]\n    weight: {text}\n"
    if value is None:
        with pytest.raises(CampaignError) as e:
            Mix.parse(doc, path="m.yaml", plan=plan)
        assert str(e.value) == "m.yaml:4: [CP103] weight: a positive number"
    else:
        assert Mix.parse(doc, path="m.yaml", plan=plan).faults[0].weight == value


def test_every_problem_of_a_mix_file_is_reported_in_file_order(plan):
    text = ("rate: 1\nnominal: 3\nprovoke:\n  - {kind: slippage, nodes: [nowhere]}\n  - 7\n"
            "faults: {kind: ft-dropout}\nnominal: 0.5\n")
    with pytest.raises(CampaignError) as e:
        Mix.parse(text, path="m.yaml", plan=plan)
    assert [(d.line, d.code) for d in e.value.diagnostics] == [
        (1, "CP102"), (2, "CP103"), (4, "CP111"), (5, "CP103"), (6, "CP103"), (7, "CP102")]


def test_help_shows_defaults_and_an_example():
    cp = subprocess.run([sys.executable, "-m", "engine", "campaign", "--help"], capture_output=True, text=True,
                        cwd=ROOT)
    assert cp.returncode == 0
    assert "default 100" in cp.stdout and "default 6" in cp.stdout and "cellsup campaign --runs" in cp.stdout


def test_the_contact_model_replaces_a_link_at_its_name_and_leaves_its_target_alone(tmp_path, victim):
    """A learned model, a campaign's report and a demo's report are written to a new file
    renamed over the name: a link planted there (even while the work ran) is replaced,
    never written through."""
    from engine.campaign.contact import write_contact_model

    out = tmp_path / "contact.yaml"
    out.symlink_to(victim)
    write_contact_model({"features": ["f"], "rules": []}, out, source="test")
    assert victim.read_text() == "precious user data"
    assert not out.is_symlink() and "rules: []" in out.read_text()
