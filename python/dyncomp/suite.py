"""`dyncomp suite`: every scenario whose models exist, on the reference federates and the analytic
one, compared pair by pair against the paper's criteria, with one report.

Pairs compared for each scenario:
- reference vs analytic, where the analytic federate is a valid reference (point-mass Earth,
  no other force);
- reference vs reference-parity (the fast integrator against the JEOD-parity one);
- reference and reference-parity vs JEOD's logged rows, when ``--jeod-dir`` points at a folder of
  JEOD/Trick ASCII logs named ``<RUN>_log_state_ASCII.csv`` (a given folder that does not exist,
  or holds no such file, is an input error: exit 2, rather than a suite that silently compares
  nothing with JEOD).

JEOD's rows come in up to three files per run: the state (``<RUN>_log_state_ASCII.csv``), the
Earth orientation (``RUN_6B_log_Earth_RNP_ascii.csv``: R, N, P and T_j2000_to_ecef depend only
on time, and every run has the same epoch, so RUN_6B's file serves every run) and, for RUN_6B,
the aerodynamics (``RUN_6B_log_aero.csv``: density and aero force). The files were logged on
different windows, and a log may not hold NaN, so the suite does TWO comparisons against JEOD:

- ``jeod`` = the state file alone, on all its rows (criteria needing the Earth orientation,
  e.g. RUN_3B's planet-fixed position, are NOT_COMPARABLE there: no T_j2000_to_ecef);
- ``jeod state+RNP`` (``+aero`` for RUN_6B) = the inner join of the files
  (:func:`dyncomp.importers.jeod.merge_logs`), on their common rows only: r_ecef is derived
  from JEOD's own logged T_j2000_to_ecef and r_j2000 (RUN_3B's pos_ecef criterion), and
  RUN_6B's density and aero force become comparable.

Then the analytic checks of CRITERIA.md (:mod:`dyncomp.analytic.checks`) run on the logs of each
reference federate (reference and reference-parity) for the scenarios run; a failing pass check
fails the suite like a failing comparison.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO

from dyncomp import DyncompInputError
from dyncomp.catalogue import list_scenarios, load_scenario
from dyncomp.catalogue.scenario import TRANSLATIONAL_FORCE_MODELS
from dyncomp.federates import FEDERATES, check_models
from dyncomp.logio import FederateLog, write_log


@dataclass
class SuiteOutcome:
    results: list = field(default_factory=list)
    skipped: list[tuple[str, str]] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)
    checks: list = field(default_factory=list)
    #: remarks for the terminal (e.g. scenarios run without JEOD rows to compare with)
    notes: list[str] = field(default_factory=list)

    #: indices into ``results`` of comparisons against imported peer logs (e.g. JEOD's rows)
    peer_results: set[int] = field(default_factory=set)

    def result_ok(self, k: int) -> bool:
        """A comparison of dyncomp's own federates must pass completely. Against an imported
        peer log a criterion whose column the peer never logged is "not comparable": the
        comparison stays INCOMPLETE in every report, but only a FAIL fails the suite."""
        r = self.results[k]
        return r.passed or (k in self.peer_results and r.status == "INCOMPLETE")

    @property
    def passed(self) -> bool:
        return (
            bool(self.results)
            and not self.skipped
            and all(self.result_ok(k) for k in range(len(self.results)))
            and all(c.passed for c in self.checks)
        )


class Progress:
    """A one-line progress bar on a terminal, plain lines otherwise."""

    def __init__(self, total: int, stream: TextIO | None = None) -> None:
        self.total = max(total, 1)
        self.done = 0
        # resolved at call time: sys.stderr may be replaced (pytest capture) after import
        stream = sys.stderr if stream is None else stream
        self.stream = stream
        self.tty = hasattr(stream, "isatty") and stream.isatty()

    def step(self, label: str) -> None:
        self.done += 1
        width = 30
        filled = int(width * self.done / self.total)
        bar = "#" * filled + "-" * (width - filled)
        line = f"[{bar}] {self.done}/{self.total} {label}"
        if self.tty:
            self.stream.write("\r" + line[:110].ljust(110))
            if self.done >= self.total:
                self.stream.write("\n")
        else:
            self.stream.write(line + "\n")
        self.stream.flush()


#: the federates whose logs the analytic checks are run on
CHECK_FEDERATES = ("reference", "reference-parity")


def _analytic_applies(scenario) -> bool:
    return not (
        set(TRANSLATIONAL_FORCE_MODELS) & set(scenario.required_models())
    ) and scenario.test_case in (
        "TC1",
        "TC2",
    )


JEOD_STATE_PATTERN = "<RUN>_log_state_ASCII.csv"
#: JEOD's Earth-orientation rows: a function of time only, same epoch in every run
JEOD_RNP_FILE = "RUN_6B_log_Earth_RNP_ascii.csv"
#: JEOD's aerodynamics rows (density, aero force) per run
JEOD_AERO_FILES = {"RUN_6B": "RUN_6B_log_aero.csv"}


def _jeod_run(scenario_id: str) -> str | None:
    """The JEOD run whose rows belong to a scenario. JEOD's RUN_6C rows were made with the
    48-s burn, so they belong to RUN_6C_VAL, not to RUN_6C."""
    if scenario_id == "RUN_6C":
        return None
    return "RUN_6C" if scenario_id == "RUN_6C_VAL" else scenario_id


def _jeod_state_file(jeod_dir: Path, scenario_id: str) -> Path | None:
    """JEOD's state log for a scenario (None: JEOD has no rows of this scenario)."""
    run = _jeod_run(scenario_id)
    return None if run is None else jeod_dir / f"{run}_log_state_ASCII.csv"


