"""The HTML report of a :class:`~dyncomp.results.ResultSet`: overview, the pairs side by side,
the scenarios not run and the failed parts, the analytic checks (with the TC10 libration table
and plots), then per scenario and comparison a table and a plot per criterion with a time
series. A plot that cannot be drawn is replaced by a line saying why; inf and NaN are shown
as such."""

from __future__ import annotations

import base64
import html
import io
import math
import warnings
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from dyncomp.logio import atomic_write_text
from dyncomp.report.details import cause_lines, rnp_text
from dyncomp.report.terminal import (
    CHECK_HEAD,
    TABLE_HEAD,
    check_row,
    criterion_row,
    g,
    has_matrix,
    pair_cell,
)
from dyncomp.results import Comparison, Finding, ResultSet, Verdict, federate_of, format_number

e = html.escape

_CSS = """body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse;margin:.5em 0}
td,th{border:1px solid #bbb;padding:2px 8px;font-size:90%;text-align:left}
.PASS{background:#d8f5d8}.FAIL{background:#f8d0d0}.NOT_COMPARABLE,.INCOMPLETE{background:#f8ecc0}
.INFO{background:#eef}
table.heat td{text-align:center;min-width:7em}table.heat td a{color:#000;text-decoration:none}
table.heat td.diag{background:#eee}.causes{background:#fff4e0;border-left:4px solid #e80;
padding:.3em .8em}"""


def _floats(v) -> np.ndarray:
    """An array of floats from numbers, numpy arrays or JSON lists ("inf", "nan", None)."""
    if v is None:
        return np.empty(0)
    return np.asarray(
        [math.nan if a is None else float(a) for a in np.ravel(np.asarray(v, object))]
    )


def _finished_png(fig, ax) -> bytes:
    """Grid, legend and tight layout on a one-axes figure; its PNG bytes; the figure closed."""
    import matplotlib.pyplot as plt

    try:
        with warnings.catch_warnings():
            # a character of a label that the font lacks is drawn as a box, not a warning
            warnings.filterwarnings("ignore", "Glyph .* missing from font", UserWarning)
            ax.grid(True, alpha=0.3)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=7, loc="best")
            fig.tight_layout()
            buf = io.BytesIO()
            fig.savefig(buf, format="png")
        return buf.getvalue()
    finally:
        plt.close(fig)


def _plain(text: str) -> str:
    """Text for a plot label, drawn as it is (a "$" would start matplotlib's mathtext)."""
    return str(text).replace("$", r"\$")


def _axes():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt.subplots(figsize=(7.0, 2.8), dpi=80)


def _with_breaks(t: np.ndarray, ys: list[np.ndarray]) -> tuple[np.ndarray, list[np.ndarray]]:
    """Break the lines across gaps in the log (e.g. JEOD's windows of rows)."""
    if t.size <= 2:
        return t, ys
    d = np.diff(t)
    brk = np.flatnonzero(d > 1.5 * np.median(d)) + 1
    return np.insert(t, brk, np.nan), [np.insert(y, brk, np.nan) for y in ys]


#: the values a plot draws as points: beyond them (inf, 1e300) a value is a marker at the top
_PLOT_MAX = 1e150
#: the times a plot draws [s] (a log spans hours; a time beyond this is not drawn)
_PLOT_T_MAX = 1e12


def _drawable(v: np.ndarray, limit: float = _PLOT_MAX) -> np.ndarray:
    return np.isfinite(v) & (np.abs(v) <= limit) & ((v == 0) | (np.abs(v) >= 1 / limit))


