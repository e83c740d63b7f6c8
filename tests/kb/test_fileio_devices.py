"""A KB file that is a link to a device is refused without the device being
opened: opening some devices acts by itself (a hardware watchdog starts, a
tape rewinds), and the reader opened what the link led to before it looked
(red team). Shown with a FIFO, whose opening for reading releases a writer
waiting for a reader."""
from __future__ import annotations

import os
import threading
import time

import pytest

from kb.fileio import read_once, read_regular


class _Refused(Exception):
    def __init__(self, message, **where):
        super().__init__(message)


def _writer_waits(fifo) -> tuple[threading.Thread, threading.Event]:
    opened = threading.Event()

    def write() -> None:
        fd = os.open(fifo, os.O_WRONLY)   # blocks until someone opens the FIFO for reading
        opened.set()
        os.close(fd)

    thread = threading.Thread(target=write, daemon=True)
    thread.start()
    time.sleep(0.3)   # (the writer is waiting in its open)
    return thread, opened


@pytest.mark.parametrize("how", ["read_once through a link", "read_regular"])
def test_a_fifo_or_device_is_never_opened(how, tmp_path):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    rules = tmp_path / "kb" / "rules"
    rules.mkdir(parents=True)
    link = rules / "x.clp"
    link.symlink_to(fifo)
    thread, opened = _writer_waits(fifo)
    try:
        if how == "read_regular":
            with pytest.raises(OSError, match="not a regular file"):
                read_regular(fifo)
        else:
            with pytest.raises(_Refused, match="not a regular file"):
                read_once(link, 1 << 20, _Refused, {}, inside=tmp_path / "kb")
        assert not opened.wait(0.5), "the FIFO was opened for reading"
    finally:
        fd = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)   # let the writer go
        thread.join(5)
        os.close(fd)


def test_a_regular_file_through_a_link_inside_the_folder_is_read(tmp_path):
    kb = tmp_path / "kb"
    (kb / "rules").mkdir(parents=True)
    (kb / "real.clp").write_text("(defrule r =>)\n")
    (kb / "rules" / "x.clp").symlink_to(kb / "real.clp")
    assert read_once(kb / "rules" / "x.clp", 1 << 20, _Refused, {}, inside=kb) == b"(defrule r =>)\n"
    assert read_regular(kb / "real.clp") == b"(defrule r =>)\n"
    with pytest.raises(OSError, match="symbolic link"):
        read_regular(kb / "rules" / "x.clp")
