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
/// and [`GravityField::s`]. Missing (n, m) lines are zero, except C00 which defaults to 1 so
/// that the field always contains the central term.
#[derive(Debug, Clone)]
pub struct GravityField {
    /// `modelname` from the header (or the name given to [`GravityField::from_gfc_str`]).
    pub name: String,
    /// `earth_gravity_constant` [m^3/s^2].
    pub mu_m3ps2: f64,
    /// `radius`, the reference radius of the expansion [m].
    pub r_ref_m: f64,
    /// `max_degree`.
    pub max_degree: usize,
    /// `tide_system` as written (e.g. "tide_free", "zero_tide"), or "unknown".
    pub tide_system: String,
    /// Normalisation of the file (the stored coefficients are always fully normalised).
    pub norm_in_file: Normalization,
    /// Fully normalised C_nm, index `n(n+1)/2 + m`.
    pub c: Vec<f64>,
    /// Fully normalised S_nm, index `n(n+1)/2 + m`.
    pub s: Vec<f64>,
}

/// Triangular index of (n, m).
#[inline]
pub(crate) fn tri(n: usize, m: usize) -> usize {
    n * (n + 1) / 2 + m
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

impl GravityField {
    /// Read an ICGEM `.gfc` file. Errors name the file and, for data errors, the line.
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
    pub fn from_gfc_str(text: &str, name: &str) -> Result<Self, GravityError> {
        let perr = |line: usize, msg: String| GravityError::Parse {
            file: name.to_string(),
            line,
            msg,
        };
        let has_begin = text
            .lines()
            .any(|l| l.trim_start().starts_with("begin_of_head"));
        let mut in_head = !has_begin;
        let mut head_done = false;
        let mut modelname: Option<String> = None;
        let mut mu: Option<f64> = None;
        let mut radius: Option<f64> = None;
        let mut max_degree: Option<usize> = None;
        let mut norm = Normalization::FullyNormalized;
        let mut tide = "unknown".to_string();
        let mut c: Vec<f64> = Vec::new();
        let mut s: Vec<f64> = Vec::new();
        let mut seen: Vec<bool> = Vec::new();

        for (i, raw) in text.lines().enumerate() {
            let lineno = i + 1;
            let mut toks = raw.split_whitespace();
            let Some(key) = toks.next() else { continue };
            if !head_done {
                if key.starts_with("begin_of_head") {
                    in_head = true;
                    continue;
                }
                if key.starts_with("end_of_head") {
                    head_done = true;
                    let (Some(_), Some(_), Some(nmax)) = (mu, radius, max_degree) else {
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
                        return Err(GravityError::Header {
                            file: name.to_string(),
                            msg: format!(
                                "header (ending at line {lineno}) lacks {}",
                                missing.join(", ")
                            ),
                        });
                    };
                    let len = tri(nmax, nmax) + 1;
                    c = vec![0.0; len];
                    s = vec![0.0; len];
                    seen = vec![false; len];
                    continue;
                }
                if !in_head {
                    continue;
                }
                let val = toks.next();
                let need = |v: Option<&'_ str>| -> Result<String, GravityError> {
                    v.map(str::to_string)
                        .ok_or_else(|| perr(lineno, format!("header keyword `{key}` has no value")))
                };
                match key {
                    "modelname" => modelname = Some(need(val)?),
                    "earth_gravity_constant" | "radius" => {
                        let v = need(val)?;
                        let x = parse_real(&v)
                            .filter(|x| x.is_finite() && *x > 0.0)
                            .ok_or_else(|| {
                                perr(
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
                        let v = need(val)?;
                        max_degree = Some(v.parse().map_err(|_| {
                            perr(
                                lineno,
                                format!("`max_degree` must be an integer, got `{v}`"),
                            )
                        })?);
                    }
                    "norm" => {
                        norm = match need(val)?.as_str() {
                            "fully_normalized" => Normalization::FullyNormalized,
                            "unnormalized" => Normalization::Unnormalized,
                            other => {
                                return Err(perr(
                                    lineno,
                                    format!(
                                        "unsupported norm `{other}` (expected fully_normalized \
                                         or unnormalized)"
                                    ),
                                ))
                            }
                        }
                    }
                    "tide_system" => tide = need(val)?,
                    _ => {} // product_type, errors, key, generating_institute, ...: not needed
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
            let cv = parse_real(fields[2])
                .filter(|x| x.is_finite())
                .ok_or_else(|| perr(lineno, format!("C value `{}` is not a number", fields[2])))?;
            let sv = parse_real(fields[3])
                .filter(|x| x.is_finite())
                .ok_or_else(|| perr(lineno, format!("S value `{}` is not a number", fields[3])))?;
            let k = tri(n, m);
            if seen[k] {
                return Err(perr(lineno, format!("duplicate coefficient ({n}, {m})")));
            }
            seen[k] = true;
            let f = match norm {
                Normalization::FullyNormalized => 1.0,
                Normalization::Unnormalized => 1.0 / norm_factor(n, m),
            };
            c[k] = cv * f;
            s[k] = sv * f;
        }
        if !head_done {
            return Err(GravityError::Header {
                file: name.to_string(),
                msg: "no `end_of_head` line: not an ICGEM .gfc file".to_string(),
            });
        }
        if !seen[0] {
            c[0] = 1.0;
        }
        Ok(GravityField {
            name: modelname.unwrap_or_else(|| name.to_string()),
            mu_m3ps2: mu.unwrap_or_default(),
            r_ref_m: radius.unwrap_or_default(),
            max_degree: max_degree.unwrap_or_default(),
            tide_system: tide,
            norm_in_file: norm,
            c,
            s,
        })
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
        let len = tri(max_degree, max_degree) + 1;
        if c.len() != len || s.len() != len {
            return Err(GravityError::Degree {
                field: name.to_string(),
                msg: format!(
                    "coefficient arrays must have (N+1)(N+2)/2 = {len} entries for max_degree \
                     {max_degree}, got C {} and S {}",
                    c.len(),
                    s.len()
                ),
            });
        }
        Ok(GravityField {
            name: name.to_string(),
            mu_m3ps2,
            r_ref_m,
            max_degree,
            tide_system: "unknown".to_string(),
            norm_in_file: Normalization::FullyNormalized,
            c,
            s,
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
