"""Running a plan: serially, on a local Dask cluster or on an existing one.

Only jobs whose file is not in the output folder run. The client writes each job's file and
manifest line as the job finishes (workers need no shared file system). With Dask, a job's
logs come from the log jobs' futures (computed in this run) or are read from the folder and
scattered (computed before); a job whose worker is lost is rescheduled by the scheduler up to
``retries`` times (``distributed.scheduler.allowed-failures``), and a job that raises is
retried ``retries`` times (``Client.submit(retries=...)``). Ctrl-C stops the run with every
finished job kept; the next run of the same spec computes the rest.
"""

from __future__ import annotations

import logging
import os
import sys
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TextIO

from dyncomp import DyncompInputError
from dyncomp.campaign.plan import Job, Plan
from dyncomp.campaign.runner import JobOutput, run_job
from dyncomp.campaign.store import Store, utc_now

SERIAL = "serial"
LOCAL = "local"


@dataclass
class RunReport:
    run: str
    planned: int
    already_done: int
    computed: int = 0
    failed: dict[str, str] = field(default_factory=dict)
    interrupted: bool = False
    wall_s: float = 0.0
    executor: str = ""

    @property
    def complete(self) -> bool:
        return not self.failed and not self.interrupted

    def to_dict(self) -> dict[str, Any]:
        return {
            "run": self.run,
            "executor": self.executor,
            "planned": self.planned,
            "already_done": self.already_done,
            "computed": self.computed,
            "failed": dict(self.failed),
            "interrupted": self.interrupted,
            "wall_s": self.wall_s,
        }


class _Bar:
    """tqdm when installed (the ``campaign`` extra), else the suite's plain progress line."""

    def __init__(self, total: int, done: int, show: bool, stream: TextIO | None) -> None:
        self._bar: Any = None
        self._plain: Any = None
        if not show:
            return
        try:
            from tqdm import tqdm

            self._bar = tqdm(
                total=total, initial=done, unit="job", file=stream or sys.stderr, smoothing=0.1
            )
        except ImportError:
            from dyncomp.suite import Progress

            self._plain = Progress(total, stream)
            self._plain.done = done

    def step(self, label: str) -> None:
        if self._bar is not None:
            self._bar.set_postfix_str(label, refresh=False)
            self._bar.update(1)
        elif self._plain is not None:
            self._plain.step(label)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


def _label(job: Job) -> str:
    return f"{job.kind} {job.scenario} {job.key[:8]}"


def _serial(todo: list[Job], store: Store, rep: RunReport, bar: _Bar, runner) -> None:
    logs: dict[str, Any] = {}
    for job in todo:
        if any(k in rep.failed for k in job.needs):
            rep.failed[job.key] = "a log it needs failed"
            continue
        try:
            inputs = {k: logs[k] if k in logs else store.read_log(k) for k in job.needs}
            out = runner(job, inputs)
        except KeyboardInterrupt:
            raise
        except Exception as exc:
            rep.failed[job.key] = f"{type(exc).__name__}: {exc}"
            continue
        store.write(job, out, rep.run)
        if out.log is not None:
            logs[job.key] = out.log
        rep.computed += 1
        bar.step(_label(job))


def local_cluster(n_workers: int, retries: int, **kw: Any):
    """A LocalCluster on 127.0.0.1 (scheduler, workers and the scheduler's HTTP server on a
    free loopback port): one process per worker, one thread each."""
    import dask
    from distributed import LocalCluster

    with dask.config.set({"distributed.scheduler.allowed-failures": retries}):
        return LocalCluster(
            n_workers=n_workers,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address="127.0.0.1:0",
            silence_logs=logging.ERROR,
            **kw,
        )


def _dask(
    todo: list[Job], store: Store, rep: RunReport, bar: _Bar, runner, client, retries: int
) -> None:
    from distributed import as_completed

    futures: dict[str, Any] = {}
    scattered: dict[str, Any] = {}
    by_task: dict[str, Job] = {}
    for job in todo:
        deps = {}
        for k in job.needs:
            if k in futures:
                deps[k] = futures[k]
            else:
                if k not in scattered:
                    scattered[k] = client.scatter(store.read_log(k), hash=False)
                deps[k] = scattered[k]
        task = f"dyncomp-campaign-{job.kind}-{job.key}"
        futures[job.key] = client.submit(runner, job, deps, key=task, pure=False, retries=retries)
        by_task[task] = job
    try:
        for fut in as_completed(list(futures.values())):
            job = by_task[fut.key]
            try:
                out: JobOutput = fut.result()
            except Exception as exc:
                rep.failed[job.key] = f"{type(exc).__name__}: {exc}"
                continue
            store.write(job, out, rep.run)
            rep.computed += 1
            bar.step(_label(job))
            fut.release()
    finally:
        for f in futures.values():
            if not f.done():
                f.cancel()


def execute(
    plan: Plan,
    store: Store,
    scheduler: str = LOCAL,
    *,
    n_workers: int | None = None,
    progress: bool = True,
    stream: TextIO | None = None,
    runner: Callable[[Job, dict[str, Any]], JobOutput] = run_job,
    cluster_kwargs: dict[str, Any] | None = None,
) -> RunReport:
    """Run the jobs of ``plan`` not yet in ``store``. ``scheduler``: ``"serial"`` (in this
    process), ``"local"`` (a new LocalCluster of ``n_workers``, default the CPU count) or a
    scheduler address (``tcp://host:8786``). Returns what ran; KeyboardInterrupt is caught
    (``interrupted``), every finished job is kept."""
    run = uuid.uuid4().hex[:12]
    t0 = time.perf_counter()
    with store.lock():
        store.write_plan(plan)
        jobs = plan.ordered()
        recovered = store.reconcile(jobs, run)
        todo = [j for j in jobs if not store.is_done(j)]
        executor = scheduler if scheduler in (SERIAL, LOCAL) else f"dask {scheduler}"
        rep = RunReport(run, len(jobs), len(jobs) - len(todo), executor=executor)
        store.append(
            {
                "event": "start",
                "run": run,
                "utc": utc_now(),
                "executor": executor,
                "planned": rep.planned,
                "already_done": rep.already_done,
                "recovered": recovered,
                "pid": os.getpid(),
            }
        )
        bar = _Bar(rep.planned, rep.already_done, progress and bool(todo), stream)
        try:
            if not todo:
                pass
            elif scheduler == SERIAL:
                _serial(todo, store, rep, bar, runner)
            else:
                _with_client(
                    todo,
                    store,
                    rep,
                    bar,
                    runner,
                    scheduler,
                    n_workers,
                    plan.retries,
                    cluster_kwargs or {},
                )
        except KeyboardInterrupt:
            rep.interrupted = True
        finally:
            bar.close()
            rep.wall_s = time.perf_counter() - t0
            store.append({"event": "end", "utc": utc_now(), **rep.to_dict()})
    return rep


def _with_client(todo, store, rep, bar, runner, scheduler, n_workers, retries, cluster_kwargs):
    try:
        from distributed import Client
    except ImportError:
        raise DyncompInputError(
            "Dask is not installed: pip install 'dyncomp[campaign]' (or run with --serial)"
        ) from None
    cluster = None
    if scheduler == LOCAL:
        cluster = local_cluster(n_workers or os.cpu_count() or 1, retries, **cluster_kwargs)
        client = Client(cluster)
    else:
        try:
            client = Client(scheduler, timeout=10)
        except OSError as exc:
            raise DyncompInputError(f"--scheduler {scheduler}: cannot connect ({exc})") from None
    try:
        _dask(todo, store, rep, bar, runner, client, retries)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
