"""What every reporter shows beside a criterion's maximum: the RNP criterion split into P, N, R
(and T) with the element and the time of each one's maximum, and the "likely causes" of a FAIL
(:func:`dyncomp.diagnose.likely_causes`), computed only for a failing pair."""

from __future__ import annotations

import math
from typing import Any

from dyncomp.logio import FederateLog
from dyncomp.results import Comparison, Finding, format_number

#: how many causes a report lists per failing pair
TOP_CAUSES = 3


def rnp_split(f: Finding) -> list[dict[str, Any]]:
    """The RNP criterion per matrix: [{matrix, max, element, t_s}] (P, N, R, T as logged in
    both logs); [] for another criterion or an RNP finding without the split."""
    by = f.details.get("by_matrix")
    if f.quantity != "rnp_elements" or not isinstance(by, list):
        return []
    return [d for d in by if isinstance(d, dict) and "matrix" in d]


def rnp_text(f: Finding) -> str:
    """ "P 1.2e-12 (P_01, t = 60 s); N ...; R ..." ("" when there is no split)."""
    parts = []
    for d in rnp_split(f):
        t = d.get("t_s")
        when = "" if t is None else f", t = {format_number(t, 'g')} s"
        parts.append(f"{d['matrix']} {format_number(d.get('max'))} ({d.get('element')}{when})")
    return "; ".join(parts)


def attach_causes(comp: Comparison, a: FederateLog, b: FederateLog, top: int = TOP_CAUSES) -> None:
    """Set ``comp.causes`` from :func:`dyncomp.diagnose.likely_causes` when the comparison
    FAILs (only then: the diagnosis costs a fit per signature). A diagnosis that raises leaves
    ``causes = []`` and says why in ``causes_error``: a report is always written."""
    if not comp.failed:
        return
    import warnings

    import numpy as np

    try:
        from dyncomp.diagnose import likely_causes

        # a degenerate log (zeros, inf) makes fits divide by zero: no warning on stderr
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            comp.causes = list(likely_causes(a, b, top=top))
    except Exception as exc:  # the diagnosis must never cost the report
        comp.causes = []
        comp.causes_error = f"{type(exc).__name__}: {exc}"


def _residual_text(res: Any) -> str:
    if isinstance(res, dict):
        items = []
        for k, v in res.items():
            try:
                items.append(f"{k} {format_number(float(v), '.3g')}")
            except (TypeError, ValueError):
                items.append(f"{k} {v}")
        return ", ".join(items) if items else "-"
    return str(res)


def estimate_text(c: dict[str, Any]) -> str:
    """A cause's estimate with its uncertainty and unit."""
    est = c.get("estimate")
    try:
        s = format_number(float(est), ".4g")
    except (TypeError, ValueError):
        s = str(est)
    unc = c.get("uncertainty")
    if isinstance(unc, (int, float)) and math.isfinite(unc):
        s += f" ± {format_number(float(unc), '.2g')}"
    unit = c.get("unit") or ""
    return f"{s} {unit}".rstrip()


def cause_lines(comp: Comparison) -> list[str]:
    """One line per likely cause of a failing comparison: rank, kind, estimate with unit,
    the residual after the correction; a line saying why when there is none."""
    if not comp.failed:
        return []
    if comp.causes is None:
        return ["likely causes: not computed"]
    if comp.causes_error:
        return [f"likely causes: the diagnosis failed ({comp.causes_error})"]
    if not comp.causes:
        return ["likely causes: no signature or convention of the diagnosis fits"]
    out = []
    for k, c in enumerate(comp.causes, 1):
        verdict = " — explains the FAIL" if c.get("explains") else ""
        out.append(
            f"likely cause {k}: {c.get('kind')}: {estimate_text(c)}; residual after correction "
            f"{_residual_text(c.get('residual'))}{verdict}"
        )
    return out


__all__ = [
    "TOP_CAUSES",
    "attach_causes",
    "cause_lines",
    "estimate_text",
    "rnp_split",
    "rnp_text",
]
