"""The typed, resolved scenario: what the catalogue makes of one scenario file.

:class:`ResolvedScenario` is a tree of frozen dataclasses produced by
:func:`dyncomp.catalogue.scenario.resolve_file` after every check of the TOML files has passed
(the checks live there, and only there). It holds no machine paths: where the gravity-field file
and the DE405 ephemeris are is found at run time (:class:`dyncomp.catalogue.contract.DataLocator`),
and :func:`dyncomp.catalogue.contract.to_contract` turns the two into the engine's contract.
Adapters for other simulators translate from a ``ResolvedScenario``, never from a dict.

Units are SI and are in every field name (``_m``, ``_mps``, ``_s``, ``_radps``, ``_kgm2``);
frames are in the names too (``r_j2000_m``, ``force_struct_n``). The few values the files write
in degrees or arcseconds (initial attitude angles and body rate, polar motion) are kept as
written, so the record shows the file's numbers, and each has its SI property
(``angles_rad``, ``rate_body_radps``, ``polar_motion_rad``): the engine gets exactly those.

:func:`settings_dict` is the human-facing view (``Scenario.settings``) whose canonical JSON is
hashed by ``Scenario.sha256()``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

Vec3 = tuple[float, float, float]
Mat3 = tuple[Vec3, Vec3, Vec3]

_ARCSEC_RAD = math.pi / (180.0 * 3600.0)
_DEG_RAD = math.pi / 180.0

#: the wind model of the drag law (one model today; recorded with the settings)
WIND_MODEL = "atmosphere co-rotating rigidly about the J2000 Z axis"


@dataclass(frozen=True)
class TimeReferences:
    """The epoch of t = 0 and the fixed time-scale offsets (constant over the run)."""

    #: UTC calendar epoch of t = 0, ISO 8601 ``YYYY-MM-DDThh:mm:ss[.f]Z``
    epoch_utc: str
    #: TAI - UTC [s]
    tai_minus_utc_s: float
    #: UT1 - TAI [s]
    ut1_minus_tai_s: float
    #: TT - TAI [s] (32.184)
    tt_minus_tai_s: float

    @property
    def ut1_minus_utc_s(self) -> float:
        """UT1 - UTC [s], rounded to 1e-9 s (the offsets are given to the ms)."""
        return round(self.tai_minus_utc_s + self.ut1_minus_tai_s, 9)

    @property
    def epoch_utc_calendar(self) -> tuple[tuple[int, int, int, int, int], float]:
        """The epoch as ((year, month, day, hour, minute), seconds)."""
        ymd, hms = self.epoch_utc[:-1].split("T")
        y, mo, d = (int(x) for x in ymd.split("-"))
        hh, mi, sec = hms.split(":")
        return (y, mo, d, int(hh), int(mi)), float(sec)


@dataclass(frozen=True)
class Earth:
    """The Earth's shape, rotation and orientation model."""

    #: ellipsoid equatorial radius [m] (geodetic coordinates)
    r_eq_m: float
    #: ellipsoid inverse flattening [-]
    flattening_inv: float
    #: nominal rotation rate [rad/s] (planet-fixed frame rate, atmosphere co-rotation)
    omega_radps: float
    #: polar motion (x_p, y_p) [arcsec] as written; None: no polar motion
    polar_motion_xp_yp_arcsec: tuple[float, float] | None
    #: precession-nutation-rotation model (name, e.g. "IAU-76/80 (JEOD RNPJ2000)")
    rnp_model: str
    #: interval of the full P, N, equation-of-equinoxes update [s] (JEOD: 60)
    rnp_update_interval_s: float

    @property
    def polar_motion_rad(self) -> tuple[float, float] | None:
        """Polar motion (x_p, y_p) [rad]."""
        pm = self.polar_motion_xp_yp_arcsec
        return None if pm is None else (pm[0] * _ARCSEC_RAD, pm[1] * _ARCSEC_RAD)


