"""Scenario files: loading, validation, resolution into settings and engine configuration.

The TOML format is documented in ``docs/scenario_format.md``. Shared fragments live in
``dyncomp/scenarios/fragments/*.toml`` (named tables), one file per scenario in
``dyncomp/scenarios/runs/<ID>.toml``. Resolution substitutes the fragments, derives what is
derived (circular orbits), checks the physics (positive mass, symmetric positive-definite
inertia, rotation matrices, time windows, ...) and produces

* ``Scenario.settings``: the human-facing resolved settings (units in key names, degrees where
  the files use degrees), and
* ``Scenario.to_engine_config(mode)``: the dict of ``crates/dyncomp_sim/src/config.rs``
  (SI, radians), which the Rust engine deserialises.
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
from dyncomp.data import ephemeris_label
from dyncomp.data import label as data_label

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

MODES = ("reference", "reference-parity")

# Integrator settings per mode. "reference": DOP853. The engine reads atol in metres and scales
# it per state component (crates/dyncomp_sim/src/run.rs: velocity x1e-3 /s, quaternion x1e-7 /m,
# rate x1e-10 /(m s)). Measured on RUN_2 against closed-form Kepler over 28,800 s (max position
# error): rtol 1e-13 / atol 1e-6 -> 2.9e-5 m; 1e-13 / 1e-9 -> 7.8e-6 m; 1e-14 / 1e-9 -> 4.4e-7 m
# (435 steps, ~0.01 s). The reference must sit far below the tightest position criterion
# (1e-3 m, test cases 2, 4, 5), so rtol 1e-14 (still ~45 ulp, no step-size collapse in any
# scenario) and atol 1e-9 m are used. step_s is only the initial step guess.
# "reference-parity": JEOD's fixed-step classical RK4 at 32 Hz (SCENARIOS.md sec. 1); its
# tolerances are not used (kept valid for the contract).
INTEGRATORS = {
    "reference": {"method": "dop853", "step_s": 60.0, "rtol": 1e-14, "atol": 1e-9},
    "reference-parity": {"method": "rk4_parity", "step_s": 0.03125, "rtol": 1e-14, "atol": 1e-9},
}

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
    """A validated, resolved scenario of the catalogue."""

    def __init__(self, path: Path, settings: dict[str, Any]) -> None:
        self.path = path
        self._settings = settings

    # -- identity
    @property
    def id(self) -> str:
        return self._settings["id"]

    @property
    def test_case(self) -> str:
        return self._settings["test_case"]

    @property
    def title(self) -> str:
        return self._settings["title"]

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
        return list(self._settings["models"]["required"])

    def logged_only_models(self) -> list[str]:
        """The required models that are computed and logged but do not affect the dynamics."""
        return list(self._settings["models"]["logged_only"])

    # -- data files
    def gravity_field_file(self, gravity_field: str | None = None) -> datapath.GfcHeader | None:
        """Locate and check the .gfc file the scenario (or the override) needs; None for a
        point-mass Earth with a catalogue field (no file needed)."""
        g = self._settings["gravity"]
        name = gravity_field or g["field"]
        known = _known_fields()
        if g["degree"] == 0 and name in known:
            return None
        header = datapath.read_gfc_header(datapath.find_gravity_file(name))
        if header.max_degree < g["degree"]:
            raise DyncompInputError(
                f"{header.path}: gravity field {name} has max_degree {header.max_degree}, but "
                f"scenario {self.id} needs degree {g['degree']}; use a file of degree >= "
                f"{g['degree']} (put it in a folder listed in DYNCOMP_DATA)"
            )
        if header.norm != "fully_normalized":
            raise DyncompInputError(
                f"{header.path}: header 'norm' is {header.norm!r}; allowed: fully_normalized"
            )
        if name in known:
            mu, r = known[name]["mu_m3ps2"], known[name]["r_ref_m"]
            if not (
                math.isclose(header.earth_gravity_constant, mu, rel_tol=1e-12)
                and math.isclose(header.radius, r, rel_tol=1e-12)
            ):
                raise DyncompInputError(
                    f"{header.path}: header earth_gravity_constant {header.earth_gravity_constant} "
                    f"/ radius {header.radius} disagree with the catalogue's {name} "
                    f"(mu {mu}, R {r}, gravity.toml); is this the right file for {name}?"
                )
        return header

    def deviations(self, gravity_field: str | None = None) -> list[str]:
        """Deviations from the catalogue definition that a run with these options makes."""
        dev: list[str] = []
        if gravity_field is not None and gravity_field != self._settings["gravity"]["field"]:
            dev.append(
                f"gravity field {gravity_field} instead of the scenario's "
                f"{self._settings['gravity']['field']} (mu and reference radius of "
                f"{gravity_field}; initial state unchanged)"
            )
        return dev

    def run_settings(self, mode: str, gravity_field: str | None = None) -> dict[str, Any]:
        """The settings plus what a particular run adds: mode, integrator, deviations (for log
        metadata). ``settings_sha256`` is the hash of the unmodified scenario."""
        s = self.settings
        s["run"] = {
            "mode": mode,
            "integrator": dict(_integrator(mode)),
            "deviations": self.deviations(gravity_field),
            "settings_sha256": self.sha256(),
        }
        if gravity_field is not None:
            cfg_g = self.to_engine_config(mode, gravity_field)["gravity"]
            s["gravity"]["field"] = gravity_field
            s["gravity"]["mu_earth_m3ps2"] = cfg_g["mu_earth_m3ps2"]
            s["gravity"]["r_ref_m"] = cfg_g["r_ref_m"]
        return s

    def to_engine_config(self, mode: str, gravity_field: str | None = None) -> dict[str, Any]:
        """The resolved scenario of ``crates/dyncomp_sim/src/config.rs`` (SI, radians).

        ``mode``: "reference" (DOP853) or "reference-parity" (JEOD RK4, 0.03125 s).
        ``gravity_field``: use this field (name on the data search path) instead of the
        scenario's; see :meth:`deviations` / :meth:`run_settings` for the record of it."""
        integ = _integrator(mode)
        s = self._settings
        g = s["gravity"]
        name = gravity_field or g["field"]
        known = _known_fields()
        header = self.gravity_field_file(gravity_field)
        if name in known:
            mu, r_ref = known[name]["mu_m3ps2"], known[name]["r_ref_m"]
        else:
            assert header is not None
            mu, r_ref = header.earth_gravity_constant, header.radius
        field = None
        if g["degree"] > 0:
            assert header is not None
            field = {
                "name": name,
                "path": str(header.path.resolve()),
                "provenance": data_label(header.path),
                "degree": g["degree"],
                "order": g["order"],
            }
        needs_ephem = g["sun"] or g["moon"]
        eph = None
        if needs_ephem:
            eph = datapath.ephemeris_dir()
            if eph is None:
                raise DyncompInputError(
                    f"scenario {self.id} needs the DE405 ephemeris (Sun/Moon gravity) but the "
                    "Python package 'de405' is not installed: pip install de405"
                )
        t = s["time"]
        epoch = t["epoch_utc"]  # "YYYY-MM-DDThh:mm:ss[.f]Z"
        ymd, hms = epoch[:-1].split("T")
        y, mo, d = (int(x) for x in ymd.split("-"))
        hh, mi, sec = hms.split(":")
        e = s["earth"]
        pm = e["polar_motion_xp_yp_arcsec"]
        arcsec = math.pi / (180.0 * 3600.0)
        dr = s["drag"]
        m = s["mass"]
        st = s["initial_state"]
        rad = math.pi / 180.0
        return {
            "id": s["id"],
            "time": {
                "epoch_utc_ymdhm": [y, mo, d, int(hh), int(mi)],
                "epoch_utc_sec": float(sec),
                "tai_minus_utc_s": t["tai_minus_utc_s"],
                "ut1_minus_tai_s": t["ut1_minus_tai_s"],
                "tt_minus_tai_s": t["tt_minus_tai_s"],
            },
            "duration_s": s["logging"]["duration_s"],
            "log_interval_s": s["logging"]["log_interval_s"],
            "earth": {
                "r_eq_m": e["r_eq_m"],
                "flattening_inv": e["flattening_inv"],
                "omega_radps": e["omega_radps"],
                "polar_motion_rad": None if pm is None else [pm[0] * arcsec, pm[1] * arcsec],
                "rnp_update_interval_s": e["rnp_update_interval_s"],
            },
            "gravity": {
                "mu_earth_m3ps2": mu,
                "r_ref_m": r_ref,
                "field": field,
                "gradient": g["gradient"],
                "sun": {"enabled": g["sun"], "mu_m3ps2": g["mu_sun_m3ps2"]},
                "moon": {"enabled": g["moon"], "mu_m3ps2": g["mu_moon_m3ps2"]},
            },
            "ephemeris_dir": eph,
            "ephemeris_provenance": ephemeris_label() if eph is not None else "",
            "atmosphere": {
                "model": s["atmosphere"]["model"],
                "f107": s["atmosphere"]["f107_sfu"],
                "f107_avg": s["atmosphere"]["f107_avg_sfu"],
                "ap": s["atmosphere"]["ap"],
            },
            "drag": {
                "enabled": dr["enabled"],
                "cd": dr["cd"],
                "area_m2": dr["area_m2"],
                "constant_density_kgpm3": dr["constant_density_kgpm3"],
                "wind_omega_radps": dr["wind_omega_radps"],
            },
            "mass": {
                "name": m["config"],
                "mass_kg": m["mass_kg"],
                "cm_struct_m": list(m["cm_struct_m"]),
                "inertia_body_kgm2": [list(r) for r in m["inertia_body_kgm2"]],
                "t_struct_to_body": [list(r) for r in m["t_struct_to_body"]],
            },
            "initial_state": {
                "r_j2000_m": list(st["r_j2000_m"]),
                "v_j2000_mps": list(st["v_j2000_mps"]),
                "attitude_reference": st["attitude_reference"],
                "attitude_sequence": st["attitude_sequence"],
                "attitude_angles_rad": [a * rad for a in st["attitude_angles_deg"]],
                "rate_reference": st["rate_reference"],
                "rate_body_radps": [w * rad for w in st["rate_body_degps"]],
            },
            "rotation": s["rotation"],
            "gravity_gradient_torque": s["gravity_gradient_torque"],
            "wrenches": [
                {
                    "name": w["name"],
                    "force_struct_n": list(w["force_struct_n"]),
                    "torque_struct_nm": list(w["torque_struct_nm"]),
                    "t_on_s": w["t_on_s"],
                    "t_off_s": w["t_off_s"],
                }
                for w in s["wrenches"]
            ],
            "integrator": dict(integ),
            "euler_sequences": dict(s["logging"]["euler_sequences"]),
        }

    def __repr__(self) -> str:
        return f"Scenario({self.id!r}, {self.test_case}, {self.title!r})"


