"""The data readers and writers on inputs a user really passes (a pipe,
a file saved with a BOM, a paper file named ``.data``) and files the writers
produce, each as it reaches ``cellsup`` or the public functions."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from learning.dataset import Dataset

from learning.formats import detect_format, load_dataset, read_paper, read_uci, write_paper, write_uci
from learning.errors import DataError

ENV = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")


def _uci_text(n=2, T=15):
    rng = np.random.default_rng(n)
    out = []
    for i in range(n):
        out.append("normal" if i % 2 else "collision")
        out += ["\t" + "\t".join(str(v) for v in row) for row in rng.integers(-400, 400, size=(T, 6))]
        out += ["", ""]
    return "\n".join(out)


@pytest.mark.skipif(shutil.which("bash") is None, reason="needs bash for process substitution")
def test_data_from_a_pipe_is_read_once_and_whole(tmp_path):
    """``cellsup dataset info <(zcat lp1.data.gz)``: the detector must not eat the
    start of a pipe that the reader then reads without it."""
    src = tmp_path / "big.data"
    src.write_text(_uci_text(40))  # well over the 4 KiB the detector used to read
    cmd = f'"{sys.executable}" -m engine dataset info --json <(cat "{src}")'
    r = subprocess.run(["bash", "-c", cmd], capture_output=True, text=True, timeout=60, env=ENV)
    assert r.returncode == 0, r.stderr
    assert '"n_examples": 40' in r.stdout


PAPER = "behavior = failure\nfailure_type = collision\n1 2 3 4.\n\nbehavior = normal\n5 6 7 8.\n"


def test_a_paper_file_named_dot_data_is_read_as_paper(tmp_path):
    """The content decides the format, not the suffix: a paper file saved as ``.data``."""
    p = tmp_path / "examples.data"
    p.write_text(PAPER)
    assert detect_format(p) == "paper"
    ds = load_dataset(p)
    assert ds.labels == ["failure/collision", "normal"] and ds.features.shape == (2, 4)
    # and a UCI file with another suffix is read as UCI; --format still overrides
    q = tmp_path / "lp.txt"
    q.write_text(_uci_text(2))
    assert detect_format(q) == "uci" and len(load_dataset(q)) == 2
    with pytest.raises(DataError) as e:
        load_dataset(p, format="uci")
    assert (e.value.code, e.value.line) == ("LD102", 1)


def test_a_long_comment_header_does_not_hide_the_format(tmp_path):
    """A ``# features:`` line longer than the first 4 KiB is not an 'empty file'."""
    p = tmp_path / "ex.txt"
    names = [f"mean_feature_number_{i}_of_a_long_list" for i in range(200)]
    p.write_text("# features: " + " ".join(names) + "\n" + PAPER.replace("1 2 3 4.", " ".join(["1"] * 199) + " 4.")
                 .replace("5 6 7 8.", " ".join(["2"] * 199) + " 8."))
    assert detect_format(p) == "paper"
    assert load_dataset(p).feature_names == names


def test_a_file_saved_with_a_bom_or_crlf_reads_like_the_plain_one(tmp_path):
    """Windows editors write a UTF-8 BOM and CRLF; the examples are the same."""
    plain = tmp_path / "plain.data"
    plain.write_text(_uci_text(3))
    want = read_uci(plain)
    for name, data in [("bom.data", b"\xef\xbb\xbf" + plain.read_bytes()),
                       ("crlf.data", plain.read_bytes().replace(b"\n", b"\r\n")),
                       ("both.data", b"\xef\xbb\xbf" + plain.read_bytes().replace(b"\n", b"\r\n"))]:
        p = tmp_path / name
        p.write_bytes(data)
        got = load_dataset(p)
        assert got.labels == want.labels, name
        np.testing.assert_array_equal(got.traces, want.traces)
    p = tmp_path / "bom.txt"
    p.write_bytes(b"\xef\xbb\xbf" + PAPER.encode())
    assert read_paper(p).attributes[0] == {"behavior": "failure", "failure_type": "collision"}


def test_line_numbers_count_newlines_only(tmp_path):
    """A form feed or other Unicode line separator inside a line does not shift the
    line numbers an editor shows (nor split a sample line in two)."""
    lines = _uci_text(1).split("\n")
    lines[3] = "\x0c" + lines[3]  # a form feed before a sample: still that sample's line
    lines[5] = lines[5] + "\u2028"
    lines[8] = "\t1\t2\tx\t4\t5\t6"
    p = tmp_path / "ff.data"
    p.write_text("\n".join(lines))
    with pytest.raises(DataError) as e:
        read_uci(p)
    assert (e.value.code, e.value.line) == ("LD103", 9)


