"""The safety policy: which CLIPS functions text may call, and where.

The tables below are what :mod:`kb.clp.safety` enforces; :func:`function_table`
turns them into the table of docs/usage-kb.md.

Decisions (documented because they are policy, not syntax):

- ``eval``, ``build``, ``funcall``, ``python-function``, ``call`` and ``new``
  are refused whatever their argument: a string built with ``str-cat`` can
  name anything. ``expand$`` spreads a multifield into the arguments of the
  call around it, where the checks that read a written argument (``format``'s
  control string, a reader's router) would not see them: it is allowed only
  as an argument of a deffunction or generic function of the KB. ``sort`` is allowed only when its first
  argument is a literal name of an allowed function (it calls that function);
  ``call-specific-method`` and ``preview-generic`` only when theirs is the
  literal name of a generic function of the KB (CLIPS runs its methods, or
  their parameter queries). Such calls by name, and the ``init`` message
  CLIPS sends an instance it makes, count as calls for the recursion check
  and for what a reset reaches.
- Files and processes: ``system``, ``open``, ``close``, ``with-open-file``,
  ``remove``, ``rename``, ``chdir``, ``fetch``/``toss``/``print-region``,
  ``load*``/``batch*``/``bload``/``bsave``, ``save*``/``load-facts``/
  ``load-instances``, ``dribble-on``/``dribble-off``, ``constructs-to-c`` are
  refused. ``read``, ``readline``, ``read-number`` and ``get-char`` may read
  the terminal only (no argument, ``t`` or ``stdin``): with ``open`` refused
  there is no file to read from. (Under ``cellsup run`` a rule that waits on
  the terminal is a run that does not end: its time budget stops it.)
- The engine's life cycle and what the supervisor relies on belong to the
  engine: ``exit``, ``clear``, ``reset``, ``run``, ``undef*``,
  ``watch``/``unwatch`` (the firing records use the trace), breakpoints,
  profiling and ``set-locale`` (the whole process's) are refused. Settings
  that change only this engine's behaviour (``set-strategy``,
  ``set-fact-duplication``, ``set-salience-evaluation``, ...) are allowed.
  ``set-current-module`` is refused: CLIPS reads every later construct and
  every ``assert-string`` fact in the current module, and a template that
  module does not see turns a fact's slots into function calls; the check
  follows the modules only through ``defmodule`` and ``MODULE::`` names.
- ``random`` takes literal bounds less than 2**62 apart (a wider range kills
  the process with SIGFPE); a literal ``loop-for-count`` runs at most
  :data:`MAX_LITERAL_LOOP` times; what CLIPS evaluates while loading may not
  loop.
- Construct keywords opening a list inside another construct (``KB405``) and
  constructs CLIPS's grammar refuses (``KB406``) never reach CLIPS: its load
  recovers from a parse error by reading on for the next construct keyword,
  even inside the broken construct (see :mod:`kb.clp.grammar`).
- ``printout``, ``print``, ``println`` and ``format`` are allowed to any
  logical name: since ``open`` and ``dribble-on`` are refused, no logical name
  can lead to a file, and the engine captures ``t``/``stdout`` through its
  router.
- What CLIPS evaluates while it loads a file (defglobal values, static
  ``default`` facets, ``salience``) may not change facts or instances, send
  messages or call the KB's own functions (``KB404``): at that point CLIPS
  has not read the whole KB, so a fact's template may not exist yet, and a
  pattern's ``test`` or a handler would run in the middle of the load. Rules,
  deffacts and definstances run only after a load: the check relies on no
  one resetting an environment whose load failed (the engine never does; a
  definition CLIPS refused, in another file too, can leave a name an ordered
  fact).
- A nested list inside an asserted ordered fact is a function call in CLIPS,
  inside a template fact it is a slot. CLIPS decides when it reads the fact:
  a template defined further down, in another file (which may load later, or
  not at all: a file with templates of its own loads without the built-in
  rules) or in a module the current one does not see makes an ordered fact.
  So a nested list is a slot for sure only when its template is defined
  earlier in the same text and module (modules followed through
  ``defmodule`` and ``B::name``; a module the text does not define may not
  exist); otherwise a head that is a refused CLIPS function is refused (the
  message says to define the template first or rename the slot), and any
  other head is read both ways.
- ``assert-string``/``str-assert`` parse a string as a fact and call the
  functions in it: the string must be a literal, checked as the fact it holds.
  CLIPS reads it when the action runs, in the module current then (a rule's
  own, or the caller's in a deffunction), so its template counts as unknown:
  a nested list naming a CLIPS function is refused as a call.
- ``format`` writes numeric fields into a fixed buffer in CLIPS 6.4.2 and
  corrupts memory past ~250 characters (``%400d``, ``%f`` of 1e230): its
  control string must be a literal with widths and precisions up to 99, and
  ``%f`` (whose length the value sets) is refused in favour of ``%e``/``%g``.
- The text is read as CLIPS reads it: a comment ends at ``\r`` as well as at
  ``\n``; a byte-order mark at the start is skipped.
"""
from __future__ import annotations