def check_jeod_dir(jeod_dir: Path) -> None:
    """Refuse a --jeod-dir that does not exist or holds no JEOD state log."""
    if not jeod_dir.is_dir():
        raise DyncompInputError(
            f"--jeod-dir {jeod_dir}: no such folder (it should hold JEOD's ASCII logs named "
            f"{JEOD_STATE_PATTERN}, e.g. the package's data/jeod)"
        )
    if not any(jeod_dir.glob("*_log_state_ASCII.csv")):
        raise DyncompInputError(
            f"--jeod-dir {jeod_dir}: no JEOD state log in this folder (expected files named "
            f"{JEOD_STATE_PATTERN}, e.g. RUN_3B_log_state_ASCII.csv)"
        )


def jeod_logs(jeod_dir: Path, scenario_id: str) -> dict[str, FederateLog]:
    """JEOD's rows of a scenario as logs to compare with: ``{"jeod": state}`` and, when the
    Earth-RNP (and, for RUN_6B, aero) files are there, ``{"jeod state+RNP[+aero]": inner
    join}`` (module docstring). Empty when JEOD has no state log of the scenario."""
    from dyncomp.importers.jeod import import_jeod_csv, merge_logs

    state_file = _jeod_state_file(jeod_dir, scenario_id)
    if state_file is None or not state_file.is_file():
        return {}
    state = import_jeod_csv(state_file, scenario_id)
    out = {"jeod": state}
    merged, name = state, "jeod state"
    rnp_file = jeod_dir / JEOD_RNP_FILE
    if rnp_file.is_file():
        merged = merge_logs(merged, import_jeod_csv(rnp_file, scenario_id, kind="earth_rnp"))
        name += "+RNP"
    aero = JEOD_AERO_FILES.get(_jeod_run(scenario_id) or "")
    if aero is not None and (jeod_dir / aero).is_file():
        merged = merge_logs(merged, import_jeod_csv(jeod_dir / aero, scenario_id, kind="aero"))
        name += "+aero"
    if merged is not state:
        merged.meta["federate"] = name
        out[name] = merged
    return out


