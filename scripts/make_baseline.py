"""Freeze today's numbers: run the whole suite (every catalogue scenario on the fast gauss_jackson
"reference" and the JEOD-parity RK4 "reference-parity" federates, compared pair by pair and
against JEOD's rows, plus the analytic checks) and write ``tests/baseline/baseline.json``:

- per scenario, federate and log column: the sha256 of the column's data (little-endian float64
  bytes), its maximum absolute value and its last value;
- the suite's summary: the verdict and figure of every comparison criterion and analytic check.

``tests/test_baseline.py`` reruns the suite and checks every column bit for bit against this file.

    python scripts/make_baseline.py                 # rewrite tests/baseline/baseline.json
    python scripts/make_baseline.py --logs DIR      # also keep the logs (DIR/logs/*.parquet):
                                                    # DYNCOMP_BASELINE_LOGS=DIR lets the test
                                                    # report the full max difference of a column
    python scripts/make_baseline.py --from-logs DIR # digest a kept suite output, no run
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
BASELINE = REPO / "tests" / "baseline" / "baseline.json"
JEOD_DIR = REPO / "python" / "dyncomp" / "data" / "jeod"
#: the federates whose columns are frozen (the analytic federate is Python, not the engine)
FEDERATES = ("reference", "reference-parity")


#: hex digits of the sha256 kept per column (128 bits: a collision is out of the question, and
#: the file stays small)
SHA_DIGITS = 32


def column_digest(x: np.ndarray) -> list:
    """[sha256 of the little-endian float64 bytes (first SHA_DIGITS hex digits), max |x|, last
    value] of one column (None for a value that is not finite)."""
    a = np.ascontiguousarray(x, dtype="<f8")
    finite = a[np.isfinite(a)]
    return [
        hashlib.sha256(a.tobytes()).hexdigest()[:SHA_DIGITS],
        float(np.max(np.abs(finite))) if finite.size else None,
        float(a[-1]) if a.size and math.isfinite(a[-1]) else None,
    ]


def _label(s: str) -> str:
    """A comparison label without this checkout's location (no machine paths in the repo)."""
    return s.replace(str(REPO) + "/", "")


def _num(x):
    if isinstance(x, float) and not math.isfinite(x):
        return str(x)
    return x


def summarise(doc: dict) -> dict:
    """The suite's verdicts and figures from its summary.json (series left out)."""
    comparisons = []
    for sc, results in sorted(doc["scenarios"].items()):
        for r in results:
            comparisons.append(
                {
                    "scenario": sc,
                    "a": _label(r["a"]),
                    "b": _label(r["b"]),
                    "status": r["status"],
                    "criteria": {
                        c["id"]: {"status": c["status"], "value": _num(c["value"])}
                        for c in r["criteria"]
                    },
                }
            )
    checks = [
        {
            "id": c["id"],
            "federate": c["federate"],
            "status": c["status"],
            "value": c["value"],
            "error": c["error"],
        }
        for c in doc.get("analytic_checks", [])
    ]
    return {"passed": doc["passed"], "comparisons": comparisons, "analytic_checks": checks}


def run(out_dir: Path) -> None:
    """The whole suite, with JEOD's rows, into ``out_dir`` (progress bar discarded)."""
    import io

    from dyncomp.suite import run_suite

    run_suite(out_dir, None, JEOD_DIR, stream=io.StringIO())


def collect(out_dir: Path) -> dict:
    """The baseline document of a suite's output folder (``run`` made it)."""
    from dyncomp.logio import read_log

    columns: dict[str, dict[str, dict]] = {}
    for path in sorted((out_dir / "logs").glob("*.parquet")):
        scenario, federate = path.stem.split(".", 1)
        if federate not in FEDERATES:
            continue
        log = read_log(path)
        cols = {name: column_digest(log.columns[name]) for name in log.columns}
        columns.setdefault(scenario, {})[federate] = {"rows": len(log.columns["t_s"]), **cols}
    summary = json.loads((out_dir / "summary.json").read_text())
    return {
        "what": "columns of every catalogue scenario (reference, reference-parity) and the "
        "suite's summary; regenerate with scripts/make_baseline.py",
        "columns": columns,
        "summary": summarise(summary),
    }


def write(doc: dict, path: Path) -> None:
    """One line per column (diffable), written atomically."""
    lines = ["{"]
    lines.append(f' "what": {json.dumps(doc["what"])},')
    lines.append(' "columns": {')
    scen = list(doc["columns"].items())
    for i, (sc, feds) in enumerate(scen):
        lines.append(f"  {json.dumps(sc)}: {{")
        fl = list(feds.items())
        for j, (fed, cols) in enumerate(fl):
            lines.append(f"   {json.dumps(fed)}: {{")
            cl = list(cols.items())
            for k, (name, d) in enumerate(cl):  # "rows", then [sha256, max_abs, last]
                comma = "," if k < len(cl) - 1 else ""
                lines.append(f"    {json.dumps(name)}: {json.dumps(d)}{comma}")
            lines.append("   }" + ("," if j < len(fl) - 1 else ""))
        lines.append("  }" + ("," if i < len(scen) - 1 else ""))
    lines.append(" },")
    lines.append(f' "summary": {json.dumps(doc["summary"], indent=1)}')
    lines.append("}")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text("\n".join(lines) + "\n")
    json.loads(tmp.read_text())  # well-formed before it replaces the old file
    tmp.replace(path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=BASELINE)
    ap.add_argument("--logs", type=Path, help="keep the suite's output (logs) in this folder")
    ap.add_argument(
        "--from-logs", type=Path, help="do not run: digest the suite output already in this folder"
    )
    args = ap.parse_args()
    if args.from_logs is not None:
        doc = collect(args.from_logs)
    elif args.logs is not None:
        run(args.logs)
        doc = collect(args.logs)
    else:
        with tempfile.TemporaryDirectory() as tmp:
            run(Path(tmp))
            doc = collect(Path(tmp))
    write(doc, args.out)
    n = sum(len(c) - 1 for f in doc["columns"].values() for c in f.values())
    print(
        f"{args.out}: {len(doc['columns'])} scenarios, {n} columns, suite passed: "
        f"{doc['summary']['passed']}"
    )


if __name__ == "__main__":
    main()