__all__ = [
    "SAFE_FUNCTIONS", "REFUSED_FUNCTIONS", "CLIPS_FUNCTIONS", "TERMINAL_READERS", "TERMINAL_NAMES",
    "LOAD_TIME_REFUSED", "RESET_TIME_REFUSED", "MAX_LITERAL_LOOP", "SORT_COMPARATORS", "function_table",
]

MAX_LITERAL_LOOP = 10_000_000  # literal loop-for-count iterations allowed

_SAFE = """
+ - * / ** div abs float integer max min mod round sqrt exp log log10 pi
sin cos tan sec csc cot asin acos atan atan2 asec acsc acot
sinh cosh tanh sech csch coth asinh acosh atanh asech acsch acoth
deg-grad deg-rad grad-deg rad-deg
= <> != > >= < <= eq neq and or not
numberp floatp integerp lexemep stringp symbolp evenp oddp multifieldp pointerp
external-addressp fact-addressp instance-addressp instance-namep instancep
bind if while loop-for-count progn progn$ foreach switch return break halt try void
create$ nth$ member$ subsetp delete$ delete-member$ replace$ replace-member$ insert$
explode$ implode$ subseq$ first$ rest$ length$ union$ intersection$ difference$
str-cat sym-cat sub-string str-index str-length str-byte-length str-compare str-replace
upcase lowcase string-to-field symbol-to-instance-name instance-name-to-symbol
format print println printout
gensym gensym* setgen random seed time local-time gm-time timer timetag type
get-error set-error clear-error
assert assert-string str-assert retract modify duplicate
fact-index fact-index-to-fact fact-relation fact-slot-names fact-slot-value fact-existp
get-fact-list ppfact facts agenda matches dependencies dependents
any-factp find-fact find-all-facts do-for-fact do-for-all-facts delayed-do-for-all-facts
deftemplate-slot-allowed-values deftemplate-slot-cardinality deftemplate-slot-default-value
deftemplate-slot-defaultp deftemplate-slot-existp deftemplate-slot-facet-existp
deftemplate-slot-facet-value deftemplate-slot-multip deftemplate-slot-names
deftemplate-slot-range deftemplate-slot-singlep deftemplate-slot-types
focus pop-focus clear-focus-stack get-focus get-focus-stack list-focus-stack refresh refresh-agenda
get-current-module get-strategy get-salience-evaluation get-fact-duplication
get-dynamic-constraint-checking get-sequence-operator-recognition get-reset-globals
get-class-defaults-mode get-beta-memory-resizing get-watch-item get-profile-percent-threshold
get-function-list get-function-restrictions get-method-restrictions operating-system
mem-used mem-requests options apropos profile-info show-defglobals show-breaks
get-defclass-list get-deffacts-list get-deffunction-list get-defgeneric-list get-defglobal-list
get-definstances-list get-defmessage-handler-list get-defmethod-list get-defmodule-list
get-defrule-list get-deftemplate-list
defclass-module deffacts-module deffunction-module defgeneric-module defglobal-module
definstances-module defrule-module deftemplate-module
list-defclasses list-deffacts list-deffunctions list-defgenerics list-defglobals
list-definstances list-defmessage-handlers list-defmethods list-defmodules list-defrules
list-deftemplates ppdefclass ppdeffacts ppdeffunction ppdefgeneric ppdefglobal
ppdefinstances ppdefmessage-handler ppdefmethod ppdefmodule ppdefrule ppdeftemplate
make-instance active-make-instance initialize-instance active-initialize-instance init-slots
unmake-instance delete-instance send instance-address instance-name instance-existp instances
ppinstance modify-instance active-modify-instance message-modify-instance
active-message-modify-instance duplicate-instance active-duplicate-instance
message-duplicate-instance active-message-duplicate-instance
any-instancep find-instance find-all-instances do-for-instance do-for-all-instances
delayed-do-for-all-instances object-pattern-match-delay
class class-abstractp class-existp class-reactivep class-slots class-subclasses
class-superclasses subclassp superclassp browse-classes describe-class message-handler-existp
slot-allowed-classes slot-allowed-values slot-cardinality slot-default-value slot-delete$
slot-direct-accessp slot-direct-delete$ slot-direct-insert$ slot-direct-replace$ slot-existp
slot-facets slot-initablep slot-insert$ slot-publicp slot-range slot-replace$ slot-sources
slot-types slot-writablep get put dynamic-get dynamic-put
call-next-handler call-next-method call-specific-method override-next-handler
override-next-method next-handlerp next-methodp preview-generic preview-send
sort
read readline read-number get-char
set-strategy set-salience-evaluation set-fact-duplication
set-reset-globals set-class-defaults-mode set-beta-memory-resizing
conserve-mem release-mem
"""