def _plot_png(c: Finding, title: str) -> bytes:
    """The difference over time with the tolerance line; values beyond the plot's range (an
    overflow to inf, 1e306) as red crosses at the top, NaN rows (no data) left out."""
    fig, ax = _axes()
    t = _floats(c.times_s)
    y = _floats(c.series)
    n = min(t.size, y.size)
    t, y = t[:n], y[:n]
    per_axis = c.details.get("per_axis_series_rad")
    scale = {"deg": math.pi / 180.0}.get(c.unit, 1.0)
    curves = (
        {k: _floats(s)[:n] / scale for k, s in per_axis.items()}
        if isinstance(per_axis, dict) and per_axis
        else {"|A - B|": y}
    )
    curves = {k: v for k, v in curves.items() if v.size == n}
    ok = _drawable(t, _PLOT_T_MAX)
    tt, ys = _with_breaks(t[ok], [np.where(_drawable(v), v, np.nan)[ok] for v in curves.values()])
    for name, yy in zip(curves, ys, strict=True):
        ax.plot(tt, yy, ".-", ms=3, lw=0.8, label=_plain(name))
    tol = c.tolerance
    draw_tol = tol is not None and bool(_drawable(np.array([tol]))[0])
    if draw_tol:
        ax.axhline(tol, color="r", ls="--", lw=1, label=f"tolerance {tol:g}")
    fin = y[_drawable(y)]
    beyond = ok & ~np.isnan(y) & ~_drawable(y)
    if beyond.any():
        top = max([*np.abs(fin).tolist(), abs(tol) if draw_tol else 0.0, 1.0])
        ax.plot(
            t[beyond], np.full(int(beyond.sum()), top), "rx", ms=6, label="beyond the plot (inf)"
        )
    pos = fin[fin > 0]
    if pos.size and (not draw_tol or tol > 0):
        lo = min(pos.min(), tol if draw_tol else pos.min())
        hi = max(pos.max(), tol if draw_tol else pos.max())
        if hi / lo > 50:
            ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.set_ylabel(_plain(f"difference [{c.unit}]"))
    ax.set_title(_plain(title), fontsize=9)
    return _finished_png(fig, ax)


def _libration_png(c: Finding) -> bytes:
    fig, ax = _axes()
    t = _floats(c.times_s)
    t = np.where(_drawable(t, _PLOT_T_MAX), t, np.nan)
    for name, y in c.traces.items():
        y = _floats(y)
        if y.size == t.size:
            ax.plot(t, np.where(_drawable(y), y, np.nan), ".-", ms=2, lw=0.8, label=_plain(name))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("angle [deg]")
    ax.set_title(_plain(f"{c.scenario} ({c.federate}): libration in LVLH"), fontsize=9)
    return _finished_png(fig, ax)


def _img(alt: str, make) -> str:
    """An embedded PNG, or a line saying why the plot could not be drawn."""
    try:
        # values near the float limits overflow in the axis arithmetic: drawn, not warned
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            png = make()
        b64 = base64.b64encode(png).decode("ascii")
    except Exception as exc:  # a plot must never cost the report
        return f"<p class='FAIL'>plot {e(alt)} could not be drawn: {e(type(exc).__name__)}: {e(str(exc))}</p>"
    return f"<img alt='{e(alt)}' src='data:image/png;base64,{b64}'>"


def _table(head: Sequence[str], rows: list[tuple[str, list[str]]], extra: str = "") -> list[str]:
    out = ["<table><tr>" + "".join(f"<th>{e(h)}</th>" for h in head) + extra + "</tr>"]
    out += [
        f"<tr class='{e(cls)}'>" + "".join(f"<td>{e(x)}</td>" for x in r) + "</tr>"
        for cls, r in rows
    ]
    out.append("</table>")
    return out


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


def _d(details: dict, key: str | None, fmt: str) -> str:
    v = details.get(key) if key else None
    return "-" if v is None else format_number(float(v), fmt)


