"""Files written into folders someone else may have prepared: a link planted under the
name cellsup writes is replaced, never written through; reads do not follow links."""
from __future__ import annotations

import os

import pytest

from kb.fileio import create_new, folder_refusal, read_regular, refusal, replace_file


def test_replace_file_replaces_a_planted_link_and_keeps_the_file_it_led_to(tmp_path, victim):
    out = tmp_path / "out"
    out.mkdir()
    (out / "report.json").symlink_to(victim)
    replace_file(out / "report.json", "{}")
    assert victim.read_text() == "precious user data"
    assert not (out / "report.json").is_symlink() and (out / "report.json").read_text() == "{}"
    assert sorted(p.name for p in out.iterdir()) == ["report.json"]   # no temporary left


def test_replace_file_through_a_dangling_link_creates_nothing_where_it_leads(tmp_path):
    target = tmp_path / "elsewhere" / "authorized_keys"
    target.parent.mkdir()
    (tmp_path / "out.txt").symlink_to(target)
    replace_file(tmp_path / "out.txt", b"data")
    assert not target.exists() and (tmp_path / "out.txt").read_bytes() == b"data"


def test_a_failed_replace_leaves_the_old_file_and_no_temporary(tmp_path):
    (tmp_path / "d").mkdir()
    with pytest.raises(IsADirectoryError):
        replace_file(tmp_path / "d", "text")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d"]


def test_create_new_never_reuses_a_name(tmp_path):
    a = create_new(tmp_path, "a", prefix=".x.", suffix=".new")
    b = create_new(tmp_path, "b", prefix=".x.", suffix=".new")
    assert a != b and a.read_text() == "a" and b.read_text() == "b" and oct(a.stat().st_mode & 0o777) == "0o644"


def test_refusals_name_links_fifos_and_files_in_place_of_folders(tmp_path, victim):
    (tmp_path / "link").symlink_to(victim)
    os.mkfifo(tmp_path / "fifo")
    assert refusal(tmp_path / "link") == f"a symbolic link (to {victim}), not a file cellsup wrote"
    assert refusal(tmp_path / "fifo") == "a FIFO, not a regular file"
    assert refusal(victim) is None and refusal(tmp_path / "absent") is None
    assert folder_refusal(tmp_path / "link").startswith("a symbolic link")
    assert folder_refusal(victim) == "a file, not a folder"
    assert folder_refusal(tmp_path) is None and folder_refusal(tmp_path / "absent") is None


def test_read_regular_does_not_follow_a_link(tmp_path, victim):
    (tmp_path / "link").symlink_to(victim)
    assert read_regular(victim) == b"precious user data" and read_regular(tmp_path / "absent") is None
    with pytest.raises(OSError):
        read_regular(tmp_path / "link")
    os.mkfifo(tmp_path / "fifo")
    with pytest.raises(OSError):
        read_regular(tmp_path / "fifo")   # refused, not blocked on
