//! Geodetic coordinates on an oblate ellipsoid (Earth-fixed frame).

use dyncomp_math::Vec3;

use crate::FramesError;

/// Check an ellipsoid's parameters (r_eq > 0, 1/f > 1, both finite).
pub fn check_ellipsoid(r_eq: f64, flattening_inv: f64) -> Result<(), FramesError> {
    if !(r_eq.is_finite() && r_eq > 0.0 && flattening_inv.is_finite() && flattening_inv > 1.0) {
        return Err(FramesError::BadEllipsoid {
            r_eq,
            flattening_inv,
        });
    }
    Ok(())
}

/// Geodetic latitude, longitude [rad] and height [m] of an Earth-fixed position, by Bowring's
/// parametric-latitude iteration (Bowring 1976, Survey Review 23, 323) run to convergence
/// (no parameter checks here: see [`check_ellipsoid`]);
/// height as the projection of r - r_foot on the normal, valid at the poles.
pub fn geodetic_from_ecef(r_ecef: Vec3, r_eq: f64, flattening_inv: f64) -> (f64, f64, f64) {
    let f = 1.0 / flattening_inv;
    let a = r_eq;
    let b = a * (1.0 - f);
    let e2 = f * (2.0 - f);
    let ep2 = e2 / ((1.0 - f) * (1.0 - f));
    let [x, y, z] = r_ecef;
    let p = x.hypot(y);
    let lon = if p == 0.0 { 0.0 } else { y.atan2(x) };
    if p == 0.0 {
        // On the polar axis (including the centre, reported as the north pole at -b).
        let lat = if z < 0.0 {
            -std::f64::consts::FRAC_PI_2
        } else {
            std::f64::consts::FRAC_PI_2
        };
        return (lat, lon, z.abs() - b);
    }
    // Parametric latitude beta: tan(beta) = (1 - f) tan(lat).
    let mut beta = z.atan2((1.0 - f) * p);
    let mut lat = 0.0;
    for _ in 0..20 {
        let (sb, cb) = beta.sin_cos();
        let lat_new = (z + ep2 * b * sb * sb * sb).atan2(p - e2 * a * cb * cb * cb);
        let (sl, cl) = lat_new.sin_cos();
        let beta_new = ((1.0 - f) * sl).atan2(cl);
        let converged = (lat_new - lat).abs() < 1e-15 && (beta_new - beta).abs() < 1e-15;
        lat = lat_new;
        beta = beta_new;
        if converged {
            break;
        }
    }
    let (sl, cl) = lat.sin_cos();
    // h = (p - N cos lat) cos lat + (z - N (1 - e^2) sin lat) sin lat, the two residuals
    // formed with fused multiply-adds (no cancellation error beyond the rounding of N, sin, cos).
    let n = a / (1.0 - e2 * sl * sl).sqrt();
    let h = n.mul_add(-cl, p) * cl + (n * (1.0 - e2)).mul_add(-sl, z) * sl;
    (lat, lon, h)
}

/// Earth-fixed position [m] of geodetic latitude, longitude [rad] and height [m]:
/// N = a / sqrt(1 - e^2 sin^2 lat), r = ((N+h) cos lat cos lon, (N+h) cos lat sin lon,
/// (N (1-e^2) + h) sin lat) (Explanatory Supplement 1992 eq. 4.22-1).
pub fn ecef_from_geodetic(lat: f64, lon: f64, alt: f64, r_eq: f64, flattening_inv: f64) -> Vec3 {
    let f = 1.0 / flattening_inv;
    let e2 = f * (2.0 - f);
    let (sl, cl) = lat.sin_cos();
    let (so, co) = lon.sin_cos();
    let n = r_eq / (1.0 - e2 * sl * sl).sqrt();
    [
        (n + alt) * cl * co,
        (n + alt) * cl * so,
        (n * (1.0 - e2) + alt) * sl,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: f64 = 6378137.0;
    const FINV: f64 = 298.257223563;

    #[test]
    fn round_trip_grid_including_poles_and_equator() {
        let mut worst = 0.0f64;
        let lats = [
            -90.0, -89.999999, -60.0, -1e-9, 0.0, 1e-9, 30.0, 51.6, 89.9999999, 90.0,
        ];
        let lons = [-180.0, -45.0, 0.0, 90.0, 179.9];
        // Up to 1000 km: beyond 8.4e6 m a coordinate's ulp (1.9e-9 m) exceeds the 1e-9 m goal.
        let alts = [-5000.0, 0.0, 400e3, 1000e3];
        for &la in &lats {
            for &lo in &lons {
                for &h in &alts {
                    let (lat, lon) = (
                        la * std::f64::consts::PI / 180.0,
                        lo * std::f64::consts::PI / 180.0,
                    );
                    let r = ecef_from_geodetic(lat, lon, h, A, FINV);
                    let (lat2, lon2, h2) = geodetic_from_ecef(r, A, FINV);
                    let r2 = ecef_from_geodetic(lat2, lon2, h2, A, FINV);
                    let d =
                        ((r2[0] - r[0]).powi(2) + (r2[1] - r[1]).powi(2) + (r2[2] - r[2]).powi(2))
                            .sqrt();
                    let e = d.max((h2 - h).abs()).max((lat2 - lat).abs() * A);
                    if e > 1e-9 {
                        println!(
                            "la {la} lo {lo} h {h}: d {d:e} dh {:e} dlat*A {:e}",
                            h2 - h,
                            (lat2 - lat) * A
                        );
                    }
                    worst = worst.max(d).max((h2 - h).abs());
                    // Latitude accuracy expressed as a distance on the surface.
                    worst = worst.max((lat2 - lat).abs() * A);
                }
            }
        }
        println!(
            "geodetic round trip (h <= 1000 km) worst position/height/latitude error {worst:.3e} m"
        );
        assert!(worst <= 1e-9);
        // At GEO distance one ulp of a coordinate is 7.5e-9 m: check relative accuracy there.
        let r = ecef_from_geodetic(0.3, 1.0, 35786e3, A, FINV);
        let (lat, lon, h) = geodetic_from_ecef(r, A, FINV);
        let r2 = ecef_from_geodetic(lat, lon, h, A, FINV);
        let rel = (0..3).map(|i| (r2[i] - r[i]).abs()).fold(0.0, f64::max) / 42164e3;
        println!("GEO round trip relative error {rel:.2e}");
        assert!(rel < 1e-15);
    }

    #[test]
    fn analytic_points() {
        // Equator: x = a + h exactly; pole: z = b + h.
        let (lat, lon, h) = geodetic_from_ecef([A + 1000.0, 0.0, 0.0], A, FINV);
        println!("equator: lat {lat:e} lon {lon:e} h-1000 {:e}", h - 1000.0);
        assert!(lat.abs() < 1e-18 && lon == 0.0 && (h - 1000.0).abs() < 1e-9);
        let b = A * (1.0 - 1.0 / FINV);
        let (lat, _, h) = geodetic_from_ecef([0.0, 0.0, -(b + 2000.0)], A, FINV);
        println!(
            "south pole: lat+pi/2 {:e} h-2000 {:e}",
            lat + std::f64::consts::FRAC_PI_2,
            h - 2000.0
        );
        assert!((h - 2000.0).abs() < 1e-9 && lat == -std::f64::consts::FRAC_PI_2);
        assert!(check_ellipsoid(A, 0.5).is_err() && check_ellipsoid(A, FINV).is_ok());
    }
}
