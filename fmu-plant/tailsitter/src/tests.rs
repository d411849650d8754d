//! Physics of the plant through the model interface (no FFI).

use super::*;

type Sim = fmu_export::local::Local<Tailsitter>;

const M: f64 = DEFAULT_M;
const G: f64 = 9.81;

/// A deterministic PRNG (SplitMix64), uniform in [0, 1).
fn rng(seed: &mut u64) -> f64 {
    *seed = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *seed;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

fn sym(seed: &mut u64, a: f64) -> f64 {
    a * (2.0 * rng(seed) - 1.0)
}

fn set_f(sim: &mut Sim, f: [f64; 3]) {
    sim.store.set_vec3(vr::F, f);
}

#[test]
fn hover_equilibrium_holds_to_1e_12() {
    let mut sim = Sim::new(|s| s.set_vec3(vr::P0, [1.0, -2.0, -3.0])).unwrap();
    // the default input is the hover thrust (0, 0, -m g)
    assert_eq!(sim.vec3(vr::F), [0.0, 0.0, -M * G]);
    for _ in 0..5000 {
        sim.step(1e-3).unwrap();
    }
    let p = sim.vec3(vr::P);
    assert!(
        (p[0] - 1.0).abs() < 1e-12 && (p[1] + 2.0).abs() < 1e-12 && (p[2] + 3.0).abs() < 1e-12,
        "{p:?}"
    );
    assert!(sim.vec3(vr::OMEGA).iter().all(|w| *w == 0.0));
    // the Huygens point is l = J1/(r m) above the centre of mass
    let l = DEFAULT_J1 / (DEFAULT_R * M);
    assert!((sim.real(vr::HUYGENS_DISTANCE) - l).abs() < 1e-15);
    let y = sim.vec3(vr::Y);
    assert!(
        (y[2] - (p[2] - l)).abs() < 1e-12 && (y[0] - p[0]).abs() < 1e-12,
        "{y:?}"
    );
    assert_eq!(sim.vec3(vr::AXIS), [-0.0, -0.0, -1.0]);
}

#[test]
fn free_fall_matches_closed_form() {
    let v0 = [1.0, 0.5, -2.0];
    let mut sim = Sim::new(|s| {
        s.set_vec3(vr::V0, v0);
        s.set_vec3(vr::F, [0.0; 3]);
    })
    .unwrap();
    for _ in 0..2000 {
        sim.step(1e-3).unwrap();
    }
    let p = sim.vec3(vr::P);
    let t = 2.0;
    let expect = [v0[0] * t, v0[1] * t, v0[2] * t + 0.5 * G * t * t];
    for i in 0..3 {
        assert!((p[i] - expect[i]).abs() < 1e-11, "{p:?} vs {expect:?}");
    }
}

#[test]
fn lateral_thrust_at_the_tail_pitches_the_nose_back() {
    // f1 > 0 at +r b3: moment r f1 e2, Omega2' = r f1 / J1 (seed 000 eq. 1).
    let f1 = 2.0;
    let mut sim = Sim::new(|s| {
        s.real[vr::G as usize] = 0.0;
        s.set_vec3(vr::F, [f1, 0.0, -10.0]);
    })
    .unwrap();
    let h = 1e-3;
    sim.step(h).unwrap();
    let w = sim.vec3(vr::OMEGA);
    let expect = DEFAULT_R * f1 / DEFAULT_J1 * h;
    assert!((w[1] - expect).abs() < 1e-12, "{w:?} vs {expect}");
    assert!(w[0].abs() < 1e-15 && w[2].abs() < 1e-15);
    // f2 > 0 gives the moment -r f2 e1
    let mut sim = Sim::new(|s| {
        s.real[vr::G as usize] = 0.0;
        s.set_vec3(vr::F, [0.0, f1, -10.0]);
    })
    .unwrap();
    sim.step(h).unwrap();
    let w = sim.vec3(vr::OMEGA);
    assert!((w[0] + expect).abs() < 1e-12, "{w:?}");
}

#[test]
fn spin_about_the_symmetry_axis_is_conserved_when_tau_is_zero() {
    // Random lateral and axial thrust every step, a tumbling start, aero on and off: Omega3
    // stays constant (J2 Omega3' = tau exactly, no gyroscopic coupling for J1 = J1).
    for aero in [false, true] {
        let mut seed = 11u64;
        let w3 = 3.7;
        let mut sim = Sim::new(|s| {
            s.set_vec3(vr::OMEGA0, [1.5, -2.0, w3]);
            s.set_vec3(vr::V0, [4.0, -1.0, 2.0]);
            s.boolean[vr::AERO as usize] = aero;
            s.real[vr::X_CP as usize] = 0.04;
            s.real[vr::F_MAX as usize] = 1e3;
            s.real[vr::DELTA_MAX as usize] = std::f64::consts::FRAC_PI_2;
        })
        .unwrap();
        let mut max_dev: f64 = 0.0;
        let mut max_w12: f64 = 0.0;
        for _ in 0..4000 {
            let f = [sym(&mut seed, 8.0), sym(&mut seed, 8.0), -M * G + sym(&mut seed, 5.0)];
            set_f(&mut sim, f);
            sim.step(2e-3).unwrap();
            let w = sim.vec3(vr::OMEGA);
            max_dev = max_dev.max((w[2] - w3).abs());
            max_w12 = max_w12.max(w[0].hypot(w[1]));
        }
        assert!(max_dev < 1e-12 * w3, "aero {aero}: Omega3 drifted by {max_dev:e}");
        assert!(max_w12 > 5.0, "the test must excite the transverse rates ({max_w12})");
        // with an axial torque it changes as J2 Omega3' = tau
        sim.store.real[vr::TAU as usize] = 0.02;
        let before = sim.vec3(vr::OMEGA)[2];
        sim.step(0.5).unwrap();
        let after = sim.vec3(vr::OMEGA)[2];
        assert!(
            ((after - before) - 0.02 * 0.5 / DEFAULT_J2).abs() < 1e-9,
            "{before} -> {after}"
        );
    }
}

/// The state after a step, as the model holds it.
fn state(sim: &Sim) -> RigidBodyState {
    *sim.model.state()
}

#[test]
fn huygens_point_acceleration_is_independent_of_lateral_thrust() {
    // seed 000 eq. (4) in NED: m y'' = m g e3 + T q + alpha Omega3 R (Omega1, Omega2, 0),
    // T = -f3 - (J1/r)|Omega_12|^2, alpha = -J2/r, q = -R e3. y'' by a central difference of
    // y_dot over +-h around random states, with random thrust vectors.
    let mut seed = 5u64;
    let (j1, j2, r) = (DEFAULT_J1, DEFAULT_J2, DEFAULT_R);
    for _ in 0..40 {
        let axis = Vector3::new(sym(&mut seed, 1.0), sym(&mut seed, 1.0), sym(&mut seed, 1.0));
        let r0 = so3::rotation_about_axis(&axis, sym(&mut seed, 3.0));
        let w0 = [sym(&mut seed, 3.0), sym(&mut seed, 3.0), sym(&mut seed, 3.0)];
        let f = [sym(&mut seed, 6.0), sym(&mut seed, 6.0), -10.0 - 5.0 * rng(&mut seed)];
        let mk = |dt: f64| {
            let mut sim = Sim::new(|s| {
                s.set_mat3(vr::R0, rows(&r0));
                s.set_vec3(vr::OMEGA0, w0);
                s.set_vec3(vr::F, f);
                s.real[vr::F_MAX as usize] = 1e3;
                s.real[vr::DELTA_MAX as usize] = std::f64::consts::FRAC_PI_2;
                s.real[vr::H_MAX as usize] = 1e-5;
            })
            .unwrap();
            if dt > 0.0 {
                sim.step(dt).unwrap();
            }
            sim
        };
        let h = 1e-3;
        let s0 = mk(0.0);
        // backwards in time: the same system with time reversed is not available, so use a
        // one-sided 4-point difference: y''(0) ~ (-11 y'(0) + 18 y'(h) - 9 y'(2h) + 2 y'(3h)) / (6h)
        let yd: Vec<Vector3<f64>> = [0.0, h, 2.0 * h, 3.0 * h]
            .iter()
            .map(|&dt| {
                v3(if dt == 0.0 {
                    s0.vec3(vr::Y_DOT)
                } else {
                    mk(dt).vec3(vr::Y_DOT)
                })
            })
            .collect();
        let y_acc = (yd[0] * -11.0 + yd[1] * 18.0 - yd[2] * 9.0 + yd[3] * 2.0) / (6.0 * h);
        let x = state(&s0);
        let q = -x.r.column(2).into_owned();
        let w = x.omega;
        let t = -f[2] - j1 / r * (w.x * w.x + w.y * w.y);
        let expect = Vector3::new(0.0, 0.0, G) + (q * t + x.r * Vector3::new(w.x, w.y, 0.0) * (-j2 / r * w.z)) / M;
        assert!(
            (y_acc - expect).norm() < 2e-5 * (1.0 + expect.norm()),
            "y'' {y_acc:?} vs eq. (4) {expect:?}"
        );
        // and y_dot is the derivative of y
        let s1 = mk(h);
        let dy = (v3(s1.vec3(vr::Y)) - v3(s0.vec3(vr::Y))) / h;
        let mid = (v3(s1.vec3(vr::Y_DOT)) + v3(s0.vec3(vr::Y_DOT))) * 0.5;
        assert!((dy - mid).norm() < 1e-5 * (1.0 + mid.norm()), "{dy:?} vs {mid:?}");
    }
}

#[test]
fn limits_are_applied_and_reported() {
    let mut sim = Sim::new(|s| {
        s.real[vr::F_MAX as usize] = 20.0;
        s.real[vr::DELTA_MAX as usize] = std::f64::consts::FRAC_PI_4;
    })
    .unwrap();
    set_f(&mut sim, [0.0, 0.0, -30.0]);
    sim.refresh();
    assert_eq!(sim.vec3(vr::F_APPLIED), [0.0, 0.0, -20.0]);
    assert!(sim.store.boolean[vr::SAT_THRUST as usize] && !sim.store.boolean[vr::SAT_ANGLE as usize]);
    set_f(&mut sim, [3.0, 4.0, 0.0]);
    sim.refresh();
    let f = sim.vec3(vr::F_APPLIED);
    // onto the 45 degree ray: length 5 cos(45 deg), azimuth (0.6, 0.8)
    let len = 5.0 * std::f64::consts::FRAC_1_SQRT_2;
    let s = std::f64::consts::FRAC_1_SQRT_2;
    for (a, b) in f.iter().zip([0.6 * len * s, 0.8 * len * s, -len * s]) {
        assert!((a - b).abs() < 1e-14, "{f:?}");
    }
    assert!(!sim.store.boolean[vr::SAT_THRUST as usize] && sim.store.boolean[vr::SAT_ANGLE as usize]);
    assert!((sim.real(vr::DELTA_CMD) - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!((sim.real(vr::DELTA_APPLIED) - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
    // the applied force is what moves the body: 1 s of the clipped thrust without gravity
    let mut sim = Sim::new(|s| {
        s.real[vr::G as usize] = 0.0;
        s.real[vr::F_MAX as usize] = 20.0;
        s.set_vec3(vr::F, [0.0, 0.0, -30.0]);
    })
    .unwrap();
    sim.step(1.0).unwrap();
    assert!((sim.vec3(vr::V)[2] + 20.0 / M).abs() < 1e-12);
}

#[test]
fn flat_plate_force_in_cruise() {
    // pitched forward 90 degrees (thrust axis north), flying north at 15 m/s in a 3 m/s
    // headwind: the plate is horizontal with its normal b1 down; airspeed 18 m/s; with a 6
    // degree nose-up the lift is upwards and equals c_n sin cos q S.
    let theta: f64 = -std::f64::consts::FRAC_PI_2 + 6f64.to_radians();
    let r0 = so3::rotation_from_euler_zyx(0.0, theta, 0.0);
    let sim = Sim::new(|s| {
        s.boolean[vr::AERO as usize] = true;
        s.set_mat3(vr::R0, rows(&r0));
        s.set_vec3(vr::V0, [15.0, 0.0, 0.0]);
        s.set_vec3(vr::WIND, [-3.0, 0.0, 0.0]);
    })
    .unwrap();
    assert!((sim.real(vr::AIRSPEED) - 18.0).abs() < 1e-12);
    assert!((sim.real(vr::ALPHA_AERO) - 6f64.to_radians()).abs() < 1e-12);
    let fw = r0 * v3(sim.vec3(vr::F_AERO));
    let qs = 0.5 * 1.225 * 0.08 * 18.0 * 18.0;
    let a = 6f64.to_radians();
    assert!((-fw.z - 2.0 * a.sin() * a.cos() * qs).abs() < 1e-9, "lift {}", -fw.z);
    assert!(
        (-fw.x - (0.05 + 2.0 * a.sin().powi(2)) * qs).abs() < 1e-9,
        "drag {}",
        -fw.x
    );
    // off by default
    let sim = Sim::new(|s| s.set_vec3(vr::V0, [15.0, 0.0, 0.0])).unwrap();
    assert_eq!(sim.vec3(vr::F_AERO), [0.0; 3]);
}

#[test]
fn bad_parameters_are_refused_with_their_name() {
    for (vr, name) in [
        (vr::M, "m"),
        (vr::J1, "J1"),
        (vr::R_ARM, "r"),
        (vr::F_MAX, "f_max"),
        (vr::DELTA_MAX, "delta_max"),
    ] {
        let e = Sim::new(|s| s.real[vr as usize] = -1.0).unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
    }
    let e = Sim::new(|s| s.real[vr::R0 as usize] = 0.9).unwrap_err();
    assert!(e.to_string().contains("R0"), "{e}");
}

#[test]
fn serialized_state_restores_the_plant() {
    let mut a = Sim::new(|s| {
        s.set_vec3(vr::OMEGA0, [0.3, -0.2, 1.0]);
        s.set_vec3(vr::F, [0.5, -0.3, -15.0]);
    })
    .unwrap();
    a.step(0.3).unwrap();
    let mut w = StateWriter::new();
    a.model.save(&mut w);
    let bytes = w.into_bytes();
    let mut b = Sim::new(|s| s.set_vec3(vr::F, [0.5, -0.3, -15.0])).unwrap();
    b.model.load(&mut StateReader::new(&bytes)).unwrap();
    a.step(0.2).unwrap();
    b.step(0.2).unwrap();
    assert_eq!(a.vec3(vr::P), b.vec3(vr::P));
    assert_eq!(a.store.mat3(vr::R), b.store.mat3(vr::R));
}
