"""GMAT (NASA's General Mission Analysis Tool, R2026a engine via the ``gmatpy`` wheel) as a
federate of the catalogue.

gmatpy 0.2.1 ships only CPython 3.12 wheels while dyncomp runs on Python >= 3.11, so GMAT runs
under a separate Python 3.12 interpreter, in its own process, in a virtual environment of its
own (``gmatpy`` installed there from PyPI by pip). How the interpreter is found (first that
works):

1. the environment variable ``DYNCOMP_GMAT_PYTHON`` (path of a Python 3.12 executable);
2. ``python3.12`` on ``PATH``; when that is a pyenv shim with no 3.12 version active, the
   newest 3.12 that ``pyenv whence python3.12`` lists (``$(pyenv root)/versions/V/bin``).

The virtual environment lives in ``$DYNCOMP_GMAT_VENV`` or else
``${XDG_CACHE_HOME:-~/.cache}/dyncomp/gmat-py312``; :func:`setup` (or the first run) creates it
and installs ``gmatpy==0.2.1``. Nothing is downloaded at run time: gmatpy bundles its data
(DE405, leap seconds, nutation table, .cof fields); the EOP file is written by this adapter.

The tool runs one GMAT script (``_gmat_runner.py``, which does not import dyncomp) with our own
startup file; the ReportFile it writes is read back into a :class:`~dyncomp.logio.FederateLog`.
See docs/peers/gmat.md for the settings, the substitutions, the refusals and the measured
agreement.
"""

from __future__ import annotations

import datetime as _dt
import importlib.resources
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from dyncomp import __version__
from dyncomp.catalogue import Scenario
from dyncomp.catalogue.contract import DataLocator
from dyncomp.catalogue.resolved import Wrench
from dyncomp.federates import SCHEMA_VERSION, DyncompRunError
from dyncomp.logio import FederateLog
from dyncomp.peers.base import (
    Capabilities,
    PeerAdapter,
    PeerConfiguration,
    PeerUnavailable,
    ScenarioRefused,
)

#: the gmatpy release this adapter was written and measured against
GMATPY_REQUIREMENT = "gmatpy==0.2.1"
ENV_PYTHON = "DYNCOMP_GMAT_PYTHON"
ENV_VENV = "DYNCOMP_GMAT_VENV"
#: UT1-UTC (against GMAT's UTC) that cancels GMAT's IERS-1996 equation of the equinoxes
#: against the catalogue's (2007-11-20, measured: RNP 1.35e-11): a diagnostic only
EQEQ_DIAGNOSTIC_UT1_MINUS_UTC_S = 0.5310778
#: rows of GMAT's report within this of a log time are snapped to it (GMAT keeps epochs in one
#: double: ~3e-7 s resolution in 2007)
SNAP_TOLERANCE_S = 1e-6

_INSTALL_HINT = (
    "GMAT needs a Python 3.12 interpreter (gmatpy has cp312 wheels only): install one "
    "(e.g. `pyenv install 3.12`) and put `python3.12` on PATH, or set "
    f"{ENV_PYTHON}=/path/to/python3.12; then run `dyncomp peers setup gmat` (or "
    "`python -m dyncomp.peers.gmat setup`), which creates the venv and pip-installs "
    f"{GMATPY_REQUIREMENT}."
)

_KM = 1000.0
_DEG = math.pi / 180.0


# ---------------------------------------------------------------------------------------------
# Finding Python 3.12 and the gmatpy venv


