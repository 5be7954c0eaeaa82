//! Spherical-harmonic gravity: acceleration and gravity gradient in the Earth-fixed frame.
//!
//! Method: Cunningham's Cartesian recursion of solid harmonics (Cunningham 1970, Celestial
//! Mechanics 2, 207-216; in the form of Montenbruck & Gill 2000, "Satellite Orbits",
//! sec. 3.2.4-3.2.5, eqs. 3.29-3.33), rewritten for fully normalised functions. With
//! `E_nm = (R/r)^{n+1} Pbar_nm(sin phi) e^{i m lambda}` (Pbar fully normalised) the potential is
//! `U = (mu/R) sum Re[(C_nm - i S_nm) E_nm]`, and
//!
//! * sectoral: `E_mm = s_m (x + i y) R/r^2 E_{m-1,m-1}`, `E_00 = R/r`;
//! * vertical: `E_nm = a_nm z R/r^2 E_{n-1,m} - b_nm (R/r)^2 E_{n-2,m}`;
//! * derivatives (d+ = d/dx + i d/dy, d- = d/dx - i d/dy):
//!   `dz E_nm = dz_nm E_{n+1,m}/R`, `d+ E_nm = dp_nm E_{n+1,m+1}/R`,
//!   `d- E_nm = dm_nm E_{n+1,m-1}/R` (m >= 1), `d- E_n0 = dp_n0 conj(E_{n+1,1})/R`,
//!
//! with the normalised factors derived from M&G eq. 3.33 (see the functions below). Because
//! `U` is real, `a_x + i a_y = d+ U`, `a_z = dz U`, `U_xx - U_yy + 2i U_xy = d+ d+ U`,
//! `U_xz + i U_yz = dz d+ U`, and Laplace's equation gives `U_xx + U_yy = -U_zz`, so the
//! gradient is symmetric and trace-free by construction.
//!
//! Everything is in Cartesian coordinates: no 1/cos(latitude) appears, so the recursion is
//! regular at and near the poles. All derivative contributions are folded at construction
//! into real coefficients of the harmonics `E_{n'm'}` of degree `n+1` (acceleration) and `n+2`
//! (gradient), so an evaluation is one pass over the recursion with no allocation and no
//! scratch storage (`&self`).
//!
//! The acceleration is the **full field**, central term `-mu r/r^3` included (the C00 term).

use dyncomp_math::{Mat3, Vec3};

use crate::gfc::GravityField;
use crate::GravityError;

/// Precomputed spherical-harmonic model of a field truncated to a degree and order.
#[derive(Debug, Clone)]
pub struct SphericalHarmonics {
    mu: f64,
    r_ref: f64,
    degree: usize,
    order: usize,
    /// Highest target degree (degree + 2) and order (min(order + 2, degree + 2)).
    nt: usize,
    mt: usize,
    /// Start of column m in the column-major target layout (n = m..=nt).
    col_off: Vec<usize>,
    /// Sectoral factor s_m.
    sect: Vec<f64>,
    /// Per target: vertical recursion factors a_nm, b_nm, then the (e_r, e_i) coefficients
    /// [ax_r, ax_i, ay_r, ay_i, az_r, az_i].
    acc: Vec<[f64; 8]>,
    /// Per target: [Re d++ (r, i), Im d++ (r, i), Re dz+ (r, i), Im dz+ (r, i), dzz (r, i)].
    grad: Vec<[f64; 10]>,
}

#[derive(Clone, Copy, Default)]
struct Cx(f64, f64);

impl Cx {
    fn scale(self, k: f64) -> Cx {
        Cx(self.0 * k, self.1 * k)
    }
}

impl std::ops::AddAssign for Cx {
    fn add_assign(&mut self, o: Cx) {
        self.0 += o.0;
        self.1 += o.1;
    }
}

