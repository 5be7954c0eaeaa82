"""Run Basilisk for one scenario, in its own process: JSON configuration in, interchange log out.

    python -m dyncomp.peers._basilisk_runner CONFIG.json

The configuration is written by :class:`dyncomp.peers.basilisk.BasiliskAdapter` (every value is
also recorded in the log's ``meta["peer"]``). The network is blocked before Basilisk is
imported: any connection attempt fails and is reported, so a support-data download can never
happen silently. Basilisk's support-data fetcher (``supportDataTools``, imported by
``simIncludeGravBody``) is never imported. Exit 0 when the log is written; 3 when Basilisk
fails or a network access was attempted.
"""

from __future__ import annotations

import json
import socket
import sys
import time
from typing import Any

import numpy as np

_NETWORK_ATTEMPTS: list[str] = []


def _block_network() -> None:
    """Make every connection attempt of this process fail (and remember it)."""

    def refuse(*args: Any, **kwargs: Any) -> Any:
        _NETWORK_ATTEMPTS.append(
            repr(args[1:] if args and isinstance(args[0], socket.socket) else args)
        )
        raise OSError(
            "dyncomp basilisk runner: network access is blocked (no download at run time)"
        )

    socket.socket.connect = refuse  # type: ignore[method-assign]
    socket.socket.connect_ex = refuse  # type: ignore[method-assign]
    socket.create_connection = refuse  # type: ignore[assignment]
    socket.getaddrinfo = refuse  # type: ignore[assignment]


def _ns(t_s: float) -> int:
    return round(t_s * 1e9)


def _col(v: Any) -> list[list[float]]:
    return [[float(x)] for x in np.asarray(v, dtype=float).ravel()]


