"""The federates dyncomp can run itself: the reference engine in its two integrator modes and
the analytic two-body reference.

Every federate turns a catalogue scenario into a :class:`~dyncomp.logio.FederateLog` in the
interchange format. The boundary with Rust is one call: a validated, resolved scenario goes
in as JSON, log columns come back.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from dyncomp import DyncompInputError, __version__
from dyncomp.catalogue import Scenario, load_scenario
from dyncomp.catalogue.scenario import TRANSLATIONAL_FORCE_MODELS
from dyncomp.logio import FederateLog

SCHEMA_VERSION = 1


class ModelNotAvailableError(DyncompInputError):
    """The scenario needs a model that this build of the federate does not have."""


class DyncompRunError(RuntimeError):
    """The engine failed on a valid configuration (e.g. the integration failed: step size
    underflow, non-finite state). Not the user's input: the CLI exits 3."""


#: text of the engine's (dyncomp_sim::SimError::Integration) message for a failed integration;
#: every other engine error is bad configuration or data (invalid setting, model not built,
#: data file)
_RUN_FAILURE_MARK = ": integration failed at t = "


def engine_error(exc: Exception) -> DyncompInputError | DyncompRunError:
    """The Python error for an error of ``dyncomp._core``: a failed integration is a
    :class:`DyncompRunError`, anything else a :class:`DyncompInputError`."""
    from dyncomp import _core

    msg = str(exc)
    if isinstance(exc, _core.DyncompRunError):
        return DyncompRunError(f"engine failure: {msg}")
    return DyncompInputError(msg)


@dataclass(frozen=True)
class FederateInfo:
    name: str
    log_name: str
    description: str
    run: Callable[[Scenario, str | None], FederateLog]


def _epoch_iso(settings_time: dict) -> str:
    y, mo, d, h, mi = settings_time["epoch_utc_ymdhm"]
    sec = settings_time["epoch_utc_sec"]
    whole = int(sec)
    frac = sec - whole
    tail = f"{frac:.9f}"[1:].rstrip("0").rstrip(".") if frac else ""
    return f"{y:04d}-{mo:02d}-{d:02d}T{h:02d}:{mi:02d}:{whole:02d}{tail}Z"


def _base_meta(scenario: Scenario, cfg: dict, federate: str) -> dict:
    tcfg = cfg["time"]
    return {
        "schema_version": SCHEMA_VERSION,
        "federate": federate,
        "federate_version": __version__,
        "scenario": scenario.id,
        "scenario_sha256": scenario.sha256(),
        "epoch_utc": _epoch_iso(tcfg),
        "tai_minus_utc_s": tcfg["tai_minus_utc_s"],
        "ut1_minus_utc_s": tcfg["tai_minus_utc_s"] + tcfg["ut1_minus_tai_s"],
        "euler_sequences": dict(cfg["euler_sequences"]),
    }


def check_models(scenario: Scenario) -> list[str]:
    """Raise when a dynamics-affecting model is missing; return missing logged-only models."""
    from dyncomp import _core

    available = set(_core.available_models())
    logged_only = set(scenario.logged_only_models())
    missing = [m for m in scenario.required_models() if m not in available]
    hard = [m for m in missing if m not in logged_only]
    if hard:
        raise ModelNotAvailableError(
            f"scenario {scenario.id} needs model(s) {', '.join(hard)}, which this build of the "
            f"reference federate does not have yet (it has: {', '.join(sorted(available))}); "
            "it is not run, rather than run with wrong physics. `dyncomp list` shows which "
            "scenarios can run."
        )
    return [m for m in missing if m in logged_only]


def run_reference(scenario: Scenario, mode: str, gravity_field: str | None = None) -> FederateLog:
    """Run the Rust reference federate ("reference" = DOP853, "reference-parity" = JEOD RK4)."""
    from dyncomp import _core

    missing_logged = check_models(scenario)
    cfg = scenario.to_engine_config(mode, gravity_field=gravity_field)
    t0 = time.perf_counter()
    try:
        out = _core.run_scenario(json.dumps(cfg))
    except _core.DyncompError as exc:
        raise engine_error(exc) from exc
    wall = time.perf_counter() - t0
    columns = {k: np.asarray(v, dtype=float) for k, v in out["columns"].items()}
    meta = _base_meta(scenario, cfg, f"dyncomp-{mode}")
    models = dict(out["models"])
    models["integrator"] = cfg["integrator"]
    for m in missing_logged:
        models[f"not_built.{m}"] = "model not built yet: its log columns are absent"
    if gravity_field is not None:
        models["deviation.gravity_field"] = (
            f"--gravity-field {gravity_field} overrides the scenario's field"
        )
    meta["models"] = models
    meta["constants"] = dict(out["constants_start"])
    meta["constants_end"] = dict(out["constants_end"])
    stats = dict(out["stats"])
    stats.setdefault("wall_time_s", wall)
    meta["run_stats"] = stats
    return FederateLog(columns=columns, meta=meta)


