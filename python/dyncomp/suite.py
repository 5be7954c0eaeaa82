"""`dyncomp suite`: every scenario whose models exist, on the reference federates and the analytic
one, compared pair by pair against the paper's criteria and with JEOD's logged rows, with one
report. Three stages:

1. **plan** (:func:`make_plan`) checks every input before anything runs (scenario ids, the
   JEOD folder and its files) and returns a :class:`SuitePlan`: data, serialisable to JSON
   (``plan.json`` in the output folder), so that another engine can execute it elsewhere. Its
   log jobs are keyed by the scenario's sha256 and the federate's name and version (an
   imported log: the sha256 of its files); its comparison jobs name two log keys; its check
   jobs a federate and its logs.
2. **execute** (:func:`execute`) produces every log of the plan, imports first (a peer file
   that cannot be read is known before the simulations run), then the federate runs; and
   :func:`evaluate` compares the pairs and runs the analytic checks into a
   :class:`~dyncomp.results.ResultSet`. A part that fails (a run, an import, a comparison) is
   recorded as a :class:`~dyncomp.results.Failure`; everything else goes on.
3. **report** (:func:`report`) writes ``report.html``, ``junit.xml`` and ``summary.json`` from
   the result set, always all three, with the failed parts marked.

Logs come from **log sources** (:class:`LogSource`): a federate that runs
(:class:`FederateSource`: reference, reference-parity, analytic) or a folder of logs to import
(:class:`JeodLogFolder`: JEOD's ASCII logs, by default the rows that ship with dyncomp in
``dyncomp/data/jeod``; :class:`LogFolder`: logs in the interchange format, ``--peer-logs``). Pairs compared for each scenario:

- reference vs analytic, where the analytic federate is a valid reference (point-mass Earth,
  no other force);
- reference vs reference-parity (the fast integrator against the JEOD-parity one);
- reference and reference-parity vs each log of a peer source.

JEOD's rows come in up to three files per run: the state (``<RUN>_log_state_ASCII.csv``), the
Earth orientation (``RUN_6B_log_Earth_RNP_ascii.csv``: R, N, P and T_j2000_to_ecef depend only
on time, and every run has the same epoch, so RUN_6B's file serves every run) and, for RUN_6B,
the aerodynamics (``RUN_6B_log_aero.csv``). The files were logged on different windows, and a
log may not hold NaN, so a JEOD folder gives two logs per run:

- ``jeod`` = the state file alone, on all its rows (criteria needing the Earth orientation,
  e.g. RUN_3B's planet-fixed position, are NOT_COMPARABLE there: no T_j2000_to_ecef);
- ``jeod state+RNP`` (``+aero`` for RUN_6B) = the inner join of the files
  (:func:`dyncomp.importers.jeod.merge_logs`), on their common rows only.

A comparison against a peer's log that stays INCOMPLETE (a criterion whose column the peer
never logged) is reported as such but does not fail the suite; a FAIL does. The analytic checks
of CRITERIA.md (:mod:`dyncomp.analytic.checks`) run on the logs of each reference federate; a
failing pass check fails the suite. Exit code: the most serious of 3 (a part failed in the
engine), 2 (a bad input was refused), 1 (a FAIL, an INCOMPLETE, a scenario not run), 0.
"""

from __future__ import annotations

import abc
import hashlib
import json
import sys
import time
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, TextIO

from dyncomp import DyncompInputError, __version__
from dyncomp.catalogue import Scenario, list_scenarios, load_scenario
from dyncomp.catalogue.scenario import TRANSLATIONAL_FORCE_MODELS
from dyncomp.federates import FEDERATES, check_models
from dyncomp.logio import FederateLog, atomic_write_text, write_log
from dyncomp.results import Failure, ResultSet

PLAN_SCHEMA = "dyncomp-suite-plan/1"

#: the reports a suite writes, in the order written (summary.json last: it records the others)
REPORT_FILES = ("report.html", "junit.xml", "summary.json")

#: the federates whose logs the analytic checks are run on, and that peers are compared with
CHECK_FEDERATES = ("reference", "reference-parity")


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


