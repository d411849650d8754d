//! The law against the closed-loop predictions, in-process with the `auv5` plant.

use super::*;
use auv5::{Auv5Plant, vr as pv};
use fmu_export::local::Local;

type Plant = Local<Auv5Plant>;
type Ctrl = Local<LineTracking>;

/// Plant outputs to controller inputs, controller outputs to plant inputs.
fn connect_inputs(plant: &Plant, ctrl: &mut Ctrl) {
    plant.copy_to(pv::P, ctrl, vr::P, 3);
    plant.copy_to(pv::EULER + 1, ctrl, vr::THETA, 2);
    plant.copy_to(pv::NU + 1, ctrl, vr::V, 2);
    plant.copy_to(pv::NU + 4, ctrl, vr::Q, 2);
    ctrl.refresh();
}

fn loop_from(start: [f64; 5], line: ([f64; 3], f64)) -> (Plant, Ctrl) {
    let [y0, z0, theta0, psi0, r0] = start;
    let plant = Plant::new(|s| {
        s.real[pv::P0 as usize + 1] = y0;
        s.real[pv::P0 as usize + 2] = z0;
        s.real[pv::THETA0 as usize] = theta0;
        s.real[pv::PSI0 as usize] = psi0;
        s.real[pv::NU0_R as usize] = r0;
    })
    .unwrap();
    let mut ctrl = Ctrl::new(|s| {
        s.real[vr::LINE_ORIGIN as usize..vr::LINE_ORIGIN as usize + 3].copy_from_slice(&line.0);
        s.real[vr::LINE_PSI as usize] = line.1;
        s.real[vr::P as usize..vr::P as usize + 3].copy_from_slice(&plant.vec3(pv::P));
        s.real[vr::THETA as usize] = theta0;
        s.real[vr::PSI as usize] = psi0;
        s.real[vr::R as usize] = r0;
    })
    .unwrap();
    connect_inputs(&plant, &mut ctrl);
    (plant, ctrl)
}

fn step(plant: &mut Plant, ctrl: &mut Ctrl, h: f64) {
    ctrl.copy_to(vr::TAU_M, plant, pv::TAU_M, 2);
    plant.step(h).unwrap();
    ctrl.step(h).unwrap();
    connect_inputs(plant, ctrl);
}

#[test]
fn pitch_error_follows_the_closed_form_and_the_offsets_decay() {
    let h = 0.002;
    let (mut plant, mut ctrl) = loop_from([5.0, 3.0, 0.1, 30f64.to_radians(), 0.0], ([0.0; 3], 0.0));
    let (k1, k2) = (ctrl.real(vr::K_M1), ctrl.real(vr::K_M2));
    assert_eq!((k1, k2), (1.0, 2.0));
    let (e0, de0) = (ctrl.real(vr::THETA_E), ctrl.real(vr::Q_E));
    // critically damped: theta_e = exp(-t) (e0 + (de0 + e0) t)
    let mut worst: f64 = 0.0;
    let n = (20.0 / h) as usize;
    for k in 1..=n {
        step(&mut plant, &mut ctrl, h);
        let t = k as f64 * h;
        let e = (-t).exp() * (e0 + (de0 + e0) * t);
        let de = (-t).exp() * (de0 - (de0 + e0) * t);
        worst = worst
            .max((ctrl.real(vr::THETA_E) - e).abs())
            .max((ctrl.real(vr::Q_E) - de).abs());
    }
    // zero-order hold of M over h: error O(h) relative to |e0| ~ 0.04
    assert!(worst < 1e-4, "theta_e/q_e off the closed form by {worst}");
    for _ in 0..(280.0 / h) as usize {
        step(&mut plant, &mut ctrl, h);
    }
    let (y, z) = (ctrl.real(vr::Y_E), ctrl.real(vr::Z_E));
    assert!(
        y.abs() < 0.05 * 5.0 && z.abs() < 0.05 * 3.0,
        "y = {y}, z = {z} after 300 s"
    );
}

