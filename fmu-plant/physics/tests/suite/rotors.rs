//! Rotor allocation and motor lag.

use std::f64::consts::PI;

use crate::common::Rng;
use plant_physics::nalgebra::{Matrix4, SMatrix, Vector3, Vector4};
use plant_physics::rotors::{IRIS_ARM_LENGTH, IRIS_ROTORS, MAX_ROTORS};
use plant_physics::{FramePreset, Motor, RotorFrame};

const PRESETS: [FramePreset; 3] = [FramePreset::QuadPlus, FramePreset::QuadX, FramePreset::Hexa];

#[test]
fn quad_plus_is_exactly_the_lee_matrix() {
    // Lee et al. 2010 (REFERENCE.md): d = 0.315 m, c_tau_f = 8.004e-4 m; k_f irrelevant here.
    let (d, c) = (0.315, 8.004e-4);
    let frame = RotorFrame::from_preset(FramePreset::QuadPlus, d, 1.0, c).unwrap();
    let lee = [
        [1.0, 1.0, 1.0, 1.0],
        [0.0, -d, 0.0, d],
        [d, 0.0, -d, 0.0],
        [-c, c, -c, c],
    ];
    let a = frame.allocation();
    for (row, lee_row) in lee.iter().enumerate() {
        for col in 0..MAX_ROTORS {
            let expected = if col < 4 { lee_row[col] } else { 0.0 };
            assert_eq!(a[(row, col)], expected, "entry ({row}, {col})");
        }
    }
    // Seed 004 form: on squared speeds the matrix is the same times c_T (with c_Q = c_T k_m).
    let k_f = IRIS_ROTORS.k_f;
    let f2 = RotorFrame::from_preset(FramePreset::QuadPlus, d, k_f, c).unwrap();
    let w = [400.0, 500.0, 600.0, 700.0, 0.0, 0.0, 0.0, 0.0];
    let (f, tau) = f2.wrench_from_speeds(&w);
    let w2: Vec<f64> = w.iter().map(|x| x * x).collect();
    let (c_t, c_q, l) = (k_f, k_f * c, d);
    assert!((f - c_t * (w2[0] + w2[1] + w2[2] + w2[3])).abs() < 1e-12);
    assert!((tau.x - l * c_t * (w2[3] - w2[1])).abs() < 1e-12);
    assert!((tau.y - l * c_t * (w2[0] - w2[2])).abs() < 1e-12);
    assert!((tau.z - c_q * (-w2[0] + w2[1] - w2[2] + w2[3])).abs() < 1e-12);
}

/// The allocation columns equal `r_i x (-T e3) + sigma_i k_m T e3` per unit thrust, computed
/// here independently from rotor positions and cross products.
#[test]
fn allocation_matches_rotor_geometry() {
    for preset in PRESETS {
        let frame = RotorFrame::iris(preset);
        let a = frame.allocation();
        for i in 0..frame.count() {
            let r = frame.rotor_position_body(i);
            assert!((r.norm() - IRIS_ARM_LENGTH).abs() < 1e-15);
            let tau =
                r.cross(&Vector3::new(0.0, 0.0, -1.0)) + Vector3::new(0.0, 0.0, frame.spins()[i] * IRIS_ROTORS.k_m);
            assert_eq!(a[(0, i)], 1.0);
            for k in 0..3 {
                assert!((a[(k + 1, i)] - tau[k]).abs() < 1e-16, "{preset:?} rotor {i}");
            }
        }
        for i in frame.count()..MAX_ROTORS {
            assert!((0..4).all(|k| a[(k, i)] == 0.0));
        }
    }
    // Documented layouts.
    let x = RotorFrame::iris(FramePreset::QuadX);
    let deg: Vec<f64> = x.azimuths().iter().map(|a| a.to_degrees()).collect();
    for (got, want) in deg.iter().zip([45.0, 135.0, 225.0, 315.0]) {
        assert!((got - want).abs() < 1e-12);
    }
    assert_eq!(x.spins(), &[-1.0, 1.0, -1.0, 1.0]);
    // Front-right rotor of the X frame is at +b1, +b2.
    let r1 = x.rotor_position_body(0);
    assert!(r1.x > 0.0 && r1.y > 0.0);
    let h = RotorFrame::iris(FramePreset::Hexa);
    assert_eq!(h.count(), 6);
    assert_eq!(h.spins(), &[-1.0, 1.0, -1.0, 1.0, -1.0, 1.0]);
    assert!((h.azimuths()[2] - 2.0 * PI / 3.0).abs() < 1e-15);
}

