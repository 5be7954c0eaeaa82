//! The simulation loop: initialisation from the contract, the two integrator modes and the log.

use dyncomp_math::{inverse, mat_mul, mat_vec, transpose, Mat3, Vec3, ZERO3};

use crate::config::ScenarioConfig;
use crate::kernels::{osculating_elements, w_inertial_from_lvlh_rate};
use crate::model::{
    split, Drag, DragDensity, EarthMode, Env, Held, MetSettings, Model, Profiler, State,
};
use crate::{ModelProfile, RunOutput, RunStats, SimError};
use dyncomp_atmos::MET_TOP_ALTITUDE_M;
use dyncomp_dynamics::{
    quat_from_transform, quat_normalize, quat_to_transform, rk4_step, Dop853, Dop853Settings,
};
use dyncomp_ephem::De405;
use dyncomp_frames::{
    check_ellipsoid, euler_to_matrix, geodetic_from_ecef, lvlh_from_rv, matrix_to_euler,
    EulerSequence, NutationFit, ParityEarthOrientation,
};
use dyncomp_gravity::SphericalHarmonics;
use dyncomp_time::TimeModel;
use std::cell::Cell;

/// Column store of the log, in insertion order.
#[derive(Default)]
struct Log {
    cols: Vec<(String, Vec<f64>)>,
    row: usize,
    k: usize,
}

impl Log {
    fn start_row(&mut self) {
        self.k = 0;
    }
    /// Append `x` to the next column; the name is formed only for the first row.
    fn put_fmt(&mut self, name: impl FnOnce() -> String, x: f64) {
        if self.row == 0 {
            self.cols.push((name(), Vec::new()));
        }
        self.cols[self.k].1.push(x);
        self.k += 1;
    }
    fn put(&mut self, name: &str, x: f64) {
        debug_assert!(self.row == 0 || self.cols[self.k].0 == name);
        self.put_fmt(|| name.to_string(), x);
    }
    fn put3(&mut self, prefix: &str, suffix: &str, v: Vec3) {
        for (i, c) in ["x", "y", "z"].iter().enumerate() {
            self.put_fmt(|| format!("{prefix}_{c}{suffix}"), v[i]);
        }
    }
    fn put_mat(&mut self, prefix: &str, m: &Mat3) {
        for i in 0..3 {
            for j in 0..3 {
                self.put_fmt(|| format!("{prefix}_{i}{j}"), m[i][j]);
            }
        }
    }
    fn end_row(&mut self) {
        self.row += 1;
    }
}

/// x > 0 and finite.
fn positive(x: f64) -> bool {
    x > 0.0 && x.is_finite()
}

fn invalid(cfg: &ScenarioConfig, key: &str, reason: impl Into<String>) -> SimError {
    SimError::InvalidConfig {
        scenario: cfg.id.clone(),
        key: key.to_string(),
        reason: reason.into(),
    }
}

fn seq(cfg: &ScenarioConfig, key: &str, name: &str) -> Result<EulerSequence, SimError> {
    EulerSequence::from_name(name).map_err(|e| {
        invalid(cfg, key, format!("{e}; use yaw_pitch_roll, roll_pitch_yaw or pitch_yaw_roll (or another JEOD sequence name)"))
    })
}

/// Everything the loop needs, resolved from the contract.
struct Setup {
    model: Model,
    y0: State,
    wrenches: Vec<crate::config::Wrench>,
    seq_lvlh: EulerSequence,
    seq_j2000: EulerSequence,
    n_log: usize,
    r_eq_m: f64,
    flattening_inv: f64,
    /// First log time and highest geodetic altitude at which a logged-only MET density was
    /// extrapolated above the model's top.
    met_extrapolated: Option<(f64, f64)>,
    /// Time spent in log rows [s] (profiled runs only).
    log_s: f64,
}

