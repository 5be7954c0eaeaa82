//! ICGEM `.gfc` reader and the in-memory static gravity field.
//!
//! Format: ICGEM "Format of the gravity field models" (Barthelmes & Förste, GFZ, ICGEM
//! format description). Free text, optionally `begin_of_head`, then header keywords
//! (`product_type`, `modelname`, `earth_gravity_constant`, `radius`, `max_degree`, `norm`,
//! `tide_system`, `errors`, `key`), then `end_of_head`, then data lines
//! `gfc n m C S [sigma_C sigma_S]`. Fortran `D` exponents (`1.0D-06`) are accepted.
//! Time-variable lines (`gfct`, `trnd`, `dot`, `acos`, `asin`) are rejected: dyncomp models a
//! static field only.

use std::path::Path;

use crate::GravityError;

/// Normalisation of the coefficients as stated in the file's `norm` keyword.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Normalization {
    /// `fully_normalized` (the ICGEM default when `norm` is absent).
    FullyNormalized,
    /// `unnormalized`; converted to fully normalised on load.
    Unnormalized,
}

/// A static spherical-harmonic gravity field, coefficients fully normalised (geodesy
/// convention, no Condon-Shortley phase: Pbar_nm = sqrt((2-d_m0)(2n+1)(n-m)!/(n+m)!) P_nm).
///
/// Coefficients are stored in a triangular array, index `n(n+1)/2 + m`; use [`GravityField::c`]
/// and [`GravityField::s`]. A field read from a file remembers which (n, m) the file holds:
/// [`GravityField::check_complete`] refuses a truncation that needs an absent one (C00 defaults
/// to 1 and degree 1 to 0 by convention; any other absent coefficient is an error, never zero).
#[derive(Debug, Clone)]
pub struct GravityField {
    /// `modelname` from the header (or the name given to [`GravityField::from_gfc_str`]).
    pub name: String,
    /// The file the field was read from (as given), for error messages.
    pub source: String,
    /// `earth_gravity_constant` [m^3/s^2].
    pub mu_m3ps2: f64,
    /// `radius`, the reference radius of the expansion [m].
    pub r_ref_m: f64,
    /// `max_degree` (equal to the highest degree in the data: the reader checks it).
    pub max_degree: usize,
    /// `tide_system` as written (e.g. "tide_free", "zero_tide"), or "unknown".
    pub tide_system: String,
    /// Normalisation of the file (the stored coefficients are always fully normalised).
    pub norm_in_file: Normalization,
    /// Fully normalised C_nm, index `n(n+1)/2 + m`.
    pub c: Vec<f64>,
    /// Fully normalised S_nm, index `n(n+1)/2 + m`.
    pub s: Vec<f64>,
    /// 1-based line of each coefficient in the file, 0 when absent; empty when every
    /// coefficient is given (a field built by [`GravityField::from_coefficients`]).
    lines: Vec<usize>,
    /// Line of `end_of_head` (where the data begins).
    head_end_line: usize,
}

/// Triangular index of (n, m).
#[inline]
pub(crate) fn tri(n: usize, m: usize) -> usize {
    n * (n + 1) / 2 + m
}

/// Number of coefficients (N+1)(N+2)/2 of a degree-N triangle, None when it overflows.
fn tri_len(nmax: usize) -> Option<usize> {
    let a = nmax.checked_add(1)?;
    let b = nmax.checked_add(2)?;
    (a as u128 * b as u128 / 2).try_into().ok()
}

/// Factor N_nm with Pbar_nm = N_nm P_nm: sqrt((2 - d_m0)(2n+1)(n-m)!/(n+m)!) (Heiskanen &
/// Moritz 1967, eq. 1-73), evaluated as a product to avoid overflowing factorials.
fn norm_factor(n: usize, m: usize) -> f64 {
    let mut f = if m == 0 { 1.0 } else { 2.0 } * (2 * n + 1) as f64;
    // (n-m)!/(n+m)! = 1 / prod_{k=n-m+1}^{n+m} k
    let mut prod = 1.0f64;
    for k in (n - m + 1)..=(n + m) {
        prod /= (k as f64).sqrt();
    }
    f = f.sqrt();
    f * prod
}

