#!/usr/bin/env python3
"""Run the verification comparisons of docs/verification.md and print its Markdown tables.

    python scripts/verification_table.py [--jeod-dir DIR]
        [--skip-catalogue]

Tables printed:

1. JEOD's logged rows (the package's data/jeod) against the reference federate in both modes
   (``reference-parity``: JEOD's RK4 and update schedule; ``reference``: DOP853, exact Earth
   orientation): scenario, quantity, mode, max difference, criterion, margin.
2. Gravity-field evidence: RUN_3B against JEOD with GGM05C and with GEM-T1 (and GEM-T1's
   coefficients with GGM05C's mu and radius, to separate mu from the coefficients).
3. RUN_6B: fast mode against parity mode run at other RK4 steps (the density/wind hold).
4. Fast mode against parity mode for every scenario of the catalogue.

Every run goes through the public API (``dyncomp.federates.run_federate``,
``Scenario.to_engine_config`` + ``dyncomp._core.run_scenario``, ``dyncomp.compare.compare_logs``).
Runtime: about a minute on one core (the parity runs dominate).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]

JEOD_RUNS = {  # catalogue scenario -> JEOD file stem, criteria set, quantities
    "RUN_3B": ("RUN_3B", ["pos_j2000", "pos_ecef"]),
    "RUN_5C": ("RUN_5C", ["pos_j2000"]),
    "RUN_6B": ("RUN_6B", ["pos_j2000", "density", "f_aero"]),
    "RUN_7A": ("RUN_7A", ["pos_j2000", "pos_ecef"]),
    "RUN_6C_VAL": ("RUN_6C", ["pos_j2000"]),
    "RUN_8A": ("RUN_8A", ["attitude_j2000_rpy", "rotation_angle", "pos_j2000"]),
    "RUN_9A": ("RUN_9A", ["attitude_j2000_rpy", "rotation_angle", "pos_j2000"]),
    "RUN_9C": ("RUN_9C", ["attitude_j2000_rpy", "rotation_angle", "pos_j2000"]),
    "RUN_10A": ("RUN_10A", ["attitude_j2000_pyr", "rotation_angle", "pos_j2000"]),
}
MODES = ("reference-parity", "reference")
MODE_SHORT = {"reference-parity": "parity", "reference": "fast"}


def jeod_dir(arg: str | None) -> Path:
    from dyncomp.data import data_dir

    p = Path(arg).resolve() if arg else data_dir() / "jeod"
    if not p.is_dir():
        sys.exit(f"JEOD rows not found under {p}")
    return p


def jeod_log(shared: Path, scenario: str):
    """JEOD's state rows merged with the Earth RNP rows (and, for RUN_6B, the aero rows)."""
    from dyncomp.importers.jeod import import_jeod_csv, merge_logs

    folder = shared
    stem = JEOD_RUNS[scenario][0]
    log = import_jeod_csv(folder / f"{stem}_log_state_ASCII.csv", scenario)
    log = merge_logs(log, import_jeod_csv(folder / "RUN_6B_log_Earth_RNP_ascii.csv", scenario))
    if stem == "RUN_6B":
        log = merge_logs(log, import_jeod_csv(folder / "RUN_6B_log_aero.csv", scenario))
    return log


def fmt(x: float | None) -> str:
    if x is None:
        return "—"
    if x == 0:
        return "0"
    return f"{x:.2e}"


def margin_str(m: float | None) -> str:
    if m is None:
        return "—"
    if not np.isfinite(m):
        return "inf"
    return f"{m:.3g}"


def run_cfg(cfg: dict) -> dict[str, np.ndarray]:
    from dyncomp import _core

    out = _core.run_scenario(json.dumps(cfg))
    return {k: np.asarray(v, dtype=float) for k, v in out["columns"].items()}


def pos(c) -> np.ndarray:
    return np.column_stack([c[f"r_j2000_{a}_m"] for a in "xyz"])


def vel(c) -> np.ndarray:
    return np.column_stack([c[f"v_j2000_{a}_mps"] for a in "xyz"])