def _tc10_html(checks: Sequence[Finding]) -> list[str]:
    tc10 = [c for c in checks if c.id == "TC10.pitch_period"]
    if not tc10:
        return []
    parts = [
        "<h3>TC10 gravity-gradient libration: measured vs exact vs linear</h3>"
        "<p>exact: the nonlinear pendulum (elliptic integral) for the pitch, an independent "
        "scipy integration of orbit and rigid body for both angles (same estimator as the "
        "log); linear: T/sqrt(3k) for the pitch, T/sqrt(1+3k) (roll-yaw coupled) and "
        "T/(2 sqrt k) (the paper's) for the out-of-plane period, the roll-yaw coupled "
        "amplitude and the initial offset (the paper's) for its amplitude.</p>"
        "<table><tr><th>scenario</th><th>federate</th><th>quantity</th><th>measured</th>"
        "<th>exact: pendulum</th><th>exact: integration</th><th>linear</th></tr>"
    ]
    for c in tc10:
        d = c.details
        for label, unit, km, kp, ki, kl in _TC10_ROWS:
            lin = " / ".join(_d(d, k, ".5g") for k in kl)
            parts.append(
                f"<tr><td>{e(c.scenario)}</td><td>{e(c.federate)}</td><td>{label} [{unit}]"
                f"</td><td>{_d(d, km, '.6g')}</td><td>{_d(d, kp, '.6g')}</td>"
                f"<td>{_d(d, ki, '.6g')}</td><td>{lin}</td></tr>"
            )
    parts.append("</table>")
    plotted = set()
    for c in tc10:
        if c.scenario in plotted or c.times_s.size == 0 or not c.traces:
            continue
        plotted.add(c.scenario)
        parts.append(
            f"<h4>{e(c.scenario)}: pitch and out-of-plane angles ({e(c.federate)})</h4>"
            + _img(f"libration {c.scenario}", lambda c=c: _libration_png(c))
        )
    return parts


def _checks_html(checks: Sequence[Finding]) -> list[str]:
    parts = ["<h2 id='analytic-checks'>Analytic checks</h2>"]
    if not checks:
        return [*parts, "<p>None of the scenarios run has an analytic check.</p>"]
    n = {v: sum(c.verdict == v for c in checks) for v in (Verdict.PASS, Verdict.FAIL, Verdict.INFO)}
    parts.append(
        f"<p>{n[Verdict.PASS]} passed, {n[Verdict.FAIL]} failed, {n[Verdict.INFO]} "
        "informational (CRITERIA.md, analytic references; docs/models/analytic_checks.md)</p>"
    )
    rows = [(c.verdict.value, [*check_row(c), c.description]) for c in checks]
    parts += _table([*CHECK_HEAD, "description"], rows)
    return parts + _tc10_html(checks)


def _pairs_html(rs: ResultSet) -> list[str]:
    cols, rows = rs.pair_matrix()
    if not rows:
        return []
    out = [
        "<h2 id='pairs'>Pairs side by side</h2><p>Every federate pair of every scenario "
        "(verdict, smallest margin of its pass criteria); imported peers' logs (e.g. JEOD's "
        "rows) beside dyncomp's own federates.</p><table><tr><th>scenario</th>"
        + "".join(f"<th>{e(k)}</th>" for k in cols)
        + "</tr>"
    ]
    for sc, by in rows:
        cells = "".join(
            f"<td class='{by[k].verdict.value}'>{e(pair_cell(by[k]))}</td>"
            if k in by
            else "<td>-</td>"
            for k in cols
        )
        out.append(f"<tr><td>{e(sc)}</td>{cells}</tr>")
    out.append("</table>")
    return out


def _problems_html(rs: ResultSet) -> list[str]:
    out = []
    if rs.not_run:
        out.append("<h2 id='not-run'>Not run</h2>")
        out += _table(["scenario", "reason"], [("FAIL", [s, why]) for s, why in rs.not_run])
    if rs.failures:
        out.append(
            "<h2 id='failed-parts'>Failed parts</h2><p>Parts of the run that could not be "
            "done; everything else is reported as usual.</p>"
        )
        rows = [
            (
                "FAIL",
                [f.stage, f.subject, "bad input" if f.exit_code == 2 else "failure", f.message],
            )
            for f in rs.failures
        ]
        out += _table(["stage", "part", "kind", "message"], rows)
    return out


