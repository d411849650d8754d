//! Quaternion kinematics: agreement with the SO(3) conventions, exact step, norm kept.

use crate::common::{Rng, max_abs_diff};
use plant_physics::nalgebra::{Matrix3, Vector3};
use plant_physics::{quat, so3};

const N: usize = 1000;

#[test]
fn product_composes_rotations_and_conjugate_inverts() {
    let mut rng = Rng::new(11);
    for _ in 0..N {
        let (a, b) = (rng.quat(), rng.quat());
        let ab = so3::rotation_from_quat(&quat::mul(&a, &b));
        let ra_rb = so3::rotation_from_quat(&a) * so3::rotation_from_quat(&b);
        assert!(max_abs_diff(&ab, &ra_rb) < 1e-14);
        let e = quat::mul(&a, &quat::conj(&a));
        assert!((e[0] - 1.0).abs() < 1e-15 && e[1..].iter().all(|x| x.abs() < 1e-15));
    }
}

#[test]
fn euler_conversion_matches_so3() {
    let mut rng = Rng::new(12);
    for _ in 0..N {
        let (r, p, y) = (rng.uniform(-3.1, 3.1), rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1));
        let q = quat::from_euler_zyx(r, p, y);
        assert!(q[0] >= 0.0);
        assert!((quat::norm(&q) - 1.0).abs() < 1e-15);
        let m = so3::rotation_from_euler_zyx(r, p, y);
        assert!(max_abs_diff(&so3::rotation_from_quat(&q), &m) < 1e-14);
        let e = quat::euler_zyx(&q);
        assert!((e - Vector3::new(r, p, y)).amax() < 1e-12, "{e:?} vs {r} {p} {y}");
    }
}

#[test]
fn derivative_is_r_hat_omega() {
    // d/dt R(q(t)) = R hat(omega): compare the central difference of R along q' with R hat(omega).
    let mut rng = Rng::new(13);
    for _ in 0..N {
        let q = rng.quat();
        let w = rng.unit_vector() * rng.uniform(0.0, 5.0);
        let dq = quat::derivative(&q, &w);
        // tangent to the unit sphere
        let dot: f64 = (0..4).map(|i| q[i] * dq[i]).sum();
        assert!(dot.abs() < 1e-14);
        let h = 1e-6;
        let qp: [f64; 4] = std::array::from_fn(|i| q[i] + h * dq[i]);
        let qm: [f64; 4] = std::array::from_fn(|i| q[i] - h * dq[i]);
        let dr: Matrix3<f64> = (so3::rotation_from_quat(&qp) - so3::rotation_from_quat(&qm)) / (2.0 * h);
        let expect = so3::rotation_from_quat(&q) * so3::hat(&w);
        assert!(max_abs_diff(&dr, &expect) < 1e-8, "{dr} vs {expect}");
    }
}

#[test]
fn exp_step_is_exact_for_constant_rate_and_keeps_the_norm() {
    let mut rng = Rng::new(14);
    for _ in 0..N {
        let q = rng.quat();
        let w = rng.unit_vector() * rng.uniform(0.0, 10.0);
        let dt = rng.uniform(0.0, 0.3);
        let q1 = quat::exp_step(&q, &w, dt);
        let expect = so3::rotation_from_quat(&q) * so3::exp(&(w * dt));
        assert!(max_abs_diff(&so3::rotation_from_quat(&q1), &expect) < 1e-13);
        assert!((quat::norm(&q1) - 1.0).abs() < 1e-14);
    }
    // many steps: the norm drifts by round-off only (measured 4.2e-11 after 10^6 steps),
    // and one normalize() puts it back
    let mut q = quat::IDENTITY;
    let w = Vector3::new(0.3, -2.0, 1.1);
    for _ in 0..1_000_000 {
        q = quat::exp_step(&q, &w, 1e-3);
    }
    assert!((quat::norm(&q) - 1.0).abs() < 1e-10, "{}", quat::norm(&q));
    assert!((quat::norm(&quat::normalize(&q)) - 1.0).abs() < 1e-15);
}

#[test]
fn rotate_and_inverse_agree_with_the_matrix() {
    let mut rng = Rng::new(15);
    for _ in 0..N {
        let q = rng.quat();
        let v = rng.unit_vector() * 3.0;
        let r = so3::rotation_from_quat(&q);
        assert!((quat::rotate(&q, &v) - r * v).amax() < 1e-14);
        assert!((quat::rotate_inverse(&q, &v) - r.transpose() * v).amax() < 1e-14);
    }
    assert_eq!(quat::normalize(&[0.0; 4]), quat::IDENTITY);
    assert_eq!(quat::canonical(&[-1.0, 0.0, 0.0, 0.0]), quat::IDENTITY);
}