def jeod_table(shared: Path, logs: dict) -> list[str]:
    from dyncomp.compare import compare_logs

    lines = [
        "| scenario | quantity | federate mode | max difference | criterion | margin |",
        "|---|---|---|---|---|---|",
    ]
    for sc, (_stem, quantities) in JEOD_RUNS.items():
        jl = jeod_log(shared, sc)
        for mode in MODES:
            res = compare_logs(logs[(sc, mode)], jl)
            by_id = {r.id: r for r in res.results}
            for q in quantities:
                r = by_id.get(q)
                if r is None:  # not in the scenario's criteria set: evaluate under TC6
                    r = {x.id: x for x in compare_logs(logs[(sc, mode)], jl, "TC6").results}.get(q)
                if r is None and q == "f_aero":
                    r = aero_force_result(logs[(sc, mode)], jl)
                tol, margin = r.tolerance, r.margin
                tol_s = f"{tol:g} {r.unit}" if tol is not None else "(reported)"
                if q == "density" and tol is None and r.value is not None:
                    tol, margin = 1e-13, 1e-13 / r.value if r.value else math.inf
                    tol_s = "1e-13 kg/m^3 (TC5's)"
                val = f"{fmt(r.value)} {r.unit}" if r.value is not None else r.reason
                if q == "f_aero":
                    val += f" ({r.rel:.1e} relative)"
                lines.append(
                    f"| {sc} | {q} | {MODE_SHORT[mode]} | {val} | {tol_s} | {margin_str(margin)} |"
                )
    return lines


class _Res:  # minimal stand-in with the attributes the table uses
    def __init__(self, value, unit, tolerance=None, reason=""):
        self.value, self.unit, self.tolerance, self.reason = value, unit, tolerance, reason
        self.margin = None
        self.rel = math.nan


def aero_force_result(log, jl) -> _Res:
    """|F_aero| (structural frame) of the federate vs JEOD's aero file, relative."""
    t = jl.t
    idx = np.searchsorted(log.t, t)
    fa = np.column_stack([log.columns[f"f_aero_struct_{a}_N"][idx] for a in "xyz"])
    fb = np.column_stack([jl.columns[f"f_aero_struct_{a}_N"] for a in "xyz"])
    ok = t > 0
    d = np.linalg.norm(fa - fb, axis=1)[ok]
    res = _Res(float(d.max()), "N")
    res.rel = float((d / np.linalg.norm(fb[ok], axis=1)).max())
    return res


def gravity_evidence(shared: Path) -> list[str]:
    from dyncomp.catalogue import load_scenario
    from dyncomp.compare import compare_logs
    from dyncomp.federates import run_federate

    jl = jeod_log(shared, "RUN_3B")
    lines = [
        "| RUN_3B run (parity mode) | field | mu [m^3/s^2] | r_ref [m] | max J2000 diff vs JEOD | "
        "max planet-fixed diff |",
        "|---|---|---|---|---|---|",
    ]
    for field in ("GGM05C", "GEMT1"):
        log = run_federate(
            "RUN_3B", "reference-parity", gravity_field=None if field == "GGM05C" else field
        )
        res = {r.id: r for r in compare_logs(log, jl).results}
        c = log.meta["constants"]
        lines.append(
            f"| catalogue{'' if field == 'GGM05C' else ' --gravity-field GEMT1'} | {field} 8x8 | "
            f"{c['mu_earth_m3ps2']!r} | {c['r_ref_gravity_m']!r} | {fmt(res['pos_j2000'].value)} m | "
            f"{fmt(res['pos_ecef'].value)} m |"
        )
    # GEM-T1 coefficients, GGM05C mu and radius: the coefficient part of the difference alone
    sc = load_scenario("RUN_3B")
    base = sc.to_engine_config("reference-parity")
    cfg = sc.to_engine_config("reference-parity", gravity_field="GEMT1")
    mu, rref = base["gravity"]["mu_earth_m3ps2"], base["gravity"]["r_ref_m"]
    cfg["gravity"]["mu_earth_m3ps2"], cfg["gravity"]["r_ref_m"] = mu, rref
    with tempfile.TemporaryDirectory() as tmp:
        cfg["gravity"]["field"]["path"] = str(
            gemt1_with_header(Path(cfg["gravity"]["field"]["path"]), Path(tmp), mu, rref)
        )
        c = run_cfg(cfg)
    jr = np.column_stack([jl.columns[f"r_j2000_{a}_m"] for a in "xyz"])
    idx = np.searchsorted(c["t_s"], jl.t)
    d = np.linalg.norm(pos(c)[idx] - jr, axis=1).max()
    lines.append(
        f"| GEM-T1 coefficients with GGM05C's mu and r_ref | GEMT1 8x8 | "
        f"{cfg['gravity']['mu_earth_m3ps2']!r} | {cfg['gravity']['r_ref_m']!r} | {fmt(d)} m | — |"
    )
    return lines