#: Functions that read a router: allowed on the terminal only (no argument, or
#: ``t``/``stdin``); ``open`` is refused, so no other name leads to a file.
TERMINAL_READERS = frozenset({"read", "readline", "read-number", "get-char"})
TERMINAL_NAMES = frozenset({"t", "stdin"})

#: What ``sort`` may be given to compare with, besides the KB's own functions:
#: it calls the function with pairs of the values, past any check of a written call.
SORT_COMPARATORS = frozenset({">", "<", ">=", "<=", "=", "<>", "!=", "eq", "neq"})

#: Side-effect-free CLIPS functions (plus the fact/instance functions rules
#: need); a call to anything else must be registered or defined in the KB.
SAFE_FUNCTIONS: frozenset[str] = frozenset(_SAFE.split())

#: Refused whatever the caller allows, with the reason shown to the user.
REFUSED_FUNCTIONS: dict[str, str] = {
    "system": "runs a shell command",
    "open": "opens a file", "close": "closes a file router", "with-open-file": "opens a file",
    "remove": "deletes a file", "rename": "renames a file", "chdir": "changes the working directory",
    "unget-char": "works on an input router", "put-char": "writes to a router",
    "flush": "works on a file router", "rewind": "works on a file router", "seek": "works on a file router",
    "tell": "works on a file router",
    "fetch": "loads a file", "toss": "unloads a text file", "print-region": "reads a loaded text file",
    "get-region": "reads a loaded text file",
    "eval": "evaluates a string as code", "build": "evaluates a string as a construct",
    "funcall": "calls a function chosen at run time", "expand$": "spreads a multifield into the arguments of the call around it, whose checks read "
               "the written arguments; allowed only as an argument of the KB's own deffunctions and "
               "generic functions",
    "python-function": "calls a Python function by a name chosen at run time",
    "call": "calls external code", "new": "creates external objects",
    "check-syntax": "parses a string as a construct",
    "load": "loads a file", "load*": "loads a file", "batch": "runs a command file",
    "batch*": "runs a command file", "bload": "loads a binary image", "bsave": "writes a file",
    "save": "writes a file", "save-facts": "writes a file", "load-facts": "reads a file",
    "bload-facts": "reads a file", "bsave-facts": "writes a file",
    "save-instances": "writes a file", "load-instances": "reads a file", "bload-instances": "reads a file",
    "bsave-instances": "writes a file", "restore-instances": "reads a file",
    "dribble-on": "copies the session to a file", "dribble-off": "closes a dribble file",
    "constructs-to-c": "writes C files",
    "exit": "ends the process", "clear": "clears the engine", "reset": "resets the engine",
    "run": "runs the engine from inside itself",
    "set-current-module": "changes the module CLIPS reads later text and fact strings in",
    "set-dynamic-constraint-checking": "switches off the engine's run-time check of slot types: a rule could "
                                       "then give the supervisor's facts values of the wrong type",
    "set-sequence-operator-recognition": "changes how CLIPS reads later text: '$?' then spreads a multifield "
                                         "into the arguments of a call, whose checks read the written ones",
    "set-locale": "changes an engine setting", "set-profile-percent-threshold": "changes an engine setting",
    "watch": "changes the engine's trace", "unwatch": "changes the engine's trace",
    "set-break": "sets a breakpoint", "remove-break": "removes a breakpoint",
    "profile": "changes profiling", "profile-reset": "changes profiling",
    "join-activity": "changes profiling", "join-activity-reset": "changes profiling",
    "undefclass": "removes a construct", "undeffacts": "removes a construct",
    "undeffunction": "removes a construct", "undefgeneric": "removes a construct",
    "undefglobal": "removes a construct", "undefinstances": "removes a construct",
    "undefmessage-handler": "removes a construct", "undefmethod": "removes a construct",
    "undefrule": "removes a construct", "undeftemplate": "removes a construct",
    "list-watch-items": "is an interactive command",
    "rules": "is an interactive command",
}

