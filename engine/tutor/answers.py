"""The questions the supervisor puts to the human operator, the answers, and the answers-file format.

An answers file scripts the human operator (``--operator answers.yaml``)::

    answers:
      - when: {operation: approach-ungrasp}   # optional; node, operation, question (1-based)
        classification: [execution-failure, collision, front-collision]
        attributes: {behavior: collision, collision_type: front}   # optional
        explanation: unexpected-object        # optional: the root cause
        recovery: retract-wait-retry          # optional
      - when: {kind: clear}                   # "please clear the cell": done
        confirm: true
      - when: {node: transfer}
        decline: true                         # "I cannot tell": escalate

:func:`parse_answers` checks a file against a KB (the taxonomy, the recovery
strategies, the STRIPS operators, the classification domains); errors are
``path:line: [OP1xx] message``, every one of a file at once.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from kb.errors import InputError
from kb.yamlio import Checker, Node
from kb.yamlpairs import parse_yaml_pairs

__all__ = ["OperatorQuestion", "OperatorAnswer", "OperatorAnswersError", "QUESTION_KINDS", "AnswerEntry",
           "parse_answers", "read_answers"]


class OperatorAnswersError(InputError):
    """An operator answers file is malformed or names what the KB does not know (OP1xx).

    OP100 YAML syntax / unreadable; OP101 structure (an answer gives nothing, or
    declines and answers at once); OP102 unknown key; OP103 wrong type; OP104 a key
    given twice in one mapping; OP110 unknown taxonomy node; OP111 classification
    levels are not a path down the taxonomy; OP112 unknown recovery strategy; OP113
    unknown explanation node; OP114 ``when`` names an operation the KB does not have
    or a question kind that does not exist; OP115 ``attributes`` names a classification
    attribute or value the operation's domain does not have; OP116 ``attributes`` contradict
    the classification (a value other than the one a taxonomy node of it stands for).
    """


@dataclass
class OperatorQuestion:
    """What the supervisor asks about one failure."""

    episode: str
    node: str
    operation: str | None
    kind: str = "classify"            # classify | escalation (replan/reschedule request)
    number: int = 0                   # 1-based count of questions in this run
    detection: dict | None = None     # band breach, precondition or effect not met
    proposed: list[str] = field(default_factory=list)      # taxonomy path the rules reached
    support: float | None = None
    causes: list[list[str]] = field(default_factory=list)  # candidate causal chains
    strategies: list[str] = field(default_factory=list)    # recovery strategies available
    reason: str = ""
    causes_for: Any = None   # f(failure) -> candidate causal chains, for a failure the operator names


@dataclass
class OperatorAnswer:
    """The operator's answer; ``declined`` means "I cannot tell / do not continue"."""

    classification: list[str] = field(default_factory=list)   # family root ... deepest node
    attributes: dict[str, str] = field(default_factory=dict)
    explanation: str | None = None
    recovery: str | None = None
    declined: bool = False
    confirmed: bool = False           # "done" to a request (cell cleared, replan accepted)
    source: str = "operator"
    line: int | None = None

    @property
    def failure(self) -> str | None:
        return self.classification[-1] if self.classification else None

    def to_dict(self) -> dict:
        return {"classification": list(self.classification), "attributes": dict(self.attributes),
                "explanation": self.explanation, "recovery": self.recovery,
                "declined": self.declined, "confirmed": self.confirmed, "source": self.source}


_ENTRY_KEYS = {"when", "classification", "attributes", "explanation", "recovery", "decline", "confirm"}
_WHEN_KEYS = {"node", "operation", "question", "kind"}
#: The kinds of question the supervisor asks (``OperatorQuestion.kind``).
QUESTION_KINDS = ("classify", "clear", "escalation")

#: ``err(node, code, message)``: record a diagnostic at ``node``'s line.
_Err = Callable[[Node, str, str], None]


def _name(v: Node) -> str | None:
    """A scalar that can be a name (node, operation, strategy ...): text or a number, not a container."""
    x = v.scalar
    return None if x is None or isinstance(x, bool) else str(x)


def _duplicates(node: Node) -> list[Node]:
    """The key nodes of the mapping ``node`` whose key was already given (YAML would keep the last)."""
    seen: set = set()
    out = []
    for k, _ in node.pairs:
        key = k.scalar
        try:
            if key in seen:
                out.append(k)
            seen.add(key)
        except TypeError:  # an unhashable key: reported as an unknown key
            pass
    return out


def _domain_values(kb: Any, operation: str | None) -> dict[str, set[str]] | None:
    """Attribute → allowed values for answers about ``operation`` (every domain's when unknown)."""
    domains = getattr(kb, "domains", None)
    if not domains:
        return None
    spec = kb.domain_for(operation) if operation else None
    specs = [spec] if spec is not None else list(domains.values())
    out: dict[str, set[str]] = {}
    for d in specs:
        for a, vals in d.attributes.items():
            out.setdefault(a, set()).update(vals)
    return out



@dataclass
class AnswerEntry:
    """One answer of a file: the questions it matches (``when``), the answer, whether it was used."""

    when: dict[str, Any]
    answer: OperatorAnswer
    used: bool = False


