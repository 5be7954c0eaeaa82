"""Reports of a :class:`~dyncomp.results.ResultSet` (or a list of comparisons): terminal
tables, JSON, JUnit XML, HTML with plots. Every file is written atomically; no number (inf,
NaN) and no failed part stops a report from being written."""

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

__all__ = [
    "format_checks",
    "format_pairs",
    "format_problems",
    "format_table",
    "render_terminal",
    "results_to_dict",
    "write_html",
    "write_json",
    "write_junit",
]