/// Parse a real written with E or Fortran D exponent.
fn parse_real(tok: &str) -> Option<f64> {
    if tok.contains(['D', 'd']) {
        tok.replace(['D', 'd'], "E").parse().ok()
    } else {
        tok.parse().ok()
    }
}

/// Largest plausible |Cbar_nm|, |Sbar_nm| for n >= 1. For a point mass at radius a <= R (the
/// reference radius) the fully normalised coefficients are (a/R)^n Pbar_nm(sin phi) {cos, sin}
/// (m lambda) / (2n+1), and |Pbar_nm| <= sqrt(2(2n+1)), so |Cbar_nm| <= sqrt(2/(2n+1)) < 1; a body
/// whose mass lies inside the reference sphere is a positive mixture of point masses, so the
/// same bound holds (Earth's largest is |Cbar_20| = 4.8e-4; small irregular bodies reach ~0.1).
pub const MAX_ABS_COEFFICIENT: f64 = 1.0;
/// Largest accepted |C00 - 1|: C00 scales the header's GM; a file whose C00 is farther from 1
/// than this disagrees with its own `earth_gravity_constant` (GM is known to ~1e-9).
pub const MAX_C00_DEVIATION: f64 = 1e-3;
/// Plausible range of GM / R^2 [m/s^2] (the surface gravity the header implies): from the
/// smallest bodies with harmonic fields (km-size asteroids, ~5e-5 m/s^2) to the Sun (274 m/s^2),
/// with margin. A GM in km^3/s^2 or a radius in km falls outside by a factor >= 1e3.
pub const SURFACE_GRAVITY_RANGE_MPS2: (f64, f64) = (1e-6, 1e3);
/// A dense triangle of (N+1)(N+2)/2 coefficients is allocated only when the file holds at least
/// about half of them: at most `2 * lines + DENSITY_SLACK` slots (the slack admits small
/// synthetic files that list a few terms, e.g. a J2-only field).
const DENSITY_SLACK: usize = 64;

/// (n, m) of triangular index k.
fn untri(k: usize) -> (usize, usize) {
    let mut n = (((8.0 * k as f64 + 1.0).sqrt() - 1.0) / 2.0) as usize;
    while tri(n + 1, 0) <= k {
        n += 1;
    }
    while tri(n, 0) > k {
        n -= 1;
    }
    (n, k - tri(n, 0))
}

/// The first (n, m) with n >= 2 (in degree-then-order sequence) absent from `have` (sorted).
fn first_absent(have: &[(usize, usize)]) -> (usize, usize) {
    let mut want = (2usize, 0usize);
    for &h in have.iter().filter(|h| h.0 >= 2) {
        if h != want {
            return want;
        }
        want = if want.1 == want.0 {
            (want.0 + 1, 0)
        } else {
            (want.0, want.1 + 1)
        };
    }
    want
}

/// One `gfc` line as read (values as written in the file's normalisation).
struct Entry {
    n: usize,
    m: usize,
    c: f64,
    s: f64,
    line: usize,
}

/// Header keywords the reader uses (each may appear once).
const USED_KEYS: [&str; 6] = [
    "modelname",
    "earth_gravity_constant",
    "radius",
    "max_degree",
    "norm",
    "tide_system",
];

