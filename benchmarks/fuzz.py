"""Fuzz lane: mutated inputs through every reader of dyncomp, counted per reader.

    python benchmarks/fuzz.py --n 100000 [--workers 2] [--seed 1] [--only jeod-csv,parquet]

Each input is one seed file (or file pair) of a reader with one to three mutations (byte and
bit flips, truncation, deleted / duplicated / swapped ranges and lines, column edits, numeric
edge values, header edits, metadata edits; Parquet also gets structured edits written as a
valid file with a valid content hash, so its metadata and column validation is reached). An
outcome is

* ``error``    the reader refused the input with :class:`dyncomp.DyncompInputError` (for the
  gravity reader also ``dyncomp._core.DyncompError`` naming the file): a clean input error;
* ``accepted`` the reader returned; a log reader's result is then compared with the seed log
  (``compare_logs``), which must not raise anything but an input error either;
* ``crash``    any other exception (a traceback), a RuntimeWarning, or the worker process died
  (signal, abort);
* ``hang``     no answer within 5 s (the worker is killed and restarted).

Crashes and hangs are saved (input files + traceback) under ``--save`` for reproduction; the
mutation of input ``k`` is a pure function of ``(--seed, k)``.

A reader registers itself with one line at the bottom of the REGISTRY section::

    register(Reader("ccsds-oem", seeds_ccsds, lambda p: import_oem(p, "RUN_2"), compare=True))
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import random
import shutil
import sys
import tempfile
import time
import traceback
import warnings
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

HANG_S = 5.0
REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "python" / "dyncomp" / "data"

# --------------------------------------------------------------------------------------
# registry
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Reader:
    """``seeds(workdir)`` -> list of seed cases, each ``(files: {name: bytes}, main name)``;
    ``read(path)`` reads the main file (its companions are beside it) and returns the result;
    ``compare``: the result is a FederateLog to compare with the seed's own log;
    ``structured``: extra mutations ``(rng, files, main) -> files`` for this reader."""

    name: str
    seeds: Callable[[Path], list[tuple[dict[str, bytes], str]]]
    read: Callable[[Path], object]
    compare: bool = False
    structured: Callable | None = None


REGISTRY: dict[str, Reader] = {}


def register(reader: Reader) -> None:
    REGISTRY[reader.name] = reader


def _jeod_seeds(_w: Path) -> list[tuple[dict[str, bytes], str]]:
    names = ["RUN_3B_log_state_ASCII.csv", "RUN_6B_log_aero.csv", "RUN_6B_log_Earth_RNP_ascii.csv"]
    return [({n: (DATA / "jeod" / n).read_bytes()}, n) for n in names]


def _seed_logs():
    from dyncomp.importers.jeod import import_jeod_csv, merge_logs

    j = DATA / "jeod"
    state = import_jeod_csv(j / "RUN_6B_log_state_ASCII.csv", "RUN_6B")
    rnp = import_jeod_csv(j / "RUN_6B_log_Earth_RNP_ascii.csv", "RUN_6B")
    return [state, merge_logs(state, rnp)]


def _our_seeds(work: Path, suffix: str) -> list[tuple[dict[str, bytes], str]]:
    from dyncomp.logio import sidecar_path, write_log

    out = []
    for k, log in enumerate(_seed_logs()):
        p = work / f"seed{k}{suffix}"
        write_log(log, p)
        files = {p.name: p.read_bytes()}
        if suffix == ".csv":
            files[sidecar_path(p).name] = sidecar_path(p).read_bytes()
        out.append((files, p.name))
    return out


def _toml_seeds(_w: Path) -> list[tuple[dict[str, bytes], str]]:
    runs = REPO / "python" / "dyncomp" / "scenarios" / "runs"
    return [
        ({n: (runs / n).read_bytes()}, n) for n in ("RUN_3B.toml", "RUN_6B.toml", "RUN_9A.toml")
    ]


def _gfc_seeds(_w: Path) -> list[tuple[dict[str, bytes], str]]:
    g = DATA / "gravity"
    return [({n: (g / n).read_bytes()}, n) for n in ("GGM05C_8x8_truncated.gfc",)]


def _ccsds_seeds(_w: Path) -> list[tuple[dict[str, bytes], str]]:
    c = DATA / "ccsds"
    names = ["RUN_2_orekit_gcrf.oem.kvn", "RUN_2_orekit_gcrf.oem.xml", "RUN_8A_orekit_gcrf.aem.kvn"]
    return [({n: (c / n).read_bytes()}, n) for n in names]


def _read_ccsds(p: Path):
    from dyncomp.importers.ccsds import import_ccsds

    return import_ccsds(p, p.name.split("_orekit")[0])


def _trick_seeds(_w: Path) -> list[tuple[dict[str, bytes], str]]:
    t = DATA / "trick"
    names = ["log_DR_typesBINARY.trk", "log_DR_typesASCII_Master.csv"]
    return [({n: (t / n).read_bytes()}, n) for n in names]


def _read_trick(p: Path):
    from dyncomp.importers.trick import read_trick

    return read_trick(p)


def _read_jeod(p: Path):
    from dyncomp.importers.jeod import import_jeod_csv

    scenario = "RUN_6B" if "RUN_6B" in p.name else "RUN_3B"
    return import_jeod_csv(p, scenario)


def _read_log(p: Path):
    from dyncomp.logio import read_log

    return read_log(p)


def _read_toml(p: Path):
    from dyncomp.catalogue import resolve_file

    sc = resolve_file(p)
    sc.to_engine_config("reference")
    return sc


def _read_gfc(p: Path):
    from dyncomp import _core
    from dyncomp.catalogue import read_gfc_header

    read_gfc_header(p)
    return _core.load_gfc(p)


def _parquet_structured(rng: random.Random, files: dict[str, bytes], main: str):
    """Rewrite the Parquet log as a valid file (valid checksums and content hash) with an edit
    of its metadata or columns, so that the validation behind the integrity checks is hit."""
    import io

    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    from dyncomp.logio import PARQUET_HASH_KEY, content_sha256

    table = pq.read_table(io.BytesIO(files[main]))
    meta = json.loads(table.schema.metadata[b"dyncomp"])
    cols = {n: table.column(n).to_numpy().copy() for n in table.column_names}
    op = rng.randrange(4)
    if op == 0:
        _edit_json(rng, meta)
    elif op == 1:
        name = rng.choice(list(cols))
        arr = cols[name]
        arr[rng.randrange(len(arr))] = rng.choice(EDGE_FLOATS)
    elif op == 2:
        name = rng.choice(list(cols))
        new = rng.choice([name.upper(), name + "_km", "x_" + name, "t", name[:-1], "\udcff"])
        cols = {(new if k == name else k): v for k, v in cols.items()}
    else:
        n = len(cols["t_s"])
        keep = sorted(rng.sample(range(n), rng.randrange(0, n)))
        cols = {k: v[keep] for k, v in cols.items()}
    raw = json.dumps(meta).encode()
    arrays = [(k, np.asarray(v, dtype=np.float64)) for k, v in cols.items()]
    try:
        t = pa.table({k: v for k, v in arrays})
    except Exception:
        return files
    md = {b"dyncomp": raw, PARQUET_HASH_KEY: content_sha256(raw, arrays).encode()}
    t = t.replace_schema_metadata(md)
    buf = io.BytesIO()
    pq.write_table(t, buf, write_page_checksum=True)
    return {**files, main: buf.getvalue()}


def _csv_structured(rng: random.Random, files: dict[str, bytes], main: str):
    """Edit the sidecar's JSON (hash kept valid) or a cell of the CSV (hash updated)."""
    import hashlib

    side = next(k for k in files if k.endswith(".meta.json"))
    meta = json.loads(files[side])
    data = files[main]
    if rng.random() < 0.5:
        _edit_json(rng, meta)
    else:
        data = _numeric_edit(rng, data)
    meta["csv_sha256"] = hashlib.sha256(data).hexdigest()
    return {main: data, side: json.dumps(meta).encode()}


