"""The `fast` policy preset against `exact` (not a test: it prints, it does not assert).

Every scenario (or those given) in the reference mode (DOP853) under both presets, or under
explicit policies with chosen windows: the largest position difference over the log rows, the
largest quaternion difference (sign-aligned), the largest relative difference of the logged
density, and the engine's wall time (best of N, `stats.wall_time_s`: the Rust run, setup
included) of each, with the totals and their ratio.

    python benchmarks/fast_policies.py --all --repeat 5
    python benchmarks/fast_policies.py --scenarios RUN_7D --eo-window 60 600 --eph-window 600
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np

from dyncomp import _core
from dyncomp.catalogue import load_scenario, scenario_ids


def policies(eo_w: float | None, eph_w: float | None, met_fast: bool) -> dict:
    """Explicit policies: `exact` with the given windows and MET path."""
    return {
        "earth_orientation": "exact" if eo_w is None else {"interpolated": {"window_s": eo_w}},
        "third_body": "battin",
        "drag_inputs": "each_evaluation",
        "quaternion_normalisation": "at_restarts",
        "ephemeris": "exact" if eph_w is None else {"interpolated": {"window_s": eph_w}},
        "atmosphere": "fast" if met_fast else "exact",
    }


#: DOP853 tolerances of the converged run (docs/performance.md: converged to ~3e-7 m)
CONVERGED = {"rtol": 1e-15, "atol": 1e-11}


def run(sid: str, pol: str | dict, repeat: int, tol: dict | None = None) -> tuple[dict, float]:
    """Columns (numpy) and the best engine wall time [s] of `repeat` runs (`tol`: other
    DOP853 tolerances)."""
    c = load_scenario(sid).to_engine_config("reference", policies=pol)
    c["integrator"].update(tol or {})
    cfg = json.dumps(c)
    best, out = math.inf, None
    for _ in range(repeat):
        out = _core.run_scenario(cfg)
        best = min(best, out["stats"]["wall_time_s"])
    assert out is not None
    return {k: np.asarray(v) for k, v in out["columns"].items()}, best


def differences(a: dict, b: dict) -> tuple[float, float, float]:
    """max |dr| [m], max |dq| (sign-aligned), max |drho / rho| over the rows."""
    dr = np.sqrt(sum((a[f"r_j2000_{c}_m"] - b[f"r_j2000_{c}_m"]) ** 2 for c in "xyz"))
    qa = np.stack([a[f"q_j2000_body_{c}"] for c in "sxyz"], axis=1)
    qb = np.stack([b[f"q_j2000_body_{c}"] for c in "sxyz"], axis=1)
    dq = np.minimum(np.abs(qa - qb).max(axis=1), np.abs(qa + qb).max(axis=1))
    drho = np.nan
    if "rho_kgpm3" in a:
        ra, rb = a["rho_kgpm3"], b["rho_kgpm3"]
        drho = float(np.max(np.abs(ra - rb) / np.abs(rb)))
    return float(dr.max()), float(dq.max()), drho


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+", default=["RUN_7D"])
    ap.add_argument("--all", action="store_true", help="every scenario of the catalogue")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--eo-window", type=float, nargs="*", help="explicit Earth-orientation windows")
    ap.add_argument("--eph-window", type=float, nargs="*", help="explicit ephemeris windows")
    ap.add_argument("--exact-met", action="store_true", help="explicit policies: exact MET")
    ap.add_argument(
        "--converged",
        action="store_true",
        help="also print each run's max dr against a converged exact run (rtol 1e-15, atol 1e-11)",
    )
    args = ap.parse_args()
    ids = scenario_ids() if args.all else args.scenarios
    variants: list[tuple[str, str | dict]] = [("fast", "fast")]
    if args.eo_window is not None or args.eph_window is not None:
        variants = []
        for eo in args.eo_window or [None]:
            for eph in args.eph_window or [None]:
                name = f"eo {eo or 'exact'} / eph {eph or 'exact'}"
                variants.append((name, policies(eo, eph, not args.exact_met)))
    print(
        f"{'scenario':<9} {'variant':<26} {'max dr [m]':>10} {'max dq':>9} {'max drho/rho':>12} "
        f"{'exact [ms]':>10} {'variant [ms]':>12} {'ratio':>6}"
    )
    tot: dict[str, float] = {"exact": 0.0}
    worst: dict[str, list[float]] = {}
    for sid in ids:
        ref, t_ref = run(sid, "exact", args.repeat)
        tot["exact"] += t_ref
        conv = run(sid, "exact", 1, CONVERGED)[0] if args.converged else None
        if conv is not None:
            print(f"{sid:<9} {'exact vs converged':<26} {differences(ref, conv)[0]:>10.2e}")
        for name, pol in variants:
            cols, t = run(sid, pol, args.repeat)
            dr, dq, drho = differences(cols, ref)
            tot[name] = tot.get(name, 0.0) + t
            w = worst.setdefault(name, [0.0, 0.0, 0.0])
            w[:] = [max(w[0], dr), max(w[1], dq), max(w[2], 0.0 if math.isnan(drho) else drho)]
            print(
                f"{sid:<9} {name:<26} {dr:>10.2e} {dq:>9.2e} {drho:>12.2e} "
                f"{1e3 * t_ref:>10.3f} {1e3 * t:>12.3f} {t / t_ref:>6.3f}"
            )
            if conv is not None:
                print(f"{sid:<9} {name + ' vs converged':<26} {differences(cols, conv)[0]:>10.2e}")
    for name, _ in variants:
        w = worst[name]
        print(
            f"total {len(ids)} scenarios, {name}: exact {1e3 * tot['exact']:.2f} ms, "
            f"{1e3 * tot[name]:.2f} ms, ratio {tot[name] / tot['exact']:.3f}; worst dr {w[0]:.2e} m, "
            f"dq {w[1]:.2e}, drho/rho {w[2]:.2e}"
        )


if __name__ == "__main__":
    main()
