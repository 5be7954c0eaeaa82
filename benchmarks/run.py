"""Benchmark harness of the reference federate (not a test: it prints, it does not assert).

For each scenario and integrator mode: best wall time of N repeats (the engine call alone,
setup included: reading the gravity field and DE405), steps, derivative evaluations,
microseconds per evaluation, the per-model split of one extra profiled run (keys `time_*`
of the stats), and the ratio of the JEOD-parity mode to the fast mode. `--all` runs every
scenario of the catalogue in both modes and prints the suite's totals.

    python benchmarks/run.py                      # RUN_2
    python benchmarks/run.py --scenarios RUN_2 RUN_7D --repeat 5
    python benchmarks/run.py --all --repeat 1 --no-profile
    python benchmarks/run.py --all --dump cfgs   # contract JSON for the Rust example

The fast suite's engine time split into parse / setup / integration / log rows / finish /
conversion, with the ratio to issue 13's 40 ms target: `benchmarks/suite_engine.py`.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from dyncomp import DyncompInputError, _core
from dyncomp.catalogue import load_scenario, scenario_ids
from dyncomp.catalogue.io import write_text_atomic
from dyncomp.federates import check_models

MODES = ("reference", "reference-parity")
MODEL_KEYS = ("gravity", "ephemeris", "atmosphere", "earth_orientation")


def bench(scenario_id: str, mode: str, repeat: int, profile: bool) -> dict:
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
    prof: dict = {}
    if profile:
        prof = dict(_core.run_scenario(cfg, profile=True)["stats"])
    evals = stats.get("derivative_evaluations", 0)
    return {
        "scenario": scenario_id,
        "mode": mode,
        "wall_s": best,
        "steps": stats.get("steps"),
        "evaluations": evals,
        "us_per_eval": 1e6 * best / evals if evals else float("nan"),
        "model_time_s": {k: v for k, v in prof.items() if k.startswith("time_")},
        "model_calls": {k: v for k, v in prof.items() if k.startswith("calls_")},
    }


def print_split(r: dict) -> None:
    t = r["model_time_s"]
    if not t:
        return
    total = t.get("time_total_s", 0.0)
    parts = []
    for k in (*MODEL_KEYS, "rest"):
        v = t.get(f"time_{k}_s", 0.0)
        n = r["model_calls"].get(f"calls_{k}")
        calls = f" ({n} calls, {1e6 * v / n:.3f} us)" if n else ""
        parts.append(f"{k} {1e3 * v:.3f} ms{calls}")
    print(f"{'':<4}profiled {1e3 * total:.3f} ms (log rows {1e3 * t.get('time_log_s', 0):.3f}):")
    for p in parts:
        print(f"{'':<8}{p}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+", default=["RUN_2"])
    ap.add_argument("--all", action="store_true", help="every scenario of the catalogue")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--no-profile", action="store_true", help="skip the profiled run")
    ap.add_argument("--json", help="also write the results to this JSON file")
    ap.add_argument(
        "--dump",
        metavar="DIR",
        help="only write each scenario's contract JSON (both modes) to DIR, for "
        "`cargo run --release -p dyncomp_sim --example profile -- DIR/*.json`",
    )
    args = ap.parse_args()
    ids = scenario_ids() if args.all else args.scenarios
    if args.dump:
        out = Path(args.dump)
        out.mkdir(parents=True, exist_ok=True)
        for sid in ids:
            sc = load_scenario(sid)
            for mode in MODES:
                try:
                    check_models(sc)
                    cfg = sc.to_engine_config(mode)
                except DyncompInputError as exc:
                    print(f"{sid} {mode}: not written: {exc}")
                    continue
                write_text_atomic(out / f"{sid}__{mode}.json", json.dumps(cfg))
        return
    rows = []
    for sid in ids:
        for mode in MODES:
            try:
                rows.append(bench(sid, mode, args.repeat, not args.no_profile))
            except DyncompInputError as exc:
                print(f"{sid} {mode}: not run: {exc}")
    print(
        f"{'scenario':<10} {'mode':<17} {'wall [s]':>10} {'steps':>9} {'evals':>9} {'us/eval':>8}"
    )
    for r in rows:
        print(
            f"{r['scenario']:<10} {r['mode']:<17} {r['wall_s']:>10.4f} {r['steps']:>9} "
            f"{r['evaluations']:>9} {r['us_per_eval']:>8.3f}"
        )
        print_split(r)
    for sid in ids:
        fast = [r for r in rows if r["scenario"] == sid and r["mode"] == "reference"]
        par = [r for r in rows if r["scenario"] == sid and r["mode"] == "reference-parity"]
        if fast and par:
            print(
                f"{sid}: parity / fast wall-time ratio = {par[0]['wall_s'] / fast[0]['wall_s']:.1f}, "
                f"evaluation ratio = {par[0]['evaluations'] / max(fast[0]['evaluations'], 1):.1f}"
            )
    if len(ids) > 1:
        tot = {m: sum(r["wall_s"] for r in rows if r["mode"] == m) for m in MODES}
        ev = {m: sum(r["evaluations"] for r in rows if r["mode"] == m) for m in MODES}
        for m in MODES:
            n = sum(1 for r in rows if r["mode"] == m)
            print(f"total {m:<17} {n:>3} scenarios {tot[m]:>9.3f} s {ev[m]:>11} evaluations")
        if tot["reference"] > 0:
            print(
                f"total parity / fast wall-time ratio = {tot['reference-parity'] / tot['reference']:.1f}"
            )
    if args.json:
        write_text_atomic(args.json, json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
