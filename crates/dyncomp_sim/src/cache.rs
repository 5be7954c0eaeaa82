//! Process-wide cache of what a run loads or fits before it starts: the ICGEM gravity fields,
//! the DE405 records of a span and the fast mode's nutation fit. A second run in the same
//! process (the suite, a benchmark repeat, a sweep) reuses the parsed field, the records of the
//! same span and the fit of the same epoch and span. Files are keyed by path, length and
//! modification time, so an edited file is read afresh; fits by the bits of their arguments.
//! Results are identical either way: the cached objects are immutable.

use std::sync::{Arc, Mutex, OnceLock};
use std::time::SystemTime;

use dyncomp_ephem::{De405, De405Body, EphemError};
use dyncomp_frames::NutationFit;
use dyncomp_gravity::GravityField;
use dyncomp_time::JulianDate;

/// Identity of a file or directory on disk: path, length, modification time.
type Key = (String, u64, Option<SystemTime>);
/// A cache: (key, value) pairs behind a lock, created on first use.
type Cache<K, T> = OnceLock<Mutex<Vec<(K, T)>>>;

fn key(path: &str) -> Key {
    let meta = std::fs::metadata(path).ok();
    (
        path.to_string(),
        meta.as_ref().map_or(0, |m| m.len()),
        meta.and_then(|m| m.modified().ok()),
    )
}

/// Entries kept per cache (the oldest is dropped past it: a sweep over many epochs stays small).
const MAX_ENTRIES: usize = 64;

fn get_or_load<K: PartialEq + Clone, T: Clone, E>(
    cache: &'static Cache<K, T>,
    k: K,
    load: impl FnOnce() -> Result<T, E>,
) -> Result<T, E> {
    let m = cache.get_or_init(|| Mutex::new(Vec::new()));
    if let Some((_, v)) = m
        .lock()
        .expect("data cache lock")
        .iter()
        .find(|(kk, _)| *kk == k)
    {
        return Ok(v.clone());
    }
    let v = load()?;
    let mut g = m.lock().expect("data cache lock");
    g.retain(|(kk, _)| *kk != k);
    if g.len() >= MAX_ENTRIES {
        g.remove(0);
    }
    g.push((k, v.clone()));
    Ok(v)
}

/// The parsed ICGEM field of `path`, parsed once per process.
pub fn gravity_field(path: &str) -> Result<Arc<GravityField>, dyncomp_gravity::GravityError> {
    static CACHE: Cache<Key, Arc<GravityField>> = OnceLock::new();
    get_or_load(&CACHE, key(path), || {
        GravityField::from_gfc_file(path).map(Arc::new)
    })
}

/// `NutationFit::new(start, span_days)`, formed once per process for each (start, span): a
/// pure function of its two arguments, keyed by their bits (the same fit either way; ~25 us of
/// IAU-1980 series evaluations saved per run).
pub fn nutation_fit(start: JulianDate, span_days: f64) -> NutationFit {
    type FitKey = (u64, u64, u64);
    static CACHE: Cache<FitKey, Arc<NutationFit>> = OnceLock::new();
    let k = (
        start.day.to_bits(),
        start.frac.to_bits(),
        span_days.to_bits(),
    );
    let fit = get_or_load(&CACHE, k, || {
        Ok::<_, std::convert::Infallible>(Arc::new(NutationFit::new(start, span_days)))
    })
    .unwrap_or_else(|never| match never {});
    NutationFit::clone(&fit)
}

/// `De405::from_dir_span(dir, jd_start_tt, jd_end_tt)`, loaded once per process for each span
/// of the same files: keyed by the folder, the identity (length, modification time) of the four
/// files the loader reads and the span's bits, so an edited file is read afresh.
pub fn de405_span(dir: &str, jd_start_tt: f64, jd_end_tt: f64) -> Result<De405, EphemError> {
    type SpanKey = (Vec<Key>, u64, u64);
    static CACHE: Cache<SpanKey, De405> = OnceLock::new();
    let folder = std::path::Path::new(dir);
    let files = ["constants.npy"]
        .into_iter()
        .chain([De405Body::Sun, De405Body::Moon, De405Body::EarthMoon].map(De405Body::file_name))
        .map(|f| key(&folder.join(f).to_string_lossy()))
        .collect();
    let k = (files, jd_start_tt.to_bits(), jd_end_tt.to_bits());
    get_or_load(&CACHE, k, || {
        De405::from_dir_span(dir, jd_start_tt, jd_end_tt)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nutation_fit_cache_returns_the_fit_of_its_own_arguments() {
        let a = JulianDate::new(2454424.5, 0.000_372_5);
        let b = JulianDate::new(2454424.5, 0.25);
        for _ in 0..2 {
            for (start, span) in [(a, 0.34), (a, 1.2), (b, 0.34)] {
                assert_eq!(nutation_fit(start, span), NutationFit::new(start, span));
            }
        }
        assert_ne!(nutation_fit(a, 0.34), nutation_fit(b, 0.34));
    }
}
