"""``cellsup kb show taxonomy`` prints the tree however deep it is."""
from __future__ import annotations

from types import SimpleNamespace

from engine.cli.kb_cmd import show_taxonomy
from kb.model import Taxonomy, TaxonomyNode


def test_a_taxonomy_deeper_than_pythons_recursion_limit_is_shown():
    # the tree was printed by a function calling itself once per level: a chain
    # of 1,200 nodes ended in a RecursionError traceback
    n = 1200
    nodes = [TaxonomyNode("zz-n0", None, "zz-n0", 0, "root")]
    nodes += [TaxonomyNode(f"zz-n{i}", f"zz-n{i - 1}", "zz-n0", i, "d") for i in range(1, n)]
    text = show_taxonomy(SimpleNamespace(taxonomy=Taxonomy(nodes)), "text")
    lines = text.splitlines()
    assert len(lines) == n
    assert lines[0] == "zz-n0 [0]  root" and lines[-1] == "  " * (n - 1) + f"zz-n{n - 1} [{n - 1}]  d"


def test_siblings_keep_their_order_under_their_parent():
    nodes = [TaxonomyNode("r", None, "r", 0, "root"), TaxonomyNode("a", "r", "r", 1, "x"),
             TaxonomyNode("a1", "a", "r", 2, "x"), TaxonomyNode("b", "r", "r", 1, "x")]
    text = show_taxonomy(SimpleNamespace(taxonomy=Taxonomy(nodes)), "text")
    assert [ln.strip().split()[0] for ln in text.splitlines()] == ["r", "a", "a1", "b"]