def run_analytic(scenario: Scenario, gravity_field: str | None = None) -> FederateLog:
    """Keplerian two-body propagation plus IAU-76/80 Earth orientation from pyerfa.

    Valid only where the scenario's translational dynamics are a point-mass Earth with no
    other force; otherwise it refuses (it would be a wrong reference).
    """
    from dyncomp.analytic import earth_orientation as eo
    from dyncomp.analytic.kepler import propagate

    if gravity_field is not None:
        raise DyncompInputError("the analytic federate has no gravity field to override")
    needs = set(TRANSLATIONAL_FORCE_MODELS) & set(scenario.required_models())
    if needs:
        raise DyncompInputError(
            f"the analytic (Keplerian) federate cannot run {scenario.id}: its translational "
            f"dynamics include {', '.join(sorted(needs))}"
        )
    cfg = scenario.to_engine_config("reference")
    n = round(cfg["duration_s"] / cfg["log_interval_s"])
    t = np.arange(n + 1) * cfg["log_interval_s"]
    mu = cfg["gravity"]["mu_earth_m3ps2"]
    st = cfg["initial_state"]
    cols = propagate(mu, np.array(st["r_j2000_m"]), np.array(st["v_j2000_mps"]), t)
    tc = cfg["time"]
    timescale = eo.FixedOffsetTime.from_calendar(
        tuple(tc["epoch_utc_ymdhm"]),
        tc["epoch_utc_sec"],
        tai_minus_utc_s=tc["tai_minus_utc_s"],
        ut1_minus_tai_s=tc["ut1_minus_tai_s"],
        tt_minus_tai_s=tc["tt_minus_tai_s"],
    )
    orient = eo.earth_orientation(timescale, t)
    cols.update(eo.rnp_columns(orient))
    r = np.stack([cols[f"r_j2000_{a}_m"] for a in "xyz"], axis=1)
    earth = cfg["earth"]
    cols.update(eo.ecef_and_geodetic(orient["T"], r, earth["r_eq_m"], earth["flattening_inv"]))
    meta = _base_meta(scenario, cfg, "analytic-kepler")
    meta["models"] = {
        "gravity": f"two-body point mass, mu = {mu!r} m^3/s^2 (Kepler's equation, Newton)",
        "earth_orientation": "IAU-76/80 from pyerfa (pmat76, nut80, obl80, gmst82, "
        "classical equation of the equinoxes), no polar motion",
    }
    f_inv = earth["flattening_inv"]
    f = 1.0 / f_inv
    constants = {
        "mu_earth_m3ps2": mu,
        "r_eq_earth_m": earth["r_eq_m"],
        "flattening_inv_earth": f_inv,
        "r_pol_earth_m": earth["r_eq_m"] * (1.0 - f),
        "e2_earth": f * (2.0 - f),
        "omega_earth_radps": earth["omega_radps"],
        "mu_sun_m3ps2": cfg["gravity"]["sun"]["mu_m3ps2"],
        "mu_moon_m3ps2": cfg["gravity"]["moon"]["mu_m3ps2"],
        "r_ref_gravity_m": cfg["gravity"]["r_ref_m"],
    }
    meta["constants"] = constants
    meta["constants_end"] = dict(constants)
    return FederateLog(columns=cols, meta=meta)


FEDERATES: dict[str, FederateInfo] = {
    "reference": FederateInfo(
        "reference",
        "reference",
        "dyncomp reference engine, adaptive DOP853 with dense output (fast default)",
        lambda sc, gf: run_reference(sc, "reference", gf),
    ),
    "reference-parity": FederateInfo(
        "reference-parity",
        "reference-parity",
        "dyncomp reference engine, JEOD-parity RK4 at 0.03125 s with JEOD's update schedule",
        lambda sc, gf: run_reference(sc, "reference-parity", gf),
    ),
    "analytic": FederateInfo(
        "analytic",
        "analytic",
        "Keplerian two-body propagation with IAU-76/80 Earth orientation from pyerfa",
        run_analytic,
    ),
}


def run_federate(scenario_id: str, federate: str, gravity_field: str | None = None) -> FederateLog:
    """Run one scenario of the catalogue on one federate."""
    if federate not in FEDERATES:
        raise DyncompInputError(
            f"unknown federate {federate!r}; choose one of {', '.join(FEDERATES)}"
        )
    scenario = load_scenario(scenario_id)
    return FEDERATES[federate].run(scenario, gravity_field)
