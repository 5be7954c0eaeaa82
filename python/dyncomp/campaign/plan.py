"""A campaign as a plan of jobs, each keyed by the hash of what it computes.

A :class:`Job` is content-addressed: its key is the SHA-256 of the canonical JSON of its kind,
scenario id, the scenario's own SHA-256 (:meth:`Scenario.sha256`, the resolved definition),
its settings and the dyncomp version. Two blocks asking for the same computation share one
job, and a job whose file exists in the output folder is not computed again. Names of blocks
and configurations are labels kept in the plan, not in the key.

Job kinds:

* ``log``: one federate configuration run on one scenario; its output is the log
  (interchange format). The unchanged reference of a rerun or Monte Carlo block is a log job,
  and so is every (scenario, configuration) of a suite block.
* ``rerun``: the reference rerun with engine-configuration overrides, compared with the
  ``log`` job it needs under the scenario's criteria.
* ``sample``: one Monte Carlo sample: its seeded draws are overrides ``add``-ed to the
  configuration (recorded in the settings, so the key is the draw), compared with the
  undispersed reference log.
* ``suite``: the log of a configuration compared with the suite's baseline configuration,
  with the analytic federate where it is a valid reference and with JEOD's rows.
"""

from __future__ import annotations

import copy
import hashlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from dyncomp import DyncompInputError, __version__
from dyncomp.campaign.spec import (
    CampaignSpec,
    Dispersion,
    FederateConfig,
    MonteCarlo,
    Override,
    Rerun,
    Suite,
)
from dyncomp.catalogue import Scenario, list_scenarios, load_scenario
from dyncomp.catalogue._schema import fail
from dyncomp.catalogue.scenario import TRANSLATIONAL_FORCE_MODELS, canonical_json

KINDS = ("log", "rerun", "sample", "suite")
#: engine-configuration keys that name files or identify the run: never overridden (a result
#: keyed by settings must not depend on a machine's paths; use gravity_field for a field)
_FORBIDDEN_KEYS = ("id", "path", "ephemeris_dir", "ephemeris_provenance", "provenance")


@dataclass(frozen=True, eq=False)
class Job:
    """One computation of a campaign (see the module docstring for the kinds)."""

    kind: str
    scenario: str
    scenario_sha256: str
    settings: dict[str, Any]
    #: keys of the log jobs whose logs this job compares with
    needs: tuple[str, ...] = ()
    key: str = field(init=False)

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"unknown job kind {self.kind!r}")
        text = canonical_json(self.identity())
        object.__setattr__(self, "key", hashlib.sha256(text.encode("utf-8")).hexdigest())

    def identity(self) -> dict[str, Any]:
        """What the key hashes (canonical JSON)."""
        return {
            "kind": self.kind,
            "scenario": self.scenario,
            "scenario_sha256": self.scenario_sha256,
            "settings": self.settings,
            "needs": list(self.needs),
            "dyncomp_version": __version__,
        }

    def to_dict(self) -> dict[str, Any]:
        return {"key": self.key, **self.identity()}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Job:
        job = cls(d["kind"], d["scenario"], d["scenario_sha256"], d["settings"], tuple(d["needs"]))
        if job.key != d["key"]:
            raise DyncompInputError(
                f"job {d['key'][:12]}: its recorded key does not match its contents "
                f"({job.key[:12]}); was the plan written by another dyncomp version?"
            )
        return job


@dataclass
class Block:
    """One block of the spec and the keys of its jobs (in order: samples by index)."""

    name: str
    kind: str  # "rerun" | "montecarlo" | "suite"
    jobs: list[str] = field(default_factory=list)
    info: dict[str, Any] = field(default_factory=dict)


@dataclass
class Plan:
    name: str
    seed: int
    retries: int
    jobs: dict[str, Job] = field(default_factory=dict)
    blocks: list[Block] = field(default_factory=list)
    #: (block, scenario, reason) of suite scenarios or configurations not run
    skipped: list[tuple[str, str, str]] = field(default_factory=list)

    def add(self, job: Job) -> str:
        self.jobs.setdefault(job.key, job)
        return job.key

    def ordered(self) -> list[Job]:
        """Log jobs first (the others need them), each group in plan order."""
        jobs = list(self.jobs.values())
        return [j for j in jobs if j.kind == "log"] + [j for j in jobs if j.kind != "log"]

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "seed": self.seed,
            "retries": self.retries,
            "dyncomp_version": __version__,
            "jobs": [j.to_dict() for j in self.ordered()],
            "blocks": [
                {"name": b.name, "kind": b.kind, "jobs": b.jobs, "info": b.info}
                for b in self.blocks
            ],
            "skipped": [list(s) for s in self.skipped],
        }


