"""Cell model YAML errors: path:line: [CM1xx] message, all problems at once, nothing half-built.

The corpus of bad models is ``tests/cell/bad/``: each file starts with
``# expect: CODE LINE`` and goes through the loader and ``cellsup cell show --model FILE``.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from cell.errors import CellModelError
from cell.model import builtin_cell_files, load_cell_model
from engine.cli import main


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text).lstrip("\n"), encoding="utf-8")
    return p


def _codes(exc):
    return [(d.line, d.code) for d in exc.diagnostics]


def test_builtin_model_loads():
    fs = load_cell_model()
    assert {"cell", "Assembly-Cell", "assembly_robot", "assembly_role", "robot_component",
            "robot_ctrl_component", "plays", "supported_by", "controlled_by"} <= set(fs.frames)
    assert fs.relations["controlled_by"].inverse == "controls"
    # the frames, and the OPC UA mappings (opcua: sections, see docs/usage-opcua.md)
    assert [p.name for p in builtin_cell_files()] == ["blearn-opcua.yaml", "blearn.yaml", "frames.yaml",
                                                     "generic-robot-opcua.yaml"]


def test_unknown_is_a_and_relation_target_with_lines(tmp_path):
    p = _write(tmp_path, "bad.yaml", """
        servers: [operational_server]
        frames:
          relation: {}
          plays: {is_a: relation, inverse_relation: played_by, inherits: inclusion(main_attributes)}
          robot: {is_a: manufacturing_component}
          agent_1:
            is_a: agent
            plays: role_9
        """)
    with pytest.raises(CellModelError) as info:
        load_cell_model([p])
    assert _codes(info.value) == [(5, "CM110"), (7, "CM110"), (8, "CM112")]
    assert str(info.value.diagnostics[2]) == f"{p}:8: [CM112] frame 'agent_1', slot 'plays': unknown frame 'role_9'"


def test_syntax_error_has_line(tmp_path):
    p = _write(tmp_path, "syntax.yaml", """
        frames:
          cell:
            doc: [unclosed
        """)
    with pytest.raises(CellModelError) as info:
        load_cell_model([p])
    assert info.value.code == "CM100" and info.value.line is not None


def test_duplicate_frame_across_files_and_duplicate_key(tmp_path):
    a = _write(tmp_path, "a.yaml", "frames:\n  cell: {}\n")
    b = _write(tmp_path, "b.yaml", "frames:\n  other: {}\n  cell: {}\n")
    with pytest.raises(CellModelError) as info:
        load_cell_model([a, b])
    d = info.value.diagnostics[0]
    assert (d.path, d.line, d.code) == (str(b), 3, "CM113") and f"{a}:2" in d.message
    c = _write(tmp_path, "c.yaml", "frames:\n  cell: {}\n  cell: {}\n")
    with pytest.raises(CellModelError) as info:
        load_cell_model([c])
    assert info.value.code == "CM104" and info.value.line == 3


def test_bad_inherits_undeclared_server_mixed_facets_and_cycle(tmp_path):
    p = _write(tmp_path, "more.yaml", """
        servers: [operational_server]
        frames:
          relation: {}
          plays: {is_a: relation, inherits: main_attributes}
          a: {is_a: b}
          b: {is_a: a}
          robot:
            current_position:
              if_read: {server: plc, service: GET_POSITION}
            speed:
              if_write: {server: operational_server, service: SET_SPEED}
              colour: red
            lamp:
              if_read: {server: operational_server}
        """)
    with pytest.raises(CellModelError) as info:
        load_cell_model([p])
    codes = _codes(info.value)
    assert (4, "CM114") in codes
    assert (5, "CM111") in codes and (6, "CM111") in codes
    assert (9, "CM117") in codes
    assert (12, "CM116") in codes
    assert (14, "CM102") in codes


def test_inverse_relations_must_agree(tmp_path):
    p = _write(tmp_path, "inv.yaml", """
        frames:
          relation: {}
          controlled_by: {is_a: relation, inverse_relation: controls}
          controls: {is_a: relation, inverse_relation: drives}
        """)
    with pytest.raises(CellModelError) as info:
        load_cell_model([p])
    assert (3, "CM115") in _codes(info.value)


def test_cli_reports_model_errors_without_traceback(tmp_path, capsys):
    from engine.cli import main

    p = _write(tmp_path, "bad.yaml", "frames:\n  robot: {is_a: robt}\n")
    assert main(["cell", "show", "--model", str(p)]) == 1
    err = capsys.readouterr().err
    assert err.strip() == f"{p}:2: [CM110] frame 'robot': is_a names unknown frame 'robt'"


# -- the corpus of bad model files ---------------------------------------------------------
BAD = Path(__file__).parent / "bad"
FILES = sorted(BAD.glob("*.yaml"))


def _expect(path: Path) -> tuple[str, int]:
    m = re.fullmatch(r"# expect: (CM\d{3}) (\d+)", path.read_text().split("\n", 1)[0])
    assert m, f"{path.name}: first line must be '# expect: CODE LINE'"
    return m.group(1), int(m.group(2))


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_cell_show_reports_file_line_and_code(path, monkeypatch, capsys):
    code, line = _expect(path)
    monkeypatch.chdir(BAD)
    rc = main(["cell", "show", "--model", path.name])
    out, err = capsys.readouterr()
    assert rc == 1
    assert out == ""
    assert any(ln.startswith(f"{path.name}:{line}: [{code}] ") for ln in err.splitlines()), err
    assert all(re.match(r"^\S+:\d+: \[CM\d{3}\] \S", ln) for ln in err.splitlines()), err


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_loader_returns_nothing_on_a_bad_model(path):
    """The whole model is checked before anything is returned: one error, all diagnostics."""
    code, line = _expect(path)
    with pytest.raises(CellModelError) as exc:
        load_cell_model([path])
    assert (line, code) in [(d.line, d.code) for d in exc.value.diagnostics]


def test_a_bad_file_among_good_ones_refuses_the_whole_model(tmp_path):
    files = builtin_cell_files() + [BAD / "unknown-isa.yaml"]
    with pytest.raises(CellModelError):
        load_cell_model(files)
    assert load_cell_model().frame("blearn_robot") is not None  # the built-in model is unaffected


def test_child_process_exit_code_and_no_traceback():
    res = subprocess.run([sys.executable, "-m", "engine", "cell", "show", "--model", "isa-cycle.yaml"],
                         capture_output=True, text=True, timeout=60, cwd=BAD,
                         env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
    assert res.returncode == 1
    assert "Traceback" not in res.stderr
    assert res.stderr.startswith("isa-cycle.yaml:4: [CM111] ")



def test_quoted_escapes_that_write_control_characters_are_refused(tmp_path, capsys):
    # YAML's double-quoted escapes write ESC, C1 controls and bidi overrides past the reader's check
    # of the raw text; shown by `cell show`, they would drive the terminal
    p = _write(tmp_path, "esc.yaml", r"""
        frames:
          okframe:
            doc: plain
          "zz\e]0;title\a\e[2Jframe": {doc: plain}
          other: {doc: "evil \u202e"}
        """)
    with pytest.raises(CellModelError) as info:
        load_cell_model([p])
    assert _codes(info.value) == [(4, "CM100")]
    assert main(["cell", "show", "--model", str(p)]) == 1
    out, err = capsys.readouterr()
    assert out == "" and "\x1b" not in err
    assert err == (f"{p}:4: [CM100] a quoted escape writes the control character U+001B: "
                   "no value of a cellsup file may hold one\n")


def test_names_with_invisible_characters_are_refused(tmp_path, capsys):
    # a zero-width space or a no-break space makes a name look like another one
    p = _write(tmp_path, "hidden.yaml", r"""
        frames:
          "gripper\u200b": {doc: plain}
          okframe:
            "slot\u00a0x": {value: 1}
            "fingers\u2800": 2
        """)
    with pytest.raises(CellModelError) as info:
        load_cell_model([p])
    assert _codes(info.value) == [(2, "CM119"), (4, "CM119"), (5, "CM119")]
    assert main(["cell", "show", "--model", str(p)]) == 1
    err = capsys.readouterr().err
    assert "\u200b" not in err
    assert f"{p}:2: [CM119] frame name 'gripper\\u200b' holds a control or invisible character" in err


def test_cell_show_escapes_invisible_characters_in_docs(tmp_path, capsys):
    p = _write(tmp_path, "doc.yaml", r"""
        frames:
          okframe:
            doc: "looks\u200blike\u2028two lines"
            plain: 1
        """)
    assert main(["cell", "show", "--model", str(p)]) == 0
    out = capsys.readouterr().out
    assert "  # looks\\u200blike\\u2028two lines" in out.splitlines()
    assert "\u200b" not in out and "\u2028" not in out