register(Reader("jeod-csv", _jeod_seeds, _read_jeod, compare=True))
register(Reader("csv+sidecar", lambda w: _our_seeds(w, ".csv"), _read_log, True, _csv_structured))
register(
    Reader("parquet", lambda w: _our_seeds(w, ".parquet"), _read_log, True, _parquet_structured)
)
register(Reader("scenario-toml", _toml_seeds, _read_toml))
register(Reader("gfc", _gfc_seeds, _read_gfc))
register(Reader("ccsds", _ccsds_seeds, _read_ccsds, compare=True))
register(Reader("trick-trk", _trick_seeds, _read_trick))

# --------------------------------------------------------------------------------------
# mutations
# --------------------------------------------------------------------------------------

EDGE_NUMBERS = [
    b"nan",
    b"inf",
    b"-inf",
    b"1e308",
    b"-1e308",
    b"1e309",
    b"5e-324",
    b"0",
    b"-0",
    b"",
    b"1_0",
    b"0x10",
    b"1e999999",
    b"9" * 400,
    b"-",
    b".",
    b"1e",
    b"\xd9\xa3",
    b"24",
    b"13",
    b"0000",
    b"1000000000",
    b"100000",
    b"-1",
    b"2007-13-45",
    b"true",
    b'"s"',
    b"[]",
    b"5.7e306",
    b"1.7976931348623157e308",
]
EDGE_FLOATS = [
    float("nan"),
    float("inf"),
    -float("inf"),
    1e308,
    -1e308,
    5e-324,
    0.0,
    -0.0,
    5.7e306,
    1.0,
    -1.0,
    2.0,
]
EDGE_JSON = [
    None,
    True,
    "",
    "x",
    "2007-13-45T00:00:00Z",
    "2007-11-20T24:00:00Z",
    "0000-01-01T00:00:00Z",
    0,
    -1,
    1e308,
    10**400,
    [],
    {},
    [1, 2],
    {"a": 1},
    "0" * 64,
    "t_s",
    ["t_s"],
    ["q_j2000_body_s"],
    {"time_s": "x", "columns": 3},
]


