//! The reduced models: seed 003's equations, skew Coriolis, dissipative damping, agreement
//! with the 6-DOF model in single-plane motion, REMUS propeller and fins.

use marine::current::SplitMix64;
use marine::hydro::Damping;
use marine::nalgebra::Vector3;
use marine::reduced::{Auv5, Ship3};
use marine::remus::{Fins, Propeller};
use marine::{Vector6, Vehicle6, remus, rk4};
use plant_physics::quat;

fn uniform(r: &mut SplitMix64, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * (r.unit() - f64::EPSILON)
}

#[test]
fn ship3_diagonal_is_seed_003_section_3_2() {
    let s = Ship3::formation();
    let (m11, m22, m33) = (1.412, 1.982, 0.354);
    let (d11, d22, d33) = (3.436, 12.99, 0.864);
    let mut rng = SplitMix64(31);
    for _ in 0..500 {
        let nu = Vector3::new(
            uniform(&mut rng, -2.0, 2.0),
            uniform(&mut rng, -1.0, 1.0),
            uniform(&mut rng, -1.0, 1.0),
        );
        let (x, n) = (uniform(&mut rng, -5.0, 5.0), uniform(&mut rng, -1.0, 1.0));
        let a = s.nu_dot(&nu, &Vector3::new(x, 0.0, n));
        let (u, v, r) = (nu.x, nu.y, nu.z);
        let e = Vector3::new(
            m22 / m11 * v * r - d11 / m11 * u + x / m11,
            -m11 / m22 * u * r - d22 / m22 * v,
            (m11 - m22) / m33 * u * v - d33 / m33 * r + n / m33,
        );
        assert!((a - e).amax() < 1e-12, "{a} vs {e}");
    }
}

#[test]
fn ship3_coriolis_is_skew_and_damping_dissipative() {
    let mut rng = SplitMix64(32);
    for s in [Ship3::formation(), Ship3::cybership2()] {
        assert!((s.m - s.m.transpose()).amax() == 0.0);
        assert!(s.m.symmetric_eigen().eigenvalues.min() > 0.0);
        for _ in 0..5000 {
            let nu = Vector3::new(
                uniform(&mut rng, -2.0, 2.0),
                uniform(&mut rng, -1.0, 1.0),
                uniform(&mut rng, -1.5, 1.5),
            );
            let c = s.coriolis(&nu);
            assert!((c + c.transpose()).amax() < 1e-14);
            assert!(nu.dot(&(c * nu)).abs() < 1e-12);
            // the unforced energy rate is -nu^T D(nu) nu: negative over the whole box
            assert!(nu.dot(&(s.damping_matrix(&nu) * nu)) > 0.0, "{nu}");
        }
    }
    // CyberShip II inertia (REFERENCE.md): m - X_u' = 25.8, m - Y_v' = 33.8, m x_g = 1.0948,
    // I_z - N_r' = 2.76
    let c = Ship3::cybership2();
    assert!((c.m[(0, 0)] - 25.8).abs() < 1e-12 && (c.m[(1, 1)] - 33.8).abs() < 1e-12);
    assert!((c.m[(1, 2)] - 1.0948).abs() < 1e-12 && (c.m[(2, 2)] - 2.76).abs() < 1e-12);
}

#[test]
fn auv5_is_seed_003_section_3_1() {
    let a = Auv5::remus100();
    a.check().unwrap();
    let mut rng = SplitMix64(33);
    for _ in 0..500 {
        let x: [f64; 10] = std::array::from_fn(|i| uniform(&mut rng, -1.0, 1.0) * if i == 3 { 1.2 } else { 2.0 });
        let (m, n) = (uniform(&mut rng, -5.0, 5.0), uniform(&mut rng, -5.0, 5.0));
        let uc = 1.5;
        let d = a.derivative(&x, &[0.0, 0.0, 0.0, m, n], Some(uc));
        let [_, _, _, th, psi, _, v, w, q, r] = x;
        // the seed's horizontal and vertical subsystems
        let y_dot = uc * psi.sin() * th.cos() + v * psi.cos() + w * th.sin() * psi.sin();
        let z_dot = -uc * th.sin() + w * th.cos();
        let v_dot = -a.m11 / a.m22 * uc * r - a.d22 / a.m22 * v;
        let w_dot = a.m11 / a.m33 * uc * q - a.d33 / a.m33 * w;
        let q_dot = -(a.m11 - a.m33) / a.m55 * uc * w - a.d55 / a.m55 * q + m / a.m55;
        let r_dot = (a.m11 - a.m22) / a.m66 * uc * v - a.d66 / a.m66 * r + n / a.m66;
        let e = [y_dot, z_dot, q, r / th.cos(), 0.0, v_dot, w_dot, q_dot, r_dot];
        let got = [d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8], d[9]];
        for k in 0..9 {
            assert!(
                (got[k] - e[k]).abs() < 1e-12 * (1.0 + e[k].abs()),
                "{k}: {} vs {}",
                got[k],
                e[k]
            );
        }
    }
}

/// The 6-DOF model with the diagonal data of `a`: CG at CO, W = B, linear damping only.
fn six_dof_of(a: &Auv5) -> Vehicle6 {
    let r = remus::vehicle();
    let m = r.m;
    let i_g = marine::nalgebra::Matrix3::from_diagonal(&Vector3::new(1.0, a.m55 - 3.0, a.m66 - 3.0));
    let m_a = marine::Matrix6::from_diagonal(&Vector6::new(a.m11 - m, a.m22 - m, a.m33 - m, 0.5, 3.0, 3.0));
    let d = Damping::linear(Vector6::new(a.d11, a.d22, a.d33, 1.0, a.d55, a.d66));
    Vehicle6::new(m, Vector3::zeros(), Vector3::zeros(), i_g, m_a, r.w, r.w, d).unwrap()
}

