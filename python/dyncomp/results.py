"""Results as data: verdicts, findings, comparisons and the tidy :class:`ResultSet` that every
reporter (terminal, JSON, JUnit, HTML) consumes.

* :class:`Verdict`: PASS, FAIL, NOT_COMPARABLE, INCOMPLETE, INFO (a ``str`` enum: it compares
  equal to its name and is written as it).
* :class:`Finding`: one criterion evaluated on a pair of logs (``origin = "criterion"``) or one
  analytic check of one federate's logs (``origin = "check"``): value, expected value,
  tolerance, unit, verdict, reason, details and the series behind the value.
* :class:`Comparison`: the findings of one pair of logs of one scenario under one criteria set,
  with the alignment and the notes; its verdict is FAIL > INCOMPLETE > PASS.
* :class:`Failure`: a part of a run that could not be done (a federate run, a peer log that was
  refused, a comparison or a report that failed), so that the reports mark it instead of dying.
* :class:`ResultSet`: all of these; :meth:`ResultSet.rows` is the tidy view (one row per
  scenario x federate pair x criterion), :meth:`ResultSet.to_dict` / :meth:`ResultSet.from_dict`
  the JSON document (summary.json), :meth:`ResultSet.to_arrow` a pyarrow table of the rows.

Numbers in JSON: a finite float as is, +-inf and NaN as the strings ``"inf"``, ``"-inf"``,
``"nan"`` (JSON has no such numbers), an absent value as ``null``.
"""

from __future__ import annotations

import enum
import json
import math
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

SCHEMA = "dyncomp-results/1"

#: display unit -> SI factor (value_SI = value_unit * factor); the units criteria may use
SI_PER_UNIT = {
    "m": 1.0,
    "m/s": 1.0,
    "m/s^2": 1.0,
    "N": 1.0,
    "K": 1.0,
    "kg/m^3": 1.0,
    "1": 1.0,
    "relative": 1.0,
    "rad": 1.0,
    "deg": math.pi / 180.0,
}


class Verdict(enum.StrEnum):
    """The verdict of a finding, a comparison or a whole result set."""

    PASS = "PASS"
    FAIL = "FAIL"
    NOT_COMPARABLE = "NOT_COMPARABLE"
    INCOMPLETE = "INCOMPLETE"
    INFO = "INFO"


# ------------------------------------------------------------------------------ numbers
def json_number(x: Any) -> float | str | None:
    """A JSON-safe number: finite as a float, +-inf as "inf"/"-inf", NaN as "nan", None kept."""
    if x is None:
        return None
    x = float(x)
    if math.isfinite(x):
        return x
    return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")


def number_from_json(x: Any) -> float | None:
    """Inverse of :func:`json_number` ("inf", "-inf", "nan" -> float; None kept)."""
    if x is None:
        return None
    return float(x)


def jsonable(x: Any) -> Any:
    """A value (dicts, lists, numpy arrays and scalars) with every float made JSON-safe."""
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return [jsonable(v) for v in x.tolist()]
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (float, np.floating)):
        return json_number(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, enum.Enum):
        return x.value
    return x


def _array(x: Any) -> np.ndarray:
    if x is None:
        return np.empty(0)
    return np.asarray([math.nan if v is None else float(v) for v in x], dtype=float)


def format_number(x: float | None, fmt: str = ".3e") -> str:
    """A number for a person: "-" when absent, "inf", "-inf", "nan" as such."""
    if x is None:
        return "-"
    x = float(x)
    if not math.isfinite(x):
        return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")
    return format(x, fmt)


# ------------------------------------------------------------------------------ finding
class CriterionRef(NamedTuple):
    """The criterion a finding evaluated (a view of its fields)."""

    id: str
    description: str
    quantity: str
    unit: str
    kind: str
    tolerance: float | None


