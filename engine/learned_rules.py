"""Learned rule files run in the real CLIPS engine: classify examples with them, score them on new data.

:func:`classify` loads the built-in templates and the rule files (through
``kb.clp``, as the supervisor does), asserts one ``feature`` fact per
feature of each example (and a ``deviation`` fact of the operation when the
rules are scoped to one), runs the engine and reads back, per example, the
``classification`` facts and the ``vote`` facts of a rule ensemble.

:func:`score` compares what the rules conclude with what is known of each
example: an example is an error when an attribute the rules can conclude and
the example is known to have is missing or different (Table III's reading);
a flat rule file (attribute ``class``) is compared with the label.

>>> import numpy as np
>>> from learning.condis import Condis
>>> from learning.export import export_rules
>>> import tempfile, pathlib
>>> X = np.r_[np.zeros((5, 1)), np.ones((5, 1))]; y = ["normal"] * 5 + ["collision"] * 5
>>> clp = pathlib.Path(tempfile.mkdtemp()) / "toy.clp"
>>> _ = clp.write_text(export_rules(Condis(stop="R1.1").fit(X, y), "toy", ["mean_Fz_2of3"]))
>>> r = score([clp], X, ["mean_Fz_2of3"], labels=y)
>>> r.n_errors, r.n_examples, r.attributes
(0, 10, ['class'])
"""
from __future__ import annotations

import contextlib
import os
import io
import pickle
import re
import sys
import tempfile
from dataclasses import dataclass, field
from importlib.resources import files
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from kb.errors import InputError
from kb.loader import kb_folder_of, read_clp_text
from learning.evaluate import value_counts

from engine import guardian
from engine.clips import BudgetError, ClipsError, Engine, EngineError, sandbox
from engine.clips.budget import RUN_SECONDS

__all__ = ["RuleScore", "classify", "rule_features", "rule_operations", "score"]

_FEATURE = re.compile(r"\(feature \(episode \?e\) \(name ([A-Za-z][A-Za-z0-9_\-]*)\)")
_ATTRIBUTE = re.compile(r"\(classification \(episode \?e\) \(attribute ([A-Za-z][A-Za-z0-9_\-]*)\)")
_OPERATION = re.compile(r"\(deviation \(episode \?e\) \(operation ([A-Za-z][A-Za-z0-9_\-]*)\)\)")


def _templates() -> Path:
    return Path(str(files("kb") / "rules" / "00-templates.clp"))


def _texts(rule_files: Sequence[str | Path]) -> list[tuple[Path, str]]:
    """Each rule file's text, read as the engine reads it: a regular file inside
    its folder, of at most the engine's size, else refused unread (``KB307``: a
    link to ``/dev/zero`` or a FIFO would read or block for ever)."""
    out = []
    for f in rule_files:
        p = Path(f)
        if not os.path.lexists(p):
            raise InputError("no such rule file", path=str(p), code="LD101")
        out.append((p, read_clp_text(p, kb_folder_of(p))))
    return out


def rule_features(rule_files: Sequence[str | Path]) -> dict[str, tuple[str, int]]:
    """The feature names the rules test: name -> (file, line of the first test)."""
    out: dict[str, tuple[str, int]] = {}
    for p, text in _texts(rule_files):
        for lineno, line in enumerate(text.splitlines(), 1):
            if line.lstrip().startswith(";"):
                continue
            for m in _FEATURE.finditer(line):
                out.setdefault(m.group(1), (str(p), lineno))
    return out


def _attributes(texts) -> list[str]:
    seen: list[str] = []
    for _, text in texts:
        for m in _ATTRIBUTE.finditer(text):
            if m.group(1) not in seen:
                seen.append(m.group(1))
    return seen


def rule_operations(rule_files: Sequence[str | Path]) -> list[str]:
    """The operations the rules are scoped to (their ``(deviation ... (operation OP))`` pattern)."""
    return sorted({m.group(1) for _, t in _texts(rule_files) for m in _OPERATION.finditer(t)})


