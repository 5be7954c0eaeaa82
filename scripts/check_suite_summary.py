"""Check a suite's summary.json: it passed, every scenario ran, and JEOD's rows were compared.

    python scripts/check_suite_summary.py dyncomp-out/summary.json

Exit 0 when the suite passed with no scenario left unrun and at least one JEOD comparison;
1 otherwise, saying why. Used by .ci/run on the installed wheel's main job.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    path = Path(argv[0])
    doc = json.loads(path.read_text(encoding="utf-8"))
    problems = []
    not_run = doc.get("not_run") or []
    if not_run:
        problems.append(
            "scenarios not run: " + ", ".join(f"{n['scenario']} ({n['reason']})" for n in not_run)
        )
    if doc.get("passed") is not True:
        problems.append(f"passed is {doc.get('passed')!r}")
    text = json.dumps(doc)
    if "jeod" not in text.lower():
        problems.append("no comparison against JEOD's rows")
    scenarios = {o.get("scenario") for o in doc.get("overview", [])}
    print(f"{path}: {len(scenarios)} scenarios compared, {len(not_run)} not run")
    for p in problems:
        print(f"{path}: {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
