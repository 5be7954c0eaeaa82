"""Reports of a :class:`~dyncomp.results.ResultSet` (or a list of comparisons): terminal
tables, JSON, JUnit XML, HTML with plots. Every file is written atomically; no number (inf,
NaN) and no failed part stops a report from being written."""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING, Any

from dyncomp.report.html import write_html
from dyncomp.report.jsonfile import results_to_dict, write_json
from dyncomp.report.junit import write_junit
from dyncomp.report.terminal import (
    format_checks,
    format_pairs,
    format_problems,
    format_table,
    render_terminal,
)

if TYPE_CHECKING:
    from dyncomp.results import ResultSet

__all__ = [
    "format_checks",
    "format_pairs",
    "format_problems",
    "format_table",
    "render_terminal",
    "report_all",
    "results_to_dict",
    "write_html",
    "write_json",
    "write_junit",
]


def report_all(rs: ResultSet, args: Any, prog: str, text: str | None = None) -> int:
    """The terminal report (``text``, or the whole :func:`render_terminal`), then the files
    asked for (--json, --junit, --html); the exit code of the result set (2 when a report
    cannot be written)."""
    print(render_terminal(rs) if text is None else text)
    try:
        if args.json:
            write_json(rs, args.json)
        if args.junit:
            write_junit(rs, args.junit)
        if args.html:
            write_html(rs, args.html)
    except OSError as e:
        from dyncomp.errors import os_error_line

        print(f"{prog}: error writing report: {os_error_line(e)}", file=sys.stderr)
        return 2
    return rs.exit_code()
