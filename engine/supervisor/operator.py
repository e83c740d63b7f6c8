"""The human operator in the loop (paper §IV-D): questions about failures, and the answers.

When the rules cannot classify a failure with enough support, or no recovery
applies at the top of the plan, the supervisor asks the operator: the
classification at each level of the taxonomy, the explanation (root cause)
and the recovery to apply. The answer is journalled and becomes a new
training example.

Three operators:

- :class:`InteractiveOperator` prompts in a terminal (``--operator interactive``);
- :class:`ScriptedOperator` reads an answers file (``--operator answers.yaml``),
  for scripts and tests;
- :class:`AbsentOperator` answers nothing (the failure is escalated).

The answers file::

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

Questions have a ``kind``: ``classify`` (a failure the rules could not
classify), ``clear`` (a strategy such as retract-ask-operator asks for the
cell to be cleared) and ``escalation`` (the top of the plan asks for a replan
or reschedule).

Entries are used once each, in file order: a question takes the first unused
entry whose ``when`` matches it (an entry without ``when`` matches any
question). Errors are ``path:line: [OP1xx] message``.

>>> op = ScriptedOperator.parse('''
... answers:
...   - classification: [execution-failure, collision]
...     recovery: retract-wait-retry
... ''', path="a.yaml")
>>> op.ask(OperatorQuestion(episode="e1", node="n", operation="transfer")).classification
['execution-failure', 'collision']
"""
from __future__ import annotations

import logging
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol, TextIO

import yaml

from kb.errors import Diagnostic, InputError
from kb.yamlio import scalar_value as _s

__all__ = ["OperatorQuestion", "OperatorAnswer", "Operator", "ScriptedOperator", "InteractiveOperator",
           "AbsentOperator", "OperatorAnswersError", "operator_from_arg", "QUESTION_KINDS"]

log = logging.getLogger(__name__)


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


class Operator(Protocol):
    def ask(self, question: OperatorQuestion) -> OperatorAnswer: ...


class AbsentOperator:
    """No operator at hand: every question is declined, so the failure is escalated."""

    def ask(self, question: OperatorQuestion) -> OperatorAnswer:
        return OperatorAnswer(declined=True, source="no-operator")


# ---------------------------------------------------------------- answers file

_ENTRY_KEYS = {"when", "classification", "attributes", "explanation", "recovery", "decline", "confirm"}
_WHEN_KEYS = {"node", "operation", "question", "kind"}
#: The kinds of question the supervisor asks (``OperatorQuestion.kind``).
QUESTION_KINDS = ("classify", "clear", "escalation")


def _name(v: yaml.Node) -> str | None:
    """A scalar that can be a name (node, operation, strategy ...): text or a number, not a container."""
    x = _s(v)
    return None if x is None or isinstance(x, bool) or not isinstance(v, yaml.ScalarNode) else str(x)


def _duplicates(node: yaml.MappingNode) -> list[yaml.Node]:
    """The key nodes of ``node`` whose key was already given (PyYAML keeps the last silently)."""
    seen: set = set()
    out = []
    for k, _ in node.value:
        key = _s(k)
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
class _Entry:
    when: dict[str, Any]
    answer: OperatorAnswer
    used: bool = False


