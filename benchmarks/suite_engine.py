"""Engine time of the whole catalogue in fast mode (not a test: it prints, it does not assert).

Issue 13's target: the 29-scenario suite in fast mode (`reference`: DOP853) in <= 40 ms of
engine time. For every scenario the engine call `_core.run_scenario(contract_json)` is timed
through Python (the call and the freeing of its result: parse, run, conversion of the columns
to NumPy arrays) and inside Rust (`stats["wall_time_s"]`: `Simulation::new`, the integration,
the log rows and `finish`, no clock reads inside); a profiled call (`profile=True`) splits it
into parse / setup / integration / log rows / finish / conversion. Every figure is the best
of `--repeat` rounds, each round going over the whole suite (scenarios interleaved); round 1 is
reported on its own (it pays the once-per-process loading: gravity fields, MET tables).

    python benchmarks/suite_engine.py                  # best of 7 rounds
    python benchmarks/suite_engine.py --repeat 15 --per-scenario

The same split without Python, from the contracts of `benchmarks/run.py --all --dump DIR`:

    cargo run --release -p dyncomp_sim --example suite_engine -- DIR/*__reference.json
"""

from __future__ import annotations

import argparse
import json
import os
import time

from dyncomp import DyncompInputError, _core
from dyncomp.catalogue import load_scenario, scenario_ids
from dyncomp.federates import check_models

TARGET_S = 0.040
MODE = "reference"
#: profiled-run phases: (label, stats key); integration = time_total_s - time_log_s
PHASES = (
    ("parse", "time_parse_s"),
    ("setup", "time_setup_s"),
    ("integration", None),
    ("log rows", "time_log_s"),
    ("finish", "time_finish_s"),
    ("conversion", "time_convert_s"),
)


def contracts() -> dict[str, str]:
    out = {}
    for sid in scenario_ids():
        sc = load_scenario(sid)
        try:
            check_models(sc)
            out[sid] = json.dumps(sc.to_engine_config(MODE))
        except DyncompInputError as exc:
            print(f"{sid}: not run: {exc}")
    return out


def timed(cfg: str, profile: bool = False) -> tuple[float, dict]:
    """(Python wall [s] of the call and of freeing its result, stats)."""
    t0 = time.perf_counter()
    out = _core.run_scenario(cfg, profile=profile)
    t1 = time.perf_counter()
    stats = dict(out["stats"])
    t2 = time.perf_counter()
    del out
    return (t1 - t0) + (time.perf_counter() - t2), stats


def phases_of(stats: dict) -> dict[str, float]:
    p = {}
    for label, key in PHASES:
        if key is None:
            p[label] = stats["time_total_s"] - stats["time_log_s"]
        else:
            p[label] = stats[key]
    return p


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7, help="rounds over the suite (best of)")
    ap.add_argument("--per-scenario", action="store_true", help="print every scenario's times")
    args = ap.parse_args(argv)
    cfgs = contracts()
    ids = list(cfgs)
    inf = float("inf")
    py = dict.fromkeys(ids, inf)
    rust = dict.fromkeys(ids, inf)
    over = dict.fromkeys(ids, inf)  # per call: Python wall - Rust wall
    prof: dict[str, dict[str, float]] = {s: dict.fromkeys(dict(PHASES), inf) for s in ids}
    evals = dict.fromkeys(ids, 0)
    first_py = first_rust = 0.0
    for rnd in range(max(args.repeat, 1)):
        for sid in ids:
            wall, st = timed(cfgs[sid])
            py[sid] = min(py[sid], wall)
            rust[sid] = min(rust[sid], st["wall_time_s"])
            over[sid] = min(over[sid], wall - st["wall_time_s"])
            evals[sid] = st["derivative_evaluations"]
            if rnd == 0:
                first_py += wall
                first_rust += st["wall_time_s"]
            _, stp = timed(cfgs[sid], profile=True)
            for k, v in phases_of(stp).items():
                prof[sid][k] = min(prof[sid][k], v)
    ms = 1e3
    if args.per_scenario:
        head = " ".join(f"{label:>11}" for label, _ in PHASES)
        print(f"{'scenario':<11} {'python':>8} {'rust':>8}   profiled: {head}   [ms]")
        for sid in ids:
            split = " ".join(f"{ms * prof[sid][label]:>11.3f}" for label, _ in PHASES)
            print(f"{sid:<11} {ms * py[sid]:>8.3f} {ms * rust[sid]:>8.3f}             {split}")
    tot_py, tot_rust = sum(py.values()), sum(rust.values())
    tot = {label: sum(prof[s][label] for s in ids) for label, _ in PHASES}
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(
        f"fast suite ({MODE}, {len(ids)} scenarios, {sum(evals.values())} derivative "
        f"evaluations), best of {args.repeat} rounds, load average {load:.1f}:"
    )
    print(
        f"  engine time through Python {ms * tot_py:8.2f} ms   ratio to the {ms * TARGET_S:.0f} ms "
        f"target {tot_py / TARGET_S:.2f}"
    )
    print(f"  engine time in Rust (run)  {ms * tot_rust:8.2f} ms   ratio {tot_rust / TARGET_S:.2f}")
    print(
        f"  Python side (parse, conversion, freeing): {ms * sum(over.values()):.2f} ms; round 1 "
        f"(first runs of the process): Python {ms * first_py:.2f} ms, Rust {ms * first_rust:.2f} ms"
    )
    prof_sum = sum(tot.values())
    print(
        f"  split of a profiled call (clock read around every model call), sum {ms * prof_sum:.2f} ms:"
    )
    for label, _ in PHASES:
        share = 100 * tot[label] / prof_sum if prof_sum else 0.0
        print(f"    {label:<12} {ms * tot[label]:8.2f} ms  {share:5.1f} %")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