/// Initial J2000->body matrix and inertial body rate of the contract (SCENARIOS.md 10.3, 10.4).
pub(crate) fn initial_attitude(cfg: &ScenarioConfig) -> Result<(Mat3, Vec3), SimError> {
    let is = &cfg.initial_state;
    let (r, v) = (is.r_j2000_m, is.v_j2000_mps);
    let s = seq(
        cfg,
        "initial_state.attitude_sequence",
        &is.attitude_sequence,
    )?;
    let t_ref_body = euler_to_matrix(s, is.attitude_angles_rad);
    let t_j2000_body = match is.attitude_reference.as_str() {
        "lvlh" => mat_mul(&t_ref_body, &lvlh_from_rv(r, v)),
        "j2000" => t_ref_body,
        other => {
            return Err(invalid(
                cfg,
                "initial_state.attitude_reference",
                format!("{other:?}: use \"lvlh\" or \"j2000\""),
            ))
        }
    };
    let w = match is.rate_reference.as_str() {
        "lvlh" => {
            // Body rate wrt LVLH plus the LVLH rate [0, -|h|/r^2, 0] brought into body axes.
            let t_lvlh_body = mat_mul(&t_j2000_body, &transpose(&lvlh_from_rv(r, v)));
            w_inertial_from_lvlh_rate(&t_lvlh_body, is.rate_body_radps, r, v)
        }
        "j2000" => is.rate_body_radps,
        other => {
            return Err(invalid(
                cfg,
                "initial_state.rate_reference",
                format!("{other:?}: use \"lvlh\" or \"j2000\""),
            ))
        }
    };
    Ok((t_j2000_body, w))
}

fn setup(cfg: &ScenarioConfig) -> Result<Setup, SimError> {
    let env = build_env(cfg)?;
    if cfg.gravity_gradient_torque && !cfg.gravity.gradient {
        return Err(invalid(
            cfg,
            "gravity.gradient",
            "the gravity-gradient torque needs the Earth gradient: set gravity.gradient = true",
        ));
    }
    if !positive(cfg.gravity.mu_earth_m3ps2) {
        return Err(invalid(cfg, "gravity.mu_earth_m3ps2", "must be positive"));
    }
    if !matches!(cfg.atmosphere.model.as_str(), "met2" | "none") {
        return Err(invalid(
            cfg,
            "atmosphere.model",
            format!("{:?}: use \"met2\" or \"none\"", cfg.atmosphere.model),
        ));
    }
    let drag = if cfg.drag.enabled {
        let density = match cfg.drag.constant_density_kgpm3 {
            Some(rho) => DragDensity::Constant(rho),
            None if cfg.atmosphere.model != "met2" => {
                return Err(invalid(
                    cfg,
                    "drag.constant_density_kgpm3",
                    "drag needs a constant density or atmosphere.model = \"met2\"",
                ))
            }
            None if cfg.integrator.method == "rk4_parity" => DragDensity::MetHeld,
            None => DragDensity::MetEachEval,
        };
        Some(Drag {
            density,
            cd: cfg.drag.cd,
            area_m2: cfg.drag.area_m2,
            wind_omega_radps: cfg.drag.wind_omega_radps,
        })
    } else {
        None
    };
    let m = &cfg.mass;
    if !positive(m.mass_kg) {
        return Err(invalid(cfg, "mass.mass_kg", "must be positive"));
    }
    let inertia_inv = inverse(&m.inertia_body_kgm2)
        .ok_or_else(|| invalid(cfg, "mass.inertia_body_kgm2", "singular inertia tensor"))?;
    let dt_log = cfg.log_interval_s;
    if !positive(dt_log) || !(positive(cfg.duration_s) || cfg.duration_s == 0.0) {
        return Err(invalid(
            cfg,
            "log_interval_s",
            "log interval must be positive and duration non-negative",
        ));
    }
    let n_log = (cfg.duration_s / dt_log).round() as usize;
    if (n_log as f64 * dt_log - cfg.duration_s).abs() > 1e-9 * cfg.duration_s.max(1.0) {
        return Err(invalid(
            cfg,
            "duration_s",
            "must be a whole number of log intervals",
        ));
    }
    let (t0, w0) = initial_attitude(cfg)?;
    let q0 = quat_from_transform(&t0);
    let (r, v) = (cfg.initial_state.r_j2000_m, cfg.initial_state.v_j2000_mps);
    let y0 = [
        r[0], r[1], r[2], v[0], v[1], v[2], q0[0], q0[1], q0[2], q0[3], w0[0], w0[1], w0[2],
    ];
    Ok(Setup {
        model: Model {
            env,
            third_body_direct: cfg.integrator.method == "rk4_parity",
            failure: None,
            mu_earth: cfg.gravity.mu_earth_m3ps2,
            mass_kg: m.mass_kg,
            inertia: m.inertia_body_kgm2,
            inertia_inv,
            t_struct_to_body: m.t_struct_to_body,
            rotation: cfg.rotation,
            gg_torque: cfg.gravity_gradient_torque,
            drag,
            evaluations: 0,
        },
        y0,
        wrenches: cfg.wrenches.clone(),
        seq_lvlh: seq(cfg, "euler_sequences.lvlh", &cfg.euler_sequences.lvlh)?,
        seq_j2000: seq(cfg, "euler_sequences.j2000", &cfg.euler_sequences.j2000)?,
        n_log,
        r_eq_m: cfg.earth.r_eq_m,
        flattening_inv: cfg.earth.flattening_inv,
        met_extrapolated: None,
        log_s: 0.0,
    })
}