@dataclass(frozen=True)
class GravityField:
    """The Earth's gravity field: by name (an ICGEM file on the data search path), degree and
    order, with the field's own constants (from ``gravity.toml``)."""

    #: field name, e.g. "GGM05C" (the data file is found at run time)
    name: str
    #: gravitational parameter of the field [m^3/s^2]
    mu_m3ps2: float
    #: reference radius of the field [m]
    r_ref_m: float
    #: tide system of the coefficients, e.g. "zero_tide"
    tide_system: str
    #: spherical-harmonic degree; 0: point mass only
    degree: int
    #: spherical-harmonic order (= degree)
    order: int
    #: compute the gravity-gradient matrix (feeds the gravity-gradient torque)
    gradient: bool

    @property
    def spherical(self) -> bool:
        """A point-mass (spherical) Earth: degree 0."""
        return self.degree == 0


@dataclass(frozen=True)
class ThirdBodies:
    """Sun and Moon point-mass perturbations."""

    sun: bool
    moon: bool
    #: gravitational parameters [m^3/s^2]
    mu_sun_m3ps2: float
    mu_moon_m3ps2: float
    #: ephemeris of their positions ("DE405"); None when neither is enabled
    ephemeris: str | None

    @property
    def any(self) -> bool:
        """Whether the Sun or the Moon perturbs the orbit (the ephemeris is then needed)."""
        return self.sun or self.moon


@dataclass(frozen=True)
class Atmosphere:
    """Atmosphere model and its solar and geomagnetic inputs."""

    #: "met2" (MET V2.0) or "none"
    model: str
    #: name of the solar-activity fragment
    solar_activity: str
    #: 10.7 cm solar flux, daily and 81-day average [sfu]
    f107_sfu: float
    f107_avg_sfu: float
    #: geomagnetic index ap [-]
    ap: float


@dataclass(frozen=True)
class Drag:
    """Aerodynamic drag (cannonball) and the wind it sees."""

    enabled: bool
    #: drag coefficient [-] and reference area [m^2]
    cd: float
    area_m2: float
    #: "atmosphere" (the atmosphere model's density) or "constant"
    density: str
    #: the constant density [kg/m^3] when density = "constant", else None
    constant_density_kgpm3: float | None
    #: wind = wind_scale x (Earth rate about J2000 Z) x r
    wind_scale: float
    #: co-rotation rate of the atmosphere about the J2000 Z axis [rad/s] (wind_scale x omega)
    wind_omega_radps: float
    #: the wind model, in words
    wind: str = WIND_MODEL


@dataclass(frozen=True)
class MassProperties:
    """Mass, centre of mass and inertia of the vehicle."""

    #: name of the mass configuration fragment
    name: str
    mass_kg: float
    #: centre of mass in the structural frame [m]
    cm_struct_m: Vec3
    #: inertia tensor about the centre of mass in body axes [kg m^2]
    inertia_body_kgm2: Mat3
    #: structure-to-body transformation (v_body = T v_struct)
    t_struct_to_body: Mat3


@dataclass(frozen=True)
class Attitude:
    """Initial attitude and body rate, each relative to a named reference frame."""

    #: name of the attitude fragment
    name: str
    #: frame the attitude is relative to: "lvlh" (of the initial orbit) or "j2000"
    reference: str
    #: Euler sequence of the angles: "yaw_pitch_roll", "roll_pitch_yaw" or "pitch_yaw_roll"
    sequence: str
    #: Euler angles in the order of the sequence [deg], as written
    angles_deg: Vec3
    #: frame the body rate is relative to: "lvlh" or "j2000" (inertial)
    rate_reference: str
    #: body rate relative to rate_reference, in body axes [deg/s], as written
    rate_body_degps: Vec3

    @property
    def angles_rad(self) -> Vec3:
        """The Euler angles [rad]."""
        a = self.angles_deg
        return (a[0] * _DEG_RAD, a[1] * _DEG_RAD, a[2] * _DEG_RAD)

    @property
    def rate_body_radps(self) -> Vec3:
        """The body rate relative to ``rate_reference`` [rad/s]."""
        w = self.rate_body_degps
        return (w[0] * _DEG_RAD, w[1] * _DEG_RAD, w[2] * _DEG_RAD)


