//! Physics of the 5-DOF plant through the model interface (no FFI).

use super::*;

type Sim = fmu_export::local::Local<Auv5Plant>;

fn param(sim: &Sim, vr: u32) -> f64 {
    sim.real(vr)
}

#[test]
fn constant_surge_is_held_and_the_slow_turn_has_the_closed_form_steady_state() {
    // Steady turn at constant surge u: 0 = -m11 u r - d22 v, 0 = (m11 - m22) u v - d66 r + N
    // => r = N / (d66 + (m11 - m22) m11 u^2 / d22), v = -m11 u r / d22. With the REMUS data this
    // is stable only for u below sqrt(d66 d22 / ((m22 - m11) m11)) = 0.07 m/s (Munk moment).
    let (u, n) = (0.05, 0.2);
    let mut sim = Sim::new(|s| {
        s.real[vr::U_C as usize] = u;
        s.real[vr::TAU_N as usize] = n;
    })
    .unwrap();
    let (m11, m22, d22, d66) = (
        param(&sim, vr::M11),
        param(&sim, vr::M22),
        param(&sim, vr::D22),
        param(&sim, vr::D66),
    );
    let r = n / (d66 + (m11 - m22) * m11 * u * u / d22);
    let v = -m11 * u * r / d22;
    for _ in 0..60_000 {
        sim.step(0.05).unwrap();
        assert_eq!(sim.real(vr::NU), u);
    }
    assert!(
        (sim.real(vr::NU + 5) - r).abs() < 1e-9 * r.abs(),
        "{} vs {r}",
        sim.real(vr::NU + 5)
    );
    assert!(
        (sim.real(vr::NU + 1) - v).abs() < 1e-9 * v.abs(),
        "{} vs {v}",
        sim.real(vr::NU + 1)
    );
    // turning to starboard (N > 0, psi increasing) and no vertical motion
    assert!(r > 0.0 && sim.real(vr::P + 2) == 0.0 && sim.real(vr::EULER + 1) == 0.0);
    assert!(sim.real(vr::EULER + 2).abs() <= std::f64::consts::PI);
}

#[test]
fn dynamic_surge_is_the_linear_exponential() {
    let x = 4.0;
    let mut sim = Sim::new(|s| {
        s.boolean[vr::CONSTANT_SURGE as usize] = false;
        s.real[vr::TAU_X as usize] = x;
    })
    .unwrap();
    let (m11, d11) = (param(&sim, vr::M11), param(&sim, vr::D11));
    let mut t = 0.0;
    for _ in 0..30 {
        for _ in 0..20 {
            sim.step(0.05).unwrap();
            t += 0.05;
        }
        let e = x / d11 * (1.0 - (-d11 * t / m11).exp());
        assert!((sim.real(vr::NU) - e).abs() < 1e-10, "{} vs {e}", sim.real(vr::NU));
        assert!((sim.real(vr::P) - x / d11 * (t - m11 / d11 * (1.0 - (-d11 * t / m11).exp()))).abs() < 1e-9);
    }
}

#[test]
fn pitch_restoring_balances_a_constant_moment_at_rest() {
    // u = 0: no Munk coupling; M = k_theta sin(theta) at equilibrium
    let (k, m) = (6.09, 1.5);
    let mut sim = Sim::new(|s| {
        s.real[vr::U_C as usize] = 0.0;
        s.real[vr::K_THETA as usize] = k;
        s.real[vr::TAU_M as usize] = m;
    })
    .unwrap();
    for _ in 0..2000 {
        sim.step(0.05).unwrap();
    }
    let th = sim.real(vr::EULER + 1);
    assert!((th - (m / k).asin()).abs() < 1e-9, "{th}");
    // the quaternion output is that attitude
    let q: [f64; 4] = std::array::from_fn(|i| sim.real(vr::Q + i as u32));
    let e = quat::euler_zyx(&q);
    assert!((e.y - th).abs() < 1e-12 && e.x.abs() < 1e-12);
}

#[test]
fn kinematics_follow_the_seed() {
    let mut sim = Sim::new(|s| {
        s.real[vr::THETA0 as usize] = 0.3;
        s.real[vr::PSI0 as usize] = -0.7;
        s.real[vr::NU0_V as usize] = 0.2;
        s.real[vr::NU0_W as usize] = -0.1;
        s.real[vr::NU0_R as usize] = 0.05;
    })
    .unwrap();
    let (th, psi, u, v, w, r) = (0.3f64, -0.7f64, 1.5, 0.2, -0.1, 0.05);
    let vw = sim.vec3(vr::V_WORLD);
    let e = [
        u * th.cos() * psi.cos() - v * psi.sin() + w * th.sin() * psi.cos(),
        u * th.cos() * psi.sin() + v * psi.cos() + w * th.sin() * psi.sin(),
        -u * th.sin() + w * th.cos(),
    ];
    for i in 0..3 {
        assert!((vw[i] - e[i]).abs() < 1e-15);
    }
    // psi' = r / cos(theta): over a short step
    sim.step(1e-4).unwrap();
    let dpsi = (sim.real(vr::EULER + 2) - psi) / 1e-4;
    assert!((dpsi - r / th.cos()).abs() < 1e-4, "{dpsi}");
}

