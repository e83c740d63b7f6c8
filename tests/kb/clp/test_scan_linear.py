"""The scans over raw text for construct keywords stay linear in the text.

A plain data file of a few hundred kilobytes (many ``(deffacts`` in one string, or
many such strings in text the reader refuses) used to keep ``kb check`` busy for
minutes to hours, since each hit was located from the start of the text. These
inputs take well under a second now; the bound below is a hang guard on a
shared machine, not a speed target (the quadratic scans took minutes on them).
"""
from __future__ import annotations

import time

from kb.clp.grammar import hidden_constructs, unreadable_constructs

N = 200_000   # about 2 MB of text


def _timed(fn, text):
    t0 = time.perf_counter()
    hits = list(fn(text))
    return hits, time.perf_counter() - t0


def test_many_keywords_in_one_string_are_found_in_one_pass():
    text = "\n(deffacts zz-d (zz \"" + "(deffacts " * N + "\"))\n"
    hits, took = _timed(hidden_constructs, text)
    assert len(hits) == N and hits[0] == (2, "deffacts") and took < 20


def test_many_strings_in_unreadable_text_are_found_in_one_pass():
    text = "(deffacts zz-d (zz " + "\"(deffacts \" " * N + "))\n(deffacts zz-e (zz \"open\n(defglobal"
    hits, took = _timed(unreadable_constructs, text)
    # every string's keyword, then the one inside the unterminated string on line 3
    assert len(hits) == N + 1 and hits[-1] == (3, "defglobal") and took < 20


def test_a_long_chain_of_functions_to_a_reset_time_refusal_is_followed_in_one_walk():
    # 10,000 one-line deffunctions, each calling the next, the last one mem-used,
    # reached from a deffacts value: the fixed point over all functions took
    # minutes on this; one walk back along the calls takes a fraction of a second
    from kb.clp.safety import check_clp
    n = 10_000
    lines = [f"(deffunction zz-f{i} () (zz-f{i + 1}))" for i in range(n - 1)]
    lines += [f"(deffunction zz-f{n - 1} () (mem-used))", "(deffacts zz-d (zz (zz-f0)))"]
    t0 = time.perf_counter()
    diags = check_clp("\n".join(lines) + "\n", "chain.clp")
    took = time.perf_counter() - t0
    hit = [d for d in diags if d.code == "KB404"]
    assert hit and hit[0].line == n + 1 and "'mem-used'" in hit[0].message and took < 60