def _version_of(exe: str, env: dict[str, str] | None = None) -> tuple[int, int] | None:
    try:
        out = subprocess.run(
            [exe, "-c", "import sys; print(sys.version_info[0], sys.version_info[1])"],
            capture_output=True,
            text=True,
            timeout=60,
            env=env,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    if out.returncode != 0:
        return None
    try:
        major, minor = (int(x) for x in out.stdout.split())
    except ValueError:
        return None
    return major, minor


def _pyenv_python312() -> str | None:
    pyenv = shutil.which("pyenv")
    if pyenv is None:
        return None
    try:
        whence = subprocess.run(
            [pyenv, "whence", "python3.12"], capture_output=True, text=True, timeout=60
        )
        root = subprocess.run([pyenv, "root"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return None
    if whence.returncode != 0 or root.returncode != 0:
        return None
    versions = [v.strip() for v in whence.stdout.split() if v.strip().startswith("3.12")]
    for v in sorted(versions, key=lambda s: [int(p) if p.isdigit() else 0 for p in s.split(".")])[
        ::-1
    ]:
        exe = Path(root.stdout.strip()) / "versions" / v / "bin" / "python3.12"
        if exe.is_file() and _version_of(str(exe)) == (3, 12):
            return str(exe)
    return None


def find_python() -> tuple[str, str]:
    """The Python 3.12 interpreter to build the gmatpy venv with, and how it was found;
    :class:`PeerUnavailable` when there is none."""
    env = os.environ.get(ENV_PYTHON)
    if env:
        got = _version_of(env)
        if got != (3, 12):
            raise PeerUnavailable(
                f"{ENV_PYTHON}={env} is not a runnable Python 3.12 (found "
                f"{'nothing runnable' if got is None else '.'.join(map(str, got))}). "
                + _INSTALL_HINT
            )
        return env, f"${ENV_PYTHON}"
    exe = shutil.which("python3.12")
    if exe is not None:
        if _version_of(exe) == (3, 12):
            return exe, "python3.12 on PATH"
        via = _pyenv_python312()
        if via is not None:
            return via, "python3.12 on PATH is a pyenv shim; `pyenv whence python3.12`"
    raise PeerUnavailable("no Python 3.12 interpreter found. " + _INSTALL_HINT)


def venv_dir() -> Path:
    """Folder of the gmatpy virtual environment (created by :func:`setup`)."""
    env = os.environ.get(ENV_VENV)
    if env:
        return Path(env).expanduser()
    cache = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(cache) / "dyncomp" / "gmat-py312"


def _venv_python(venv: Path) -> Path:
    if sys.platform == "win32":
        return venv / "Scripts" / "python.exe"
    return venv / "bin" / "python"


def _installed_gmatpy(py: Path) -> str | None:
    if not py.is_file():
        return None
    out = subprocess.run(
        [str(py), "-c", "from importlib.metadata import version; print(version('gmatpy'))"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    return out.stdout.strip() if out.returncode == 0 else None


#: venvs found ready in this process (venv folder -> its Python)
_READY: dict[str, Path] = {}


def setup(verbose: bool = False) -> Path:
    """Create the gmatpy venv (if needed) and install gmatpy into it; returns its Python.
    The only network access of this adapter (pip from the package registry)."""
    venv = venv_dir()
    py = _venv_python(venv)
    if _READY.get(str(venv)) == py and py.is_file():
        return py
    want = GMATPY_REQUIREMENT.split("==")[1]
    if _installed_gmatpy(py) == want and _version_of(str(py)) == (3, 12):
        _READY[str(venv)] = py
        return py
    base, _how = find_python()
    if not py.is_file():
        venv.parent.mkdir(parents=True, exist_ok=True)
        r = subprocess.run([base, "-m", "venv", str(venv)], capture_output=not verbose, text=True)
        if r.returncode != 0:
            raise PeerUnavailable(
                f"could not create the gmatpy venv {venv} with {base}: "
                f"{(r.stderr or '').strip()[-800:]}"
            )
    r = subprocess.run(
        [str(py), "-m", "pip", "install", "--disable-pip-version-check", GMATPY_REQUIREMENT],
        capture_output=not verbose,
        text=True,
    )
    if r.returncode != 0 or _installed_gmatpy(py) != want:
        raise PeerUnavailable(
            f"pip could not install {GMATPY_REQUIREMENT} into {venv}: "
            f"{(r.stderr or '').strip()[-800:]}. " + _INSTALL_HINT
        )
    _READY[str(venv)] = py
    return py


# ---------------------------------------------------------------------------------------------
# Time and Earth orientation inputs


def _tai_minus_utc_real(day: _dt.date) -> float:
    """TAI-UTC of the real leap-second table (what GMAT's tai-utc.dat holds) for ``day``;
    the runner checks it against GMAT's own conversion."""
    import erfa

    return float(erfa.dat(day.year, day.month, day.day, 0.0))


def _mjd(day: _dt.date) -> int:
    return (day - _dt.date(1858, 11, 17)).days


def eop_text(
    first_day: _dt.date, n_days: int, ut1_minus_utc_s: float, xp_arcsec: float, yp_arcsec: float
) -> str:
    """An EOP file in the IERS C04 layout GMAT reads: constant x, y and UT1-UTC, LOD and the
    nutation corrections zero."""
    lines = [
        "  Constant Earth orientation written by dyncomp's GMAT adapter (a scenario's fixed",
        "  offsets, not observed values)",
        "",
        "             FORMAT(3(I4),I7,2(F11.6),2(F12.7),2(F11.6),2(F11.6),2(F11.7),2(F12.6))",
        "#" * 82,
        "",
        "      Date      MJD      x          y        UT1-UTC       LOD         dPsi      dEps"
        "       x Err     y Err   UT1-UTC Err  LOD Err    dPsi Err   dEpsilon Err",
        '                         "          "           s           s            "         "'
        '        "          "          s           s            "         "',
        "     (0h UTC)",
        "",
    ]
    for k in range(n_days):
        d = first_day + _dt.timedelta(days=k)
        lines.append(
            f"{d.year:4d}{d.month:4d}{d.day:4d}{_mjd(d):7d}{xp_arcsec:11.6f}{yp_arcsec:11.6f}"
            f"{ut1_minus_utc_s:12.7f}{0.0:12.7f}{0.0:11.6f}{0.0:11.6f}{0.0:11.6f}{0.0:11.6f}"
            f"{0.0:11.7f}{0.0:11.7f}{0.0:12.6f}{0.0:12.6f}"
        )
    return "\n".join(lines) + "\n"


def _gregorian(t: _dt.datetime) -> str:
    months = "Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec".split()
    ms = t.microsecond // 1000
    return f"{t.day:02d} {months[t.month - 1]} {t.year:04d} {t:%H:%M:%S}.{ms:03d}"


# ---------------------------------------------------------------------------------------------
# The adapter

_TC_KEYS = {f"TC{i}": f"tc{i:02d}" for i in range(1, 11)} | {"FULL": "full"}

_REFUSED_TC = {
    "tc01": "TC1 compares the federate's Earth constants over 1 s; GMAT would only echo the "
    "values this adapter sets (its Earth body's Mu/EquatorialRadius/Flattening), which tests "
    "nothing of the tool",
    "tc05": "TC5 compares the MET atmosphere (density, temperature); GMAT has no MET model "
    "(gmatpy: Jacchia-Roberts and an exponential table)",
    "tc08": "TC8 is rotational dynamics; GMAT propagates no rigid-body rotation (attitude "
    "is kinematic only: Spinner, CoordinateSystemFixed, ...)",
    "tc09": "TC9 is torque-driven rotation; GMAT propagates no rigid-body rotation",
    "tc10": "TC10 is the gravity-gradient torque on a rotating rigid body; GMAT has neither",
    "full": "the integrated 6-DOF test needs rotational dynamics, gravity-gradient torque "
    "and MET drag, none of which GMAT models",
}

#: GMAT report parameters -> (schema column, factor to SI)
_STATE = [(f"Sat.EarthMJ2000Eq.{c.upper()}", f"r_j2000_{c}_m", _KM) for c in "xyz"] + [
    (f"Sat.EarthMJ2000Eq.V{c.upper()}", f"v_j2000_{c}_mps", _KM) for c in "xyz"
]
_ECEF = [(f"Sat.EarthFixed.{c.upper()}", f"r_ecef_{c}_m", _KM) for c in "xyz"]
_ELEMENTS = [
    ("Sat.Earth.SMA", "sma_m", _KM),
    ("Sat.Earth.ECC", "ecc", 1.0),
    ("Sat.EarthMJ2000Eq.INC", "inc_rad", _DEG),
    ("Sat.EarthMJ2000Eq.RAAN", "raan_rad", _DEG),
    ("Sat.EarthMJ2000Eq.AOP", "argp_rad", _DEG),
    ("Sat.Earth.TA", "ta_rad", _DEG),
]
_GEODETIC = [
    ("Sat.Earth.Latitude", "lat_geodetic_rad", _DEG),
    ("Sat.Earth.Longitude", "lon_rad", _DEG),
    ("Sat.Earth.Altitude", "alt_geodetic_m", _KM),
]
_BODIES = [(f"Sun.EarthMJ2000Eq.{c.upper()}", f"r_sun_j2000_{c}_m", _KM) for c in "xyz"] + [
    (f"Luna.EarthMJ2000Eq.{c.upper()}", f"r_moon_j2000_{c}_m", _KM) for c in "xyz"
]
_DCM = [f"DCM{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)]
#: attitude carriers: spacecraft whose attitude is fixed to these axes (DCM = J2000 -> axes)
_CARRIERS = {"SatECEF": "EarthFixed", "SatMOD": "EarthMOD", "SatTOD": "EarthTOD"}


def _report_params(with_attitude: bool) -> list[tuple[str, str, float]]:
    """(GMAT parameter, column name, factor) in report order; DCM columns are named
    ``x_gmat_<carrier>_<ij>`` here and turned into P, N, R, T after the run."""
    cols: list[tuple[str, str, float]] = [("Sat.ElapsedSecs", "t_raw", 1.0)]
    cols += _STATE + _ECEF + _ELEMENTS + _GEODETIC + _BODIES
    for sat in _CARRIERS:
        cols += [(f"{sat}.{d}", f"{sat}.{d}", 1.0) for d in _DCM]
    if with_attitude:
        cols += [(f"Sat.{d}", f"Sat.{d}", 1.0) for d in _DCM]
    return cols


def _lvlh(r: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """T_j2000_to_lvlh (rows x, y, z: z nadir, y = -h) and the LVLH rate in LVLH axes
    (docs/models/attitude_conventions.md)."""
    h = np.cross(r, v)
    z = -r / np.linalg.norm(r)
    y = -h / np.linalg.norm(h)
    x = np.cross(y, z)
    return np.array([x, y, z]), np.array([0.0, -np.linalg.norm(h) / np.dot(r, r), 0.0])


def _euler_matrix(sequence: str, angles_rad: list[float]) -> np.ndarray:
    """Passive Euler matrix M_k(a3) M_j(a2) M_i(a1) (docs/models/attitude_conventions.md)."""
    axis = {"roll": 0, "pitch": 1, "yaw": 2}
    names = sequence.split("_")

    def m(i: int, a: float) -> np.ndarray:
        c, s = math.cos(a), math.sin(a)
        out = np.eye(3)
        j, k = (i + 1) % 3, (i + 2) % 3
        out[j, j], out[j, k], out[k, j], out[k, k] = c, s, -s, c
        return out

    t = np.eye(3)
    for name, a in zip(names, angles_rad, strict=True):
        t = m(axis[name], a) @ t
    return t


class GmatAdapter(PeerAdapter):
    """GMAT R2026a (gmatpy 0.2.1) as a federate: translational scenarios only.

    ``diagnostic_ut1_minus_utc_s``: off by default. When set, the EOP file carries this
    UT1-UTC (against GMAT's UTC) instead of the scenario's; it is a diagnostic experiment (e.g.
    :data:`EQEQ_DIAGNOSTIC_UT1_MINUS_UTC_S`, which cancels GMAT's IERS-1996 equation of the
    equinoxes), recorded as a deviation in the log and shown on every verdict."""

    name = "gmat"

    def __init__(self, diagnostic_ut1_minus_utc_s: float | None = None) -> None:
        self.diagnostic_ut1_minus_utc_s = diagnostic_ut1_minus_utc_s

    # -- interface
    def tool_version(self) -> str:
        py = _venv_python(venv_dir())
        got = _installed_gmatpy(py)
        if got is None:
            raise PeerUnavailable(f"gmatpy is not installed in {venv_dir()}. " + _INSTALL_HINT)
        return f"gmatpy {got} (GMAT R2026a engine)"

    def capabilities(self) -> Capabilities:
        return Capabilities(
            models=frozenset(
                {
                    "point_mass_gravity",
                    "earth_orientation",
                    "spherical_harmonics",
                    "ephemeris_de405",
                    "third_body",
                    "wrenches",
                }
            ),
            criteria=frozenset({"tc02", "tc03", "tc04", "tc06", "tc07"}),
            notes=(
                "FK5 / IAU-1980 Earth orientation with an EOP file; IERS 1996 equation of the "
                "equinoxes (complementary terms, mean obliquity): TC2's RNP R differs by 5.7e-9",
                "wrenches: forces only (a ChemicalThruster in body axes on a Spinner attitude), "
                "when the scenario's rotation is a torque-free spin about a principal axis",
                "no rotational dynamics, no MET atmosphere, no constant-density drag; no "
                "acceleration or force outputs",
            ),
        )

    def configure(self, scenario: Scenario, allow_substitutes: bool = False) -> PeerConfiguration:
        r = scenario.resolved
        tc = _TC_KEYS.get(scenario.test_case, scenario.test_case.lower())
        if tc in _REFUSED_TC:
            raise ScenarioRefused(f"GMAT refuses {scenario.id}: {_REFUSED_TC[tc]}")
        if tc not in self.capabilities().criteria:
            raise ScenarioRefused(f"GMAT refuses {scenario.id}: test case {tc} not supported")
        if r.drag.enabled:
            what = (
                "a constant density"
                if r.drag.density == "constant"
                else f"the {r.atmosphere.model.upper()} atmosphere"
            )
            raise ScenarioRefused(
                f"GMAT refuses {scenario.id}: its drag needs {what}, which GMAT does not have "
                "(gmatpy: Jacchia-Roberts, exponential table), and GMAT's atmosphere co-rotates "
                "with its Earth-fixed frame, not rigidly about J2000 Z as the scenario's wind"
            )
        if r.gravity_gradient_torque and r.rotation:
            raise ScenarioRefused(
                f"GMAT refuses {scenario.id}: gravity-gradient torque on a rotating rigid body "
                "is not modelled by GMAT"
            )
        logged_only = set(scenario.logged_only_models())
        have = self.capabilities().models
        missing = [
            m
            for m in scenario.required_models()
            if m not in have and m not in logged_only and m != "rotation"
        ]
        if missing:
            raise ScenarioRefused(
                f"GMAT refuses {scenario.id}: it needs {', '.join(missing)}, which GMAT does "
                "not model"
            )

        notes: list[str] = []
        settings: dict[str, Any] = {}
        # time
        t = r.time
        epoch_utc = _dt.datetime.fromisoformat(t.epoch_utc.replace("Z", "+00:00"))
        epoch_tai = epoch_utc + _dt.timedelta(seconds=t.tai_minus_utc_s)
        if epoch_tai.microsecond % 1000:
            raise ScenarioRefused(
                f"GMAT refuses {scenario.id}: its Gregorian epoch takes milliseconds; the "
                f"scenario's TAI epoch {epoch_tai.isoformat()} has finer digits"
            )
        tai_minus_utc_gmat = _tai_minus_utc_real(epoch_utc.date())
        ut1_minus_utc_gmat = round(t.ut1_minus_tai_s + tai_minus_utc_gmat, 7)
        settings["Sat.DateFormat"] = "TAIGregorian"
        settings["Sat.Epoch"] = _gregorian(epoch_tai)
        settings["time.gmat_tai_minus_utc_s"] = tai_minus_utc_gmat
        settings["time.scenario_tai_minus_utc_s"] = t.tai_minus_utc_s
        settings["EOP.UT1-UTC_s"] = ut1_minus_utc_gmat
        settings["time.ut1_minus_utc_gmat_s"] = ut1_minus_utc_gmat
        tai_jd = epoch_tai.replace(tzinfo=None) - _dt.datetime(1941, 1, 5, 12)
        settings["time.epoch_tai_gmat_mjd"] = tai_jd.days + tai_jd.seconds / 86400.0
        st0 = r.initial_state
        settings["Sat.r_j2000_km"] = [x / _KM for x in st0.r_j2000_m]
        settings["Sat.v_j2000_kmps"] = [x / _KM for x in st0.v_j2000_mps]
        notes.append(
            f"epoch given in TAI ({settings['Sat.Epoch']} TAI = {t.epoch_utc} with the "
            f"scenario's TAI-UTC {t.tai_minus_utc_s} s); GMAT's UTC has TAI-UTC "
            f"{tai_minus_utc_gmat} s, so the EOP file's UT1-UTC is "
            f"{t.ut1_minus_tai_s} + {tai_minus_utc_gmat} = {ut1_minus_utc_gmat} s against "
            "GMAT's UTC (UT1-TAI as the scenario's)"
        )
        if self.diagnostic_ut1_minus_utc_s is not None:
            settings["EOP.UT1-UTC_s"] = float(self.diagnostic_ut1_minus_utc_s)
            settings["diagnostic.ut1_minus_utc_s"] = float(self.diagnostic_ut1_minus_utc_s)
        pm = r.earth.polar_motion_xp_yp_arcsec
        settings["EOP.x_p_arcsec"], settings["EOP.y_p_arcsec"] = (0.0, 0.0) if pm is None else pm
        settings["EOP.file"] = (
            "constant UT1-UTC, x, y; LOD, dPsi, dEps zero (IERS C04 layout), written by the "
            "adapter over the run's days and named EOP_FILE in our own startup file"
        )
        # Earth and constants
        e, g, tb = r.earth, r.gravity, r.third_bodies
        settings["Earth.EquatorialRadius_km"] = e.r_eq_m / _KM
        settings["Earth.Flattening"] = 1.0 / e.flattening_inv
        settings["Earth.Mu_km3ps2"] = g.mu_m3ps2 / _KM**3
        settings["Earth.NutationUpdateInterval_s"] = e.rnp_update_interval_s
        settings["Earth.RotationDataSource"] = "FK5IAU1980 (GMAT's EarthFixed) with the EOP file"
        settings["SolarSystem.EphemerisSource"] = "DE405"
        settings["SolarSystem.UseTTForEphemeris"] = True
        settings["Sun.Mu_km3ps2"] = tb.mu_sun_m3ps2 / _KM**3
        settings["Luna.Mu_km3ps2"] = tb.mu_moon_m3ps2 / _KM**3
        notes.append(
            "Earth omega is not a GMAT input: its rotation is GMST (IAU 1982) of UT1 + EqEq; "
            "the scenario's omega only drives the drag wind (no drag here)"
        )
        # gravity
        if g.degree > 0:
            header = DataLocator().gravity_field_file(r)
            assert header is not None
            settings["FM.GravityField.Earth.PotentialFile"] = str(header.path.resolve())
            settings["FM.GravityField.Earth.Degree"] = g.degree
            settings["FM.GravityField.Earth.Order"] = g.order
            notes.append(
                f"harmonics: GMAT reads the ICGEM .gfc ({header.path.name}) itself (its own "
                "mu and radius from the header); a .cof converted from it gives identical results"
            )
        else:
            settings["FM.PointMasses"] = ["Earth"]
        bodies = [b for b, on in (("Sun", tb.sun), ("Luna", tb.moon)) if on]
        settings["FM.ThirdBodies"] = bodies
        settings["FM.SRP"] = "Off"
        settings["FM.Drag"] = "None"
        settings["FM.RelativisticCorrection"] = "Off"
        # integrator
        dt = r.logging.log_interval_s
        settings["Prop.Type"] = "PrinceDormand78"
        settings["FM.ErrorControl"] = "None"
        settings["Prop.InitialStepSize_s"] = dt
        settings["Prop.MaxStep_s"] = dt
        settings["Prop.MinStep_s"] = 0.0
        settings["Prop.Accuracy"] = 1e-12
        notes.append(
            f"PD78 at fixed {dt} s steps (ErrorControl None): every step ends on a log time, "
            "so rows are GMAT's own states (no interpolation); steps are split at force "
            "switching times and resume on the grid"
        )
        settings["ReportFile.Precision"] = 16
        settings["log.duration_s"] = r.logging.duration_s
        settings["log.interval_s"] = dt
        settings["rnp"] = (
            "attitude carriers: spacecraft with CoordinateSystemFixed attitudes on EarthFixed, "
            "MOD and TOD axes; their DCMs are T, P and N P; N = (N P) P^T, R = T (N P)^T"
        )
        # mass, rotation and wrenches
        settings["Sat.TotalMass_kg"] = r.mass.mass_kg
        forces = [w for w in r.wrenches if any(f != 0.0 for f in w.force_struct_n)]
        torques = [w for w in r.wrenches if any(q != 0.0 for q in w.torque_struct_nm)]
        if torques:
            raise ScenarioRefused(
                f"GMAT refuses {scenario.id}: torques ({', '.join(w.name for w in torques)}) "
                "need rotational dynamics, which GMAT does not have"
            )
        if forces:
            settings.update(self._burns(scenario, forces))
            notes.append(
                "rotation: the scenario's is a torque-free spin about a principal axis (checked), "
                "i.e. a constant inertial rate; GMAT's Spinner attitude is that motion exactly"
            )
        elif r.rotation:
            notes.append(
                "rotational dynamics not modelled by GMAT: attitude columns are not logged; "
                "the translational dynamics of this scenario do not depend on the attitude"
            )
        for m_name in logged_only - {"earth_orientation"}:
            notes.append(f"{m_name}: logged-only in this scenario; GMAT does not log it")
        notes.append(
            "not logged (no GMAT report parameter): accelerations, external force, density, "
            "dpsi/deps/eqeq/gast"
        )
        cfg = PeerConfiguration(
            scenario_id=scenario.id,
            tool="GMAT",
            tool_version=f"gmatpy {GMATPY_REQUIREMENT.split('==')[1]} (GMAT R2026a engine)",
            settings=settings,
            notes=notes,
        )
        return cfg

    def _burns(self, scenario: Scenario, forces: list[Wrench]) -> dict[str, Any]:
        r = scenario.resolved
        m = r.mass
        st, att = r.initial_state, r.initial_state.attitude
        inertia = np.array(m.inertia_body_kgm2, dtype=float)
        r0 = np.array(st.r_j2000_m, dtype=float)
        v0 = np.array(st.v_j2000_mps, dtype=float)
        t_lvlh, w_lvlh = _lvlh(r0, v0)
        angles = [a * _DEG for a in att.angles_deg]
        if att.reference == "lvlh":
            t_lvlh_body = _euler_matrix(att.sequence, angles)
            t_body = t_lvlh_body @ t_lvlh
        else:
            t_body = _euler_matrix(att.sequence, angles)
        w_rel = np.array(att.rate_body_degps, dtype=float) * _DEG
        if att.rate_reference == "lvlh":
            w_body = w_rel + t_body @ t_lvlh.T @ w_lvlh
        else:
            w_body = w_rel
        if r.rotation:
            lw = inertia @ w_body
            off = np.linalg.norm(np.cross(lw, w_body)) / max(
                np.linalg.norm(lw) * np.linalg.norm(w_body), 1e-300
            )
            if np.linalg.norm(w_body) > 0 and off > 1e-12:
                raise ScenarioRefused(
                    f"GMAT refuses {scenario.id}: the body rate is not about a principal axis "
                    f"(|I w x w| / |I w||w| = {off:.2e}), so the torque-free attitude nutates; "
                    "GMAT's kinematic Spinner cannot reproduce it and the thrust direction "
                    "depends on it"
                )
        t_sb = np.array(m.t_struct_to_body, dtype=float)
        out: dict[str, Any] = {
            "Sat.Attitude": "Spinner" if r.rotation else "CoordinateSystemFixed (inertial)",
            "Sat.AttitudeCoordinateSystem": "EarthMJ2000Eq",
            "Sat.DCM_j2000_to_body": t_body.tolist(),
            "Sat.AngularVelocity_body_degps": (w_body / _DEG).tolist() if r.rotation else [0, 0, 0],
            "Tank.FuelMass_kg": 1.0,
            "Sat.DryMass_kg": m.mass_kg - 1.0,
            "Thruster.DecrementMass": False,
            "Thruster.Axes": "SpacecraftBody",
            "burns": [],
        }
        for w in forces:
            f_body = t_sb @ np.array(w.force_struct_n, dtype=float)
            mag = float(np.linalg.norm(f_body))
            out["burns"].append(
                {
                    "name": w.name,
                    "t_on_s": w.t_on_s,
                    "t_off_s": w.t_off_s,
                    "thrust_N": mag,
                    "direction_body": (f_body / mag).tolist(),
                }
            )
        return out

    # -- script
    def script(self, config: PeerConfiguration, work: Path) -> tuple[str, list[str]]:
        """The GMAT script for ``config`` (report written into ``work``) and the report's
        column names."""
        st = config.settings
        burns = st.get("burns", [])
        with_att = bool(burns)
        params = _report_params(with_att)
        lines = [
            "% GMAT script written by dyncomp's GMAT adapter for " + config.scenario_id,
            f"Earth.EquatorialRadius = {st['Earth.EquatorialRadius_km']!r};",
            f"Earth.Flattening = {st['Earth.Flattening']!r};",
            f"Earth.Mu = {st['Earth.Mu_km3ps2']!r};",
            f"Earth.NutationUpdateInterval = {st['Earth.NutationUpdateInterval_s']!r};",
            f"Sun.Mu = {st['Sun.Mu_km3ps2']!r};",
            f"Luna.Mu = {st['Luna.Mu_km3ps2']!r};",
            "SolarSystem.EphemerisSource = 'DE405';",
            "SolarSystem.UseTTForEphemeris = true;",
            "Create CoordinateSystem EarthMOD;",
            "EarthMOD.Origin = Earth;",
            "EarthMOD.Axes = MODEq;",
            "Create CoordinateSystem EarthTOD;",
            "EarthTOD.Origin = Earth;",
            "EarthTOD.Axes = TODEq;",
        ]
        r0, v0 = st["Sat.r_j2000_km"], st["Sat.v_j2000_kmps"]
        sats = ["Sat", *_CARRIERS]
        for sat in sats:
            lines += [
                f"Create Spacecraft {sat};",
                f"{sat}.DateFormat = TAIGregorian;",
                f"{sat}.Epoch = '{st['Sat.Epoch']}';",
                f"{sat}.CoordinateSystem = EarthMJ2000Eq;",
                f"{sat}.DisplayStateType = Cartesian;",
            ]
            for k, val in zip(("X", "Y", "Z"), r0, strict=True):
                lines.append(f"{sat}.{k} = {val!r};")
            for k, val in zip(("VX", "VY", "VZ"), v0, strict=True):
                lines.append(f"{sat}.{k} = {val!r};")
            if sat in _CARRIERS:
                lines += [
                    f"{sat}.DryMass = {st['Sat.TotalMass_kg']!r};",
                    f"{sat}.Attitude = CoordinateSystemFixed;",
                    f"{sat}.AttitudeCoordinateSystem = {_CARRIERS[sat]};",
                ]
        if burns:
            dcm = st["Sat.DCM_j2000_to_body"]
            spin = st["Sat.Attitude"] == "Spinner"
            lines += [
                f"Sat.DryMass = {st['Sat.DryMass_kg']!r};",
                f"Sat.Attitude = {'Spinner' if spin else 'CoordinateSystemFixed'};",
                *([] if spin else ["Sat.AttitudeCoordinateSystem = EarthMJ2000Eq;"]),
                "Sat.AttitudeDisplayStateType = 'DirectionCosineMatrix';",
            ]
            for i in range(3):
                for j in range(3):
                    lines.append(f"Sat.DCM{i + 1}{j + 1} = {dcm[i][j]!r};")
            if spin:
                lines.append("Sat.AttitudeRateDisplayStateType = 'AngularVelocity';")
                for k, wv in zip("XYZ", st["Sat.AngularVelocity_body_degps"], strict=True):
                    lines.append(f"Sat.AngularVelocity{k} = {wv!r};")
            tanks = []
            thrusters = []
            for n, b in enumerate(burns):
                tank, thr = f"Tank{n}", f"Thruster{n}"
                tanks.append(tank)
                thrusters.append(thr)
                lines += [
                    f"Create ChemicalTank {tank};",
                    f"{tank}.FuelMass = {st['Tank.FuelMass_kg'] / len(burns)!r};",
                    f"Create ChemicalThruster {thr};",
                    f"{thr}.CoordinateSystem = Local;",
                    f"{thr}.Origin = Earth;",
                    f"{thr}.Axes = SpacecraftBody;",
                    f"{thr}.DecrementMass = false;",
                    f"{thr}.Tank = {{{tank}}};",
                    f"{thr}.ThrustScaleFactor = 1;",
                    f"{thr}.DutyCycle = 1;",
                    f"{thr}.C1 = {b['thrust_N']!r};",
                ]
                for k in range(2, 17):
                    lines.append(f"{thr}.C{k} = 0;")
                for k, dv in enumerate(b["direction_body"], start=1):
                    lines.append(f"{thr}.ThrustDirection{k} = {dv!r};")
                lines += [f"Create FiniteBurn Burn{n};", f"Burn{n}.Thrusters = {{{thr}}};"]
            lines += [
                f"Sat.Tanks = {{{', '.join(tanks)}}};",
                f"Sat.Thrusters = {{{', '.join(thrusters)}}};",
            ]
        else:
            lines.append(f"Sat.DryMass = {st['Sat.TotalMass_kg']!r};")
        lines += ["Create ForceModel FM;", "FM.CentralBody = Earth;"]
        point_masses = list(st["FM.ThirdBodies"])
        if "FM.GravityField.Earth.PotentialFile" in st:
            lines += [
                "FM.PrimaryBodies = {Earth};",
                f"FM.GravityField.Earth.Degree = {st['FM.GravityField.Earth.Degree']};",
                f"FM.GravityField.Earth.Order = {st['FM.GravityField.Earth.Order']};",
                f"FM.GravityField.Earth.PotentialFile = "
                f"'{Path(st['FM.GravityField.Earth.PotentialFile']).as_posix()}';",
            ]
        else:
            point_masses = ["Earth", *point_masses]
        if point_masses:
            lines.append(f"FM.PointMasses = {{{', '.join(point_masses)}}};")
        lines += [
            "FM.SRP = Off;",
            "FM.Drag = None;",
            "FM.RelativisticCorrection = Off;",
            "FM.ErrorControl = None;",
            "Create Propagator Prop;",
            "Prop.FM = FM;",
            "Prop.Type = PrinceDormand78;",
            f"Prop.InitialStepSize = {st['Prop.InitialStepSize_s']!r};",
            f"Prop.Accuracy = {st['Prop.Accuracy']!r};",
            f"Prop.MinStep = {st['Prop.MinStep_s']!r};",
            f"Prop.MaxStep = {st['Prop.MaxStep_s']!r};",
            # the attitude carriers only carry RNP: a cheap point-mass propagator, same steps
            "Create ForceModel FMRNP;",
            "FMRNP.CentralBody = Earth;",
            "FMRNP.PointMasses = {Earth};",
            "FMRNP.SRP = Off;",
            "FMRNP.Drag = None;",
            "FMRNP.ErrorControl = None;",
            "Create Propagator PropRNP;",
            "PropRNP.FM = FMRNP;",
            "PropRNP.Type = PrinceDormand78;",
            f"PropRNP.InitialStepSize = {st['Prop.InitialStepSize_s']!r};",
            f"PropRNP.Accuracy = {st['Prop.Accuracy']!r};",
            f"PropRNP.MinStep = {st['Prop.MinStep_s']!r};",
            f"PropRNP.MaxStep = {st['Prop.MaxStep_s']!r};",
            "Create ReportFile RF;",
            f"RF.Filename = '{(work / 'report.txt').as_posix()}';",
            f"RF.Precision = {st['ReportFile.Precision']};",
            "RF.WriteHeaders = false;",
            "RF.LeftJustify = On;",
            "RF.ZeroFill = Off;",
            "RF.FixedWidth = true;",
            "RF.ColumnWidth = 27;",
            "RF.WriteReport = true;",
            "RF.Add = {" + ", ".join(p for p, _, _ in params) + "};",
            "BeginMissionSequence;",
        ]
        props = f"Synchronized Prop(Sat) PropRNP({', '.join(_CARRIERS)})"
        # segments between switching times; a segment ending off the grid is followed by one
        # that returns to the grid, so that fixed steps land on the log times again
        dt = st["log.interval_s"]
        end = st["log.duration_s"]
        events: list[tuple[float, str]] = []
        for n, b in enumerate(burns):
            events.append((b["t_on_s"], f"BeginFiniteBurn Burn{n}(Sat);"))
            events.append((b["t_off_s"], f"EndFiniteBurn Burn{n}(Sat);"))
        events.sort(key=lambda e: e[0])
        t_now = 0.0
        for t_ev, cmd in events:
            if t_ev > t_now:
                lines.append(f"Propagate {props} {{Sat.ElapsedSecs = {t_ev - t_now!r}}};")
                t_now = t_ev
            lines.append(cmd)
            nxt = math.ceil(t_now / dt - 1e-9) * dt
            later = [e for e, _ in events if e > t_now]
            if nxt > t_now and (not later or later[0] > nxt):
                lines.append(f"Propagate {props} {{Sat.ElapsedSecs = {nxt - t_now!r}}};")
                t_now = nxt
        if end > t_now:
            lines.append(f"Propagate {props} {{Sat.ElapsedSecs = {end - t_now!r}}};")
        return "\n".join(lines) + "\n", [c for _, c, _ in params]

    # -- run
    def run(self, config: PeerConfiguration, scenario: Scenario) -> FederateLog:
        if config.scenario_id != scenario.id:
            raise ValueError(f"configuration is for {config.scenario_id}, not {scenario.id}")
        py = setup()
        s = scenario.settings
        st = config.settings
        runner = importlib.resources.files("dyncomp.peers") / "_gmat_runner.py"
        epoch = _dt.date.fromisoformat(s["time"]["epoch_utc"][:10])
        n_days = int(st["log.duration_s"] // 86400) + 4
        with tempfile.TemporaryDirectory(prefix="dyncomp-gmat-") as tmp:
            work = Path(tmp)
            eop = work / "eop_constant.txt"
            eop.write_text(
                eop_text(
                    epoch - _dt.timedelta(days=1),
                    n_days,
                    st["EOP.UT1-UTC_s"],
                    st["EOP.x_p_arcsec"],
                    st["EOP.y_p_arcsec"],
                ),
                encoding="utf-8",
            )
            text, names = self.script(config, work)
            job = {
                "work_dir": str(work),
                "script": text,
                "eop_file": str(eop),
                "report_file": str(work / "report.txt"),
                "columns": names,
                "result": str(work / "result.json"),
                "check_tai_minus_utc": {
                    "epoch_tai_gmat_mjd": st["time.epoch_tai_gmat_mjd"],
                    "expected_s": st["time.gmat_tai_minus_utc_s"],
                },
            }
            (work / "job.json").write_text(json.dumps(job), encoding="utf-8")
            t0 = time.perf_counter()
            with importlib.resources.as_file(runner) as runner_path:
                proc = subprocess.run(
                    [str(py), str(runner_path), str(work / "job.json")],
                    capture_output=True,
                    text=True,
                    timeout=3600,
                    cwd=work,
                )
            wall = time.perf_counter() - t0
            res_path = work / "result.json"
            if not res_path.is_file():
                raise DyncompRunError(
                    f"GMAT runner ({py}) exited {proc.returncode} without a result: "
                    f"{proc.stderr.strip()[-2000:]}"
                )
            res = json.loads(res_path.read_text(encoding="utf-8"))
            if not res["ok"]:
                raise DyncompRunError(
                    f"GMAT failed on {scenario.id}: {res['error']}\n"
                    f"GMAT's log (end):\n{res.get('engine_log', '')[-2000:]}"
                )
        return self._to_log(config, scenario, res, text, wall)

    def _to_log(
        self,
        config: PeerConfiguration,
        scenario: Scenario,
        res: dict[str, Any],
        script: str,
        wall_s: float,
    ) -> FederateLog:
        st = config.settings
        raw = {k: np.asarray(v, dtype=float) for k, v in res["columns"].items()}
        dt = st["log.interval_s"]
        n = round(st["log.duration_s"] / dt)
        t_raw = raw["t_raw"]
        k = np.rint(t_raw / dt)
        off = t_raw - k * dt
        on_grid = np.abs(off) <= SNAP_TOLERANCE_S
        keep: list[int] = []
        seen: set[int] = set()
        for i in np.nonzero(on_grid)[0]:
            ki = int(k[i])
            if ki not in seen and 0 <= ki <= n:
                seen.add(ki)
                keep.append(i)
        missing = sorted(set(range(n + 1)) - seen)
        if missing:
            raise DyncompRunError(
                f"GMAT's report for {scenario.id} has no row within {SNAP_TOLERANCE_S} s of "
                f"{len(missing)} log time(s), first t = {missing[0] * dt} s"
            )
        idx = np.array(keep)
        dropped = [float(x) for x in t_raw[~on_grid]]
        duplicates = int(on_grid.sum()) - len(keep)
        cols: dict[str, np.ndarray] = {"t_s": k[idx] * dt}
        table = _STATE + _ECEF + _ELEMENTS + _GEODETIC
        if st["FM.ThirdBodies"]:
            table = table + _BODIES
        for _p, name, f in table:
            cols[name] = raw[name][idx] * f
        mats = {
            sat: np.stack([raw[f"{sat}.{d}"][idx] for d in _DCM], axis=1).reshape(-1, 3, 3)
            for sat in _CARRIERS
        }
        t_mat = mats["SatECEF"]
        p_mat = mats["SatMOD"]
        np_mat = mats["SatTOD"]
        n_mat = np_mat @ np.transpose(p_mat, (0, 2, 1))
        r_mat = t_mat @ np.transpose(np_mat, (0, 2, 1))
        for stem, mat in (("P", p_mat), ("N", n_mat), ("R", r_mat), ("T_j2000_to_ecef", t_mat)):
            for i in range(3):
                for j in range(3):
                    cols[f"{stem}_{i}{j}"] = mat[:, i, j].copy()
        if "Sat.DCM11" in raw:
            for i in range(3):
                for j in range(3):
                    cols[f"T_j2000_body_{i}{j}"] = raw[f"Sat.DCM{i + 1}{j + 1}"][idx]
        s = scenario.settings
        t = s["time"]
        meta: dict[str, Any] = {
            "schema_version": SCHEMA_VERSION,
            "federate": "gmat",
            "federate_version": f"gmatpy {res['gmatpy_version']} ({res['engine']}); "
            f"dyncomp adapter {__version__}",
            "scenario": scenario.id,
            "scenario_sha256": scenario.sha256(),
            "epoch_utc": t["epoch_utc"],
            "tai_minus_utc_s": t["tai_minus_utc_s"],
            "ut1_minus_utc_s": t["ut1_minus_utc_s"],
            "euler_sequences": dict(s["logging"]["euler_sequences"]),
        }
        models: dict[str, Any] = {
            "tool": f"GMAT {res['engine']} via gmatpy {res['gmatpy_version']} "
            f"(Python {res['python']})",
            "gravity": (
                f"GravityField {st['FM.GravityField.Earth.Degree']}x"
                f"{st['FM.GravityField.Earth.Order']} from "
                f"{Path(st['FM.GravityField.Earth.PotentialFile']).name}"
                if "FM.GravityField.Earth.PotentialFile" in st
                else "Earth point mass (GMAT PointMassForce, Earth.Mu)"
            ),
            "third_body": ", ".join(st["FM.ThirdBodies"]) or "none",
            "ephemeris": "GMAT's bundled DE405 (native), evaluated at TT (UseTTForEphemeris)",
            "earth_orientation": "GMAT FK5/IAU-1980 EarthFixed (IERS 1996 EqEq) with a "
            f"constant EOP file: UT1-UTC {st['EOP.UT1-UTC_s']} s vs GMAT's UTC, "
            f"x_p {st['EOP.x_p_arcsec']}, y_p {st['EOP.y_p_arcsec']} arcsec; nutation "
            f"update {st['Earth.NutationUpdateInterval_s']} s",
            "integrator": f"GMAT PrinceDormand78, fixed {st['Prop.InitialStepSize_s']} s steps",
        }
        if st.get("burns"):
            models["wrenches"] = (
                f"FiniteBurn, ChemicalThruster in SpacecraftBody axes, {st['Sat.Attitude']} "
                "attitude, mass not decremented"
            )
        if "diagnostic.ut1_minus_utc_s" in st:
            models["deviation.diagnostic_ut1_minus_utc"] = (
                f"DIAGNOSTIC experiment: UT1-UTC {st['diagnostic.ut1_minus_utc_s']} s against "
                f"GMAT's UTC instead of the scenario's {st['time.ut1_minus_utc_gmat_s']} s"
            )
        for sub in config.substitutions:
            models[f"deviation.{sub.wanted}"] = f"{sub.used} instead of {sub.wanted}: {sub.effect}"
        meta["models"] = models
        constants = {
            "mu_earth_m3ps2": st["Earth.Mu_km3ps2"] * _KM**3,
            "r_eq_earth_m": st["Earth.EquatorialRadius_km"] * _KM,
            "flattening_inv_earth": s["earth"]["flattening_inv"],
            "mu_sun_m3ps2": st["Sun.Mu_km3ps2"] * _KM**3,
            "mu_moon_m3ps2": st["Luna.Mu_km3ps2"] * _KM**3,
            "r_ref_gravity_m": s["gravity"]["r_ref_m"],
        }
        meta["constants"] = constants
        meta["constants_end"] = dict(constants)
        peer = config.as_meta()
        peer["script"] = script
        peer["startup_file"] = res["startup"]
        peer["conversions"] = [
            f"t_s: GMAT's Sat.ElapsedSecs snapped to the {dt} s log grid (rows within "
            f"{SNAP_TOLERANCE_S} s); max |offset| {float(np.max(np.abs(off[idx]))):.3e} s over "
            f"{len(idx)} rows",
            f"dropped {len(dropped)} off-grid report rows (step ends at switching times: "
            f"{', '.join(f'{x:.6f}' for x in dropped[:8])}) and {duplicates} repeated rows",
            "km, km/s, deg of GMAT's report -> m, m/s, rad",
            "P = DCM of the MOD carrier, N = DCM(TOD) P^T, R = DCM(EarthFixed) DCM(TOD)^T, "
            "T_j2000_to_ecef = DCM(EarthFixed)",
        ]
        peer["time_offsets_s"] = {
            "max_abs": float(np.max(np.abs(off[idx]))),
            "rms": float(np.sqrt(np.mean(off[idx] ** 2))),
        }
        meta["peer"] = peer
        meta["run_stats"] = {
            "wall_time_s": wall_s,
            "gmat_timings_s": dict(res["timings_s"]),
            "report_rows": res["report_rows"],
        }
        return FederateLog(columns=cols, meta=meta)


def _main(argv: list[str]) -> int:
    if argv[:1] != ["setup"]:
        print("usage: python -m dyncomp.peers.gmat setup", file=sys.stderr)
        return 2
    try:
        py = setup(verbose=True)
    except PeerUnavailable as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"gmatpy ready: {py} ({_installed_gmatpy(py)})")
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