#: What differs from one evaluation to the next (the clock, random numbers, memory use).
_DIFFERS = ("random", "seed", "time", "local-time", "gm-time", "timer", "mem-used", "mem-requests",
            # what CLIPS frees, and how it keeps memory, differ from one environment to the next
            "release-mem", "conserve-mem",
            # the terminal: what a load or reset would read is not the same input twice
            "read", "readline", "read-number", "get-char",
            # the engine turns its trace on after the load, the trial never does
            "get-watch-item",
            # counters a reset does not set back: a later reset (the trial makes one) tells them apart
            "gensym", "gensym*", "setgen", "timetag")

#: The fact and instance set queries: each tries every combination of the
#: facts or instances of its templates or classes.
_QUERIES = ("any-factp", "find-fact", "find-all-facts", "do-for-fact", "do-for-all-facts",
            "delayed-do-for-all-facts", "any-instancep", "find-instance", "find-all-instances",
            "do-for-instance", "do-for-all-instances", "delayed-do-for-all-instances")

#: Safe functions that change facts or instances or send messages: refused in
#: what CLIPS evaluates while loading (defglobal values, static defaults,
#: salience), where the templates of the KB may not all be read yet and where
#: a pattern's test or a message handler would run in the middle of the load.
LOAD_TIME_REFUSED: dict[str, str] = {
    **dict.fromkeys(("assert", "assert-string", "str-assert", "retract", "modify", "duplicate"),
                    "changes the facts"),
    **dict.fromkeys(("make-instance", "active-make-instance", "initialize-instance",
                     "active-initialize-instance", "unmake-instance", "delete-instance", "modify-instance",
                     "active-modify-instance", "message-modify-instance", "active-message-modify-instance",
                     "duplicate-instance", "active-duplicate-instance", "message-duplicate-instance",
                     "active-message-duplicate-instance", "send", "put", "dynamic-put", "slot-insert$",
                     "slot-replace$", "slot-delete$", "slot-direct-insert$", "slot-direct-replace$",
                     "slot-direct-delete$", "init-slots"), "changes instances or sends a message"),
    # foreach and progn$ too: nested over what a running engine holds (get-fact-list), as
    # at a construct typed at the shell, they loop as many times as the product of the lists
    **dict.fromkeys(("while", "loop-for-count", "foreach", "progn$"), "loops, and a load must end"),
    # nothing to loop over in a file's load, but a construct built into a running
    # engine (typed at the shell) meets its facts and instances: every
    # combination of them, four variables over 200 facts 1.6 billion times
    **dict.fromkeys(_QUERIES, "loops over every combination of the facts or instances there are, and a "
                              "load must end"),
    # they evaluate a slot's default-dynamic, which may call the KB's functions
    **dict.fromkeys(("deftemplate-slot-default-value", "slot-default-value"),
                    "evaluates a slot's dynamic default, which may call the KB's functions"),
    # The focus sets the current module, in which CLIPS reads the rest of the
    # file; the check follows modules only through defmodule and MODULE:: names.
    **dict.fromkeys(("focus", "pop-focus", "clear-focus-stack"),
                    "changes the current module, in which CLIPS reads the rest of the file"),
    # The engine first tries each load in a child process under budgets: what a
    # load evaluates must come out the same there and then in the engine.
    **dict.fromkeys(_DIFFERS, "differs from one load to the next"),
}

#: Refused in what a reset evaluates (deffacts and definstances values, a slot's
#: default-dynamic): the load trial resets too, and must come out as the engine.
RESET_TIME_REFUSED: frozenset[str] = frozenset(_DIFFERS)

#: Every function of CLIPS 6.4.2 as clipspy 1.0.6 lists them (``get-function-list``),
#: less the internal ones in parentheses. Used to tell, in a fact of an unknown
#: template, a slot name from a function call; a test keeps it in step with CLIPS.
CLIPS_FUNCTIONS: frozenset[str] = SAFE_FUNCTIONS | frozenset(REFUSED_FUNCTIONS)


