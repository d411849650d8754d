//! The configuration error on S^2 and the transport map (seed 000, eq. 8-16).
//!
//! With `c = q_d . q = cos(theta)` (`theta` the geodesic distance):
//!
//! ```text
//! Psi(q, q_d)       = 2 - (2/sqrt 2) sqrt(1 + c) = 2 (1 - cos(theta/2))          eq. (8)
//! d1 Psi(q, q_d)    = q x (q x q_d) / (sqrt 2 sqrt(1 + c)) = (c q - q_d)/N        eq. (10)
//! d2 Psi(q, q_d)    = q_d x (q_d x q) / (sqrt 2 sqrt(1 + c)) = (c q_d - q)/N      (by symmetry)
//! T(q, q_d) v       = (q_d x v) x q,   v in T_{q_d} S^2                          eq. (13)
//! N = sqrt(2 (1 + c)) = |q + q_d|     (unit vectors; Psi = 2 - |q + q_d| = |q - q_d|^2/(2 + |q + q_d|))
//! ```
//!
//! `d1 Psi` is the Riemannian gradient in `q` (the Euclidean gradient
//! `-q_d / N` projected onto `T_q S^2`); `|d1 Psi|^2 = (1 - c)/2 = sin^2(theta/2)`, so with
//! `u = cos(theta/2)`: `|e_q|^2 = (1 - u)(1 + u) <= 2 (1 - u) = Psi <= 2 (1 - u)(1 + u)`,
//! eq. (12), for every `q` with `Psi < 2`, equality of the right-hand side only at
//! `q = q_d` and in the limit `Psi -> 2`. The pull-back identity eq. (14),
//! `<d1 Psi, T v> = -<d2 Psi, v>`, holds exactly: `T v = c v - (v.q) q_d` and
//! `<c q - q_d, c v - (v.q) q_d> = v.q` for `v . q_d = 0`.
//!
//! At the antipode `q = -q_d` (`Psi = 2`) the gradient has no direction: the seed excludes it
//! (the open-dense set `Psi^-1[0, 2)`); [`d1_psi`] returns `None` there.

use nalgebra::Vector3;

/// Below this `1 + q_d.q` the gradient is treated as undefined (antipodal).
pub const ANTIPODE_EPS: f64 = 1e-12;

/// `Psi(q, q_d)`, eq. (8), in `[0, 2]`.
pub fn psi(q: &Vector3<f64>, qd: &Vector3<f64>) -> f64 {
    // For unit vectors sqrt(2 (1 + c)) = |q + q_d| and |q + q_d|^2 + |q - q_d|^2 = 4, so
    // Psi = 2 - |q + q_d| = |q - q_d|^2 / (2 + |q + q_d|): exactly 0 at q = q_d and
    // accurate for small errors.
    ((q - qd).norm_squared() / (2.0 + (q + qd).norm())).min(2.0)
}

/// `d1 Psi(q, q_d)`, eq. (10) (`e_q`, eq. 11), or `None` at the antipode.
pub fn d1_psi(q: &Vector3<f64>, qd: &Vector3<f64>) -> Option<Vector3<f64>> {
    // sqrt 2 sqrt(1 + c) = |q + q_d| (accurate near the antipode)
    let n = (q + qd).norm();
    (0.5 * n * n > ANTIPODE_EPS).then(|| q.cross(&q.cross(qd)) / n)
}

/// `d2 Psi(q, q_d)`, the gradient in `q_d` (on `T_{q_d} S^2`), or `None` at the antipode.
pub fn d2_psi(q: &Vector3<f64>, qd: &Vector3<f64>) -> Option<Vector3<f64>> {
    d1_psi(qd, q)
}

