"""The causal graph and explanation queries: ranking, evidence, levels of detail."""
from __future__ import annotations

import dataclasses

import pytest

from engine.causal import CausalGraph, explain, format_explanation, to_dot
from engine.errors import ExplainError
from kb.loader import load_kb
from kb.model import CausalLink, Evidence, Taxonomy, TaxonomyNode


def node(name, parent, family, level, description=""):
    return TaxonomyNode(name, parent, family, level, description or name.replace("-", " "))


def link(cause, effect, weight, supports=(), excludes=()):
    return CausalLink(cause, effect, f"{cause} causes {effect}",
                      [Evidence.parse(s) for s in supports], [Evidence.parse(s) for s in excludes], weight)


@pytest.fixture
def toy():
    """A small model of errors in the shape of the paper's Fig. 13."""
    nodes = [
        node("system-fault", None, "system-fault", 0),
        node("gripper-fault", "system-fault", "system-fault", 1),
        node("external-exception", None, "external-exception", 0),
        node("unexpected-object", "external-exception", "external-exception", 1),
        node("moving-object", "unexpected-object", "external-exception", 2),
        node("execution-failure", None, "execution-failure", 0),
        node("collision", "execution-failure", "execution-failure", 1, "the robot hit something"),
        node("front-collision", "collision", "execution-failure", 2, "head-on"),
        node("part-moved", "execution-failure", "execution-failure", 1),
        node("part-lost", "execution-failure", "execution-failure", 1),
    ]
    links = [
        link("unexpected-object", "collision", 0.6),
        link("moving-object", "front-collision", 0.5, supports=["gripper-state=clamping"]),
        link("collision", "part-moved", 0.6, supports=["gripper-state=clamping"], excludes=["gripper-state=open"]),
        link("collision", "part-lost", 0.4, supports=["gripper-state=open"], excludes=["gripper-state=clamping"]),
        link("gripper-fault", "part-lost", 0.5, supports=["gripper-state=open"], excludes=["gripper-state=clamping"]),
        link("part-lost", "unexpected-object", 0.3),     # a cycle: a lost part lies in the path
    ]
    return CausalGraph.from_parts(Taxonomy(nodes), links,
                                  sensors={"gripper-state": ["open", "closed", "clamping"]})


def chains(exp):
    return [(" -> ".join(c.nodes), round(c.score, 4)) for c in exp.chains]


def test_graph_holds_taxonomy_nodes_and_causal_edges(toy):
    assert toy.nodes["front-collision"]["parent"] == "collision"
    assert toy.nodes["front-collision"]["level"] == 2
    assert toy.edges["collision", "part-moved"]["weight"] == 0.6
    assert ("collision", "front-collision") not in toy.edges    # taxonomy is not causality
    assert toy.ancestors_of("front-collision") == ["collision", "execution-failure"]


def test_ranking_is_by_score_then_length_then_name(toy):
    exp = explain(toy, "part-moved", {"gripper-state": "clamping"})
    # unexpected-object -> collision: unknown, 0.6 x 0.5; collision -> part-moved: supported 0.6
    # moving-object -> front-collision: supported 0.5, but front-collision only refines
    #   collision (x 0.5); then collision -> part-moved 0.6
    assert chains(exp) == [
        ("unexpected-object -> collision -> part-moved", 0.18),
        ("moving-object -> collision -> part-moved", 0.15),
    ]
    second = exp.chains[1]
    assert [l.status for l in second.links] == ["supported", "supported"]
    assert second.links[0].effect == "front-collision" and second.links[0].via == "collision"
    assert second.links[0].evidence == ["gripper-state=clamping"]
    assert second.root_path == ["external-exception", "unexpected-object", "moving-object"]
    assert exp.chains[0].links[0].status == "unknown" and exp.chains[0].links[0].evidence == []
    # Same query, same answer: the order is deterministic.
    assert chains(explain(toy, "part-moved", {"gripper-state": "clamping"})) == chains(exp)


def test_evidence_excludes_a_chain_and_says_why(toy):
    exp = explain(toy, "part-lost", {"gripper-state": "clamping"})
    assert exp.chains == []
    assert exp.ruled_out
    for chain in exp.ruled_out:
        bad = [l for l in chain.links if l.status == "excluded"]
        assert bad and bad[0].evidence == ["gripper-state=clamping"]
    opened = explain(toy, "part-lost", {"gripper-state": "open"})
    assert chains(opened)[0] == ("gripper-fault -> part-lost", 0.5)


def test_unknown_evidence_halves_a_link(toy):
    without = explain(toy, "part-lost", {})
    assert dict(chains(without))["gripper-fault -> part-lost"] == 0.25


def test_link_into_a_general_node_explains_its_refinement(toy):
    exp = explain(toy, "front-collision", {})
    names = [c.nodes for c in exp.chains]
    assert ["unexpected-object", "front-collision"] in names      # link into collision
    assert ["moving-object", "front-collision"] in names          # its own link
    general = [c for c in exp.chains if c.nodes[0] == "unexpected-object"][0]
    assert general.links[0].effect == "collision" and general.links[0].via == "front-collision"