@pytest.mark.parametrize("token", ["1_000", "\u0661\u0662", "0x10", "1e", "--1", "+-1", "1,5", "٣"])
def test_only_plain_decimal_numbers_are_numbers(tmp_path, token):
    """Python's float() also takes '1_000' and Arabic-Indic digits; a data file
    holding them is damaged, not a sample of 1000 or 12."""
    lines = _uci_text(1).split("\n")
    lines[4] = f"\t1\t2\t{token}\t4\t5\t6"
    p = tmp_path / "x.data"
    p.write_text("\n".join(lines))
    with pytest.raises(DataError) as e:
        read_uci(p)
    assert (e.value.code, e.value.line) == ("LD103", 5)
    q = tmp_path / "x.txt"
    q.write_text(f"behavior = normal\n1 2 {token} 4.\n")
    with pytest.raises(DataError) as e:
        read_paper(q)
    assert (e.value.code, e.value.line) == ("LD107", 2)


@pytest.mark.parametrize("token, value", [("-12", -12.0), ("+3", 3.0), ("1.5", 1.5), (".5", 0.5), ("5.", None),
                                          ("-1e3", -1000.0), ("2E-2", 0.02)])
def test_plain_decimal_numbers_are_read(tmp_path, token, value):
    lines = _uci_text(1).split("\n")
    lines[4] = f"\t1\t2\t{token}\t4\t5\t6"
    p = tmp_path / "x.data"
    p.write_text("\n".join(lines))
    assert read_uci(p).traces[0, 3, 2] == (value if value is not None else 5.0)


# ---- writers write only what their reader reads back

def _paper_ds(attrs, names=("a", "b", "c"), feats=None):
    n = len(attrs)
    return Dataset(np.zeros((n, 0, 6)), ["x"] * n, attrs,
                   features=np.ones((n, len(names))) if feats is None else feats, feature_names=list(names))


@pytest.mark.parametrize("ds", [
    _paper_ds([{"behavior": "fr collision"}]),            # a value with a space
    _paper_ds([{"failure type": "collision"}]),           # a key with a space
    _paper_ds([{"behavior": "failure/collision"}]),       # '/' (the flat-label joiner)
    _paper_ds([{"behavior": ""}]),
    _paper_ds([{"behavior": "normal"}], names=("mean Fz", "b", "c")),
    _paper_ds([{"behavior": "normal"}], feats=np.array([[1.0, np.nan, 2.0]])),
    _paper_ds([{"behavior": "normal"}], feats=np.array([[1.0, np.inf, 2.0]])),
], ids=["value-space", "key-space", "slash", "empty-value", "name-space", "nan", "inf"])
def test_write_paper_refuses_what_read_paper_cannot_read(tmp_path, ds):
    p = tmp_path / "out.txt"
    with pytest.raises(DataError) as e:
        write_paper(ds, p)
    assert e.value.code == "LD110" and e.value.path == str(p)
    assert not p.exists() and list(tmp_path.iterdir()) == []


def test_write_paper_refuses_a_flat_label_it_cannot_write_as_a_value(tmp_path):
    ds = Dataset(np.zeros((2, 0, 6)), ["failure/collision", "normal"], [{}, {}],
                 features=np.eye(2), feature_names=["f1", "f2"])
    p = tmp_path / "out.txt"
    with pytest.raises(DataError) as e:  # 'class = failure/collision' cannot be read back
        write_paper(ds, p)
    assert e.value.code == "LD110"


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_write_uci_refuses_non_finite_values(tmp_path, bad):
    tr = np.zeros((1, 15, 6))
    tr[0, 4, 2] = bad
    p = tmp_path / "out.data"
    with pytest.raises(DataError) as e:
        write_uci(Dataset(tr, ["normal"]), p)
    assert e.value.code == "LD110" and not p.exists()


def test_a_failed_write_keeps_the_old_file(tmp_path):
    p = tmp_path / "out.data"
    write_uci(Dataset(np.ones((1, 15, 6)), ["normal"]), p)
    before = p.read_text()
    with pytest.raises(DataError):
        write_uci(Dataset(np.ones((1, 15, 6)), ["not a label"]), p)
    assert p.read_text() == before and sorted(x.name for x in tmp_path.iterdir()) == ["out.data"]


# ---- round trips over every label and value the formats allow
from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

from learning.formats.text import LABEL_RE, VALUE_RE  # noqa: E402