/// The transport map `T(q, q_d) v = (q_d x v) x q`, eq. (13).
pub fn transport(q: &Vector3<f64>, qd: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    qd.cross(v).cross(q)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic PRNG (SplitMix64), uniform in [0, 1).
    fn rng(seed: &mut u64) -> f64 {
        *seed = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = *seed;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform on S^2 (Archimedes: z uniform, azimuth uniform).
    fn unit(seed: &mut u64) -> Vector3<f64> {
        let z = 2.0 * rng(seed) - 1.0;
        let a = 2.0 * std::f64::consts::PI * rng(seed);
        let s = (1.0 - z * z).sqrt();
        Vector3::new(s * a.cos(), s * a.sin(), z)
    }

    fn tangent(seed: &mut u64, at: &Vector3<f64>) -> Vector3<f64> {
        let v = Vector3::new(rng(seed) - 0.5, rng(seed) - 0.5, rng(seed) - 0.5) * 4.0;
        v - at * at.dot(&v)
    }

    #[test]
    fn psi_range_and_zero_set_eq_9() {
        let mut seed = 3u64;
        let mut top: f64 = 0.0;
        for _ in 0..100_000 {
            let (q, qd) = (unit(&mut seed), unit(&mut seed));
            let p = psi(&q, &qd);
            assert!((0.0..=2.0).contains(&p), "Psi = {p}");
            top = top.max(p);
            if p == 0.0 {
                assert!((q - qd).norm() < 1e-7);
            }
            // Psi = 0 iff q = q_d: Psi >= (1 - cos)/2 = |q - q_d|^2/4 > 0 away from q_d
            assert!(
                p >= (q - qd).norm_squared() / 4.0 * (1.0 - 1e-12) - 1e-15,
                "{p} {}",
                (q - qd).norm()
            );
            assert_eq!(psi(&q, &q), 0.0);
        }
        assert!(top > 1.99, "the samples reach near the antipode ({top})");
        let q = Vector3::new(0.0, 0.6, -0.8);
        assert_eq!(psi(&q, &-q), 2.0);
        assert!(d1_psi(&q, &-q).is_none());
    }

    #[test]
    fn lemma_eq_12_bounds_psi_by_the_gradient() {
        let mut seed = 9u64;
        for _ in 0..100_000 {
            let (q, qd) = (unit(&mut seed), unit(&mut seed));
            let Some(e) = d1_psi(&q, &qd) else { continue };
            let p = psi(&q, &qd);
            let e2 = e.norm_squared();
            let tol = 1e-12;
            assert!(e2 <= p + tol, "|e_q|^2 = {e2} > Psi = {p}");
            assert!(p <= 2.0 * e2 + tol, "Psi = {p} > 2 |e_q|^2 = {}", 2.0 * e2);
            // e_q is tangent at q
            assert!(e.dot(&q).abs() < 1e-12);
        }
    }

    #[test]
    fn gradients_match_finite_differences_and_the_transport_identity_eq_14_16() {
        let mut seed = 21u64;
        let h = 1e-6;
        for _ in 0..2000 {
            let (q, qd) = (unit(&mut seed), unit(&mut seed));
            if q.dot(&qd) < -0.99 {
                continue;
            }
            let (v, vd) = (tangent(&mut seed, &q), tangent(&mut seed, &qd));
            // curves on S^2 through q and q_d with velocities v, v_d (exponential map)
            let curve = |p: &Vector3<f64>, w: &Vector3<f64>, t: f64| {
                let n = w.norm();
                if n == 0.0 {
                    *p
                } else {
                    p * (n * t).cos() + w / n * (n * t).sin()
                }
            };
            let dpsi = (psi(&curve(&q, &v, h), &curve(&qd, &vd, h)) - psi(&curve(&q, &v, -h), &curve(&qd, &vd, -h)))
                / (2.0 * h);
            let e1 = d1_psi(&q, &qd).unwrap();
            let e2 = d2_psi(&q, &qd).unwrap();
            // eq. (16), first line: d/dt Psi = d1 Psi . q' + d2 Psi . q_d'
            assert!(
                (dpsi - (e1.dot(&v) + e2.dot(&vd))).abs() < 1e-6 * (1.0 + dpsi.abs()),
                "{dpsi}"
            );
            // eq. (14): T^*(d1 Psi) = -d2 Psi, i.e. <d1 Psi, T v_d> = -<d2 Psi, v_d>
            let tv = transport(&q, &qd, &vd);
            assert!((e1.dot(&tv) + e2.dot(&vd)).abs() < 1e-12 * (1.0 + vd.norm()));
            // T maps into T_q S^2
            assert!(tv.dot(&q).abs() < 1e-12 * (1.0 + vd.norm()));
            // eq. (16), second line: d/dt Psi = d1 Psi . (q' - T q_d')
            assert!((dpsi - e1.dot(&(v - tv))).abs() < 1e-6 * (1.0 + dpsi.abs()));
        }
        // T(q_d, q_d) is the identity on T_{q_d} S^2
        let qd = Vector3::new(0.0, 0.0, -1.0);
        let v = Vector3::new(0.3, -0.7, 0.0);
        assert!((transport(&qd, &qd, &v) - v).norm() < 1e-15);
    }
}