/// Time model, Earth orientation, gravity field and ephemeris of the contract.
fn build_env(cfg: &ScenarioConfig) -> Result<Env, SimError> {
    let tc = &cfg.time;
    let time = TimeModel::try_new(
        tc.epoch_utc_ymdhm,
        tc.epoch_utc_sec,
        tc.tai_minus_utc_s,
        tc.ut1_minus_tai_s,
        tc.tt_minus_tai_s,
    )
    .map_err(|e| invalid(cfg, "time", e.to_string()))?;
    let polar = cfg.earth.polar_motion_rad;
    let earth = if cfg.integrator.method == "rk4_parity" {
        EarthMode::Parity(ParityEarthOrientation::new(time.jd_tt(0.0), polar))
    } else {
        // The fit covers the run plus a margin (stage times never leave it; outside it the
        // exact series is used).
        let span_days = cfg.duration_s.max(0.0) / 86400.0 + 0.01;
        EarthMode::Exact(NutationFit::new(time.jd_tt(0.0), span_days))
    };
    check_ellipsoid(cfg.earth.r_eq_m, cfg.earth.flattening_inv)
        .map_err(|e| invalid(cfg, "earth.flattening_inv", e.to_string()))?;
    let field = match &cfg.gravity.field {
        None => None,
        Some(fc) => {
            let gf = crate::cache::gravity_field(&fc.path).map_err(|e| SimError::Data {
                path: fc.path.clone(),
                reason: e.to_string(),
            })?;
            let rel = |a: f64, b: f64| ((a - b) / b).abs();
            if rel(gf.mu_m3ps2, cfg.gravity.mu_earth_m3ps2) > 1e-12
                || rel(gf.r_ref_m, cfg.gravity.r_ref_m) > 1e-12
            {
                return Err(invalid(cfg, "gravity.mu_earth_m3ps2", format!(
                    "field {} has mu {} m^3/s^2 and radius {} m; the scenario says {} and {}: they must agree",
                    fc.name, gf.mu_m3ps2, gf.r_ref_m, cfg.gravity.mu_earth_m3ps2, cfg.gravity.r_ref_m)));
            }
            Some(
                SphericalHarmonics::new(&gf, fc.degree, fc.order).map_err(|e| match e {
                    // the file lacks a coefficient the truncation uses: bad data, not a setting
                    dyncomp_gravity::GravityError::Missing { .. } => SimError::Data {
                        path: fc.path.clone(),
                        reason: e.to_string(),
                    },
                    _ => invalid(cfg, "gravity.field.degree", e.to_string()),
                })?,
            )
        }
    };
    let need_ephem = cfg.gravity.sun.enabled || cfg.gravity.moon.enabled;
    let ephem = match &cfg.ephemeris_dir {
        // Only the records covering the run (with a day of margin for stages past the end):
        // bit-identical to the whole file, and ~0.1 ms instead of tens of ms to load.
        Some(dir) => Some(
            De405::from_dir_span(
                dir,
                time.jd_tt(0.0).jd() - 1.0,
                time.jd_tt(cfg.duration_s).jd() + 1.0,
            )
            .map_err(|e| SimError::Data {
                path: dir.clone(),
                reason: e.to_string(),
            })?,
        ),
        None if need_ephem => {
            return Err(invalid(
                cfg,
                "ephemeris_dir",
                "Sun or Moon gravity is on but no DE405 directory is given",
            ))
        }
        None => None,
    };
    let env = Env {
        time,
        earth,
        polar,
        field,
        ephem,
        mu_sun: cfg.gravity.sun.enabled.then_some(cfg.gravity.sun.mu_m3ps2),
        mu_moon: cfg
            .gravity
            .moon
            .enabled
            .then_some(cfg.gravity.moon.mu_m3ps2),
        met: (cfg.atmosphere.model == "met2").then_some(MetSettings {
            f107: cfg.atmosphere.f107,
            f107_avg: cfg.atmosphere.f107_avg,
            ap: cfg.atmosphere.ap,
        }),
        r_eq_m: cfg.earth.r_eq_m,
        flattening_inv: cfg.earth.flattening_inv,
        prof: Profiler::default(),
        t_ecef_cache: Cell::new(None),
        np_cache: Cell::new(None),
        sun_moon_cache: Cell::new(None),
    };
    if env.ephem.is_some() {
        for t in [0.0, cfg.duration_s] {
            env.sun_moon(t).map_err(|e| invalid(cfg, "time", e))?;
        }
    }
    Ok(env)
}