def run_suite(
    out_dir: Path,
    scenario_ids: Iterable[str] | None = None,
    jeod_dir: Path | None = None,
    stream: TextIO | None = None,
) -> SuiteOutcome:
    from dyncomp.analytic.checks import run_checks
    from dyncomp.compare import compare_logs
    from dyncomp.report import write_html, write_json, write_junit

    if jeod_dir is not None:
        check_jeod_dir(jeod_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    # A report of an earlier run must not stand beside the logs of this one if it fails.
    for stale in ("summary.json", "junit.xml", "report.html"):
        (out_dir / stale).unlink(missing_ok=True)
    ids = list(scenario_ids) if scenario_ids else [s.id for s in list_scenarios()]
    plan: list[tuple[object, list[str]]] = []
    outcome = SuiteOutcome()
    for sid in ids:
        scenario = load_scenario(sid)
        try:
            check_models(scenario)
            # Resolving the engine configuration locates the data files (gravity field).
            scenario.to_engine_config("reference")
        except DyncompInputError as exc:
            outcome.skipped.append((sid, str(exc)))
            continue
        feds = ["reference", "reference-parity"]
        if _analytic_applies(scenario):
            feds.append("analytic")
        plan.append((scenario, feds))
    progress = Progress(sum(len(f) for _, f in plan), stream)
    check_logs: dict[tuple[str, str], FederateLog] = {}
    for scenario, feds in plan:
        logs: dict[str, FederateLog] = {}
        for fed in feds:
            t0 = time.perf_counter()
            log = FEDERATES[fed].run(scenario, None)
            outcome.timings[f"{scenario.id}.{fed}"] = time.perf_counter() - t0
            write_log(log, out_dir / "logs" / f"{scenario.id}.{fed}.parquet")
            logs[fed] = log
            if fed in CHECK_FEDERATES:
                check_logs[(scenario.id, fed)] = log
            progress.step(f"{scenario.id} {fed} ({outcome.timings[f'{scenario.id}.{fed}']:.1f} s)")
        pairs = [("reference", "reference-parity")]
        if "analytic" in logs:
            pairs.insert(0, ("reference", "analytic"))
        peers = jeod_logs(jeod_dir, scenario.id) if jeod_dir is not None else {}
        logs.update(peers)
        if jeod_dir is not None and not peers:
            f = _jeod_state_file(jeod_dir, scenario.id)
            outcome.notes.append(
                f"no JEOD rows for {scenario.id}"
                + (f" (no {f.name} in {jeod_dir})" if f is not None else " (JEOD has none)")
            )
        pairs += [(a, p) for p in peers for a in ("reference", "reference-parity")]
        for a, b in pairs:
            if b in peers:
                outcome.peer_results.add(len(outcome.results))
            outcome.results.append(compare_logs(logs[a], logs[b]))
    ran = [sc.id for sc, _ in plan]
    for fed in CHECK_FEDERATES:
        t0 = time.perf_counter()
        outcome.checks += run_checks(ran, fed, check_logs)
        outcome.timings[f"analytic_checks.{fed}"] = time.perf_counter() - t0
    write_json(
        outcome.results, out_dir / "summary.json", checks=outcome.checks, not_run=outcome.skipped
    )
    write_junit(outcome.results, out_dir / "junit.xml", checks=outcome.checks)
    write_html(
        outcome.results,
        out_dir / "report.html",
        title="dyncomp suite",
        checks=outcome.checks,
        not_run=outcome.skipped,
    )
    return outcome


def suite_main(out_dir: str, scenarios: list[str] | None, jeod_dir: str | None) -> int:
    try:
        outcome = run_suite(Path(out_dir), scenarios or None, Path(jeod_dir) if jeod_dir else None)
    except DyncompInputError as exc:
        print(f"dyncomp suite: {exc}", file=sys.stderr)
        return 2
    from dyncomp.report import format_checks, render_terminal

    print(render_terminal(outcome.results))
    print(format_checks(outcome.checks))
    for sid, why in outcome.skipped:
        print(f"NOT RUN: {sid}: {why}")
    for note in outcome.notes:
        print(f"NOTE: {note}")
    print(f"report: {Path(out_dir) / 'report.html'}")
    n_pass = sum(r.passed for r in outcome.results)
    n_peer_inc = sum(1 for k in outcome.peer_results if outcome.results[k].status == "INCOMPLETE")
    n_fail = len(outcome.results) - n_pass - n_peer_inc
    print(
        f"{n_pass} comparisons passed, {n_fail} failed, {n_peer_inc} incomplete against peer "
        "logs (criteria whose columns the peer did not log)"
    )
    if outcome.skipped:
        print(f"{len(outcome.skipped)} scenarios not run (see NOT RUN above)")
    if outcome.checks:
        c_fail = sum(not c.passed for c in outcome.checks)
        c_pass = sum(c.status == "PASS" for c in outcome.checks)
        print(f"{c_pass} analytic checks passed, {c_fail} failed")
    return 0 if outcome.passed else 1