def _heat_colour(cell: dict) -> str:
    """A cell's colour from its margin (tolerance / difference): red below 1 (a FAIL),
    orange to green from 1 to 1e6 on a log scale; grey when there is no margin."""
    m = cell.get("margin")
    if cell.get("verdict") == "NOT_COMPARABLE":
        return "#f8ecc0"
    if not isinstance(m, (int, float)):
        m = math.inf if m == "inf" else None
    if m is None or (isinstance(m, float) and math.isnan(m)):
        return "#e4e4f4"
    if m < 1:
        return "#f08080"
    x = min(math.log10(m), 6.0) / 6.0 if math.isfinite(m) else 1.0
    # orange (255, 190, 90) at margin 1 to green (120, 210, 120) at 1e6 and beyond
    r, g_, b = (round(255 + (120 - 255) * x), round(190 + (210 - 190) * x), round(90 + 30 * x))
    return f"#{r:02x}{g_:02x}{b:02x}"


def _matrix_html(rs: ResultSet) -> list[str]:
    """Per scenario and criterion a heat map: the federates x federates table of the maximum
    difference and the margin, each cell a link to the pair's section (its plots)."""
    from dyncomp.matrix import matrix_doc

    doc = matrix_doc(rs)["scenarios"]
    out = [
        "<h2 id='matrix'>Federate matrix</h2><p>Per scenario and criterion, every pair of "
        "federates: the maximum difference and the margin (tolerance / difference; red: "
        "below 1, a FAIL; orange to green: margin 1 to 10<sup>6</sup>). A cell links to the "
        "pair's section with its plots.</p>"
    ]
    for sc, m in doc.items():
        feds = m["federates"]
        out.append(f"<h3 id='matrix-{e(sc)}'>{e(sc)}</h3>")
        if m["refused"]:
            out.append(
                "<ul>"
                + "".join(
                    f"<li class='NOT_COMPARABLE'><b>{e(f)}</b> did not run {e(sc)}: {e(w)}</li>"
                    for f, w in m["refused"].items()
                )
                + "</ul>"
            )
        for cid, ent in m["criteria"].items():
            tol = "-" if ent["tolerance"] is None else f"{g(ent['tolerance'])} {ent['unit']}"
            out.append(
                f"<h4>{e(sc)} {e(cid)} — {e(ent['description'])} [{e(ent['unit'])}], "
                f"tolerance {e(tol)}{'' if ent['kind'] == 'pass' else ' (informational)'}</h4>"
                "<table class='heat'><tr><th></th>"
                + "".join(f"<th>{e(f)}</th>" for f in feds)
                + "</tr>"
            )
            for i, (fed, row) in enumerate(zip(feds, ent["cells"], strict=True)):
                tds = []
                for j, c in enumerate(row):
                    if i == j:
                        tds.append("<td class='diag'></td>")
                    elif c is None:
                        why = m["refused"].get(fed) or m["refused"].get(feds[j]) or "not compared"
                        short = "not run" if why != "not compared" else "-"
                        tds.append(f"<td title='{e(why)}'>{e(short)}</td>")
                    else:
                        text = (
                            f"{format_number(c['value'], '.2e')}<br>margin "
                            f"{format_number(c['margin'], '.2g')}"
                        )
                        if c.get("rnp"):
                            text += (
                                "<br><small>"
                                + "<br>".join(
                                    e(
                                        f"{d['matrix'].split('_')[0]} {format_number(d.get('max'), '.1e')} "
                                        f"{d.get('element')} t={g(d.get('t_s'))}s"
                                    )
                                    for d in c["rnp"]
                                )
                                + "</small>"
                            )
                        tip = f"{c['a']} vs {c['b']}: {c['verdict']}"
                        tds.append(
                            f"<td style='background:{_heat_colour(c)}' title='{e(tip)}'>"
                            f"<a href='#{e(c['anchor'])}'>{text}</a></td>"
                        )
                out.append(f"<tr><th>{e(fed)}</th>{''.join(tds)}</tr>")
            out.append("</table>")
    return out