def gemt1_with_header(src: Path, folder: Path, mu: float, r_ref: float) -> Path:
    """A copy of GEMT1.gfc whose header states GGM05C's mu and radius (coefficients unchanged)."""
    out = []
    for line in src.read_text().splitlines():
        key = line.split()[0] if line.split() else ""
        if key == "earth_gravity_constant":
            line = f"earth_gravity_constant    {mu!r}"
        elif key == "radius":
            line = f"radius                    {r_ref!r}"
        out.append(line)
    path = folder / "GEMT1_coefficients_GGM05C_constants.gfc"
    path.write_text("\n".join(out) + "\n")
    return path


def step_study(scenario: str, steps=(0.0625, 0.03125, 0.015625)) -> list[str]:
    """Parity mode at other RK4 steps against the fast mode; Richardson extrapolation h -> 0."""
    from dyncomp.catalogue import load_scenario

    sc = load_scenario(scenario)
    rf = pos(run_cfg(sc.to_engine_config("reference")))
    rows = {}
    for h in steps:
        cfg = sc.to_engine_config("reference-parity")
        cfg["integrator"]["step_s"] = h
        rows[h] = pos(run_cfg(cfg))
    lines = []
    hs = sorted(rows, reverse=True)
    for i, h in enumerate(hs):
        d = np.linalg.norm(rows[h] - rf, axis=1).max()
        ratio = ""
        if i + 1 < len(hs):
            d2 = np.linalg.norm(rows[hs[i + 1]] - rf, axis=1).max()
            ratio = f"{d / d2:.4f}"
        tag = " (JEOD's)" if h == 0.03125 else ""
        lines.append(f"| {scenario} | parity, h = {h:g} s{tag} | {d:.3e} | {ratio} |")
    extrap = 2.0 * rows[0.015625] - rows[0.03125]
    d0 = np.linalg.norm(extrap - rf, axis=1).max()
    lines.append(f"| {scenario} | parity extrapolated to h → 0 (2 r(h/2) − r(h)) | {d0:.3e} | |")
    return lines


def hold_estimate() -> list[str]:
    """RUN_6B: parity − fast predicted by the mean perturbation of the density/wind hold,
    propagated with the linearised two-body equation (same model as
    tests/test_fast_vs_parity.py::test_run6b_difference_predicted_by_the_hold_analytically)."""
    from dyncomp.analytic.drag_hold import hold_perturbations, propagate_linearised
    from dyncomp.catalogue import load_scenario

    sc = load_scenario("RUN_6B")
    cfg = sc.to_engine_config("reference")
    cfg["log_interval_s"] = 5.0
    c = run_cfg(cfg)
    t, r, v, rho = c["t_s"], pos(c), vel(c), c["rho_kgpm3"]
    mu, drag = cfg["gravity"]["mu_earth_m3ps2"], cfg["drag"]
    k = 0.5 * drag["cd"] * drag["area_m2"] / cfg["mass"]["mass_kg"]
    tau = sc.to_engine_config("reference-parity")["integrator"]["step_s"] / 2.0
    da_rho, da_wind = hold_perturbations(t, r, v, rho, k, drag["wind_omega_radps"], tau)

    def propagate(da):
        return propagate_linearised(t, r, mu, da, t[::12])

    actual = pos(run_cfg(sc.to_engine_config("reference-parity"))) - pos(
        run_cfg(sc.to_engine_config("reference"))
    )
    lines = []
    for name, da in (
        ("density and wind hold", da_rho + da_wind),
        ("density hold only", da_rho),
        ("wind hold only", da_wind),
    ):
        est = propagate(da)
        note = ""
        if name.startswith("density and"):
            res = np.linalg.norm(actual - est, axis=1).max()
            note = f"residual vs actual parity − fast: {res:.2e} m"
        lines.append(
            f"| RUN_6B | linear-perturbation estimate, {name} | "
            f"{np.linalg.norm(est, axis=1).max():.3e} | {note} |"
        )
    return lines