#[test]
fn pitch_at_ninety_degrees_is_refused() {
    let e = Sim::new(|s| s.real[vr::THETA0 as usize] = std::f64::consts::FRAC_PI_2).unwrap_err();
    assert!(e.to_string().contains("singular"), "{e}");
    let e = Sim::new(|s| s.real[vr::M22 as usize] = 0.0).unwrap_err();
    assert!(e.to_string().contains("m22"), "{e}");
}

#[test]
fn a_constant_current_carries_the_vehicle_and_leaves_the_relative_motion_unchanged() {
    // Fossen's relative-velocity form for a constant irrotational current: the motion relative
    // to the water is that of still water, the position is shifted by v_c t.
    let v_c = [0.3, -0.2, 0.05];
    let set = |s: &mut Store, c: [f64; 3]| {
        s.real[vr::THETA0 as usize] = 0.2;
        s.real[vr::PSI0 as usize] = 0.4;
        s.real[vr::NU0_V as usize] = 0.1;
        s.real[vr::U_C as usize] = 0.05; // below the Munk instability (first test)
        s.real[vr::TAU_M as usize] = 0.2;
        s.real[vr::TAU_N as usize] = -0.2;
        s.real[vr::V_C as usize..vr::V_C as usize + 3].copy_from_slice(&c);
    };
    let mut still = Sim::new(|s| set(s, [0.0; 3])).unwrap();
    let mut moving = Sim::new(|s| set(s, v_c)).unwrap();
    let h = 0.05;
    for k in 1..=100 {
        still.step(h).unwrap();
        moving.step(h).unwrap();
        let t = k as f64 * h;
        let (a, b) = (still.vec3(vr::P), moving.vec3(vr::P));
        for i in 0..3 {
            let e = (b[i] - a[i] - v_c[i] * t).abs();
            assert!(e < 1e-12 * (1.0 + a[i].abs() + t), "p[{i}] at {t} s: {e}");
        }
        for v in [vr::EULER + 1, vr::EULER + 2, vr::NU + 4, vr::NU + 5] {
            assert!((still.real(v) - moving.real(v)).abs() < 1e-12);
        }
    }
    // the outputs are over ground: R nu = v_world, and nu_dot is the rate of the output nu
    let (th, r) = (moving.real(vr::EULER + 1), moving.real(vr::NU + 5));
    assert!(
        th.abs() > 0.05 && th.abs() < 1.0 && r.abs() > 0.005 && r.abs() < 1.0,
        "theta {th}, r {r}"
    );
    let (th, psi) = (moving.real(vr::EULER + 1), moving.real(vr::EULER + 2));
    let r = nalgebra::Rotation3::from_euler_angles(0.0, th, psi);
    let nu = nalgebra::Vector3::new(moving.real(vr::NU), moving.real(vr::NU + 1), moving.real(vr::NU + 2));
    let vw = r * nu;
    let out = moving.vec3(vr::V_WORLD);
    for i in 0..3 {
        assert!(
            (vw[i] - out[i]).abs() < 1e-12,
            "v_world[{i}]: {} vs {} (theta {th}, psi {psi})",
            vw[i],
            out[i]
        );
    }
    // central difference of the output nu against nu_dot
    let dt = 1e-4;
    let before: [f64; 3] = std::array::from_fn(|i| moving.real(vr::NU + i as u32));
    moving.step(dt).unwrap();
    let nu_dot: [f64; 3] = std::array::from_fn(|i| moving.real(vr::NU_DOT + i as u32));
    moving.step(dt).unwrap();
    for i in 0..3 {
        let fd = (moving.real(vr::NU + i as u32) - before[i]) / (2.0 * dt);
        assert!(
            (fd - nu_dot[i]).abs() < 1e-6 * (1.0 + nu_dot[i].abs()),
            "nu_dot[{i}]: {fd} vs {}",
            nu_dot[i]
        );
    }
    // the declared direct feedthrough, at this generic attitude in the current
    // (nu_dot[1] declares tau[1] for the dynamic-surge option; constant surge ignores it)
    moving.check_feedthrough(&["nu_dot[1]"]);
}