#[test]
fn wrench_thrust_round_trips_and_minimum_norm() {
    let mut rng = Rng::new(21);
    for preset in PRESETS {
        let frame = RotorFrame::iris(preset);
        assert_eq!(frame.rank(), 4, "{preset:?}");
        let a = frame.allocation();
        let n = frame.count();
        for _ in 0..500 {
            let f = rng.uniform(0.0, 40.0);
            let tau = Vector3::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-0.2, 0.2));
            let t = frame.thrusts_from_wrench(f, &tau);
            assert!(t[n..].iter().all(|&x| x == 0.0));
            let (f2, tau2) = frame.wrench_from_thrusts(&t);
            assert!((f2 - f).abs() < 1e-12 * (1.0 + f), "{preset:?}");
            assert!((tau2 - tau).amax() < 1e-12, "{preset:?}");
            // Minimum norm: T = A^T (A A^T)^{-1} u (T lies in the row space of A).
            let aat: Matrix4<f64> = a * a.transpose();
            let y = aat.try_inverse().unwrap() * Vector4::new(f, tau.x, tau.y, tau.z);
            let tmin = a.transpose() * y;
            for i in 0..MAX_ROTORS {
                assert!((t[i] - tmin[i]).abs() < 1e-10 * (1.0 + tmin.amax()));
            }
            // Speeds: sqrt(T/k_f) and back.
            let w = frame.speeds_from_thrusts(&t);
            let t_back = frame.thrusts_from_speeds(&w);
            for i in 0..n {
                if t[i] >= 0.0 {
                    assert!((t_back[i] - t[i]).abs() < 1e-12 * (1.0 + t[i]));
                } else {
                    assert_eq!(w[i], 0.0);
                }
            }
            let (f3, tau3) = frame.wrench_from_speeds(&w);
            if t[..n].iter().all(|&x| x >= 0.0) {
                assert!((f3 - f).abs() < 1e-10 && (tau3 - tau).amax() < 1e-10);
            }
        }
        // Hover split: equal thrusts.
        let t = frame.thrusts_from_wrench(15.0, &Vector3::zeros());
        for &ti in &t[..n] {
            assert!((ti - 15.0 / n as f64).abs() < 1e-13);
        }
    }
}

#[test]
fn degenerate_frames_have_low_rank() {
    // All rotors on one line through the centre, same spin: no roll torque, yaw tied to thrust.
    let collinear = RotorFrame::new(0.2, &[0.0, PI, 0.0, PI], &[1.0; 4], 1e-5, 0.016).unwrap();
    assert_eq!(collinear.rank(), 2);
    // Same spin everywhere on a quad +: yaw torque proportional to thrust -> rank 3.
    let same_spin = RotorFrame::new(0.2, &[0.0, PI / 2.0, PI, 1.5 * PI], &[1.0; 4], 1e-5, 0.016).unwrap();
    assert_eq!(same_spin.rank(), 3);
    // Three rotors cannot control four quantities.
    let tri = RotorFrame::new(0.2, &[0.0, 2.0, 4.0], &[1.0, -1.0, 1.0], 1e-5, 0.016).unwrap();
    assert_eq!(tri.rank(), 3);
    // The pseudo-inverse still gives the least-squares, minimum-norm answer (hover is feasible).
    let t = collinear.thrusts_from_wrench(4.0, &Vector3::new(0.0, 0.0, 0.064));
    let (f, tau) = collinear.wrench_from_thrusts(&t);
    assert!((f - 4.0).abs() < 1e-12 && (tau - Vector3::new(0.0, 0.0, 0.064)).amax() < 1e-12);
    let p: SMatrix<f64, MAX_ROTORS, 4> = collinear.pseudo_inverse();
    assert!(p.iter().all(|x| x.is_finite()));
}

#[test]
fn frame_construction_is_validated() {
    assert!(RotorFrame::new(0.2, &[], &[], 1e-5, 0.01).is_err());
    assert!(RotorFrame::new(0.2, &[0.0; 9], &[1.0; 9], 1e-5, 0.01).is_err());
    assert!(RotorFrame::new(0.2, &[0.0, 1.0], &[1.0], 1e-5, 0.01).is_err());
    assert!(RotorFrame::new(0.0, &[0.0], &[1.0], 1e-5, 0.01).is_err());
    assert!(RotorFrame::new(0.2, &[0.0], &[1.0], 0.0, 0.01).is_err());
    assert!(RotorFrame::new(0.2, &[0.0], &[1.0], 1e-5, -0.01).is_err());
    assert!(RotorFrame::new(0.2, &[0.0], &[0.5], 1e-5, 0.01).is_err());
    assert!(RotorFrame::new(0.2, &[f64::NAN], &[1.0], 1e-5, 0.01).is_err());
    let eight = RotorFrame::new(
        0.3,
        &[0.0, 0.7, 1.5, 2.3, 3.1, 3.9, 4.7, 5.5],
        &[1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0],
        1e-5,
        0.01,
    )
    .unwrap();
    assert_eq!(eight.count(), 8);
    assert_eq!(eight.rank(), 4);
    assert_eq!(RotorFrame::iris(FramePreset::QuadX).k_f(), IRIS_ROTORS.k_f);
    assert_eq!(RotorFrame::iris(FramePreset::QuadX).k_m(), IRIS_ROTORS.k_m);
    assert_eq!(RotorFrame::iris(FramePreset::QuadX).arm_length(), IRIS_ARM_LENGTH);
}