def fast_vs_parity_table(ids: list[str]) -> list[str]:
    from dyncomp.compare.rotations import SHORT_SEQUENCES, mat_to_euler, rotation_angle, wrap_pi
    from dyncomp.federates import run_federate

    lines = [
        "| scenario | max position diff [m] | max velocity diff [m/s] | max rotation angle [deg] | "
        "max per-axis Euler diff [deg] (J2000, sequence) | parity run [s] |",
        "|---|---|---|---|---|---|",
    ]
    for sc in ids:
        t0 = time.perf_counter()
        p = run_federate(sc, "reference-parity")
        tp = time.perf_counter() - t0
        f = run_federate(sc, "reference")
        dr = np.linalg.norm(p.vec("r_j2000", "m") - f.vec("r_j2000", "m"), axis=1).max()
        dv = np.linalg.norm(p.vec("v_j2000", "mps") - f.vec("v_j2000", "mps"), axis=1).max()
        Ta, Tb = p.mat("T_j2000_body"), f.mat("T_j2000_body")
        ang = np.degrees(rotation_angle(Ta, Tb)).max()
        short = "pyr" if sc.startswith(("RUN_10", "PAPER_10", "FULL")) else "rpy"
        seq = SHORT_SEQUENCES[short]
        eul = np.degrees(np.abs(wrap_pi(mat_to_euler(Ta, seq) - mat_to_euler(Tb, seq)))).max()
        lines.append(
            f"| {sc} | {dr:.2e} | {dv:.2e} | {ang:.2e} | {eul:.2e} ({short.upper()}) | {tp:.2f} |"
        )
    return lines


def catalogue_ids() -> list[str]:
    """Every scenario of the catalogue with a trajectory (RUN_1 logs two rows only)."""
    from dyncomp.catalogue import list_scenarios

    return [i.id for i in list_scenarios() if i.id != "RUN_1"]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jeod-dir", help="folder of JEOD's rows (default: the package's data/jeod)")
    ap.add_argument("--skip-catalogue", action="store_true", help="omit table 4")
    args = ap.parse_args(argv)
    shared = jeod_dir(args.jeod_dir)
    from dyncomp.federates import run_federate

    logs = {(sc, m): run_federate(sc, m) for sc in JEOD_RUNS for m in MODES}
    print("### 1. Against JEOD's logged rows\n")
    print("\n".join(jeod_table(shared, logs)))
    print("\n### 2. Which gravity field JEOD's logs were made with (RUN_3B)\n")
    print("\n".join(gravity_evidence(shared)))
    print("\n### 3. MET drag: parity mode at other RK4 steps against fast mode\n")
    print("| scenario | run | max ‖run − fast‖, J2000 position [m] | ratio / note |")
    print("|---|---|---|---|")
    print("\n".join(step_study("RUN_6B")))
    if not args.skip_catalogue:
        print("\n".join(step_study("RUN_7C", steps=(0.03125, 0.015625))))
    print("\n".join(hold_estimate()))
    if not args.skip_catalogue:
        print("\n### 4. Fast mode against parity mode, every scenario of the catalogue\n")
        print("\n".join(fast_vs_parity_table(catalogue_ids())))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