/// The held quantities for a step (or segment) starting at `t` from state `y`: wrenches
/// active on [t_on, t_off) and the drag density (constant, or MET at `t` in parity mode).
fn held_at(cfg: &ScenarioConfig, s: &Setup, t: f64, y: &State) -> Result<Held, SimError> {
    let mut h = Held {
        f_wrench_struct: ZERO3,
        tau_wrench_struct: ZERO3,
        rho_drag: 0.0,
        wind_j2000: None,
        met_rho_temp: None,
    };
    for w in &s.wrenches {
        if w.t_on_s <= t && t < w.t_off_s {
            for i in 0..3 {
                h.f_wrench_struct[i] += w.force_struct_n[i];
                h.tau_wrench_struct[i] += w.torque_struct_nm[i];
            }
        }
    }
    match s.model.drag.map(|d| d.density) {
        Some(DragDensity::Constant(rho)) => h.rho_drag = rho,
        Some(DragDensity::MetHeld) => {
            let m =
                s.model
                    .env
                    .met_at(t, [y[0], y[1], y[2]])
                    .map_err(|e| SimError::Integration {
                        scenario: cfg.id.clone(),
                        t_s: t,
                        reason: e,
                    })?;
            h.rho_drag = m.density_kgpm3;
            h.met_rho_temp = Some((m.density_kgpm3, m.temperature_k));
        }
        _ => {}
    }
    // JEOD computes the wind with the density, once per step (SCENARIOS.md sec. 7).
    if let (Some(d), EarthMode::Parity(_)) = (s.model.drag, &s.model.env.earth) {
        h.wind_j2000 = Some([-d.wind_omega_radps * y[1], d.wind_omega_radps * y[0], 0.0]);
    }
    Ok(h)
}

/// One log row from the state at `t` (accelerations: the value the step starting at `t` uses).
fn log_row(
    cfg: &ScenarioConfig,
    s: &mut Setup,
    log: &mut Log,
    t: f64,
    y: &State,
) -> Result<(), SimError> {
    let t0 = s.model.env.prof.start();
    let res = log_row_untimed(cfg, s, log, t, y);
    if let Some(t0) = t0 {
        s.log_s += t0.elapsed().as_secs_f64();
    }
    res
}