@dataclass(frozen=True)
class InitialState:
    """Translational and rotational state at t = 0."""

    #: name of the orbit fragment and how the state was obtained from it
    orbit: str
    orbit_derivation: str
    #: centre-of-mass position and velocity, Earth-centred J2000 [m, m/s]
    r_j2000_m: Vec3
    v_j2000_mps: Vec3
    attitude: Attitude


@dataclass(frozen=True)
class Wrench:
    """A scheduled force and torque, constant in the structural frame on [t_on_s, t_off_s)."""

    name: str
    description: str
    #: force through the centre of mass, structural frame [N]
    force_struct_n: Vec3
    #: torque about the centre of mass, structural frame [N m]
    torque_struct_nm: Vec3
    t_on_s: float
    t_off_s: float


@dataclass(frozen=True)
class Logging:
    """The logging grid and the Euler sequences of the logged attitude."""

    #: simulated duration [s]; rows at 0, dt, 2 dt, ... up to and including it
    duration_s: float
    #: log interval dt [s]
    log_interval_s: float
    #: rows per log (duration / dt + 1)
    n_records: int
    #: Euler sequence of the logged LVLH->body and J2000->body angles
    euler_lvlh: str
    euler_j2000: str


@dataclass(frozen=True)
class Models:
    """Models of the model vocabulary the scenario needs (``MODEL_VOCABULARY`` order), and the
    subset that is only logged (does not affect the dynamics)."""

    required: tuple[str, ...]
    logged_only: tuple[str, ...]


@dataclass(frozen=True)
class Criterion:
    """One success criterion of the test case (``test_cases.toml``)."""

    quantity: str
    tolerance: float
    unit: str
    note: str | None = None
    #: Euler sequence the criterion's angles are in (attitude criteria only)
    sequence: str | None = None


@dataclass(frozen=True)
class Difference:
    """A difference between the paper and JEOD's scenario (``differences.toml``, D1..D15)."""

    key: str
    text: str


@dataclass(frozen=True)
class Fragments:
    """Names of the fragments the scenario file uses (its ``[use]`` table)."""

    time: str
    earth: str
    gravity_field: str
    third_bodies: str
    mass: str
    orbit: str
    attitude: str
    solar: str
    drag: str
    logging: str
    wrenches: tuple[str, ...]


@dataclass(frozen=True)
class ResolvedScenario:
    """One catalogue scenario, validated and resolved (see the module docstring)."""

    #: identity: id (= file name), test case and its title and section of the paper
    id: str
    test_case: str
    test_case_title: str
    paper_section: str
    title: str
    #: where the scenario comes from
    source: str
    #: paper-vs-JEOD differences that apply, and free notes
    differences: tuple[Difference, ...]
    notes: tuple[str, ...]
    fragments: Fragments
    time: TimeReferences
    earth: Earth
    gravity: GravityField
    third_bodies: ThirdBodies
    atmosphere: Atmosphere
    drag: Drag
    mass: MassProperties
    initial_state: InitialState
    #: propagate the rotational state (false: attitude held, translation only)
    rotation: bool
    #: gravity-gradient torque from the Earth field's gradient
    gravity_gradient_torque: bool
    wrenches: tuple[Wrench, ...]
    logging: Logging
    models: Models
    #: the success criteria of the test case
    criteria: tuple[Criterion, ...]


def _l(v: tuple[Any, ...]) -> list[Any]:
    return [_l(x) if isinstance(x, tuple) else x for x in v]