impl GravityField {
    /// Read an ICGEM `.gfc` file. Errors name the file and the line.
    pub fn from_gfc_file(path: impl AsRef<Path>) -> Result<Self, GravityError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| GravityError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_gfc_str(&text, &path.display().to_string())
    }

    /// Parse `.gfc` text; `name` identifies the source in error messages (a file name) and is
    /// the field name when the header has no `modelname`.
    ///
    /// Refused, naming the line: a missing or repeated `earth_gravity_constant`, `radius`,
    /// `max_degree` or `norm`; GM/R^2 outside [`SURFACE_GRAVITY_RANGE_MPS2`]; a `max_degree`
    /// other than the highest degree in the data, or one the data fills less than half of;
    /// malformed, non-finite or duplicate coefficients, m > n, S(n, 0) != 0, |C00 - 1| >
    /// [`MAX_C00_DEVIATION`], and |Cbar|, |Sbar| > [`MAX_ABS_COEFFICIENT`] for n >= 1. Sizes
    /// are bounded by the data: nothing is allocated from the header's `max_degree` alone.
    pub fn from_gfc_str(text: &str, name: &str) -> Result<Self, GravityError> {
        let file = || name.to_string();
        let perr = |line: usize, msg: String| GravityError::Parse {
            file: file(),
            line,
            msg,
        };
        let herr = |line: usize, msg: String| GravityError::Header {
            file: file(),
            line,
            msg,
        };
        let has_begin = text
            .lines()
            .any(|l| l.trim_start().starts_with("begin_of_head"));
        let mut in_head = !has_begin;
        let mut head_end: Option<usize> = None;
        let mut modelname: Option<String> = None;
        let mut mu: Option<f64> = None;
        let mut radius: Option<f64> = None;
        let mut max_degree: Option<usize> = None;
        let mut norm: Option<Normalization> = None;
        let mut tide = "unknown".to_string();
        let mut key_line = [0usize; USED_KEYS.len()];
        let mut entries: Vec<Entry> = Vec::new();
        let mut first_line_of: std::collections::HashMap<(usize, usize), usize> =
            std::collections::HashMap::new();
        let mut last_line = 0;

        for (i, raw) in text.lines().enumerate() {
            let lineno = i + 1;
            last_line = lineno;
            let mut toks = raw.split_whitespace();
            let Some(key) = toks.next() else { continue };
            if head_end.is_none() {
                if key.starts_with("begin_of_head") {
                    in_head = true;
                    continue;
                }
                if key.starts_with("end_of_head") {
                    head_end = Some(lineno);
                    let mut missing = Vec::new();
                    if mu.is_none() {
                        missing.push("earth_gravity_constant");
                    }
                    if radius.is_none() {
                        missing.push("radius");
                    }
                    if max_degree.is_none() {
                        missing.push("max_degree");
                    }
                    if norm.is_none() {
                        missing.push("norm");
                    }
                    if !missing.is_empty() {
                        return Err(herr(
                            lineno,
                            format!(
                                "the header (ending here) lacks {} (required: \
                                 earth_gravity_constant, radius, max_degree, norm)",
                                missing.join(", ")
                            ),
                        ));
                    }
                    let (gm, r) = (mu.unwrap_or_default(), radius.unwrap_or_default());
                    let g = gm / (r * r);
                    let (lo, hi) = SURFACE_GRAVITY_RANGE_MPS2;
                    if !(lo..=hi).contains(&g) {
                        let l_mu = key_line[1];
                        let l_r = key_line[2];
                        return Err(herr(
                            l_mu,
                            format!(
                                "`earth_gravity_constant` {gm:e} m^3/s^2 and `radius` {r} m \
                                 (line {l_r}) give a surface gravity GM/R^2 = {g:.3e} m/s^2, \
                                 outside the plausible {lo:e}..{hi:e} m/s^2: wrong units (km \
                                 instead of m?) or a wrong value"
                            ),
                        ));
                    }
                    continue;
                }
                if !in_head {
                    continue;
                }
                let Some(k) = USED_KEYS.iter().position(|&u| u == key) else {
                    continue; // product_type, errors, key, generating_institute, ...: not needed
                };
                if key_line[k] != 0 {
                    return Err(herr(
                        lineno,
                        format!(
                            "header keyword `{key}` repeated (first on line {}): which one \
                             holds is ambiguous",
                            key_line[k]
                        ),
                    ));
                }
                key_line[k] = lineno;
                let v = toks
                    .next()
                    .ok_or_else(|| herr(lineno, format!("header keyword `{key}` has no value")))?;
                match key {
                    "modelname" => modelname = Some(v.to_string()),
                    "earth_gravity_constant" | "radius" => {
                        let x = parse_real(v)
                            .filter(|x| x.is_finite() && *x > 0.0)
                            .ok_or_else(|| {
                                herr(
                                    lineno,
                                    format!("`{key}` must be a positive number, got `{v}`"),
                                )
                            })?;
                        if key == "radius" {
                            radius = Some(x);
                        } else {
                            mu = Some(x);
                        }
                    }
                    "max_degree" => {
                        max_degree = Some(v.parse().map_err(|_| {
                            herr(
                                lineno,
                                format!("`max_degree` must be a non-negative integer, got `{v}`"),
                            )
                        })?);
                    }
                    "norm" => {
                        norm = Some(match v {
                            "fully_normalized" => Normalization::FullyNormalized,
                            "unnormalized" => Normalization::Unnormalized,
                            other => {
                                return Err(herr(
                                    lineno,
                                    format!(
                                        "`norm`: unsupported `{other}` (expected \
                                         fully_normalized or unnormalized)"
                                    ),
                                ))
                            }
                        })
                    }
                    _ => tide = v.to_string(), // tide_system
                }
                continue;
            }
            // Data section.
            match key {
                "gfc" => {}
                "gfct" | "trnd" | "dot" | "acos" | "asin" => {
                    return Err(perr(
                        lineno,
                        format!(
                            "time-variable coefficient line `{key}` is not supported (dyncomp \
                             models a static field); use a static .gfc product"
                        ),
                    ))
                }
                other => {
                    return Err(perr(
                        lineno,
                        format!("unknown data line key `{other}` (expected `gfc`)"),
                    ))
                }
            }
            let fields: Vec<&str> = toks.collect();
            if fields.len() < 4 {
                return Err(perr(
                    lineno,
                    format!(
                        "`gfc` line needs n m C S, found {} value(s): `{}`",
                        fields.len(),
                        raw.trim()
                    ),
                ));
            }
            let n: usize = fields[0]
                .parse()
                .map_err(|_| perr(lineno, format!("degree `{}` is not an integer", fields[0])))?;
            let m: usize = fields[1]
                .parse()
                .map_err(|_| perr(lineno, format!("order `{}` is not an integer", fields[1])))?;
            let nmax = max_degree.unwrap_or(0);
            if n > nmax || m > n {
                return Err(perr(
                    lineno,
                    format!("(n, m) = ({n}, {m}) outside 0 <= m <= n <= max_degree = {nmax}"),
                ));
            }
            let value = |col: &str, tok: &str| {
                parse_real(tok).filter(|x| x.is_finite()).ok_or_else(|| {
                    perr(
                        lineno,
                        format!("gfc ({n}, {m}): {col} value `{tok}` is not a finite number"),
                    )
                })
            };
            let cv = value("C", fields[2])?;
            let sv = value("S", fields[3])?;
            if m == 0 && sv != 0.0 {
                return Err(perr(
                    lineno,
                    format!(
                        "gfc ({n}, 0): S value `{}` must be 0 (S_n0 multiplies sin(0) and does \
                         not exist)",
                        fields[3]
                    ),
                ));
            }
            if let Some(first) = first_line_of.insert((n, m), lineno) {
                return Err(perr(
                    lineno,
                    format!("duplicate coefficient ({n}, {m}): also on line {first}"),
                ));
            }
            entries.push(Entry {
                n,
                m,
                c: cv,
                s: sv,
                line: lineno,
            });
        }
        let Some(head_end_line) = head_end else {
            return Err(herr(
                last_line.max(1),
                "no `end_of_head` line up to the end of the file: not an ICGEM .gfc file"
                    .to_string(),
            ));
        };
        let (Some(mu), Some(r_ref), Some(nmax), Some(norm)) = (mu, radius, max_degree, norm) else {
            unreachable!("checked at end_of_head")
        };
        let l_max = key_line[3];
        let Some(top) = entries
            .iter()
            .max_by_key(|e| (e.n, std::cmp::Reverse(e.line)))
        else {
            return Err(herr(
                head_end_line,
                "no `gfc` coefficient line after the header".to_string(),
            ));
        };
        let first_gap = || {
            let mut have: Vec<(usize, usize)> = entries.iter().map(|e| (e.n, e.m)).collect();
            have.sort_unstable();
            let (n, m) = first_absent(&have);
            format!("the first missing coefficient is ({n}, {m})")
        };
        if top.n != nmax {
            return Err(herr(
                l_max,
                format!(
                    "header max_degree {nmax} disagrees with the data, whose highest degree \
                     is {} (line {}); {}: truncated file or wrong header?",
                    top.n,
                    top.line,
                    first_gap()
                ),
            ));
        }
        // Bound the allocation by the data: a degree-N triangle only when the data fills it.
        let len = tri_len(nmax).filter(|&l| l <= 2 * entries.len() + DENSITY_SLACK);
        let Some(len) = len else {
            return Err(herr(
                l_max,
                format!(
                    "header max_degree {nmax} needs (N+1)(N+2)/2 = {} coefficients but the \
                     data holds {} `gfc` lines ({}): too incomplete to be a degree-{nmax} field",
                    tri_len(nmax).map_or("more than 2^64".to_string(), |l| l.to_string()),
                    entries.len(),
                    first_gap()
                ),
            ));
        };
        let mut c = vec![0.0; len];
        let mut s = vec![0.0; len];
        let mut lines = vec![0usize; len];
        for e in &entries {
            let f = match norm {
                Normalization::FullyNormalized => 1.0,
                Normalization::Unnormalized => 1.0 / norm_factor(e.n, e.m),
            };
            let (cb, sb) = (e.c * f, e.s * f);
            let as_written = |x: f64, xb: f64| match norm {
                Normalization::FullyNormalized => format!("{x:e}"),
                Normalization::Unnormalized => format!("{x:e} (unnormalised; {xb:e} normalised)"),
            };
            if e.n == 0 {
                let plausible = (cb - 1.0).abs() <= MAX_C00_DEVIATION; // false for NaN
                if !plausible {
                    return Err(perr(
                        e.line,
                        format!(
                            "gfc (0, 0): C = {} must be 1 within {MAX_C00_DEVIATION:e}: C00 \
                             scales `earth_gravity_constant`, and a C00 this far from 1 \
                             disagrees with the header's GM",
                            as_written(e.c, cb)
                        ),
                    ));
                }
            } else {
                for (col, x, xb) in [("C", e.c, cb), ("S", e.s, sb)] {
                    let plausible = xb.abs() <= MAX_ABS_COEFFICIENT; // false for NaN
                    if !plausible {
                        return Err(perr(
                            e.line,
                            format!(
                                "gfc ({}, {}): {col} = {} is implausible for a fully normalised \
                                 coefficient (|{col}bar_nm| <= {MAX_ABS_COEFFICIENT} for any \
                                 body inside its reference sphere; Earth's largest is 4.8e-4)",
                                e.n,
                                e.m,
                                as_written(x, xb)
                            ),
                        ));
                    }
                }
            }
            let k = tri(e.n, e.m);
            c[k] = cb;
            s[k] = sb;
            lines[k] = e.line;
        }
        if lines[0] == 0 {
            c[0] = 1.0;
        }
        Ok(GravityField {
            name: modelname.unwrap_or_else(|| name.to_string()),
            source: name.to_string(),
            mu_m3ps2: mu,
            r_ref_m: r_ref,
            max_degree: nmax,
            tide_system: tide,
            norm_in_file: norm,
            c,
            s,
            lines,
            head_end_line,
        })
    }

    /// Check that the file holds every coefficient a `degree` x `order` truncation uses
    /// (2 <= n <= degree, m <= min(n, order); C00 and degree 1 have conventional defaults).
    /// The error names the first absent (n, m) and the line where it was expected.
    pub fn check_complete(&self, degree: usize, order: usize) -> Result<(), GravityError> {
        if self.lines.is_empty() {
            return Ok(());
        }
        for n in 2..=degree.min(self.max_degree) {
            for m in 0..=n.min(order) {
                let k = tri(n, m);
                if self.lines[k] != 0 {
                    continue;
                }
                let prev = (0..k).rev().find(|&j| self.lines[j] != 0);
                let (line, after) = match prev {
                    Some(j) => {
                        let (pn, pm) = untri(j);
                        (
                            self.lines[j] + 1,
                            format!("expected after line {}, `gfc {pn} {pm}`", self.lines[j]),
                        )
                    }
                    None => (
                        self.head_end_line + 1,
                        format!(
                            "expected after `end_of_head` on line {}",
                            self.head_end_line
                        ),
                    ),
                };
                return Err(GravityError::Missing {
                    file: self.source.clone(),
                    line,
                    n,
                    m,
                    degree,
                    order,
                    after,
                });
            }
        }
        Ok(())
    }

    /// A field from fully normalised coefficient arrays (triangular, index `n(n+1)/2 + m`).
    pub fn from_coefficients(
        name: &str,
        mu_m3ps2: f64,
        r_ref_m: f64,
        max_degree: usize,
        c: Vec<f64>,
        s: Vec<f64>,
    ) -> Result<Self, GravityError> {
        let len = tri_len(max_degree);
        if len != Some(c.len()) || len != Some(s.len()) {
            return Err(GravityError::Degree {
                field: name.to_string(),
                msg: format!(
                    "coefficient arrays must have (N+1)(N+2)/2 = {len:?} entries for \
                     max_degree {max_degree}, got C {} and S {}",
                    c.len(),
                    s.len()
                ),
            });
        }
        Ok(GravityField {
            name: name.to_string(),
            source: name.to_string(),
            mu_m3ps2,
            r_ref_m,
            max_degree,
            tide_system: "unknown".to_string(),
            norm_in_file: Normalization::FullyNormalized,
            c,
            s,
            lines: Vec::new(),
            head_end_line: 0,
        })
    }

    /// Fully normalised C_nm (0 outside the field).
    pub fn c(&self, n: usize, m: usize) -> f64 {
        if m > n || n > self.max_degree {
            0.0
        } else {
            self.c[tri(n, m)]
        }
    }

    /// Fully normalised S_nm (0 outside the field).
    pub fn s(&self, n: usize, m: usize) -> f64 {
        if m > n || n > self.max_degree {
            0.0
        } else {
            self.s[tri(n, m)]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str =
        "free text\nbegin_of_head\nmodelname T\nearth_gravity_constant 3.986004415D+14\n\
radius 6378136.3\nmax_degree 2\nnorm fully_normalized\nend_of_head\n";

    #[test]
    fn parses_d_exponents_and_defaults_c00() {
        let f =
            GravityField::from_gfc_str(&format!("{HEAD}gfc 2 0 -4.84D-04 0.0\n"), "t.gfc").unwrap();
        assert_eq!(f.mu_m3ps2, 3.986004415e14);
        assert_eq!(f.c(2, 0), -4.84e-4);
        assert_eq!(f.c(0, 0), 1.0);
        assert_eq!(f.c(2, 2), 0.0);
    }

    #[test]
    fn malformed_line_names_file_and_line() {
        let e = GravityField::from_gfc_str(&format!("{HEAD}gfc 2 0 -4.84x-04 0.0\n"), "bad.gfc")
            .unwrap_err()
            .to_string();
        println!("{e}");
        assert!(e.starts_with("bad.gfc:9:"), "{e}");
        let e = GravityField::from_gfc_str(&format!("{HEAD}gfct 2 0 1 0 20000101\n"), "tv.gfc")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("tv.gfc:9:") && e.contains("time-variable"),
            "{e}"
        );
    }

    #[test]
    fn unnormalized_is_converted() {
        // J2 = 1.08262668e-3 unnormalised => Cbar20 = -J2/sqrt(5).
        let text = HEAD.replace("fully_normalized", "unnormalized")
            + "gfc 2 0 -1.08262668e-3 0\ngfc 2 2 1.5745e-6 -9.0387e-7\n";
        let f = GravityField::from_gfc_str(&text, "u.gfc").unwrap();
        let e20 = (f.c(2, 0) - (-1.08262668e-3 / 5f64.sqrt())).abs() / 4.8e-4;
        // N22 = sqrt(2*5*0!/4!) = sqrt(5/12)
        let e22 = (f.c(2, 2) - 1.5745e-6 / (5.0f64 / 12.0).sqrt()).abs() / 2.4e-6;
        println!("unnormalised conversion rel errors: C20 {e20:.2e}, C22 {e22:.2e}");
        assert!(e20 < 1e-15 && e22 < 1e-15);
    }
}
