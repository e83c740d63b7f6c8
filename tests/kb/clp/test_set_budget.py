"""Red team P12: the files loaded together are checked with one budget of
tokens (their trees are all held at once) and one time budget, not one of
each a file. Every file of a set may stay under the per-file bounds (2,000,000
tokens, 300 s) while the set takes gigabytes and many minutes: two files of
2,000,000 tokens took 75 s and 332 MB in the caller's process, and 16 of them
fit the load's bounds on files. The budget is made small here to keep the
test quick; what is checked is where it applies."""
from __future__ import annotations

import pytest

import kb.clp.sets as sets
from kb.clp import MAX_SET_TOKENS, ReadText, check_set
from kb.clp.reader import MAX_TOKENS, tokenize


def _facts(name: str, n: int) -> str:
    return f"(deffacts {name} (zz-a " + "a " * n + "))\n"


def test_the_budget_is_more_than_one_file_and_less_than_a_few():
    assert 2 * MAX_TOKENS <= MAX_SET_TOKENS < 4 * MAX_TOKENS


def test_the_tokens_counted_are_those_the_reader_read():
    text = _facts("zz-d", 10)
    assert ReadText(text).tokens == sum(1 for _ in tokenize(text)) == 17   # ( deffacts zz-d ( zz-a a*10 ) )


@pytest.mark.parametrize("n_files", [2, 3])
def test_the_file_that_goes_past_the_sets_tokens_is_refused(monkeypatch, n_files):
    per_file = ReadText(_facts("zz-d0", 100)).tokens
    monkeypatch.setattr(sets, "MAX_SET_TOKENS", per_file * (n_files - 1) + per_file // 2)
    texts = [(f"f{i}.clp", _facts(f"zz-d{i}", 100)) for i in range(n_files)]
    diags = check_set(texts)
    assert [(d.path, d.code) for d in diags] == [(f"f{n_files - 1}.clp", "KB301")]
    assert "the files loaded together hold more than" in diags[0].message
    # each file alone is fine
    assert all(check_set([t]) == [] for t in texts)


def test_the_sets_time_budget_refuses_the_set(monkeypatch):
    import kb.clp.safety as safety

    monkeypatch.setattr(safety, "CHECK_SECONDS", 0.0)   # the one budget every check reads
    diags = check_set([("f0.clp", _facts("zz-d0", 10)), ("f1.clp", _facts("zz-d1", 10))])
    assert {d.code for d in diags} == {"KB311"} and {d.path for d in diags} == {"f0.clp", "f1.clp"}


def test_kb_check_gives_all_its_files_one_time_budget(monkeypatch, tmp_path):
    """Red team P12 addendum: the files one ``kb check`` is given share one
    budget, so many files each under 300 s cannot add up to hours. A clock
    that runs out after a number of looks stands in for the time: shared, it
    runs out in the later files; one a file would never run out."""
    import kb.check as check
    from kb.clp.safety import Clock, OutOfTime

    class Looks(Clock):
        def __init__(self, seconds):
            super().__init__(seconds)
            self.looks = 0

        def check(self):
            self.looks += 1
            if self.looks > 40:
                raise OutOfTime

    monkeypatch.setattr(check, "Clock", Looks)
    files = []
    for i in range(4):
        f = tmp_path / f"f{i}.clp"
        f.write_text("".join(f"(deffacts zz-d{i}-{k} (zz-a {k}))\n" for k in range(15)))
        files.append(f)
    diags = check.check_paths(files)
    refused = [d.path for d in diags if d.code == "KB311"]
    assert refused and str(files[0]) not in refused and str(files[-1]) in refused, diags
    assert {d.code for d in diags} == {"KB311"}