def _numeric_edit(rng: random.Random, b: bytes) -> bytes:
    import re

    spans = [m.span() for m in re.finditer(rb"-?\d+(\.\d+)?([eE][-+]?\d+)?", b[:200000])]
    if not spans:
        return b
    lo, hi = rng.choice(spans)
    return b[:lo] + rng.choice(EDGE_NUMBERS) + b[hi:]


def _edit_json(rng: random.Random, doc) -> None:
    """Delete, replace or add one key somewhere inside a JSON object (in place)."""
    node = doc
    for _ in range(rng.randrange(4)):
        kids = [k for k, v in node.items() if isinstance(v, dict)] if isinstance(node, dict) else []
        if not kids:
            break
        node = node[rng.choice(kids)]
    if not isinstance(node, dict) or not node:
        return
    key = rng.choice(list(node))
    op = rng.randrange(3)
    if op == 0:
        del node[key]
    elif op == 1:
        node[key] = rng.choice(EDGE_JSON)
    else:
        node[rng.choice(["x_extra", "bogus", key + "_"])] = rng.choice(EDGE_JSON)


def _lines(b: bytes) -> list[bytes]:
    return b.split(b"\n")


def mutate_bytes(rng: random.Random, b: bytes) -> bytes:
    if not b:
        return bytes([rng.randrange(256)])
    op = rng.randrange(12)
    n = len(b)
    if op == 0:  # bit flips
        a = bytearray(b)
        for _ in range(rng.randint(1, 8)):
            i = rng.randrange(n)
            a[i] ^= 1 << rng.randrange(8)
        return bytes(a)
    if op == 1:  # random bytes
        a = bytearray(b)
        for _ in range(rng.randint(1, 4)):
            a[rng.randrange(n)] = rng.randrange(256)
        return bytes(a)
    if op == 2:  # truncation
        return b[: rng.randrange(n)]
    if op == 3:  # delete a range
        i = rng.randrange(n)
        return b[:i] + b[i + rng.randint(1, 64) :]
    if op == 4:  # duplicate a range
        i = rng.randrange(n)
        return b[:i] + b[i : i + rng.randint(1, 256)] + b[i:]
    ls = _lines(b)
    if op == 5:  # delete lines
        i = rng.randrange(len(ls))
        return b"\n".join(ls[:i] + ls[i + rng.randint(1, 3) :])
    if op == 6:  # duplicate / swap lines
        i, j = rng.randrange(len(ls)), rng.randrange(len(ls))
        if rng.random() < 0.5:
            ls.insert(j, ls[i])
        else:
            ls[i], ls[j] = ls[j], ls[i]
        return b"\n".join(ls)
    if op == 7:  # column edit: drop / duplicate the j-th comma field on every line
        j = rng.randrange(8)
        out = []
        for line in ls:
            f = line.split(b",")
            if j < len(f):
                if rng.random() < 0.5:
                    del f[j]
                else:
                    f.insert(j, f[j])
            out.append(b",".join(f))
        return b"\n".join(out)
    if op == 8 or op == 9:  # numeric edge values
        return _numeric_edit(rng, b)
    if op == 10:  # header edit: rename / annotate a field of the first line
        f = ls[0].split(b",")
        j = rng.randrange(len(f))
        f[j] = rng.choice(
            [
                f[j] + b" {km}",
                f[j] + b" {d}",
                f[j] + b" {furlong}",
                f[j].upper(),
                b"",
                f[0],
                f[j] + b"\xff",
                b"\xef\xbb\xbf" + f[j],
                f[j] + b" {",
            ]
        )
        ls[0] = b",".join(f)
        return b"\n".join(ls)
    # metadata-ish edit: a `key value` or `key = value` line gets an edge value
    i = rng.randrange(len(ls))
    parts = ls[i].split(b" ", 1)
    ls[i] = parts[0] + b" " + rng.choice(EDGE_NUMBERS)
    return b"\n".join(ls)


