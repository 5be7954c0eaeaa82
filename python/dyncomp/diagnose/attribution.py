"""Attribution by reruns: rerun the reference with one candidate change at a time and report
which change makes B's difference vanish (and by how much).

A change either edits the engine configuration (``Scenario.to_engine_config(mode)`` then
``dyncomp._core.run_scenario``, as :func:`dyncomp.conventions._rerun`) or transforms the
reference log (Earth-orientation conventions the engine has no switch for: the IERS 1996
equation of the equinoxes, the frame bias). Switches the engine lacks are listed in
:data:`MISSING_SWITCHES` (docs/diagnosis.md).
"""

from __future__ import annotations

import copy
import json
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.catalogue import Scenario, load_scenario
from dyncomp.conventions import inject_eqeq_iers1996, inject_frame_bias
from dyncomp.diagnose.common import Pair, group_series, score
from dyncomp.logio import FederateLog

Cfg = dict[str, Any]

#: what the engine configuration cannot express today (branch core-redesign adds policies)
MISSING_SWITCHES = (
    "EqEq variant (IERS 1996 complementary terms) and frame bias: applied as transforms of "
    "the reference log, not inside the dynamics (their effect on the trajectory is < 1e-6 m)",
    "density scale of the MET atmosphere: approximated by scaling Cd (the same drag force; "
    "the logged density stays unscaled)",
    "μ alone with a gravity field: the engine requires μ to equal the field file's; the "
    "field change (field_gemt1) changes both",
    "DE405 vs another ephemeris: only 'no third body' can be rerun",
    "integrator tolerance of the parity mode (fixed-step RK4) and JEOD's update schedule "
    "details: only the two modes and a coarse DOP853 (rtol 1e-10)",
)


@dataclass(frozen=True)
class Change:
    """One candidate change: ``config`` edits a configuration copy (or returns a whole new
    one), ``log`` transforms the reference log; ``applies`` says whether it means anything
    for the scenario's configuration."""

    id: str
    description: str
    config: Callable[[Scenario, Cfg], Cfg | None] | None = None
    log: Callable[[FederateLog, Scenario], FederateLog] | None = None
    applies: Callable[[Cfg], bool] = lambda cfg: True


def _edit(f: Callable[[Cfg], None]) -> Callable[[Scenario, Cfg], Cfg]:
    def g(sc: Scenario, cfg: Cfg) -> Cfg:
        c = copy.deepcopy(cfg)
        f(c)
        return c

    return g


def _gemt1(sc: Scenario, cfg: Cfg) -> Cfg:
    c = sc.to_engine_config(cfg.get("_mode", "reference"), gravity_field="GEMT1")
    return c


def _set_mu(mu: float) -> Callable[[Cfg], None]:
    def f(c: Cfg) -> None:
        c["gravity"]["mu_earth_m3ps2"] = mu

    return f


def _ut1(ds: float) -> Callable[[Cfg], None]:
    def f(c: Cfg) -> None:
        c["time"]["ut1_minus_tai_s"] += ds

    return f


def _tai_utc(c: Cfg) -> None:
    c["time"]["tai_minus_utc_s"] += 1.0
    c["time"]["ut1_minus_tai_s"] -= 1.0


def _no_third_body(c: Cfg) -> None:
    c["gravity"]["sun"]["enabled"] = False
    c["gravity"]["moon"]["enabled"] = False


def _cd(f: float) -> Callable[[Cfg], None]:
    def g(c: Cfg) -> None:
        c["drag"]["cd"] *= f

    return g


def _windows(dt: float) -> Callable[[Cfg], None]:
    def g(c: Cfg) -> None:
        for w in c["wrenches"]:
            w["t_on_s"] += dt
            w["t_off_s"] += dt

    return g


