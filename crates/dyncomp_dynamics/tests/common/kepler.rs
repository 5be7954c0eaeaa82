//! The two-body problem and its closed-form solution, shared by the integrator tests.

use dyncomp_dynamics::OdeSystem;

pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Two-body problem with an exact evaluation counter.
pub struct Kepler {
    pub mu: f64,
    pub calls: u64,
}

impl OdeSystem<6> for Kepler {
    fn deriv(&mut self, _t: f64, y: &[f64; 6]) -> [f64; 6] {
        self.calls += 1;
        let r2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
        let k = -self.mu / (r2 * r2.sqrt());
        [y[3], y[4], y[5], k * y[0], k * y[1], k * y[2]]
    }
}

/// Analytic elliptic two-body solution: Kepler's equation in difference form for the change
/// of eccentric anomaly dE and the Lagrange f and g functions (Battin, An Introduction to the
/// Mathematics and Methods of Astrodynamics, sec. 4.3/4.4), free of divisions by e.
pub struct KeplerOrbit {
    r0: [f64; 3],
    v0: [f64; 3],
    r0n: f64,
    pub a: f64,
    pub n: f64,
    /// e cos E0 and e sin E0.
    ec0: f64,
    es0: f64,
}

impl KeplerOrbit {
    pub fn new(r: [f64; 3], v: [f64; 3], mu: f64) -> Self {
        let rn = dot(r, r).sqrt();
        let a = 1.0 / (2.0 / rn - dot(v, v) / mu);
        Self {
            r0: r,
            v0: v,
            r0n: rn,
            a,
            n: (mu / (a * a * a)).sqrt(),
            ec0: 1.0 - rn / a,
            es0: dot(r, v) / (mu * a).sqrt(),
        }
    }

    pub fn e(&self) -> f64 {
        self.ec0.hypot(self.es0)
    }

    pub fn state(&self, t: f64, mu: f64) -> [f64; 6] {
        // n t = dE - ec0 sin dE + es0 (1 - cos dE)
        let m = self.n * t;
        let mut de = m;
        for _ in 0..60 {
            let (s, c) = de.sin_cos();
            let f = de - self.ec0 * s + self.es0 * (1.0 - c) - m;
            let fp = 1.0 - self.ec0 * c + self.es0 * s;
            let d = f / fp;
            de -= d;
            if d.abs() < 1e-15 {
                break;
            }
        }
        let (s, c) = de.sin_cos();
        let a = self.a;
        let r = a + (self.r0n - a) * c + self.es0 * a * s;
        let f = 1.0 - a / self.r0n * (1.0 - c);
        let g = t - (de - s) / self.n;
        let fd = -(mu * a).sqrt() / (r * self.r0n) * s;
        let gd = 1.0 - a / r * (1.0 - c);
        let mut out = [0.0; 6];
        for i in 0..3 {
            out[i] = f * self.r0[i] + g * self.v0[i];
            out[3 + i] = fd * self.r0[i] + gd * self.v0[i];
        }
        out
    }
}
