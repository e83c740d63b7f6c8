"""In-process cost of the KB checks, side by side with what they add to.

- ``kb.check_paths`` on the built-in KB (YAML schema and references, .clp
  safety) against the floor of reading the same YAML with PyYAML's fastest
  loader, and against CLIPS loading the same rule files;
- ``kb.clp.check_clp`` alone on the rule files against ``env.load`` of
  the same files in a fresh CLIPS environment (the check runs before every
  load, so the ratio is what safety costs a load).
"""
from __future__ import annotations

import statistics
import time


def _median(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def run(quick: bool = False) -> list[dict]:
    import clips
    import yaml

    import kb
    from kb.clp import check_clp
    from kb.loader import KB_FILES

    repeat = 5 if quick else 21
    root = kb.builtin_root()
    yaml_files = [root / n for n in KB_FILES] + sorted((root / "domains").glob("*.yaml"))
    clp_files = sorted((root / "rules").glob("*.clp"))
    texts = [(p, p.read_text(encoding="utf-8")) for p in clp_files]
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

    def read_yaml():
        for p in yaml_files:
            yaml.load(p.read_text(encoding="utf-8"), Loader=loader)

    def clips_load():
        env = clips.Environment()
        for p in clp_files:
            env.load(str(p))

    def safety():
        for p, text in texts:
            check_clp(text, str(p))

    check = _median(lambda: kb.check_paths([]), repeat)
    floor = _median(read_yaml, repeat)
    load = _median(clips_load, repeat)
    safe = _median(safety, repeat)
    n_lines = sum(t.count("\n") for _, t in texts)
    return [
        {"figure": "kb.check_paths, built-in KB", "value": check * 1e3, "unit": "ms",
         "baseline_name": "yaml.load of the same YAML files", "baseline": floor * 1e3,
         "ratio": check / floor if floor else None, "target": "< 300 ms", "ok": check < 0.3,
         "note": f"{len(yaml_files)} YAML files, {len(clp_files)} .clp files"},
        {"figure": "kb.clp.check_clp on kb/rules", "value": safe * 1e3, "unit": "ms",
         "baseline_name": "CLIPS env.load of the same files", "baseline": load * 1e3,
         "ratio": safe / load if load else None,
         "note": f"{n_lines} lines of CLIPS; the check runs before every load"},
    ]
