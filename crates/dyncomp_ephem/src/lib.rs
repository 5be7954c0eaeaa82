//! DE405 Chebyshev ephemeris evaluation (Sun and Moon, geocentric).
//!
//! Data: the coefficient files of the PyPI package `de405` (one `.npy` file per body, in the
//! layout of the old `jplephem.Ephemeris`): `jpl-<body>.npy` holds an array
//! `[n_sets, 3, n_coeffs]` of Chebyshev coefficients in km, one set per granule
//! ("sub-interval") of `(jomega - jalpha) / n_sets` days, consecutive from JD `jalpha`;
//! `constants.npy` holds the header constants (`EMRAT`, `AU`, `jalpha`, `jomega`, ...)
//! as (name, value) records. Sun and Earth-Moon barycentre are barycentric, the Moon is
//! geocentric (Standish 1998, JPL IOM 312.F-98-048, "JPL Planetary and Lunar Ephemerides,
//! DE405/LE405"). Axes are the ICRF (the DE405 frame, aligned to J2000 within its accuracy).
//!
//! Time argument: JEOD evaluates DE405 with TT as its time argument (no TDB correction;
//! SCENARIOS.md sec. 1), so the dates here are named `jd_tt`.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use dyncomp_math::Vec3;

pub mod interp;
pub mod npy;
pub use interp::{SunMoonInterp, SUN_MOON_NODES};

/// Seconds per day (the DE405 time unit is the day of 86400 s).
pub const SECONDS_PER_DAY: f64 = 86400.0;
/// Metres per kilometre (the DE405 length unit is the km).
pub const M_PER_KM: f64 = 1000.0;
/// Largest number of Chebyshev coefficients per component accepted from a file.
pub const MAX_COEFFS: usize = 64;

/// Errors of the ephemeris crate.
#[derive(Debug, thiserror::Error)]
pub enum EphemError {
    #[error(
        "cannot read DE405 file {path}: {source} (the ephemeris directory must be the installed \
         `de405` Python package folder, e.g. `python -c \"import de405,os; \
         print(os.path.dirname(de405.__file__))\"`)"
    )]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("DE405 file {path} is not usable: {reason}")]
    Format { path: PathBuf, reason: String },
    #[error("DE405 constants file {path} lacks the constant '{name}'")]
    MissingConstant { path: PathBuf, name: String },
    #[error(
        "Julian date (TT) {jd} is outside the span of the DE405 data loaded: JD {start} to {end} \
         (the package files cover 1599-12-09 to 2201-02-20; a span loaded with \
         De405::from_dir_span covers only the requested dates, widen it or use De405::from_dir)"
    )]
    OutOfRange { jd: f64, start: f64, end: f64 },
}

/// Geocentric Sun and Moon states, ICRF/J2000 axes, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SunMoon {
    pub r_sun_m: Vec3,
    pub v_sun_mps: Vec3,
    pub r_moon_m: Vec3,
    pub v_moon_mps: Vec3,
}

/// The bodies this crate loads, with the state each file stores.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum De405Body {
    /// Sun, solar-system-barycentric.
    Sun,
    /// Moon, geocentric.
    Moon,
    /// Earth-Moon barycentre, solar-system-barycentric.
    EarthMoon,
}

impl De405Body {
    /// File name of the body's coefficients in the `de405` package.
    pub fn file_name(self) -> &'static str {
        match self {
            De405Body::Sun => "jpl-sun.npy",
            De405Body::Moon => "jpl-moon.npy",
            De405Body::EarthMoon => "jpl-earthmoon.npy",
        }
    }
}

/// Value and derivative d/dt of the Chebyshev series sum_k c_k T_k(t), by Clenshaw's
/// recurrence (Clenshaw 1955, Math. Tables Aids Comput. 9, 118) and its term-by-term
/// derivative.
#[inline]
pub fn chebyshev_value_and_derivative(c: &[f64], t: f64) -> (f64, f64) {
    let (c0, rest, df) = chebyshev_parts(c, t);
    (c0 + rest, df)
}