fn log_row_untimed(
    cfg: &ScenarioConfig,
    s: &mut Setup,
    log: &mut Log,
    t: f64,
    y: &State,
) -> Result<(), SimError> {
    let held = held_at(cfg, s, t, y)?;
    let evals = s.model.evaluations;
    let (_, aux) = s.model.eval(t, y, &held);
    s.model.evaluations = evals; // logging evaluations are not integration work
    let (r, v, q, w) = split(y);
    let t_j2000_body = quat_to_transform(q);
    let t_lvlh_body = mat_mul(&t_j2000_body, &transpose(&lvlh_from_rv(r, v)));
    let el = osculating_elements(s.model.mu_earth, r, v);
    log.start_row();
    log.put("t_s", t);
    log.put3("r_j2000", "_m", r);
    log.put3("v_j2000", "_mps", v);
    log.put3("a_j2000", "_mps2", aux.a_total_j2000);
    log.put3("a_nongrav_j2000", "_mps2", aux.a_nongrav_j2000);
    for (name, x) in ["sma_m", "ecc", "inc_rad", "raan_rad", "argp_rad", "ta_rad"]
        .iter()
        .zip(el)
    {
        log.put(name, x);
    }
    for (c, x) in ["s", "x", "y", "z"].iter().zip(q) {
        log.put_fmt(|| format!("q_j2000_body_{c}"), x);
    }
    log.put_mat("T_j2000_body", &t_j2000_body);
    let e_lvlh = matrix_to_euler(s.seq_lvlh, &t_lvlh_body);
    let e_j2000 = matrix_to_euler(s.seq_j2000, &t_j2000_body);
    for i in 0..3 {
        log.put_fmt(|| format!("euler_lvlh_{}_rad", i + 1), e_lvlh[i]);
    }
    for i in 0..3 {
        log.put_fmt(|| format!("euler_j2000_{}_rad", i + 1), e_j2000[i]);
    }
    log.put3("w_body", "_radps", w);
    log.put3("wdot_body", "_radps2", aux.wdot_body);
    log.put3("a_grav_earth_j2000", "_mps2", aux.a_grav_earth_j2000);
    log.put3("a_grav_3body_j2000", "_mps2", aux.a_grav_3body_j2000);
    log.put3("f_aero_struct", "_N", aux.f_aero_struct);
    log.put3("tau_aero_struct", "_Nm", ZERO3);
    log.put3("f_ext_struct", "_N", aux.f_ext_struct);
    log.put3("tau_ext_struct", "_Nm", aux.tau_ext_struct);
    log.put3("tau_gg_struct", "_Nm", aux.tau_gg_struct);
    let eo = s.model.env.orientation(t);
    let r_ecef = mat_vec(&eo.t_j2000_to_ecef, r);
    log.put3("r_ecef", "_m", r_ecef);
    let (lat, lon, alt) = geodetic_from_ecef(r_ecef, s.r_eq_m, s.flattening_inv);
    log.put("alt_geodetic_m", alt);
    log.put("lat_geodetic_rad", lat);
    log.put("lon_rad", lon);
    log.put_mat("P", &eo.p);
    log.put_mat("N", &eo.n);
    log.put_mat("R", &eo.r);
    log.put_mat("T_j2000_to_ecef", &eo.t_j2000_to_ecef);
    log.put("dpsi_rad", eo.dpsi);
    log.put("deps_rad", eo.deps);
    log.put("eqeq_rad", eo.eqeq);
    log.put("gast_rad", eo.gast);
    if let Ok(Some(sm)) = s.model.env.sun_moon(t) {
        log.put3("r_sun_j2000", "_m", sm.r_sun);
        log.put3("r_moon_j2000", "_m", sm.r_moon);
    }
    if s.model.env.met.is_some() {
        // The drag's MET at this (t, r) when the step start or the evaluation formed it.
        let (rho, temp) = match held.met_rho_temp.or(aux.met_rho_temp) {
            Some(rt) => rt,
            None => {
                let m = if s.model.drag.is_some() {
                    s.model.env.met_at(t, r)
                } else {
                    s.model.env.met_logged_only(t, r)
                }
                .map_err(|e| SimError::Integration {
                    scenario: cfg.id.clone(),
                    t_s: t,
                    reason: e,
                })?;
                (m.density_kgpm3, m.temperature_k)
            }
        };
        if alt > MET_TOP_ALTITUDE_M {
            let (t0, top) = s.met_extrapolated.unwrap_or((t, alt));
            s.met_extrapolated = Some((t0, top.max(alt)));
        }
        log.put("rho_kgpm3", rho);
        log.put("temp_K", temp);
    }
    if let Some(f) = s.model.failure.take() {
        return Err(SimError::Integration {
            scenario: cfg.id.clone(),
            t_s: t,
            reason: f,
        });
    }
    log.end_row();
    Ok(())
}

fn check_finite(cfg: &ScenarioConfig, t: f64, y: &State) -> Result<(), SimError> {
    if y.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(SimError::Integration {
            scenario: cfg.id.clone(),
            t_s: t,
            reason: "non-finite state".into(),
        })
    }
}

/// JEOD-parity fixed-step RK4: held quantities refreshed at the start of every step, wrench
/// switches applied before the step starting at that time, quaternion normalised after each step.
fn run_rk4(
    cfg: &ScenarioConfig,
    s: &mut Setup,
    log: &mut Log,
    stats: &mut RunStats,
) -> Result<(), SimError> {
    let dt = cfg.integrator.step_s;
    if !positive(dt) {
        return Err(invalid(cfg, "integrator.step_s", "must be positive"));
    }
    let per_log = (cfg.log_interval_s / dt).round() as usize;
    if per_log == 0 || (per_log as f64 * dt - cfg.log_interval_s).abs() > 1e-12 * cfg.log_interval_s
    {
        return Err(invalid(
            cfg,
            "integrator.step_s",
            "the log interval must be a whole number of steps",
        ));
    }
    for w in &cfg.wrenches {
        for (key, tw) in [("t_on_s", w.t_on_s), ("t_off_s", w.t_off_s)] {
            if ((tw / dt).round() * dt - tw).abs() > 1e-9 {
                return Err(invalid(
                    cfg,
                    &format!("wrenches[{}].{key}", w.name),
                    "rk4_parity needs switching times on the step grid",
                ));
            }
        }
    }
    let rnp_every = (cfg.earth.rnp_update_interval_s / dt).round() as usize;
    if rnp_every == 0 || (rnp_every as f64 * dt - cfg.earth.rnp_update_interval_s).abs() > 1e-9 {
        return Err(invalid(
            cfg,
            "earth.rnp_update_interval_s",
            "must be a positive whole number of steps",
        ));
    }
    let mut y = s.y0;
    log_row(cfg, s, log, 0.0, &y)?;
    let total = s.n_log * per_log;
    for n in 0..total {
        let t = n as f64 * dt;
        let held = held_at(cfg, s, t, &y)?;
        let model = &mut s.model;
        let mut sys = |tt: f64, yy: &State| model.eval(tt, yy, &held).0;
        y = rk4_step(&mut sys, t, &y, dt);
        let qn = quat_normalize([y[6], y[7], y[8], y[9]]);
        y[6..10].copy_from_slice(&qn);
        stats.steps += 1;
        if let Some(f) = s.model.failure.take() {
            return Err(SimError::Integration {
                scenario: cfg.id.clone(),
                t_s: t,
                reason: f,
            });
        }
        // JEOD's 60-s low-rate job: P, N, EqEq refreshed at the start of the step (and before
        // the log row) at every multiple of the update interval.
        if (n + 1) % rnp_every == 0 {
            let t1 = (n + 1) as f64 * dt;
            if let EarthMode::Parity(p) = &mut s.model.env.earth {
                p.update_slow(s.model.env.time.jd_tt(t1));
            }
            s.model.env.clear_time_caches();
        }
        if (n + 1) % per_log == 0 {
            let tl = (n + 1) as f64 * dt;
            check_finite(cfg, tl, &y)?;
            log_row(cfg, s, log, tl, &y)?;
        }
    }
    Ok(())
}

