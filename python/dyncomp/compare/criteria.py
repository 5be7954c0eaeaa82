"""Criteria sets (python/dyncomp/criteria/*.toml, from CRITERIA.md / the paper sec. 4)."""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from dyncomp import DyncompInputError
from dyncomp.results import SI_PER_UNIT

CRITERIA_DIR = Path(__file__).resolve().parents[1] / "criteria"

#: display unit -> SI factor (value_SI = value_unit * factor)
UNITS = SI_PER_UNIT


@dataclass(frozen=True)
class Criterion:
    id: str
    description: str
    quantity: str
    unit: str
    kind: str  # "pass" | "info"
    tolerance: float | None = None
    scenarios: tuple[str, ...] = ()  # empty: every scenario of the set

    @property
    def tolerance_si(self) -> float | None:
        return None if self.tolerance is None else self.tolerance * UNITS[self.unit]


@dataclass(frozen=True)
class CriteriaSet:
    id: str
    title: str
    paper_section: str
    scenarios: tuple[str, ...]
    criteria: tuple[Criterion, ...] = field(default_factory=tuple)
    source: str = ""

    def for_scenario(self, scenario: str | None) -> list[Criterion]:
        sc = canonical_scenario(scenario) if scenario else None
        return [
            c
            for c in self.criteria
            if not c.scenarios or (sc is not None and sc in {s.upper() for s in c.scenarios})
        ]


def canonical_scenario(sid: str) -> str:
    """Upper-case id; a variant like ``RUN_6C_VAL`` maps to its base run ``RUN_6C``, and
    the paper's own set-up of a run (``PAPER_10A``) to the run (``RUN_10A``)."""
    s = sid.strip().upper()
    if s.startswith("PAPER_"):
        s = "RUN_" + s[len("PAPER_") :]
    m = re.match(r"^(RUN_\d+[A-D]?)(?:[_\-.].*)?$", s)
    return m.group(1) if m else s


def _load(path: Path) -> CriteriaSet:
    try:
        d = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as e:
        raise DyncompInputError(f"{path}: not valid TOML ({e})") from None
    crits = []
    for i, c in enumerate(d.get("criterion", [])):
        unit = c.get("unit", "1")
        if unit not in UNITS:
            raise DyncompInputError(f"{path}: criterion {i + 1}: unknown unit {unit!r}")
        kind = c.get("kind", "pass")
        if kind not in ("pass", "info"):
            raise DyncompInputError(f"{path}: criterion {i + 1}: kind must be 'pass' or 'info'")
        if kind == "pass" and "tolerance" not in c:
            raise DyncompInputError(f"{path}: pass criterion {c.get('id')!r} has no tolerance")
        crits.append(
            Criterion(
                id=c["id"],
                description=c["description"],
                quantity=c["quantity"],
                unit=unit,
                kind=kind,
                tolerance=float(c["tolerance"]) if "tolerance" in c else None,
                scenarios=tuple(c.get("scenarios", ())),
            )
        )
    return CriteriaSet(
        id=d["id"],
        title=d["title"],
        paper_section=str(d.get("paper_section", "")),
        scenarios=tuple(d["scenarios"]),
        criteria=tuple(crits),
        source=str(path),
    )


def load_criteria_sets(folder: Path | None = None) -> dict[str, CriteriaSet]:
    """All criteria sets by id (TC1 ... TC10, FULL)."""
    folder = folder or CRITERIA_DIR
    sets = {}
    for p in sorted(folder.glob("*.toml")):
        cs = _load(p)
        sets[cs.id.upper()] = cs
    if not sets:
        raise DyncompInputError(f"{folder}: no criteria files (*.toml) found")
    return sets


def criteria_for_scenario(scenario: str) -> CriteriaSet:
    sc = canonical_scenario(scenario)
    for cs in load_criteria_sets().values():
        if sc in {s.upper() for s in cs.scenarios}:
            return cs
    raise DyncompInputError(
        f"no criteria set lists scenario {scenario!r}; choose one with --criteria "
        f"({', '.join(load_criteria_sets())})"
    )


def get_criteria_set(name: str) -> CriteriaSet:
    sets = load_criteria_sets()
    key = name.strip().upper()
    if key.isdigit():
        key = f"TC{key}"
    if key not in sets:
        raise DyncompInputError(f"unknown criteria set {name!r}; known: AUTO, {', '.join(sets)}")
    return sets[key]