@dataclass
class Finding:
    """One criterion on a pair of logs, or one analytic check on one federate's logs.

    ``value`` is the measured value in ``unit`` (a criterion: the maximum difference over the
    common rows; a check: the quantity measured), ``expected`` the value it is held against (a
    check's independent expectation; None for a criterion, whose expectation is a zero
    difference), ``tolerance`` the bound on ``error`` (None: informational). ``binding`` is
    False for an informational item: its verdict never changes the outcome. ``series`` is the
    difference time series of a criterion (in ``unit``, on ``times_s``); ``traces`` named
    curves to plot (a check's libration angles)."""

    id: str
    description: str
    verdict: Verdict
    unit: str = "1"
    value: float | None = None
    expected: float | None = None
    tolerance: float | None = None
    binding: bool = True
    origin: str = "criterion"
    quantity: str = ""
    t_of_max_s: float | None = None
    reason: str = ""
    scenarios: tuple[str, ...] = ()
    federate: str = ""
    details: dict[str, Any] = field(default_factory=dict)
    times_s: np.ndarray = field(default_factory=lambda: np.empty(0))
    series: np.ndarray = field(default_factory=lambda: np.empty(0))
    traces: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.verdict = Verdict(self.verdict)
        self.times_s = np.asarray(self.times_s if self.times_s is not None else [], float)
        self.series = np.asarray(self.series if self.series is not None else [], float)

    @property
    def status(self) -> Verdict:
        return self.verdict

    @property
    def kind(self) -> str:
        """ "pass" for a binding item, "info" for an informational one (the criteria files')."""
        return "pass" if self.binding else "info"

    @property
    def criterion(self) -> CriterionRef:
        return CriterionRef(
            self.id, self.description, self.quantity, self.unit, self.kind, self.tolerance
        )

    @property
    def scenario(self) -> str:
        return "+".join(self.scenarios)

    @property
    def value_si(self) -> float | None:
        """The value in SI (rad for deg; units outside :data:`SI_PER_UNIT` as they are)."""
        return None if self.value is None else self.value * SI_PER_UNIT.get(self.unit, 1.0)

    @property
    def series_si(self) -> np.ndarray:
        return self.series * SI_PER_UNIT.get(self.unit, 1.0)

    @property
    def passed(self) -> bool:
        """PASS, or an informational item (which never fails)."""
        return self.verdict == Verdict.PASS or not self.binding

    @property
    def error(self) -> float | None:
        """|value - expected| (a check), the value itself (a criterion's difference)."""
        if self.value is None:
            return None
        return self.value if self.expected is None else abs(self.value - self.expected)

    @property
    def margin(self) -> float | None:
        """tolerance / error (> 1 passes; inf for a zero error)."""
        err = self.error
        if self.tolerance is None or err is None:
            return None
        if err == 0:
            return math.inf
        with np.errstate(all="ignore"):
            return float(np.float64(self.tolerance) / np.float64(err))

    def to_dict(self, with_series: bool = True) -> dict[str, Any]:
        d: dict[str, Any] = {
            "origin": self.origin,
            "id": self.id,
            "description": self.description,
            "quantity": self.quantity,
            "kind": self.kind,
            "unit": self.unit,
            "tolerance": json_number(self.tolerance),
            "status": self.verdict.value,
            "value": json_number(self.value),
            "expected": json_number(self.expected),
            "error": json_number(self.error),
            "t_of_max_s": json_number(self.t_of_max_s),
            "margin": json_number(self.margin),
            "reason": self.reason,
            "details": jsonable(self.details),
        }
        if self.scenarios or self.federate:
            d["scenarios"] = list(self.scenarios)
            d["federate"] = self.federate
        if with_series:
            d["times_s"] = jsonable(self.times_s)
            d["series"] = jsonable(self.series)
            if self.traces:
                d["traces"] = {k: jsonable(np.asarray(v, float)) for k, v in self.traces.items()}
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any], origin: str = "criterion") -> Finding:
        """From :meth:`to_dict` (also a summary.json of dyncomp 0.x, whose checks carry no
        ``origin`` nor ``kind``: ``origin`` is then the default given)."""
        binding = d["kind"] == "pass" if "kind" in d else d.get("tolerance") is not None
        return cls(
            id=d["id"],
            description=d.get("description", ""),
            verdict=Verdict(d["status"]),
            unit=d.get("unit", "1"),
            value=number_from_json(d.get("value")),
            expected=number_from_json(d.get("expected")),
            tolerance=number_from_json(d.get("tolerance")),
            binding=binding,
            origin=d.get("origin", origin),
            quantity=d.get("quantity", ""),
            t_of_max_s=number_from_json(d.get("t_of_max_s")),
            reason=d.get("reason", ""),
            scenarios=tuple(d.get("scenarios", ())),
            federate=d.get("federate", ""),
            details=dict(d.get("details") or {}),
            times_s=_array(d.get("times_s")),
            series=_array(d.get("series")),
            traces={k: _array(v) for k, v in (d.get("traces") or {}).items()},
        )