# ------------------------------------------------------------------------------ plan data
@dataclass(frozen=True)
class LogJob:
    """One log the suite needs: run by a federate (``kind = "run"``) or imported from files
    (``kind = "import"``; ``files``: (file name, file kind, sha256) in the source's folder).
    ``key`` = ``<scenario sha256>/<federate>@<version>``."""

    key: str
    source: str
    kind: str
    scenario: str
    scenario_sha256: str
    federate: str
    version: str
    files: tuple[tuple[str, str, str], ...] = ()

    @classmethod
    def make(
        cls, source: str, kind: str, scenario: Scenario, federate: str, version: str, files=()
    ):
        sha = scenario.sha256()
        return cls(
            f"{sha}/{federate}@{version}",
            source,
            kind,
            scenario.id,
            sha,
            federate,
            version,
            tuple(tuple(f) for f in files),
        )


@dataclass(frozen=True)
class CompareJob:
    """Log ``a`` against log ``b`` (log keys) under ``criteria``; ``peer``: b is an imported
    log of another tool."""

    scenario: str
    a: str
    b: str
    peer: bool = False
    criteria: str = "AUTO"


@dataclass(frozen=True)
class CheckJob:
    """The analytic checks of one federate on its logs (log keys)."""

    federate: str
    logs: tuple[str, ...]


@dataclass
class SuitePlan:
    """What a suite will do, as data (see the module docstring)."""

    sources: list[dict[str, Any]] = field(default_factory=list)
    logs: list[LogJob] = field(default_factory=list)
    comparisons: list[CompareJob] = field(default_factory=list)
    checks: list[CheckJob] = field(default_factory=list)
    not_run: list[tuple[str, str]] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    dyncomp_version: str = __version__
    #: (scenario, source, why) of the scenarios a peer tool does not run
    refused: list[tuple[str, str, str]] = field(default_factory=list)

    @property
    def scenarios(self) -> list[str]:
        """The scenarios that will run, in order."""
        return list(dict.fromkeys(j.scenario for j in self.logs if j.kind == "run"))

    def job(self, key: str) -> LogJob:
        return next(j for j in self.logs if j.key == key)

    def to_dict(self) -> dict[str, Any]:
        return {
            "schema": PLAN_SCHEMA,
            "dyncomp_version": self.dyncomp_version,
            "sources": self.sources,
            "logs": [asdict(j) for j in self.logs],
            "comparisons": [asdict(c) for c in self.comparisons],
            "checks": [asdict(c) for c in self.checks],
            "not_run": [{"scenario": s, "reason": r} for s, r in self.not_run],
            "notes": list(self.notes),
            "refused": [{"scenario": s, "federate": f, "reason": r} for s, f, r in self.refused],
        }

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=1)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> SuitePlan:
        if d.get("schema") != PLAN_SCHEMA:
            raise DyncompInputError(f"not a suite plan (schema {d.get('schema')!r})")
        return cls(
            sources=list(d["sources"]),
            logs=[
                LogJob(**{**j, "files": tuple(tuple(f) for f in j.get("files", ()))})
                for j in d["logs"]
            ],
            comparisons=[CompareJob(**c) for c in d["comparisons"]],
            checks=[CheckJob(c["federate"], tuple(c["logs"])) for c in d["checks"]],
            not_run=[(n["scenario"], n["reason"]) for n in d.get("not_run", [])],
            notes=list(d.get("notes", [])),
            dyncomp_version=d.get("dyncomp_version", ""),
            refused=[(r["scenario"], r["federate"], r["reason"]) for r in d.get("refused", [])],
        )

    @classmethod
    def from_json(cls, text: str) -> SuitePlan:
        return cls.from_dict(json.loads(text))


# ------------------------------------------------------------------------------ log sources
class LogSource(abc.ABC):
    """Where logs come from: a federate that runs, or a folder of logs to import."""

    #: unique name of the source in a plan
    name: str
    #: the source's logs are another tool's (compared with dyncomp's reference federates;
    #: an INCOMPLETE comparison against them does not fail the suite)
    peer: bool = False

    @abc.abstractmethod
    def describe(self) -> dict[str, Any]:
        """The source as data (:func:`source_from_dict` rebuilds it)."""

    def validate(self) -> None:  # noqa: B027 (optional hook)
        """Refuse a bad source before anything runs (:class:`DyncompInputError`)."""

    @abc.abstractmethod
    def jobs(self, scenario: Scenario) -> tuple[list[LogJob], list[str]]:
        """The logs this source gives for a scenario, and notes (e.g. "no rows of it")."""

    @abc.abstractmethod
    def produce(self, job: LogJob, scenario: Scenario) -> FederateLog:
        """Make the log of a job (run the federate, import the files)."""


