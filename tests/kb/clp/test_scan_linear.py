"""The scans over raw text for construct keywords stay linear in the text.

A plain data file of a few hundred kilobytes (many ``(deffacts`` in one string, or
many such strings in text the reader refuses) used to keep ``kb check`` busy for
minutes to hours, since each hit was located from the start of the text. These
inputs take well under a second now; the bound below is a hang guard on a
shared machine, not a speed target (the quadratic scans took minutes on them).
"""
from __future__ import annotations

import time
from pathlib import Path

from kb.clp.hidden import hidden_constructs, unreadable_constructs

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


def test_many_templates_and_many_ordered_facts_are_checked_in_linear_time():
    # 5,000 templates and 50,000 ordered facts of a name no template has: each
    # fact asked every template whether it was its own (250 M comparisons, 45 s)
    from kb.clp.safety import check_clp
    text = "".join(f"(deftemplate zz-t{i} (slot a))\n" for i in range(5000))
    text += "(deffacts zz-d " + "(zz-o 1) " * 50_000 + ")\n"
    t0 = time.perf_counter()
    diags = check_clp(text, "t.clp")
    assert not [d for d in diags if d.code.startswith("KB4")] and time.perf_counter() - t0 < 20


def test_what_a_construct_prints_while_it_loads_is_read_in_linear_time(tmp_path):
    # 2^14 printed lines that each look like the start of a CLIPS message: each
    # was read as a message running to the end of the text (10 s and 700 MB at
    # 2^13, four times that per doubling); each line now ends the one before
    from engine.clips.messages import clips_diagnostics
    text = "[A1] x\n" * (1 << 14) + "[ARGACCES2] f.clp, Line 3: Function '+' expected argument #2.\n"
    t0 = time.perf_counter()
    diags = clips_diagnostics(text, "f.clp")
    assert len(diags) == (1 << 14) + 1 and diags[-1].line == 3 and time.perf_counter() - t0 < 20
    assert all(len(d.message) < 100 for d in diags)


def test_a_long_line_printed_a_piece_at_a_time_is_taken_in_linear_time():
    # a deffacts that printed 100,000 pieces with no line end kept the trial busy
    # for 19 s and the real reset for a minute more: each piece rebuilt the line
    from engine.clips.messages import Capture
    cap = Capture()
    t0 = time.perf_counter()
    for _ in range(300_000):
        cap.write("stdout", "ab")
    cap.write("stdout", "c\nd")
    took = time.perf_counter() - t0
    # the line is kept up to 4,096 characters, and says how many more were cut
    kept = "ab" * 2048
    assert cap.take() == kept + f" [... {600_001 - len(kept)} more characters of this line cut]\nd" and took < 20


def test_many_ordered_facts_then_many_templates_are_checked_in_linear_time():
    # 20,000 ordered facts of distinct names, then 20,000 templates: each
    # template asked every name read so far whether it was its own (400 M
    # comparisons, 83 s); it is one lookup now
    from kb.clp.safety import check_clp
    n = 20_000
    text = "(deffacts zz-d " + "".join(f"(zz-o{i})" for i in range(n)) + ")\n"
    text += "".join(f"(deftemplate zz-t{i})\n" for i in range(n))
    t0 = time.perf_counter()
    diags = check_clp(text, "u.clp")
    assert not [d for d in diags if d.code.startswith("KB4")] and time.perf_counter() - t0 < 20


def test_a_long_cycle_of_calls_gives_short_messages():
    # 20,000 deffunctions calling each other in a ring: each of the 20,000
    # KB407 messages spelled the whole ring (4 GB of diagnostics)
    from kb.clp.safety import check_clp
    n = 20_000
    text = "".join(f"(deffunction zz-f{i} () (zz-f{(i + 1) % n}))\n" for i in range(n))
    t0 = time.perf_counter()
    diags = [d for d in check_clp(text, "c.clp") if d.code == "KB407"]
    assert len(diags) == n and time.perf_counter() - t0 < 30
    assert max(len(d.message) for d in diags) < 400 and f"({n} in all)" in diags[0].message


