"""Campaign specifications (TOML, docs/campaigns.md): what to rerun, disperse and run.

A spec has one ``[campaign]`` table and any number of ``[[rerun]]`` (one engine setting
changed), ``[[montecarlo]]`` (seeded dispersions) and ``[[suite]]`` (scenarios × federate
configurations) blocks. Parsing checks every key and value; errors name the file and the
dotted key (``campaign.toml: key 'rerun[2].add': ...``). Paths into the engine configuration
are checked when the plan is made (:mod:`dyncomp.campaign.plan`), against the configuration
of the block's scenario.
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from dyncomp import DyncompInputError
from dyncomp.catalogue._schema import Field, check_table, fail

MODES = ("reference", "reference-parity")
FEDERATE_NAMES = ("reference", "reference-parity", "analytic")
OPS = ("set", "add", "scale")
#: vectors of the initial state that may be dispersed in radial / in-track / cross-track axes
RIC_VECTORS = ("initial_state.r_j2000_m", "initial_state.v_j2000_mps")
_NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9 _.,+=()\-/μΔ−]*$")


@dataclass(frozen=True)
class Override:
    """One change of the engine configuration: ``op`` (set / add / scale) ``value`` at the
    dotted ``path`` (list elements by index, ``*`` for every element)."""

    path: str
    op: str
    value: Any

    def as_json(self) -> list[Any]:
        return [self.path, self.op, self.value]


@dataclass(frozen=True)
class Rerun:
    name: str
    scenario: str
    mode: str
    gravity_field: str | None
    overrides: tuple[Override, ...]
    #: an id of dyncomp.diagnose.attribution.CHANGES, or "all" (every one that applies)
    change: str | None = None


@dataclass(frozen=True)
class Dispersion:
    """A random change added to the engine configuration at ``path``: normal with standard
    deviation ``sigma`` or uniform in ±``half_width`` (per component: a number or a list),
    absolute (SI units of the path) or ``relative`` to the nominal value; a vector of the
    initial state may be drawn in ``axes = "ric"`` (radial, in-track, cross-track of the
    initial orbit) instead of J2000."""

    path: str
    distribution: str  # "normal" | "uniform"
    scale: float | tuple[float, ...]
    relative: bool = False
    axes: str = "j2000"

    def as_json(self) -> dict[str, Any]:
        s = list(self.scale) if isinstance(self.scale, tuple) else self.scale
        return {
            "path": self.path,
            "distribution": self.distribution,
            "scale": s,
            "relative": self.relative,
            "axes": self.axes,
        }


@dataclass(frozen=True)
class MonteCarlo:
    name: str
    scenario: str
    mode: str
    samples: int
    seed: int
    dispersions: tuple[Dispersion, ...]


@dataclass(frozen=True)
class FederateConfig:
    """A federate as a suite block runs it: one of dyncomp's federates, optionally with
    another gravity field and engine overrides (not for the analytic federate)."""

    name: str
    federate: str
    gravity_field: str | None = None
    overrides: tuple[Override, ...] = ()

    def as_json(self) -> dict[str, Any]:
        return {
            "federate": self.federate,
            "gravity_field": self.gravity_field,
            "overrides": [o.as_json() for o in self.overrides],
        }


@dataclass(frozen=True)
class Suite:
    name: str
    scenarios: tuple[str, ...] | None  # None: every scenario whose models exist
    configurations: tuple[FederateConfig, ...]
    baseline: str
    jeod: bool


@dataclass(frozen=True)
class CampaignSpec:
    path: Path
    name: str
    seed: int
    retries: int
    reruns: tuple[Rerun, ...] = ()
    montecarlo: tuple[MonteCarlo, ...] = ()
    suites: tuple[Suite, ...] = field(default=())


_CAMPAIGN = {
    "name": Field("str"),
    "seed": Field("int", required=False),
    "retries": Field("int", required=False),
}
_OVERRIDES = {op: Field("table", required=False) for op in OPS}
_RERUN = {
    "name": Field("str"),
    "scenario": Field("str"),
    "mode": Field("enum", required=False, choices=MODES),
    "gravity_field": Field("str", required=False),
    "change": Field("str", required=False),
    **_OVERRIDES,
}
_MONTECARLO = {
    "name": Field("str"),
    "scenario": Field("str"),
    "mode": Field("enum", required=False, choices=MODES),
    "samples": Field("int"),
    "seed": Field("int", required=False),
    "dispersions": Field("table"),
}
_DISPERSION = {
    "sigma": Field("list", required=False),
    "half_width": Field("list", required=False),
    "relative": Field("bool", required=False),
    "axes": Field("enum", required=False, choices=("j2000", "ric")),
}
_SUITE = {
    "name": Field("str"),
    "scenarios": Field("str_list", required=False),
    "configurations": Field("list"),
    "baseline": Field("str", required=False),
    "jeod": Field("bool", required=False),
}
_CONFIG = {
    "name": Field("str"),
    "federate": Field("enum", choices=FEDERATE_NAMES),
    "gravity_field": Field("str", required=False),
    **_OVERRIDES,
}


def _name(file: Path, key: str, name: str) -> str:
    if not _NAME_RE.match(name):
        raise fail(file, key, f"name {name!r} must start with a letter or digit and be one line")
    return name


def _number_or_list(file: Path, key: str, v: Any) -> Any:
    def num(x: Any) -> bool:
        return isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)

    if num(v):
        return float(v)
    if isinstance(v, list) and v and all(num(x) for x in v):
        return [float(x) for x in v]
    raise fail(file, key, f"expected a finite number or a list of them, got {v!r}")


def _overrides(file: Path, key: str, table: dict[str, Any]) -> tuple[Override, ...]:
    out: list[Override] = []
    for op in OPS:  # set first, then add, then scale: the order they are applied in
        for path, value in (table.get(op) or {}).items():
            k = f"{key}.{op}.{path}"
            if not isinstance(path, str) or not path:
                raise fail(file, k, "empty path")
            if op == "set":
                if isinstance(value, dict):
                    raise fail(file, k, "a table cannot be set; set its keys one by one")
                if isinstance(value, float) and not math.isfinite(value):
                    raise fail(file, k, f"expected a finite value, got {value!r}")
            else:
                value = _number_or_list(file, k, value)
            out.append(Override(path, op, value))
    return tuple(out)


def _dispersions(file: Path, key: str, table: dict[str, Any]) -> tuple[Dispersion, ...]:
    if not table:
        raise fail(file, key, "a Monte Carlo block needs at least one dispersion")
    out: list[Dispersion] = []
    for path, d in table.items():
        k = f"{key}.{path}"
        if not isinstance(d, dict):
            raise fail(file, k, "expected a table such as { sigma = 1e-3 } or { half_width = 1 }")
        for scale_key in ("sigma", "half_width"):
            if scale_key in d and not isinstance(d[scale_key], list):
                d = {**d, scale_key: [d[scale_key]]}
        c = check_table(file, k, d, _DISPERSION)
        if ("sigma" in c) == ("half_width" in c):
            raise fail(file, k, "give exactly one of sigma (normal) or half_width (uniform)")
        dist = "normal" if "sigma" in c else "uniform"
        raw = c["sigma"] if dist == "normal" else c["half_width"]
        vals = _number_or_list(file, f"{k}.{'sigma' if dist == 'normal' else 'half_width'}", raw)
        if any(x < 0 for x in vals):
            raise fail(file, k, f"a dispersion's scale must be >= 0, got {vals}")
        scale: float | tuple[float, ...] = vals[0] if len(vals) == 1 else tuple(vals)
        axes = c.get("axes", "j2000")
        if axes == "ric" and path not in RIC_VECTORS:
            raise fail(file, f"{k}.axes", "axes = 'ric' applies only to", ", ".join(RIC_VECTORS))
        if axes == "ric" and c.get("relative", False):
            raise fail(file, k, "axes = 'ric' dispersions are absolute (relative = false)")
        out.append(Dispersion(path, dist, scale, c.get("relative", False), axes))
    return tuple(out)


def _configuration(file: Path, key: str, item: Any) -> FederateConfig:
    if isinstance(item, str):
        if item not in FEDERATE_NAMES:
            raise fail(file, key, f"unknown federate {item!r}", ", ".join(FEDERATE_NAMES))
        return FederateConfig(item, item)
    c = check_table(file, key, item, _CONFIG)
    ov = _overrides(file, key, c)
    if c["federate"] == "analytic" and (ov or c.get("gravity_field")):
        raise fail(file, key, "the analytic federate takes no gravity_field or overrides")
    return FederateConfig(_name(file, key, c["name"]), c["federate"], c.get("gravity_field"), ov)


def _unique(file: Path, what: str, names: list[str]) -> None:
    seen: set[str] = set()
    for n in names:
        if n in seen:
            raise fail(file, what, f"two blocks are named {n!r}; names must be unique")
        seen.add(n)


def load_spec(path: str | Path) -> CampaignSpec:
    """Read and check a campaign spec (TOML)."""
    file = Path(path)
    try:
        with file.open("rb") as fh:
            doc = tomllib.load(fh)
    except FileNotFoundError:
        raise DyncompInputError(f"{file}: file not found") from None
    except IsADirectoryError:
        raise DyncompInputError(f"{file}: is a folder, not a campaign spec (TOML)") from None
    except tomllib.TOMLDecodeError as exc:
        raise DyncompInputError(f"{file}: not valid TOML: {exc}") from None
    return parse_spec(doc, file)


def parse_spec(doc: dict[str, Any], file: Path) -> CampaignSpec:
    allowed = {"campaign", "rerun", "montecarlo", "suite"}
    for k in doc:
        if k not in allowed:
            raise fail(file, k, "unknown table", ", ".join(sorted(allowed)))
    if "campaign" not in doc:
        raise fail(file, "campaign", "missing the [campaign] table (name, seed, retries)")
    c = check_table(file, "campaign", doc["campaign"], _CAMPAIGN)
    seed = c.get("seed", 0)
    retries = c.get("retries", 3)
    if seed < 0:
        raise fail(file, "campaign.seed", f"must be >= 0, got {seed}")
    if not 0 <= retries <= 20:
        raise fail(file, "campaign.retries", f"must be in 0..20, got {retries}")

    def blocks(kind: str) -> list[tuple[str, dict[str, Any]]]:
        items = doc.get(kind, [])
        if not isinstance(items, list):
            raise fail(file, kind, f"expected an array of tables [[{kind}]]")
        return [(f"{kind}[{i}]", t) for i, t in enumerate(items)]

    reruns = []
    for key, t in blocks("rerun"):
        r = check_table(file, key, t, _RERUN)
        ov = _overrides(file, key, r)
        if "change" in r and (ov or "gravity_field" in r):
            raise fail(file, key, "give either change = ID or set / add / scale / gravity_field")
        if not ov and "gravity_field" not in r and "change" not in r:
            raise fail(
                file,
                key,
                "a rerun changes something: give change, set, add, scale or gravity_field",
            )
        reruns.append(
            Rerun(
                _name(file, f"{key}.name", r["name"]),
                r["scenario"],
                r.get("mode", "reference"),
                r.get("gravity_field"),
                ov,
                r.get("change"),
            )
        )
    mcs = []
    for key, t in blocks("montecarlo"):
        m = check_table(file, key, t, _MONTECARLO)
        if not 1 <= m["samples"] <= 1_000_000:
            raise fail(file, f"{key}.samples", f"must be in 1..1000000, got {m['samples']}")
        if m.get("seed", 0) < 0:
            raise fail(file, f"{key}.seed", f"must be >= 0, got {m['seed']}")
        mcs.append(
            MonteCarlo(
                _name(file, f"{key}.name", m["name"]),
                m["scenario"],
                m.get("mode", "reference"),
                m["samples"],
                m.get("seed", seed),
                _dispersions(file, f"{key}.dispersions", m["dispersions"]),
            )
        )
    suites = []
    for key, t in blocks("suite"):
        s = check_table(file, key, t, _SUITE)
        cfgs = tuple(
            _configuration(file, f"{key}.configurations[{i}]", item)
            for i, item in enumerate(s["configurations"])
        )
        if not cfgs:
            raise fail(file, f"{key}.configurations", "list at least one federate configuration")
        _unique(file, f"{key}.configurations", [x.name for x in cfgs])
        baseline = s.get("baseline", cfgs[0].name)
        if baseline not in {x.name for x in cfgs}:
            raise fail(
                file,
                f"{key}.baseline",
                f"{baseline!r} is not one of the configurations",
                ", ".join(x.name for x in cfgs),
            )
        scen = s.get("scenarios")
        suites.append(
            Suite(
                _name(file, f"{key}.name", s["name"]),
                None if scen is None else tuple(scen),
                cfgs,
                baseline,
                s.get("jeod", True),
            )
        )
    _unique(file, "blocks", [b.name for b in (*reruns, *mcs, *suites)])
    if not (reruns or mcs or suites):
        raise fail(file, "campaign", "no jobs: add [[rerun]], [[montecarlo]] or [[suite]] blocks")
    return CampaignSpec(file, c["name"], seed, retries, tuple(reruns), tuple(mcs), tuple(suites))


#: a spec showing every kind of block (``dyncomp campaign --example``)
EXAMPLE = """\
# A dyncomp campaign (docs/campaigns.md). Run: dyncomp campaign this.toml --out OUT
[campaign]
name = "example"
seed = 20071120          # Monte Carlo samples derive their seeds from this and their index
retries = 3              # attempts after a lost worker

