//! Physics of the plant through the model interface (no FFI).

use super::*;
use fmu_export::Logger;

type Sim = fmu_export::local::Local<Multirotor>;

#[test]
fn hover_equilibrium_holds_to_1e_12() {
    let mut sim = Sim::new(|s| {
        s.real[vr::F as usize] = 4.34 * 9.81;
        s.set_vec3(vr::P0, [1.0, -2.0, -3.0]);
    })
    .unwrap();
    for _ in 0..10_000 {
        sim.step(1e-3).unwrap();
    }
    let p = sim.vec3(vr::P);
    let v = sim.vec3(vr::V);
    assert!(
        (p[0] - 1.0).abs() < 1e-12 && (p[1] + 2.0).abs() < 1e-12 && (p[2] + 3.0).abs() < 1e-12,
        "{p:?}"
    );
    assert!(v.iter().all(|x| x.abs() < 1e-12), "{v:?}");
    let a = sim.vec3(vr::A);
    assert!(a.iter().all(|x| x.abs() < 1e-12), "{a:?}");
    // accelerometer at hover reads -g along b3 (specific force points up)
    let fs = sim.vec3(vr::F_SPECIFIC);
    assert!((fs[2] + 9.81).abs() < 1e-12, "{fs:?}");
}

#[test]
fn free_fall_matches_closed_form() {
    let v0 = [1.0, 0.5, -2.0];
    let mut sim = Sim::new(|s| s.set_vec3(vr::V0, v0)).unwrap();
    for _ in 0..2000 {
        sim.step(1e-3).unwrap();
    }
    let t = 2.0;
    let p = sim.vec3(vr::P);
    let expect = [v0[0] * t, v0[1] * t, v0[2] * t + 0.5 * 9.81 * t * t];
    for i in 0..3 {
        assert!((p[i] - expect[i]).abs() < 1e-11, "{p:?} vs {expect:?}");
    }
    let fs = sim.vec3(vr::F_SPECIFIC);
    assert!(
        fs.iter().all(|x| x.abs() < 1e-12),
        "free fall reads zero specific force: {fs:?}"
    );
}

