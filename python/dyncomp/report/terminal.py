"""The terminal report of a :class:`~dyncomp.results.ResultSet`: aligned plain-text tables."""

from __future__ import annotations

from collections.abc import Sequence

from dyncomp.report.details import cause_lines, rnp_text
from dyncomp.results import (
    Comparison,
    Finding,
    ResultSet,
    Verdict,
    format_number,
    worst_margin,
)

_SHORT = {
    Verdict.PASS: "PASS",
    Verdict.FAIL: "FAIL",
    Verdict.NOT_COMPARABLE: "N-C",
    Verdict.INFO: "info",
    Verdict.INCOMPLETE: "INCOMPLETE",
}

#: the columns of a comparison's table
TABLE_HEAD = ["criterion", "max diff", "t of max [s]", "tolerance", "margin", "status", "note"]

#: the columns of the analytic checks' table
CHECK_HEAD = [
    "check",
    "scenario",
    "federate",
    "value",
    "expected",
    "|error|",
    "tolerance",
    "status",
]


def g(x: float | None) -> str:
    """A number in %g ("-" when absent; inf and nan as such)."""
    return format_number(x, "g")


def status_cell(f: Finding) -> str:
    """PASS / FAIL / N-C, "(info)" after an informational item's N-C, "info"."""
    if f.verdict == Verdict.INFO:
        return "info"
    return _SHORT[f.verdict] + ("" if f.binding else " (info)")


def criterion_row(f: Finding) -> list[str]:
    """A criterion's cells under :data:`TABLE_HEAD`."""
    return [
        f.id,
        f"{format_number(f.value)} {f.unit}" if f.value is not None else "-",
        g(f.t_of_max_s),
        f"{g(f.tolerance)} {f.unit}" if f.tolerance is not None else "-",
        format_number(f.margin),
        status_cell(f),
        f.reason,
    ]


def check_row(c: Finding) -> list[str]:
    """An analytic check's cells under :data:`CHECK_HEAD`."""
    tol = "-" if c.tolerance is None else f"{format_number(c.tolerance, '.3g')} {c.unit}"
    return [
        c.id,
        c.scenario,
        c.federate,
        f"{format_number(c.value, '.6g')} {c.unit}",
        format_number(c.expected, ".6g"),
        format_number(c.error),
        tol,
        c.verdict.value,
    ]


def _table(head: list[str], rows: list[list[str]], indent: str = "   ") -> list[str]:
    allrows = [head, *rows]
    w = [max(len(row[j]) for row in allrows) for j in range(len(head))]
    out = []
    for i, row in enumerate(allrows):
        out.append(indent + "  ".join(cell.ljust(w[j]) for j, cell in enumerate(row)).rstrip())
        if i == 0:
            out.append(indent + "  ".join("-" * x for x in w))
    return out


def format_comparison(r: Comparison) -> list[str]:
    out = [f"== {r.scenario} [{r.criteria_set}: {r.title}]  A: {r.label_a}  B: {r.label_b}"]
    al = r.alignment
    out.append(
        f"   alignment: {al.get('method')} ({al.get('n_common', 0)} common rows"
        + (f", {al['interpolated']} interpolated" if al.get("interpolated") else "")
        + ")"
    )
    out += [f"   note: {n}" for n in r.notes]
    out += _table(TABLE_HEAD, [criterion_row(f) for f in r.findings])
    out += [f"   {f.id} by matrix: {rnp_text(f)}" for f in r.findings if rnp_text(f)]
    out.append("   " + r.summary_line())
    out += [f"   {line}" for line in cause_lines(r)]
    return out


def format_table(results: ResultSet | Sequence[Comparison]) -> str:
    """The comparisons: per comparison the alignment, the notes and a table of value, time of
    max, tolerance, margin and PASS / FAIL / N-C / info with the reason."""
    rs = ResultSet.of(results)
    out: list[str] = []
    for r in rs.comparisons:
        out += format_comparison(r)
    if len(rs.comparisons) > 1:
        n_pass = sum(r.passed for r in rs.comparisons)
        out.append(f"== overall: {n_pass}/{len(rs.comparisons)} comparisons passed")
    return "\n".join(out)