def test_a_link_marked_inherit_false_explains_its_effect_only():
    nodes = [node("system-fault", None, "system-fault", 0),
             node("ft-dropout", "system-fault", "system-fault", 1),
             node("external-exception", None, "external-exception", 0),
             node("unexpected-object", "external-exception", "external-exception", 1),
             node("execution-failure", None, "execution-failure", 0),
             node("deviation-detected", "execution-failure", "execution-failure", 1),
             node("collision", "deviation-detected", "execution-failure", 2),
             node("front-collision", "collision", "execution-failure", 3)]
    dropout = dataclasses.replace(link("ft-dropout", "deviation-detected", 0.3), inherit=False)
    g = CausalGraph.from_parts(Taxonomy(nodes), [dropout, link("unexpected-object", "collision", 0.6)])
    # A sensor fault explains an apparent deviation ...
    assert [c.nodes for c in explain(g, "deviation-detected", {}).chains][0] == ["ft-dropout", "deviation-detected"]
    # ... never a real collision; a link into a failure class still explains its refinements.
    roots = [c.root for c in explain(g, "front-collision", {}).chains]
    assert roots == ["unexpected-object"]
    dropout = dataclasses.replace(dropout, inherit=True)
    g = CausalGraph.from_parts(Taxonomy(nodes), [dropout, link("unexpected-object", "collision", 0.6)])
    assert "ft-dropout" in [c.root for c in explain(g, "front-collision", {}).chains]


def test_builtin_kb_never_explains_a_collision_by_a_sensor_fault():
    g = CausalGraph.from_kb(load_kb())
    for failure in ("front-collision", "collision-in-tool-bottom-front", "part-moved", "obstruction"):
        exp = explain(g, failure, {})
        assert not [c.nodes for c in exp.chains + exp.ruled_out
                    if g.nodes[c.root]["family"] == "system-fault" and "deviation-detected" in
                    [l.effect for l in c.links]], failure
    assert explain(g, "deviation-detected", {"ft-signal": "dropout"}).chains[0].root == "ft-dropout"


def test_link_into_a_refinement_explains_the_general_node_at_half_weight(toy):
    exp = explain(toy, "collision", {"gripper-state": "clamping"})
    scores = dict(chains(exp))
    assert scores["moving-object -> collision"] == pytest.approx(0.5 * 1.0 * 0.5)
    assert scores["unexpected-object -> collision"] == pytest.approx(0.6 * 0.5)


def test_cycles_do_not_loop_and_chains_start_at_root_causes(toy):
    exp = explain(toy, "part-moved", {"gripper-state": "open"})
    for c in exp.chains + exp.ruled_out:
        assert len(set(c.nodes)) == len(c.nodes)
        assert toy.nodes[c.nodes[0]]["family"] in ("system-fault", "external-exception")
    # gripper-fault -> part-lost -> unexpected-object -> collision -> part-moved goes through the cycle edge
    assert any(c.nodes[:3] == ["gripper-fault", "part-lost", "unexpected-object"] for c in exp.ruled_out)


def test_levels_of_detail(toy):
    exp = explain(toy, "front-collision", {})
    assert exp.levels == ["execution-failure", "collision", "front-collision"]
    assert [d["level"] for d in exp.level_details] == [0, 1, 2]
    assert exp.level_details[1]["description"] == "the robot hit something"
    text = format_explanation(exp)
    assert "Levels of detail:" in text and "collision (level 1): the robot hit something" in text


def test_unknown_failure_and_evidence_are_input_errors(toy):
    with pytest.raises(ExplainError) as err:
        explain(toy, "front-colision", {})
    assert err.value.code == "EX101" and "front-collision" in str(err.value)
    with pytest.raises(ExplainError) as err:
        explain(toy, "collision", {"gripper": "open"})
    assert err.value.code == "EX102" and "gripper-state" in str(err.value)
    with pytest.raises(ExplainError) as err:
        explain(toy, "collision", {"gripper-state": "shut"})
    assert err.value.code == "EX103"


def test_builtin_kb_explains_the_fig3_case():
    kb = load_kb()
    g = CausalGraph.from_kb(kb)
    exp = explain(g, "part-moved", {"gripper-state": "clamping", "ft-signal": "ok"})
    top = exp.chains[0]
    assert top.nodes[-1] == "part-moved"
    assert g.nodes[top.root]["family"] == "external-exception"
    assert any("collision" in n for n in top.nodes)
    # A sensor fault explains an apparent deviation, never a part moved by a collision ...
    assert not any(c.root.startswith("ft-") for c in exp.chains + exp.ruled_out)
    # ... and a healthy force/torque signal rules it out as the cause of the deviation.
    dev = explain(g, "deviation-detected", {"gripper-state": "clamping", "ft-signal": "ok"})
    assert not any(c.root.startswith("ft-") for c in dev.chains)
    assert any(c.root.startswith("ft-") for c in dev.ruled_out)
    assert set(exp.to_dict()) >= {"failure", "levels", "chains", "ruled_out", "evidence"}


def test_dot_output_names_every_node_and_edge(toy):
    text = to_dot(toy)
    assert text.startswith("digraph causal {") and text.rstrip().endswith("}")
    for u, v in toy.edges:
        assert f'"{u}" -> "{v}" [label=' in text
    for n in toy.nodes:
        assert f'"{n}" [fillcolor=' in text


def test_the_fingerprint_follows_what_explanations_depend_on():
    # explanations are kept per fingerprint, for every supervisor of the same KB
    from engine.supervisor.explanation import CausalExplainer

    kb = load_kb()
    a, b = CausalGraph.from_kb(kb), CausalGraph.from_kb(kb)
    assert a.fingerprint() == b.fingerprint()
    cause, effect = next(iter(b.edges))
    b.edges[cause, effect]["weight"] += 0.1
    assert a.fingerprint() != b.fingerprint()
    first, again, other = CausalExplainer(kb, a), CausalExplainer(kb, CausalGraph.from_kb(kb)), CausalExplainer(kb, b)
    chains = first.explain(effect, {})
    assert again.explain(effect, {}) == chains and again._explained is first._explained
    assert other._explained is not first._explained