def make_input(reader: Reader, seeds, seed: int, k: int) -> tuple[dict[str, bytes], str, int]:
    """The k-th mutated input of a reader: (files, main file name, seed index)."""
    rng = random.Random(f"{seed}:{reader.name}:{k}")
    si = rng.randrange(len(seeds))
    files, main = dict(seeds[si][0]), seeds[si][1]
    if reader.structured is not None and rng.random() < 0.3:
        try:
            return reader.structured(rng, files, main), main, si
        except Exception:
            pass
    for _ in range(rng.choice((1, 1, 1, 2, 3))):
        name = rng.choice(list(files)) if rng.random() < 0.3 else main
        files[name] = mutate_bytes(rng, files[name])
    return files, main, si


# --------------------------------------------------------------------------------------
# worker
# --------------------------------------------------------------------------------------


def _classify(reader: Reader, path: Path, seed_log) -> tuple[str, str]:
    from dyncomp import DyncompInputError, _core

    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        try:
            out = reader.read(path)
        except DyncompInputError:
            return "error", ""
        except _core.DyncompError as e:
            if str(path) in str(e) or path.name in str(e):
                return "error", ""
            return "crash", "DyncompError without the file name: " + traceback.format_exc()
        except Exception:
            return "crash", traceback.format_exc()
        if reader.compare and seed_log is not None:
            from dyncomp.compare.engine import compare_logs

            try:
                res = compare_logs(out, seed_log, "AUTO")
                res.to_dict()
                res.exit_code()
            except DyncompInputError:
                return "accepted", ""
            except Exception:
                return "crash", "compare of an accepted log: " + traceback.format_exc()
    return "accepted", ""


def worker(conn, seed: int) -> None:
    os.environ.setdefault("PYTHONHASHSEED", "0")
    from dyncomp.logio import read_log

    base = Path(tempfile.mkdtemp(prefix="dyncomp-fuzz-"))
    seeds, seed_logs = {}, {}
    for name, r in REGISTRY.items():
        seeds[name] = r.seeds(base)
        if r.compare:
            logs = []
            for files, main in seeds[name]:
                d = base / f"seedlog-{name}"
                d.mkdir(exist_ok=True)
                for fn, data in files.items():
                    (d / fn).write_bytes(data)
                logs.append(
                    read_log(d / main) if name in ("csv+sidecar", "parquet") else r.read(d / main)
                )
            seed_logs[name] = logs
    conn.send("ready")
    while True:
        job = conn.recv()
        if job is None:
            break
        name, k = job
        r = REGISTRY[name]
        files, main, si = make_input(r, seeds[name], seed, k)
        d = base / "case"
        shutil.rmtree(d, ignore_errors=True)
        d.mkdir()
        for fn, data in files.items():
            (d / fn).write_bytes(data)
        logs = seed_logs.get(name)
        outcome, detail = _classify(r, d / main, logs[si] if logs else None)
        conn.send((outcome, detail[-3000:]))
    shutil.rmtree(base, ignore_errors=True)


class Pool:
    def __init__(self, n: int, seed: int):
        self.ctx = mp.get_context("spawn")
        self.seed = seed
        self.slots = [self._start() for _ in range(n)]

    def _start(self):
        a, b = self.ctx.Pipe()
        p = self.ctx.Process(target=worker, args=(b, self.seed), daemon=True)
        p.start()
        if not a.poll(300) or a.recv() != "ready":
            raise RuntimeError("fuzz worker did not start")
        return [p, a, None, 0.0]  # process, conn, job, start time

    def restart(self, i: int) -> None:
        p = self.slots[i][0]
        p.kill()
        p.join(5)
        self.slots[i] = self._start()