def settings_dict(r: ResolvedScenario) -> dict[str, Any]:
    """The human-facing settings of ``Scenario.settings`` (units in key names, degrees and
    arcseconds where the files use them); ``Scenario.sha256()`` hashes their canonical JSON."""
    t, e, g, tb, a, dr, m = (
        r.time,
        r.earth,
        r.gravity,
        r.third_bodies,
        r.atmosphere,
        r.drag,
        r.mass,
    )
    st, att, fr, lg = r.initial_state, r.initial_state.attitude, r.fragments, r.logging
    pm = e.polar_motion_xp_yp_arcsec
    return {
        "id": r.id,
        "test_case": r.test_case,
        "test_case_title": r.test_case_title,
        "paper_section": r.paper_section,
        "title": r.title,
        "source": r.source,
        "differences": [{"key": d.key, "text": d.text} for d in r.differences],
        "notes": list(r.notes),
        "fragments": {
            "time": fr.time,
            "earth": fr.earth,
            "gravity_field": fr.gravity_field,
            "third_bodies": fr.third_bodies,
            "mass": fr.mass,
            "orbit": fr.orbit,
            "attitude": fr.attitude,
            "solar": fr.solar,
            "drag": fr.drag,
            "logging": fr.logging,
            "wrenches": list(fr.wrenches),
        },
        "time": {
            "epoch_utc": t.epoch_utc,
            "tai_minus_utc_s": t.tai_minus_utc_s,
            "ut1_minus_tai_s": t.ut1_minus_tai_s,
            "ut1_minus_utc_s": t.ut1_minus_utc_s,
            "tt_minus_tai_s": t.tt_minus_tai_s,
        },
        "earth": {
            "r_eq_m": e.r_eq_m,
            "flattening_inv": e.flattening_inv,
            "omega_radps": e.omega_radps,
            "polar_motion_xp_yp_arcsec": None if pm is None else list(pm),
            "rnp_model": e.rnp_model,
            "rnp_update_interval_s": e.rnp_update_interval_s,
        },
        "gravity": {
            "field": g.name,
            "mu_earth_m3ps2": g.mu_m3ps2,
            "r_ref_m": g.r_ref_m,
            "tide_system": g.tide_system,
            "degree": g.degree,
            "order": g.order,
            "spherical": g.spherical,
            "gradient": g.gradient,
            "sun": tb.sun,
            "moon": tb.moon,
            "mu_sun_m3ps2": tb.mu_sun_m3ps2,
            "mu_moon_m3ps2": tb.mu_moon_m3ps2,
            "ephemeris": tb.ephemeris,
        },
        "atmosphere": {
            "model": a.model,
            "solar_activity": a.solar_activity,
            "f107_sfu": a.f107_sfu,
            "f107_avg_sfu": a.f107_avg_sfu,
            "ap": a.ap,
        },
        "drag": {
            "enabled": dr.enabled,
            "cd": dr.cd,
            "area_m2": dr.area_m2,
            "density": dr.density,
            "constant_density_kgpm3": dr.constant_density_kgpm3,
            "wind": dr.wind,
            "wind_scale": dr.wind_scale,
            "wind_omega_radps": dr.wind_omega_radps,
        },
        "mass": {
            "config": m.name,
            "mass_kg": m.mass_kg,
            "cm_struct_m": list(m.cm_struct_m),
            "inertia_body_kgm2": _l(m.inertia_body_kgm2),
            "t_struct_to_body": _l(m.t_struct_to_body),
        },
        "initial_state": {
            "orbit": st.orbit,
            "orbit_derivation": st.orbit_derivation,
            "r_j2000_m": list(st.r_j2000_m),
            "v_j2000_mps": list(st.v_j2000_mps),
            "attitude": att.name,
            "attitude_reference": att.reference,
            "attitude_sequence": att.sequence,
            "attitude_angles_deg": list(att.angles_deg),
            "rate_reference": att.rate_reference,
            "rate_body_degps": list(att.rate_body_degps),
        },
        "rotation": r.rotation,
        "gravity_gradient_torque": r.gravity_gradient_torque,
        "wrenches": [
            {
                "name": w.name,
                "description": w.description,
                "force_struct_n": list(w.force_struct_n),
                "torque_struct_nm": list(w.torque_struct_nm),
                "t_on_s": w.t_on_s,
                "t_off_s": w.t_off_s,
            }
            for w in r.wrenches
        ],
        "logging": {
            "duration_s": lg.duration_s,
            "log_interval_s": lg.log_interval_s,
            "n_records": lg.n_records,
            "euler_sequences": {"lvlh": lg.euler_lvlh, "j2000": lg.euler_j2000},
        },
        "criteria": [
            {"quantity": c.quantity, "tolerance": c.tolerance, "unit": c.unit}
            | ({} if c.note is None else {"note": c.note})
            | ({} if c.sequence is None else {"sequence": c.sequence})
            for c in r.criteria
        ],
        "models": {"required": list(r.models.required), "logged_only": list(r.models.logged_only)},
    }