def classify(rule_files: Sequence[str | Path], X, feature_names: Sequence[str],
             operation: str | None = None, *, trust: bool = False,
             seconds: float = RUN_SECONDS + 5) -> list[dict]:
    """Run the rules on each row of ``X``: per example ``{"attributes": {a: v}, "rules": [...], "votes": [...]}``.

    Rules are checked by ``kb.clp`` and loaded as the supervisor loads them;
    a rule file that tests a feature ``feature_names`` lacks is refused (LD121,
    at the line of the test). Rules scoped to an operation see each example as
    a deviation of ``operation`` (default: of each operation they are scoped to).

    Unless ``trust`` is given (no safety check, CLIPS in this process), CLIPS
    runs in a child process watched by this one (:func:`engine.clips.sandbox.guarded`):
    rules that crash CLIPS, go past the run's firing budget, or spend more than
    ``seconds`` in asserting the examples' facts or in one run are a ``KB310``
    :class:`~engine.errors.ClipsError` naming the rule file, and this process
    goes on.
    """
    X = np.asarray(X, dtype=np.float64)
    texts = _texts(rule_files)
    names = [str(n) for n in feature_names]
    for name, (path, line) in rule_features(rule_files).items():
        if name not in names:
            raise InputError(f"the rules test feature {name}, which the data does not have "
                             f"(its features: {', '.join(names[:6])}{', ...' if len(names) > 6 else ''})",
                             path=path, line=line, code="LD121")
    ops = [operation] if operation is not None else rule_operations(rule_files)
    paths = [p for p, _ in texts]
    try:
        if trust or not sandbox.AVAILABLE:
            return _classify_here(paths, X, names, ops, trust)
        return _classify_guarded(paths, X, names, ops, seconds)
    except BudgetError as exc:
        raise ClipsError(f"{exc} while classifying the examples: nothing was scored",
                         path=exc.file or str(paths[-1]), code="KB310") from None


def _classify_here(paths: list[Path], X: np.ndarray, names: list[str], ops: list[str], trust: bool) -> list[dict]:
    """:func:`classify`'s CLIPS part, in this process."""
    eng = Engine(record=False, trust=trust)
    eng.load_rules([_templates(), *paths])
    facts = [("feature", {"episode": i, "name": n, "value": float(v)})
             for i, row in enumerate(X) for n, v in zip(names, row)]
    facts += [("deviation", {"episode": i, "operation": op}) for i in range(len(X)) for op in ops]
    # Asserting runs the rules' pattern tests (a test CE is arbitrary code): timed
    # by the guardian like a run; the run that follows restarts the clock.
    guardian.run_started()
    eng.assert_facts(facts)
    eng.run()
    out = [{"attributes": {}, "rules": [], "votes": []} for _ in range(len(X))]
    for f in eng.facts("classification"):
        e = out[int(f["episode"])]
        e["attributes"][str(f["attribute"])] = str(f["value"])
        if str(f["rule"]) not in e["rules"]:
            e["rules"].append(str(f["rule"]))
    if "vote" in _template_names(eng):
        for f in eng.facts("vote"):
            out[int(f["episode"])]["votes"].append({k: (str(v) if isinstance(v, str) else v)
                                                    for k, v in f.items() if not k.startswith("__")})
    return out


def _classify_guarded(paths: list[Path], X: np.ndarray, names: list[str], ops: list[str],
                      seconds: float) -> list[dict]:
    """:func:`classify`'s CLIPS part in a child watched by this process; the child
    hands back its result (or its error) through an unnamed temporary file."""
    real_stderr = sys.stderr
    with tempfile.TemporaryFile() as handed:
        def body() -> int:
            sys.stderr = real_stderr  # the guardian's own fault message is replaced below
            try:
                got: tuple = ("result", _classify_here(paths, X, names, ops, False))
            except BudgetError:
                raise  # the guardian reports it as a fault of the rules
            except Exception as exc:  # noqa: BLE001 - handed to the caller as it was raised
                got = ("error", _picklable(exc))
            handed.write(pickle.dumps(got))
            handed.flush()
            return 0

        caught = io.StringIO()
        with contextlib.redirect_stderr(caught):
            code = sandbox.guarded(body, run_seconds=seconds, load_seconds=max(seconds, 60.0),
                                   then="nothing was scored")
        fault = sandbox.LAST_FAULT
        if fault is not None:
            raise ClipsError(f"{fault['why']} while classifying the examples (in a separate process): "
                             f"nothing was scored", path=fault["file"], code="KB310")
        handed.seek(0)
        data = handed.read()
    if code != 0 or not data:
        raise EngineError(f"classifying the examples stopped without a result (exit status {code}): "
                          f"{caught.getvalue().strip()}")
    kind, value = pickle.loads(data)
    if kind == "error":
        raise value
    return value


