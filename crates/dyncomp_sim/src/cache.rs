//! Process-wide cache of the ICGEM gravity fields a run loads: a second run in the same
//! process (the suite, a benchmark repeat, a sweep) reuses the parsed field. (DE405 is not
//! cached: a run reads only the records covering its span, `De405::from_dir_span`.) Entries are keyed by path, length and
//! modification time, so an edited file is read afresh. Results are identical either way:
//! the cached objects are immutable.

use std::sync::{Arc, Mutex, OnceLock};
use std::time::SystemTime;

use dyncomp_gravity::GravityField;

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
