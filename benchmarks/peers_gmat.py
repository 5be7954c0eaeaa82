"""GMAT beside dyncomp's reference federate: wall times, best of N (a harness, not a test).

For each scenario: dyncomp's propagation (the engine call of the fast reference), GMAT's
mission run (``RunScript`` inside the runner), GMAT's whole federate run (the 3.12 subprocess:
interpreter start, gmatpy import, GMAT set-up, script load and run, report read-back), and
dyncomp's whole `dyncomp run` process; with the ratios GMAT / dyncomp.

    DYNCOMP_DATA=python/dyncomp/data/gravity python benchmarks/peers_gmat.py
    python benchmarks/peers_gmat.py --scenarios RUN_2 RUN_3B --repeat 5
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time

from dyncomp.catalogue import load_scenario
from dyncomp.federates import run_reference
from dyncomp.peers.gmat import GmatAdapter

SCENARIOS = ("RUN_2", "RUN_3B", "RUN_4", "RUN_6D")


def _best(fn, repeat: int) -> tuple[float, object]:
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+", default=list(SCENARIOS))
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    gmat = GmatAdapter()
    print(
        f"{'scenario':8}  {'dyncomp prop':>12}  {'GMAT run':>10}  {'ratio':>6}  "
        f"{'dyncomp run cmd':>15}  {'GMAT federate':>13}  {'ratio':>6}"
    )
    for sid in args.scenarios:
        sc = load_scenario(sid)
        cfg = gmat.configure(sc)
        props = []
        for _ in range(args.repeat):
            log = run_reference(sc, "reference")
            props.append(log.meta["run_stats"]["wall_time_s"])
        prop = min(props)
        runs, feds = [], []
        for _ in range(args.repeat):
            glog = gmat.run(cfg, sc)
            runs.append(glog.meta["run_stats"]["gmat_timings_s"]["run_script"])
            feds.append(glog.meta["run_stats"]["wall_time_s"])
        with tempfile.TemporaryDirectory() as tmp:
            cmd = [sys.executable, "-m", "dyncomp.cli", "run", sid, "--out", tmp]
            whole, _ = _best(
                lambda c=cmd: subprocess.run(c, check=True, capture_output=True), args.repeat
            )
        print(
            f"{sid:8}  {prop:11.4f}s  {min(runs):9.4f}s  {min(runs) / prop:6.1f}  "
            f"{whole:14.3f}s  {min(feds):12.3f}s  {min(feds) / whole:6.2f}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
