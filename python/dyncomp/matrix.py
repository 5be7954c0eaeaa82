"""The N-federate matrix: every pair of federates of every scenario compared, and per scenario
and criterion a federate x federate table of the maximum difference and the margin.

* :func:`compare_all` compares every pair (i < j, in the order given) of the logs of each
  scenario with :func:`dyncomp.compare.compare_logs`, exactly as ``dyncomp compare A B`` does,
  and attaches the likely causes of each FAIL.
* :func:`read_submissions` reads a submissions folder: one subfolder per federate (its name
  is the federate's), one log per scenario in any format dyncomp reads (see
  :func:`read_submission`).
* :func:`matrix_doc` is the matrix of a :class:`~dyncomp.results.ResultSet` as data (the
  ``matrix`` of the JSON report; the terminal, JUnit and HTML reports are drawn from it): per
  scenario the federates, the cells a federate did not run (and why), and per criterion a
  symmetric table of cells (value, unit, tolerance, margin, verdict, time of max, the RNP
  criterion's P/N/R split, the anchor of the pair's section in the HTML report).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from dyncomp import DyncompInputError
from dyncomp.logio import FederateLog
from dyncomp.results import Comparison, ResultSet, federate_of, jsonable

MATRIX_SCHEMA = "dyncomp-matrix/1"

#: file endings a submission may have (CCSDS messages: KVN or XML)
CCSDS_SUFFIXES = (".oem", ".aem", ".kvn", ".xml")


# ------------------------------------------------------------------------------ comparing
def federate_name(log: FederateLog) -> str:
    return str(log.meta.get("federate", "?"))


def unique_names(logs: Sequence[FederateLog], names: Sequence[str] | None = None) -> list[str]:
    """A distinct name per log: the given one or the log's federate, then "#2", "#3" on a
    repeated name."""
    base = list(names) if names is not None else [federate_name(lg) for lg in logs]
    out: list[str] = []
    for n in base:
        name, k = n, 1
        while name in out:
            k += 1
            name = f"{n}#{k}"
        out.append(name)
    return out


def label(name: str, log: FederateLog) -> str:
    """A comparison's label: the federate's name and the file its log came from."""
    return f"{name} ({log.source})" if log.source else name


def compare_pair(
    a: FederateLog,
    b: FederateLog,
    criteria: str = "AUTO",
    names: tuple[str, str] | None = None,
    causes: bool = True,
) -> Comparison:
    """``dyncomp compare A B`` (labels with the names given), with the likely causes of a
    FAIL attached."""
    from dyncomp.compare import compare_logs
    from dyncomp.report.details import attach_causes

    res = compare_logs(a, b, criteria)
    if names is not None:
        res.label_a, res.label_b = label(names[0], a), label(names[1], b)
    if causes:
        attach_causes(res, a, b)
    return res


def scenario_of(log: FederateLog) -> str:
    sc = log.meta.get("scenario")
    if not sc:
        raise DyncompInputError(f"{log.source or log.label}: the metadata names no scenario")
    return str(sc)


def compare_all(
    logs: Sequence[FederateLog],
    names: Sequence[str] | None = None,
    criteria: str = "AUTO",
) -> tuple[list[Comparison], list[str]]:
    """Every pair (i < j) of the logs of each scenario compared; notes (a scenario with one
    log only). ``names``: the federate of each log (default: its metadata's)."""
    names = list(names) if names is not None else [federate_name(lg) for lg in logs]
    by: dict[str, list[tuple[str, FederateLog]]] = {}
    for n, lg in zip(names, logs, strict=True):
        by.setdefault(scenario_of(lg), []).append((n, lg))
    out: list[Comparison] = []
    notes: list[str] = []
    for sc, group in by.items():
        # a name given twice within a scenario: "#2", "#3"
        uniq = unique_names([lg for _, lg in group], [n for n, _ in group])
        group = list(zip(uniq, (lg for _, lg in group), strict=True))
        if len(group) < 2:
            notes.append(f"{sc}: one log only ({group[0][0]}), nothing to compare it with")
        for i in range(len(group)):
            for j in range(i + 1, len(group)):
                (na, la), (nb, lb) = group[i], group[j]
                out.append(compare_pair(la, lb, criteria, (na, nb)))
    return out, notes


# ------------------------------------------------------------------------------ submissions
def _scenario_prefix(name: str, ids: Sequence[str]) -> str | None:
    """The catalogue scenario a file name starts with (the longest id followed by "." or
    "_": RUN_6C_VAL before RUN_6C)."""
    best = None
    for sid in ids:
        if name.startswith(sid) and name[len(sid) : len(sid) + 1] in (".", "_"):
            if best is None or len(sid) > len(best):
                best = sid
    return best


def _is_log_file(p: Path) -> bool:
    n = p.name.lower()
    if not p.is_file() or n.startswith(".") or n.endswith(".meta.json") or n.endswith(".toml"):
        return False
    return p.suffix.lower() in (".parquet", ".csv", ".trk", *CCSDS_SUFFIXES)


def read_submission(files: Sequence[Path], scenario: str) -> FederateLog:
    """One federate's log of one scenario from its file(s), in any format dyncomp reads:

    - ``.parquet``, or ``.csv`` with its ``.meta.json`` sidecar: the interchange format;
    - ``.csv`` with a ``<name>.map.toml`` beside it: a mapped CSV (``dyncomp import csv``);
    - any other ``.csv``: JEOD/Trick SIM_dyncomp ASCII logs (several files of one run, e.g.
      the state and the Earth orientation, are joined on their common rows);
    - ``.trk``: a Trick data recording with JEOD's variable names;
    - ``.oem``, ``.aem``, ``.kvn``, ``.xml``: CCSDS OEM and/or AEM (an OEM and an AEM merge).
    """
    from dyncomp.logio import read_log, sidecar_path

    files = sorted(files)
    kinds = []
    for f in files:
        suf = f.suffix.lower()
        if suf == ".parquet" or (suf == ".csv" and sidecar_path(f).is_file()):
            kinds.append("log")
        elif suf == ".csv" and f.with_name(f.stem + ".map.toml").is_file():
            kinds.append("mapped")
        elif suf == ".csv":
            kinds.append("jeod")
        elif suf == ".trk":
            kinds.append("trick")
        else:
            kinds.append("ccsds")
    kind = kinds[0]
    if len(files) > 1 and (set(kinds) != {kind} or kind not in ("jeod", "ccsds")):
        raise DyncompInputError(
            f"{files[0].parent}: {len(files)} files for {scenario} "
            f"({', '.join(f.name for f in files)}); give one log per scenario (several files "
            "only for JEOD ASCII logs of one run, or an OEM and an AEM)"
        )
    if kind == "log":
        return read_log(files[0])
    if kind == "mapped":
        from dyncomp.importers.mapped import import_mapped

        return import_mapped(files[0], files[0].with_name(files[0].stem + ".map.toml"))
    if kind == "trick":
        from dyncomp.importers.trick import import_trick

        return import_trick(files[0], scenario, preset="jeod")
    if kind == "ccsds":
        from dyncomp.importers.ccsds import import_ccsds

        return import_ccsds([str(f) for f in files], scenario)
    from dyncomp.importers.jeod import import_jeod_csv, merge_logs

    # the state file first: the others (Earth orientation, aerodynamics) join onto it
    files.sort(key=lambda f: "_log_state" not in f.name)
    logs = [import_jeod_csv(f, scenario) for f in files]
    merged = logs[0]
    for other in logs[1:]:
        merged = merge_logs(merged, other)
    return merged


def read_submissions(folder: str | Path) -> tuple[list[FederateLog], list[str]]:
    """The logs of a submissions folder (one subfolder per federate, files named after the
    scenario: ``RUN_2.parquet``, ``RUN_2.orekit.parquet``, ``RUN_3B_log_state_ASCII.csv``,
    ``RUN_2.oem``); the federate of each log is its subfolder's name. Raises
    :class:`DyncompInputError` naming the folder or file at fault."""
    from dyncomp.catalogue import list_scenarios

    root = Path(folder)
    if not root.is_dir():
        raise DyncompInputError(
            f"{root}: no such folder (a submissions folder holds one "
            "subfolder per federate, one log per scenario in each)"
        )
    subs = sorted(p for p in root.iterdir() if p.is_dir() and not p.name.startswith("."))
    if not subs:
        raise DyncompInputError(f"{root}: no federate subfolder (one per federate expected)")
    ids = [s.id for s in list_scenarios()]
    logs: list[FederateLog] = []
    names: list[str] = []
    for sub in subs:
        groups: dict[str, list[Path]] = {}
        for f in sorted(sub.iterdir()):
            if not _is_log_file(f):
                continue
            sc = _scenario_prefix(f.name, ids)
            if sc is None:
                raise DyncompInputError(
                    f"{f}: the file name does not start with a scenario id of the catalogue "
                    "(e.g. RUN_2.parquet, RUN_3B_log_state_ASCII.csv)"
                )
            groups.setdefault(sc, []).append(f)
        if not groups:
            raise DyncompInputError(f"{sub}: no log in this federate's folder")
        for sc, files in groups.items():
            log = read_submission(files, sc)
            if log.meta.get("scenario") != sc:
                raise DyncompInputError(
                    f"{files[0]}: the metadata's scenario {log.meta.get('scenario')!r} is not "
                    f"the file name's {sc}"
                )
            log.meta["federate"] = sub.name
            logs.append(log)
            names.append(sub.name)
    return logs, names


# ------------------------------------------------------------------------------ the matrix
def anchor(scenario: str, a: str, b: str) -> str:
    """The HTML id of a pair's section (letters, digits, "-" and "_" only)."""
    return re.sub(r"[^A-Za-z0-9_-]+", "-", f"pair-{scenario}-{a}-vs-{b}").strip("-")


def federates_of(rs: ResultSet) -> dict[str, list[str]]:
    """The federates of each scenario, in the order they first appear."""
    out: dict[str, list[str]] = {}
    for c in rs.comparisons:
        fl = out.setdefault(c.scenario, [])
        for lab in (c.label_a, c.label_b):
            f = federate_of(lab)
            if f not in fl:
                fl.append(f)
    for sc, fed, _ in rs.refused:
        fl = out.setdefault(sc, [])
        if fed not in fl:
            fl.append(fed)
    return out


def wants_matrix(rs: ResultSet) -> bool:
    """A scenario with three or more federates, or a federate that did not run one: the
    reports then show the matrix."""
    return bool(rs.refused) or any(len(f) >= 3 for f in federates_of(rs).values())


def _cell(c: Comparison, f, a: str, b: str) -> dict[str, Any]:
    from dyncomp.report.details import rnp_split

    cell = {
        "a": a,
        "b": b,
        "value": f.value,
        "unit": f.unit,
        "tolerance": f.tolerance,
        "margin": f.margin,
        "verdict": f.verdict.value,
        "binding": f.binding,
        "t_of_max_s": f.t_of_max_s,
        "reason": f.reason,
        "anchor": anchor(c.scenario, a, b),
    }
    split = rnp_split(f)
    if split:
        cell["rnp"] = split
    return cell


def matrix_doc(rs: ResultSet) -> dict[str, Any]:
    """The matrix of a result set as data: ``scenarios`` -> scenario -> ``federates``,
    ``refused`` (federate -> why it has no log), ``criteria`` (in the order met) -> id ->
    ``description``, ``unit``, ``tolerance``, ``kind``, ``cells``: a federates x federates
    list of lists, ``cells[i][j]`` the pair (i, j) (the same comparison as (j, i); None on
    the diagonal and for a pair not compared)."""
    feds = federates_of(rs)
    doc: dict[str, Any] = {"schema": MATRIX_SCHEMA, "scenarios": {}}
    for sc, fl in feds.items():
        idx = {f: k for k, f in enumerate(fl)}
        crits: dict[str, dict[str, Any]] = {}
        for c in rs.comparisons:
            if c.scenario != sc:
                continue
            a, b = federate_of(c.label_a), federate_of(c.label_b)
            for f in c.findings:
                ent = crits.setdefault(
                    f.id,
                    {
                        "description": f.description,
                        "unit": f.unit,
                        "tolerance": f.tolerance,
                        "kind": f.kind,
                        "cells": [[None] * len(fl) for _ in fl],
                    },
                )
                ent["cells"][idx[a]][idx[b]] = _cell(c, f, a, b)
                ent["cells"][idx[b]][idx[a]] = _cell(c, f, a, b)
        refused = {fed: why for s, fed, why in rs.refused if s == sc}
        doc["scenarios"][sc] = {"federates": fl, "refused": refused, "criteria": crits}
    return jsonable(doc)


def matrix_main(argv: list[str]) -> int:
    """``dyncomp matrix DIR [--criteria C] [--json F] [--junit F] [--html F]``."""
    import argparse
    import sys

    p = argparse.ArgumentParser(
        prog="dyncomp matrix",
        description="Compare every pair of federates of a submissions folder (one subfolder "
        "per federate, one log per scenario) and report the federate x federate matrix.",
    )
    p.add_argument("dir", metavar="DIR", help="the submissions folder")
    p.add_argument("--criteria", default="AUTO", help="AUTO (by scenario), TC1..TC10, FULL")
    p.add_argument("--json", metavar="F", help="write the results and the matrix as JSON")
    p.add_argument("--junit", metavar="F", help="JUnit XML: one case per pair x criterion")
    p.add_argument("--html", metavar="F", help="HTML: heat maps and every pair's plots")
    try:
        args = p.parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    from dyncomp.report import report_all

    try:
        logs, names = read_submissions(args.dir)
        comps, notes = compare_all(logs, names, args.criteria)
    except DyncompInputError as e:
        print(f"dyncomp matrix: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        from dyncomp.errors import os_error_line

        print(f"dyncomp matrix: error: {os_error_line(e)}", file=sys.stderr)
        return 2
    rs = ResultSet(comps, notes=notes, title=f"dyncomp matrix {Path(args.dir).name}")
    return report_all(rs, args, "dyncomp matrix")


__all__ = [
    "MATRIX_SCHEMA",
    "anchor",
    "compare_all",
    "compare_pair",
    "federates_of",
    "matrix_doc",
    "matrix_main",
    "read_submission",
    "read_submissions",
    "wants_matrix",
]