/// Per-component absolute tolerances of DOP853 from the contract's `atol` (read as metres):
/// velocity scaled by 1e-3 1/s (orbital rate), quaternion by 1e-7 1/m (1 m at ~7000 km),
/// body rate by 1e-10 1/(m s).
fn dop853_atol(atol_m: f64) -> [f64; 13] {
    let mut a = [0.0; 13];
    for i in 0..3 {
        a[i] = atol_m;
        a[3 + i] = atol_m * 1e-3;
        a[10 + i] = atol_m * 1e-10;
    }
    for i in 6..10 {
        a[i] = atol_m * 1e-7;
    }
    a
}

/// Adaptive DOP853 restarted at every wrench switching time; a step lands on the next log time
/// when it covers at least 3/4 of the way there, other log times come from the dense output.
fn run_dop853(
    cfg: &ScenarioConfig,
    s: &mut Setup,
    log: &mut Log,
    stats: &mut RunStats,
) -> Result<(), SimError> {
    let ic = &cfg.integrator;
    if !positive(ic.rtol) || !positive(ic.atol) {
        return Err(invalid(
            cfg,
            "integrator.rtol",
            "dop853 needs positive rtol and atol",
        ));
    }
    let t_end = s.n_log as f64 * cfg.log_interval_s;
    let mut bounds: Vec<f64> = vec![0.0, t_end];
    for w in &cfg.wrenches {
        for tw in [w.t_on_s, w.t_off_s] {
            if tw > 0.0 && tw < t_end {
                bounds.push(tw);
            }
        }
    }
    bounds.sort_by(|a, b| a.partial_cmp(b).unwrap());
    bounds.dedup();
    if bounds.len() < 2 {
        bounds.push(t_end); // zero duration: one empty segment logs t = 0
    }
    let log_times: Vec<f64> = (0..=s.n_log)
        .map(|k| k as f64 * cfg.log_interval_s)
        .collect();
    let settings = Dop853Settings::<13> {
        rtol: ic.rtol,
        atol: ic.atol,
        h_init: ic.step_s.max(0.0),
        h_max: 0.0,
        max_steps: 50_000_000,
        atol_vec: Some(dop853_atol(ic.atol)),
    };
    let mut y = s.y0;
    let mut rows: Vec<(f64, State)> = Vec::with_capacity(log_times.len());
    for seg in bounds.windows(2) {
        let (a, b) = (seg[0], seg[1]);
        let last = b == t_end;
        let outs: Vec<f64> = log_times
            .iter()
            .copied()
            .filter(|&t| t >= a && (t < b || (last && t <= b)))
            .collect();
        let held = held_at(cfg, s, a, &y)?;
        let model = &mut s.model;
        let mut sys = |tt: f64, yy: &State| model.eval(tt, yy, &held).0;
        let fail = |e: dyncomp_dynamics::DynamicsError| SimError::Integration {
            scenario: cfg.id.clone(),
            t_s: a,
            reason: e.to_string(),
        };
        let mut next = 0;
        while next < outs.len() && outs[next] == a {
            rows.push((a, y));
            next += 1;
        }
        if a == b {
            continue; // zero duration: t = 0 logged, no step
        }
        let mut st = Dop853::new(&mut sys, a, &y, b, &settings).map_err(fail)?;
        while st.t() != b {
            // Land the step on the next log time when the proposed step covers at least 3/4 of
            // the distance to it (shortening wastes < 1/4 of a 12-evaluation step, less than the
            // 3 evaluations of the dense output); otherwise step freely and interpolate.
            let limit = match outs.get(next) {
                Some(&to) if (to - st.t()) >= 0.75 * st.h_next().abs() => to,
                _ => b,
            };
            st.step(&mut sys, limit).map_err(fail)?;
            while next < outs.len() && outs[next] <= st.t() {
                let to = outs[next];
                rows.push((to, st.dense_at(&mut sys, to).map_err(fail)?));
                next += 1;
            }
        }
        let st = st.stats();
        stats.steps += st.steps;
        stats.rejected_steps += st.rejected;
        y = st.y_end;
        let qn = quat_normalize([y[6], y[7], y[8], y[9]]);
        y[6..10].copy_from_slice(&qn);
    }
    for (t, mut yy) in rows {
        check_finite(cfg, t, &yy)?;
        let qn = quat_normalize([yy[6], yy[7], yy[8], yy[9]]);
        yy[6..10].copy_from_slice(&qn);
        log_row(cfg, s, log, t, &yy)?;
    }
    Ok(())
}

