"""Reports of one or many comparisons: terminal table, JSON, JUnit XML, HTML with plots.

``results`` is always a list of :class:`dyncomp.compare.ComparisonResult`; the writers group
them by scenario and put an overview table first. Every file is written atomically.
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from dyncomp.compare.engine import FAIL, INFO, NOT_COMPARABLE, PASS, ComparisonResult
from dyncomp.logio import atomic_write_bytes, atomic_write_text

_SHORT = {PASS: "PASS", FAIL: "FAIL", NOT_COMPARABLE: "N-C", INFO: "info"}


def _num(x: float | None) -> str:
    if x is None:
        return "-"
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    return f"{x:.3e}"


def _rows(r: ComparisonResult) -> list[list[str]]:
    rows = []
    for c in r.results:
        tol = "-" if c.tolerance is None else f"{c.tolerance:g}"
        rows.append(
            [
                c.id,
                f"{_num(c.value)} {c.unit}" if c.value is not None else "-",
                "-" if c.t_of_max_s is None else f"{c.t_of_max_s:g}",
                f"{tol} {c.unit}" if c.tolerance is not None else "-",
                _num(c.margin) if c.margin is not None else "-",
                _SHORT[c.status] + ("" if c.criterion.kind == "pass" else " (info)")
                if c.status != INFO
                else "info",
                c.reason,
            ]
        )
    return rows


def format_table(results: Sequence[ComparisonResult]) -> str:
    """Plain-text aligned table: value, time of max, tolerance, margin, PASS/FAIL/N-C."""
    out = []
    head = ["criterion", "max diff", "t of max [s]", "tolerance", "margin", "status", "note"]
    for r in results:
        out.append(f"== {r.scenario} [{r.criteria_set}: {r.title}]  A: {r.label_a}  B: {r.label_b}")
        al = r.alignment
        out.append(
            f"   alignment: {al.get('method')} ({al.get('n_common', 0)} common rows"
            + (f", {al['interpolated']} interpolated" if al.get("interpolated") else "")
            + ")"
        )
        for n in r.notes:
            out.append(f"   note: {n}")
        rows = [head, *_rows(r)]
        w = [max(len(row[j]) for row in rows) for j in range(len(head))]
        for i, row in enumerate(rows):
            out.append("   " + "  ".join(cell.ljust(w[j]) for j, cell in enumerate(row)).rstrip())
            if i == 0:
                out.append("   " + "  ".join("-" * x for x in w))
        out.append("   " + r.summary_line())
    if len(results) > 1:
        n_pass = sum(r.status == "PASS" for r in results)
        out.append(f"== overall: {n_pass}/{len(results)} comparisons passed")
    return "\n".join(out)


#: the name the suite uses
render_terminal = format_table


def _check_row(c) -> list[str]:
    def val(x):
        return "-" if x is None else f"{x:.6g}"

    tol = "-" if c.tolerance is None else f"{c.tolerance:.3g} {c.unit}"
    err = "-" if c.error is None else f"{c.error:.3e}"
    return [
        c.id,
        c.scenario,
        c.federate,
        f"{val(c.value)} {c.unit}",
        val(c.expected),
        err,
        tol,
        c.status,
    ]


_CHECK_HEAD = [
    "check",
    "scenario",
    "federate",
    "value",
    "expected",
    "|error|",
    "tolerance",
    "status",
]


def format_checks(checks: Sequence) -> str:
    """Plain-text table of analytic checks (:class:`dyncomp.analytic.checks.CheckResult`)."""
    if not checks:
        return "== analytic checks: none of the scenarios run has one"
    rows = [_CHECK_HEAD, *(_check_row(c) for c in checks)]
    w = [max(len(row[j]) for row in rows) for j in range(len(_CHECK_HEAD))]
    out = ["== analytic checks (CRITERIA.md, analytic references)"]
    for i, row in enumerate(rows):
        out.append("   " + "  ".join(cell.ljust(w[j]) for j, cell in enumerate(row)).rstrip())
        if i == 0:
            out.append("   " + "  ".join("-" * x for x in w))
    n_pass = sum(c.status == PASS for c in checks)
    n_fail = sum(c.status == FAIL for c in checks)
    n_info = sum(c.status == INFO for c in checks)
    out.append(f"== analytic checks: {n_pass} passed, {n_fail} failed, {n_info} informational")
    return "\n".join(out)


# ------------------------------------------------------------------------------ JSON


def results_to_dict(
    results: Sequence[ComparisonResult],
    checks: Sequence | None = None,
    not_run: Sequence[tuple[str, str]] | None = None,
) -> dict:
    """The JSON document; with ``checks`` (analytic checks) also an ``analytic_checks`` list,
    and ``passed`` then requires every pass check to pass too."""
    by = _grouped(results)
    doc = {
        "overview": [
            {"scenario": r.scenario, "criteria_set": r.criteria_set, "status": r.status}
            for r in results
        ],
        "passed": all(r.passed for r in results),
        "scenarios": {sc: [r.to_dict() for r in rs] for sc, rs in by.items()},
    }
    if checks is not None:
        doc["analytic_checks"] = [c.to_dict() for c in checks]
        doc["analytic_checks_passed"] = all(c.passed for c in checks)
        doc["passed"] = doc["passed"] and doc["analytic_checks_passed"]
    if not_run:
        doc["not_run"] = [{"scenario": sid, "reason": why} for sid, why in not_run]
    return doc


def write_json(
    results: Sequence[ComparisonResult],
    path: str | Path,
    checks: Sequence | None = None,
    not_run: Sequence[tuple[str, str]] | None = None,
) -> None:
    """All results (with difference series), the analytic checks and the scenarios that were
    not run (with the reason) as one JSON document; atomic."""
    doc = results_to_dict(results, checks, not_run)
    atomic_write_text(path, json.dumps(doc, indent=1, allow_nan=False))


# ------------------------------------------------------------------------------ JUnit


def _junit_suite(
    root: ET.Element, name: str, *, tests: int, failures: int, errors: int, skipped: int
) -> ET.Element:
    """A <testsuite> element with its counts."""
    return ET.SubElement(
        root,
        "testsuite",
        name=name,
        tests=str(tests),
        failures=str(failures),
        errors=str(errors),
        skipped=str(skipped),
    )


def _junit_failure(tc: ET.Element, description: str, msg: str) -> None:
    """A tolerance <failure> of a testcase: `msg` as its message, with `description` as text."""
    ET.SubElement(tc, "failure", message=msg, type="tolerance").text = f"{description}: {msg}"


def _junit_checks(root: ET.Element, checks: Sequence) -> None:
    suite = _junit_suite(
        root,
        "analytic checks",
        tests=len(checks),
        failures=sum(c.status == FAIL for c in checks),
        errors=0,
        skipped=sum(c.status == INFO for c in checks),
    )
    for c in checks:
        tc = ET.SubElement(suite, "testcase", classname=f"{c.scenario}.{c.federate}", name=c.id)
        msg = (
            f"value {c.value} {c.unit}; expected {c.expected}; |error| {c.error}; tolerance "
            f"{c.tolerance}"
        )
        if c.status == FAIL:
            _junit_failure(tc, c.description, msg)
        elif c.status == INFO:
            ET.SubElement(tc, "skipped", message=f"informational: {msg}")
        ET.SubElement(tc, "system-out").text = f"{c.description}: {msg}"


def write_junit(
    results: Sequence[ComparisonResult], path: str | Path, checks: Sequence | None = None
) -> None:
    """One testsuite per comparison, one testcase per criterion; failures and skipped
    (not comparable / informational) elements carry the numbers; the analytic checks, when
    given, are one more testsuite "analytic checks"; atomic."""
    root = ET.Element("testsuites", name="dyncomp")
    for r in results:
        fails = sum(c.status == FAIL for c in r.results)
        skips = sum(c.status in (NOT_COMPARABLE, INFO) for c in r.results)
        errs = sum(c.status == NOT_COMPARABLE and c.criterion.kind == "pass" for c in r.results)
        suite = _junit_suite(
            root,
            f"{r.scenario} [{r.criteria_set}] {r.label_a} vs {r.label_b}",
            tests=len(r.results),
            failures=fails,
            errors=errs,
            skipped=skips - errs,
        )
        for c in r.results:
            tc = ET.SubElement(
                suite, "testcase", classname=f"{r.scenario}.{r.criteria_set}", name=c.id
            )
            msg = (
                f"max {_num(c.value)} {c.unit} at t = {c.t_of_max_s} s; tolerance "
                f"{c.tolerance} {c.unit}; margin {_num(c.margin)}"
            )
            if c.status == FAIL:
                _junit_failure(tc, c.description, msg)
            elif c.status == NOT_COMPARABLE and c.criterion.kind == "pass":
                ET.SubElement(
                    tc, "error", message=f"not comparable: {c.reason}", type="NC"
                ).text = (
                    f"{c.description}: not comparable ({c.reason}); the comparison is incomplete"
                )
            elif c.status == NOT_COMPARABLE:
                ET.SubElement(tc, "skipped", message=f"not comparable (info): {c.reason}")
            elif c.status == INFO:
                ET.SubElement(tc, "skipped", message=f"informational: {msg}")
            ET.SubElement(tc, "system-out").text = msg
    if checks:
        _junit_checks(root, checks)
    data = ET.tostring(root, encoding="utf-8", xml_declaration=True)
    atomic_write_bytes(path, data)


# ------------------------------------------------------------------------------ HTML


def _grouped(results: Sequence[ComparisonResult]) -> dict[str, list[ComparisonResult]]:
    by: dict[str, list[ComparisonResult]] = {}
    for r in results:
        by.setdefault(r.scenario, []).append(r)
    return by


def _finished_png(fig, ax) -> bytes:
    """Grid, legend and tight layout on a one-axes figure; its PNG bytes; the figure closed."""
    import matplotlib.pyplot as plt

    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()


def _plot_png(c, title: str) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 2.8), dpi=80)
    t = c.times_s
    y = c.series
    per_axis = c.details.get("per_axis_series_rad")
    scale = {"deg": math.pi / 180.0}.get(c.unit, 1.0)
    # break the line across gaps in the log (e.g. JEOD's windows of rows)
    brk = np.flatnonzero(np.diff(t) > 1.5 * np.median(np.diff(t))) + 1 if t.size > 2 else []
    tp = np.insert(t, brk, np.nan)
    if per_axis:
        for name, s in per_axis.items():
            sp = np.insert(np.asarray(s, dtype=float) / scale, brk, np.nan)
            ax.plot(tp, sp, ".-", ms=3, lw=0.8, label=name)
    else:
        ax.plot(tp, np.insert(y, brk, np.nan), ".-", ms=3, lw=0.8, label="|A - B|")
    if c.tolerance is not None:
        ax.axhline(c.tolerance, color="r", ls="--", lw=1, label=f"tolerance {c.tolerance:g}")
    pos = y[np.isfinite(y) & (y > 0)]
    if pos.size and (c.tolerance is None or c.tolerance > 0):
        lo = min(pos.min(), c.tolerance or pos.min())
        hi = max(pos.max(), c.tolerance or pos.max())
        if hi / lo > 50:
            ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.set_ylabel(f"difference [{c.unit}]")
    ax.set_title(title, fontsize=9)
    return _finished_png(fig, ax)


_CSS = """body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse;margin:.5em 0}
td,th{border:1px solid #bbb;padding:2px 8px;font-size:90%;text-align:left}
.PASS{background:#d8f5d8}.FAIL{background:#f8d0d0}.NOT_COMPARABLE,.INCOMPLETE{background:#f8ecc0}
.INFO{background:#eef}"""


def _libration_png(c) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 2.8), dpi=80)
    for name, y in (c.series or {}).items():
        ax.plot(c.times_s, y, ".-", ms=2, lw=0.8, label=name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("angle [deg]")
    ax.set_title(f"{c.scenario} ({c.federate}): libration in LVLH", fontsize=9)
    return _finished_png(fig, ax)


#: TC10 table rows: (label, unit, measured key, pendulum key, integration key, linear keys)
_TC10_ROWS = (
    (
        "pitch period",
        "s",
        "pitch_period_measured_s",
        "pitch_period_pendulum_s",
        "pitch_period_exact_integration_s",
        ("pitch_period_linear_s",),
    ),
    (
        "pitch amplitude",
        "deg",
        "pitch_amplitude_measured_deg",
        "pitch_amplitude_pendulum_deg",
        "pitch_amplitude_exact_integration_deg",
        ("pitch_amplitude_linear_deg",),
    ),
    (
        "out-of-plane period",
        "s",
        "oop_period_measured_s",
        None,
        "oop_period_exact_integration_s",
        ("oop_period_linear_coupled_s", "oop_period_linear_uncoupled_s"),
    ),
    (
        "out-of-plane amplitude",
        "deg",
        "oop_amplitude_measured_deg",
        None,
        "oop_amplitude_exact_integration_deg",
        ("oop_amplitude_linear_coupled_deg", "oop_amplitude_linear_deg"),
    ),
)


def _checks_html(checks: Sequence) -> list[str]:
    e = html.escape
    parts = ["<h2 id='analytic-checks'>Analytic checks</h2>"]
    if not checks:
        return [*parts, "<p>None of the scenarios run has an analytic check.</p>"]
    n_fail = sum(c.status == FAIL for c in checks)
    parts.append(
        f"<p>{sum(c.status == PASS for c in checks)} passed, {n_fail} failed, "
        f"{sum(c.status == INFO for c in checks)} informational (CRITERIA.md, analytic "
        "references; docs/models/analytic_checks.md)</p>"
        "<table><tr>" + "".join(f"<th>{h}</th>" for h in _CHECK_HEAD) + "<th>description</th></tr>"
    )
    for c in checks:
        parts.append(
            f"<tr class='{c.status}'>"
            + "".join(f"<td>{e(x)}</td>" for x in _check_row(c))
            + f"<td>{e(c.description)}</td></tr>"
        )
    parts.append("</table>")
    tc10 = [c for c in checks if c.id == "TC10.pitch_period"]
    if tc10:
        parts.append(
            "<h3>TC10 gravity-gradient libration: measured vs exact vs linear</h3>"
            "<p>exact: the nonlinear pendulum (elliptic integral) for the pitch, an independent "
            "scipy integration of orbit and rigid body for both angles (same estimator as the "
            "log); linear: T/sqrt(3k) for the pitch, T/sqrt(1+3k) (roll-yaw coupled) and "
            "T/(2 sqrt k) (the paper's) for the out-of-plane period, the roll-yaw coupled "
            "amplitude and the initial offset (the paper's) for its amplitude.</p>"
            "<table><tr><th>scenario</th><th>federate</th><th>quantity</th><th>measured</th>"
            "<th>exact: pendulum</th><th>exact: integration</th><th>linear</th></tr>"
        )
        for c in tc10:
            d = c.details
            for label, unit, km, kp, ki, kl in _TC10_ROWS:
                lin = " / ".join(f"{d[k]:.5g}" for k in kl)
                pend = f"{d[kp]:.6g}" if kp else "-"
                parts.append(
                    f"<tr><td>{e(c.scenario)}</td><td>{e(c.federate)}</td><td>{label} [{unit}]"
                    f"</td><td>{d[km]:.6g}</td><td>{pend}</td><td>{d[ki]:.6g}</td>"
                    f"<td>{lin}</td></tr>"
                )
        parts.append("</table>")
        plotted = set()
        for c in tc10:
            if c.scenario in plotted or c.times_s is None or not c.series:
                continue
            plotted.add(c.scenario)
            b64 = base64.b64encode(_libration_png(c)).decode("ascii")
            parts.append(
                f"<h4>{e(c.scenario)}: pitch and out-of-plane angles ({e(c.federate)})</h4>"
                f"<img alt='libration {e(c.scenario)}' src='data:image/png;base64,{b64}'>"
            )
    return parts


def write_html(
    results: Sequence[ComparisonResult],
    path: str | Path,
    title: str = "dyncomp report",
    checks: Sequence | None = None,
    not_run: Sequence[tuple[str, str]] | None = None,
) -> None:
    """Overview table, the analytic checks (when given: table, TC10 libration table and
    plots), then per scenario and comparison a summary table and, per criterion with a time
    series, a plot of the difference with the tolerance line (PNG, base64)."""
    e = html.escape
    parts = [
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title>"
        f"<style>{_CSS}</style></head><body><h1>{e(title)}</h1>",
        "<h2>Overview</h2><table><tr><th>scenario</th><th>criteria</th><th>A</th><th>B</th>"
        "<th>status</th><th>summary</th></tr>",
    ]
    for r in results:
        parts.append(
            f"<tr class='{r.status}'><td>{e(r.scenario)}</td><td>{e(r.criteria_set)}</td>"
            f"<td>{e(r.label_a)}</td><td>{e(r.label_b)}</td><td>{r.status}</td>"
            f"<td>{e(r.summary_line())}</td></tr>"
        )
    parts.append("</table>")
    if not_run:
        parts.append("<h2>Not run</h2><table><tr><th>scenario</th><th>reason</th></tr>")
        parts += [
            f"<tr class='FAIL'><td>{e(sid)}</td><td>{e(why)}</td></tr>" for sid, why in not_run
        ]
        parts.append("</table>")
    if checks is not None:
        parts += _checks_html(checks)
    for sc, rs in _grouped(results).items():
        parts.append(f"<h2>{e(sc)}</h2>")
        for k, r in enumerate(rs):
            parts.append(
                f"<h3>{e(r.criteria_set)}: {e(r.title)} — {e(r.label_a)} vs {e(r.label_b)}</h3>"
                f"<p>status <b>{r.status}</b>; alignment {e(str(r.alignment.get('method')))} "
                f"({r.alignment.get('n_common', 0)} common rows)</p>"
            )
            for n in r.notes:
                parts.append(f"<p>note: {e(n)}</p>")
            parts.append(
                "<table><tr><th>criterion</th><th>max diff</th><th>t of max [s]</th>"
                "<th>tolerance</th><th>margin</th><th>status</th><th>note</th></tr>"
            )
            for c, row in zip(r.results, _rows(r), strict=True):
                parts.append(
                    f"<tr class='{c.status}'>" + "".join(f"<td>{e(x)}</td>" for x in row) + "</tr>"
                )
            parts.append("</table>")
            for c in r.results:
                if c.times_s.size == 0:
                    continue
                png = _plot_png(c, f"{r.scenario} {c.id}: {c.description}")
                b64 = base64.b64encode(png).decode("ascii")
                parts.append(
                    f"<h4 id='{e(sc)}-{k}-{e(c.id)}'>{e(c.id)} — {e(c.description)}</h4>"
                    f"<p>max {_num(c.value)} {e(c.unit)} at t = {c.t_of_max_s} s; tolerance "
                    f"{c.tolerance if c.tolerance is not None else '-'} {e(c.unit)}; margin "
                    f"{_num(c.margin)}; {c.status}</p>"
                    f"<img alt='{e(c.id)}' src='data:image/png;base64,{b64}'>"
                )
    parts.append("</body></html>")
    atomic_write_text(path, "\n".join(parts))


__all__ = [
    "format_checks",
    "format_table",
    "render_terminal",
    "results_to_dict",
    "write_html",
    "write_json",
    "write_junit",
]