/// Clenshaw's recurrence split as (c_0, sum_{k>=1} c_k T_k(t), d/dt of the series), so that
/// the caller can add the dominant constant term without rounding (Clenshaw 1955).
#[inline]
fn chebyshev_parts(c: &[f64], t: f64) -> (f64, f64, f64) {
    let n = c.len();
    if n == 0 {
        return (0.0, 0.0, 0.0);
    }
    let two_t = 2.0 * t;
    // b_k = c_k + 2 t b_{k+1} - b_{k+2};  d_k = b_k' = 2 b_{k+1} + 2 t d_{k+1} - d_{k+2}.
    let (mut b1, mut b2, mut d1, mut d2) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in (1..n).rev() {
        let d0 = 2.0 * b1 + two_t * d1 - d2;
        let b0 = c[k] + two_t * b1 - b2;
        b2 = b1;
        b1 = b0;
        d2 = d1;
        d1 = d0;
    }
    // f = c_0 + t b_1 - b_2;  f' = b_1 + t d_1 - d_2.
    (c[0], t * b1 - b2, b1 + t * d1 - d2)
}

/// Clenshaw's value recurrence alone, split as (c_0, sum_{k>=1} c_k T_k(t)) (Clenshaw 1955);
/// the same operations as the value part of [`chebyshev_parts`], so the same bits.
#[inline]
fn chebyshev_value_parts(c: &[f64], t: f64) -> (f64, f64) {
    let n = c.len();
    if n == 0 {
        return (0.0, 0.0);
    }
    let two_t = 2.0 * t;
    let (mut b1, mut b2) = (0.0f64, 0.0f64);
    for k in (1..n).rev() {
        let b0 = c[k] + two_t * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    (c[0], t * b1 - b2)
}

/// Error-free sum: (s, e) with s = fl(a + b) and s + e = a + b exactly (Knuth, TAOCP 2,
/// sec. 4.2.2, Theorem B).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Error-free product without FMA: (p, e) with p = fl(a b) and p + e = a b exactly
/// (Dekker 1971, Numer. Math. 18, 224, mul12 with Veltkamp splitting).
#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    #[inline]
    fn split(x: f64) -> (f64, f64) {
        let c = 134_217_729.0 * x; // 2^27 + 1
        let hi = c - (c - x);
        (hi, x - hi)
    }
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// Double-double (hi, lo) in km to metres, rounded once.
#[inline]
fn km_dd_to_m(hi: f64, lo: f64) -> f64 {
    let (p, e) = two_prod(hi, M_PER_KM);
    p + (e + lo * M_PER_KM)
}

/// Chebyshev coefficients of granules `first_set ..` of one body: `[n][3][n_coeffs]`,
/// C order, km. Shared, so that cloning a [`De405`] is cheap.
#[derive(Debug, Clone)]
struct ChebBody {
    coeffs: Arc<[f64]>,
    /// Number of granules in the file (the whole span).
    n_sets: usize,
    /// Index in the file of the first granule held.
    first_set: usize,
    /// Number of granules held.
    n_held: usize,
    n_coeffs: usize,
    days_per_set: f64,
}

impl ChebBody {
    /// Load the granules covering `[x_lo, x_hi]` days after the file's start (all of them
    /// when `None`); `span_days` is the file's whole span.
    fn load(
        dir: &Path,
        body: De405Body,
        span_days: f64,
        window_days: Option<(f64, f64)>,
    ) -> Result<Self, EphemError> {
        let path = dir.join(body.file_name());
        let bad = |reason: String| EphemError::Format {
            path: path.clone(),
            reason,
        };
        let check_shape = |shape: &[usize]| {
            if shape.len() != 3 || shape[1] != 3 || shape[0] == 0 || shape[2] == 0 {
                Err(bad(format!(
                    "expected coefficients of shape (n_sets, 3, n_coeffs), found {shape:?}"
                )))
            } else {
                Ok(())
            }
        };
        let (a, n_sets, first_set) = match window_days {
            None => {
                let a = npy::read_f64_array(&path)?;
                check_shape(&a.shape)?;
                let n = a.shape[0];
                (a, n, 0)
            }
            Some((x_lo, x_hi)) => {
                let shape = npy::read_f64_shape(&path)?;
                check_shape(&shape)?;
                let n_sets = shape[0];
                let dps = span_days / n_sets as f64;
                // The granules whose index `state_km` computes for x in [x_lo, x_hi].
                let row = |x: f64| ((x / dps).floor().max(0.0) as usize).min(n_sets - 1);
                let (first, last) = (row(x_lo), row(x_hi));
                let (a, _) = npy::read_f64_rows(&path, first, last - first + 1)?;
                (a, n_sets, first)
            }
        };
        let n_coeffs = a.shape[2];
        if n_coeffs > MAX_COEFFS {
            return Err(bad(format!(
                "{n_coeffs} coefficients per component exceeds the supported {MAX_COEFFS}"
            )));
        }
        if let Some(i) = a.data.iter().position(|x| !x.is_finite()) {
            return Err(bad(format!("non-finite coefficient at flat index {i}")));
        }
        let days_per_set = span_days / n_sets as f64;
        // DE405 granules are whole numbers of days (32-day records split into 1..8 parts).
        if days_per_set.fract() != 0.0 {
            return Err(bad(format!(
                "{n_sets} sets do not divide the {span_days}-day span into whole days"
            )));
        }
        Ok(ChebBody {
            n_held: a.shape[0],
            coeffs: a.data.into(),
            n_sets,
            first_set,
            n_coeffs,
            days_per_set,
        })
    }

    /// Days after the file's start covered by the granules held: [lo, hi].
    fn held_days(&self) -> (f64, f64) {
        (
            self.first_set as f64 * self.days_per_set,
            (self.first_set + self.n_held) as f64 * self.days_per_set,
        )
    }

    /// Granule index (among those held) of the date `x_days`, and the normalised time in it
    /// (see [`ChebBody::state_km`]).
    #[inline]
    fn granule(&self, d_days: f64, lo_days: f64, x_days: f64) -> (usize, f64) {
        let mut idx = (x_days / self.days_per_set).floor() as usize;
        if idx >= self.n_sets {
            // x == span exactly: the end of the last granule.
            idx = self.n_sets - 1;
        }
        // Exact: d and idx*days are multiples of ulp(d) and their difference is small.
        let offset = (d_days - idx as f64 * self.days_per_set) + lo_days;
        // Normalised time on the granule, t in [-1, 1].
        let t = 2.0 * offset / self.days_per_set - 1.0;
        // The caller's span check keeps idx among the granules held; clamp regardless.
        let local = idx
            .saturating_sub(self.first_set)
            .min(self.n_held.saturating_sub(1));
        (local, t)
    }

    /// Position [km] as a double-double (hi, lo) at `d + lo` days after the start of the
    /// span (as [`ChebBody::state_km`], without the velocity: Clenshaw's value recurrence
    /// only, bit-identical positions).
    #[inline]
    fn position_km(&self, d_days: f64, lo_days: f64, x_days: f64) -> (Vec3, Vec3) {
        let (local, t) = self.granule(d_days, lo_days, x_days);
        let base = local * 3 * self.n_coeffs;
        let mut r_hi = [0.0; 3];
        let mut r_lo = [0.0; 3];
        for axis in 0..3 {
            let s = base + axis * self.n_coeffs;
            let (c0, rest) = chebyshev_value_parts(&self.coeffs[s..s + self.n_coeffs], t);
            (r_hi[axis], r_lo[axis]) = two_sum(c0, rest);
        }
        (r_hi, r_lo)
    }

    /// Position [km] as a double-double (hi, lo) and velocity [km/day] at `d + lo` days
    /// after the start of the span, with `d + lo` in the span (checked by the caller).
    /// The granule is picked with the rounded sum `x = d + lo`; the offset into it is
    /// formed as `(d - start) + lo`, which keeps the time resolution of the small part
    /// (~1e-15 day) instead of that of `x`.
    #[inline]
    fn state_km(&self, d_days: f64, lo_days: f64, x_days: f64) -> (Vec3, Vec3, Vec3) {
        let (local, t) = self.granule(d_days, lo_days, x_days);
        let dt_dday = 2.0 / self.days_per_set;
        let base = local * 3 * self.n_coeffs;
        let mut r_hi = [0.0; 3];
        let mut r_lo = [0.0; 3];
        let mut v = [0.0; 3];
        for axis in 0..3 {
            let s = base + axis * self.n_coeffs;
            let (c0, rest, df) = chebyshev_parts(&self.coeffs[s..s + self.n_coeffs], t);
            (r_hi[axis], r_lo[axis]) = two_sum(c0, rest);
            v[axis] = df * dt_dday;
        }
        (r_hi, r_lo, v)
    }
}

/// The DE405 Sun, Moon and Earth-Moon-barycentre coefficients with the header constants.
/// Immutable after loading; `Clone` shares the coefficient arrays (`Send + Sync`).
#[derive(Debug, Clone)]
pub struct De405 {
    sun: ChebBody,
    moon: ChebBody,
    emb: ChebBody,
    jd_start: f64,
    jd_end: f64,
    emrat: f64,
    au_km: f64,
    /// 1 / (1 + EMRAT): the Moon's geocentric position times this is EMB minus Earth.
    earth_share: f64,
    /// Dates accepted, in days after `jd_start`: [lo, hi) (hi included when it is the end of
    /// the file's span), the granules held by all three bodies.
    held_lo_days: f64,
    held_hi_days: f64,
}

impl De405 {
    /// Load `constants.npy`, `jpl-sun.npy`, `jpl-moon.npy` and `jpl-earthmoon.npy` from the
    /// `de405` package folder `dir`. Errors name the offending file.
    pub fn from_dir(dir: impl AsRef<Path>) -> Result<Self, EphemError> {
        Self::load(dir.as_ref(), None)
    }

    /// Load only the granules that cover the dates `jd_start_tt ..= jd_end_tt` (Julian
    /// dates, TT) of each body, reading just those rows of the `.npy` files (seek past the
    /// header and the earlier rows). Every date in the span, and any other date in the
    /// granules held, evaluates bit-identically to [`De405::from_dir`]; dates outside are
    /// [`EphemError::OutOfRange`] naming the held span ([`De405::jd_span`]). An 8-h run
    /// reads ~1-2 kB per body instead of ~25 MB; give the span a margin (e.g. a day) for
    /// integrator stages past the end.
    pub fn from_dir_span(
        dir: impl AsRef<Path>,
        jd_start_tt: f64,
        jd_end_tt: f64,
    ) -> Result<Self, EphemError> {
        Self::load(dir.as_ref(), Some((jd_start_tt, jd_end_tt)))
    }

    fn load(dir: &Path, span_jd: Option<(f64, f64)>) -> Result<Self, EphemError> {
        let cpath = dir.join("constants.npy");
        let constants = npy::read_named_constants(&cpath)?;
        let get = |name: &str| -> Result<f64, EphemError> {
            constants
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, v)| *v)
                .ok_or_else(|| EphemError::MissingConstant {
                    path: cpath.clone(),
                    name: name.to_string(),
                })
        };
        let jd_start = get("jalpha")?;
        let jd_end = get("jomega")?;
        let emrat = get("EMRAT")?;
        let au_km = get("AU")?;
        let plausible = jd_start.is_finite()
            && jd_end.is_finite()
            && jd_end > jd_start
            && emrat.is_finite()
            && emrat > 0.0
            && au_km.is_finite()
            && au_km > 0.0;
        if !plausible {
            return Err(EphemError::Format {
                path: cpath.clone(),
                reason: format!(
                    "implausible constants jalpha={jd_start}, jomega={jd_end}, \
                     EMRAT={emrat}, AU={au_km}"
                ),
            });
        }
        let span = jd_end - jd_start;
        let window = match span_jd {
            None => None,
            Some((a, b)) => {
                let inside = |jd: f64| jd.is_finite() && jd >= jd_start && jd <= jd_end;
                for jd in [a, b] {
                    if !inside(jd) {
                        return Err(EphemError::OutOfRange {
                            jd,
                            start: jd_start,
                            end: jd_end,
                        });
                    }
                }
                if a > b {
                    return Err(EphemError::Format {
                        path: dir.to_path_buf(),
                        reason: format!(
                            "requested span starts after it ends: JD {a} > JD {b} (pass \
                             jd_start_tt <= jd_end_tt)"
                        ),
                    });
                }
                Some((a - jd_start, b - jd_start))
            }
        };
        let sun = ChebBody::load(dir, De405Body::Sun, span, window)?;
        let moon = ChebBody::load(dir, De405Body::Moon, span, window)?;
        let emb = ChebBody::load(dir, De405Body::EarthMoon, span, window)?;
        let (mut lo, mut hi) = (0.0f64, span);
        for b in [&sun, &moon, &emb] {
            let (l, h) = b.held_days();
            lo = lo.max(l);
            hi = hi.min(h);
        }
        Ok(De405 {
            sun,
            moon,
            emb,
            jd_start,
            jd_end,
            emrat,
            au_km,
            earth_share: 1.0 / (1.0 + emrat),
            held_lo_days: lo,
            held_hi_days: hi,
        })
    }

    /// Covered span, (first JD, last JD), in the ephemeris time argument (TT here): the
    /// file's whole span after [`De405::from_dir`], the granules held after
    /// [`De405::from_dir_span`] (the last JD itself is then excluded unless it is the end of
    /// the file's span).
    pub fn jd_span(&self) -> (f64, f64) {
        (
            self.jd_start + self.held_lo_days,
            self.jd_start + self.held_hi_days,
        )
    }

    /// Earth/Moon mass ratio EMRAT of the file header.
    pub fn emrat(&self) -> f64 {
        self.emrat
    }

    /// Astronomical unit of the file header [m].
    pub fn au_m(&self) -> f64 {
        self.au_km * M_PER_KM
    }

    /// Days since `jd_start` of a two-part date as (big part, small part, rounded sum),
    /// with the span check.
    #[inline]
    fn days_into_span(&self, jd_tt: (f64, f64)) -> Result<(f64, f64, f64), EphemError> {
        // Subtract the large parts first (exact for dates within the span) to keep precision.
        let d = jd_tt.0 - self.jd_start;
        let x = d + jd_tt.1;
        let full = self.jd_end - self.jd_start;
        let below_top = x < self.held_hi_days || (x <= full && self.held_hi_days == full);
        if x >= self.held_lo_days && below_top {
            Ok((d, jd_tt.1, x))
        } else {
            let (start, end) = self.jd_span();
            Err(EphemError::OutOfRange {
                jd: jd_tt.0 + jd_tt.1,
                start,
                end,
            })
        }
    }

    /// A body's state as DE405 stores it, ICRF/J2000 axes, in SI: position [m] and velocity
    /// [m/s] at the two-part Julian date `jd_tt` (TDB/TT, the sum is the date). The origin
    /// depends on the body (see [`De405Body`]): solar-system barycentre for the Sun and the
    /// Earth-Moon barycentre, geocentre for the Moon.
    pub fn body_state_j2000_m(
        &self,
        body: De405Body,
        jd_tt: (f64, f64),
    ) -> Result<(Vec3, Vec3), EphemError> {
        let (d, lo, x) = self.days_into_span(jd_tt)?;
        let (r_hi, r_lo, v_kmpd) = match body {
            De405Body::Sun => self.sun.state_km(d, lo, x),
            De405Body::Moon => self.moon.state_km(d, lo, x),
            De405Body::EarthMoon => self.emb.state_km(d, lo, x),
        };
        let r_m: Vec3 = std::array::from_fn(|i| km_dd_to_m(r_hi[i], r_lo[i]));
        let v_mps: Vec3 = std::array::from_fn(|i| v_kmpd[i] * M_PER_KM / SECONDS_PER_DAY);
        Ok((r_m, v_mps))
    }

    /// Geocentric Sun and Moon positions [m], ICRF/J2000 axes, at the two-part Julian date
    /// `jd_tt` (as [`De405::sun_moon_geocentric_j2000`] without the velocities, for the
    /// third-body force: the same operations on the positions, so the same bits, at about
    /// half the cost). Returns (r_sun_m, r_moon_m).
    pub fn sun_moon_positions_geocentric_j2000(
        &self,
        jd_tt: (f64, f64),
    ) -> Result<(Vec3, Vec3), EphemError> {
        let (d, lo, x) = self.days_into_span(jd_tt)?;
        let (r_sun_hi, r_sun_lo) = self.sun.position_km(d, lo, x);
        let (r_moon_hi, r_moon_lo) = self.moon.position_km(d, lo, x);
        let (r_emb_hi, r_emb_lo) = self.emb.position_km(d, lo, x);
        let es = self.earth_share;
        let mut r_sun_m = [0.0; 3];
        let mut r_moon_m = [0.0; 3];
        for i in 0..3 {
            let small_km = r_sun_hi[i] + r_moon_hi[i] * es;
            let (a, a_err) = two_sum(small_km, -r_emb_hi[i]);
            let low = a_err - r_emb_lo[i] + r_sun_lo[i] + r_moon_lo[i] * es;
            r_sun_m[i] = km_dd_to_m(a, low);
            r_moon_m[i] = km_dd_to_m(r_moon_hi[i], r_moon_lo[i]);
        }
        Ok((r_sun_m, r_moon_m))
    }

    /// Geocentric Sun and Moon [m, m/s], ICRF/J2000 axes, at the two-part Julian date
    /// `jd_tt` (TT as the ephemeris argument; put the whole or half days in `jd_tt.0` and
    /// the rest in `jd_tt.1` for sub-microsecond time resolution): Earth = EMB - Moon / (1 + EMRAT),
    /// Sun_geocentric = Sun - Earth (Standish 1998, DE405 IOM).
    pub fn sun_moon_geocentric_j2000(&self, jd_tt: (f64, f64)) -> Result<SunMoon, EphemError> {
        let (d, lo, x) = self.days_into_span(jd_tt)?;
        let (r_sun_hi, r_sun_lo, v_sun_bary_kmpd) = self.sun.state_km(d, lo, x);
        let (r_moon_hi, r_moon_lo, v_moon_kmpd) = self.moon.state_km(d, lo, x);
        let (r_emb_hi, r_emb_lo, v_emb_kmpd) = self.emb.state_km(d, lo, x);
        let kmpd_to_mps = |v: f64| v * M_PER_KM / SECONDS_PER_DAY;
        let es = self.earth_share;
        let mut out = SunMoon {
            r_sun_m: [0.0; 3],
            v_sun_mps: [0.0; 3],
            r_moon_m: [0.0; 3],
            v_moon_mps: [0.0; 3],
        };
        for i in 0..3 {
            // Sun - Earth = Sun - EMB + Moon/(1+EMRAT) in double-double: the EMB term
            // (~1.5e8 km) is cancelled without rounding, the result rounded once in metres.
            let small_km = r_sun_hi[i] + r_moon_hi[i] * es; // |.| < 2e6 km, error < 1e-7 m
            let (a, a_err) = two_sum(small_km, -r_emb_hi[i]);
            let low = a_err - r_emb_lo[i] + r_sun_lo[i] + r_moon_lo[i] * es;
            out.r_sun_m[i] = km_dd_to_m(a, low);
            let v_earth_kmpd = v_emb_kmpd[i] - v_moon_kmpd[i] * es;
            out.v_sun_mps[i] = kmpd_to_mps(v_sun_bary_kmpd[i] - v_earth_kmpd);
            out.r_moon_m[i] = km_dd_to_m(r_moon_hi[i], r_moon_lo[i]);
            out.v_moon_mps[i] = kmpd_to_mps(v_moon_kmpd[i]);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// T_n(cos th) = cos(n th) and T_n'(cos th) = n sin(n th) / sin(th) (analytic).
    #[test]
    fn clenshaw_matches_analytic_chebyshev_polynomials() {
        let mut max_f = 0.0f64;
        let mut max_df = 0.0f64;
        for n in 0..20usize {
            let mut c = vec![0.0; n + 1];
            c[n] = 1.0;
            for j in 1..50 {
                let th = std::f64::consts::PI * j as f64 / 50.0;
                let t = th.cos();
                let (f, df) = chebyshev_value_and_derivative(&c, t);
                let f_ref = (n as f64 * th).cos();
                let df_ref = n as f64 * (n as f64 * th).sin() / th.sin();
                max_f = max_f.max((f - f_ref).abs());
                max_df = max_df.max((df - df_ref).abs() / (1.0 + df_ref.abs()));
            }
        }
        println!("Clenshaw vs cos(n th): max |f err| = {max_f:e}, max rel |f' err| = {max_df:e}");
        assert!(max_f < 1e-13);
        assert!(max_df < 1e-12);
    }

    #[test]
    fn error_free_transforms_are_exact() {
        // Exact references from integers: (2^53 + 2) + 1 has the rounding error 1 (ties to
        // even gives 2^53 + 4, error -1); (2^27 + 1)^2 = 2^54 + 2^28 + 1.
        let (s, e) = two_sum(9_007_199_254_740_994.0, 1.0);
        println!("two_sum: s = {s}, e = {e}");
        assert_eq!((s, e), (9_007_199_254_740_996.0, -1.0));
        let x = 134_217_729.0;
        let (p, e) = two_prod(x, x);
        println!("two_prod: p = {p}, e = {e}");
        assert_eq!(p, 18_014_398_777_917_440.0);
        assert_eq!(e, 1.0);
        // (2^40 + 2^-12) km + 2^-13 km = 1099511627776000 + 0.244140625 + 0.1220703125 m,
        // exactly representable sums of powers of two times 1000.
        let m = km_dd_to_m(1_099_511_627_776.0 + 2f64.powi(-12), 2f64.powi(-13));
        let want = 1_099_511_627_776_000.0 + 0.375; // nearest double (ulp 0.125) of ...0.3662
        println!("km_dd_to_m: {m} m (want {want})");
        assert_eq!(m, want);
    }

    #[test]
    fn de405_is_send_sync_clone() {
        fn check<T: Send + Sync + Clone>() {}
        check::<De405>();
    }

    /// A series equal to a known polynomial: 1 + 2 T1 + 3 T2 = 6 t^2 + 2 t - 2.
    #[test]
    fn clenshaw_matches_a_polynomial() {
        let c = [1.0, 2.0, 3.0];
        let mut max_err = 0.0f64;
        for j in -10..=10 {
            let t = j as f64 / 10.0;
            let (f, df) = chebyshev_value_and_derivative(&c, t);
            max_err = max_err
                .max((f - (6.0 * t * t + 2.0 * t - 2.0)).abs())
                .max((df - (12.0 * t + 2.0)).abs());
        }
        println!("Clenshaw vs 6t^2+2t-2: max err = {max_err:e}");
        assert!(max_err < 1e-14);
        assert_eq!(chebyshev_value_and_derivative(&[], 0.3), (0.0, 0.0));
        assert_eq!(chebyshev_value_and_derivative(&[4.5], 0.3), (4.5, 0.0));
    }
}
