"""Benchmark harness of the reference federate (not a test: it prints, it does not assert).

For each scenario and integrator mode: best wall time of N repeats, steps, derivative
evaluations, microseconds per evaluation, and the ratio of the JEOD-parity mode to the fast mode.

    python benchmarks/run.py                      # RUN_2
    python benchmarks/run.py --scenarios RUN_2 RUN_7D --repeat 5
"""

from __future__ import annotations

import argparse
import json
import time

from dyncomp import _core
from dyncomp.catalogue import load_scenario
from dyncomp.federates import ModelNotAvailableError, check_models

MODES = ("reference", "reference-parity")


def bench(scenario_id: str, mode: str, repeat: int) -> dict:
    sc = load_scenario(scenario_id)
    check_models(sc)
    cfg = json.dumps(sc.to_engine_config(mode))
    best = float("inf")
    stats: dict = {}
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = _core.run_scenario(cfg)
        best = min(best, time.perf_counter() - t0)
        stats = dict(out["stats"])
    evals = stats.get("derivative_evaluations", 0)
    return {
        "scenario": scenario_id,
        "mode": mode,
        "wall_s": best,
        "steps": stats.get("steps"),
        "evaluations": evals,
        "us_per_eval": 1e6 * best / evals if evals else float("nan"),
        "model_time_s": {k: v for k, v in stats.items() if k.startswith("time_")},
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+", default=["RUN_2"])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", help="also write the results to this JSON file")
    args = ap.parse_args()
    rows = []
    for sid in args.scenarios:
        for mode in MODES:
            try:
                rows.append(bench(sid, mode, args.repeat))
            except ModelNotAvailableError as exc:
                print(f"{sid} {mode}: not run: {exc}")
    print(
        f"{'scenario':<10} {'mode':<17} {'wall [s]':>10} {'steps':>9} {'evals':>9} {'us/eval':>8}"
    )
    for r in rows:
        print(
            f"{r['scenario']:<10} {r['mode']:<17} {r['wall_s']:>10.4f} {r['steps']:>9} "
            f"{r['evaluations']:>9} {r['us_per_eval']:>8.3f}"
        )
        for k, v in r["model_time_s"].items():
            print(f"{'':<29}{k}: {v:.4f} s")
    for sid in args.scenarios:
        fast = [r for r in rows if r["scenario"] == sid and r["mode"] == "reference"]
        par = [r for r in rows if r["scenario"] == sid and r["mode"] == "reference-parity"]
        if fast and par:
            print(
                f"{sid}: parity / fast wall-time ratio = {par[0]['wall_s'] / fast[0]['wall_s']:.1f}, "
                f"evaluation ratio = {par[0]['evaluations'] / max(fast[0]['evaluations'], 1):.1f}"
            )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
