"""Campaign throughput: jobs/s serial vs a local Dask cluster, and the overhead per job (not a
test: it prints, it does not assert).

Two workloads of Monte Carlo samples of RUN_2 (each job: one engine run + the comparison
with the reference under TC2's criteria + its Parquet file and manifest line):
light = the fast DOP853 mode (~10-40 ms a job), heavy = the JEOD-parity RK4 (~0.3-0.7 s).
For each: the serial wall time, the wall time on a LocalCluster of ``--workers`` processes
(started beforehand: its start-up is printed apart), jobs/s of each and their ratio, and

* client overhead per job (serial): wall time minus the jobs' own compute time (manifest
  ``wall_s``), per job: plan bookkeeping, the Parquet file, the fsynced manifest line;
* scheduling overhead per job (Dask): workers x Dask wall - serial wall, per job: the extra
  worker-seconds a job costs on the cluster (transfer of the reference log and the result,
  task bookkeeping), also as a ratio to the serial time per job;
* the round trip of a no-op task (submit + as_completed of 400 tasks) for scale.

    python benchmarks/campaign.py                 # 2 workers, light 60 jobs, heavy 12 jobs
    python benchmarks/campaign.py --workers 2 --light 120 --heavy 20
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from dyncomp.campaign import Store, execute, load_spec, local_cluster, make_plan

SPEC = """
[campaign]
name = "bench"
seed = 1
[[montecarlo]]
name = "{name}"
scenario = "RUN_2"
mode = "{mode}"
samples = {n}
[montecarlo.dispersions]
"initial_state.v_j2000_mps" = {{ sigma = 1e-3 }}
"""


def _noop(i: int) -> int:
    return i


def _plan(tmp: Path, name: str, mode: str, n: int):
    p = tmp / f"{name}.toml"
    p.write_text(SPEC.format(name=name, mode=mode, n=n), encoding="utf-8")
    return make_plan(load_spec(p))


def _compute_s(store: Store) -> float:
    return sum(e.get("wall_s", 0.0) for e in store.manifest() if e["event"] == "done")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--light", type=int, default=60, help="samples of the light workload")
    ap.add_argument("--heavy", type=int, default=12, help="samples of the heavy workload")
    args = ap.parse_args()
    from distributed import Client, as_completed

    with tempfile.TemporaryDirectory(prefix="dyncomp-campaign-bench-") as d:
        tmp = Path(d)
        t0 = time.perf_counter()
        cluster = local_cluster(args.workers, retries=3)
        startup = time.perf_counter() - t0
        try:
            with Client(cluster) as client:
                # warm the workers (imports, catalogue, data hashes) outside the timings
                execute(_plan(tmp, "warm", "reference", 2), Store(tmp / "warm"),
                        cluster.scheduler_address, progress=False)  # fmt: skip
                t0 = time.perf_counter()
                for f in as_completed([client.submit(_noop, i, pure=False) for i in range(400)]):
                    f.result()
                noop = (time.perf_counter() - t0) / 400
            print(f"local cluster: {args.workers} workers, start-up {startup:.2f} s; "
                  f"no-op task round trip {noop * 1e3:.2f} ms")  # fmt: skip
            print(
                f"{'workload':<8} {'jobs':>5} {'serial s':>9} {'dask s':>8} {'serial j/s':>11} "
                f"{'dask j/s':>9} {'speed-up':>9} {'client ms/job':>14} {'sched ms/job':>13} "
                f"{'sched/job-time':>15}"
            )
            for name, mode, n in (
                ("light", "reference", args.light),
                ("heavy", "reference-parity", args.heavy),
            ):
                plan = _plan(tmp, name, mode, n)
                jobs = len(plan.jobs)
                s_store = Store(tmp / f"{name}-serial")
                t0 = time.perf_counter()
                execute(plan, s_store, "serial", progress=False)
                ts = time.perf_counter() - t0
                t0 = time.perf_counter()
                execute(plan, Store(tmp / f"{name}-dask"), cluster.scheduler_address,
                        progress=False)  # fmt: skip
                td = time.perf_counter() - t0
                client_ms = (ts - _compute_s(s_store)) / jobs * 1e3
                sched = (args.workers * td - ts) / jobs
                print(
                    f"{name:<8} {jobs:>5} {ts:>9.2f} {td:>8.2f} {jobs / ts:>11.1f} "
                    f"{jobs / td:>9.1f} {ts / td:>9.2f} {client_ms:>14.1f} {sched * 1e3:>13.1f} "
                    f"{sched / (ts / jobs):>15.2f}"
                )
        finally:
            cluster.close()


if __name__ == "__main__":
    main()