def _iau76_80_tables(time_cfg: dict, t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """T_j2000_to_ecef (IAU-76/80 by pyerfa, the scenario's time offsets) at ``t_s`` and its
    time derivative by central difference (h = 1 s)."""
    from dyncomp.analytic import earth_orientation as eo

    ts = eo.FixedOffsetTime.from_calendar(
        tuple(time_cfg["epoch_utc_ymdhm"]),
        time_cfg["epoch_utc_sec"],
        tai_minus_utc_s=time_cfg["tai_minus_utc_s"],
        ut1_minus_tai_s=time_cfg["ut1_minus_tai_s"],
        tt_minus_tai_s=time_cfg["tt_minus_tai_s"],
    )
    h = 1.0
    T = eo.earth_orientation(ts, t_s)["T"]
    Tp = eo.earth_orientation(ts, t_s + h)["T"]
    Tm = eo.earth_orientation(ts, t_s - h)["T"]
    return T, (Tp - Tm) / (2.0 * h)


def run(cfg: dict[str, Any]) -> dict[str, Any]:
    """Build and run the Basilisk simulation; return the log columns and run statistics."""
    t_import = time.perf_counter()
    from Basilisk import __version__ as bsk_version
    from Basilisk.architecture import messaging, sysModel
    from Basilisk.simulation import (
        GravityGradientEffector,
        extForceTorque,
        gravityEffector,
        spacecraft,
        svIntegrators,
    )
    from Basilisk.utilities import RigidBodyKinematics as rbk
    from Basilisk.utilities import SimulationBaseClass

    import_s = time.perf_counter() - t_import
    t_setup = time.perf_counter()
    dt = float(cfg["task_step_s"])
    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("dynProcess")
    proc.addTask(sim.CreateNewTask("dynTask", _ns(dt)))

    sc = spacecraft.Spacecraft()
    sc.ModelTag = "dyncomp_vehicle"
    sc.hub.mHub = float(cfg["mass_kg"])
    sc.hub.r_BcB_B = [[0.0], [0.0], [0.0]]
    sc.hub.IHubPntBc_B = [[float(x) for x in row] for row in cfg["inertia_kgm2"]]
    sc.hub.r_CN_NInit = _col(cfg["r0_m"])
    sc.hub.v_CN_NInit = _col(cfg["v0_mps"])
    sc.hub.sigma_BNInit = _col(rbk.C2MRP(np.asarray(cfg["dcm_BN0"], dtype=float)))
    sc.hub.omega_BN_BInit = _col(cfg["omega0_radps"])
    integrator = getattr(svIntegrators, cfg["integrator"])(sc)
    sc.setIntegrator(integrator)

    earth = gravityEffector.GravBodyData()
    earth.planetName = "earth_planet_data"
    earth.isCentralBody = True
    grav = cfg["gravity"]
    if grav["model"] == "spherical_harmonics":
        earth.useSphericalHarmonicsGravityModel(grav["csv"], int(grav["degree"]))
        earth.radEquator = float(grav["radEquator_m"])
    earth.mu = float(cfg["mu_m3ps2"])
    sc.gravField.setGravBodies(gravityEffector.GravBodyVector([earth]))

    sim.AddModelToTask("dynTask", sc, 100)
    ext = extForceTorque.ExtForceTorque()
    ext.ModelTag = "dyncomp_wrenches"
    ext.extForce_B = [[0.0], [0.0], [0.0]]
    ext.extTorquePntB_B = [[0.0], [0.0], [0.0]]
    sc.addDynamicEffector(ext)
    sim.AddModelToTask("dynTask", ext, 90)
    if cfg["gg_torque"]:
        gg = GravityGradientEffector.GravityGradientEffector()
        gg.ModelTag = "dyncomp_gg"
        gg.addPlanetName(earth.planetName)
        sc.addDynamicEffector(gg)
        sim.AddModelToTask("dynTask", gg, 80)

    planet_msg = None
    settings_read: dict[str, Any] = {}
    eo_source = cfg["earth_orientation"]
    keep: list[Any] = []  # Python objects Basilisk holds by reference
    if eo_source == "spice_iau_earth":
        from Basilisk.simulation import spiceInterface

        spice = spiceInterface.SpiceInterface(auto_configure_kernels=False)
        spice.ModelTag = "dyncomp_spice"
        spice.clearKernelPaths()
        spice.addKernelPaths(list(cfg["spice"]["kernels"]))
        spice.addPlanetNames(["earth"])
        spice.UTCCalInit = cfg["spice"]["UTCCalInit"]
        spice.zeroBase = "earth"
        # Basilisk's default frame for a planet is "IAU_" + its name; set it so the log says it
        spice.planetFrames = list(cfg["spice"]["planetFrames"])
        sim.AddModelToTask("dynTask", spice, 200)
        earth.planetBodyInMsg.subscribeTo(spice.planetStateOutMsgs[0])
        planet_msg = spice.planetStateOutMsgs[0]
        keep.append(spice)
    elif eo_source == "iau76_80_diagnostic":
        n_steps = round(cfg["duration_s"] / dt)
        T_tab, Tdot_tab = _iau76_80_tables(cfg["iau76_80"], np.arange(n_steps + 1) * dt)
        dt_ns = _ns(dt)

        class EarthIau7680(sysModel.SysModel):
            """Writes IAU-76/80 into Earth's planet message at every task step (diagnostic)."""

            def __init__(self) -> None:
                super().__init__()
                self.planetOutMsg = messaging.SpicePlanetStateMsg()

            def Reset(self, CurrentSimNanos: int) -> None:
                pass

            def UpdateState(self, CurrentSimNanos: int) -> None:
                k = round(CurrentSimNanos / dt_ns)
                p = messaging.SpicePlanetStateMsgPayload()
                p.PositionVector = [0.0, 0.0, 0.0]
                p.VelocityVector = [0.0, 0.0, 0.0]
                p.J20002Pfix = T_tab[k].tolist()
                p.J20002Pfix_dot = Tdot_tab[k].tolist()
                p.computeOrient = 1
                p.PlanetName = "earth"
                self.planetOutMsg.write(p, CurrentSimNanos, self.moduleID)

        mod = EarthIau7680()
        mod.ModelTag = "dyncomp_iau76_80"
        sim.AddModelToTask("dynTask", mod, 200)
        earth.planetBodyInMsg.subscribeTo(mod.planetOutMsg)
        planet_msg = mod.planetOutMsg
        keep.append(mod)

    sim.InitializeSimulation()
    if eo_source == "spice_iau_earth":
        settings_read["spice.planetFrames"] = [str(f) for f in keep[0].planetFrames]
    setup_s = time.perf_counter() - t_setup

    dur, dlog = float(cfg["duration_s"]), float(cfg["log_interval_s"])
    n_log = round(dur / dlog)
    log_t = [k * dlog for k in range(n_log + 1)]
    switch = {float(w[k]) for w in cfg["wrenches"] for k in ("t_on_s", "t_off_s")}
    bounds = sorted(set(log_t) | {t for t in switch if 0.0 < t < dur})
    log_set = set(log_t)
    wrenches = cfg["wrenches"]

    def active(t_a: float, t_b: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Wrench sum active on [t_a, t_b) (a segment lies within one schedule interval)."""
        tm = 0.5 * (t_a + t_b) if t_b > t_a else t_a
        f_b, tau_b, f_s, tau_s = (np.zeros(3) for _ in range(4))
        for w in wrenches:
            if w["t_on_s"] <= tm < w["t_off_s"]:
                f_b = f_b + np.asarray(w["extForce_B_N"])
                tau_b = tau_b + np.asarray(w["extTorquePntB_B_Nm"])
                f_s = f_s + np.asarray(w["force_struct_n"])
                tau_s = tau_s + np.asarray(w["torque_struct_nm"])
        return f_b, tau_b, f_s, tau_s

    rows: dict[str, list[float]] = {}

    def put(name: str, value: float) -> None:
        rows.setdefault(name, []).append(float(value))

    t_prop = time.perf_counter()
    prev = 0.0
    segments = 0
    for tb in bounds:
        f_b, tau_b, _, _ = active(prev, tb)
        ext.extForce_B = _col(f_b)
        ext.extTorquePntB_B = _col(tau_b)
        sim.ConfigureStopTime(_ns(tb))
        sim.ExecuteSimulation()
        segments += 1
        if tb in log_set:
            s = sc.scStateOutMsg.read()
            r = np.asarray(s.r_CN_N, dtype=float)
            v = np.asarray(s.v_CN_N, dtype=float)
            sigma = np.asarray(s.sigma_BN, dtype=float)
            T = np.asarray(rbk.MRP2C(sigma))
            beta = np.asarray(rbk.MRP2EP(sigma)).ravel()
            q = np.array([beta[0], -beta[1], -beta[2], -beta[3]])  # dyncomp's quaternion
            put("t_s", tb)
            for i, a in enumerate("xyz"):
                put(f"r_j2000_{a}_m", r[i])
                put(f"v_j2000_{a}_mps", v[i])
                put(f"w_body_{a}_radps", s.omega_BN_B[i])
            for i, a in enumerate(("s", "x", "y", "z")):
                put(f"q_j2000_body_{a}", q[i])
            for i in range(3):
                for j in range(3):
                    put(f"T_j2000_body_{i}{j}", T[i, j])
            _, _, f_s, tau_s = active(tb, tb + min(dt, dlog))
            for i, a in enumerate("xyz"):
                put(f"f_ext_struct_{a}_N", f_s[i])
                put(f"tau_ext_struct_{a}_Nm", tau_s[i])
            if planet_msg is not None:
                p = planet_msg.read()
                Te = np.asarray(p.J20002Pfix, dtype=float)
                r_ecef = Te @ (r - np.asarray(p.PositionVector, dtype=float))
                for i, a in enumerate("xyz"):
                    put(f"r_ecef_{a}_m", r_ecef[i])
                for i in range(3):
                    for j in range(3):
                        put(f"T_j2000_to_ecef_{i}{j}", Te[i, j])
        prev = tb
    prop_s = time.perf_counter() - t_prop
    stats = {
        "tool": "basilisk",
        "bsk_version": str(bsk_version),
        "import_s": import_s,
        "setup_s": setup_s,
        "wall_time_s": prop_s,
        "propagation_wall_time_s": prop_s,
        "segments": segments,
        "task_steps": round(dur / dt),
    }
    return {"columns": rows, "stats": stats, "settings_read": settings_read}


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: python -m dyncomp.peers._basilisk_runner CONFIG.json", file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as fh:
        cfg = json.load(fh)
    _block_network()
    try:
        out = run(cfg)
    except Exception as exc:  # Basilisk's errors: report and exit 3
        print(f"basilisk failed: {type(exc).__name__}: {exc}", file=sys.stderr)
        if _NETWORK_ATTEMPTS:
            print(f"network access attempted: {_NETWORK_ATTEMPTS}", file=sys.stderr)
        return 3
    if _NETWORK_ATTEMPTS:
        print(
            f"basilisk attempted network access at run time (blocked): {_NETWORK_ATTEMPTS}",
            file=sys.stderr,
        )
        return 3
    from dyncomp.logio import FederateLog, write_log

    meta = cfg["meta"]
    meta["run_stats"] = out["stats"]
    meta["peer"]["settings"].update(out["settings_read"])
    meta["peer"]["network_attempts"] = []
    columns = {k: np.asarray(v, dtype=float) for k, v in out["columns"].items()}
    write_log(FederateLog(columns=columns, meta=meta), cfg["out"])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