/// dz_nm: d/dz E_nm = dz_nm E_{n+1,m} / R; normalised form of M&G eq. 3.33 (z component).
fn f_dz(n: usize, m: usize) -> f64 {
    let (n, m) = (n as f64, m as f64);
    -((2.0 * n + 1.0) * (n - m + 1.0) * (n + m + 1.0) / (2.0 * n + 3.0)).sqrt()
}

/// dp_nm: (d/dx + i d/dy) E_nm = dp_nm E_{n+1,m+1} / R; normalised M&G eq. 3.33.
fn f_dp(n: usize, m: usize) -> f64 {
    let g = if m == 0 { 0.5 } else { 1.0 };
    let (n, m) = (n as f64, m as f64);
    -(g * (2.0 * n + 1.0) * (n + m + 1.0) * (n + m + 2.0) / (2.0 * n + 3.0)).sqrt()
}

/// dm_nm (m >= 1): (d/dx - i d/dy) E_nm = dm_nm E_{n+1,m-1} / R; normalised M&G eq. 3.33.
fn f_dm(n: usize, m: usize) -> f64 {
    debug_assert!(m >= 1);
    let h = if m == 1 { 2.0 } else { 1.0 };
    let (n, m) = (n as f64, m as f64);
    (h * (2.0 * n + 1.0) * (n - m + 1.0) * (n - m + 2.0) / (2.0 * n + 3.0)).sqrt()
}

/// Coefficients of one complex quantity Q = sum alpha E + beta conj(E) over targets.
struct CxSum {
    alpha: Vec<Cx>,
    beta: Vec<Cx>,
}

impl CxSum {
    fn new(len: usize) -> Self {
        CxSum {
            alpha: vec![Cx::default(); len],
            beta: vec![Cx::default(); len],
        }
    }
    /// Real coefficients (of e_r, e_i) of Re Q and Im Q at target k:
    /// Q = (alpha + beta) e_r + i (alpha - beta) e_i.
    fn real_coeffs(&self, k: usize) -> [f64; 4] {
        let (a, b) = (self.alpha[k], self.beta[k]);
        let u = Cx(a.0 + b.0, a.1 + b.1);
        let d = Cx(a.0 - b.0, a.1 - b.1);
        let v = Cx(-d.1, d.0); // i * d
        [u.0, v.0, u.1, v.1]
    }
}