def _picklable(exc: Exception) -> Exception:
    """``exc``, or an error with its text where it cannot be handed over as it is."""
    try:
        pickle.loads(pickle.dumps(exc))
        return exc
    except Exception:  # noqa: BLE001 - an exception class with its own constructor arguments
        if isinstance(exc, InputError):
            return InputError(diagnostics=exc.diagnostics)
        return EngineError(f"{type(exc).__name__}: {exc}")


def _template_names(eng) -> set[str]:
    return {t.name for t in eng.env.templates()}


@dataclass
class RuleScore:
    """What :func:`score` found."""

    n_examples: int
    n_errors: int
    n_unclassified: int
    attributes: list[str]
    truth: list[dict[str, str]]
    predicted: list[dict[str, str]]
    rules_fired: dict[str, int] = field(default_factory=dict)

    @property
    def error_rate(self) -> float:
        return self.n_errors / self.n_examples if self.n_examples else 0.0

    def per_value(self) -> list[dict]:
        """Per attribute value of the examples: how many have it and how many the rules got wrong."""
        return [{"attribute": a, "value": v, "n_examples": c, "errors": w, "error_rate": w / c}
                for (a, v), (c, w) in value_counts(self.truth, self.predicted).items()]

    def as_dict(self) -> dict:
        return {"n_examples": self.n_examples, "n_errors": self.n_errors, "error_rate": self.error_rate,
                "n_unclassified": self.n_unclassified, "attributes": self.attributes,
                "rules_fired": self.rules_fired, "per_value": self.per_value()}


def score(rule_files: Sequence[str | Path], X, feature_names: Sequence[str], labels: Sequence[str] | None = None,
          attributes: Sequence[Mapping[str, str]] | None = None, operation: str | None = None, *,
          trust: bool = False, seconds: float = RUN_SECONDS + 5) -> RuleScore:
    """Score rule files on examples they were (presumably) not learned from.

    A flat rule file (it concludes ``class``) is compared with ``labels``; one
    that concludes attribute values with ``attributes`` (what is known of each
    example), on the attributes the rules can conclude. ``trust`` and ``seconds``: as for
    :func:`classify`.
    """
    texts = _texts(rule_files)
    concl = _attributes(texts)
    if not concl:
        raise InputError("the file holds no rule that asserts a classification", path=str(texts[0][0]),
                         code="LD121")
    flat = concl == ["class"]
    if flat:
        if labels is None:
            raise ValueError("flat rules (attribute class) are scored against labels")
        truth = [{"class": str(v)} for v in labels]
    else:
        if attributes is None:
            raise ValueError("rules that assert attribute values are scored against attributes")
        truth = [{a: str(v) for a, v in t.items() if a in concl} for t in attributes]
    got = classify(rule_files, X, feature_names, operation, trust=trust, seconds=seconds)
    predicted = [g["attributes"] for g in got]
    wrong = sum(any(p.get(a) != v for a, v in t.items()) for t, p in zip(truth, predicted))
    fired: dict[str, int] = {}
    for g in got:
        for r in g["rules"]:
            fired[r] = fired.get(r, 0) + 1
    return RuleScore(len(truth), int(wrong), sum(not p for p in predicted), concl, truth, predicted,
                     dict(sorted(fired.items())))