# ----------------------------------------------------------------------------- overrides
def _targets(cfg: Any, parts: list[str], where: str, done: str = "") -> list[tuple[Any, Any]]:
    """(container, key) pairs the dotted path ``parts`` reaches in ``cfg``."""
    head, rest = parts[0], parts[1:]
    here = f"{done}.{head}" if done else head
    if head in _FORBIDDEN_KEYS:
        raise DyncompInputError(
            f"{where}: '{here}' names a file or the run's id and cannot be overridden "
            "(use gravity_field = NAME for another gravity field)"
        )
    if isinstance(cfg, dict):
        if head not in cfg:
            raise DyncompInputError(
                f"{where}: no key '{here}' in the engine configuration; keys there: "
                f"{', '.join(sorted(cfg))}"
            )
        idx: list[Any] = [head]
    elif isinstance(cfg, list):
        if head == "*":
            idx = list(range(len(cfg)))
        else:
            try:
                k = int(head)
            except ValueError:
                k = -1
            if not 0 <= k < len(cfg):
                raise DyncompInputError(
                    f"{where}: '{here}': expected an index 0..{len(cfg) - 1} or '*' into a list "
                    f"of {len(cfg)}"
                )
            idx = [k]
    else:
        raise DyncompInputError(f"{where}: '{done}' is a value, not a table or list")
    if not rest:
        return [(cfg, i) for i in idx]
    out: list[tuple[Any, Any]] = []
    for i in idx:
        sub = here if head != "*" else (f"{done}.{i}" if done else str(i))
        out += _targets(cfg[i], rest, where, sub)
    return out


def _is_num(x: Any) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool)


def _combine(old: Any, op: str, value: Any, where: str) -> Any:
    if op == "set":
        if old is None or type(old) is type(value) or (_is_num(old) and _is_num(value)):
            if isinstance(old, list) and len(old) != len(value):
                raise DyncompInputError(
                    f"{where}: expected a list of {len(old)} values, got {len(value)}"
                )
            return copy.deepcopy(value)
        raise DyncompInputError(
            f"{where}: cannot set a {type(old).__name__} ({old!r}) to {value!r}"
        )

    def one(a: Any, b: float) -> Any:
        if not _is_num(a):
            raise DyncompInputError(f"{where}: '{op}' needs a number, the value is {a!r}")
        r = a + b if op == "add" else a * b
        return int(r) if isinstance(a, int) and float(r).is_integer() else float(r)

    if isinstance(old, list):
        vals = value if isinstance(value, list) else [value] * len(old)
        if len(vals) != len(old):
            raise DyncompInputError(
                f"{where}: a list of {len(old)} values, the change has {len(vals)}"
            )
        return [one(a, b) for a, b in zip(old, vals, strict=True)]
    if isinstance(value, list):
        raise DyncompInputError(f"{where}: the value is a number, the change a list")
    return one(old, value)


def apply_overrides(
    cfg: dict[str, Any],
    overrides: list[Override] | tuple[Override, ...],
    where: str,
    allow_empty: bool = False,
) -> int:
    """Apply the overrides to the engine configuration ``cfg`` in place; return how many
    values changed. ``where`` prefixes error messages (file and key)."""
    n = 0
    for o in overrides:
        w = f"{where}: {o.op} '{o.path}'"
        targets = _targets(cfg, o.path.split("."), w)
        if not targets and not allow_empty:
            raise DyncompInputError(f"{w}: matches nothing in this scenario (an empty list)")
        for container, k in targets:
            container[k] = _combine(container[k], o.op, o.value, w)
            n += 1
    return n


def override_from_json(x: list[Any]) -> Override:
    return Override(str(x[0]), str(x[1]), x[2])


# ----------------------------------------------------------------------------- Monte Carlo
def sample_seed(block_seed: int, index: int) -> int:
    """The seed of sample ``index`` (63 bits): SHA-256 of the block's seed and the index, so
    a sample's draws depend on nothing else (more samples keep the first ones)."""
    h = hashlib.sha256(f"dyncomp-campaign-sample:{block_seed}:{index}".encode()).digest()
    return int.from_bytes(h[:8], "little") & (2**63 - 1)


def _ric_axes(cfg: dict[str, Any]) -> np.ndarray:
    """Columns: radial, in-track, cross-track unit vectors of the initial orbit (J2000)."""
    r = np.asarray(cfg["initial_state"]["r_j2000_m"], dtype=float)
    v = np.asarray(cfg["initial_state"]["v_j2000_mps"], dtype=float)
    R = r / np.linalg.norm(r)
    h = np.cross(r, v)
    C = h / np.linalg.norm(h)
    return np.column_stack([R, np.cross(C, R), C])


