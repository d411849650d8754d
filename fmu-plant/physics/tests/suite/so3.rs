//! SO(3) utilities: round trips, conventions, accuracy near 0 and pi, checks.

use std::f64::consts::{FRAC_PI_2, PI};

use crate::common::{Rng, max_abs_diff};
use plant_physics::nalgebra::{Matrix3, Vector3};
use plant_physics::so3::*;

const N: usize = 2000;

#[test]
fn hat_vee_are_inverse_and_hat_is_cross_product() {
    let mut rng = Rng::new(1);
    for _ in 0..N {
        let w = rng.unit_vector() * rng.uniform(0.0, 10.0);
        let x = rng.unit_vector() * rng.uniform(0.0, 10.0);
        assert_eq!(vee(&hat(&w)), w);
        assert!((hat(&w) * x - w.cross(&x)).amax() < 1e-13);
        assert_eq!(hat(&w).transpose(), -hat(&w));
    }
    // vee takes the skew part: symmetric additions are ignored.
    let w = Vector3::new(1.0, -2.0, 3.0);
    let sym = Matrix3::new(1.0, 2.0, 3.0, 2.0, 5.0, 6.0, 3.0, 6.0, 9.0);
    assert_eq!(vee(&(hat(&w) + sym)), w);
}

#[test]
fn exp_is_a_rotation_and_matches_rodrigues_and_axis_angle() {
    let mut rng = Rng::new(2);
    for i in 0..N {
        let scale = [1e-12, 1e-6, 1e-3, 0.05, 0.0999, 0.1001, 1.0, 3.0, 3.1, 6.0][i % 10];
        let w = rng.unit_vector() * scale * rng.uniform(0.5, 1.0);
        let r = exp(&w);
        assert!(orthonormality_error(&r) < 4e-15, "{w:?}");
        assert!((r.determinant() - 1.0).abs() < 4e-15);
        // exp(w) leaves the axis fixed and rotates a perpendicular vector by |w|.
        assert!((r * w - w).amax() < 1e-15 * (1.0 + w.norm()));
        let th = w.norm();
        let n = w / th;
        let (s, c) = th.sin_cos();
        let reference = Matrix3::identity() * c + hat(&n) * s + n * n.transpose() * (1.0 - c);
        assert!(max_abs_diff(&r, &reference) < 4e-15, "{w:?}");
    }
}

#[test]
fn exp_is_accurate_near_zero_and_continuous_at_series_switch() {
    let mut rng = Rng::new(3);
    for _ in 0..N {
        // Below 1e-4 the 4-term series I + W + W^2/2 + W^3/6 is exact to < 1e-17.
        let w = rng.unit_vector() * 10f64.powf(rng.uniform(-12.0, -4.0));
        let wh = hat(&w);
        let series = Matrix3::identity() + wh + wh * wh / 2.0 + wh * wh * wh / 6.0;
        assert!(max_abs_diff(&exp(&w), &series) < 2.5e-16, "{w:?}");
        // The rotation vector is recovered with full relative precision.
        let back = log(&exp(&w));
        assert!((back - w).norm() <= 2e-15 * w.norm(), "{w:?} -> {back:?}");
    }
    // Both sides of the series switch at 0.1 rad agree with the trigonometric formula.
    let n = Vector3::new(0.3, -0.4, 0.5).normalize();
    for th in [0.1 - 1e-13, 0.1, 0.1 + 1e-13, 0.05, 0.0999999] {
        let (s, c) = f64::sin_cos(th);
        let reference = Matrix3::identity() * c + hat(&n) * s + n * n.transpose() * (1.0 - c);
        let d = max_abs_diff(&exp(&(n * th)), &reference);
        assert!(d < 3e-16, "{th}: {d:e}");
    }
}

#[test]
fn log_exp_round_trips() {
    let mut rng = Rng::new(4);
    for i in 0..N {
        // |w| < pi: log(exp(w)) = w, including close to pi.
        let th = match i % 4 {
            0 => rng.uniform(0.0, 1e-3),
            1 => rng.uniform(0.0, PI),
            2 => PI - 10f64.powf(rng.uniform(-7.0, -1.0)),
            _ => rng.uniform(2.5, PI),
        };
        let w = rng.unit_vector() * th;
        let back = log(&exp(&w));
        assert!((back - w).norm() < 2e-15 * (1.0 + th), "{w:?} -> {back:?}");
        // exp(log R) = R for arbitrary rotations.
        let r = rng.rotation();
        let lr = log(&r);
        assert!(lr.norm() <= PI + 1e-15);
        assert!(max_abs_diff(&exp(&lr), &r) < 4e-15);
    }
    // Exact half turns: either sign of the axis is fine.
    for axis in [Vector3::x(), Vector3::y(), Vector3::z(), Vector3::new(1.0, 1.0, 0.0)] {
        let r = rotation_about_axis(&axis, PI);
        let l = log(&r);
        assert!((l.norm() - PI).abs() < 1e-14);
        assert!(max_abs_diff(&exp(&l), &r) < 1e-15);
    }
    assert_eq!(log(&Matrix3::identity()), Vector3::zeros());
}

