"""Every command block of README.md and docs/*.md prints what the text shows.

Each document runs once, its blocks in order in one scratch folder, through
the installed ``cellsup`` (see tests/docblocks.py for the block format and
the masks). ``CELLSUP_UPDATE_DOCS=1`` rewrites the outputs in the documents
from the runs instead of failing.
"""
from __future__ import annotations

import os
import warnings

import pytest

from tests import docblocks

UPDATE = os.environ.get("CELLSUP_UPDATE_DOCS", "") not in ("", "0")


class DocBlocksNotRun(UserWarning):
    """Some blocks of a document could not run here (data or a tool missing); the rest were compared."""


DOC_IDS = [str(d.relative_to(docblocks.ROOT)) for d in docblocks.DOCS]


@pytest.fixture(scope="module")
def sessions(tmp_path_factory):
    return {}


def _session(doc, sessions, tmp_path_factory):
    if doc not in sessions:
        s = docblocks.Session(doc, tmp_path_factory.mktemp("doc"))
        s.run_all()
        sessions[doc] = s
    return sessions[doc]


@pytest.mark.parametrize("doc", docblocks.DOCS, ids=DOC_IDS)
def test_documented_output(doc, sessions, tmp_path_factory):
    blocks = [b for b in docblocks.parse(doc) if b.is_command_block]
    if not blocks:
        pytest.skip(f"{doc.name} has no command blocks")
    s = _session(doc, sessions, tmp_path_factory)
    if UPDATE:
        problems = docblocks.update(doc, s.results)
        assert not problems, "\n".join(problems)
        return
    problems, skipped = [], []
    for block in blocks:
        res = s.results.get(block.line)
        if isinstance(res, str):
            skipped.append(f"{block.name}: {res}")
        else:
            problems += docblocks.check(block, res)
    assert not problems, ("\n\n".join(problems)
                          + "\n\nIf the new output is right: CELLSUP_UPDATE_DOCS=1 python -m pytest tests/test_docs.py")
    if skipped and len(skipped) == len(blocks):
        pytest.skip("not run: " + "; ".join(skipped))
    if skipped:   # the others were run and compared: a pass, with the rest named
        warnings.warn(f"{doc.name}: {len(blocks) - len(skipped)} of {len(blocks)} blocks compared; "
                      "not run: " + "; ".join(skipped), DocBlocksNotRun)


def test_every_command_block_is_recognised():
    # a block that shows `$ cellsup` is a command block unless a marker says why not
    for doc in docblocks.DOCS:
        for block in docblocks.parse(doc):
            if any(line.startswith("$ cellsup") for line in block.body):
                assert block.is_command_block or block.marker("skip"), block.name


def test_masks_are_narrow():
    m = docblocks.mask
    assert m("no problems (0.08 s)") == m("no problems (1.93 s)")
    assert m("20 episodes in 0.7 s, 30.8/s") == m("20 episodes in 12.1 s, 2.5/s")
    assert m("64 rules loaded") != m("62 rules loaded")
    assert m("event 77: sample 6") != m("event 78: sample 6")
    assert m("score 0.150") != m("score 0.120")


def test_elision_and_mismatch():
    assert docblocks.matches(["a", "...", "d"], ["a", "b", "c", "d"])
    assert docblocks.matches(["a", "...", "d"], ["a", "d"])
    assert not docblocks.matches(["a", "...", "d"], ["a", "b", "c"])
    assert not docblocks.matches(["a", "b"], ["a", "b", "c"])
    assert docblocks.refreshed(["a", "...", "z"], ["A", "b", "c", "Z"]) == ["A", "...", "Z"]
