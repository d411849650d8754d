//! Closed-loop tests with the auv3 plant and the path FMU model (in-process).

use super::*;
use fmu_export::local::{ClosedLoop, Local};
use path::PathModel;

type Loop = ClosedLoop<auv3::Auv3, PathModel, SfPath>;

/// Plant start (north, east, heading, surge), path shape (0 line along north, 1 circle R = 15 m
/// about the origin, clockwise) and controller defaults.
fn closed_loop(p0: [f64; 4], shape: i32) -> Loop {
    let mut l = Loop::new(
        |s| {
            use auv3::vr::*;
            s.real[X0 as usize] = p0[0];
            s.real[Y0 as usize] = p0[1];
            s.real[PSI0 as usize] = p0[2];
            s.real[U0 as usize] = p0[3];
        },
        |s| {
            s.integer[path::vr::PATH.shape as usize] = shape;
            s.real[path::vr::PATH.radius as usize] = 15.0;
        },
        |_| {},
    )
    .unwrap();
    feed_path(&mut l);
    l
}

/// The loop the ClosedLoop helper does not close: U_p from the controller to the path model.
fn feed_path(l: &mut Loop) {
    l.reference.store.real[path::vr::U_P as usize] = l.ctrl.real(vr::U_P);
    l.reference.refresh();
}

fn step(l: &mut Loop, h: f64) {
    l.step(h).unwrap();
    feed_path(l);
}

/// Psi_e(t) of Psi_e'' + k_R Psi_e' + k_Psi Psi_e = 0 with distinct real roots.
fn psi_closed(k_r: f64, k_psi: f64, p0: f64, w0: f64, t: f64) -> f64 {
    let d = (k_r * k_r - 4.0 * k_psi).sqrt();
    let (l1, l2) = ((-k_r + d) / 2.0, (-k_r - d) / 2.0);
    let c2 = (w0 - l1 * p0) / (l2 - l1);
    let c1 = p0 - c2;
    c1 * (l1 * t).exp() + c2 * (l2 * t).exp()
}

/// Runs 60 s with step h and returns the largest deviations of u_e and Psi_e from their closed
/// forms, and the final |tau_e|, |n_e|, |u_e|.
fn closed_form_errors(p0: [f64; 4], shape: i32, h: f64) -> (f64, f64, [f64; 3]) {
    let mut l = closed_loop(p0, shape);
    let (ue0, pe0, we0) = (l.ctrl.real(vr::U_E), l.ctrl.real(vr::PSI_ERR), l.ctrl.real(vr::OMEGA_E));
    let (mut eu, mut ep) = (0.0f64, 0.0f64);
    let n = (60.0 / h).round() as usize;
    for _ in 0..n {
        step(&mut l, h);
        let t = l.time();
        eu = eu.max((l.ctrl.real(vr::U_E) - ue0 * (-t).exp()).abs());
        ep = ep.max((l.ctrl.real(vr::PSI_ERR) - psi_closed(3.0, 2.0, pe0, we0, t)).abs());
    }
    let fin = [vr::TAU_E, vr::N_E, vr::U_E].map(|v| l.ctrl.real(v).abs());
    eprintln!(
        "shape {shape}, h = {h}: max |u_e - closed| = {eu:.3e}, max |Psi_e - closed| = {ep:.3e}, final |tau_e|, |n_e|, |u_e| = {fin:?}"
    );
    (eu, ep, fin)
}

#[test]
fn straight_line_errors_follow_the_linear_closed_loop() {
    // 5 m right of a line along north, heading 0.3 rad, surge 0.2 m/s (u_d = 0.5)
    let (eu, ep, fin) = closed_form_errors([0.0, 5.0, 0.3, 0.2], 0, 0.002);
    assert!(eu < 2e-4, "u_e off its closed form by {eu}");
    assert!(ep < 2e-3, "Psi_e off its closed form by {ep}");
    assert!(fin.iter().all(|e| *e < 1e-3), "not converged: {fin:?}");
    // first-order convergence in the communication step (sampled, held X and N)
    let (eu2, ep2, _) = closed_form_errors([0.0, 5.0, 0.3, 0.2], 0, 0.001);
    assert!(eu2 < 0.6 * eu && ep2 < 0.6 * ep, "{eu} {eu2} {ep} {ep2}");
}

#[test]
fn circle_errors_follow_the_linear_closed_loop_and_converge() {
    // start 3 m outside a clockwise circle of radius 15 m, heading east (tangent at the start point)
    let (eu, ep, fin) = closed_form_errors([18.0, 0.0, 1.8, 0.3], 1, 0.002);
    assert!(eu < 2e-4, "u_e off its closed form by {eu}");
    assert!(ep < 2e-3, "Psi_e off its closed form by {ep}");
    assert!(fin.iter().all(|e| *e < 1e-3), "not converged: {fin:?}");
}

#[test]
fn gain_condition_is_checked_at_initialization() {
    let e = Local::<SfPath>::new(|s| {
        s.real[vr::K_TAU as usize] = 0.2;
        s.real[vr::K_N as usize] = 0.5;
    })
    .unwrap_err();
    let m = e.to_string();
    assert!(
        m.contains("k_tau") && m.contains("k_n") && matches!(e, ModelError::Error(_)),
        "{m}"
    );
    // sway enters U_d
    assert!(
        Local::<SfPath>::new(|s| {
            s.real[vr::K_TAU as usize] = 0.3;
            s.real[vr::V as usize] = 0.5;
        })
        .is_err()
    );
    assert!(Local::<SfPath>::new(|s| s.real[vr::K_TAU as usize] = 0.3).is_ok());
}

#[test]
fn feedthrough_declarations_match() {
    let c = Local::<SfPath>::new(|s| {
        let r = &mut s.real;
        for (v, x) in [
            (vr::X, 1.0),
            (vr::Y, 2.0),
            (vr::PSI, 0.3),
            (vr::U, 0.4),
            (vr::V, 0.05),
            (vr::R, 0.02),
            (vr::XD, 0.5),
            (vr::YD, -0.3),
            (vr::PSI_P, 0.1),
            (vr::KAPPA_H, 0.07),
            (vr::DKAPPA_H, 0.01),
        ] {
            r[v as usize] = x;
        }
    })
    .unwrap();
    c.check_feedthrough(&[]);
}

#[test]
fn analytic_rates_match_the_simulated_ones() {
    // Omega_e is Psi_e' and r_p is psi_p' along the closed loop (central differences of the
    // recorded signals on a fine step)
    let mut l = closed_loop([0.0, 4.0, -0.5, 0.45], 1);
    let h = 1e-3;
    for _ in 0..2000 {
        step(&mut l, h);
    }
    let a = l.ctrl.real(vr::PSI_ERR);
    let pa = l.reference.get("psi_p");
    step(&mut l, h);
    let (w, rp) = (l.ctrl.real(vr::OMEGA_E), l.ctrl.real(vr::R_P));
    step(&mut l, h);
    let b = l.ctrl.real(vr::PSI_ERR);
    let pb = l.reference.get("psi_p");
    assert!(
        ((b - a) / (2.0 * h) - w).abs() < 1e-3 * w.abs().max(1e-2),
        "Omega_e {w} vs {}",
        (b - a) / (2.0 * h)
    );
    assert!(
        ((pb - pa) / (2.0 * h) - rp).abs() < 1e-3 * rp.abs().max(1e-2),
        "r_p {rp}"
    );
}