def run(n: int, workers: int, seed: int, only: list[str], save: Path) -> dict:
    names = [x for x in REGISTRY if not only or x in only]
    jobs = [(names[k % len(names)], k // len(names)) for k in range(n)]
    counts = {x: Counter() for x in names}
    pool = Pool(workers, seed)
    todo = iter(jobs)
    t0 = time.perf_counter()
    try:
        _loop(pool, todo, counts, n, seed, save)
    except KeyboardInterrupt:  # report what ran so far
        print("interrupted: partial counts", file=sys.stderr)
    for s in pool.slots:
        try:
            s[1].send(None)
        except OSError:
            pass
        s[0].join(5)
        if s[0].is_alive():
            s[0].kill()
    return {"counts": {k: dict(v) for k, v in counts.items()}, "seconds": time.perf_counter() - t0}


def _loop(pool: Pool, todo, counts: dict, n: int, seed: int, save: Path) -> None:
    done, t0, last = 0, time.perf_counter(), time.perf_counter()
    active = True
    while active or any(s[2] is not None for s in pool.slots):
        for s in pool.slots:
            if s[2] is None and active:
                job = next(todo, None)
                if job is None:
                    active = False
                    continue
                s[1].send(job)
                s[2], s[3] = job, time.perf_counter()
        for i, s in enumerate(pool.slots):
            p, conn, job, start = s
            if job is None:
                continue
            outcome = detail = None
            try:
                if conn.poll(0.002):
                    outcome, detail = conn.recv()
                elif not p.is_alive():
                    outcome, detail = "crash", f"worker died (exit code {p.exitcode})"
                elif time.perf_counter() - start > HANG_S:
                    outcome, detail = "hang", f"no answer after {HANG_S} s"
            except (EOFError, OSError):
                p.join(1)
                outcome, detail = "crash", f"worker died (exit code {p.exitcode})"
            if outcome is None:
                continue
            counts[job[0]][outcome] += 1
            done += 1
            s[2] = None
            if outcome in ("crash", "hang"):
                _save(save, job, seed, detail)
                if outcome == "hang" or not p.is_alive():
                    pool.restart(i)
        if time.perf_counter() - last > 30:
            last = time.perf_counter()
            print(f"  {done}/{n} inputs, {done / (last - t0):.0f}/s", file=sys.stderr)


def _save(save: Path, job, seed: int, detail: str) -> None:
    name, k = job
    r = REGISTRY[name]
    d = save / f"{name}-{k}"
    d.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as w:
        files, main, _ = make_input(r, r.seeds(Path(w)), seed, k)
    for fn, data in files.items():
        (d / fn).write_bytes(data)
    (d / "outcome.txt").write_text(
        f"reader {name}, input {k}, seed {seed}, main {main}\n{detail}\n"
    )


def replay(folder: Path) -> int:
    """Run every saved finding (``<reader>-<k>/`` with its input files) through its reader
    in this process; prints the outcome of each, returns 1 if any still crashes."""
    bad = 0
    for d in sorted(p for p in folder.iterdir() if p.is_dir()):
        name = d.name.rsplit("-", 1)[0]
        main = (d / "outcome.txt").read_text().split("main ", 1)[1].split("\n", 1)[0].strip()
        outcome, detail = _classify(REGISTRY[name], d / main, None)
        bad += outcome == "crash"
        print(f"{d.name}: {outcome}{(' ' + detail.strip().splitlines()[-1]) if detail else ''}")
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=100000, help="number of inputs (all readers)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--only", default="", help="comma-separated reader names")
    ap.add_argument("--save", default="fuzz-findings", help="folder for crashes and hangs")
    ap.add_argument("--json", help="write the counts as JSON here")
    ap.add_argument("--replay", help="run the saved findings of this folder again and exit")
    a = ap.parse_args(argv)
    if a.replay:
        return replay(Path(a.replay))
    only = [x for x in a.only.split(",") if x]
    res = run(a.n, a.workers, a.seed, only, Path(a.save))
    print(f"{'reader':<15} {'inputs':>7} {'error':>7} {'accepted':>8} {'crash':>6} {'hang':>5}")
    tot = Counter()
    for name, cd in res["counts"].items():
        c = Counter(cd)
        tot.update(c)
        total = sum(c.values())
        print(
            f"{name:<15} {total:>7} {c['error']:>7} {c['accepted']:>8} {c['crash']:>6} {c['hang']:>5}"
        )
    print(
        f"{'all':<15} {sum(tot.values()):>7} {tot['error']:>7} {tot['accepted']:>8} "
        f"{tot['crash']:>6} {tot['hang']:>5}   ({res['seconds']:.0f} s, seed {a.seed})"
    )
    if a.json:
        Path(a.json).write_text(json.dumps(res, indent=1))
    return 1 if tot["crash"] or tot["hang"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