# ------------------------------------------------------------------------------ comparison
@dataclass
class Comparison:
    """The findings of log A against log B of one scenario under one criteria set.

    ``peer``: B is an imported log of another tool (e.g. JEOD's rows); a criterion whose
    column that tool never logged leaves the comparison INCOMPLETE in every report, but only a
    FAIL fails a suite."""

    scenario: str
    criteria_set: str
    title: str
    label_a: str
    label_b: str
    alignment: dict[str, Any]
    findings: list[Finding]
    notes: list[str] = field(default_factory=list)
    peer: bool = False
    #: "likely causes" of a FAIL (:func:`dyncomp.diagnose.likely_causes`; None: not computed)
    causes: list[dict[str, Any]] | None = None
    #: why the likely causes could not be computed ("" when they were, or were not asked for)
    causes_error: str = ""

    @property
    def results(self) -> list[Finding]:
        return self.findings

    @property
    def pass_results(self) -> list[Finding]:
        return [r for r in self.findings if r.binding]

    @property
    def failed(self) -> bool:
        return any(r.verdict == Verdict.FAIL for r in self.pass_results)

    @property
    def complete(self) -> bool:
        return all(r.verdict != Verdict.NOT_COMPARABLE for r in self.pass_results)

    @property
    def verdict(self) -> Verdict:
        if self.failed:
            return Verdict.FAIL
        if not self.complete or not self.pass_results:
            return Verdict.INCOMPLETE
        return Verdict.PASS

    status = verdict

    @property
    def passed(self) -> bool:
        return self.verdict == Verdict.PASS

    @property
    def acceptable(self) -> bool:
        """Does not fail a suite: PASS, or INCOMPLETE against a peer's log."""
        return self.passed or (self.peer and self.verdict == Verdict.INCOMPLETE)

    def exit_code(self) -> int:
        """0: every pass criterion passed; 1: one failed or could not be evaluated."""
        return 0 if self.passed else 1

    def summary_line(self) -> str:
        n = len(self.pass_results)
        k = sum(r.verdict == Verdict.PASS for r in self.pass_results)
        nc = [r.id for r in self.pass_results if r.verdict == Verdict.NOT_COMPARABLE]
        fl = [r.id for r in self.pass_results if r.verdict == Verdict.FAIL]
        s = f"{self.verdict}: {self.scenario} [{self.criteria_set}] {k}/{n} pass criteria passed"
        if fl:
            s += f"; FAILED: {', '.join(fl)}"
        if nc:
            s += f"; INCOMPLETE, not comparable: {', '.join(nc)}"
        return s

    def to_dict(self, with_series: bool = True) -> dict[str, Any]:
        return {
            "scenario": self.scenario,
            "criteria_set": self.criteria_set,
            "title": self.title,
            "a": self.label_a,
            "b": self.label_b,
            "peer": self.peer,
            "status": self.verdict.value,
            "passed": self.passed,
            "exit_code": self.exit_code(),
            "alignment": jsonable(self.alignment),
            "notes": list(self.notes),
            "criteria": [r.to_dict(with_series) for r in self.findings],
            "likely_causes": None if self.causes is None else jsonable(self.causes),
            "likely_causes_error": self.causes_error,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Comparison:
        return cls(
            scenario=d["scenario"],
            criteria_set=d["criteria_set"],
            title=d.get("title", ""),
            label_a=d["a"],
            label_b=d["b"],
            alignment=dict(d.get("alignment") or {}),
            findings=[Finding.from_dict(c) for c in d.get("criteria", [])],
            notes=list(d.get("notes", [])),
            peer=bool(d.get("peer", False)),
            causes=d.get("likely_causes"),
            causes_error=d.get("likely_causes_error", ""),
        )


# ------------------------------------------------------------------------------ failures
@dataclass(frozen=True)
class Failure:
    """A part that could not be done. ``stage``: "plan", "run", "import", "compare", "check"
    or "report"; ``subject``: what (e.g. "RUN_8A jeod"); ``exit_code``: 2 for a bad input,
    3 for an engine or program failure."""

    stage: str
    subject: str
    message: str
    exit_code: int = 3
    scenario: str = ""

    def line(self) -> str:
        kind = "bad input" if self.exit_code == 2 else "failure"
        return f"{self.stage} {self.subject}: {kind}: {self.message}"

    def to_dict(self) -> dict[str, Any]:
        return {
            "stage": self.stage,
            "subject": self.subject,
            "scenario": self.scenario,
            "message": self.message,
            "exit_code": self.exit_code,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Failure:
        return cls(
            d["stage"],
            d["subject"],
            d["message"],
            int(d.get("exit_code", 3)),
            d.get("scenario", ""),
        )


# ------------------------------------------------------------------------------ result set
#: the tidy row's columns (see :meth:`ResultSet.rows`)
ROW_COLUMNS = (
    "scenario",
    "criteria_set",
    "a",
    "b",
    "peer",
    "origin",
    "criterion",
    "quantity",
    "kind",
    "unit",
    "value",
    "expected",
    "error",
    "tolerance",
    "margin",
    "t_of_max_s",
    "verdict",
    "reason",
)

#: the "b" of an analytic check's row: the federate's log against the analytic expectation
ANALYTIC = "analytic expectation"


@dataclass
class ResultSet:
    """Everything a run of comparisons and checks produced, for every reporter.

    ``checks`` is None when no analytic checks were run (``dyncomp compare``), a list (maybe
    empty) when they were. ``not_run``: (scenario, reason) of scenarios planned but refused
    (a model or a data file missing). ``failures``: parts that could not be done."""

    comparisons: list[Comparison] = field(default_factory=list)
    checks: list[Finding] | None = None
    not_run: list[tuple[str, str]] = field(default_factory=list)
    failures: list[Failure] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    title: str = "dyncomp report"
    #: (scenario, federate, reason) of the cells a federate did not run: a tool that cannot
    #: model the scenario (refused, with the reason) or is not installed (how to install it)
    refused: list[tuple[str, str, str]] = field(default_factory=list)

    @classmethod
    def of(cls, results: ResultSet | Comparison | Iterable[Comparison], **kw: Any) -> ResultSet:
        """A result set from comparisons (or the result set itself)."""
        if isinstance(results, ResultSet):
            return results
        if isinstance(results, Comparison):
            return cls([results], **kw)
        return cls(list(results), **kw)

    # --- verdicts
    @property
    def checks_passed(self) -> bool:
        return all(c.passed for c in self.checks or [])

    @property
    def passed(self) -> bool:
        """Every comparison acceptable (:attr:`Comparison.acceptable`) and at least one, every
        pass check passed, every planned scenario run and no part failed."""
        return (
            bool(self.comparisons)
            and all(c.acceptable for c in self.comparisons)
            and self.checks_passed
            and not self.not_run
            and not self.failures
        )

    @property
    def verdict(self) -> Verdict:
        if any(c.verdict == Verdict.FAIL for c in self.comparisons) or not self.checks_passed:
            return Verdict.FAIL
        return Verdict.PASS if self.passed else Verdict.INCOMPLETE

    def exit_code(self) -> int:
        """The most serious of: 3 a part failed in the engine or the program, 2 a bad input
        refused, 1 a FAIL or an INCOMPLETE, 0 everything passed."""
        codes = [f.exit_code for f in self.failures]
        return max([*codes, 0 if self.passed else 1])

    # --- tidy view
    def rows(self) -> Iterator[dict[str, Any]]:
        """One row per scenario x federate pair x criterion (``a``, ``b``: the federates,
        without the files their logs were read from; analytic checks: the checked federate as
        ``a`` and :data:`ANALYTIC` as ``b``); columns :data:`ROW_COLUMNS`."""
        for c in self.comparisons:
            a, b = federate_of(c.label_a), federate_of(c.label_b)
            for f in c.findings:
                yield _row(f, c.scenario, c.criteria_set, a, b, c.peer)
        for f in self.checks or []:
            yield _row(f, f.scenario, f.id.split(".")[0], f.federate, ANALYTIC, False)

    def to_arrow(self):
        """The tidy rows as a ``pyarrow.Table`` (numbers as float64, NaN for absent)."""
        import pyarrow as pa

        rows = list(self.rows())
        num = {"value", "expected", "error", "tolerance", "margin", "t_of_max_s"}
        cols = {}
        for name in ROW_COLUMNS:
            vals = [r[name] for r in rows]
            if name in num:
                cols[name] = pa.array([math.nan if v is None else v for v in vals], pa.float64())
            elif name == "peer":
                cols[name] = pa.array(vals, pa.bool_())
            else:
                cols[name] = pa.array([str(v) for v in vals], pa.string())
        return pa.table(cols)

    # --- JSON
    def to_dict(self, with_series: bool = True) -> dict[str, Any]:
        by: dict[str, list[dict]] = {}
        for c in self.comparisons:
            by.setdefault(c.scenario, []).append(c.to_dict(with_series))
        doc: dict[str, Any] = {
            "schema": SCHEMA,
            "title": self.title,
            "verdict": self.verdict.value,
            "passed": self.passed,
            "exit_code": self.exit_code(),
            "overview": [
                {
                    "scenario": c.scenario,
                    "criteria_set": c.criteria_set,
                    "a": c.label_a,
                    "b": c.label_b,
                    "peer": c.peer,
                    "status": c.verdict.value,
                }
                for c in self.comparisons
            ],
            "scenarios": by,
        }
        if self.checks is not None:
            doc["analytic_checks"] = [c.to_dict(with_series) for c in self.checks]
            doc["analytic_checks_passed"] = self.checks_passed
        doc["not_run"] = [{"scenario": s, "reason": why} for s, why in self.not_run]
        doc["failures"] = [f.to_dict() for f in self.failures]
        doc["notes"] = list(self.notes)
        doc["refused"] = [
            {"scenario": s, "federate": f, "reason": why} for s, f, why in self.refused
        ]
        from dyncomp.matrix import matrix_doc, wants_matrix  # a view of the comparisons

        if wants_matrix(self):
            doc["matrix"] = matrix_doc(self)
        return doc

    def to_json(self, with_series: bool = True) -> str:
        return json.dumps(self.to_dict(with_series), indent=1, allow_nan=False)

    @classmethod
    def from_dict(cls, doc: dict[str, Any]) -> ResultSet:
        comps = [Comparison.from_dict(c) for rs in doc.get("scenarios", {}).values() for c in rs]
        # keep the overview's order (the order the comparisons were made in)
        order = {
            (o["scenario"], o.get("a"), o.get("b"), o.get("criteria_set")): k
            for k, o in enumerate(doc.get("overview", []))
        }
        comps.sort(
            key=lambda c: order.get((c.scenario, c.label_a, c.label_b, c.criteria_set), 1 << 30)
        )
        checks = doc.get("analytic_checks")
        return cls(
            comparisons=comps,
            checks=None if checks is None else [Finding.from_dict(c, "check") for c in checks],
            not_run=[(d["scenario"], d["reason"]) for d in doc.get("not_run", [])],
            failures=[Failure.from_dict(f) for f in doc.get("failures", [])],
            notes=list(doc.get("notes", [])),
            title=doc.get("title", "dyncomp report"),
            refused=[(d["scenario"], d["federate"], d["reason"]) for d in doc.get("refused", [])],
        )

    @classmethod
    def from_json(cls, text: str) -> ResultSet:
        return cls.from_dict(json.loads(text))

    # --- grouping for the reporters
    def by_scenario(self) -> dict[str, list[Comparison]]:
        by: dict[str, list[Comparison]] = {}
        for c in self.comparisons:
            by.setdefault(c.scenario, []).append(c)
        return by

    def pair_matrix(self) -> tuple[list[str], list[tuple[str, dict[str, Comparison]]]]:
        """Pairs ("A vs B", by federate) as columns, scenarios as rows: every pair of a
        scenario beside the others, the peers' (e.g. JEOD's) included."""
        cols: list[str] = []
        rows: dict[str, dict[str, Comparison]] = {}
        for c in self.comparisons:
            key = f"{_short(c.label_a)} vs {_short(c.label_b)}"
            if key not in cols:
                cols.append(key)
            rows.setdefault(c.scenario, {})[key] = c
        return cols, list(rows.items())


def federate_of(label: str) -> str:
    """The federate of a log label ("jeod (path/RUN_3B_log_state_ASCII.csv)" -> "jeod")."""
    return label.split(" (", 1)[0] if label.endswith(")") and " (" in label else label


def _short(label: str) -> str:
    """A federate label for a column head: the federate without the "dyncomp-" of dyncomp's
    own federates."""
    return federate_of(label).removeprefix("dyncomp-")


def _row(f: Finding, scenario: str, cset: str, a: str, b: str, peer: bool) -> dict[str, Any]:
    return {
        "scenario": scenario,
        "criteria_set": cset,
        "a": a,
        "b": b,
        "peer": peer,
        "origin": f.origin,
        "criterion": f.id,
        "quantity": f.quantity,
        "kind": f.kind,
        "unit": f.unit,
        "value": f.value,
        "expected": f.expected,
        "error": f.error,
        "tolerance": f.tolerance,
        "margin": f.margin,
        "t_of_max_s": f.t_of_max_s,
        "verdict": f.verdict.value,
        "reason": f.reason,
    }


def row_key(row: dict[str, Any]) -> tuple[str, ...]:
    """What identifies a tidy row: scenario, criteria set, A, B, origin, criterion."""
    return tuple(str(row[k]) for k in ("scenario", "criteria_set", "a", "b", "origin", "criterion"))


def diff_rows(before: ResultSet, after: ResultSet, rtol: float = 0.0) -> list[str]:
    """The rows in which two result sets differ: a row in one only, another verdict, or a
    value, expected value or tolerance that differs by more than ``rtol`` (relative; 0: any
    difference). [] when they agree, row for row."""
    a = {row_key(r): r for r in before.rows()}
    b = {row_key(r): r for r in after.rows()}
    out = [f"only before: {' | '.join(k)}" for k in a if k not in b]
    out += [f"only after: {' | '.join(k)}" for k in b if k not in a]
    for k in a.keys() & b.keys():
        ra, rb = a[k], b[k]
        if ra["verdict"] != rb["verdict"]:
            out.append(f"{' | '.join(k)}: verdict {ra['verdict']} -> {rb['verdict']}")
        for col in ("value", "expected", "tolerance"):
            va, vb = ra[col], rb[col]
            if va is None or vb is None:
                same = va is vb
            elif math.isnan(va) or math.isnan(vb):
                same = math.isnan(va) and math.isnan(vb)
            else:
                same = va == vb or abs(va - vb) <= rtol * max(abs(va), abs(vb))
            if not same:
                out.append(f"{' | '.join(k)}: {col} {va!r} -> {vb!r}")
    return sorted(out)


def worst_margin(findings: Sequence[Finding]) -> float | None:
    """The smallest margin of the binding findings that have one (None: none has)."""
    ms = [m for f in findings if f.binding and (m := f.margin) is not None and not math.isnan(m)]
    return min(ms) if ms else None


__all__ = [
    "ANALYTIC",
    "ROW_COLUMNS",
    "SCHEMA",
    "SI_PER_UNIT",
    "Comparison",
    "CriterionRef",
    "Failure",
    "Finding",
    "ResultSet",
    "Verdict",
    "diff_rows",
    "federate_of",
    "format_number",
    "json_number",
    "jsonable",
    "number_from_json",
    "row_key",
    "worst_margin",
]
