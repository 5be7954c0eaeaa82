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
    "details: only the two modes and DOP853's rtol/atol",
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
    c["integrator"]["rtol"] = 1e-10
    c["integrator"]["atol"] = 1e-6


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
    Change("rtol_1e-10", "DOP853 rtol 1e-10, atol 1e-6 instead of 1e-14, 1e-9", _edit(_rtol)),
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
