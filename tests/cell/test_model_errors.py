"""Cell model YAML errors: path:line: [CM1xx] message, all problems at once, nothing half-built."""
from __future__ import annotations

import textwrap

import pytest

from cell.errors import CellModelError
from cell.model import builtin_cell_files, load_cell_model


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
