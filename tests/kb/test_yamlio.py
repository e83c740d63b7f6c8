"""kb.yamlio: every YAML value keeps its line, and schema problems name file and line."""
from __future__ import annotations

import pytest

from kb.errors import KBError, InputError
from kb.yamlio import Checker, load_yaml, parse_yaml
from kb.yamlpairs import parse_yaml_pairs


def test_lines_of_values_keys_and_list_items(tmp_path):
    p = tmp_path / "t.yaml"
    p.write_text("# header\nnodes:\n  a:\n    parent: root\n    tags:\n      - x\n      - y\n", encoding="utf-8")
    doc = load_yaml(p)
    a = doc["nodes"]["a"]
    assert a.line == 4  # a block mapping starts at its first key
    assert doc["nodes"].key_line("a") == 3
    assert a["parent"].text == "root" and a["parent"].line == 4
    assert [t.line for t in a["tags"]] == [6, 7]
    assert doc.plain() == {"nodes": {"a": {"parent": "root", "tags": ["x", "y"]}}}
    assert a["parent"].path == str(p)


def test_keys_are_source_text_and_scalars_keep_text():
    doc = parse_yaml("no: false\n1: 0.50\n", "k.yaml")
    assert list(doc.keys()) == ["no", "1"]
    assert doc["no"].value is False and doc["no"].text == "false"
    assert doc["1"].value == 0.5 and doc["1"].text == "0.50"


@pytest.mark.parametrize(
    "text, line",
    [
        ("a: [1, 2\n", 1),            # unclosed flow sequence
        ("a: 1\n b: 2\n", 2),          # bad indentation
        ("a: 1\nb: 'open\n", 2),       # unterminated quoted scalar: clamped to the last line
        ("a:\n  - x\n  y: 2\n", 3),    # mapping key inside a list
    ],
)
def test_syntax_errors_carry_the_parser_line(text, line):
    with pytest.raises(KBError) as info:
        parse_yaml(text, "s.yaml")
    d = info.value.diagnostics[0]
    assert (d.path, d.line, d.code) == ("s.yaml", line, "KB100")
    assert "YAML syntax error" in d.message


def test_duplicate_keys_are_reported_with_both_lines():
    with pytest.raises(KBError) as info:
        parse_yaml("a: 1\nb: 2\na: 3\n", "d.yaml")
    assert str(info.value) == "d.yaml:3: [KB104] duplicate key 'a' (first at line 1)"


def test_other_prefix_and_error_class():
    class CellModelError(InputError):
        pass

    with pytest.raises(CellModelError) as info:
        parse_yaml("x: [\n", "cell.yaml", code_prefix="CM1", error=CellModelError)
    assert info.value.code == "CM100"


def test_unreadable_and_non_utf8_files(tmp_path):
    with pytest.raises(KBError) as info:
        load_yaml(tmp_path / "missing.yaml")
    assert info.value.code == "KB100" and "cannot read" in str(info.value)
    bad = tmp_path / "latin1.yaml"
    bad.write_bytes(b"a: 1\n" * 5000 + b"b: \xe9t\xe9\n")   # past the decoder's first buffer
    with pytest.raises(KBError, match="not UTF-8") as info:
        load_yaml(bad)
    assert info.value.diagnostics[0].line == 5001


def test_empty_document_is_null():
    assert parse_yaml("", "e.yaml").is_null
    assert parse_yaml("# only a comment\n", "e.yaml").is_null


def test_checker_collects_every_problem_with_its_line():
    doc = parse_yaml(
        "link:\n"
        "  cause: unexpected-object\n"
        "  weight: heavy\n"
        "  supports: gripper-state=open\n"
        "  colour: red\n",
        "c.yaml",
    )
    chk = Checker()
    link = doc["link"]
    assert chk.mapping(link, required=("cause", "effect", "weight"), optional=("supports",), what="link")
    assert chk.number(link["weight"], "weight") is None
    assert chk.str_list(link["supports"], "supports") is None
    got = [(d.line, d.code) for d in chk.diagnostics]
    assert got == [(2, "KB102"), (5, "KB103"), (3, "KB101"), (4, "KB101")]
    with pytest.raises(KBError) as info:
        chk.raise_if_any()
    # raised sorted by line so the user reads the file top to bottom
    assert [d.line for d in info.value.diagnostics] == [2, 3, 4, 5]


def test_checker_choices_ranges_and_types():
    doc = parse_yaml("f: systm-fault\nl: -1\nb: 'yes'\nn: true\nlst: [a, a]\n", "v.yaml")
    chk = Checker(code_prefix="PL1")
    assert chk.str(doc["f"], "family", choices=["system-fault"]) is None
    assert chk.number(doc["l"], "level", low=0, integer=True) is None
    assert chk.boolean(doc["b"], "flag") is None       # a quoted 'yes' is a string
    assert chk.number(doc["n"], "count") is None       # booleans are not numbers
    assert chk.str_list(doc["lst"], "list", unique=True) == ["a"]
    assert [d.code for d in chk.diagnostics] == ["PL105", "PL105", "PL101", "PL101", "PL105"]
    assert "'systm-fault' is not one of: system-fault" in chk.diagnostics[0].message