def format_checks(results: ResultSet | Sequence[Finding]) -> str:
    """The analytic checks as a table, with the counts."""
    checks = (results.checks or []) if isinstance(results, ResultSet) else list(results)
    if not checks:
        return "== analytic checks: none of the scenarios run has one"
    out = ["== analytic checks (CRITERIA.md, analytic references)"]
    out += _table(CHECK_HEAD, [check_row(c) for c in checks])
    n_pass = sum(c.verdict == Verdict.PASS for c in checks)
    n_fail = sum(c.verdict == Verdict.FAIL for c in checks)
    n_info = sum(c.verdict == Verdict.INFO for c in checks)
    out.append(f"== analytic checks: {n_pass} passed, {n_fail} failed, {n_info} informational")
    return "\n".join(out)


def pair_cell(c: Comparison | None) -> str:
    """A comparison in one cell: verdict and the smallest margin of its pass criteria."""
    if c is None:
        return "-"
    m = worst_margin(c.findings)
    return str(c.verdict) + ("" if m is None else f" (margin {format_number(m, '.2g')})")


def format_pairs(rs: ResultSet) -> str:
    """Every federate pair of every scenario side by side (the peers', e.g. JEOD's, among
    them): verdict and the smallest margin."""
    cols, rows = rs.pair_matrix()
    if not rows:
        return "== pairs: no comparison"
    body = [[sc, *(pair_cell(by.get(k)) for k in cols)] for sc, by in rows]
    return "\n".join(["== pairs (verdict, smallest margin)", *_table(["scenario", *cols], body)])


def matrix_cell(cell: dict | None) -> str:
    """A matrix cell: the maximum difference and the margin ("-": not compared)."""
    if cell is None:
        return "-"
    v = format_number(cell.get("value"), ".2e")
    m = format_number(cell.get("margin"), ".2g")
    flag = {"FAIL": " FAIL", "NOT_COMPARABLE": " N-C"}.get(cell.get("verdict", ""), "")
    return f"{v} (m {m}){flag}"


def has_matrix(rs: ResultSet) -> bool:
    """A scenario with three or more federates, or a federate that did not run one."""
    from dyncomp.matrix import wants_matrix

    return wants_matrix(rs)


def format_matrix(rs: ResultSet) -> str:
    """Per scenario and criterion the federate x federate table of the maximum difference and
    the margin (m); the federates that did not run the scenario, with the reason."""
    from dyncomp.matrix import matrix_doc

    out = []
    for sc, m in matrix_doc(rs)["scenarios"].items():
        feds = m["federates"]
        out.append(f"== matrix {sc}: {len(feds)} federates")
        out += [f"   {fed}: not run: {why}" for fed, why in m["refused"].items()]
        for cid, ent in m["criteria"].items():
            tol = g(ent["tolerance"]) + f" {ent['unit']}" if ent["tolerance"] is not None else "-"
            out.append(f"   {cid} [{ent['unit']}] (tolerance {tol}): max difference (margin)")
            rows = [
                [fed, *(matrix_cell(c) if i != j else "" for j, c in enumerate(row))]
                for i, (fed, row) in enumerate(zip(feds, ent["cells"], strict=True))
            ]
            out += _table(["", *feds], rows, indent="     ")
            out += [
                f"     {c['a']} vs {c['b']}: "
                + "; ".join(
                    f"{d['matrix']} {format_number(d.get('max'))} ({d.get('element')}, t = "
                    f"{g(d.get('t_s'))} s)"
                    for d in c["rnp"]
                )
                for i, row in enumerate(ent["cells"])
                for j, c in enumerate(row)
                if c and c.get("rnp") and i < j
            ]
    return "\n".join(out)


def format_problems(rs: ResultSet) -> str:
    """The scenarios not run and the parts that failed, one line each."""
    out = [f"NOT RUN: {sid}: {why}" for sid, why in rs.not_run]
    out += [f"FAILED PART: {f.line()}" for f in rs.failures]
    return "\n".join(out)


def render_terminal(results: ResultSet | Sequence[Comparison]) -> str:
    """The whole terminal report: comparisons, analytic checks (when run), the pairs side by
    side, the scenarios not run, the failed parts and the notes."""
    rs = ResultSet.of(results)
    parts = [format_table(rs)]
    if rs.checks is not None:
        parts.append(format_checks(rs))
    if len(rs.comparisons) > 1:
        parts.append(format_pairs(rs))
    if has_matrix(rs):
        parts.append(format_matrix(rs))
    problems = format_problems(rs)
    if problems:
        parts.append(problems)
    parts += [f"NOTE: {n}" for n in rs.notes]
    return "\n".join(p for p in parts if p)