/// Run one resolved scenario.
pub fn run(cfg: &ScenarioConfig) -> Result<RunOutput, SimError> {
    run_profiled(cfg, false)
}

/// Run one resolved scenario; with `profile`, `stats.profile` holds per-model wall times and
/// call counts (the clock is read around every model call, ~25 ns each: a profiled run is a
/// little slower than [`run`], whose results it reproduces bit for bit).
pub fn run_profiled(cfg: &ScenarioConfig, profile: bool) -> Result<RunOutput, SimError> {
    let mut s = setup(cfg)?;
    s.model.env.prof.enabled = profile;
    let t_start = std::time::Instant::now();
    let mut log = Log::default();
    let mut stats = RunStats::default();
    match cfg.integrator.method.as_str() {
        "rk4_parity" => run_rk4(cfg, &mut s, &mut log, &mut stats)?,
        "dop853" => run_dop853(cfg, &mut s, &mut log, &mut stats)?,
        other => {
            return Err(invalid(
                cfg,
                "integrator.method",
                format!("{other:?}: use \"rk4_parity\" or \"dop853\""),
            ))
        }
    }
    stats.derivative_evaluations = s.model.evaluations;
    if profile {
        let total_s = t_start.elapsed().as_secs_f64();
        let (sec, calls) = (s.model.env.prof.seconds.get(), s.model.env.prof.calls.get());
        stats.profile = Some(ModelProfile {
            total_s,
            gravity_s: sec[0],
            ephemeris_s: sec[1],
            atmosphere_s: sec[2],
            earth_orientation_s: sec[3],
            rest_s: total_s - sec.iter().sum::<f64>(),
            log_s: s.log_s,
            gravity_calls: calls[0],
            ephemeris_calls: calls[1],
            atmosphere_calls: calls[2],
            earth_orientation_calls: calls[3],
        });
    }
    let constants = constants(cfg);
    let mut models = describe_models(cfg);
    if let Some((t0, top)) = s.met_extrapolated {
        models.push((
            "atmosphere.extrapolated".into(),
            format!(
                "logged MET density and temperature are extrapolations above the model's \
                 2500 km top from t = {t0} s on (highest altitude {:.0} km); drag is off",
                top / 1000.0
            ),
        ));
    }
    Ok(RunOutput {
        columns: log.cols,
        constants_start: constants.clone(),
        constants_end: constants,
        models,
        stats,
    })
}

/// A data file as the log metadata names it: its provenance when the caller gave one, else
/// its file name (never the machine path, so two machines' logs agree).
fn file_label<'a>(provenance: &'a str, path: &'a str) -> &'a str {
    if !provenance.is_empty() {
        return provenance;
    }
    std::path::Path::new(path)
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or(path)
}

