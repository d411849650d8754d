//! The autopilot in-process, alone and with the `auv6` REMUS 100.

use super::*;
use auv6::{Auv6, vr as pv};
use fmu_export::local::Local;

type Plant = Local<Auv6>;
type Ctrl = Local<DepthHeading>;

fn connect(plant: &Plant, ctrl: &mut Ctrl) {
    plant.copy_to(pv::P + 2, ctrl, vr::Z, 1);
    plant.copy_to(pv::EULER + 1, ctrl, vr::THETA, 2);
    plant.copy_to(pv::NU, ctrl, vr::U, 1);
    plant.copy_to(pv::NU + 4, ctrl, vr::Q, 2);
    ctrl.refresh();
}

#[test]
fn feed_forward_is_the_plant_thrust_drag_balance() {
    // shaft held at n_ff(u_d) (no feedback): the plant's surge speed settles at u_d
    let u_d = 1.5;
    let n = law::feed_forward_n(&Propeller::REMUS100, &remus::damping(), u_d);
    let mut plant = Plant::new(|s| {
        s.real[pv::N_CMD as usize] = n;
        s.real[pv::N0 as usize] = n;
        s.real[pv::NU0 as usize] = 1.0;
        s.real[pv::KQ_0 as usize] = 0.0;
        s.real[pv::KQ_MAX as usize] = 0.0;
    })
    .unwrap();
    for _ in 0..6000 {
        plant.step(0.05).unwrap();
    }
    let u = plant.real(pv::NU);
    assert!((u - u_d).abs() < 1e-5, "u = {u} at n_ff = {n} rad/s");
    // and 1525 rpm is the shaft speed of the auv-remus-surge steady state 2.5536 m/s
    let n_top = law::feed_forward_n(&Propeller::REMUS100, &remus::damping(), 2.5536);
    assert!((n_top - remus::N_MAX).abs() < 0.01, "{n_top}");
}

#[test]
fn loops_have_the_documented_signs_and_saturate() {
    let mut c = Ctrl::new(|s| {
        s.real[vr::DEPTH_D as usize] = 10.0;
        s.real[vr::HEADING_D as usize] = 3.0;
        s.real[vr::PSI as usize] = -3.0; // 3 rad is 0.28 rad to port of -3 rad, across the wrap
        s.real[vr::U as usize] = 1.5;
    })
    .unwrap();
    // too shallow: nose down, stern planes negative (bow down), at the limit
    assert_eq!(c.real(vr::THETA_C), -c.real(vr::THETA_MAX));
    assert!(c.real(vr::DELTA_S_CMD) < 0.0);
    // heading 3 rad from -3 rad: the short way is -0.283 rad (port), rudder negative
    let e = c.real(vr::E_PSI);
    assert!((e - (6.0 - 2.0 * std::f64::consts::PI)).abs() < 1e-12, "{e}");
    assert!(c.real(vr::DELTA_R_CMD) < 0.0);
    assert!((c.real(vr::N_CMD) - c.real(vr::N_FF)).abs() < 1e-12);
    c.store.real[vr::Z as usize] = 30.0;
    c.store.real[vr::THETA as usize] = -1.0;
    c.refresh();
    assert_eq!(c.real(vr::DELTA_S_CMD), c.real(vr::DELTA_MAX));
    c.check_feedthrough(&["delta_s_cmd", "theta_c", "e_theta"]);
}

#[test]
fn bad_schedules_and_parameters_are_refused() {
    let e = Ctrl::new(|s| s.string[vr::SCHEDULE as usize] = "0,10,0; 0,5,90".into()).unwrap_err();
    assert!(e.to_string().contains("schedule entry 2"), "{e}");
    let e = Ctrl::new(|s| s.real[vr::THETA_MAX as usize] = 2.0).unwrap_err();
    assert!(e.to_string().contains("theta_max"), "{e}");
    let e = Ctrl::new(|s| s.real[vr::KP_Z as usize] = -1.0).unwrap_err();
    assert!(e.to_string().contains("kp_z"), "{e}");
}

#[test]
fn dives_and_turns_the_remus() {
    let mut plant = Plant::new(|s| {
        s.real[pv::NU0 as usize] = 1.5;
    })
    .unwrap();
    let mut ctrl = Ctrl::new(|s| {
        s.string[vr::SCHEDULE as usize] = "0,10,0; 80,10,90; 160,5,90".into();
        s.real[vr::U as usize] = 1.5;
    })
    .unwrap();
    connect(&plant, &mut ctrl);
    let h = 0.02;
    let mut worst_fin: f64 = 0.0;
    for _ in 0..(260.0 / h) as usize {
        plant.store.real[pv::N_CMD as usize] = ctrl.real(vr::N_CMD);
        plant.store.real[pv::DELTA_R_CMD as usize] = ctrl.real(vr::DELTA_R_CMD);
        plant.store.real[pv::DELTA_S_CMD as usize] = ctrl.real(vr::DELTA_S_CMD);
        plant.step(h).unwrap();
        ctrl.step(h).unwrap();
        connect(&plant, &mut ctrl);
        worst_fin = worst_fin
            .max(plant.real(pv::DELTA_S).abs())
            .max(plant.real(pv::DELTA_R).abs());
    }
    let z = plant.real(pv::P + 2);
    let psi = plant.real(pv::EULER + 2);
    assert!((z - 5.0).abs() < 0.1, "depth {z}");
    assert!(
        (psi - std::f64::consts::FRAC_PI_2).abs() < 1f64.to_radians(),
        "heading {psi}"
    );
    assert!((plant.real(pv::NU) - 1.5).abs() < 0.01, "u = {}", plant.real(pv::NU));
    assert!(worst_fin <= remus::DELTA_MAX + 1e-12);
}
