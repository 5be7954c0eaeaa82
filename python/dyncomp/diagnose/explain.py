"""``dyncomp explain A B``: decompose the difference, fit every signature, try every
convention fix, rank the causes by the residual they leave (docs/diagnosis.md)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from dyncomp import DyncompInputError
from dyncomp.diagnose.cause import Cause
from dyncomp.diagnose.common import GROUPS, Pair, group_max, group_series, score, significant
from dyncomp.diagnose.decompose import decompose
from dyncomp.diagnose.detectors import detect
from dyncomp.diagnose.signatures import FITS, Context
from dyncomp.logio import FederateLog, read_log

NO_DIFFERENCE, WITHIN_TOLERANCE = "NO_DIFFERENCE", "WITHIN_TOLERANCE"
EXPLAINED, LIKELY, UNEXPLAINED = "EXPLAINED", "LIKELY", "UNEXPLAINED"


@dataclass
class Explanation:
    label_a: str
    label_b: str
    rows: int
    difference: dict[str, float]
    causes: list[Cause]
    decomposition: dict[str, Any]
    reruns: list[dict[str, Any]] = field(default_factory=list)

    @property
    def status(self) -> str:
        if not significant_of(self.difference):
            return NO_DIFFERENCE
        if max((v / GROUPS[k][1] for k, v in self.difference.items()), default=0) <= 1:
            return WITHIN_TOLERANCE
        if self.causes and self.causes[0].explains:
            return EXPLAINED
        if any(r.get("explains") for r in self.reruns):
            return EXPLAINED
        if self.causes and self.causes[0].dominant:
            return LIKELY
        return UNEXPLAINED

    def exit_code(self) -> int:
        return 1 if self.status in (LIKELY, UNEXPLAINED) else 0

    def to_dict(self) -> dict[str, Any]:
        return {
            "a": self.label_a,
            "b": self.label_b,
            "rows": self.rows,
            "status": self.status,
            "difference": {
                k: {"max": v, "unit": GROUPS[k][0], "tolerance": GROUPS[k][1]}
                for k, v in self.difference.items()
            },
            "causes": [c.to_dict() for c in self.causes],
            "decomposition": self.decomposition,
            "reruns": self.reruns,
        }

    def render(self, top: int = 6) -> str:
        lines = [f"explain {self.label_a} (A) vs {self.label_b} (B): {self.rows} common rows"]
        lines.append("  difference (max over the run; ranking tolerance):")
        for k, v in self.difference.items():
            u, tol, _ = GROUPS[k]
            lines.append(f"    {k:<16} {v:.4g} {u}  (tol {tol:g})")
        d = self.decomposition
        for key in ("position_ric_m", "velocity_ric_mps", "attitude_body_rad", "attitude_lvlh_rad"):
            if key in d:
                s = d[key]
                comps = ", ".join(
                    f"{ax} {x:.3g}" for ax, x in zip(s["axes"], s["at_max"], strict=True)
                )
                lines.append(f"  {key} at {s['t_of_max_s']:g} s: {comps}")
        for stem in ("P", "N", "R"):
            key = f"rotation_{stem}_rad"
            if key in d:
                s = d[key]
                lines.append(
                    f"  {stem} rotation vector (max |.|): "
                    + ", ".join(f"{x:.3g}" for x in s["at_max"])
                    + " rad"
                )
        lines.append("  likely causes (ranked by the residual they leave):")
        for i, c in enumerate(self.causes[:top], 1):
            est = f"{c.estimate:.6g}" if isinstance(c.estimate, float) else str(c.estimate)
            unc = f" ± {c.uncertainty:.2g}" if c.uncertainty is not None else ""
            worst = max(c.residual.items(), key=lambda kv: kv[1] / GROUPS[kv[0]][1], default=None)
            res = f"{worst[0]} {worst[1]:.3g} {GROUPS[worst[0]][0]}" if worst else "-"
            lines.append(
                f"   {i}. {c.kind}: {est}{unc} {c.unit}; residual after correction {res} "
                f"(score {c.score:.3g}, {c.fraction_left:.2g} of the difference left"
                f"{'; explains' if c.explains else '; dominant' if c.dominant else ''})"
            )
            lines.append(f"      {c.evidence}")
        for r in self.reruns[:top]:
            lines.append(
                f"  rerun {r['change']}: leaves {r['score']:.3g} of tolerance "
                f"(before {r['score_before']:.3g}){' -> explains' if r['explains'] else ''}"
            )
        lines.append(f"{self.status}")
        return "\n".join(lines)


def significant_of(diff: dict[str, float]) -> dict[str, float]:
    return {k: v for k, v in diff.items() if v > GROUPS[k][2]}


def explain(a: FederateLog | str | Path, b: FederateLog | str | Path) -> Explanation:
    """Explain the difference of B from A (A is the reference)."""
    la = a if isinstance(a, FederateLog) else read_log(a)
    lb = b if isinstance(b, FederateLog) else read_log(b)
    p = Pair.of(la, lb)
    raw = group_series(p.a, p.b)
    if not raw:
        raise DyncompInputError(
            f"{la.label} and {lb.label} share no compared quantity (positions, Earth orientation, "
            "attitude, body rate, Sun/Moon): nothing to explain"
        )
    diff = group_max(raw)
    causes: list[Cause] = []
    if significant(raw):
        ctx = Context(p, raw)
        for fit in FITS:
            c = fit(ctx)
            if c is not None:
                causes.append(c)
        causes += detect(ctx)
        off = significant(raw)
        failing = {g: v for g, v in off.items() if v > GROUPS[g][1]} or off
        for c in causes:
            c.fraction_left = max(c.residual.get(g, 0.0) / v for g, v in failing.items())
        causes.sort(key=Cause.rank_key)
    return Explanation(str(la.label), str(lb.label), len(p.t), diff, causes, decompose(p))


def likely_causes(a: FederateLog, b: FederateLog, top: int = 3) -> list[dict[str, Any]]:
    """The report layer's "likely causes" on a FAIL: the top causes as dicts (kind,
    description, estimate, unit, uncertainty, residual, score, explains, evidence)."""
    return [c.to_dict() for c in explain(a, b).causes[:top]]


__all__ = ["Explanation", "explain", "likely_causes", "score"]