def _analytic_applies(scenario: Scenario) -> bool:
    return not (
        set(TRANSLATIONAL_FORCE_MODELS) & set(scenario.required_models())
    ) and scenario.test_case in ("TC1", "TC2")


class FederateSource(LogSource):
    """One of dyncomp's federates (:data:`dyncomp.federates.FEDERATES`); the analytic one
    only where it is a valid reference."""

    def __init__(self, federate: str) -> None:
        if federate not in FEDERATES:
            raise DyncompInputError(
                f"unknown federate {federate!r}; choose one of {', '.join(FEDERATES)}"
            )
        self.name = self.federate = federate

    def describe(self) -> dict[str, Any]:
        return {"name": self.name, "type": "federate", "federate": self.federate}

    def jobs(self, scenario: Scenario) -> tuple[list[LogJob], list[str]]:
        if self.federate == "analytic" and not _analytic_applies(scenario):
            return [], []
        return [LogJob.make(self.name, "run", scenario, self.federate, __version__)], []

    def produce(self, job: LogJob, scenario: Scenario) -> FederateLog:
        return FEDERATES[job.federate].run(scenario, None)


JEOD_STATE_PATTERN = "<RUN>_log_state_ASCII.csv"
#: JEOD's Earth-orientation rows: a function of time only, same epoch in every run
JEOD_RNP_FILE = "RUN_6B_log_Earth_RNP_ascii.csv"
#: JEOD's aerodynamics rows (density, aero force) per run
JEOD_AERO_FILES = {"RUN_6B": "RUN_6B_log_aero.csv"}
#: the folder name of the JEOD rows that ship with dyncomp, as a plan records it
PACKAGE_JEOD = "package:dyncomp/data/jeod"


def package_jeod_dir() -> Path:
    """The JEOD rows that ship inside the package (``dyncomp/data/jeod``)."""
    from importlib.resources import files

    p = files("dyncomp") / "data" / "jeod"
    if not isinstance(p, Path):  # e.g. a zipped install: the files are not on disk
        raise DyncompInputError(f"the package's JEOD rows are not a folder on disk ({p})")
    return p


def _jeod_run(scenario_id: str) -> str | None:
    """The JEOD run whose rows belong to a scenario. JEOD's RUN_6C rows were made with the
    48-s burn, so they belong to RUN_6C_VAL, not to RUN_6C."""
    if scenario_id == "RUN_6C":
        return None
    return "RUN_6C" if scenario_id == "RUN_6C_VAL" else scenario_id


def check_jeod_dir(jeod_dir: Path) -> None:
    """Refuse a JEOD folder that does not exist or holds no JEOD state log."""
    if not jeod_dir.is_dir():
        raise DyncompInputError(
            f"--jeod-dir {jeod_dir}: no such folder (it should hold JEOD's ASCII logs named "
            f"{JEOD_STATE_PATTERN}, e.g. RUN_3B_log_state_ASCII.csv)"
        )
    if not any(jeod_dir.glob("*_log_state_ASCII.csv")):
        raise DyncompInputError(
            f"--jeod-dir {jeod_dir}: no JEOD state log in this folder (expected files named "
            f"{JEOD_STATE_PATTERN}, e.g. RUN_3B_log_state_ASCII.csv)"
        )


def _sha256_file(path: Path) -> str:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError as exc:
        raise DyncompInputError(f"{path}: cannot be read ({exc.strerror or exc})") from None