# Attribution reruns: the reference rerun with one setting changed, compared with the
# unchanged reference under the scenario's criteria. Paths are keys of the engine
# configuration (`dyncomp show RUN_2 --engine-config reference`).
[[rerun]]
name = "mu of GEM-T1"
scenario = "RUN_2"
gravity_field = "GEMT1"

[[rerun]]
name = "TAI-UTC 33 s"
scenario = "RUN_2"
add = { "time.tai_minus_utc_s" = 1.0, "time.ut1_minus_tai_s" = -1.0 }

[[rerun]]
name = "UT1 +0.1 s"
scenario = "RUN_3B"
add = { "time.ut1_minus_tai_s" = 0.1 }

[[rerun]]
name = "Cd doubled"
scenario = "RUN_6B"
scale = { "drag.cd" = 2.0 }

[[rerun]]
name = "burn 1 s late"
scenario = "RUN_6C"
add = { "wrenches.*.t_on_s" = 1.0, "wrenches.*.t_off_s" = 1.0 }

# every one-setting change of dyncomp explain's attribution that applies to the scenario
# (`change = "ut1_+0.1s"` for one of them; docs/diagnosis.md lists the ids)
[[rerun]]
name = "attribution changes, RUN_3B"
scenario = "RUN_3B"
change = "all"

[[rerun]]
name = "rtol 1e-10"
scenario = "RUN_2"
set = { "integrator.rtol" = 1e-10 }

# Monte Carlo: each sample adds seeded random changes; every criterion of the scenario is
# evaluated against the undispersed reference, giving its sensitivity to the dispersion.
[[montecarlo]]
name = "initial velocity 1 mm/s"
scenario = "RUN_2"
samples = 50
[montecarlo.dispersions]
"initial_state.v_j2000_mps" = { sigma = 1e-3 }

[[montecarlo]]
name = "mass and drag"
scenario = "RUN_6B"
samples = 50
[montecarlo.dispersions]
"mass.mass_kg" = { sigma = 0.01, relative = true }
"drag.cd" = { half_width = 0.1, relative = true }
"initial_state.r_j2000_m" = { sigma = [1.0, 5.0, 1.0], axes = "ric" }

# Whole-suite runs: every scenario whose models exist, for each federate configuration,
# compared with the baseline configuration, the analytic federate where it applies and
# JEOD's rows.
[[suite]]
name = "federates"
configurations = [
  "reference",
  "reference-parity",
  { name = "parity, GEM-T1", federate = "reference-parity", gravity_field = "GEMT1" },
]
baseline = "reference"
"""