#[test]
fn disturbances_b_and_theta_act_in_their_frames() {
    // Yawed by 90 degrees: theta is a body torque, b a world force.
    let mut sim = Sim::new(|s| {
        s.real[vr::G as usize] = 0.0;
        s.set_mat3(vr::R0, [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
        s.set_vec3(vr::B, [4.34, 0.0, 0.0]);
        s.set_vec3(vr::THETA, [0.082, 0.0, 0.0]);
    })
    .unwrap();
    sim.step(1e-3).unwrap();
    let a = sim.vec3(vr::A);
    assert!((a[0] - 1.0).abs() < 1e-12 && a[1].abs() < 1e-12, "{a:?}");
    let w = sim.vec3(vr::OMEGA);
    assert!((w[0] - 1e-3).abs() < 1e-12 && w[1].abs() < 1e-12, "{w:?}");
}

#[test]
fn rotor_mode_hover_with_iris_data() {
    let m = 1.5;
    let kf = IRIS_KF;
    let w_hover = (m * 9.81 / (4.0 * kf)).sqrt();
    let mut sim = Sim::new(|s| {
        s.real[vr::M as usize] = m;
        s.integer[vr::ACTUATION as usize] = 1;
        for i in 0..4 {
            s.real[vr::W_CMD as usize + i] = w_hover;
        }
    })
    .unwrap();
    for _ in 0..1000 {
        sim.step(1e-3).unwrap();
    }
    let v = sim.vec3(vr::V);
    assert!(v.iter().all(|x| x.abs() < 1e-10), "{v:?}");
    assert!((sim.store.real[vr::F_APPLIED as usize] - m * 9.81).abs() < 1e-9);
    // step the commands up: motors follow the first-order lag with tau_up
    for i in 0..4 {
        sim.store.real[vr::W_CMD as usize + i] = w_hover + 100.0;
    }
    sim.step(0.0125).unwrap();
    let w = sim.store.real[vr::W_ROTOR as usize];
    let expect = w_hover + 100.0 * (1.0 - (-1.0f64).exp());
    assert!((w - expect).abs() < 1e-9, "{w} vs {expect}");
}

const IRIS_KF: f64 = 8.54858e-6;

#[test]
fn rotor_commands_are_clamped_to_w_max() {
    let mut sim = Sim::new(|s| {
        s.integer[vr::ACTUATION as usize] = 1;
        for i in 0..4 {
            s.real[vr::W_CMD as usize + i] = 5000.0;
        }
    })
    .unwrap();
    sim.step(1.0).unwrap();
    assert!((sim.store.real[vr::W_ROTOR as usize] - 838.0).abs() < 1e-9);
}

#[test]
fn ground_effect_scales_thrust_by_the_formula() {
    let radius = 0.12;
    let z = 0.2;
    let mut sim = Sim::new(|s| {
        s.boolean[vr::GROUND_EFFECT as usize] = true;
        s.real[vr::F as usize] = 10.0;
        s.set_vec3(vr::P0, [0.0, 0.0, -z]);
    })
    .unwrap();
    sim.step(1e-3).unwrap();
    let ratio = 1.0 / (1.0 - (radius / (4.0 * z)).powi(2));
    let _ = sim.store.real[vr::THRUST_RATIO as usize];
    sim.refresh();
    let k = sim.store.real[vr::THRUST_RATIO as usize];
    // the vehicle moved a tiny bit during the step: compare at its new height
    let h = -sim.store.real[vr::P as usize + 2];
    let ratio_now = 1.0 / (1.0 - (radius / (4.0 * h)).powi(2));
    assert!((k - ratio_now).abs() < 1e-12, "{k} vs {ratio_now}");
    assert!((k - ratio).abs() < 1e-4);
    assert!((sim.store.real[vr::F_APPLIED as usize] - 10.0 * k).abs() < 1e-12);
}

#[test]
fn thrust_limit_clamps_only_when_set() {
    let mut sim = Sim::new(|s| s.real[vr::F as usize] = -5.0).unwrap();
    sim.step(1e-3).unwrap();
    assert_eq!(sim.store.real[vr::F_APPLIED as usize], -5.0);
    let mut sim = Sim::new(|s| {
        s.real[vr::F as usize] = -5.0;
        s.boolean[vr::LIMIT_THRUST as usize] = true;
    })
    .unwrap();
    sim.step(1e-3).unwrap();
    assert_eq!(sim.store.real[vr::F_APPLIED as usize], 0.0);
}

#[test]
fn invalid_parameters_are_refused_with_their_name() {
    let e = Sim::new(|s| s.real[vr::R0 as usize] = 1.0 + 1e-6).unwrap_err();
    assert!(e.to_string().contains("R0"), "{e}");
    let e = Sim::new(|s| s.real[vr::J as usize + 1] = 0.01).unwrap_err();
    assert!(e.to_string().contains("J"), "{e}");
    let e = Sim::new(|s| s.real[vr::J as usize] = -1.0).unwrap_err();
    assert!(e.to_string().contains("J"), "{e}");
    let e = Sim::new(|s| s.integer[vr::ACTUATION as usize] = 7).unwrap_err();
    assert!(e.to_string().contains("actuation"), "{e}");
}

#[test]
fn orthonormal_r0_within_tolerance_is_accepted() {
    // Lee et al. Case II: 178.2 degrees about e1, built from the angle.
    let a = 178.2f64.to_radians();
    let (s_, c) = a.sin_cos();
    assert!(Sim::new(|s| s.set_mat3(vr::R0, [[1.0, 0.0, 0.0], [0.0, c, -s_], [0.0, s_, c]])).is_ok());
}

#[test]
fn state_save_load_round_trip_is_bit_exact() {
    let mut sim = Sim::new(|s| {
        s.set_vec3(vr::OMEGA0, [1.0, 2.0, 3.0]);
        s.real[vr::F as usize] = 30.0;
    })
    .unwrap();
    sim.step(0.05).unwrap();
    let mut w = StateWriter::new();
    sim.model.save(&mut w);
    let bytes = w.into_bytes();
    let mut other = Multirotor::new(&sim.store);
    other.load(&mut StateReader::new(&bytes)).unwrap();
    let mut a = sim.model.clone();
    let mut sa = sim.store.clone();
    let mut sb = sim.store.clone();
    let mut log = Logger::new(None, false);
    let cfg = &sim.cfg;
    for _ in 0..100 {
        a.step(
            cfg,
            &mut sa,
            0.0,
            1e-3,
            &mut Ctx {
                logger: &mut log,
                resources: None,
            },
        )
        .unwrap();
        other
            .step(
                cfg,
                &mut sb,
                0.0,
                1e-3,
                &mut Ctx {
                    logger: &mut log,
                    resources: None,
                },
            )
            .unwrap();
    }
    a.outputs(cfg, &mut sa, 0.0);
    other.outputs(cfg, &mut sb, 0.0);
    assert_eq!(
        sa.real.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        sb.real.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
}

/// Fuzz finding 7: "state is not finite" named no variable; it names the first non-finite
/// state component and its value.
#[test]
fn a_non_finite_state_names_its_first_component() {
    let mut sim = Sim::new(|_| {}).unwrap();
    sim.store.set_vec3(vr::TAU, [1e308, 0.0, 0.0]);
    let e = sim.step(1e-3).unwrap_err().to_string();
    let (_, named) = e
        .split_once("state is not finite after a step of 0.001 s: ")
        .unwrap_or_else(|| panic!("{e}"));
    let (name, value) = named.split_once(" = ").unwrap_or_else(|| panic!("{e}"));
    assert!(["p[", "v[", "omega["].iter().any(|p| name.starts_with(p)), "{e}");
    assert!(!value.parse::<f64>().unwrap().is_finite(), "{e}");
}