class JeodLogFolder(LogSource):
    """A folder of JEOD/Trick ASCII logs (``folder`` None: the rows that ship with dyncomp)."""

    peer = True

    def __init__(self, folder: str | Path | None = None, name: str = "jeod") -> None:
        self.name = name
        self.label = PACKAGE_JEOD if folder in (None, PACKAGE_JEOD) else str(folder)
        self.folder = package_jeod_dir() if self.label == PACKAGE_JEOD else Path(folder)

    def describe(self) -> dict[str, Any]:
        return {"name": self.name, "type": "jeod-folder", "folder": self.label}

    def validate(self) -> None:
        check_jeod_dir(self.folder)

    def _where(self) -> str:
        return "the JEOD rows of dyncomp" if self.label == PACKAGE_JEOD else str(self.folder)

    def jobs(self, scenario: Scenario) -> tuple[list[LogJob], list[str]]:
        run = _jeod_run(scenario.id)
        if run is None:
            return [], [f"no JEOD rows for {scenario.id} (JEOD has none)"]
        state = self.folder / f"{run}_log_state_ASCII.csv"
        if not state.is_file():
            return [], [f"no JEOD rows for {scenario.id} (no {state.name} in {self._where()})"]
        files = [(state.name, "state")]
        if (self.folder / JEOD_RNP_FILE).is_file():
            files.append((JEOD_RNP_FILE, "earth_rnp"))
        aero = JEOD_AERO_FILES.get(run)
        if aero is not None and (self.folder / aero).is_file():
            files.append((aero, "aero"))
        hashed = [(n, k, _sha256_file(self.folder / n)) for n, k in files]
        out = [self._job(scenario, "jeod", hashed[:1])]
        if len(hashed) > 1:
            name = "jeod state" + "".join(
                {"earth_rnp": "+RNP", "aero": "+aero"}[k] for _, k, _ in hashed[1:]
            )
            out.append(self._job(scenario, name, hashed))
        return out, []

    def _job(self, scenario: Scenario, federate: str, files) -> LogJob:
        h = hashlib.sha256("".join(sha for _, _, sha in files).encode()).hexdigest()[:16]
        return LogJob.make(self.name, "import", scenario, federate, f"sha256:{h}", files)

    def produce(self, job: LogJob, scenario: Scenario) -> FederateLog:
        from dyncomp.importers.jeod import import_jeod_csv, merge_logs

        logs = []
        for name, kind, sha in job.files:
            path = self.folder / name
            if _sha256_file(path) != sha:
                raise DyncompInputError(f"{path}: changed since the suite was planned")
            logs.append(import_jeod_csv(path, scenario.id, kind=None if kind == "state" else kind))
        merged = logs[0]
        for other in logs[1:]:
            merged = merge_logs(merged, other)
        if len(logs) > 1:
            merged.meta["federate"] = job.federate
        if self.label == PACKAGE_JEOD:  # named as in the package, not where it is installed
            merged.source = "+".join(f"dyncomp/data/jeod/{name}" for name, _, _ in job.files)
        return merged


def jeod_logs(jeod_dir: str | Path | None, scenario_id: str) -> dict[str, FederateLog]:
    """JEOD's logs of one scenario from a folder (None: the rows that ship with dyncomp), by
    federate name ("jeod", and the merged "jeod state+RNP(+aero)" where the files exist)."""
    from dyncomp.catalogue import load_scenario

    src = JeodLogFolder(jeod_dir)
    scenario = load_scenario(scenario_id)
    jobs, _notes = src.jobs(scenario)
    return {job.federate: src.produce(job, scenario) for job in jobs}


class LogFolder(LogSource):
    """A folder of logs in the interchange format (``<scenario>.<federate>.parquet`` or
    ``.csv`` with its sidecar), e.g. another team's runs imported beforehand, or the ``logs/``
    of an earlier suite (then the suite compares this version with that one)."""

    peer = True

    def __init__(self, folder: str | Path, name: str | None = None) -> None:
        self.folder = Path(folder)
        self.name = name or f"logs:{self.folder}"

    def describe(self) -> dict[str, Any]:
        return {"name": self.name, "type": "log-folder", "folder": str(self.folder)}

    def validate(self) -> None:
        if not self.folder.is_dir():
            raise DyncompInputError(
                f"--peer-logs {self.folder}: no such folder (it should hold logs named "
                "<scenario>.<federate>.parquet or .csv)"
            )
        if not any(self._files()):
            raise DyncompInputError(
                f"--peer-logs {self.folder}: no log in this folder (expected files named "
                "<scenario>.<federate>.parquet or .csv, e.g. RUN_2.orekit.parquet)"
            )

    def _files(self, scenario_id: str = "*") -> list[Path]:
        return sorted(
            f
            for ext in ("parquet", "csv")
            for f in self.folder.glob(f"{scenario_id}.*.{ext}")
            if not f.name.endswith(".meta.json")
        )

    def jobs(self, scenario: Scenario) -> tuple[list[LogJob], list[str]]:
        files = [f for f in self._files(scenario.id) if f.name.count(".") >= 2]
        if not files:
            return [], [f"no log of {scenario.id} in {self.folder}"]
        out = []
        for f in files:
            federate = f.name[len(scenario.id) + 1 : -len(f.suffix)]
            sha = _sha256_file(f)
            out.append(
                LogJob.make(
                    self.name,
                    "import",
                    scenario,
                    federate,
                    f"sha256:{sha[:16]}",
                    [(f.name, "log", sha)],
                )
            )
        return out, []

    def produce(self, job: LogJob, scenario: Scenario) -> FederateLog:
        from dyncomp.logio import read_log

        ((name, _, sha),) = job.files
        path = self.folder / name
        if _sha256_file(path) != sha:
            raise DyncompInputError(f"{path}: changed since the suite was planned")
        return read_log(path)


