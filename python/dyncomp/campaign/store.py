"""The output folder of a campaign: a Parquet dataset, one file per finished job, and a
manifest.

```
OUT/plan.json            the plan (jobs with keys and settings, blocks), rewritten per run
OUT/jobs/<key>.parquet   result rows of a rerun, sample or suite job
OUT/logs/<key>.parquet   the log of a log job (interchange format, docs/log_schema.md)
OUT/manifest.jsonl       one JSON line per event: run start, job done, run end
OUT/summary.json         attribution / sensitivity / suite summary (rewritten per run)
```

Every file is written to a temporary file and renamed (:mod:`dyncomp.catalogue.io`), so a job
file is whole or absent; a job counts as done when its file exists and names its key
(checked in the Parquet footer). The manifest is appended to by the client only, one line
per write, after the job's file is in place; a run killed between the rename and the line
leaves a file without a line, which the next run records as ``recovered`` (not recomputed).
A line torn by a kill mid-write is skipped. One client at a time: ``OUT/.lock``
(``flock``, released by the OS when the client dies).
"""

from __future__ import annotations

import datetime as _dt
import fcntl
import json
import os
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from dyncomp import DyncompInputError
from dyncomp.campaign.plan import Job, Plan
from dyncomp.campaign.runner import ROW_FIELDS, JobOutput
from dyncomp.catalogue.io import atomic_path, write_text_atomic
from dyncomp.catalogue.scenario import canonical_json
from dyncomp.logio import FederateLog, read_log, write_log

_META_KEY = b"dyncomp_campaign_job"


def _schema():
    import pyarrow as pa

    types = {
        "tolerance": pa.float64(),
        "value": pa.float64(),
        "value_si": pa.float64(),
        "t_of_max_s": pa.float64(),
        "sample": pa.int64(),
        "seed": pa.int64(),
    }
    return pa.schema([(f, types.get(f, pa.string())) for f in ROW_FIELDS])


def utc_now() -> str:
    return _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%S.%fZ")


class Store:
    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)

    # -- paths
    def path(self, job: Job) -> Path:
        sub = "logs" if job.kind == "log" else "jobs"
        return self.root / sub / f"{job.key}.parquet"

    @property
    def manifest_path(self) -> Path:
        return self.root / "manifest.jsonl"

    # -- state
    def file_key(self, path: Path) -> str | None:
        """The job key a finished file records (None: absent or not a job file)."""
        import pyarrow.parquet as pq

        try:
            md = pq.read_schema(path).metadata or {}
        except (OSError, ValueError):
            return None
        if _META_KEY in md:
            return json.loads(md[_META_KEY])["key"]
        if b"dyncomp" in md:  # a log: the key is in its metadata
            return json.loads(md[b"dyncomp"]).get("x_campaign", {}).get("job")
        return None

    def is_done(self, job: Job) -> bool:
        p = self.path(job)
        return p.is_file() and self.file_key(p) == job.key

    def manifest(self) -> list[dict[str, Any]]:
        """The manifest's events. A line that is not JSON is a line torn by a kill (the client
        writes each line with one write); it is skipped: the job files, not the manifest,
        say what is done."""
        try:
            text = self.manifest_path.read_text(encoding="utf-8", errors="replace")
        except FileNotFoundError:
            return []
        events = []
        for line in text.split("\n"):
            try:
                ev = json.loads(line) if line.strip() else None
            except json.JSONDecodeError:
                ev = None
            if isinstance(ev, dict):
                events.append(ev)
        return events

    def done_keys(self) -> set[str]:
        return {e["key"] for e in self.manifest() if e.get("event") == "done"}

    # -- writing
    def append(self, event: dict[str, Any]) -> None:
        """One manifest line, written with one write(2) on an O_APPEND descriptor, fsynced. A
        torn line of an earlier killed run is terminated first."""
        self.root.mkdir(parents=True, exist_ok=True)
        line = json.dumps(event, sort_keys=True, allow_nan=False) + "\n"
        fd = os.open(self.manifest_path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
        try:
            if os.fstat(fd).st_size:
                with open(self.manifest_path, "rb") as fh:
                    fh.seek(-1, os.SEEK_END)
                    if fh.read(1) != b"\n":
                        line = "\n" + line
            os.write(fd, line.encode("utf-8"))
            os.fsync(fd)
        finally:
            os.close(fd)

    def write(self, job: Job, out: JobOutput, run: str) -> None:
        """The job's file (atomic), then its manifest line."""
        path = self.path(job)
        if job.kind == "log":
            assert out.log is not None
            write_log(out.log, path)
        else:
            import pyarrow as pa
            import pyarrow.parquet as pq

            table = pa.Table.from_pylist(out.rows, schema=_schema())
            meta = canonical_json({"key": job.key, "identity": job.identity()})
            table = table.replace_schema_metadata({_META_KEY: meta.encode("utf-8")})
            with atomic_path(path) as tmp:
                pq.write_table(table, tmp)
        self.append(
            {
                "event": "done",
                "key": job.key,
                "kind": job.kind,
                "file": str(path.relative_to(self.root)),
                "run": run,
                "utc": utc_now(),
                **out.info,
            }
        )

    def reconcile(self, jobs: Iterable[Job], run: str) -> int:
        """Record finished files that have no manifest line (a kill between the rename and
        the line); return how many."""
        recorded = self.done_keys()
        n = 0
        for job in jobs:
            if job.key not in recorded and self.is_done(job):
                self.append(
                    {
                        "event": "done",
                        "key": job.key,
                        "kind": job.kind,
                        "file": str(self.path(job).relative_to(self.root)),
                        "run": run,
                        "utc": utc_now(),
                        "recovered": True,
                    }
                )
                n += 1
        return n

    def write_plan(self, plan: Plan) -> None:
        write_text_atomic(self.root / "plan.json", json.dumps(plan.to_dict(), indent=1) + "\n")

    def write_json(self, name: str, doc: Any) -> Path:
        return write_text_atomic(self.root / name, json.dumps(doc, indent=1, allow_nan=False))

    # -- reading
    def read_log(self, key: str) -> FederateLog:
        return read_log(self.root / "logs" / f"{key}.parquet")

    def read_rows(self, jobs: Iterable[Job]):
        """The result rows of the given (finished) jobs as one pyarrow Table."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        tables = [pq.read_table(self.path(j)) for j in jobs if j.kind != "log" and self.is_done(j)]
        if not tables:
            return _schema().empty_table()
        return pa.concat_tables([t.replace_schema_metadata(None) for t in tables])

    @contextmanager
    def lock(self) -> Iterator[None]:
        """Exclusive use of the folder by one client (released when the process dies)."""
        self.root.mkdir(parents=True, exist_ok=True)
        fh = open(self.root / ".lock", "a+")
        try:
            try:
                fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                raise DyncompInputError(
                    f"{self.root}: another campaign client is using this folder; wait for it "
                    "or choose another --out"
                ) from None
            yield
        finally:
            fh.close()