#[test]
fn quaternion_round_trips_and_convention() {
    let mut rng = Rng::new(5);
    for _ in 0..N {
        let q = rng.quat();
        let qpos = if q[0] < 0.0 { q.map(|x| -x) } else { q };
        let r = rotation_from_quat(&q);
        assert!(orthonormality_error(&r) < 4e-15);
        let q2 = quat_from_rotation(&r);
        assert!(q2[0] >= 0.0);
        let d = (0..4).map(|k| (q2[k] - qpos[k]).abs()).fold(0.0, f64::max);
        // At w ~ 0 the sign is ambiguous.
        let d_alt = (0..4).map(|k| (q2[k] + qpos[k]).abs()).fold(0.0, f64::max);
        assert!(d < 2e-15 || (qpos[0] < 1e-12 && d_alt < 2e-15), "{q:?} vs {q2:?}");
        let r2 = rotation_from_quat(&q2);
        assert!(max_abs_diff(&r, &r2) < 4e-15);
        // Non-unit quaternions are normalised.
        let r3 = rotation_from_quat(&q.map(|x| 3.7 * x));
        assert!(max_abs_diff(&r, &r3) < 4e-15);
    }
    // Scalar-first, Hamilton, active world_from_body: q = (cos a/2, sin a/2 n).
    let n = Vector3::new(1.0, -2.0, 2.0) / 3.0;
    let a = 0.7_f64;
    let q = [
        (a / 2.0).cos(),
        (a / 2.0).sin() * n.x,
        (a / 2.0).sin() * n.y,
        (a / 2.0).sin() * n.z,
    ];
    assert!(max_abs_diff(&rotation_from_quat(&q), &rotation_about_axis(&n, a)) < 1e-15);
    // Yaw by +90 deg maps body forward (b1) to world East (e2) in NED.
    let yaw90 = rotation_from_quat(&[0.5f64.sqrt(), 0.0, 0.0, 0.5f64.sqrt()]);
    assert!((yaw90 * Vector3::x() - Vector3::y()).amax() < 1e-15);
    assert_eq!(rotation_from_quat(&[0.0; 4]), Matrix3::identity());
    // Every Shepperd branch: rotations by ~pi about each axis.
    for axis in [Vector3::x(), Vector3::y(), Vector3::z()] {
        let r = rotation_about_axis(&axis, 3.0);
        let q = quat_from_rotation(&r);
        assert!(max_abs_diff(&rotation_from_quat(&q), &r) < 4e-16 * 8.0);
    }
}

#[test]
fn euler_convention_matches_rz_ry_rx() {
    let mut rng = Rng::new(6);
    for _ in 0..N {
        let (phi, theta, psi) = (
            rng.uniform(-PI, PI),
            rng.uniform(-FRAC_PI_2, FRAC_PI_2),
            rng.uniform(-PI, PI),
        );
        let rz = rotation_about_axis(&Vector3::z(), psi);
        let ry = rotation_about_axis(&Vector3::y(), theta);
        let rx = rotation_about_axis(&Vector3::x(), phi);
        let r = rotation_from_euler_zyx(phi, theta, psi);
        assert!(max_abs_diff(&r, &(rz * ry * rx)) < 4e-15);
    }
    // Pure pitch up (nose up, theta > 0) lifts the nose: b1 gets a negative Down component.
    let r = rotation_from_euler_zyx(0.0, 0.3, 0.0);
    assert!((r * Vector3::x()).z < 0.0);
}

#[test]
fn euler_round_trips_including_gimbal_lock() {
    let mut rng = Rng::new(7);
    for i in 0..N {
        let (phi, psi) = (rng.uniform(-PI, PI), rng.uniform(-PI, PI));
        let theta = match i % 3 {
            0 => rng.uniform(-FRAC_PI_2 + 1e-3, FRAC_PI_2 - 1e-3),
            1 => FRAC_PI_2 * if rng.unit() < 0.5 { 1.0 } else { -1.0 },
            _ => (FRAC_PI_2 - 10f64.powf(rng.uniform(-15.0, -3.0))) * if rng.unit() < 0.5 { 1.0 } else { -1.0 },
        };
        let r = rotation_from_euler_zyx(phi, theta, psi);
        let e = euler_zyx_from_rotation(&r);
        assert!(e.iter().all(|x| x.is_finite()));
        assert!(e.y.abs() <= FRAC_PI_2 && e.x.abs() <= PI && e.z.abs() <= PI);
        let r2 = rotation_from_euler_zyx(e.x, e.y, e.z);
        assert!(max_abs_diff(&r, &r2) < 4e-15, "{phi} {theta} {psi} -> {e:?}");
        if i % 3 == 0 {
            // Away from gimbal lock the angles themselves come back.
            assert!((e - Vector3::new(phi, theta, psi)).amax() < 1e-12, "{e:?}");
        }
        if i % 3 == 1 {
            // Exactly at gimbal lock roll is set to zero.
            assert_eq!(e.x, 0.0);
        }
    }
    // R -> euler -> R for arbitrary rotations.
    for _ in 0..N {
        let r = rng.rotation();
        let e = euler_zyx_from_rotation(&r);
        assert!(max_abs_diff(&rotation_from_euler_zyx(e.x, e.y, e.z), &r) < 4e-15);
    }
}