name_st = st.from_regex(LABEL_RE, fullmatch=True).filter(lambda s: len(s) <= 20)
value_st = st.from_regex(VALUE_RE, fullmatch=True).filter(lambda s: len(s) <= 20)
num_st = st.floats(allow_nan=False, allow_infinity=False) | st.integers(-2**53, 2**53).map(float)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(labels=st.lists(name_st, min_size=1, max_size=4), data=st.data())
def test_uci_round_trip_any_label_any_finite_value(tmp_path, labels, data):
    tr = np.array(data.draw(st.lists(num_st, min_size=90 * len(labels), max_size=90 * len(labels)))).reshape(-1, 15, 6)
    p = tmp_path / "rt.data"
    write_uci(Dataset(tr, labels), p)
    back = load_dataset(p)
    assert back.labels == labels
    np.testing.assert_array_equal(back.traces, tr)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(attrs=st.lists(st.dictionaries(name_st, value_st, min_size=1, max_size=3), min_size=1, max_size=4),
       width=st.integers(0, 9), per_line=st.integers(1, 5), data=st.data())
def test_paper_round_trip_any_attribute_any_finite_value(tmp_path, attrs, width, per_line, data):
    feats = np.array(data.draw(st.lists(num_st, min_size=width * len(attrs), max_size=width * len(attrs))),
                     dtype=float).reshape(len(attrs), width)
    names = [f"f{i}" for i in range(width)]
    ds = Dataset(np.zeros((len(attrs), 0, 6)), ["x"] * len(attrs), attrs, features=feats, feature_names=names)
    p = tmp_path / "rt.txt"
    write_paper(ds, p, per_line=per_line)
    back = load_dataset(p)
    assert back.attributes == attrs and back.feature_names == names
    np.testing.assert_array_equal(back.features, feats)


def test_a_non_utf8_file_names_the_line_of_its_first_bad_byte(tmp_path):
    lines = _uci_text(1).split("\n")
    p = tmp_path / "latin1.data"
    p.write_bytes(("\n".join(lines[:6]) + "\n").encode() + "\t1\t2\t3\t4\t5\t6 \u00b5N\n".encode("latin-1"))
    with pytest.raises(DataError) as e:
        read_uci(p)
    assert e.value.code == "LD101" and e.value.line == 7 and str(e.value).startswith(f"{p}:7: [LD101]")


def test_feature_names_that_do_not_fit_name_their_line(tmp_path):
    p = tmp_path / "ex.txt"
    p.write_text("behavior = normal\n1 2 3.\n\n# features: a b\n")
    with pytest.raises(DataError) as e:
        read_paper(p)
    assert e.value.code == "LD108" and e.value.line == 4


def test_an_example_without_samples_is_refused_whatever_the_length(tmp_path):
    p = tmp_path / "x.data"
    p.write_text("normal\n\ncollision\n\n")
    with pytest.raises(DataError) as e:
        read_uci(p, n_samples=None)
    assert (e.value.code, e.value.line) == ("LD104", 2)


def test_a_forgotten_terminator_is_named_as_such(tmp_path):
    """The next example's first line after a vector without '.' used to be
    'not a finite number: behavior'."""
    p = tmp_path / "ex.txt"
    p.write_text("behavior = failure\n1 2 3\n\nbehavior = normal\n4 5 6.\n")
    with pytest.raises(DataError) as e:
        read_paper(p)
    assert (e.value.code, e.value.line) == ("LD108", 4)
    assert "'.'" in str(e.value) and "line 1" in str(e.value)


def test_writing_into_a_folder_or_a_missing_one_is_a_data_error(tmp_path):
    ds = Dataset(np.ones((1, 15, 6)), ["normal"])
    for target in (tmp_path, tmp_path / "missing" / "x.data"):
        with pytest.raises(DataError) as e:
            write_uci(ds, target)
        assert e.value.code == "LD101" and e.value.path == str(target)
    assert list(tmp_path.iterdir()) == []


def test_a_symbolic_link_is_written_through_not_replaced(tmp_path):
    """``--out /dev/stdout`` with stdout redirected to a file: /dev/stdout is a link
    to that file; renaming a temporary file over it replaced the link itself
    (as root, /dev/stdout became a plain file)."""
    target = tmp_path / "real.data"
    target.write_text("old\n")
    link = tmp_path / "link.data"
    link.symlink_to(target)
    write_uci(Dataset(np.ones((1, 15, 6)), ["normal"]), link)
    assert link.is_symlink() and read_uci(target).labels == ["normal"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.data", "real.data"]