def _degree(c: Cfg) -> None:
    fld = c["gravity"]["field"]
    fld["degree"] = fld["order"] = max(2, fld["degree"] // 2)


def _parity(sc: Scenario, cfg: Cfg) -> Cfg:
    return sc.to_engine_config("reference-parity")


def _rtol(c: Cfg) -> None:
    # a coarse integrator whatever the reference mode's method is (its default is gauss_jackson,
    # whose rtol/atol are only its self-starter's)
    c["integrator"] = {"method": "dop853", "step_s": 60.0, "rtol": 1e-10, "atol": 1e-6}


def _has_field(c: Cfg) -> bool:
    return c["gravity"]["field"] is not None


def _has_3b(c: Cfg) -> bool:
    return bool(c["gravity"]["sun"]["enabled"] or c["gravity"]["moon"]["enabled"])


def _has_drag(c: Cfg) -> bool:
    return bool(c["drag"]["enabled"])


def _has_windows(c: Cfg) -> bool:
    return bool(c["wrenches"])


GEMT1_MU = 3.98600436e14

CHANGES: tuple[Change, ...] = (
    Change(
        "mu_gemt1",
        "μ of GEM-T1 (3.98600436e14) instead of the scenario's",
        _edit(_set_mu(GEMT1_MU)),
        applies=lambda c: not _has_field(c),
    ),
    Change("field_gemt1", "μ and field of GEM-T1 instead of GGM05C", _gemt1, applies=_has_field),
    Change("degree_half", "gravity degree and order halved", _edit(_degree), applies=_has_field),
    Change(
        "eqeq_iers1996", "EqEq with the IERS 1996 terms (log transform)", log=inject_eqeq_iers1996
    ),
    Change(
        "frame_bias",
        "inertial axes = EME2000 with the frame bias (log transform)",
        log=inject_frame_bias,
    ),
    Change("ut1_+0.1s", "UT1 0.1 s late (ΔUT1 = +0.1 s)", _edit(_ut1(0.1))),
    Change("ut1_-1s", "UT1 1 s early (UT1−UTC not re-expressed)", _edit(_ut1(-1.0))),
    Change("tai_utc_+1s", "TAI−UTC 33 s instead of 32 s (UT1 kept)", _edit(_tai_utc)),
    Change("no_third_body", "no Sun/Moon gravity", _edit(_no_third_body), applies=_has_3b),
    Change(
        "cd_x2", "drag coefficient doubled (= density scale 2)", _edit(_cd(2.0)), applies=_has_drag
    ),
    Change(
        "windows_+1s", "force/torque windows 1 s late", _edit(_windows(1.0)), applies=_has_windows
    ),
    Change(
        "windows_-1s", "force/torque windows 1 s early", _edit(_windows(-1.0)), applies=_has_windows
    ),
    Change("parity_rk4", "JEOD-parity RK4 0.03125 s and JEOD's update schedule", _parity),
    Change(
        "rtol_1e-10",
        "DOP853 rtol 1e-10, atol 1e-6 instead of the reference integrator",
        _edit(_rtol),
    ),
)
CHANGES_BY_ID = {c.id: c for c in CHANGES}


def rerun(sc: Scenario, change: Change, ref: FederateLog, mode: str = "reference") -> FederateLog:
    """The reference with one change (metadata as the reference's: a tool's log claims the
    scenario's settings)."""
    if change.log is not None:
        return change.log(ref, sc)
    from dyncomp import _core

    cfg = sc.to_engine_config(mode)
    new = change.config(sc, cfg)
    out = _core.run_scenario(json.dumps(new))
    cols = {k: np.asarray(v, dtype=float) for k, v in out["columns"].items()}
    meta = copy.deepcopy(ref.meta)
    meta.setdefault("injected_faults", []).append(f"rerun: {change.description}")
    return FederateLog(columns=cols, meta=meta)


def applicable(sc: Scenario, mode: str = "reference") -> list[Change]:
    cfg = sc.to_engine_config(mode)
    return [c for c in CHANGES if c.applies(cfg)]


def attribute(
    b: FederateLog,
    scenario: str | Scenario | None = None,
    ref: FederateLog | None = None,
    changes: list[str] | None = None,
) -> list[dict[str, Any]]:
    """Rerun the reference of B's scenario with each candidate change; rank the changes by the
    score (max difference / tolerance over the groups) of B against the rerun. ``explains``:
    the rerun matches B within every tolerance."""
    from dyncomp.federates import run_reference

    sid = scenario if scenario is not None else b.meta.get("scenario")
    if sid is None:
        raise DyncompInputError(
            f"{b.label}: the log names no scenario (metadata 'scenario'): reruns need one"
        )
    sc = sid if isinstance(sid, Scenario) else load_scenario(str(sid))
    ref = ref if ref is not None else run_reference(sc, "reference")
    before = score(group_series(*_paired(ref, b)))
    cands = applicable(sc) if changes is None else [CHANGES_BY_ID[c] for c in changes]
    out = []
    for ch in cands:
        alt = rerun(sc, ch, ref)
        s = score(group_series(*_paired(alt, b)))
        out.append(
            {
                "change": ch.id,
                "description": ch.description,
                "score_before": before,
                "score": s,
                "reduction": before / s if s > 0 else float("inf"),
                "explains": s <= 1.0 < before or (s <= 1.0 and s < 1e-3 * max(before, 1e-300)),
            }
        )
    out.sort(key=lambda r: r["score"])
    return out


def _paired(a: FederateLog, b: FederateLog) -> tuple[FederateLog, FederateLog]:
    p = Pair.of(a, b)
    return p.a, p.b


# ------------------------------------------------------- reruns at the fitted estimate
def _p_mu(c: Cfg, x: np.ndarray) -> None:
    c["gravity"]["mu_earth_m3ps2"] += x[0]


def _p_cd(c: Cfg, x: np.ndarray) -> None:
    c["drag"]["cd"] *= x[0]


def _p_windows(c: Cfg, x: np.ndarray) -> None:
    _windows(float(x[0]))(c)


def _p_ut1(c: Cfg, x: np.ndarray) -> None:
    c["time"]["ut1_minus_tai_s"] += x[0]


def _p_tai(c: Cfg, x: np.ndarray) -> None:
    c["time"]["tai_minus_utc_s"] += x[0]
    c["time"]["ut1_minus_tai_s"] -= x[0]


def _p_third_body(c: Cfg, x: np.ndarray) -> None:
    for body in ("sun", "moon"):
        c["gravity"][body]["mu_m3ps2"] *= x[0]


def _p_state(c: Cfg, x: np.ndarray) -> None:
    st = c["initial_state"]
    st["r_j2000_m"] = (np.asarray(st["r_j2000_m"]) + x[:3]).tolist()
    st["v_j2000_mps"] = (np.asarray(st["v_j2000_mps"]) + x[3:]).tolist()


#: kind -> (parameter setter, x0 from the cause, finite-difference steps, applies to cfg)
REFINABLE: dict[str, tuple[Callable, Callable, Callable, Callable[[Cfg], bool]]] = {
    "mu_difference": (
        _p_mu,
        lambda c: [c.estimate],
        lambda x: [max(abs(x[0]) * 1e-3, 1.0)],
        lambda cfg: not _has_field(cfg),
    ),
    "drag_scale": (_p_cd, lambda c: [c.estimate], lambda x: [1e-4], _has_drag),
    "switch_time_offset": (_p_windows, lambda c: [c.estimate], lambda x: [1e-3], _has_windows),
    "ut1_offset": (_p_ut1, lambda c: [c.estimate], lambda x: [1e-4], lambda cfg: True),
    "tai_utc_offset": (_p_tai, lambda c: [c.estimate], lambda x: [1e-3], lambda cfg: True),
    "third_body": (_p_third_body, lambda c: [c.estimate], lambda x: [1e-4], _has_3b),
    "initial_state_error": (
        _p_state,
        lambda c: [*c.details["dr0_j2000_m"], *c.details["dv0_j2000_mps"]],
        lambda x: [1e-3] * 3 + [1e-6] * 3,
        lambda cfg: True,
    ),
}


def _run_cfg(cfg: Cfg, meta: dict) -> FederateLog:
    from dyncomp import _core

    out = _core.run_scenario(json.dumps(cfg))
    cols = {k: np.asarray(v, dtype=float) for k, v in out["columns"].items()}
    return FederateLog(columns=cols, meta=meta)


def _residual_vector(alt: FederateLog, b: FederateLog) -> np.ndarray:
    from dyncomp.diagnose.common import GROUPS

    s = group_series(*_paired(alt, b))
    return np.concatenate([v.reshape(-1) / GROUPS[k][1] for k, v in sorted(s.items())])


def refine(
    cause: Any, b: FederateLog, sc: Scenario, ref: FederateLog, iterations: int = 3
) -> dict[str, Any] | None:
    """Rerun the reference with the cause's parameters at the fitted estimate, then refine
    them by Gauss–Newton on the reruns (finite-difference Jacobian, every group weighted by
    its tolerance). None when the engine has no switch for the cause's kind."""
    if cause.kind not in REFINABLE:
        return None
    setter, x0f, stepf, ok = REFINABLE[cause.kind]
    base = sc.to_engine_config("reference")
    if not ok(base):
        return None
    meta = copy.deepcopy(ref.meta)

    def run(x: np.ndarray) -> np.ndarray:
        cfg = copy.deepcopy(base)
        setter(cfg, x)
        return _residual_vector(_run_cfg(cfg, meta), b)

    x = np.asarray(x0f(cause), dtype=float)
    before = float(np.max(np.abs(_residual_vector(ref, b))))
    f = run(x)
    first = float(np.max(np.abs(f)))
    for _ in range(iterations):
        if np.max(np.abs(f)) <= 1e-3:
            break
        h = np.asarray(stepf(x), dtype=float)
        J = np.column_stack([(run(x + h * e) - f) / h[i] for i, e in enumerate(np.eye(len(x)))])
        dx, *_ = np.linalg.lstsq(J, -f, rcond=None)
        x_new = x + dx
        f_new = run(x_new)
        if np.max(np.abs(f_new)) >= np.max(np.abs(f)):
            break
        x, f = x_new, f_new
    s = float(np.max(np.abs(f)))
    return {
        "change": f"{cause.kind}@estimate",
        "description": f"{cause.kind} rerun at the fitted value, refined by reruns",
        "estimate_fit": x0f(cause),
        "estimate_rerun": x.tolist(),
        "score_at_fit": first,
        "score_before": before,
        "score": s,
        "reduction": before / s if s > 0 else float("inf"),
        "explains": s <= 1.0,
    }


def confirm(
    causes: list[Any], b: FederateLog, scenario: str | Scenario | None = None, top: int = 2
) -> list[dict[str, Any]]:
    """:func:`refine` for the top causes that the engine can rerun."""
    from dyncomp.federates import run_reference

    sid = scenario if scenario is not None else b.meta.get("scenario")
    if sid is None:
        return []
    sc = sid if isinstance(sid, Scenario) else load_scenario(str(sid))
    ref = run_reference(sc, "reference")
    out = []
    for c in causes[:top]:
        r = refine(c, b, sc, ref)
        if r is not None:
            out.append(r)
    return out