def draw(
    dispersions: tuple[Dispersion, ...], nominal: dict[str, Any], seed: int, where: str
) -> list[Override]:
    """The ``add`` overrides of one sample: per dispersion (spec order) standard normal or
    uniform(-1, 1) deviates from PCG64(seed), times the scale (times the nominal value for a
    relative dispersion; rotated from RIC axes for ``axes = "ric"``)."""
    rng = np.random.Generator(np.random.PCG64(seed))
    out: list[Override] = []
    for d in dispersions:
        w = f"{where}.{d.path}"
        targets = _targets(nominal, d.path.split("."), w)
        if len(targets) != 1:
            raise DyncompInputError(f"{w}: a dispersion needs a path to one value or vector")
        container, k = targets[0]
        nom = container[k]
        vec = isinstance(nom, list)
        vals = np.asarray(nom if vec else [nom], dtype=float)
        if not np.all(np.isfinite(vals)) or any(not _is_num(x) for x in (nom if vec else [nom])):
            raise DyncompInputError(f"{w}: the value {nom!r} is not a number or vector of them")
        n = len(vals)
        scale = np.asarray(d.scale if isinstance(d.scale, tuple) else [d.scale], dtype=float)
        if len(scale) not in (1, n):
            raise DyncompInputError(f"{w}: {len(scale)} scales for a value of {n} components")
        z = rng.standard_normal(n) if d.distribution == "normal" else rng.uniform(-1.0, 1.0, n)
        delta = z * scale * (vals if d.relative else 1.0)
        if d.axes == "ric":
            delta = _ric_axes(nominal) @ delta
        value: Any = [float(x) for x in delta] if vec else float(delta[0])
        out.append(Override(d.path, "add", value))
    return out


# ----------------------------------------------------------------------------- planning
def analytic_applies(scenario: Scenario) -> bool:
    """The Keplerian federate is a valid reference: point-mass Earth, no other force, and a
    test case (TC1, TC2) whose criteria it can answer (as ``dyncomp suite``)."""
    forces = set(TRANSLATIONAL_FORCE_MODELS) & set(scenario.required_models())
    return not forces and scenario.test_case in ("TC1", "TC2")


def _scenario(spec: CampaignSpec, key: str, sid: str) -> Scenario:
    from dyncomp.federates import check_models

    try:
        sc = load_scenario(sid)
        check_models(sc)
    except DyncompInputError as exc:
        raise fail(spec.path, f"{key}.scenario", str(exc)) from None
    return sc


def _engine_config(
    spec: CampaignSpec, key: str, sc: Scenario, mode: str, field: str | None
) -> dict[str, Any]:
    try:
        return sc.to_engine_config(mode, gravity_field=field)
    except DyncompInputError as exc:
        raise fail(spec.path, key, str(exc)) from None


def log_job(sc: Scenario, config: FederateConfig) -> Job:
    return Job("log", sc.id, sc.sha256(), config.as_json())


def _plain(mode: str) -> FederateConfig:
    return FederateConfig(mode, mode)


def _mc_block(spec: CampaignSpec, plan: Plan, key: str, mc: MonteCarlo) -> Block:
    sc = _scenario(spec, key, mc.scenario)
    nominal = _engine_config(spec, key, sc, mc.mode, None)
    ref = plan.add(log_job(sc, _plain(mc.mode)))
    block = Block(
        mc.name,
        "montecarlo",
        info={
            "scenario": sc.id,
            "mode": mc.mode,
            "samples": mc.samples,
            "seed": mc.seed,
            "dispersions": [d.as_json() for d in mc.dispersions],
            "reference": ref,
        },
    )
    where = f"{spec.path}: key '{key}.dispersions"
    for i in range(mc.samples):
        seed = sample_seed(mc.seed, i)
        draws = draw(mc.dispersions, nominal, seed, where)
        if i == 0:  # the paths were checked by draw(); check the combined change once
            apply_overrides(copy.deepcopy(nominal), draws, f"{where}'")
        settings = {
            "mode": mc.mode,
            "index": i,
            "seed": seed,
            "dispersions": [d.as_json() for d in mc.dispersions],
            "draws": [o.as_json() for o in draws],
        }
        block.jobs.append(plan.add(Job("sample", sc.id, sc.sha256(), settings, (ref,))))
    return block