#: the peer tools the suite runs as federates: name -> (module, adapter class)
PEER_TOOLS = {
    "orekit": ("dyncomp.peers.orekit", "OrekitAdapter"),
    "basilisk": ("dyncomp.peers.basilisk", "BasiliskAdapter"),
    "gmat": ("dyncomp.peers.gmat", "GmatAdapter"),
}


class PeerSource(LogSource):
    """Another team's simulator run as a federate through its adapter
    (:mod:`dyncomp.peers`): each scenario the adapter accepts is run, in the tool's own
    process; a scenario the tool cannot model is refused with the adapter's reason, and a tool
    that is not installed is unavailable with the install instruction (both are cells of the
    matrix that say why). ``allow_substitutes``: the adapter may substitute a model it lacks
    (recorded in the log's metadata and shown on the verdicts)."""

    peer = True

    def __init__(self, tool: str, allow_substitutes: bool = False) -> None:
        if tool not in PEER_TOOLS:
            raise DyncompInputError(
                f"unknown peer tool {tool!r}; choose one of {', '.join(PEER_TOOLS)}"
            )
        self.name = self.tool = tool
        self.allow_substitutes = bool(allow_substitutes)
        self._adapter = None
        self._unavailable: str | None = None

    def describe(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "type": "peer",
            "tool": self.tool,
            "allow_substitutes": self.allow_substitutes,
        }

    def adapter(self):
        if self._adapter is None:
            import importlib

            mod, cls = PEER_TOOLS[self.tool]
            self._adapter = getattr(importlib.import_module(mod), cls)()
        return self._adapter

    def refusal(self, scenario: Scenario) -> str | None:
        """Why the tool does not run ``scenario`` (refused: the adapter's reason;
        unavailable: how to install it), None when it does."""
        from dyncomp.peers.base import PeerUnavailable, ScenarioRefused

        if self._unavailable is not None:
            return self._unavailable
        try:
            self.adapter().configure(scenario, self.allow_substitutes)
        except ScenarioRefused as exc:
            return f"refused: {exc}"
        except PeerUnavailable as exc:
            self._unavailable = f"unavailable: {exc}"
            return self._unavailable
        return None

    def jobs(self, scenario: Scenario) -> tuple[list[LogJob], list[str]]:
        if self.refusal(scenario) is not None:
            return [], []
        version = self.adapter().tool_version()
        return [LogJob.make(self.name, "run", scenario, self.tool, version)], []

    def produce(self, job: LogJob, scenario: Scenario) -> FederateLog:
        adapter = self.adapter()
        config = adapter.configure(scenario, self.allow_substitutes)
        log = adapter.run(config, scenario)
        log.meta["federate"] = job.federate
        if not log.source or Path(log.source).is_absolute():  # a temporary file of the run
            log.source = f"{self.tool}:{scenario.id}"
        return log


def source_from_dict(d: dict[str, Any]) -> LogSource:
    """Rebuild a log source from :meth:`LogSource.describe`."""
    kind = d.get("type")
    if kind == "federate":
        return FederateSource(d["federate"])
    if kind == "jeod-folder":
        return JeodLogFolder(d["folder"], name=d["name"])
    if kind == "log-folder":
        return LogFolder(d["folder"], name=d["name"])
    if kind == "peer":
        return PeerSource(d["tool"], bool(d.get("allow_substitutes", False)))
    raise DyncompInputError(f"unknown log source type {kind!r} in the plan")


def default_sources(
    jeod_dir: str | Path | None = None,
    jeod: bool = True,
    peer_logs: Sequence[str | Path] = (),
) -> list[LogSource]:
    """reference, analytic, reference-parity, (unless ``jeod`` is False) JEOD's rows from
    ``jeod_dir`` or, by default, those that ship with dyncomp, and a :class:`LogFolder` per
    folder of ``peer_logs``."""
    out: list[LogSource] = [
        FederateSource(f) for f in ("reference", "analytic", "reference-parity")
    ]
    if jeod or jeod_dir is not None:
        out.append(JeodLogFolder(jeod_dir))
    out += [LogFolder(f) for f in peer_logs]
    return out


