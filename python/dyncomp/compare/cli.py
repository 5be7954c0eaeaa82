"""``dyncomp compare A B [--criteria AUTO|TC2|...] [--json F] [--junit F] [--html F]``.

Exit status: 0 every pass criterion passed; 1 a criterion failed or could not be evaluated
(INCOMPLETE); 2 bad input or usage (the message names the file, row and column).
"""

from __future__ import annotations

import argparse
import sys

from dyncomp import DyncompInputError
from dyncomp.compare.engine import compare_logs
from dyncomp.logio import read_log


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="dyncomp compare", description="Compare two federate logs against the criteria."
    )
    p.add_argument("a", metavar="A", help="log A (.parquet or .csv)")
    p.add_argument("b", metavar="B", help="log B (.parquet or .csv)")
    p.add_argument("--criteria", default="AUTO", help="AUTO (by scenario), TC1..TC10, FULL")
    p.add_argument("--json", metavar="F", help="write the result as JSON")
    p.add_argument("--junit", metavar="F", help="write a JUnit XML report")
    p.add_argument("--html", metavar="F", help="write an HTML report with plots")
    return p


def main_compare(argv: list[str]) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    from dyncomp.report import format_table, write_html, write_json, write_junit

    try:
        a = read_log(args.a)
        b = read_log(args.b)
        result = compare_logs(a, b, args.criteria)
    except DyncompInputError as e:
        print(f"dyncomp compare: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        from dyncomp.errors import os_error_line

        print(f"dyncomp compare: error: {os_error_line(e)}", file=sys.stderr)
        return 2
    from dyncomp.results import ResultSet

    rs = ResultSet([result], title=f"dyncomp compare {result.scenario}")
    print(format_table(rs))
    try:
        if args.json:
            write_json(rs, args.json)
        if args.junit:
            write_junit(rs, args.junit)
        if args.html:
            write_html(rs, args.html)
    except OSError as e:
        from dyncomp.errors import os_error_line

        print(f"dyncomp compare: error writing report: {os_error_line(e)}", file=sys.stderr)
        return 2
    return rs.exit_code()


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main_compare(sys.argv[1:]))
