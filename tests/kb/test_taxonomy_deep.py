"""A taxonomy is read in time linear in its size, however deep it is, with the
same diagnostics: cycles once each, levels checked against the real depth."""
from __future__ import annotations

import subprocess
import sys
import textwrap

from kb import check_paths


def _chain(n: int, parent: str = "system-fault", first_level: int = 1) -> str:
    lines = [f"  zz-n0: {{parent: {parent}, level: {first_level}, label: zz, description: zz}}"]
    lines += [f"  zz-n{i}: {{parent: zz-n{i - 1}, level: {first_level + i}, label: zz, description: zz}}"
              for i in range(1, n)]
    return "\n".join(lines) + "\n"


ROOTS = """nodes:
  system-fault: {level: 0, label: s, description: s}
  external-exception: {level: 0, label: e, description: e}
  execution-failure: {level: 0, label: x, description: x}
"""


def test_a_deep_chain_is_read_in_linear_time(tmp_path):
    # every node's whole ancestry was walked with list lookups: 1,000 levels took 7 s and 3,000
    # more than a minute; 6,000 now take a second or two (a hang guard, not a timing)
    p = tmp_path / "taxonomy.yaml"
    p.write_text(ROOTS + _chain(6000), encoding="utf-8")
    code = textwrap.dedent(f"""
        from pathlib import Path
        from kb import check_paths
        print(len(check_paths([Path({str(p)!r})])))
        """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0 and out.stdout.strip() == "0", out.stderr[-2000:]


def test_levels_cycles_and_unknown_parents_in_a_deep_chain(tmp_path):
    p = tmp_path / "taxonomy.yaml"
    text = ROOTS + _chain(300)
    text = text.replace("zz-n150: {parent: zz-n149, level: 151", "zz-n150: {parent: zz-n149, level: 7")
    # a cycle of three hanging off nothing, reached by a tail, and a node with an unknown parent
    text += ("  zz-c0: {parent: zz-c2, level: 1, label: c, description: c}\n"
             "  zz-c1: {parent: zz-c0, level: 1, label: c, description: c}\n"
             "  zz-c2: {parent: zz-c1, level: 1, label: c, description: c}\n"
             "  zz-tail: {parent: zz-c1, level: 9, label: c, description: c}\n"
             "  zz-lost: {parent: zz-nowhere, level: 9, label: c, description: c}\n")
    p.write_text(text, encoding="utf-8")
    got = [(d.line, d.code, d.message) for d in check_paths([p])]
    assert [(line, code) for line, code, _ in got] == [(155, "KB204"), (305, "KB202"), (309, "KB201")]
    assert got[0][2] == "taxonomy node 'zz-n150': level 7 but it is 151 below 'system-fault' " \
                        "(level must be the parent's level + 1)"
    assert got[1][2] == "taxonomy cycle: zz-c0 -> zz-c2 -> zz-c1 -> zz-c0 (each node's parent)"