def _causes_html(r: Comparison) -> list[str]:
    lines = cause_lines(r)
    if not lines:
        return []
    return [
        "<div class='causes'><b>Likely causes</b> (dyncomp.diagnose; docs/diagnosis.md)<ol>"
        + "".join(
            f"<li>{e(line.split(': ', 1)[1] if ': ' in line else line)}</li>" for line in lines
        )
        + "</ol></div>"
    ]


def _comparison_html(sc: str, k: int, r: Comparison) -> list[str]:
    from dyncomp.matrix import anchor

    aid = anchor(sc, federate_of(r.label_a), federate_of(r.label_b))
    parts = [
        f"<h3 id='{e(aid)}'>{e(r.criteria_set)}: {e(r.title)} — {e(r.label_a)} vs "
        f"{e(r.label_b)}</h3>"
        f"<p>status <b>{r.verdict.value}</b>; alignment {e(str(r.alignment.get('method')))} "
        f"({e(str(r.alignment.get('n_common', 0)))} common rows)</p>"
    ]
    parts += [f"<p>note: {e(n)}</p>" for n in r.notes]
    parts += _table(TABLE_HEAD, [(c.verdict.value, criterion_row(c)) for c in r.findings])
    parts += [
        f"<p>{e(c.id)} by matrix (max, element, time of max): {e(rnp_text(c))}</p>"
        for c in r.findings
        if rnp_text(c)
    ]
    parts += _causes_html(r)
    for c in r.findings:
        if c.times_s.size == 0:
            continue
        title = f"{r.scenario} {c.id}: {c.description}"
        parts.append(
            f"<h4 id='{e(sc)}-{k}-{e(c.id)}'>{e(c.id)} — {e(c.description)}</h4>"
            f"<p>max {format_number(c.value)} {e(c.unit)} at t = {g(c.t_of_max_s)} s; tolerance "
            f"{g(c.tolerance)} {e(c.unit)}; margin {format_number(c.margin)}; "
            f"{c.verdict.value}</p>" + _img(c.id, lambda c=c, title=title: _plot_png(c, title))
        )
    return parts


def write_html(
    results: ResultSet | Sequence[Comparison], path: str | Path, title: str | None = None
) -> None:
    """The HTML report of a result set (title: the result set's unless given); atomic."""
    rs = ResultSet.of(results)
    title = rs.title if title is None else title
    parts = [
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title>"
        f"<style>{_CSS}</style></head><body><h1>{e(title)}</h1>",
        f"<p>verdict <b>{rs.verdict.value}</b> (exit code {rs.exit_code()})</p>",
    ]
    if has_matrix(rs):  # the heat maps first: which tools agree, on what, by how much
        parts += _matrix_html(rs)
    parts.append("<h2>Overview</h2>")
    parts += _table(
        ["scenario", "criteria", "A", "B", "status", "summary"],
        [
            (
                r.verdict.value,
                [
                    r.scenario,
                    r.criteria_set,
                    r.label_a,
                    r.label_b,
                    r.verdict.value,
                    r.summary_line(),
                ],
            )
            for r in rs.comparisons
        ],
    )
    if len(rs.comparisons) > 1:
        parts += _pairs_html(rs)
    parts += _problems_html(rs)
    if rs.notes:
        parts.append("<h2>Notes</h2><ul>" + "".join(f"<li>{e(n)}</li>" for n in rs.notes) + "</ul>")
    if rs.checks is not None:
        parts += _checks_html(rs.checks)
    for sc, comps in rs.by_scenario().items():
        parts.append(f"<h2>{e(sc)}</h2>")
        for k, r in enumerate(comps):
            parts += _comparison_html(sc, k, r)
    parts.append("</body></html>")
    atomic_write_text(path, "\n".join(parts))
