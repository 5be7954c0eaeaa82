//! Helpers shared by the dyncomp_dynamics integration tests.

#[allow(dead_code)] // not every test binary uses it
pub mod kepler;

use dyncomp_math::{norm, Mat3, Vec3};

/// Point-mass gravity gradient d a/d r = mu (3 r r^T / r^5 - I / r^3) [1/s^2], written out
/// independently of dyncomp_gravity (the reference the torque tests compare with).
#[allow(dead_code)] // not every test binary uses it
pub fn point_mass_gradient(mu: f64, r: Vec3) -> Mat3 {
    let rn = norm(r);
    let (k5, k3) = (mu / rn.powi(5), mu / rn.powi(3));
    let mut g = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            g[i][j] = 3.0 * k5 * r[i] * r[j] - if i == j { k3 } else { 0.0 };
        }
    }
    g
}