#: what ``--federates`` may name: dyncomp's federates, JEOD's rows, the peer tools
SUITE_FEDERATES = ("reference", "reference-parity", "analytic", "jeod", *PEER_TOOLS)


def federate_sources(
    federates: Sequence[str],
    jeod_dir: str | Path | None = None,
    peer_logs: Sequence[str | Path] = (),
    allow_substitutes: bool = False,
) -> list[LogSource]:
    """The log sources of ``--federates`` (in the order given; ``jeod``: JEOD's rows from
    ``jeod_dir`` or those that ship with dyncomp), and a :class:`LogFolder` per ``peer_logs``."""
    out: list[LogSource] = []
    for name in dict.fromkeys(f.strip() for f in federates if f.strip()):
        if name in FEDERATES:
            out.append(FederateSource(name))
        elif name == "jeod":
            out.append(JeodLogFolder(jeod_dir))
        elif name in PEER_TOOLS:
            out.append(PeerSource(name, allow_substitutes))
        else:
            raise DyncompInputError(
                f"--federates: unknown federate {name!r}; choose from {', '.join(SUITE_FEDERATES)}"
            )
    if not out:
        raise DyncompInputError("--federates: no federate named")
    return out + [LogFolder(f) for f in peer_logs]


# ------------------------------------------------------------------------------ stage 1: plan
def make_plan(
    scenario_ids: Iterable[str] | None = None,
    sources: Sequence[LogSource] | None = None,
    all_pairs: bool = False,
) -> SuitePlan:
    """The suite's plan. Every input is checked here, before anything runs: an unknown
    scenario id or a bad source (e.g. a JEOD folder that does not exist) raises
    :class:`DyncompInputError`. A scenario whose models or data files are missing is put in
    ``not_run`` with the reason; a scenario a peer tool refuses (or a tool not installed) in
    ``refused`` with the tool's reason. ``all_pairs``: every pair of the scenario's logs is
    compared (the N-federate matrix), not only the default pairs of the module docstring; the
    logs one folder imports for one run (JEOD's state and state+RNP) are not compared with each
    other (they are the same rows)."""
    sources = list(default_sources() if sources is None else sources)
    names = [s.name for s in sources]
    if len(set(names)) != len(names):
        raise DyncompInputError(f"log sources with the same name: {', '.join(names)}")
    for src in sources:
        src.validate()
    ids = list(dict.fromkeys(scenario_ids)) if scenario_ids else [s.id for s in list_scenarios()]
    scenarios = [load_scenario(sid) for sid in ids]  # unknown ids: an input error, now
    plan = SuitePlan(sources=[s.describe() for s in sources])
    for scenario in scenarios:
        try:
            check_models(scenario)
            # Resolving the engine configuration locates the data files (gravity field).
            scenario.to_engine_config("reference")
        except DyncompInputError as exc:
            plan.not_run.append((scenario.id, str(exc)))
            continue
        own: list[LogJob] = []
        peers: list[LogJob] = []
        for src in sources:
            why = src.refusal(scenario) if isinstance(src, PeerSource) else None
            if why is not None:
                plan.refused.append((scenario.id, src.name, why))
                continue
            jobs, notes = src.jobs(scenario)
            (peers if src.peer else own).extend(jobs)
            plan.notes.extend(notes)
        plan.logs += own + peers
        if all_pairs:
            every = own + peers
            plan.comparisons += [
                CompareJob(scenario.id, a.key, b.key, peer=b in peers or a in peers)
                for i, a in enumerate(every)
                for b in every[i + 1 :]
                if a.source != b.source or a.kind == "run"  # not JEOD's two views of one run
            ]
        else:
            if own:
                plan.comparisons += [CompareJob(scenario.id, own[0].key, j.key) for j in own[1:]]
            refs = [j for j in own if j.federate in CHECK_FEDERATES]
            plan.comparisons += [
                CompareJob(scenario.id, a.key, p.key, True) for p in peers for a in refs
            ]
    for fed in CHECK_FEDERATES:
        keys = tuple(j.key for j in plan.logs if j.kind == "run" and j.federate == fed)
        if keys:
            plan.checks.append(CheckJob(fed, keys))
    return plan