class ScriptedOperator:
    """Answers from a file; :meth:`load` validates it against a KB when given one."""

    def __init__(self, entries: list[_Entry], path: str = "<answers>") -> None:
        self._entries = entries
        self.path = path
        self.asked: list[OperatorQuestion] = []

    @classmethod
    def load(cls, path: str | Path, kb: Any = None) -> "ScriptedOperator":
        p = Path(path)
        try:
            text = p.read_text(encoding="utf-8")
        except OSError as exc:
            raise OperatorAnswersError(f"cannot read operator answers: {exc.strerror}",
                                       path=str(p), code="OP100") from None
        except UnicodeDecodeError as exc:
            raise OperatorAnswersError(f"not UTF-8 text: {exc.reason}", path=str(p), code="OP100") from None
        return cls.parse(text, path=str(p), kb=kb)

    @classmethod
    def parse(cls, text: str, *, path: str = "<answers>", kb: Any = None) -> "ScriptedOperator":
        diags: list[Diagnostic] = []

        def err(node: yaml.Node | None, code: str, msg: str) -> None:
            diags.append(Diagnostic(path, node.start_mark.line + 1 if node is not None else None, code, msg))

        try:
            doc = yaml.compose(text, Loader=yaml.SafeLoader)
        except yaml.YAMLError as exc:
            mark = getattr(exc, "problem_mark", None)
            raise OperatorAnswersError(f"YAML syntax error: {getattr(exc, 'problem', exc)}", path=path,
                                       line=mark.line + 1 if mark else None, code="OP100") from None
        except RecursionError:  # PyYAML's composer recurses once per nesting level
            raise OperatorAnswersError("YAML nested too deeply", path=path, line=None, code="OP100") from None
        entries: list[_Entry] = []
        if not isinstance(doc, yaml.MappingNode) or [_s(k) for k, _ in doc.value] != ["answers"]:
            raise OperatorAnswersError("an answers file is a mapping with one key, 'answers:' (a list)",
                                       path=path, line=doc.start_mark.line + 1 if doc else 1, code="OP101")
        seq = doc.value[0][1]
        if not isinstance(seq, yaml.SequenceNode):
            raise OperatorAnswersError("'answers' must be a list of answers", path=path,
                                       line=seq.start_mark.line + 1, code="OP101")
        taxonomy = getattr(kb, "taxonomy", None)
        strategies = getattr(kb, "strategies", None) or {}
        operators = getattr(kb, "operators", None) or {}
        for item in seq.value:
            if not isinstance(item, yaml.MappingNode):
                err(item, "OP101", "each answer is a mapping (classification, explanation, recovery ...)")
                continue
            ans = OperatorAnswer(line=item.start_mark.line + 1)
            when: dict[str, Any] = {}
            attributes: list[tuple[yaml.Node, str, str]] = []   # checked once 'when' is known
            for k in _duplicates(item):
                err(k, "OP104", f"key {_s(k)!r} given twice in one answer")
            for k, v in item.value:
                key = _s(k)
                if key not in _ENTRY_KEYS:
                    err(k, "OP102", f"unknown key {key!r} (allowed: {', '.join(sorted(_ENTRY_KEYS))})")
                elif key == "when":
                    if not isinstance(v, yaml.MappingNode):
                        err(v, "OP103", "'when' is a mapping (node, operation, question, kind)")
                        continue
                    for wk in _duplicates(v):
                        err(wk, "OP104", f"'when': key {_s(wk)!r} given twice")
                    for wk, wv in v.value:
                        wkey = _s(wk)
                        if wkey not in _WHEN_KEYS:
                            err(wk, "OP102", f"'when': unknown key {wkey!r} (allowed: {', '.join(sorted(_WHEN_KEYS))})")
                        elif wkey == "question":
                            # A question number that is not a positive integer would never match
                            # (or stop the run with a ValueError at the first question).
                            n = _s(wv)
                            if not isinstance(wv, yaml.ScalarNode) or isinstance(n, bool) \
                                    or not isinstance(n, int) or n < 1:
                                err(wv, "OP103", f"'when: question' is the question's number, 1 or more "
                                                 f"(got {wv.value if isinstance(wv, yaml.ScalarNode) else 'a list'!r})")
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
                elif key == "classification":
                    vals = [_name(x) for x in v.value] if isinstance(v, yaml.SequenceNode) else \
                        ([_name(v)] if _name(v) is not None else None)
                    if not vals or not all(isinstance(x, str) for x in vals):
                        err(v, "OP103", "'classification' is a list of taxonomy nodes, family first")
                        continue
                    if taxonomy is not None:
                        unknown = [x for x in vals if x not in taxonomy]
                        if unknown:
                            err(v, "OP110", f"unknown taxonomy node {unknown[0]!r}")
                            continue
                        if len(vals) == 1:
                            vals = taxonomy.path(vals[0])  # the deepest node alone stands for its path
                        elif vals != taxonomy.path(vals[-1]):
                            err(v, "OP111", f"classification {vals} is not a path down the taxonomy "
                                            f"(the path to {vals[-1]!r} is {taxonomy.path(vals[-1])})")
                            continue
                    ans.classification = vals
                elif key == "attributes":
                    if not isinstance(v, yaml.MappingNode):
                        err(v, "OP103", "'attributes' maps classification attributes to values")
                        continue
                    for ak in _duplicates(v):
                        err(ak, "OP104", f"attribute {_s(ak)!r} given twice")
                    for ak, av in v.value:
                        an, vn = _name(ak), _name(av)
                        if an is None or vn is None:
                            err(av if an is not None else ak, "OP103",
                                "'attributes' maps an attribute name to one value (behavior: failure)")
                            continue
                        attributes.append((av, an, vn))
                        ans.attributes[an] = vn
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
                    if not isinstance(_s(v), bool):
                        err(v, "OP103", f"'{key}' is true or false")
                    elif key == "decline":
                        ans.declined = bool(_s(v))
                    else:
                        ans.confirmed = bool(_s(v))
            # The attributes become the example's labels: a name or value the domain does not
            # know would be dropped from the example without a word (or label it wrongly).
            allowed = _domain_values(kb, when.get("operation"))
            if allowed is not None:
                where = f"operation {when['operation']!r}" if kb.domain_for(when.get("operation") or "") \
                    else "any classification domain"
                for node_, an, vn in attributes:
                    if an not in allowed:
                        err(node_, "OP115", f"attribute {an!r} is not a classification attribute of {where} "
                                            f"(attributes: {', '.join(sorted(allowed))})")
                    elif vn not in allowed[an]:
                        err(node_, "OP115", f"{an}: {vn!r} is not a value of {an} for {where} "
                                            f"(values: {', '.join(sorted(allowed[an]))})")
            if taxonomy is not None and ans.classification and ans.attributes:
                # The attributes label the training example, the classification the diagnosis:
                # when they disagree (obstruction, failure_type: collision) the learner is
                # taught the opposite of what the operator said.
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
            if ans.declined and (ans.classification or ans.recovery or ans.confirmed or ans.explanation):
                # Which one did the operator mean? The supervisor would silently drop the answer.
                err(item, "OP101", "an answer that declines gives no classification, explanation, "
                                   "recovery or confirm")
            elif not ans.declined and not ans.classification and not ans.recovery and not ans.confirmed:
                err(item, "OP101", "an answer gives a classification, a recovery, confirm: true or decline: true")
            entries.append(_Entry(when, ans))
        if diags:
            raise OperatorAnswersError(diagnostics=diags)
        return cls(entries, path)

    def ask(self, question: OperatorQuestion) -> OperatorAnswer:
        self.asked.append(question)
        for e in self._entries:
            if e.used:
                continue
            w = e.when
            if ("node" in w and w["node"] != question.node) \
                    or ("operation" in w and w["operation"] != question.operation) \
                    or ("question" in w and w["question"] != question.number) \
                    or ("kind" in w and w["kind"] != question.kind):
                continue
            e.used = True
            log.info("operator answer (%s:%s) for %s at %s", self.path, e.answer.line, question.episode,
                     question.node)
            return e.answer
        log.info("no scripted answer for question %d (%s at %s): declined", question.number,
                 question.kind, question.node)
        return OperatorAnswer(declined=True, source="no-answer")

    @property
    def unused(self) -> int:
        return sum(not e.used for e in self._entries)