def _integrator(mode: str) -> dict[str, Any]:
    if mode not in INTEGRATORS:
        raise DyncompInputError(f"unknown mode {mode!r}; allowed: {', '.join(MODES)}")
    return INTEGRATORS[mode]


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

    wrenches = []
    for i, wname in enumerate(use["wrenches"]):
        try:
            w, wpath = frags.get("wrenches", wname, path)
        except DyncompInputError as exc:
            raise DyncompInputError(
                str(exc).replace("key 'use.wrenches'", f"key 'use.wrenches[{i}]'")
            ) from None
        if not w["t_off_s"] > w["t_on_s"]:
            raise fail(
                wpath,
                f"{wname}.t_off_s",
                f"t_off_s ({w['t_off_s']}) must be greater than t_on_s ({w['t_on_s']})",
            )
        if w["t_on_s"] < 0.0:
            raise fail(wpath, f"{wname}.t_on_s", f"must be >= 0, got {w['t_on_s']}")
        wrenches.append(
            {
                "name": wname,
                "description": w["description"],
                "force_struct_n": w["force_struct_n"],
                "torque_struct_nm": w["torque_struct_nm"],
                "t_on_s": w["t_on_s"],
                "t_off_s": w["t_off_s"],
            }
        )

    epoch = time["epoch_utc"]
    epoch_iso = epoch.strftime("%Y-%m-%dT%H:%M:%S")
    if epoch.microsecond:
        epoch_iso += f".{epoch.microsecond:06d}".rstrip("0")
    epoch_iso += "Z"

    ephemeris = third["ephemeris"] if (models["sun"] or models["moon"]) else None
    pm = earth.get("polar_motion_xp_yp_arcsec")

    settings: dict[str, Any] = {
        "id": top["id"],
        "test_case": top["test_case"],
        "test_case_title": tc["title"],
        "paper_section": tc["paper_section"],
        "title": top["title"],
        "source": top["source"],
        "differences": [{"key": d, "text": diffs_all[d]} for d in top["differences"]],
        "notes": list(top["notes"]),
        "fragments": {k: use[k] for k in USE_KEYS} | {"wrenches": list(use["wrenches"])},
        "time": {
            "epoch_utc": epoch_iso,
            "tai_minus_utc_s": time["tai_minus_utc_s"],
            "ut1_minus_tai_s": time["ut1_minus_tai_s"],
            # rounded to 1e-9 s: the offsets are given to the ms; avoid binary noise in the text
            "ut1_minus_utc_s": round(time["tai_minus_utc_s"] + time["ut1_minus_tai_s"], 9),
            "tt_minus_tai_s": time["tt_minus_tai_s"],
        },
        "earth": {
            "r_eq_m": earth["r_eq_m"],
            "flattening_inv": earth["flattening_inv"],
            "omega_radps": earth["omega_radps"],
            "polar_motion_xp_yp_arcsec": pm,
            "rnp_model": earth["rnp_model"],
            "rnp_update_interval_s": earth["rnp_update_interval_s"],
        },
        "gravity": {
            "field": use["gravity_field"],
            "mu_earth_m3ps2": mu,
            "r_ref_m": field["r_ref_m"],
            "tide_system": field["tide_system"],
            "degree": degree,
            "order": degree,
            "spherical": degree == 0,
            "gradient": models["gravity_gradient"],
            "sun": models["sun"],
            "moon": models["moon"],
            "mu_sun_m3ps2": third["mu_sun_m3ps2"],
            "mu_moon_m3ps2": third["mu_moon_m3ps2"],
            "ephemeris": ephemeris,
        },
        "atmosphere": {
            "model": models["atmosphere"],
            "solar_activity": use["solar"],
            "f107_sfu": solar["f107_sfu"],
            "f107_avg_sfu": solar["f107_avg_sfu"],
            "ap": solar["ap"],
        },
        "drag": {
            "enabled": drag["enabled"],
            "cd": drag["cd"],
            "area_m2": drag["area_m2"],
            "density": drag["density"],
            "constant_density_kgpm3": drag.get("constant_density_kgpm3"),
            "wind": "atmosphere co-rotating rigidly about the J2000 Z axis",
            "wind_scale": drag["wind_scale"],
            "wind_omega_radps": drag["wind_scale"] * earth["omega_radps"],
        },
        "mass": {
            "config": use["mass"],
            "mass_kg": mass["mass_kg"],
            "cm_struct_m": mass["cm_struct_m"],
            "inertia_body_kgm2": mass["inertia_body_kgm2"],
            "t_struct_to_body": mass["t_struct_to_body"],
        },
        "initial_state": {
            "orbit": use["orbit"],
            "orbit_derivation": derivation,
            "r_j2000_m": [float(x) for x in r],
            "v_j2000_mps": [float(x) for x in v],
            "attitude": use["attitude"],
            "attitude_reference": att["reference"],
            "attitude_sequence": att["sequence"],
            "attitude_angles_deg": att["angles_deg"],
            "rate_reference": att["rate_reference"],
            "rate_body_degps": att["rate_body_degps"],
        },
        "rotation": models["rotation"],
        "gravity_gradient_torque": models["gravity_gradient_torque"],
        "wrenches": wrenches,
        "logging": {
            "duration_s": dur,
            "log_interval_s": dt,
            "n_records": round(n_rec) + 1,
            "euler_sequences": {"lvlh": log["euler_lvlh"], "j2000": log["euler_j2000"]},
        },
        "criteria": tc["criteria"],
    }
    req, logged_only = _models(settings)
    settings["models"] = {"required": req, "logged_only": logged_only}
    return Scenario(path, settings)