# ------------------------------------------------------------------------------ stage 2: execute
@dataclass
class Execution:
    """The logs a plan produced (by log key), the parts that failed, the timings [s]."""

    logs: dict[str, FederateLog] = field(default_factory=dict)
    failures: list[Failure] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)


def _failure(stage: str, subject: str, exc: BaseException, scenario: str = "") -> Failure:
    """A failed part: bad input (exit 2) for a refused input or an unwritable file, else an
    engine or program failure (exit 3)."""
    from dyncomp.federates import DyncompRunError

    if isinstance(exc, DyncompInputError):
        return Failure(stage, subject, str(exc), 2, scenario)
    if isinstance(exc, OSError):
        from dyncomp.errors import os_error_line

        return Failure(stage, subject, os_error_line(exc), 2, scenario)
    if isinstance(exc, DyncompRunError):
        return Failure(stage, subject, str(exc), 3, scenario)
    return Failure(stage, subject, f"{type(exc).__name__}: {exc}", 3, scenario)


def execute(
    plan: SuitePlan, out_dir: Path | None = None, stream: TextIO | None = None
) -> Execution:
    """Produce every log of the plan: the imports first, then the federate runs (each run's
    log written to ``out_dir/logs/<scenario>.<federate>.parquet`` when ``out_dir`` is given).
    A job that fails is recorded; the others go on."""
    sources = {d["name"]: source_from_dict(d) for d in plan.sources}
    ex = Execution()
    scenarios: dict[str, Scenario] = {}
    runs = [j for j in plan.logs if j.kind == "run"]
    progress = Progress(len(runs), stream)
    for job in sorted(plan.logs, key=lambda j: j.kind != "import"):
        subject = f"{job.scenario} {job.federate}"
        t0 = time.perf_counter()
        try:
            scenario = scenarios.get(job.scenario) or load_scenario(job.scenario)
            scenarios[job.scenario] = scenario
            if scenario.sha256() != job.scenario_sha256:
                raise DyncompInputError(
                    f"scenario {job.scenario} changed since the plan was made (sha256 "
                    f"{scenario.sha256()[:12]}..., the plan's {job.scenario_sha256[:12]}...)"
                )
            log = sources[job.source].produce(job, scenario)
            if job.kind == "run" and out_dir is not None:
                write_log(log, out_dir / "logs" / f"{job.scenario}.{job.federate}.parquet")
            ex.logs[job.key] = log
        except Exception as exc:  # recorded and reported; the suite goes on
            ex.failures.append(_failure(job.kind, subject, exc, job.scenario))
        dt = ex.timings[f"{job.scenario}.{job.federate}"] = time.perf_counter() - t0
        if job.kind == "run":
            progress.step(f"{subject} ({dt:.1f} s)")
    return ex


def evaluate(plan: SuitePlan, ex: Execution, title: str = "dyncomp suite") -> ResultSet:
    """Compare the plan's pairs and run its analytic checks on the logs produced."""
    from dyncomp.analytic.checks import run_checks
    from dyncomp.compare import compare_logs
    from dyncomp.report.details import attach_causes

    rs = ResultSet(
        checks=[],
        not_run=list(plan.not_run),
        failures=list(ex.failures),
        notes=list(plan.notes),
        title=title,
        refused=list(plan.refused),
    )
    # a tool asked for but not installed: one failed part per tool (exit 2, how to install)
    for tool, why in dict(
        (f, w) for _, f, w in plan.refused if w.startswith("unavailable")
    ).items():
        rs.failures.append(Failure("run", tool, why, 2))
    for cj in plan.comparisons:
        a, b = ex.logs.get(cj.a), ex.logs.get(cj.b)
        if a is None or b is None:
            continue  # the log's own failure is recorded
        ja, jb = plan.job(cj.a), plan.job(cj.b)
        try:
            res = compare_logs(a, b, cj.criteria)
        except Exception as exc:  # recorded and reported; the suite goes on
            rs.failures.append(
                _failure(
                    "compare", f"{cj.scenario} {ja.federate} vs {jb.federate}", exc, cj.scenario
                )
            )
            continue
        res.peer = cj.peer
        attach_causes(res, a, b)  # only on a FAIL; never raises
        rs.comparisons.append(res)
    assert rs.checks is not None
    for chk in plan.checks:
        t0 = time.perf_counter()
        jobs = [plan.job(k) for k in chk.logs if k in ex.logs]
        logs = {(j.scenario, chk.federate): ex.logs[j.key] for j in jobs}
        try:
            rs.checks += run_checks([j.scenario for j in jobs], chk.federate, logs)
        except Exception as exc:
            rs.failures.append(_failure("check", f"analytic checks {chk.federate}", exc))
        ex.timings[f"analytic_checks.{chk.federate}"] = time.perf_counter() - t0
    return rs