# ---------------------------------------------------------------- interactive

class InteractiveOperator:
    """Ask in a terminal: the taxonomy level by level, then the cause, then the recovery.

    ``stdin``/``stdout`` are injectable so the prompt can be driven by a script.
    An empty answer accepts the default shown in brackets (the rules' proposal);
    ``?`` declines.
    """

    def __init__(self, kb: Any, stdin: TextIO | None = None, stdout: TextIO | None = None) -> None:
        self.kb = kb
        self.stdin = stdin or sys.stdin
        self.stdout = stdout or sys.stderr

    def _readline(self) -> str:
        """One line typed; ``""`` at the end of input and for input that cannot be read
        (bytes that are not text in the terminal's encoding, a closed stream): nobody
        answering is a decline, never a traceback in the middle of a run."""
        try:
            return self.stdin.readline()
        except (UnicodeDecodeError, OSError, ValueError) as exc:
            log.warning("operator input unreadable (%s): taken as no answer", exc)
            return ""

    def _choose(self, title: str, options: list[str], default: str | None, allow_stop: bool) -> str | None:
        out = self.stdout
        out.write(f"{title}\n")
        for i, o in enumerate(options, 1):
            desc = ""
            tax = getattr(self.kb, "taxonomy", None)
            if tax is not None and o in tax:
                desc = f" - {tax[o].description}"
            out.write(f"  {i}) {o}{desc}\n")
        if allow_stop:
            out.write("  0) stop here (no more detail)\n")
        prompt = f"choice [{default}]: " if default else "choice: "
        while True:
            out.write(prompt)
            out.flush()
            line = self._readline()
            if line == "":
                return "?"  # end of input: nobody is there
            text = line.strip()
            if text == "" and default:
                return default
            if text == "?":
                return "?"
            if text == "0" and allow_stop:
                return None
            if text in options:
                return text
            if text.isdigit() and 1 <= int(text) <= len(options):
                return options[int(text) - 1]
            out.write("  please type a number from the list, a name, or ? to decline\n")

    def _confirm(self, question: OperatorQuestion) -> OperatorAnswer:
        out = self.stdout
        out.write(f"\n--- the supervisor asks ({question.kind}) at node {question.node}: {question.reason}\n")
        while True:
            out.write("done? [y/n]: ")
            out.flush()
            line = self._readline()
            if line == "":
                return OperatorAnswer(declined=True)
            text = line.strip().lower()
            if text in ("y", "yes"):
                return OperatorAnswer(confirmed=True)
            if text in ("n", "no", "?"):
                return OperatorAnswer(declined=True)
            out.write("  please answer y or n\n")

    def ask(self, question: OperatorQuestion) -> OperatorAnswer:
        if question.kind in ("clear", "escalation"):
            return self._confirm(question)
        out = self.stdout
        out.write(f"\n--- the supervisor asks about failure {question.episode} at node {question.node}"
                  f" ({question.operation or 'no operation'}) ---\n")
        if question.reason:
            out.write(f"why you are asked: {question.reason}\n")
        if question.detection:
            out.write(f"detected: {question.detection}\n")
        if question.proposed:
            out.write(f"the rules reached: {' > '.join(question.proposed)}"
                      + (f" (support {question.support})" if question.support is not None else "") + "\n")
        tax = self.kb.taxonomy
        path: list[str] = []
        options = tax.roots()
        level = 0
        while options:
            default = question.proposed[level] if level < len(question.proposed) else None
            if default not in options:
                # The operator left the rules' path higher up: their proposal for this level is
                # not a child of what was picked, so Enter must not take it.
                default = None
            pick = self._choose(f"classification, level {level}:", options, default, allow_stop=bool(path))
            if pick == "?":
                return OperatorAnswer(declined=True)
            if pick is None:
                break
            path.append(pick)
            options = tax.children(pick)
            level += 1
        explanation = None
        # The rules' candidate causes hold for the failure they proposed; for another one the
        # operator names, ask the causal graph again when the supervisor gave the means.
        same = not question.proposed or (path and path[-1] == question.proposed[-1])
        chains = question.causes if (same or question.causes_for is None) else []
        if path and not chains and question.causes_for is not None:
            chains = question.causes_for(path[-1])
        roots = list(dict.fromkeys(c[0] for c in chains if c))
        default = roots[0] if roots else None
        if not roots:
            roots = sorted(n.name for n in tax if n.family != "execution-failure" and n.parent)
        if roots:
            pick = self._choose("explanation (root cause):", roots, default, allow_stop=True)
            explanation = None if pick in (None, "?") else pick
        recovery = None
        strategies = question.strategies or sorted(getattr(self.kb, "strategies", {}) or {})
        if strategies:
            pick = self._choose("recovery strategy:", strategies, strategies[0], allow_stop=True)
            recovery = None if pick in (None, "?") else pick
        return OperatorAnswer(classification=path, explanation=explanation, recovery=recovery)


def operator_from_arg(arg: str | None, kb: Any) -> Operator:
    """``--operator`` value → operator: None → absent, ``interactive`` → prompt, else an answers file."""
    if not arg:
        return AbsentOperator()
    if arg == "interactive":
        return InteractiveOperator(kb)
    return ScriptedOperator.load(arg, kb=kb)