#[test]
fn auv5_agrees_with_the_six_dof_model_in_single_plane_manoeuvres() {
    let a = Auv5::remus100();
    let v6 = six_dof_of(&a);
    let h = 0.005;
    let zero = Vector3::zeros();
    // (X, M, N) pairs: a horizontal turn, then a dive that stays clear of theta = +-90 deg
    // (where the 5-DOF Euler kinematics are singular)
    for (x_f, m_t, n_t) in [(3.0, 0.0, 0.5), (3.0, -0.02, 0.0)] {
        let mut x5 = [0.0, 0.0, 0.0, 0.0, 0.3, 1.0, 0.0, 0.0, 0.0, 0.0];
        let mut x6 = [0.0; 13];
        x6[3..7].copy_from_slice(&quat::from_euler_zyx(0.0, 0.0, 0.3));
        x6[7] = 1.0;
        let tau6 = Vector6::new(x_f, 0.0, 0.0, 0.0, m_t, n_t);
        for _ in 0..(6.0 / h) as usize {
            x5 = rk4::step(&x5, 0.0, h, |_, s| a.derivative(s, &[x_f, 0.0, 0.0, m_t, n_t], None));
            x6 = rk4::step(&x6, 0.0, h, |_, s| v6.derivative(s, &zero, &zero, &tau6));
            let q = quat::normalize(&[x6[3], x6[4], x6[5], x6[6]]);
            x6[3..7].copy_from_slice(&q);
            assert!(
                x5[3].abs() < 1.2,
                "pitch {} rad: too close to 90 deg for the 5-DOF kinematics",
                x5[3]
            );
        }
        let e = quat::euler_zyx(&[x6[3], x6[4], x6[5], x6[6]]);
        let six = [x6[0], x6[1], x6[2], e.y, e.z, x6[7], x6[8], x6[9], x6[11], x6[12]];
        x5[4] = marine::wrap_pi(x5[4]); // the 5-DOF yaw is not wrapped
        for k in 0..10 {
            assert!(
                (x5[k] - six[k]).abs() < 1e-9 * (1.0 + six[k].abs()),
                "state {k}: 5-DOF {} vs 6-DOF {}",
                x5[k],
                six[k]
            );
        }
        assert!(e.x.abs() < 1e-12 && x6[10].abs() < 1e-12, "no roll");
        assert!(
            x5[4].abs() > 0.5 || x5[3].abs() > 0.3,
            "the manoeuvre turns or pitches: {x5:?}"
        );
    }
}

#[test]
fn remus_propeller_follows_the_kt_law() {
    let p = Propeller::REMUS100;
    let n = 1525.0 * std::f64::consts::PI / 30.0; // rad/s
    let n_rps = 1525.0 / 60.0;
    for u in [0.0, 0.5, 1.5, 2.5] {
        let (t, q) = p.thrust_torque(n, u);
        let j = 0.944 * u / (n_rps * 0.14);
        let kt = 0.4566 + (0.1798 - 0.4566) / 0.6632 * j;
        let kq = 0.0700 + (0.0312 - 0.0700) / 0.6632 * j;
        let e = 1026.0 * 0.14f64.powi(4) * kt * n_rps * n_rps;
        assert!((t - e).abs() < 1e-10 * e, "{t} vs {e}");
        assert!((q - 1026.0 * 0.14f64.powi(5) * kq * n_rps * n_rps).abs() < 1e-10);
    }
    // at the design point J_max = 0.6632 (2.5 m/s at 1525 rpm in Fossen's remus100.py, where
    // V_a = 0.944 U): K_T = 0.1798
    let u = 0.6632 * n_rps * 0.14 / 0.944;
    let (t, _) = p.thrust_torque(n, u);
    assert!((t - 1026.0 * 0.14f64.powi(4) * 0.1798 * n_rps * n_rps).abs() < 1e-9);
    // reverse: K_T(0) n |n|
    let (t, _) = p.thrust_torque(-n, 1.0);
    assert!((t + 1026.0 * 0.14f64.powi(4) * 0.4566 * n_rps * n_rps).abs() < 1e-9);
    // thrust deduction 0.1
    let (f, t) = p.force(n, 1.0);
    assert!((f[0] - 0.9 * t).abs() < 1e-12);
}

#[test]
fn fin_signs_turn_the_bow_to_starboard_and_up() {
    let f = Fins::REMUS100;
    let nu = Vector6::new(2.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let d = 10f64.to_radians();
    let t = f.force(d, 0.0, &nu);
    // Y = -1/2 rho U^2 (2 A) CL delta at the tail (x = -0.8): N = x Y > 0
    let y = -0.5 * 1026.0 * 4.0 * 2.0 * 0.00665 * 0.5 * d;
    assert!((t[1] - y).abs() < 1e-12 && (t[5] - (-0.8) * y).abs() < 1e-12 && t[5] > 0.0);
    assert!(t[0] < 0.0, "induced drag");
    let t = f.force(0.0, d, &nu);
    let z = 0.5 * 1026.0 * 4.0 * 2.0 * 0.00665 * 0.7 * d;
    assert!((t[2] - z).abs() < 1e-12 && (t[4] - 0.8 * z).abs() < 1e-12 && t[4] > 0.0);
    // the moment is the moment of the fin force at [x_fin, 0, 0]
    let r = Vector3::new(-0.8, 0.0, 0.0);
    let t = f.force(d, -d, &nu);
    let m = r.cross(&Vector3::new(t[0], t[1], t[2]));
    assert!((Vector3::new(t[3], t[4], t[5]) - m).amax() < 1e-12);
}