def _suite_block(spec: CampaignSpec, plan: Plan, key: str, suite: Suite) -> Block:
    from dyncomp.federates import check_models

    ids = list(suite.scenarios) if suite.scenarios is not None else None
    if ids is None:
        ids = [s.id for s in list_scenarios()]
    configs = {c.name: c for c in suite.configurations}
    base = configs[suite.baseline]
    block = Block(
        suite.name,
        "suite",
        info={
            "configurations": {c.name: c.as_json() for c in suite.configurations},
            "baseline": suite.baseline,
            "jeod": suite.jeod,
            "jobs_by": [],
        },
    )
    for sid in ids:
        try:
            sc = load_scenario(sid)
        except DyncompInputError as exc:
            raise fail(spec.path, f"{key}.scenarios", str(exc)) from None
        try:
            check_models(sc)
        except DyncompInputError as exc:
            plan.skipped.append((suite.name, sid, str(exc)))
            continue
        if base.federate == "analytic" and not analytic_applies(sc):
            plan.skipped.append((suite.name, sid, "the baseline (analytic) does not apply"))
            continue
        logs: dict[str, str] = {}
        for c in suite.configurations:
            if c.federate == "analytic" and not analytic_applies(sc):
                continue
            mode = "reference" if c.federate == "analytic" else c.federate
            cfg = _engine_config(spec, f"{key}.configurations.{c.name}", sc, mode, c.gravity_field)
            apply_overrides(
                cfg, c.overrides, f"{spec.path}: key '{key}.configurations.{c.name}'", True
            )
            logs[c.name] = plan.add(log_job(sc, c))
        for c in suite.configurations:
            if c.name not in logs:
                continue
            needs = (logs[c.name],) if c.name == base.name else (logs[c.name], logs[base.name])
            settings = {
                "configuration": c.as_json(),
                "baseline": None if c.name == base.name else base.as_json(),
                "analytic": c.federate != "analytic" and analytic_applies(sc),
                "jeod": suite.jeod and c.federate != "analytic",
            }
            k = plan.add(Job("suite", sc.id, sc.sha256(), settings, needs))
            block.jobs.append(k)
            block.info["jobs_by"].append([sid, c.name, k])
    return block


def _attribution_changes(spec: CampaignSpec, key: str, sc: Scenario, r: Rerun) -> list[str]:
    """The ids of dyncomp.diagnose.attribution's changes a rerun block asks for."""
    from dyncomp.diagnose.attribution import CHANGES_BY_ID, applicable

    ok = [c.id for c in applicable(sc, r.mode)]
    if r.change == "all":
        return ok
    if r.change not in CHANGES_BY_ID:
        raise fail(
            spec.path,
            f"{key}.change",
            f"unknown change {r.change!r}",
            "all, " + ", ".join(CHANGES_BY_ID),
        )
    if r.change not in ok:
        raise fail(
            spec.path, f"{key}.change", f"{r.change!r} does not apply to {sc.id}", ", ".join(ok)
        )
    return [r.change]


def _rerun_block(spec: CampaignSpec, plan: Plan, key: str, r: Rerun) -> Block:
    sc = _scenario(spec, key, r.scenario)
    cfg = _engine_config(spec, key, sc, r.mode, r.gravity_field)
    apply_overrides(cfg, r.overrides, f"{spec.path}: key '{key}'")
    ref = plan.add(log_job(sc, _plain(r.mode)))
    block = Block(r.name, "rerun", info={"scenario": sc.id, "mode": r.mode, "reference": ref})
    if r.change is None:
        settings = {
            "mode": r.mode,
            "gravity_field": r.gravity_field,
            "overrides": [o.as_json() for o in r.overrides],
        }
        block.jobs.append(plan.add(Job("rerun", sc.id, sc.sha256(), settings, (ref,))))
        block.info["runs"] = [{"change": None, **settings}]
        return block
    block.info["runs"] = []
    for cid in _attribution_changes(spec, key, sc, r):
        settings = {"mode": r.mode, "change": cid}
        block.jobs.append(plan.add(Job("rerun", sc.id, sc.sha256(), settings, (ref,))))
        block.info["runs"].append({"change": cid, "gravity_field": None, "overrides": []})
    return block


def make_plan(spec: CampaignSpec) -> Plan:
    """Every job of the spec, deduplicated by key; inputs are checked here (scenario ids,
    models, gravity fields, override paths and values), so a bad spec fails before any job
    runs."""
    plan = Plan(spec.name, spec.seed, spec.retries)
    for i, r in enumerate(spec.reruns):
        plan.blocks.append(_rerun_block(spec, plan, f"rerun[{i}]", r))
    for i, mc in enumerate(spec.montecarlo):
        plan.blocks.append(_mc_block(spec, plan, f"montecarlo[{i}]", mc))
    for i, s in enumerate(spec.suites):
        plan.blocks.append(_suite_block(spec, plan, f"suite[{i}]", s))
    return plan
