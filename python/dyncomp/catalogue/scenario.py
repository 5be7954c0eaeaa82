"""Scenario files: loading, validation, resolution into the typed scenario.

The TOML format is documented in ``docs/scenario_format.md``. Shared fragments live in
``dyncomp/scenarios/fragments/*.toml`` (named tables), one file per scenario in
``dyncomp/scenarios/runs/<ID>.toml``. Resolution substitutes the fragments, derives what is
derived (circular orbits), checks the physics (positive mass, symmetric positive-definite
inertia, rotation matrices, time windows, ...) -- every user-facing check of the files is here,
each error naming the file, the key and what is allowed -- and produces

* ``Scenario.resolved``: the typed :class:`~dyncomp.catalogue.resolved.ResolvedScenario`
  (frozen dataclasses, SI, no machine paths);
* ``Scenario.settings``: its human-facing view (units in key names, degrees where the files use
  degrees), whose canonical JSON ``Scenario.sha256()`` hashes, and
* ``Scenario.to_engine_config(mode)``: the contract of ``crates/dyncomp_sim/src/config.rs``
  (SI, radians), :func:`~dyncomp.catalogue.contract.to_contract` of the resolved scenario with
  the data files located at run time (:class:`~dyncomp.catalogue.contract.DataLocator`).
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import tomllib
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.catalogue import datapath
from dyncomp.catalogue._schema import EULER_SEQUENCES, FRAMES, Field, check_table, fail
from dyncomp.catalogue.contract import (  # MODES, INTEGRATORS: re-exported, callers import them here
    INTEGRATORS,  # noqa: F401
    MODES,  # noqa: F401
    DataLocator,
    integrator,
    to_contract,
)
from dyncomp.catalogue.resolved import (
    Atmosphere,
    Attitude,
    Criterion,
    Difference,
    Drag,
    Earth,
    Fragments,
    GravityField,
    InitialState,
    Logging,
    MassProperties,
    Models,
    ResolvedScenario,
    ThirdBodies,
    TimeReferences,
    Wrench,
    settings_dict,
)

SCENARIO_DIR = Path(__file__).resolve().parent.parent / "scenarios"
FRAGMENT_DIR = SCENARIO_DIR / "fragments"
RUN_DIR = SCENARIO_DIR / "runs"

TEST_CASES = ("TC1", "TC2", "TC3", "TC4", "TC5", "TC6", "TC7", "TC8", "TC9", "TC10", "FULL")

#: The model vocabulary: THE one Python list of the models a scenario can need (names of
#: ``required_models()``, in this order). It must equal the Rust engine's
#: ``dyncomp._core.available_models()`` once every model is built (tests/test_catalogue.py
#: checks the two sets, so a model added on one side only fails a test); :func:`_models` maps
#: every name to the settings that need it.
MODEL_VOCABULARY = (
    "point_mass_gravity",
    "earth_orientation",
    "spherical_harmonics",
    "ephemeris_de405",
    "third_body",
    "atmosphere_met2",
    "drag",
    "rotation",
    "wrenches",
    "gravity_gradient_torque",
)

#: the models of MODEL_VOCABULARY that add translational accelerations to the point-mass
#: Earth (a scenario needing none of them has Keplerian translational motion)
TRANSLATIONAL_FORCE_MODELS = ("spherical_harmonics", "third_body", "drag", "wrenches")

# ---------------------------------------------------------------------------------------------
# Schemas

_DESC = {"description": Field("str"), "source": Field("str")}

FRAGMENT_SCHEMAS: dict[str, dict[str, Field]] = {
    "time": {
        **_DESC,
        "epoch_utc": Field("datetime"),
        "tai_minus_utc_s": Field("float"),
        "ut1_minus_tai_s": Field("float"),
        "tt_minus_tai_s": Field("float"),
    },
    "earth": {
        **_DESC,
        "r_eq_m": Field("float"),
        "flattening_inv": Field("float"),
        "omega_radps": Field("float"),
        "polar_motion_xp_yp_arcsec": Field("list2", required=False),
        "rnp_model": Field("str"),
        "rnp_update_interval_s": Field("float"),
    },
    "gravity_field": {
        **_DESC,
        "mu_m3ps2": Field("float"),
        "r_ref_m": Field("float"),
        "tide_system": Field("str"),
    },
    "third_bodies": {
        **_DESC,
        "ephemeris": Field("enum", choices=("DE405",)),
        "mu_sun_m3ps2": Field("float"),
        "mu_moon_m3ps2": Field("float"),
    },
    "mass": {
        **_DESC,
        "mass_kg": Field("float"),
        "cm_struct_m": Field("vec3"),
        "inertia_body_kgm2": Field("mat3"),
        "t_struct_to_body": Field("mat3"),
    },
    "orbit.state_vector": {
        **_DESC,
        "kind": Field("enum", choices=("state_vector", "circular")),
        "r_j2000_m": Field("vec3"),
        "v_j2000_mps": Field("vec3"),
    },
    "orbit.circular": {
        **_DESC,
        "kind": Field("enum", choices=("state_vector", "circular")),
        "period_s": Field("float"),
        "plane_of": Field("str"),
    },
    "attitude": {
        **_DESC,
        "reference": Field("enum", choices=FRAMES),
        "sequence": Field("enum", choices=EULER_SEQUENCES),
        "angles_deg": Field("vec3"),
        "rate_reference": Field("enum", choices=FRAMES),
        "rate_body_degps": Field("vec3"),
    },
    "solar": {
        **_DESC,
        "f107_sfu": Field("float"),
        "f107_avg_sfu": Field("float"),
        "ap": Field("float"),
    },
    "drag": {
        **_DESC,
        "enabled": Field("bool"),
        "cd": Field("float"),
        "area_m2": Field("float"),
        "density": Field("enum", choices=("atmosphere", "constant")),
        "constant_density_kgpm3": Field("float", required=False),
        "wind_scale": Field("float"),
    },
    "wrench": {
        **_DESC,
        "force_struct_n": Field("vec3"),
        "torque_struct_nm": Field("vec3"),
        "t_on_s": Field("float"),
        "t_off_s": Field("float"),
    },
    "logging": {
        **_DESC,
        "duration_s": Field("float"),
        "log_interval_s": Field("float"),
        "euler_lvlh": Field("enum", choices=EULER_SEQUENCES),
        "euler_j2000": Field("enum", choices=EULER_SEQUENCES),
    },
    "difference": {"text": Field("str")},
    "test_case": {
        "title": Field("str"),
        "paper_section": Field("str"),
        "purpose": Field("str"),
        "criteria": Field("list"),
    },
    "criterion": {
        "quantity": Field("str"),
        "tolerance": Field("float"),
        "unit": Field("str"),
        "note": Field("str", required=False),
        "sequence": Field("enum", required=False, choices=EULER_SEQUENCES),
    },
}

SCENARIO_SCHEMA: dict[str, Field] = {
    "id": Field("str"),
    "test_case": Field("enum", choices=TEST_CASES),
    "title": Field("str"),
    "source": Field("str"),
    "differences": Field("str_list"),
    "notes": Field("str_list"),
    "use": Field("table"),
    "models": Field("table"),
}

USE_KEYS = (
    "time",
    "earth",
    "gravity_field",
    "third_bodies",
    "mass",
    "orbit",
    "attitude",
    "solar",
    "drag",
    "logging",
)
USE_SCHEMA: dict[str, Field] = {k: Field("str") for k in USE_KEYS} | {"wrenches": Field("str_list")}

MODELS_SCHEMA: dict[str, Field] = {
    "gravity_degree": Field("int"),
    "gravity_gradient": Field("bool"),
    "sun": Field("bool"),
    "moon": Field("bool"),
    "atmosphere": Field("enum", choices=("met2", "none")),
    "gravity_gradient_torque": Field("bool"),
    "rotation": Field("bool"),
}

# Which fragment file holds which `use` key, and the table inside it.
_FRAGMENT_FILES = {
    "time": ("time.toml", None, "time"),
    "earth": ("earth.toml", None, "earth"),
    "gravity_field": ("gravity.toml", "fields", "gravity_field"),
    "third_bodies": ("gravity.toml", "third_bodies", "third_bodies"),
    "mass": ("mass.toml", None, "mass"),
    "orbit": ("orbits.toml", None, None),
    "attitude": ("attitude.toml", None, "attitude"),
    "solar": ("solar.toml", None, "solar"),
    "drag": ("drag.toml", None, "drag"),
    "wrenches": ("wrenches.toml", None, "wrench"),
    "logging": ("logging.toml", None, "logging"),
}


def _check(file: Path | str, prefix: str, table: Any, schema: dict[str, Field]) -> dict[str, Any]:
    return check_table(file, prefix, table, schema)


# ---------------------------------------------------------------------------------------------
# Fragment loading


def _load_toml(path: Path) -> dict[str, Any]:
    try:
        with path.open("rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise DyncompInputError(f"{path}: file not found") from None
    except tomllib.TOMLDecodeError as exc:
        raise DyncompInputError(f"{path}: not valid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        line = path.read_bytes()[: exc.start].count(b"\n") + 1
        raise DyncompInputError(f"{path}: line {line}: not UTF-8 text ({exc.reason})") from None


@cache
def _fragment_file(fragment_dir: Path, name: str) -> dict[str, Any]:
    return _load_toml(fragment_dir / name)


class _Fragments:
    """Access to the named tables of the fragment files, validated on first use."""

    def __init__(self, fragment_dir: Path) -> None:
        self.dir = fragment_dir

    def get(self, use_key: str, name: str, scenario_file: Path) -> tuple[dict[str, Any], Path]:
        fname, section, schema_name = _FRAGMENT_FILES[use_key]
        path = self.dir / fname
        doc = _fragment_file(self.dir, fname)
        tables = doc.get(section, {}) if section else doc
        if name not in tables or not isinstance(tables[name], dict):
            known = sorted(k for k, v in tables.items() if isinstance(v, dict))
            key = f"use.{use_key}"
            raise fail(
                scenario_file,
                key,
                f"unknown {use_key} fragment {name!r} (in {path})",
                ", ".join(known),
            )
        table = tables[name]
        prefix = f"{section}.{name}" if section else name
        if schema_name is None:  # orbits: schema depends on kind
            kind = table.get("kind")
            if kind not in ("state_vector", "circular"):
                raise fail(
                    path, f"{prefix}.kind", f"unknown orbit kind {kind!r}", "state_vector, circular"
                )
            schema_name = f"orbit.{kind}"
        return _check(path, prefix, table, FRAGMENT_SCHEMAS[schema_name]), path

    def differences(self) -> dict[str, str]:
        path = self.dir / "differences.toml"
        doc = _fragment_file(self.dir, "differences.toml")
        return {
            k: _check(path, k, v, FRAGMENT_SCHEMAS["difference"])["text"] for k, v in doc.items()
        }

    def test_cases(self) -> dict[str, dict[str, Any]]:
        path = self.dir / "test_cases.toml"
        doc = _fragment_file(self.dir, "test_cases.toml")
        out: dict[str, dict[str, Any]] = {}
        for k, v in doc.items():
            if k not in TEST_CASES:
                raise fail(path, k, "unknown test case", ", ".join(TEST_CASES))
            tc = _check(path, k, v, FRAGMENT_SCHEMAS["test_case"])
            tc["criteria"] = [
                _check(path, f"{k}.criteria[{i}]", c, FRAGMENT_SCHEMAS["criterion"])
                for i, c in enumerate(tc["criteria"])
            ]
            out[k] = tc
        return out


# ---------------------------------------------------------------------------------------------
# Physics checks and derivations


def _check_mass(file: Path, prefix: str, m: dict[str, Any]) -> None:
    if not m["mass_kg"] > 0.0:
        raise fail(file, f"{prefix}.mass_kg", f"mass must be positive, got {m['mass_kg']}")
    inertia = np.array(m["inertia_body_kgm2"])
    scale = float(np.max(np.abs(inertia)))
    if scale == 0.0 or not np.allclose(inertia, inertia.T, rtol=0.0, atol=1e-12 * scale):
        raise fail(
            file,
            f"{prefix}.inertia_body_kgm2",
            "the inertia tensor must be symmetric (I[i][j] == I[j][i]) and non-zero",
        )
    eig = np.linalg.eigvalsh(inertia)
    if eig[0] <= 0.0:
        raise fail(
            file,
            f"{prefix}.inertia_body_kgm2",
            f"the inertia tensor must be positive definite (principal moments {eig.tolist()})",
        )
    if eig[0] + eig[1] < eig[2] * (1.0 - 1e-12):
        raise fail(
            file,
            f"{prefix}.inertia_body_kgm2",
            f"principal moments {eig.tolist()} violate the triangle inequality I1 + I2 >= I3",
        )
    t = np.array(m["t_struct_to_body"])
    if not np.allclose(t @ t.T, np.eye(3), atol=1e-12) or np.linalg.det(t) < 0.0:
        raise fail(
            file,
            f"{prefix}.t_struct_to_body",
            "must be a proper rotation matrix (orthonormal rows, determinant +1)",
        )


def _v3(x: list[float]) -> tuple[float, float, float]:
    return (float(x[0]), float(x[1]), float(x[2]))


def _m3(x: list[list[float]]) -> tuple[tuple[float, float, float], ...]:
    return tuple(_v3(row) for row in x)


def _check_wrench(file: Path, name: str, w: dict[str, Any]) -> None:
    if not w["t_off_s"] > w["t_on_s"]:
        raise fail(
            file,
            f"{name}.t_off_s",
            f"t_off_s ({w['t_off_s']}) must be greater than t_on_s ({w['t_on_s']})",
        )
    if w["t_on_s"] < 0.0:
        raise fail(file, f"{name}.t_on_s", f"must be >= 0, got {w['t_on_s']}")


def _circular_state(mu: float, period_s: float, r_plane: list[float], v_plane: list[float]):
    """Circular orbit of the given period in the plane of (r_plane, v_plane), starting on the
    direction of r_plane: a = (mu (T / 2 pi)^2)^(1/3) (Kepler's third law)."""
    a = (mu * (period_s / (2.0 * math.pi)) ** 2) ** (1.0 / 3.0)
    r = np.array(r_plane)
    h = np.cross(r, np.array(v_plane))
    r_hat = r / np.linalg.norm(r)
    h_hat = h / np.linalg.norm(h)
    v_hat = np.cross(h_hat, r_hat)
    return (a * r_hat).tolist(), (math.sqrt(mu / a) * v_hat).tolist(), a


# ---------------------------------------------------------------------------------------------
# The Scenario


@dataclass(frozen=True)
class ScenarioInfo:
    id: str
    test_case: str
    title: str


class Scenario:
    """A validated, resolved scenario of the catalogue: the typed :attr:`resolved` and the
    views older callers use (:attr:`settings`, :meth:`to_engine_config`, :meth:`run_settings`),
    all derived from it."""

    def __init__(self, path: Path, resolved: ResolvedScenario) -> None:
        self.path = path
        #: the typed scenario (SI, no machine paths); adapters translate from it
        self.resolved = resolved
        self._settings = settings_dict(resolved)

    # -- identity
    @property
    def id(self) -> str:
        return self.resolved.id

    @property
    def test_case(self) -> str:
        return self.resolved.test_case

    @property
    def title(self) -> str:
        return self.resolved.title

    @property
    def settings(self) -> dict[str, Any]:
        """The resolved, human-facing settings (a deep copy; units in key names)."""
        return copy.deepcopy(self._settings)

    def info(self) -> ScenarioInfo:
        return ScenarioInfo(self.id, self.test_case, self.title)

    def sha256(self) -> str:
        """SHA-256 of the canonical resolved definition (the settings as sorted, compact JSON)."""
        return hashlib.sha256(canonical_json(self._settings).encode("utf-8")).hexdigest()

    # -- models
    def required_models(self) -> list[str]:
        """Models this scenario needs (affecting the dynamics or logged), vocabulary order."""
        return list(self.resolved.models.required)

    def logged_only_models(self) -> list[str]:
        """The required models that are computed and logged but do not affect the dynamics."""
        return list(self.resolved.models.logged_only)

    # -- data files
    def gravity_field_file(self, gravity_field: str | None = None) -> datapath.GfcHeader | None:
        """Locate and check the .gfc file the scenario (or the override) needs; None for a
        point-mass Earth with a catalogue field (no file needed)."""
        return DataLocator().gravity_field_file(self.resolved, gravity_field)

    def deviations(self, gravity_field: str | None = None) -> list[str]:
        """Deviations from the catalogue definition that a run with these options makes."""
        dev: list[str] = []
        own = self.resolved.gravity.name
        if gravity_field is not None and gravity_field != own:
            dev.append(
                f"gravity field {gravity_field} instead of the scenario's "
                f"{own} (mu and reference radius of "
                f"{gravity_field}; initial state unchanged)"
            )
        return dev

    def run_settings(self, mode: str, gravity_field: str | None = None) -> dict[str, Any]:
        """The settings plus what a particular run adds: mode, integrator, deviations (for log
        metadata). ``settings_sha256`` is the hash of the unmodified scenario."""
        s = self.settings
        s["run"] = {
            "mode": mode,
            "integrator": integrator(mode),
            "deviations": self.deviations(gravity_field),
            "settings_sha256": self.sha256(),
        }
        if gravity_field is not None:
            lf = DataLocator().locate(self.resolved, gravity_field).gravity
            s["gravity"]["field"] = gravity_field
            s["gravity"]["mu_earth_m3ps2"] = lf.mu_m3ps2
            s["gravity"]["r_ref_m"] = lf.r_ref_m
        return s

    def to_engine_config(
        self,
        mode: str,
        gravity_field: str | None = None,
        policies: str | dict[str, Any] | None = None,
    ) -> dict[str, Any]:
        """The contract of ``crates/dyncomp_sim/src/config.rs`` (SI, radians):
        :func:`~dyncomp.catalogue.contract.to_contract` of :attr:`resolved` with the data files
        located on this machine (:class:`~dyncomp.catalogue.contract.DataLocator`).

        ``mode``: "reference" (gauss_jackson, automatic step) or "reference-parity" (JEOD RK4,
        0.03125 s).
        ``gravity_field``: use this field (name on the data search path) instead of the
        scenario's; see :meth:`deviations` / :meth:`run_settings` for the record of it.
        ``policies``: evaluation policies (a preset name or explicit); None: the mode's."""
        integrator(mode)  # an unknown mode is reported before any data file is looked for
        data = DataLocator().locate(self.resolved, gravity_field)
        return to_contract(self.resolved, mode, data, policies)

    def __repr__(self) -> str:
        return f"Scenario({self.id!r}, {self.test_case}, {self.title!r})"


def canonical_json(obj: Any) -> str:
    """Sorted-key, compact, NaN-free JSON: the canonical text that :meth:`Scenario.sha256` hashes."""
    return json.dumps(
        obj, sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False
    )


def _known_fields(fragment_dir: Path = FRAGMENT_DIR) -> dict[str, dict[str, Any]]:
    doc = _fragment_file(fragment_dir, "gravity.toml")
    path = fragment_dir / "gravity.toml"
    return {
        k: _check(path, f"fields.{k}", v, FRAGMENT_SCHEMAS["gravity_field"])
        for k, v in doc.get("fields", {}).items()
    }


def known_gravity_fields(fragment_dir: Path = FRAGMENT_DIR) -> dict[str, tuple[float, float]]:
    """The catalogue's gravity fields (``gravity.toml``): name -> (mu [m^3/s^2], r_ref [m])."""
    return {k: (v["mu_m3ps2"], v["r_ref_m"]) for k, v in _known_fields(fragment_dir).items()}


# ---------------------------------------------------------------------------------------------
# Resolution


def resolve_file(path: Path, fragment_dir: Path = FRAGMENT_DIR) -> Scenario:
    """Load, validate and resolve one scenario file."""
    doc = _load_toml(path)
    top = _check(path, "", doc, SCENARIO_SCHEMA)
    if top["id"] != path.stem:
        raise fail(path, "id", f"id {top['id']!r} must equal the file name {path.stem!r}")
    use = _check(path, "use", top["use"], USE_SCHEMA)
    models = _check(path, "models", top["models"], MODELS_SCHEMA)
    frags = _Fragments(fragment_dir)

    diffs_all = frags.differences()
    for i, d in enumerate(top["differences"]):
        if d not in diffs_all:
            raise fail(path, f"differences[{i}]", f"unknown difference {d!r}", ", ".join(diffs_all))
    tcs = frags.test_cases()
    if top["test_case"] not in tcs:
        raise fail(path, "test_case", f"{top['test_case']} has no entry in test_cases.toml")
    tc = tcs[top["test_case"]]

    got: dict[str, tuple[dict[str, Any], Path]] = {k: frags.get(k, use[k], path) for k in USE_KEYS}
    time, _ = got["time"]
    earth, _ = got["earth"]
    field, _ = got["gravity_field"]
    third, _ = got["third_bodies"]
    mass, mass_path = got["mass"]
    orbit, orbit_path = got["orbit"]
    att, _ = got["attitude"]
    solar, solar_path = got["solar"]
    drag, drag_path = got["drag"]
    log, log_path = got["logging"]

    # --- checks of values
    degree = models["gravity_degree"]
    if degree < 0 or degree == 1:
        raise fail(path, "models.gravity_degree", f"got {degree}", "0 (point mass) or 2, 3, ...")
    if models["gravity_gradient_torque"] and not models["gravity_gradient"]:
        raise fail(
            path,
            "models.gravity_gradient",
            "the gravity-gradient torque needs the gravity-gradient matrix",
            "true when gravity_gradient_torque = true",
        )
    _check_mass(mass_path, use["mass"], mass)
    for k in ("f107_sfu", "f107_avg_sfu", "ap"):
        if solar[k] < 0.0:
            raise fail(solar_path, f"{use['solar']}.{k}", f"must be >= 0, got {solar[k]}")
    if drag["enabled"]:
        for k in ("cd", "area_m2"):
            if not drag[k] > 0.0:
                raise fail(
                    drag_path,
                    f"{use['drag']}.{k}",
                    f"must be > 0 when drag is enabled, got {drag[k]}",
                )
        if drag["density"] == "atmosphere" and models["atmosphere"] == "none":
            raise fail(
                path,
                "models.atmosphere",
                "drag with atmosphere density needs an atmosphere",
                "met2",
            )
    if drag["density"] == "constant":
        rho = drag.get("constant_density_kgpm3")
        if rho is None or not rho > 0.0:
            raise fail(
                drag_path,
                f"{use['drag']}.constant_density_kgpm3",
                "density = 'constant' needs a positive constant_density_kgpm3",
            )
    elif "constant_density_kgpm3" in drag:
        raise fail(
            drag_path,
            f"{use['drag']}.constant_density_kgpm3",
            "only allowed with density = 'constant'",
        )
    dur, dt = log["duration_s"], log["log_interval_s"]
    if not dur > 0.0 or not dt > 0.0:
        raise fail(
            log_path, f"{use['logging']}.duration_s", "duration_s and log_interval_s must be > 0"
        )
    n_rec = dur / dt
    if abs(n_rec - round(n_rec)) > 1e-9 * max(1.0, n_rec):
        raise fail(
            log_path,
            f"{use['logging']}.log_interval_s",
            f"duration_s {dur} is not a whole multiple of log_interval_s {dt}",
        )
    for k in ("r_eq_m", "flattening_inv", "omega_radps", "rnp_update_interval_s"):
        if not earth[k] > 0.0:
            raise fail(
                fragment_dir / "earth.toml", f"{use['earth']}.{k}", f"must be > 0, got {earth[k]}"
            )

    mu = field["mu_m3ps2"]
    if orbit["kind"] == "circular":
        orbits_doc = _fragment_file(fragment_dir, "orbits.toml")
        plane = orbits_doc.get(orbit["plane_of"])
        if not isinstance(plane, dict) or plane.get("kind") != "state_vector":
            known = sorted(
                k
                for k, v in orbits_doc.items()
                if isinstance(v, dict) and v.get("kind") == "state_vector"
            )
            raise fail(
                orbit_path,
                f"{use['orbit']}.plane_of",
                f"unknown state-vector orbit {orbit['plane_of']!r}",
                ", ".join(known),
            )
        plane = _check(orbit_path, orbit["plane_of"], plane, FRAGMENT_SCHEMAS["orbit.state_vector"])
        if not orbit["period_s"] > 0.0:
            raise fail(orbit_path, f"{use['orbit']}.period_s", "must be > 0")
        r, v, _a = _circular_state(mu, orbit["period_s"], plane["r_j2000_m"], plane["v_j2000_mps"])
        derivation = (
            f"circular, period {orbit['period_s']:g} s with mu {mu:.12g} m^3/s^2 ({use['gravity_field']}), "
            f"in the plane of '{orbit['plane_of']}', starting on its initial radius direction"
        )
    else:
        r, v = orbit["r_j2000_m"], orbit["v_j2000_mps"]
        derivation = "state vector as given"
    if np.linalg.norm(r) <= earth["r_eq_m"]:
        raise fail(
            orbit_path, f"{use['orbit']}.r_j2000_m", "the initial position is inside the Earth"
        )

    wrenches: list[Wrench] = []
    for i, wname in enumerate(use["wrenches"]):
        try:
            w, wpath = frags.get("wrenches", wname, path)
        except DyncompInputError as exc:
            raise DyncompInputError(
                str(exc).replace("key 'use.wrenches'", f"key 'use.wrenches[{i}]'")
            ) from None
        _check_wrench(wpath, wname, w)
        wrenches.append(
            Wrench(
                name=wname,
                description=w["description"],
                force_struct_n=_v3(w["force_struct_n"]),
                torque_struct_nm=_v3(w["torque_struct_nm"]),
                t_on_s=w["t_on_s"],
                t_off_s=w["t_off_s"],
            )
        )

    epoch = time["epoch_utc"]
    epoch_iso = epoch.strftime("%Y-%m-%dT%H:%M:%S")
    if epoch.microsecond:
        epoch_iso += f".{epoch.microsecond:06d}".rstrip("0")
    epoch_iso += "Z"

    ephemeris = third["ephemeris"] if (models["sun"] or models["moon"]) else None
    pm = earth.get("polar_motion_xp_yp_arcsec")

    gravity = GravityField(
        name=use["gravity_field"],
        mu_m3ps2=mu,
        r_ref_m=field["r_ref_m"],
        tide_system=field["tide_system"],
        degree=degree,
        order=degree,
        gradient=models["gravity_gradient"],
    )
    third_bodies = ThirdBodies(
        sun=models["sun"],
        moon=models["moon"],
        mu_sun_m3ps2=third["mu_sun_m3ps2"],
        mu_moon_m3ps2=third["mu_moon_m3ps2"],
        ephemeris=ephemeris,
    )
    atmosphere = Atmosphere(
        model=models["atmosphere"],
        solar_activity=use["solar"],
        f107_sfu=solar["f107_sfu"],
        f107_avg_sfu=solar["f107_avg_sfu"],
        ap=solar["ap"],
    )
    drag_r = Drag(
        enabled=drag["enabled"],
        cd=drag["cd"],
        area_m2=drag["area_m2"],
        density=drag["density"],
        constant_density_kgpm3=drag.get("constant_density_kgpm3"),
        wind_scale=drag["wind_scale"],
        wind_omega_radps=drag["wind_scale"] * earth["omega_radps"],
    )
    wrenches_r = tuple(wrenches)
    required, logged_only = _models(
        gravity, third_bodies, atmosphere, drag_r, models["rotation"], wrenches_r, models
    )
    resolved = ResolvedScenario(
        id=top["id"],
        test_case=top["test_case"],
        test_case_title=tc["title"],
        paper_section=tc["paper_section"],
        title=top["title"],
        source=top["source"],
        differences=tuple(Difference(d, diffs_all[d]) for d in top["differences"]),
        notes=tuple(top["notes"]),
        fragments=Fragments(**{k: use[k] for k in USE_KEYS}, wrenches=tuple(use["wrenches"])),
        time=TimeReferences(
            epoch_utc=epoch_iso,
            tai_minus_utc_s=time["tai_minus_utc_s"],
            ut1_minus_tai_s=time["ut1_minus_tai_s"],
            tt_minus_tai_s=time["tt_minus_tai_s"],
        ),
        earth=Earth(
            r_eq_m=earth["r_eq_m"],
            flattening_inv=earth["flattening_inv"],
            omega_radps=earth["omega_radps"],
            polar_motion_xp_yp_arcsec=None if pm is None else (pm[0], pm[1]),
            rnp_model=earth["rnp_model"],
            rnp_update_interval_s=earth["rnp_update_interval_s"],
        ),
        gravity=gravity,
        third_bodies=third_bodies,
        atmosphere=atmosphere,
        drag=drag_r,
        mass=MassProperties(
            name=use["mass"],
            mass_kg=mass["mass_kg"],
            cm_struct_m=_v3(mass["cm_struct_m"]),
            inertia_body_kgm2=_m3(mass["inertia_body_kgm2"]),  # type: ignore[arg-type]
            t_struct_to_body=_m3(mass["t_struct_to_body"]),  # type: ignore[arg-type]
        ),
        initial_state=InitialState(
            orbit=use["orbit"],
            orbit_derivation=derivation,
            r_j2000_m=_v3(r),
            v_j2000_mps=_v3(v),
            attitude=Attitude(
                name=use["attitude"],
                reference=att["reference"],
                sequence=att["sequence"],
                angles_deg=_v3(att["angles_deg"]),
                rate_reference=att["rate_reference"],
                rate_body_degps=_v3(att["rate_body_degps"]),
            ),
        ),
        rotation=models["rotation"],
        gravity_gradient_torque=models["gravity_gradient_torque"],
        wrenches=wrenches_r,
        logging=Logging(
            duration_s=dur,
            log_interval_s=dt,
            n_records=round(n_rec) + 1,
            euler_lvlh=log["euler_lvlh"],
            euler_j2000=log["euler_j2000"],
        ),
        models=Models(tuple(required), tuple(logged_only)),
        criteria=tuple(Criterion(**c) for c in tc["criteria"]),
    )
    return Scenario(path, resolved)


def _models(
    g: GravityField,
    tb: ThirdBodies,
    atm: Atmosphere,
    dr: Drag,
    rotation: bool,
    wrenches: tuple[Wrench, ...],
    models: dict[str, Any],
) -> tuple[list[str], list[str]]:
    """Required models (affect the dynamics or are logged) and the logged-only subset."""
    met_feeds_drag = dr.enabled and dr.density == "atmosphere"
    dyn: dict[str, bool] = {
        "point_mass_gravity": True,
        # Earth orientation rotates the field (harmonics) and places the vehicle for MET
        # (geodetic position) when MET density drives drag; otherwise only logged (ECEF, RNP).
        "earth_orientation": (not g.spherical) or met_feeds_drag,
        "spherical_harmonics": not g.spherical,
        "ephemeris_de405": tb.any,
        "third_body": tb.any,
        "atmosphere_met2": met_feeds_drag,
        "drag": dr.enabled,
        "rotation": rotation,
        "wrenches": bool(wrenches),
        "gravity_gradient_torque": models["gravity_gradient_torque"],
    }
    logged = {
        "earth_orientation": True,  # ECEF position and R, N, P are logged in every run
        "atmosphere_met2": atm.model == "met2",  # MET computed and logged
    }
    if set(dyn) != set(MODEL_VOCABULARY) or not set(logged) <= set(dyn):
        off = sorted((set(dyn) | set(logged)) ^ set(MODEL_VOCABULARY))
        raise RuntimeError(  # a programming error: the mapping and the vocabulary disagree
            f"catalogue model mapping out of step with MODEL_VOCABULARY: {off}"
        )
    required = [m for m in MODEL_VOCABULARY if dyn[m] or logged.get(m)]
    logged_only = [m for m in required if not dyn.get(m)]
    return required, logged_only


def check_fragments(fragment_dir: Path = FRAGMENT_DIR) -> dict[str, int]:
    """Validate every table of every fragment file, used by a scenario or not. Returns the
    number of tables checked per fragment kind; raises ``DyncompInputError`` at the first fault."""
    frags = _Fragments(fragment_dir)
    counts: dict[str, int] = {}
    for use_key, (fname, section, _schema_name) in _FRAGMENT_FILES.items():
        doc = _fragment_file(fragment_dir, fname)
        tables = doc.get(section, {}) if section else doc
        for name in tables:
            frag, fpath = frags.get(use_key, name, fragment_dir / fname)
            if use_key == "mass":
                _check_mass(fpath, name, frag)
            if use_key == "wrenches":
                _check_wrench(fpath, name, frag)
            counts[use_key] = counts.get(use_key, 0) + 1
    counts["differences"] = len(frags.differences())
    counts["test_cases"] = len(frags.test_cases())
    return counts


# ---------------------------------------------------------------------------------------------
# Catalogue


def _run_files(run_dir: Path = RUN_DIR) -> dict[str, Path]:
    return {p.stem: p for p in sorted(run_dir.glob("*.toml"))}


def _sort_key(sid: str) -> tuple:
    if sid.startswith("RUN_"):
        rest = sid[4:]
        num = "".join(ch for ch in rest if ch.isdigit())
        return (0, int(num) if num else 0, rest)
    return (1, 0 if sid.startswith("PAPER") else 1, sid)


@cache
def _load_cached(scenario_id: str) -> Scenario:
    files = _run_files()
    return resolve_file(files[scenario_id])


def scenario_ids() -> list[str]:
    """Ids of every scenario file, in test-case order."""
    return sorted(_run_files(), key=_sort_key)


def load_scenario(scenario_id: str) -> Scenario:
    """Load, validate and resolve the scenario ``scenario_id`` (e.g. "RUN_2")."""
    ids = scenario_ids()
    if scenario_id not in ids:
        raise DyncompInputError(
            f"unknown scenario {scenario_id!r}; known scenarios: {', '.join(ids)}"
        )
    return _load_cached(scenario_id)


def list_scenarios() -> list[ScenarioInfo]:
    """Every scenario of the catalogue (id, test case, title), in test-case order."""
    return [load_scenario(sid).info() for sid in scenario_ids()]


def test_cases() -> dict[str, dict[str, Any]]:
    """The paper's test cases with title, section, purpose and success criteria."""
    return copy.deepcopy(_Fragments(FRAGMENT_DIR).test_cases())


def differences() -> dict[str, str]:
    """The paper-vs-JEOD differences (SCENARIOS.md sec. 13), by key D1..D15."""
    return dict(_Fragments(FRAGMENT_DIR).differences())