def test_merge_keys_resolve_like_safe_load():
    doc = parse_yaml("base: &b {x: 1}\nitem:\n  <<: *b\n  y: 2\n", "m.yaml")
    assert doc["item"].plain() == {"x": 1, "y": 2}


def test_nan_is_no_number_whatever_the_range():
    """``.nan`` compares false with every bound, so a range check alone lets it through."""
    doc = parse_yaml("w: .nan\nx: .nan\n", "n.yaml")
    chk = Checker()
    assert chk.number(doc["w"], "weight", low=0, high=1) is None
    assert chk.number(doc["x"], "gain") is None
    assert [(d.line, d.code) for d in chk.diagnostics] == [(1, "KB105"), (2, "KB105")]


def test_a_control_character_is_reported_on_its_line_in_one_line():
    with pytest.raises(KBError) as info:
        parse_yaml("a: 1\nb: 'é x'\nc: 'bell \x07'\n", "c.yaml")
    (d,) = info.value.diagnostics
    assert (d.line, d.code) == (3, "KB100") and "\n" not in d.message and "#x0007" in d.message


def test_pairs_keep_every_key_for_formats_that_report_them():
    """Plans and answers files name a repeated or numeric key themselves: nothing is dropped or merged."""
    doc = parse_yaml_pairs("a: 1\na: 2\n1: x\n[k]: y\n<<: {z: 3}\nt: !unknown tag\n", "p.yaml",
                           code="PL100", error=InputError)
    keys = [(k.kind, k.scalar, k.line) for k, _ in doc.pairs]
    assert keys == [("scalar", "a", 1), ("scalar", "a", 2), ("scalar", 1, 3), ("sequence", None, 4),
                    ("scalar", "<<", 5), ("scalar", "t", 6)]
    assert doc["a"].value == 1 and doc["t"].value == "tag"   # first value; an unknown tag keeps its text
    assert parse_yaml_pairs("# only a comment\n", "e.yaml", code="PL100", error=InputError) is None
    with pytest.raises(InputError) as info:
        parse_yaml_pairs("a: [1, 2\n", "s.yaml", code="OP100", error=InputError)
    assert info.value.code == "OP100" and info.value.diagnostics[0].line == 2


def test_a_bad_explicit_tag_is_a_diagnostic_not_a_traceback():
    with pytest.raises(KBError) as info:
        parse_yaml("sensors:\n  x: !!int abc\n", "s.yaml")
    assert str(info.value) == "s.yaml:2: [KB101] 'abc' is not a valid int"


def test_what_is_opened_is_checked_not_only_the_path(tmp_path):
    """A KB's YAML file swapped, after the path was checked, for a link leading
    out of the folder, a file with a second name or a FIFO was read (or the
    read blocked): the checks are made again on what is opened."""
    import os

    from kb.errors import KBError
    from kb.yamlio import load_yaml
    kb, outside = tmp_path / "kb", tmp_path / "outside"
    (kb / "domains").mkdir(parents=True)
    outside.mkdir()
    (outside / "secret.yaml").write_text("SECRET: hunter2\n")
    (kb / "domains" / "link.yaml").symlink_to(outside / "secret.yaml")
    os.link(outside / "secret.yaml", kb / "domains" / "hard.yaml")
    os.mkfifo(kb / "domains" / "fifo.yaml")
    (kb / "domains" / "ok.yaml").write_text("name: ok\n")
    for name, why in (("link", "leads outside"), ("hard", "hard links"), ("fifo", "not a regular file")):
        with pytest.raises(KBError, match=why) as err:
            load_yaml(kb / "domains" / f"{name}.yaml", inside=kb)
        assert "hunter2" not in str(err.value) and err.value.diagnostics[0].code == "KB100"
    assert load_yaml(kb / "domains" / "ok.yaml", inside=kb).value["name"].value == "ok"


@pytest.mark.parametrize("escape, code", [("\\e[2J", "U+001B"), ("\\x9b31m", "U+009B"), ("\\u202eevil", "U+202E"),
                                          ("\\0", "U+0000"), ("\\a", "U+0007")])
def test_a_quoted_escape_that_writes_a_control_character_is_refused(escape, code):
    # the reader checks the raw text only; a double-quoted escape writes the character into the value,
    # and a label or doc holding ESC or a bidi override would drive the terminal that shows it
    text = f'nodes:\n  a:\n    label: plain\n  b:\n    label: "system {escape} fault"\n'
    with pytest.raises(KBError) as info:
        parse_yaml(text, "t.yaml")
    assert str(info.value) == f"t.yaml:5: [KB100] a quoted escape writes the control character {code}: " \
                              "no value of a cellsup file may hold one"
    # a tab, a line feed and plain Unicode text still pass
    assert parse_yaml('a: "tab\\there\\nnext é ✓"\n', "t.yaml")["a"].value == "tab\there\nnext é ✓"