/// Fine RK4 integration of `w' = derivative(w, cmd)`.
fn integrate(m: &Motor, w0: f64, cmd: f64, t: f64) -> f64 {
    let n = 20_000;
    let h = t / n as f64;
    let mut w = w0;
    for _ in 0..n {
        let k1 = m.derivative(w, cmd);
        let k2 = m.derivative(w + 0.5 * h * k1, cmd);
        let k3 = m.derivative(w + 0.5 * h * k2, cmd);
        let k4 = m.derivative(w + h * k3, cmd);
        w += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    w
}

#[test]
fn motor_exact_solution_satisfies_the_ode() {
    let m = Motor::iris();
    for (w0, cmd) in [
        (0.0, 600.0),
        (300.0, 800.0),
        (800.0, 100.0),
        (500.0, 0.0),
        (100.0, 5000.0),
        (700.0, -50.0),
    ] {
        for t in [0.001, 0.01, 0.03, 0.2] {
            let exact = m.speed_at(w0, cmd, t);
            let numeric = integrate(&m, w0, cmd, t);
            assert!(
                (exact - numeric).abs() < 1e-9 * (1.0 + w0.abs()),
                "{w0} {cmd} {t}: {exact} vs {numeric}"
            );
            // d/dt speed_at = derivative at that speed.
            let h = 1e-7;
            let fd = (m.speed_at(w0, cmd, t + h) - m.speed_at(w0, cmd, t - h)) / (2.0 * h);
            let rate = m.derivative(exact, cmd);
            assert!((fd - rate).abs() < 1e-5 * (1.0 + rate.abs()), "{fd} vs {rate}");
        }
        assert_eq!(m.speed_at(w0, cmd, 0.0), w0);
    }
}

#[test]
fn motor_time_constants_and_clamping() {
    let m = Motor::iris();
    let e = (-1.0_f64).exp();
    // One time constant up: 1 - 1/e of the way; down uses tau_down.
    assert!((m.speed_at(0.0, 500.0, 0.0125) - 500.0 * (1.0 - e)).abs() < 1e-12);
    assert!((m.speed_at(500.0, 0.0, 0.025) - 500.0 * e).abs() < 1e-12);
    assert!((m.speed_at(500.0, 0.0, 0.0125) - 500.0 * (-0.5_f64).exp()).abs() < 1e-12);
    assert_eq!(m.time_constant(100.0, 200.0), 0.0125);
    assert_eq!(m.time_constant(200.0, 100.0), 0.025);
    // Clamped commands.
    assert_eq!(m.clamp_command(1e9), 838.0);
    assert_eq!(m.clamp_command(-3.0), 0.0);
    assert_eq!(m.clamp_command(f64::NAN), 0.0);
    assert!((m.speed_at(100.0, 2000.0, 10.0) - 838.0).abs() < 1e-9);
    assert!((m.speed_at(100.0, 2000.0, 0.0125) - (838.0 - 738.0 * e)).abs() < 1e-12);
    let floor = Motor::new(0.01, 0.02, 100.0, 900.0).unwrap();
    assert!((floor.speed_at(500.0, 0.0, 1.0) - 100.0).abs() < 1e-9);
    assert!(Motor::new(0.0, 0.02, 0.0, 900.0).is_err());
    assert!(Motor::new(0.01, -1.0, 0.0, 900.0).is_err());
    assert!(Motor::new(0.01, 0.02, 10.0, 5.0).is_err());
    assert!(Motor::new(0.01, 0.02, -1.0, 5.0).is_err());
    assert_eq!(Motor::from_data(&IRIS_ROTORS).unwrap(), Motor::iris());
    // Stage speeds equal speed_at at 0, dt/2, dt.
    for (w0, cmd) in [(0.0, 600.0), (800.0, 100.0), (300.0, 2000.0), (500.0, 500.0)] {
        let dt = 1e-3;
        let s = m.stage_speeds(w0, cmd, dt);
        for (k, t) in [0.0, 0.5 * dt, dt].into_iter().enumerate() {
            assert!(
                (s[k] - m.speed_at(w0, cmd, t)).abs() < 1e-12 * (1.0 + w0),
                "{w0} {cmd} {k}"
            );
        }
    }
    // Piecewise-constant commands: exact composition over sub-intervals.
    let a = m.speed_at(m.speed_at(200.0, 700.0, 0.004), 700.0, 0.006);
    assert!((a - m.speed_at(200.0, 700.0, 0.010)).abs() < 1e-11);
}