def _models(s: dict[str, Any]) -> tuple[list[str], list[str]]:
    """Required models (affect the dynamics or are logged) and the logged-only subset."""
    g, dr = s["gravity"], s["drag"]
    drag_on = dr["enabled"]
    met_feeds_drag = drag_on and dr["density"] == "atmosphere"
    dyn: dict[str, bool] = {
        "point_mass_gravity": True,
        # Earth orientation rotates the field (harmonics) and places the vehicle for MET
        # (geodetic position) when MET density drives drag; otherwise only logged (ECEF, RNP).
        "earth_orientation": (not g["spherical"]) or met_feeds_drag,
        "spherical_harmonics": not g["spherical"],
        "ephemeris_de405": g["sun"] or g["moon"],
        "third_body": g["sun"] or g["moon"],
        "atmosphere_met2": met_feeds_drag,
        "drag": drag_on,
        "rotation": s["rotation"],
        "wrenches": bool(s["wrenches"]),
        "gravity_gradient_torque": s["gravity_gradient_torque"],
    }
    logged = {
        "earth_orientation": True,  # ECEF position and R, N, P are logged in every run
        "atmosphere_met2": s["atmosphere"]["model"] == "met2",  # MET computed and logged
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
            if use_key == "wrenches" and not frag["t_off_s"] > frag["t_on_s"]:
                raise fail(fpath, f"{name}.t_off_s", "must be greater than t_on_s")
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
