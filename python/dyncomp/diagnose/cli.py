"""``dyncomp explain A B [--json] [--rerun]`` and ``dyncomp explain --fingerprints``.

Exit codes: 0 the difference is explained (or there is none), 1 an unexplained difference
beyond a tolerance remains, 2 bad input (a file that cannot be read, no common times).
"""

from __future__ import annotations

import argparse
import json
import sys

from dyncomp import DyncompInputError

EXIT_OK, EXIT_FAIL, EXIT_INPUT = 0, 1, 2


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="dyncomp explain",
        description="Explain the difference of log B from log A (the reference): "
        "decompositions, signature fits, convention detectors, ranked causes.",
    )
    p.add_argument("a", nargs="?", help="log A (the reference)")
    p.add_argument("b", nargs="?", help="log B (the federate to explain)")
    p.add_argument("--json", action="store_true", help="print the explanation as JSON")
    p.add_argument(
        "--rerun",
        action="store_true",
        help="also rerun the reference of B's scenario with one candidate change at a time",
    )
    p.add_argument("--top", type=int, default=6, help="causes to print (default 6)")
    p.add_argument(
        "--fingerprints",
        action="store_true",
        help="regenerate the fingerprint table of docs/diagnosis.md (A and B not needed)",
    )
    p.add_argument("--doc", default="docs/diagnosis.md", help="document for --fingerprints")
    return p


def main_explain(argv: list[str]) -> int:
    p = build_parser()
    try:
        args = p.parse_args(argv)
    except SystemExit as exc:
        return EXIT_INPUT if exc.code not in (0, None) else EXIT_OK
    try:
        if args.fingerprints:
            from dyncomp.diagnose.fingerprints import write_doc

            path = write_doc(args.doc)
            print(f"fingerprint table written into {path}")
            return EXIT_OK
        if not (args.a and args.b):
            p.print_usage(sys.stderr)
            print("dyncomp explain: error: give logs A and B", file=sys.stderr)
            return EXIT_INPUT
        from dyncomp.diagnose.explain import explain
        from dyncomp.logio import read_log

        a, b = read_log(args.a), read_log(args.b)
        e = explain(a, b)
        if args.rerun:
            from dyncomp.diagnose.attribution import attribute, confirm

            e.reruns = sorted(confirm(e.causes, b) + attribute(b), key=lambda r: r["score"])
        print(json.dumps(e.to_dict(), indent=1) if args.json else e.render(args.top))
        return e.exit_code()
    except DyncompInputError as exc:
        print(f"dyncomp explain: error: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except OSError as exc:
        print(
            f"dyncomp explain: error: {exc.filename or ''}: {exc.strerror or exc}", file=sys.stderr
        )
        return EXIT_INPUT
