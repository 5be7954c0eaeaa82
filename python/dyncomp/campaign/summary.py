"""What a campaign found: per rerun the criteria of the changed run against the reference,
per Monte Carlo block each criterion's spread over the samples (its sensitivity to the
dispersion), per suite block the verdicts of every configuration. Read from the output folder,
so a summary can be made of a partial campaign (``complete`` says whether it is whole)."""

from __future__ import annotations

import math
from collections import defaultdict
from typing import Any

import numpy as np

from dyncomp.campaign.plan import Plan
from dyncomp.campaign.store import Store


def _criteria(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [
        {k: r[k] for k in ("criterion", "criterion_kind", "unit", "tolerance", "value", "status")}
        for r in rows
    ]


def _stats(values: np.ndarray, tol: float | None) -> dict[str, Any]:
    v = values[np.isfinite(values)]
    if not len(v):
        return {"n": 0}
    out: dict[str, Any] = {
        "n": len(v),
        "mean": float(np.mean(v)),
        "std": float(np.std(v, ddof=1)) if len(v) > 1 else 0.0,
        "rms": float(np.sqrt(np.mean(v**2))),
        "p50": float(np.percentile(v, 50)),
        "p95": float(np.percentile(v, 95)),
        "max": float(np.max(v)),
    }
    if tol is not None:
        out["n_over_tolerance"] = int(np.sum(v > tol))
        out["fraction_over_tolerance"] = float(np.mean(v > tol))
    return out


def _montecarlo(block, by_job: dict[str, list[dict[str, Any]]], done: set[str]) -> dict[str, Any]:
    rows = [r for k in block.jobs for r in by_job.get(k, [])]
    errors = [r for r in rows if r["status"] == "ERROR"]
    crit: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for r in rows:
        if r["status"] != "ERROR":
            crit[r["criterion"]].append(r)
    disp = block.info["dispersions"]
    single = len(disp) == 1 and not isinstance(disp[0]["scale"], list) and disp[0]["scale"] > 0
    criteria = {}
    for cid, rs in crit.items():
        vals = np.array([math.nan if r["value"] is None else r["value"] for r in rs], dtype=float)
        st = _stats(vals, rs[0]["tolerance"])
        st.update(unit=rs[0]["unit"], tolerance=rs[0]["tolerance"], kind=rs[0]["criterion_kind"])
        if single and st["n"]:
            d = disp[0]
            # a uniform ±h has sigma h/sqrt(3)
            sigma = d["scale"] if d["distribution"] == "normal" else d["scale"] / math.sqrt(3)
            st["rms_per_sigma"] = st["rms"] / sigma
            st["per"] = f"{'relative ' if d['relative'] else ''}{d['path']}"
        criteria[cid] = st
    return {
        "name": block.name,
        "kind": "montecarlo",
        "scenario": block.info["scenario"],
        "mode": block.info["mode"],
        "seed": block.info["seed"],
        "dispersions": disp,
        "samples": len(block.jobs),
        "done": sum(k in done for k in block.jobs),
        "errors": [{"sample": r["sample"], "error": r["error"]} for r in errors],
        "criteria": criteria,
    }


def _suite(block, by_job: dict[str, list[dict[str, Any]]], done: set[str]) -> dict[str, Any]:
    comparisons = []
    totals: dict[str, dict[str, int]] = defaultdict(lambda: defaultdict(int))
    for sid, cname, key in block.info["jobs_by"]:
        groups: dict[str, list[dict[str, Any]]] = defaultdict(list)
        for r in by_job.get(key, []):
            groups[r["against"] or "?"].append(r)
        for against, rs in groups.items():
            status = rs[0]["comparison_status"] or "ERROR"
            comparisons.append(
                {
                    "scenario": sid,
                    "configuration": cname,
                    "against": block.info["baseline"] if against == "baseline" else against,
                    "status": status,
                    "failed": [r["criterion"] for r in rs if r["status"] == "FAIL"],
                    "not_comparable": [
                        r["criterion"]
                        for r in rs
                        if r["status"] == "NOT_COMPARABLE" and r["criterion_kind"] == "pass"
                    ],
                }
            )
            totals[cname][status] += 1
    return {
        "name": block.name,
        "kind": "suite",
        "baseline": block.info["baseline"],
        "jobs": len(block.jobs),
        "done": sum(k in done for k in block.jobs),
        "comparisons": comparisons,
        "totals": {c: dict(t) for c, t in totals.items()},
    }


def summarize(plan: Plan, store: Store) -> dict[str, Any]:
    table = store.read_rows(plan.jobs.values())
    by_job: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for r in table.to_pylist():
        by_job[r["job_key"]].append(r)
    finished = {j.key for j in plan.jobs.values() if store.is_done(j)}
    done = len(finished)
    blocks = []
    for b in plan.blocks:
        if b.kind == "rerun":
            runs = []
            for k, run in zip(b.jobs, b.info["runs"], strict=True):
                rows = by_job.get(k, [])
                err = rows[0]["error"] if rows else None
                runs.append(
                    {
                        **run,
                        "done": k in finished,
                        "status": rows[0]["comparison_status"] if rows else None,
                        "error": err,
                        "criteria": _criteria(rows) if rows and not err else [],
                    }
                )
            blocks.append(
                {
                    "name": b.name,
                    "kind": "rerun",
                    "scenario": b.info["scenario"],
                    "mode": b.info["mode"],
                    "runs": runs,
                }
            )
        elif b.kind == "montecarlo":
            blocks.append(_montecarlo(b, by_job, finished))
        else:
            blocks.append(_suite(b, by_job, finished))
    return {
        "campaign": plan.name,
        "jobs": len(plan.jobs),
        "done": done,
        "complete": done == len(plan.jobs),
        "blocks": blocks,
        "skipped": [{"block": a, "scenario": s, "reason": r} for a, s, r in plan.skipped],
    }


def _g(x: Any) -> str:
    return "-" if x is None else f"{x:.3g}"


def render(summary: dict[str, Any]) -> str:
    """The summary as text for the terminal."""
    out = [
        f"campaign {summary['campaign']}: {summary['done']}/{summary['jobs']} jobs done"
        + ("" if summary["complete"] else " (INCOMPLETE: rerun the same command to resume)")
    ]
    for b in summary["blocks"]:
        if b["kind"] == "rerun":
            for run in b["runs"]:
                change = run["change"] or ", ".join(
                    f"{op} {p} {v}" for p, op, v in run["overrides"]
                )
                if run["gravity_field"]:
                    change = ", ".join(
                        x for x in (f"gravity field {run['gravity_field']}", change) if x
                    )
                out.append(
                    f"\nrerun '{b['name']}' ({b['scenario']}, {b['mode']}; {change}): "
                    f"{run['status'] or 'not done'}"
                )
                if run["error"]:
                    out.append(f"  {run['error']}")
                for c in run["criteria"]:
                    out.append(
                        f"  {c['criterion']:<22} {c['status']:<15} {_g(c['value']):>10} "
                        f"{c['unit']:<6} tol {_g(c['tolerance'])}"
                    )
        elif b["kind"] == "montecarlo":
            out.append(
                f"\nmonte carlo '{b['name']}' ({b['scenario']}, {b['mode']}, seed {b['seed']}): "
                f"{b['done']}/{b['samples']} samples, {len(b['errors'])} errors"
            )
            out.append(
                f"  {'criterion':<22} {'unit':<6} {'tol':>8} {'mean':>10} {'rms':>10} "
                f"{'p95':>10} {'max':>10} {'>tol':>6}  rms/sigma"
            )
            for cid, s in b["criteria"].items():
                if not s["n"]:
                    out.append(f"  {cid:<22} (not comparable)")
                    continue
                per = f"{s['rms_per_sigma']:.4g} per {s['per']}" if "rms_per_sigma" in s else ""
                over = s.get("n_over_tolerance")
                out.append(
                    f"  {cid:<22} {s['unit']:<6} {_g(s['tolerance']):>8} {_g(s['mean']):>10} "
                    f"{_g(s['rms']):>10} {_g(s['p95']):>10} {_g(s['max']):>10} "
                    f"{'-' if over is None else over:>6}  {per}"
                )
        else:
            out.append(
                f"\nsuite '{b['name']}' (baseline {b['baseline']}): {b['done']}/{b['jobs']} jobs"
            )
            for cname, t in b["totals"].items():
                out.append(f"  {cname:<28} " + ", ".join(f"{n} {s}" for s, n in sorted(t.items())))
            for c in b["comparisons"]:
                if c["status"] != "PASS":
                    why = ", ".join(
                        c["failed"] + [f"{x} (not comparable)" for x in c["not_comparable"]]
                    )
                    out.append(
                        f"  {c['status']}: {c['scenario']} {c['configuration']} vs "
                        f"{c['against']}: {why}"
                    )
    for s in summary["skipped"]:
        out.append(f"NOT RUN: {s['block']}: {s['scenario']}: {s['reason']}")
    return "\n".join(out)