def read_answers(path: str | Path, kb: Any = None) -> list[AnswerEntry]:
    """Read and check an answers file (:func:`parse_answers`); OP100 when it cannot be read."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise OperatorAnswersError(f"cannot read operator answers: {exc.strerror}",
                                   path=str(p), code="OP100") from None
    except UnicodeDecodeError as exc:
        raise OperatorAnswersError(f"not UTF-8 text: {exc.reason}", path=str(p), code="OP100") from None
    return parse_answers(text, path=str(p), kb=kb)


def parse_answers(text: str, *, path: str = "<answers>", kb: Any = None) -> list[AnswerEntry]:
    """The entries of an answers file, checked against ``kb`` when given; :class:`OperatorAnswersError`
    holding every problem found."""
    chk = Checker("OP1")
    seq = _answers_list(text, path)
    entries: list[AnswerEntry] = []
    for item in seq:
        if not item.is_mapping:
            chk.at(item, "OP101", "each answer is a mapping (classification, explanation, recovery ...)")
            continue
        entries.append(_parse_entry(item, chk.at, kb))
    if chk:  # in the order found (an answer's repeated keys first), not sorted
        raise OperatorAnswersError(diagnostics=chk.diagnostics)
    return entries


def _answers_list(text: str, path: str) -> Node:
    """The ``answers:`` list node of a file (OP100 syntax, OP101 shape: raised at once)."""
    doc = parse_yaml_pairs(text, path, code="OP100", error=OperatorAnswersError)
    if doc is None or not doc.is_mapping or [k.scalar for k, _ in doc.pairs] != ["answers"]:
        raise OperatorAnswersError("an answers file is a mapping with one key, 'answers:' (a list)",
                                   path=path, line=doc.line if doc is not None else 1, code="OP101")
    seq = doc.pairs[0][1]
    if not seq.is_sequence:
        raise OperatorAnswersError("'answers' must be a list of answers", path=path,
                                   line=seq.line, code="OP101")
    return seq


def _parse_entry(item: Node, err: _Err, kb: Any) -> AnswerEntry:
    """One answer: each key checked in file order, then the checks across keys."""
    taxonomy = getattr(kb, "taxonomy", None)
    strategies = getattr(kb, "strategies", None) or {}
    operators = getattr(kb, "operators", None) or {}
    ans = OperatorAnswer(line=item.line)
    when: dict[str, Any] = {}
    attributes: list[tuple[Node, str, str]] = []   # checked once 'when' is known
    for k in _duplicates(item):
        err(k, "OP104", f"key {k.scalar!r} given twice in one answer")
    for k, v in item.pairs:
        key = k.scalar
        if key not in _ENTRY_KEYS:
            err(k, "OP102", f"unknown key {key!r} (allowed: {', '.join(sorted(_ENTRY_KEYS))})")
        elif key == "when":
            _parse_when(v, err, operators, when)
        elif key == "classification":
            vals = _parse_classification(v, err, taxonomy)
            if vals is not None:
                ans.classification = vals
        elif key == "attributes":
            _parse_attributes(v, err, ans, attributes)
        elif key == "explanation":
            name = _name(v)
            if name is None:
                err(v, "OP103", "'explanation' is the taxonomy node of the root cause")
            elif taxonomy is not None and name not in taxonomy:
                err(v, "OP113", f"explanation {name!r} is not a taxonomy node")
            ans.explanation = name
        elif key == "recovery":
            name = _name(v)
            if name is None:
                err(v, "OP103", "'recovery' is the name of a recovery strategy")
            elif strategies and name not in strategies:
                err(v, "OP112", f"unknown recovery strategy {name!r} "
                                f"(the KB has: {', '.join(sorted(strategies))})")
            ans.recovery = name
        elif key in ("decline", "confirm"):
            if not isinstance(v.scalar, bool):
                err(v, "OP103", f"'{key}' is true or false")
            elif key == "decline":
                ans.declined = bool(v.scalar)
            else:
                ans.confirmed = bool(v.scalar)
    _check_domain_values(kb, when, attributes, err)
    _check_attributes_agree(item, kb, ans, when, err)
    if ans.declined and (ans.classification or ans.recovery or ans.confirmed or ans.explanation):
        # Which one did the operator mean? The supervisor would silently drop the answer.
        err(item, "OP101", "an answer that declines gives no classification, explanation, "
                           "recovery or confirm")
    elif not ans.declined and not ans.classification and not ans.recovery and not ans.confirmed:
        err(item, "OP101", "an answer gives a classification, a recovery, confirm: true or decline: true")
    return AnswerEntry(when, ans)


def _parse_when(v: Node, err: _Err, operators: Any, when: dict[str, Any]) -> None:
    """The ``when`` mapping into ``when`` (node, operation, question number, question kind)."""
    if not v.is_mapping:
        err(v, "OP103", "'when' is a mapping (node, operation, question, kind)")
        return
    for wk in _duplicates(v):
        err(wk, "OP104", f"'when': key {wk.scalar!r} given twice")
    for wk, wv in v.pairs:
        wkey = wk.scalar
        if wkey not in _WHEN_KEYS:
            err(wk, "OP102", f"'when': unknown key {wkey!r} (allowed: {', '.join(sorted(_WHEN_KEYS))})")
        elif wkey == "question":
            # A question number that is not a positive integer would never match
            # (or stop the run with a ValueError at the first question).
            n = wv.scalar
            if not wv.is_scalar or isinstance(n, bool) or not isinstance(n, int) or n < 1:
                err(wv, "OP103", f"'when: question' is the question's number, 1 or more "
                                 f"(got {wv.text if wv.is_scalar else 'a list'!r})")
            else:
                when["question"] = n
        else:
            name = _name(wv)
            if name is None:
                err(wv, "OP103", f"'when: {wkey}' is a name")
            elif wkey == "kind" and name not in QUESTION_KINDS:
                err(wv, "OP114", f"'when: kind' {name!r} is no question kind "
                                 f"(kinds: {', '.join(QUESTION_KINDS)})")
            elif wkey == "operation" and operators and name not in operators:
                err(wv, "OP114", f"'when: operation' {name!r} is not an operator of the KB")
            else:
                when[wkey] = name


def _parse_classification(v: Node, err: _Err, taxonomy: Any) -> list[str] | None:
    """The taxonomy path of a ``classification`` (its deepest node alone stands for the path)."""
    vals = [_name(x) for x in v] if v.is_sequence else \
        ([_name(v)] if _name(v) is not None else None)
    if not vals or not all(isinstance(x, str) for x in vals):
        err(v, "OP103", "'classification' is a list of taxonomy nodes, family first")
        return None
    if taxonomy is not None:
        unknown = [x for x in vals if x not in taxonomy]
        if unknown:
            err(v, "OP110", f"unknown taxonomy node {unknown[0]!r}")
            return None
        if len(vals) == 1:
            vals = taxonomy.path(vals[0])  # the deepest node alone stands for its path
        elif vals != taxonomy.path(vals[-1]):
            err(v, "OP111", f"classification {vals} is not a path down the taxonomy "
                            f"(the path to {vals[-1]!r} is {taxonomy.path(vals[-1])})")
            return None
    return vals


def _parse_attributes(v: Node, err: _Err, ans: OperatorAnswer,
                      attributes: list[tuple[Node, str, str]]) -> None:
    """The ``attributes`` mapping into ``ans.attributes`` (and ``attributes``, to check once ``when`` is known)."""
    if not v.is_mapping:
        err(v, "OP103", "'attributes' maps classification attributes to values")
        return
    for ak in _duplicates(v):
        err(ak, "OP104", f"attribute {ak.scalar!r} given twice")
    for ak, av in v.pairs:
        an, vn = _name(ak), _name(av)
        if an is None or vn is None:
            err(av if an is not None else ak, "OP103",
                "'attributes' maps an attribute name to one value (behavior: failure)")
            continue
        attributes.append((av, an, vn))
        ans.attributes[an] = vn


def _check_domain_values(kb: Any, when: dict[str, Any], attributes: list[tuple[Node, str, str]],
                         err: _Err) -> None:
    """OP115: the attributes become the example's labels, so a name or value the domain does not
    know would be dropped from the example without a word (or label it wrongly)."""
    allowed = _domain_values(kb, when.get("operation"))
    if allowed is None:
        return
    where = f"operation {when['operation']!r}" if kb.domain_for(when.get("operation") or "") \
        else "any classification domain"
    for node_, an, vn in attributes:
        if an not in allowed:
            err(node_, "OP115", f"attribute {an!r} is not a classification attribute of {where} "
                                f"(attributes: {', '.join(sorted(allowed))})")
        elif vn not in allowed[an]:
            err(node_, "OP115", f"{an}: {vn!r} is not a value of {an} for {where} "
                                f"(values: {', '.join(sorted(allowed[an]))})")


def _check_attributes_agree(item: Node, kb: Any, ans: OperatorAnswer, when: dict[str, Any],
                            err: _Err) -> None:
    """OP116: the attributes label the training example, the classification the diagnosis: when
    they disagree (obstruction, failure_type: collision) the learner is taught the opposite of
    what the operator said."""
    taxonomy = getattr(kb, "taxonomy", None)
    if taxonomy is None or not ans.classification or not ans.attributes:
        return
    spec = kb.domain_for(when["operation"]) if when.get("operation") and \
        getattr(kb, "domains", None) else None
    for name in ans.classification:
        # a node's attribute sets are alternatives, one per domain vocabulary: those of
        # the question's domain (when known) that share an attribute with the answer
        sets = [dict(x) for x in (taxonomy[name].attribute_sets or ())
                if spec is None or all(a in spec.attributes for a in x)]
        sets = [st for st in sets if set(st) & set(ans.attributes)]
        if sets and not any(all(ans.attributes.get(a, v) == v for a, v in st.items()) for st in sets):
            want = " or ".join(", ".join(f"{a}: {v}" for a, v in st.items()) for st in sets)
            err(item, "OP116", f"attributes {ans.attributes} contradict the classification "
                               f"{name!r} ({want})")
            break