# What each allowed function is, for the table of decisions in docs/usage-kb.md.
_SAFE_GROUPS = [
    ("arithmetic and mathematics", "+ - * / ** div abs float integer max min mod round sqrt exp log log10 pi "
     "sin cos tan sec csc cot asin acos atan atan2 asec acsc acot sinh cosh tanh sech csch coth asinh acosh "
     "atanh asech acsch acoth deg-grad deg-rad grad-deg rad-deg"),
    ("comparison, logic and type predicates", "= <> != > >= < <= eq neq and or not numberp floatp integerp "
     "lexemep stringp symbolp evenp oddp multifieldp pointerp external-addressp fact-addressp "
     "instance-addressp instance-namep instancep type"),
    ("control flow (loops are bounded by the run's firing and time budgets)", "bind if while loop-for-count "
     "progn progn$ foreach switch return break halt try void"),
    ("multifield values", "create$ nth$ member$ subsetp delete$ delete-member$ replace$ replace-member$ "
     "insert$ explode$ implode$ subseq$ first$ rest$ length$ union$ intersection$ difference$"),
    ("strings and symbols", "str-cat sym-cat sub-string str-index str-length str-byte-length str-compare "
     "str-replace upcase lowcase string-to-field symbol-to-instance-name instance-name-to-symbol gensym "
     "gensym* setgen"),
    ("output: goes to the engine's capture (no logical name leads to a file while open is refused); "
     "format's control string is checked", "format print println printout"),
    ("terminal input only: no argument, t or stdin (the engine feeds them its input, else end of input)",
     "read readline read-number get-char"),
    ("values of the clock and random numbers (random's bounds are checked; not while loading)",
     "random seed time local-time gm-time timer"),
    ("error state of the running rules", "get-error set-error clear-error"),
    ("the rules' own facts", "assert assert-string str-assert retract modify duplicate fact-index "
     "fact-index-to-fact fact-relation fact-slot-names fact-slot-value fact-existp get-fact-list ppfact "
     "facts any-factp find-fact find-all-facts do-for-fact do-for-all-facts delayed-do-for-all-facts"),
    ("agenda and focus of this engine (the focus not while loading: it sets the module CLIPS reads "
     "the rest of the file in)", "agenda matches dependencies dependents focus pop-focus "
     "clear-focus-stack get-focus get-focus-stack list-focus-stack refresh refresh-agenda"),
    ("settings that change only this engine's behaviour", "set-strategy set-salience-evaluation "
     "set-fact-duplication "
     "set-reset-globals set-class-defaults-mode set-beta-memory-resizing conserve-mem release-mem"),
    ("reading the engine's settings, memory and constructs (printing included)", None),
    ("objects: instances, classes and messages of this engine", "make-instance active-make-instance "
     "initialize-instance active-initialize-instance init-slots unmake-instance delete-instance send "
     "instance-address instance-name instance-existp instances ppinstance modify-instance "
     "active-modify-instance message-modify-instance active-message-modify-instance duplicate-instance "
     "active-duplicate-instance message-duplicate-instance active-message-duplicate-instance any-instancep "
     "find-instance find-all-instances do-for-instance do-for-all-instances delayed-do-for-all-instances "
     "object-pattern-match-delay slot-delete$ slot-direct-delete$ slot-direct-insert$ slot-direct-replace$ "
     "slot-insert$ slot-replace$ get put dynamic-get dynamic-put call-next-handler call-next-method "
     "override-next-handler override-next-method next-handlerp next-methodp preview-send"),
    ("sort: its first argument must name an allowed function literally", "sort"),
    ("generic functions called by name: the first argument must name a generic function of the KB literally "
     "(CLIPS runs its methods, or their parameter queries)", "call-specific-method preview-generic"),
]


def function_table() -> list[tuple[str, str, list[str]]]:
    """``(decision, why, functions)`` rows covering every function of
    :data:`CLIPS_FUNCTIONS`: the table of docs/usage-kb.md."""
    rows: list[tuple[str, str, list[str]]] = []
    placed: set[str] = set()
    rest_at = None
    for why, names in _SAFE_GROUPS:
        if names is None:
            rest_at = len(rows)
            rows.append(("allowed", why, []))
            continue
        group = names.split()
        assert set(group) <= SAFE_FUNCTIONS, set(group) - SAFE_FUNCTIONS
        rows.append(("allowed", why, group))
        placed |= set(group)
    if rest_at is not None:
        rows[rest_at] = ("allowed", rows[rest_at][1], sorted(SAFE_FUNCTIONS - placed))
    by_reason: dict[str, list[str]] = {}
    for name, why in REFUSED_FUNCTIONS.items():
        by_reason.setdefault(why, []).append(name)
    rows += [("refused", why, names) for why, names in by_reason.items()]
    return rows