def test_kb_check_of_a_folder_reads_each_sibling_once_for_its_hints(tmp_path, monkeypatch, capsys):
    # 200 calls in one file to a function only its sibling defines: each call's
    # diagnostic read and parsed every other file of the folder again (a 3 MB
    # folder took over 5 minutes)
    import kb.check
    from engine.cli import main
    (tmp_path / "b.clp").write_text("".join(f"(defrule zz-r{i} (zz-go) => (zz-f {i}))\n" for i in range(200)))
    (tmp_path / "z.clp").write_text("(deffunction zz-f (?x) ?x)\n")
    reads = []
    real = kb.check.read_clp_text
    monkeypatch.setattr(kb.check, "read_clp_text", lambda path, *a: reads.append(Path(path).name) or real(path, *a))
    assert main(["kb", "check", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert err.count("which " + str(tmp_path / "z.clp") + " defines") >= 1
    assert reads.count("z.clp") <= 2, reads.count("z.clp")  # the static check, then the hints


def test_a_slot_with_many_allowed_values_and_defaults_is_checked_in_linear_time():
    # 20,000 allowed symbols and 20,000 default values: the set of the allowed
    # ones was made again for each default value (80 s)
    from kb.clp.safety import check_clp
    n = 20_000
    text = ("(deftemplate zz-t (multislot a (allowed-symbols " + " ".join(f"s{i}" for i in range(n))
            + ") (default " + " ".join("s0" for _ in range(n)) + ")))\n"
            "(deffacts zz-d (zz-t (a s1)))\n")
    t0 = time.perf_counter()
    diags = check_clp(text, "t.clp")
    assert not diags and time.perf_counter() - t0 < 20


def test_a_slot_with_many_types_and_allowed_values_is_checked_in_linear_time():
    # 10,000 type names and 10,000 allowed symbols: the set of the types was
    # made again for each allowed value (93 s)
    from kb.clp.safety import check_clp
    n = 10_000
    text = ("(deftemplate zz-t (multislot a (type " + " ".join("SYMBOL" for _ in range(n))
            + ") (allowed-symbols " + " ".join(f"s{i}" for i in range(n)) + ")))\n")
    t0 = time.perf_counter()
    check_clp(text, "t.clp")
    assert time.perf_counter() - t0 < 20


def test_a_string_of_many_construct_keywords_gives_one_diagnostic():
    # 110,000 '(defrule ' in one string: one diagnostic object each (444,444 for
    # 4 MB, 1.6 GB for the 32 MiB the reader takes) before the printed dedupe
    from kb.clp.safety import check_clp
    text = '(deffacts zz-d (zz-v "' + "(defrule " * 110_000 + '"))\n'
    diags = [d for d in check_clp(text, "s.clp") if d.code == "KB405"]
    assert len(diags) == 1 and diags[0].line == 1


def test_the_scan_for_terminal_reads_is_linear_in_a_long_run_of_parentheses():
    # the engine asks every loaded text whether it reads the terminal: at each
    # '(' the module prefix of the pattern ran to the end of the run of
    # non-blank characters and back (200 KB of '(' in a string: 99 s)
    from engine.clips.recorder import calls_read
    for text in ("(deffacts zz-d (zz-v \"" + "(" * N + "\"))\n", "(deffacts zz-d (zz-v " + "(a)" * N + "))\n"):
        t0 = time.perf_counter()
        assert not calls_read(text)
        assert time.perf_counter() - t0 < 20
    assert calls_read("(defrule r => (bind ?x (MAIN::readline)))") and calls_read("(defrule r => (read))")


def test_a_terminal_read_behind_a_comment_is_seen():
    # CLIPS skips a comment between '(' and the function's name; the quick
    # test did not, and a recorded run then let the rule read the process's
    # own standard input (the operator's terminal) instead of end of input
    from engine.clips.recorder import calls_read
    assert calls_read("(defrule zz-r => (bind ?x (;c\n  readline)) (printout t ?x crlf))")
    assert not calls_read("(defrule zz-r => (printout t \"(;c\n readline)\" crlf)) ; (read)\n")


def test_a_rule_reading_behind_a_comment_gets_end_of_input_not_the_terminal(tmp_path):
    import subprocess
    import sys
    clp = tmp_path / "rd.clp"
    clp.write_text('(deffacts zz-d (zz-go))\n(defrule zz-r (zz-go) => (bind ?x (;c\n  readline)) '
                   '(printout t "GOT " ?x crlf))\n')
    code = ("import sys; from engine.clips import Engine; e = Engine(trust=False); e.load_rules([sys.argv[1]]); "
            "e.run(); print(e.take_output())")
    res = subprocess.run([sys.executable, "-c", code, str(clp)], input="operator-secret-answer\n",
                         capture_output=True, text=True, timeout=60, cwd=Path(__file__).parents[3])
    assert "operator-secret-answer" not in res.stdout + res.stderr, res.stdout
    assert "GOT EOF" in res.stdout + res.stderr, (res.stdout, res.stderr[-1000:])


def test_the_check_has_a_time_budget_and_names_the_file(tmp_path, monkeypatch, capsys):
    # a check past its budget refuses the file with KB311 (the default budget,
    # 300 s, is far above what the largest file allowed takes; here 0.05 s)
    import kb.clp.safety as safety
    from engine.cli import main
    clp = tmp_path / "facts.clp"
    clp.write_text("(deffacts zz-d " + "(zz-v 1 \"abc\" x) " * 40_000 + ")\n")   # about 0.3 s to read alone
    monkeypatch.setattr(safety, "CHECK_SECONDS", 0.05)
    assert main(["kb", "check", str(clp)]) == 1
    err = capsys.readouterr().err
    assert f"{clp}: [KB311] the safety check of this file took more than its time budget of 0.05 s" in err, err
    monkeypatch.setattr(safety, "CHECK_SECONDS", 300.0)
    assert main(["kb", "check", str(clp)]) == 0


def test_comment_lines_that_open_a_list_are_scanned_once():
    """Lines ';(' inside one construct: each '(' in a comment started a scan
    over every comment line after it (24 KB took 15 s, 1 MB hours)."""
    n = 100_000
    text = "(deffacts zz-d\n" + ";(\n" * n + "(zz-a))\n"
    hits, took = _timed(hidden_constructs, text)
    assert hits == [] and took < 20
    hits, took = _timed(hidden_constructs, "(deffacts zz-d\n" + ";(\n" * n + "(deffacts zz-b))\n")
    assert hits == [(n + 2, "deffacts")] and took < 20
    # the same in text the reader refuses (an unterminated string at the end)
    hits, took = _timed(unreadable_constructs, text + '"')
    assert hits == [] and took < 20


def test_a_pair_across_comment_lines_is_still_found():
    # the '(' in a comment, then blank and comment lines, then the keyword: CLIPS's scan reads it so
    assert list(hidden_constructs("(deffacts zz-d ;(\n  ; x\n\r\n defglobal)\n")) == [(1, "defglobal")]
    assert list(hidden_constructs("(deffacts zz-d ;( x\n defglobal)\n")) == []


def test_every_construct_keyword_passes_the_scans_first_filter():
    from kb.clp.grammar import CONSTRUCTS
    assert all(k.startswith("d") for k in CONSTRUCTS)


def test_many_handlers_sending_computed_messages_to_themselves_check_in_bounded_memory(tmp_path):
    """Each handler doing a computed send to ?self got an edge to every handler:
    10,000 of them (900 KB) asked for gigabytes. Under a 1 GiB limit the check
    now names every one (KB407) instead of running out of memory."""
    import subprocess
    import sys
    code = ("import resource; resource.setrlimit(resource.RLIMIT_AS, (2**30, 2**30))\n"
            "from kb.clp import check_clp\n"
            "n = 10000\n"
            "text = '(defclass ZZ-C (is-a USER))\\n' + ''.join("
            "f'(defmessage-handler ZZ-C zz-m{i} () (send ?self (sym-cat zz- m{i})))\\n' for i in range(n))\n"
            "d = check_clp(text, 'a.clp')\n"
            "print(sorted({x.code for x in d}), len(d))\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                         cwd=Path(__file__).parents[3])
    assert res.returncode == 0, res.stderr
    assert res.stdout.split() == ["['KB407']", "10000"], res.stdout + res.stderr


def test_a_text_of_millions_of_tokens_is_refused_before_it_fills_the_memory(monkeypatch):
    """Each token read costs some 80 bytes: 8 MiB of one-letter symbols took
    half a gigabyte, and a set of 32 MiB files gigabytes, before any budget
    looked. Past MAX_TOKENS (2 million; 10,000 here, for speed) a text is
    refused whole (KB301)."""
    from kb.clp import check_clp, reader
    from kb.clp.reader import Atom
    assert reader.MAX_TOKENS == 2_000_000
    monkeypatch.setattr(reader, "MAX_TOKENS", 10_000)
    text = "(deffacts zz-d (zz-a " + "a " * 10_010 + "))\n"
    diags = check_clp(text, "big.clp")
    assert [(d.line, d.code) for d in diags] == [(1, "KB301")] and "tokens" in diags[0].message
    assert not hasattr(Atom("a", 1), "__dict__")   # a token holds its three fields only
