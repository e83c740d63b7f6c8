"""A causal graph through which too many chains could reach one failure is
refused when the KB is read (KB226): explaining it would walk every chain."""
from __future__ import annotations

import random
import shutil
from pathlib import Path

import pytest

from engine.causal import CausalGraph, explain
from engine.cli import main
from kb import KBError, check_paths, load_kb
from kb.loader import builtin_root
from kb.model import CausalLink, Taxonomy, TaxonomyNode
from kb.readers.causal import MAX_CHAINS, chain_bound


def _fan_in_kb(tmp_path: Path, n: int) -> Path:
    """The built-in KB's YAML files plus ``n`` causes that all cause each other and collision."""
    root = tmp_path / "kb"
    shutil.copytree(builtin_root(), root, ignore=shutil.ignore_patterns("rules", "learned"))
    tax = root / "taxonomy.yaml"
    tax.write_text(tax.read_text(encoding="utf-8") + "".join(
        f"  zz-c{i}: {{parent: external-exception, level: 1, label: zz, description: zz}}\n" for i in range(n)),
        encoding="utf-8")
    causal = root / "causal.yaml"
    links = [(f"zz-c{i}", "collision") for i in range(n)]
    links += [(f"zz-c{i}", f"zz-c{j}") for i in range(n) for j in range(n) if i != j]
    causal.write_text(causal.read_text(encoding="utf-8") + "".join(
        f"  - {{cause: {c}, effect: {e}, weight: 0.5, description: zz}}\n" for c, e in links), encoding="utf-8")
    return root


def test_the_builtin_kb_is_far_under_the_bound():
    kb = load_kb()
    worst, _node = chain_bound(kb.causal, kb.taxonomy)
    assert 0 < worst < MAX_CHAINS / 20


def test_a_fan_in_of_causes_is_refused_before_any_explanation(tmp_path, capsys):
    # 40 causes of each other: 1,640 links, and an explanation of 'collision' walking tens of
    # millions of chains (it ran past 100 s and 2 GB); `kb check` called it OK
    root = _fan_in_kb(tmp_path, 40)
    diags = [d for d in check_paths([root]) if d.code == "KB226"]
    assert len(diags) == 1 and diags[0].path == str(root / "causal.yaml")
    assert "chains of at most 4 links could explain" in diags[0].message
    with pytest.raises(KBError):
        load_kb(root)
    assert main(["explain", "collision", "--kb", str(root)]) == 1
    err = capsys.readouterr().err
    assert "[KB226]" in err and "Traceback" not in err
    # a small fan-in stays allowed
    assert not [d for d in check_paths([_fan_in_kb(tmp_path / "small", 4)]) if d.code == "KB226"]


@pytest.mark.parametrize("seed", range(12))
def test_the_bound_holds_the_chains_an_explanation_really_walks(seed):
    rng = random.Random(seed)
    nodes = [TaxonomyNode(f, None, f, 0, f) for f in ("system-fault", "external-exception", "execution-failure")]
    for i in range(rng.randint(5, 25)):
        parent = rng.choice(nodes)
        nodes.append(TaxonomyNode(f"n{i}", parent.name, parent.family, parent.level + 1, "n"))
    tax = Taxonomy(nodes)
    names = [n.name for n in nodes]
    pairs = {(rng.choice(names), rng.choice(names)) for _ in range(rng.randint(5, 60))}
    links = [CausalLink(c, e, "d", [], [], 0.5, inherit=rng.random() < 0.8) for c, e in pairs if c != e]
    worst, _node = chain_bound(links, tax)
    graph = CausalGraph.from_parts(tax, links)
    walked = max(len(ex.chains) + len(ex.ruled_out) for ex in (explain(graph, n) for n in names))
    assert walked <= worst