# ------------------------------------------------------------------------------ stage 3: report
def report(rs: ResultSet, out_dir: Path) -> None:
    """Write every report of :data:`REPORT_FILES`; a report that cannot be written is recorded
    as a failed part (in summary.json, written last) and the others are still written."""
    from dyncomp.report import write_html, write_json, write_junit

    writers = {"report.html": write_html, "junit.xml": write_junit, "summary.json": write_json}
    for name in REPORT_FILES:
        try:
            writers[name](rs, out_dir / name)
        except Exception as exc:  # the other reports are still written
            rs.failures.append(_failure("report", name, exc))
            print(f"dyncomp suite: {rs.failures[-1].line()}", file=sys.stderr)


def prepare_out_dir(out_dir: Path) -> None:
    """Create the output folder; remove the reports of an earlier run (they must not stand
    beside the logs of this one if it fails)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    for stale in (*REPORT_FILES, "plan.json"):
        (out_dir / stale).unlink(missing_ok=True)


def run_suite(
    out_dir: Path,
    scenario_ids: Iterable[str] | None = None,
    jeod_dir: Path | str | None = None,
    stream: TextIO | None = None,
    jeod: bool = True,
    peer_logs: Sequence[str | Path] = (),
    federates: Sequence[str] | None = None,
    allow_substitutes: bool = False,
) -> ResultSet:
    """plan -> execute -> report; the plan (``plan.json``) and the reports in ``out_dir``.
    ``federates`` (``--federates``): these log sources, every pair compared (the matrix);
    None: the default sources and pairs. Raises :class:`DyncompInputError` (before anything
    runs) on a bad input."""
    if federates is None:
        plan = make_plan(scenario_ids, default_sources(jeod_dir, jeod, peer_logs))
    else:
        srcs = federate_sources(federates, jeod_dir, peer_logs, allow_substitutes)
        plan = make_plan(scenario_ids, srcs, all_pairs=True)
    prepare_out_dir(out_dir)
    atomic_write_text(out_dir / "plan.json", plan.to_json())
    ex = execute(plan, out_dir, stream)
    rs = evaluate(plan, ex)
    report(rs, out_dir)
    return rs


def suite_main(
    out_dir: str,
    scenarios: list[str] | None,
    jeod_dir: str | None,
    jeod: bool = True,
    peer_logs: Sequence[str] = (),
    federates: Sequence[str] | None = None,
    allow_substitutes: bool = False,
) -> int:
    from dyncomp.report import render_terminal

    try:
        rs = run_suite(
            Path(out_dir),
            scenarios or None,
            jeod_dir,
            jeod=jeod,
            peer_logs=peer_logs,
            federates=federates,
            allow_substitutes=allow_substitutes,
        )
    except DyncompInputError as exc:
        print(f"dyncomp suite: {exc}", file=sys.stderr)
        return 2
    print(render_terminal(rs))
    print(f"report: {Path(out_dir) / 'report.html'}")
    n_pass = sum(c.passed for c in rs.comparisons)
    n_peer_inc = sum(c.acceptable and not c.passed for c in rs.comparisons)
    n_fail = len(rs.comparisons) - n_pass - n_peer_inc
    print(
        f"{n_pass} comparisons passed, {n_fail} failed, {n_peer_inc} incomplete against peer "
        "logs (criteria whose columns the peer did not log)"
    )
    if rs.not_run:
        print(f"{len(rs.not_run)} scenarios not run (see NOT RUN above)")
    if rs.refused:
        print(f"{len(rs.refused)} scenario x federate cells not run by their tool (see the matrix)")
    if rs.failures:
        print(f"{len(rs.failures)} parts failed (see FAILED PART above); the reports mark them")
    if rs.checks:
        c_fail = sum(not c.passed for c in rs.checks)
        c_pass = sum(c.verdict == "PASS" for c in rs.checks)
        print(f"{c_pass} analytic checks passed, {c_fail} failed")
    return rs.exit_code()
