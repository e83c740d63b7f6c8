"""The set of rule files one load reads is bounded: at most 1,000 files and
64 Mi characters in all (each file may hold 32 MiB, and the static check of
a set holds every file's tree at once). Past either, the load is refused on
the file that goes past (``KB307``), the files after it are not read, and
the engine keeps the rules it had."""
from __future__ import annotations

import pytest

from engine.clips import Engine
from engine.clips.loading import MAX_SET_CHARS, MAX_SET_FILES
from engine.errors import ClipsError


def test_more_files_than_one_load_reads_are_refused(tmp_path):
    files = []
    for i in range(MAX_SET_FILES + 2):
        f = tmp_path / f"r{i:04d}.clp"
        f.write_text(f"(deffacts zz-d{i} (zz-a {i}))\n")
        files.append(f)
    eng = Engine(record=False)
    eng.load_rules(files[:3])
    with pytest.raises(ClipsError) as info:
        eng.load_rules(files)
    [d] = info.value.diagnostics
    assert (d.path, d.code) == (str(files[MAX_SET_FILES]), "KB307"), d
    assert f"more than {MAX_SET_FILES} rule files in one load" in d.message
    assert [f.name for f in eng.files] == [f.name for f in files[:3]]   # the old rules stay


def test_more_text_than_one_load_reads_is_refused(tmp_path):
    comment = ";" + "x" * 1023 + "\n"
    each = (MAX_SET_CHARS // 3 + 4096) // len(comment)   # three files go past the set's bound
    files = []
    for i in range(4):
        f = tmp_path / f"big{i}.clp"
        f.write_text(comment * each + f"(deffacts zz-d{i} (zz-a {i}))\n")
        files.append(f)
    with pytest.raises(ClipsError) as info:
        Engine(record=False).load_rules(files)
    [d] = info.value.diagnostics
    assert (d.path, d.code) == (str(files[2]), "KB307"), d
    assert "more than 64 Mi characters with this one (3 files)" in d.message
    eng = Engine(record=False)   # two of them load
    eng.load_rules(files[:2])
    assert eng.files[-2:] == files[:2]


def test_as_many_files_as_one_load_reads_load_each_with_its_rule(tmp_path):
    """After each file the load listed and printed every rule loaded so far:
    1,000 one-rule files ran past the load's 20 s time budget (KB310), the
    more so when one rule is long (its text printed once a file). Each
    checked file's rules are now the ones its own defrules named."""
    files = []
    for i in range(MAX_SET_FILES):
        f = tmp_path / f"f{i:04d}.clp"
        long = " ".join(['"' + "x" * 1000 + '"'] * 200) if i == 0 else i   # 200 KB of text in the first
        f.write_text(f"(defrule zz-r{i} (zz-a{i} ?x) (zz-b ?x) => (printout t {long} crlf))\n")
        files.append(f)
    eng = Engine(record=False)
    eng.load_rules(files)
    assert [eng.rules_by_file[str(f)] for f in files] == [[f"zz-r{i}"] for i in range(MAX_SET_FILES)]