impl SphericalHarmonics {
    /// Model of `field` truncated to `degree` x `order` (terms n <= degree, m <= min(n, order)),
    /// central term included. Errors if degree exceeds the field's or order exceeds degree,
    /// or if the file lacks a coefficient the truncation uses ([`GravityField::check_complete`]).
    pub fn new(field: &GravityField, degree: usize, order: usize) -> Result<Self, GravityError> {
        if degree > field.max_degree {
            return Err(GravityError::Degree {
                field: field.name.clone(),
                msg: format!(
                    "requested degree {degree} exceeds the field's max_degree {}",
                    field.max_degree
                ),
            });
        }
        if order > degree {
            return Err(GravityError::Degree {
                field: field.name.clone(),
                msg: format!("requested order {order} exceeds the requested degree {degree}"),
            });
        }
        field.check_complete(degree, order)?;
        let nt = degree + 2;
        let mt = (order + 2).min(nt);
        let mut col_off = Vec::with_capacity(mt + 1);
        let mut len = 0;
        for m in 0..=mt {
            col_off.push(len);
            len += nt - m + 1;
        }
        let idx = |n: usize, m: usize| -> usize {
            debug_assert!(m <= mt && m <= n && n <= nt);
            col_off[m] + n - m
        };

        let mut sect = vec![0.0; mt + 1];
        for (m, s) in sect.iter_mut().enumerate().skip(1) {
            let f = if m == 1 { 2.0 } else { 1.0 };
            *s = (f * (2 * m + 1) as f64 / (2 * m) as f64).sqrt();
        }
        let mut rec_a = vec![0.0; len];
        let mut rec_b = vec![0.0; len];
        for m in 0..=mt {
            for n in (m + 1)..=nt {
                let (nf, mf) = (n as f64, m as f64);
                let k = idx(n, m);
                rec_a[k] = ((2.0 * nf + 1.0) * (2.0 * nf - 1.0) / ((nf - mf) * (nf + mf))).sqrt();
                if n >= m + 2 {
                    rec_b[k] = ((2.0 * nf + 1.0) * (nf + mf - 1.0) * (nf - mf - 1.0)
                        / ((2.0 * nf - 3.0) * (nf + mf) * (nf - mf)))
                        .sqrt();
                }
            }
        }

        // Fold the source coefficients into per-target coefficients.
        let mut plus = CxSum::new(len); // d+ U
        let mut z = vec![Cx::default(); len]; // dz U = Re(gamma E)
        let mut pp = CxSum::new(len); // d+ d+ U
        let mut zp = CxSum::new(len); // dz d+ U
        let mut zz = vec![Cx::default(); len]; // dz dz U = Re(gamma E)
        for n in 0..=degree {
            for m in 0..=n.min(order) {
                let (c, s) = (field.c(n, m), field.s(n, m));
                if m == 0 {
                    // E_n0 is real, U_n0 = C E_n0.
                    plus.alpha[idx(n + 1, 1)] += Cx(c * f_dp(n, 0), 0.0);
                    z[idx(n + 1, 0)] += Cx(c * f_dz(n, 0), 0.0);
                    pp.alpha[idx(n + 2, 2)] += Cx(c * f_dp(n, 0) * f_dp(n + 1, 1), 0.0);
                    zp.alpha[idx(n + 2, 1)] += Cx(c * f_dp(n, 0) * f_dz(n + 1, 1), 0.0);
                    zz[idx(n + 2, 0)] += Cx(c * f_dz(n, 0) * f_dz(n + 1, 0), 0.0);
                    continue;
                }
                // U_nm = (cb E + cc conj E)/2 with cb = C - iS, cc = C + iS;
                // d+ conj(E) = conj(d- E).
                let cb = Cx(c, -s);
                let cc = Cx(c, s);
                let (dp, dm, dz) = (f_dp(n, m), f_dm(n, m), f_dz(n, m));
                plus.alpha[idx(n + 1, m + 1)] += cb.scale(0.5 * dp);
                plus.beta[idx(n + 1, m - 1)] += cc.scale(0.5 * dm);
                z[idx(n + 1, m)] += cb.scale(dz);
                pp.alpha[idx(n + 2, m + 2)] += cb.scale(0.5 * dp * f_dp(n + 1, m + 1));
                if m == 1 {
                    // d- d- E_n1 = dm_n1 dp_{n+1,0} conj(E_{n+2,1}); its conjugate is E_{n+2,1}.
                    pp.alpha[idx(n + 2, 1)] += cc.scale(0.5 * dm * f_dp(n + 1, 0));
                } else {
                    pp.beta[idx(n + 2, m - 2)] += cc.scale(0.5 * dm * f_dm(n + 1, m - 1));
                }
                zp.alpha[idx(n + 2, m + 1)] += cb.scale(0.5 * dp * f_dz(n + 1, m + 1));
                zp.beta[idx(n + 2, m - 1)] += cc.scale(0.5 * dm * f_dz(n + 1, m - 1));
                zz[idx(n + 2, m)] += cb.scale(dz * f_dz(n + 1, m));
            }
        }
        let mut acc = vec![[0.0; 8]; len];
        let mut grad = vec![[0.0; 10]; len];
        for k in 0..len {
            let p = plus.real_coeffs(k);
            acc[k] = [rec_a[k], rec_b[k], p[0], p[1], p[2], p[3], z[k].0, -z[k].1];
            let a = pp.real_coeffs(k);
            let b = zp.real_coeffs(k);
            grad[k] = [
                a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], zz[k].0, -zz[k].1,
            ];
        }
        Ok(SphericalHarmonics {
            mu: field.mu_m3ps2,
            r_ref: field.r_ref_m,
            degree,
            order,
            nt,
            mt,
            col_off,
            sect,
            acc,
            grad,
        })
    }

    /// Degree of the truncation.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// Order of the truncation.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Gravitational parameter of the field [m^3/s^2].
    pub fn mu_m3ps2(&self) -> f64 {
        self.mu
    }

    /// Reference radius of the field [m].
    pub fn r_ref_m(&self) -> f64 {
        self.r_ref
    }

    /// Full-field acceleration (central term included) at `r_ecef` [m], Earth-fixed [m/s^2].
    pub fn accel_ecef(&self, r_ecef: Vec3) -> Vec3 {
        self.eval::<false>(r_ecef).0
    }

    /// Full-field acceleration and gravity gradient d a / d r (symmetric, trace-free) [1/s^2],
    /// both Earth-fixed.
    pub fn accel_and_gradient_ecef(&self, r_ecef: Vec3) -> (Vec3, Mat3) {
        self.eval::<true>(r_ecef)
    }

    #[inline(always)]
    fn eval<const GRAD: bool>(&self, r: Vec3) -> (Vec3, Mat3) {
        let rr = self.r_ref;
        let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        let k = rr / r2;
        let (xh, yh, zh) = (r[0] * k, r[1] * k, r[2] * k);
        let rho2 = rr * k;
        let (nmax, mmax) = if GRAD {
            (self.nt, self.mt)
        } else {
            (self.nt - 1, (self.order + 1).min(self.nt - 1))
        };
        let mut sa = [0.0f64; 6];
        let mut sg = [0.0f64; 5];
        let mut sec = (rr / r2.sqrt(), 0.0f64);
        for m in 0..=mmax {
            if m > 0 {
                let f = self.sect[m];
                sec = (f * (xh * sec.0 - yh * sec.1), f * (xh * sec.1 + yh * sec.0));
            }
            let base = self.col_off[m];
            let acc = &self.acc[base..base + (nmax - m + 1)];
            let grad = &self.grad[base..base + (nmax - m + 1)];
            let mut p = (0.0f64, 0.0f64); // E_{n-1,m}
            let mut pp = (0.0f64, 0.0f64); // E_{n-2,m}
            let mut e = sec;
            for (j, (c, g)) in acc.iter().zip(grad).enumerate() {
                if j > 0 {
                    let a = c[0] * zh;
                    let b = c[1] * rho2;
                    e = (a * p.0 - b * pp.0, a * p.1 - b * pp.1);
                }
                pp = p;
                p = e;
                sa[0] += c[2] * e.0 + c[3] * e.1;
                sa[1] += c[4] * e.0 + c[5] * e.1;
                sa[2] += c[6] * e.0 + c[7] * e.1;
                if GRAD {
                    for q in 0..5 {
                        sg[q] += g[2 * q] * e.0 + g[2 * q + 1] * e.1;
                    }
                }
            }
        }
        let ka = self.mu / (rr * rr);
        let a = [ka * sa[0], ka * sa[1], ka * sa[2]];
        if !GRAD {
            return (a, [[0.0; 3]; 3]);
        }
        let kg = ka / rr;
        let re_pp = sg[0];
        let im_pp = sg[1];
        let uzz = sg[4];
        let uxx = 0.5 * (re_pp - uzz);
        let uyy = 0.5 * (-re_pp - uzz);
        let uxy = 0.5 * im_pp;
        let (uxz, uyz) = (sg[2], sg[3]);
        let g = [
            [kg * uxx, kg * uxy, kg * uxz],
            [kg * uxy, kg * uyy, kg * uyz],
            [kg * uxz, kg * uyz, kg * uzz],
        ];
        (a, g)
    }
}