#[test]
fn a_rotated_and_shifted_line_is_the_same_problem() {
    // same initial condition relative to the line: identical errors and moments
    let psi_l = 1.1f64;
    let o = [10.0, -4.0, 2.0];
    let (sl, cl) = psi_l.sin_cos();
    let (y0, z0) = (5.0, 3.0);
    let (mut p1, mut c1) = loop_from([y0, z0, 0.1, 0.5, 0.01], ([0.0; 3], 0.0));
    // plant 2 starts at o + y0 * (right of the line), heading psi_l + 0.5
    let plant2 = Plant::new(|s| {
        s.real[pv::P0 as usize] = o[0] - sl * y0;
        s.real[pv::P0 as usize + 1] = o[1] + cl * y0;
        s.real[pv::P0 as usize + 2] = o[2] + z0;
        s.real[pv::THETA0 as usize] = 0.1;
        s.real[pv::PSI0 as usize] = psi_l + 0.5;
        s.real[pv::NU0_R as usize] = 0.01;
    })
    .unwrap();
    let mut c2 = Ctrl::new(|s| {
        s.real[vr::LINE_ORIGIN as usize..vr::LINE_ORIGIN as usize + 3].copy_from_slice(&o);
        s.real[vr::LINE_PSI as usize] = psi_l;
    })
    .unwrap();
    let mut p2 = plant2;
    connect_inputs(&p2, &mut c2);
    for _ in 0..2000 {
        step(&mut p1, &mut c1, 0.01);
        step(&mut p2, &mut c2, 0.01);
    }
    for v in [vr::TAU_M, vr::TAU_N, vr::Y_E, vr::Z_E, vr::PSI_E, vr::R_E, vr::THETA_E] {
        assert!(
            (c1.real(v) - c2.real(v)).abs() < 1e-7,
            "vr {v}: {} vs {}",
            c1.real(v),
            c2.real(v)
        );
    }
    assert!((c2.real(vr::X_E) - c1.real(vr::X_E)).abs() < 1e-7);
    // on the oblique line every position component matters: the feedthrough declarations
    c2.check_feedthrough(&[]);
}

#[test]
fn desired_rates_are_the_derivatives_of_the_desired_angles() {
    let h = 1e-4;
    let (mut plant, mut ctrl) = loop_from([5.0, 3.0, 0.1, 0.5, 0.02], ([0.0; 3], 0.0));
    for _ in 0..1000 {
        step(&mut plant, &mut ctrl, 0.01);
    }
    let mut hist = Vec::new();
    for _ in 0..3 {
        hist.push([
            ctrl.real(vr::THETA_D),
            ctrl.real(vr::PSI_D),
            ctrl.real(vr::Q_D),
            ctrl.real(vr::R_D),
            plant.real(pv::EULER + 1),
        ]);
        step(&mut plant, &mut ctrl, h);
    }
    let q_d_num = (hist[2][0] - hist[0][0]) / (2.0 * h);
    let r_d_num = hist[1][4].cos() * (hist[2][1] - hist[0][1]) / (2.0 * h);
    assert!(
        (q_d_num - hist[1][2]).abs() < 1e-7 * hist[1][2].abs().max(1e-3),
        "{q_d_num} vs {}",
        hist[1][2]
    );
    assert!(
        (r_d_num - hist[1][3]).abs() < 1e-7 * hist[1][3].abs().max(1e-3),
        "{r_d_num} vs {}",
        hist[1][3]
    );
    // the second derivatives enter through the closed-form test
}

#[test]
fn violated_gain_conditions_are_refused_with_the_bound() {
    let e = Ctrl::new(|s| s.real[vr::K_THETA as usize] = 0.05).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, ModelError::Error(_)));
    assert!(msg.contains("k_theta") && msg.contains("d33 / (3 m11 u_c)"), "{msg}");
    let e = Ctrl::new(|s| s.real[vr::K_PSI as usize] = 0.03)
        .unwrap_err()
        .to_string();
    assert!(e.contains("k_psi") && e.contains("d22 / (3 m11 u_c)"), "{e}");
    let e = Ctrl::new(|s| s.real[vr::U_C as usize] = 0.0).unwrap_err().to_string();
    assert!(e.contains("u_c"), "{e}");
    // the bound is d33 / (3 m11 u_c) with the REMUS data
    let c = Ctrl::new(|_| {}).unwrap();
    let bound = c.real(vr::D33) / (3.0 * c.real(vr::M11) * c.real(vr::U_C));
    assert!(Ctrl::new(|s| s.real[vr::K_THETA as usize] = bound * 0.999).is_ok());
    assert!(Ctrl::new(|s| s.real[vr::K_THETA as usize] = bound * 1.001).is_err());
}