/// What the run used, for the log metadata.
fn describe_models(cfg: &ScenarioConfig) -> Vec<(String, String)> {
    let parity = cfg.integrator.method == "rk4_parity";
    let mut m: Vec<(String, String)> = Vec::new();
    let mut put = |k: &str, v: String| m.push((k.to_string(), v));
    put("gravity_earth", match &cfg.gravity.field {
        None => format!("point mass, mu = {:e} m^3/s^2", cfg.gravity.mu_earth_m3ps2),
        Some(f) => format!("{} {}x{} spherical harmonics ({}), mu = {:e} m^3/s^2, r_ref = {} m, Earth-fixed frame of earth_orientation",
            f.name, f.degree, f.order, file_label(&f.provenance, &f.path), cfg.gravity.mu_earth_m3ps2, cfg.gravity.r_ref_m),
    });
    let tb = if parity {
        "direct minus indirect (JEOD original method)"
    } else {
        "Battin f(q) form"
    };
    for (name, b) in [("sun", &cfg.gravity.sun), ("moon", &cfg.gravity.moon)] {
        put(
            &format!("third_body_{name}"),
            if b.enabled {
                format!(
                    "point mass mu = {:e} m^3/s^2, DE405 at TT, {tb}",
                    b.mu_m3ps2
                )
            } else {
                "off".into()
            },
        );
    }
    put(
        "ephemeris",
        match &cfg.ephemeris_dir {
            Some(d) => format!(
                "DE405 ({}), geocentric Sun and Moon at TT",
                file_label(&cfg.ephemeris_provenance, d)
            ),
            None => "none".into(),
        },
    );
    put(
        "earth_orientation",
        if parity {
            format!("IAU-76/80 FK5, P N EqEq refreshed every {} s and at t = 0, GAST (JEOD GMST) at every evaluation; polar motion {:?}", cfg.earth.rnp_update_interval_s, cfg.earth.polar_motion_rad)
        } else {
            format!(
                "IAU-76/80 FK5 exact at every evaluation; polar motion {:?}",
                cfg.earth.polar_motion_rad
            )
        },
    );
    put(
        "integrator",
        if parity {
            format!(
                "rk4_parity: classical RK4, fixed step {} s, quaternion normalised after each step",
                cfg.integrator.step_s
            )
        } else {
            format!("dop853: rtol {:e}, atol {:e} m (v x1e-3/s, q x1e-7/m, w x1e-10/(m s)), steps landing on log times (dense output where a step would shrink by more than 1/4), restarted at every wrench switch", cfg.integrator.rtol, cfg.integrator.atol)
        },
    );
    put(
        "rotation",
        if cfg.rotation {
            "propagated (Euler equations, left quaternion)".into()
        } else {
            "held at the initial attitude".into()
        },
    );
    put(
        "gravity_gradient_torque",
        if cfg.gravity_gradient_torque {
            "point-mass Earth gradient (JEOD gradient degree 0), body inertia".into()
        } else {
            "off".into()
        },
    );
    put(
        "drag",
        if cfg.drag.enabled {
            format!("F = -1/2 rho |v_rel|^2 Cd A v_rel_hat, Cd {}, A {} m^2, rho {} kg/m^3, wind omega {} rad/s about J2000 Z", cfg.drag.cd, cfg.drag.area_m2, cfg.drag.constant_density_kgpm3.map_or("MET".to_string(), |r| format!("constant {r}")), cfg.drag.wind_omega_radps)
        } else {
            "off".into()
        },
    );
    put(
        "wrenches",
        format!(
            "{} scheduled (structural frame, force through CM), active on [t_on, t_off)",
            cfg.wrenches.len()
        ),
    );
    put(
        "atmosphere",
        if cfg.atmosphere.model == "met2" {
            format!("MET V2.0 (JEOD flavour), F10.7 {} avg {} Ap {}, geodetic inputs, UTC date; logged every row; drag density {}", cfg.atmosphere.f107, cfg.atmosphere.f107_avg, cfg.atmosphere.ap, if cfg.integrator.method == "rk4_parity" { "at step start, held over the stages" } else { "at every evaluation" })
        } else {
            "none".into()
        },
    );
    put("log_accelerations", "a_*, wdot, forces and torques at a log time t are those of the step starting at t (force active on [t, t + dt))".into());
    m
}

/// The constants of test case 1 from the models in use.
fn constants(cfg: &ScenarioConfig) -> Vec<(String, f64)> {
    let f = 1.0 / cfg.earth.flattening_inv;
    vec![
        ("mu_earth_m3ps2".into(), cfg.gravity.mu_earth_m3ps2),
        ("r_eq_earth_m".into(), cfg.earth.r_eq_m),
        ("flattening_inv_earth".into(), cfg.earth.flattening_inv),
        ("r_pol_earth_m".into(), cfg.earth.r_eq_m * (1.0 - f)),
        ("e2_earth".into(), f * (2.0 - f)),
        ("omega_earth_radps".into(), cfg.earth.omega_radps),
        ("mu_sun_m3ps2".into(), cfg.gravity.sun.mu_m3ps2),
        ("mu_moon_m3ps2".into(), cfg.gravity.moon.mu_m3ps2),
        ("r_ref_gravity_m".into(), cfg.gravity.r_ref_m),
    ]
}
