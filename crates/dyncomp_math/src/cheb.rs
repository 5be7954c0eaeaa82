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

/// Chebyshev interpolants of `M` functions of time over [a, b] through `N` nodes, each held as
/// its offset from its value at the first node (so a large, slowly varying quantity such as a
/// planet's position keeps the resolution of the offset, not of the value).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit<const N: usize, const M: usize> {
    a: f64,
    b: f64,
    reference: [f64; M],
    coeffs: [[f64; N]; M],
}

impl<const N: usize, const M: usize> Fit<N, M> {
    /// Fit the `M` outputs of `f` on [a, b] (`N` calls of `f`, at [`nodes`]).
    pub fn new(a: f64, b: f64, mut f: impl FnMut(f64) -> [f64; M]) -> Self {
        let t = nodes::<N>(a, b);
        let vals: [[f64; M]; N] = std::array::from_fn(|k| f(t[k]));
        let reference = vals[0];
        let coeffs = std::array::from_fn(|m| {
            coefficients(&std::array::from_fn(|k| vals[k][m] - reference[m]))
        });
        Self {
            a,
            b,
            reference,
            coeffs,
        }
    }

    /// The interval [a, b] of the fit.
    pub fn span(&self) -> (f64, f64) {
        (self.a, self.b)
    }

    /// The interpolated values at `t` (meant for t in [a, b]; outside it is extrapolation).
    #[inline]
    pub fn eval(&self, t: f64) -> [f64; M] {
        let x = to_unit(t, self.a, self.b);
        std::array::from_fn(|m| self.reference[m] + clenshaw(&self.coeffs[m], x))
    }
}

/// Fixed windows [origin + k L, origin + (k + 1) L) of length `L`, each with its own [`Fit`],
/// fitted when a time outside the two most recently used windows is asked for (two, so that
/// times going back and forth over a window edge, as a dense output's evaluations inside the
/// last step do, do not refit each time). The value at a time depends only on the time (the
/// window is fixed by it), never on the order of the calls.
#[derive(Debug, Clone, PartialEq)]
pub struct Windowed<const N: usize, const M: usize> {
    origin: f64,
    length: f64,
    /// The most recently used window and the one used before it.
    current: Option<(i64, Fit<N, M>)>,
    previous: Option<(i64, Fit<N, M>)>,
}

impl<const N: usize, const M: usize> Windowed<N, M> {
    /// Windows of `length` (> 0) starting at `origin`.
    pub fn new(origin: f64, length: f64) -> Self {
        assert!(length > 0.0, "window length must be positive, got {length}");
        Self {
            origin,
            length,
            current: None,
            previous: None,
        }
    }

    /// The window length.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Values at `t` from the window holding `t`, fitting it with `f` first if needed.
    /// A window's fit calls `f` only at its own nodes, so `f` may fail: the error is returned.
    #[inline]
    pub fn eval<E>(
        &mut self,
        t: f64,
        f: impl FnMut(f64) -> Result<[f64; M], E>,
    ) -> Result<[f64; M], E> {
        let k = ((t - self.origin) / self.length).floor() as i64;
        match (&self.current, &self.previous) {
            (Some((kc, fit)), _) if *kc == k => Ok(fit.eval(t)),
            (_, Some((kp, _))) if *kp == k => {
                std::mem::swap(&mut self.current, &mut self.previous);
                let (_, fit) = self.current.as_ref().expect("swapped in");
                Ok(fit.eval(t))
            }
            _ => {
                let a = self.origin + self.length * k as f64;
                let fit = try_fit(a, a + self.length, f)?;
                let v = fit.eval(t);
                self.previous = self.current.replace((k, fit));
                Ok(v)
            }
        }
    }
}

/// [`Fit::new`] with a fallible `f`.
pub fn try_fit<const N: usize, const M: usize, E>(
    a: f64,
    b: f64,
    mut f: impl FnMut(f64) -> Result<[f64; M], E>,
) -> Result<Fit<N, M>, E> {
    let t = nodes::<N>(a, b);
    let mut vals = [[0.0; M]; N];
    for k in 0..N {
        vals[k] = f(t[k])?;
    }
    let mut i = 0;
    Ok(Fit::new(a, b, |_| {
        i += 1;
        vals[i - 1]
    }))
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
        assert!(worst_exp < 5e-15);
    }

    #[test]
    fn windows_depend_on_the_time_only_and_keep_two_fits() {
        // sin over unit windows (8 nodes: interpolation error <= 0.5^8 / (2^7 8!) = 7.6e-10): the same times asked in two different orders give the same
        // bits, and times alternating over one window edge fit each window once.
        let fits = std::cell::Cell::new(0);
        let f = |t: f64| {
            fits.set(fits.get() + 1);
            Ok::<_, ()>([t.sin()])
        };
        let times: Vec<f64> = (0..200).map(|i| 0.037 * i as f64).collect();
        let mut w = Windowed::<8, 1>::new(0.0, 1.0);
        let forward: Vec<f64> = times.iter().map(|&t| w.eval(t, f).unwrap()[0]).collect();
        let mut w = Windowed::<8, 1>::new(0.0, 1.0);
        let mut backward: Vec<f64> = times
            .iter()
            .rev()
            .map(|&t| w.eval(t, f).unwrap()[0])
            .collect();
        backward.reverse();
        let same = forward
            .iter()
            .zip(&backward)
            .filter(|(a, b)| a.to_bits() == b.to_bits())
            .count();
        let err = times
            .iter()
            .zip(&forward)
            .map(|(t, v)| (v - t.sin()).abs())
            .fold(0.0, f64::max);
        let mut w = Windowed::<8, 1>::new(0.0, 1.0);
        fits.set(0);
        for i in 0..100 {
            w.eval(if i % 2 == 0 { 0.99 } else { 1.01 }, f).unwrap();
        }
        println!(
            "{same} of {} values identical in both orders, max |err| {err:e}; {} node \
                  calls for 100 alternating times",
            times.len(),
            fits.get()
        );
        assert_eq!(same, times.len());
        assert!(err < 1e-9);
        assert_eq!(fits.get(), 16);
    }
}
