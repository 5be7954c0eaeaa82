//! Chebyshev interpolation on an interval through the Chebyshev points of the first kind
//! (Trefethen, *Approximation Theory and Approximation Practice*, ch. 3 and 8): the nodes,
//! the coefficients of the interpolant (a discrete cosine transform) and Clenshaw's sum.

use std::f64::consts::PI;

/// The `N` Chebyshev points of the first kind mapped to [a, b]:
/// t_k = a + (b - a) (1 + x_k) / 2, x_k = cos(pi (k + 1/2) / N).
pub fn nodes<const N: usize>(a: f64, b: f64) -> [f64; N] {
    let mut t = [0.0; N];
    for (k, tk) in t.iter_mut().enumerate() {
        let x = (PI * (k as f64 + 0.5) / N as f64).cos();
        *tk = a + 0.5 * (b - a) * (1.0 + x);
    }
    t
}

/// Coefficients c_j of the interpolant sum_j c_j T_j(x) through the values `f` at [`nodes`]:
/// c_j = (2 / N) sum_k f_k cos(pi j (k + 1/2) / N), with c_0 halved.
pub fn coefficients<const N: usize>(f: &[f64; N]) -> [f64; N] {
    let n = N as f64;
    let mut c = [0.0; N];
    for (j, cj) in c.iter_mut().enumerate() {
        let mut s = 0.0;
        for (k, fk) in f.iter().enumerate() {
            s += fk * (PI * j as f64 * (k as f64 + 0.5) / n).cos();
        }
        *cj = 2.0 / n * s;
    }
    c[0] *= 0.5;
    c
}

/// Clenshaw's recurrence for sum_j c_j T_j(x), x in [-1, 1].
#[inline]
pub fn clenshaw<const N: usize>(c: &[f64; N], x: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &cj in c[1..].iter().rev() {
        let b0 = 2.0 * x * b1 - b2 + cj;
        b2 = b1;
        b1 = b0;
    }
    x * b1 - b2 + c[0]
}

/// The variable x in [-1, 1] of `t` in [a, b].
#[inline]
pub fn to_unit(t: f64, a: f64, b: f64) -> f64 {
    (2.0 * t - (a + b)) / (b - a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_a_polynomial_exactly_and_exp_to_rounding() {
        // A degree-5 polynomial is reproduced by 6 nodes; exp on [0, 1] by 14 to ~1e-16.
        let p = |t: f64| 1.0 - 2.0 * t + 0.5 * t.powi(3) - 0.25 * t.powi(5);
        let t = nodes::<6>(-0.3, 2.0);
        let c = coefficients(&t.map(p));
        let mut worst: f64 = 0.0;
        for i in 0..=100 {
            let ti = -0.3 + 2.3 * i as f64 / 100.0;
            worst = worst.max((clenshaw(&c, to_unit(ti, -0.3, 2.0)) - p(ti)).abs());
        }
        let c = coefficients(&nodes::<14>(0.0, 1.0).map(f64::exp));
        let mut worst_exp: f64 = 0.0;
        for i in 0..=1000 {
            let ti = i as f64 / 1000.0;
            let r = (clenshaw(&c, to_unit(ti, 0.0, 1.0)) / ti.exp() - 1.0).abs();
            worst_exp = worst_exp.max(r);
        }
        println!("polynomial max abs err {worst:e}; exp max rel err {worst_exp:e}");
        assert!(worst < 1e-14);
        assert!(worst_exp < 1e-15);
    }
}