#[test]
fn check_rotation_reports_which_property_fails() {
    assert!(check_rotation(&Matrix3::identity(), 1e-12).is_ok());
    let mut rng = Rng::new(8);
    for _ in 0..100 {
        assert!(check_rotation(&rng.rotation(), 1e-13).is_ok());
    }
    let e = check_rotation(&(Matrix3::identity() * 1.01), 1e-9).unwrap_err();
    assert!(e.contains("not orthonormal") && e.contains("determinant"), "{e}");
    let e = check_rotation(&Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0)), 1e-9).unwrap_err();
    assert!(!e.contains("orthonormal") && e.contains("reflection"), "{e}");
    let mut m = Matrix3::identity();
    m[(0, 1)] = f64::NAN;
    assert!(check_rotation(&m, 1.0).unwrap_err().contains("non-finite"));
    // A shear with det 1 fails only orthonormality.
    let mut shear = Matrix3::identity();
    shear[(0, 1)] = 1e-3;
    let e = check_rotation(&shear, 1e-6).unwrap_err();
    assert!(e.contains("not orthonormal") && !e.contains("determinant"), "{e}");
}

#[test]
fn reorthonormalize_converges_quadratically() {
    let mut rng = Rng::new(9);
    for _ in 0..200 {
        let r = rng.rotation();
        let mut noise = Matrix3::zeros();
        for x in noise.iter_mut() {
            *x = rng.uniform(-1e-5, 1e-5);
        }
        let bad = r + noise;
        let e0 = orthonormality_error(&bad);
        let once = reorthonormalize(&bad);
        let e1 = orthonormality_error(&once);
        assert!(e1 < 3.0 * e0 * e0 + 1e-15, "{e0} -> {e1}");
        let twice = reorthonormalize(&once);
        assert!(orthonormality_error(&twice) < 2e-15);
        // The correction is towards the polar factor, i.e. it stays close to r.
        assert!(max_abs_diff(&twice, &r) < 1e-4);
        assert!((twice.determinant() - 1.0).abs() < 2e-15);
    }
}

#[test]
fn dexp_and_dexp_inv_are_inverse_and_differentiate_exp() {
    let mut rng = Rng::new(10);
    for i in 0..N {
        let th = [1e-9, 1e-3, 0.05, 0.0999, 0.1001, 0.5, 1.5, 3.0][i % 8] * rng.uniform(0.8, 1.0);
        let sigma = rng.unit_vector() * th;
        let v = rng.unit_vector() * rng.uniform(0.1, 5.0);
        let a = dexp_inv(&sigma, &dexp(&sigma, &v));
        let b = dexp(&sigma, &dexp_inv(&sigma, &v));
        assert!((a - v).amax() < 1e-14 * v.norm() / (1.0 - th / 6.3));
        assert!((b - v).amax() < 1e-14 * v.norm() / (1.0 - th / 6.3));
    }
    // exp(sigma)^T d/ds exp(sigma + s delta) = hat(dexp(-sigma, delta)): the property the
    // RKMK integrator relies on (sigma' = dexp_inv(-sigma, omega) gives R' = R hat(omega)).
    for _ in 0..200 {
        let sigma = rng.unit_vector() * rng.uniform(0.0, 2.5);
        let delta = rng.unit_vector();
        let h = 1e-5;
        let d = (exp(&(sigma + delta * h)) - exp(&(sigma - delta * h))) / (2.0 * h);
        let body = exp(&sigma).transpose() * d;
        assert!((vee(&body) - dexp(&(-sigma), &delta)).amax() < 1e-9);
        assert!((body + body.transpose()).amax() < 1e-9);
        let spatial = d * exp(&sigma).transpose();
        assert!((vee(&spatial) - dexp(&sigma, &delta)).amax() < 1e-9);
        // And the inverse: moving sigma along dexp_inv(-sigma, omega) rotates with body rate omega.
        let omega = rng.unit_vector() * 2.0;
        let ds = dexp_inv(&(-sigma), &omega);
        let d2 = (exp(&(sigma + ds * h)) - exp(&(sigma - ds * h))) / (2.0 * h);
        assert!((exp(&sigma).transpose() * d2 - hat(&omega)).amax() < 1e-9);
    }
}

#[test]
fn rotation_about_axis_degenerate_axis_is_identity() {
    assert_eq!(rotation_about_axis(&Vector3::zeros(), 1.0), Matrix3::identity());
    assert_eq!(
        rotation_about_axis(&Vector3::new(f64::NAN, 0.0, 0.0), 1.0),
        Matrix3::identity()
    );
    let r = rotation_about_axis(&Vector3::new(0.0, 0.0, 5.0), FRAC_PI_2);
    assert!((r * Vector3::x() - Vector3::y()).amax() < 4e-16);
}
