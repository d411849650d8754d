//! The controller through its law and its model interface, and in closed loop with the
//! `multirotor` plant and the `reference` trajectory (in process, via their `Model` impls).

use super::*;
use fmu_export::Logger;
use fmu_export::local::{ClosedLoop, Local};
use law::{Params, Reference, control};
use nalgebra::{Matrix3, Vector3};
use plant_physics::FramePreset;
use plant_physics::linalg::{rows, v3};
use plant_physics::rotors::MAX_ROTORS;
use plant_physics::so3;
use reference::trajectory::{self, Flat};

// ---------------------------------------------------------------------------------------
// helpers

fn reference_of(f: &Flat) -> Reference {
    Reference {
        x: std::array::from_fn(|k| f.p(k)),
    }
}

fn helix(t: f64) -> Reference {
    reference_of(&trajectory::seed001_helix(t, 0.0))
}

/// 8th-order central difference weights for the first derivative (offsets 1..=4).
const FD8: [f64; 4] = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];

fn fd8(plus: &[Vector3<f64>], minus: &[Vector3<f64>], h: f64) -> Vector3<f64> {
    (0..4).fold(Vector3::zeros(), |acc, k| acc + (plus[k] - minus[k]) * FD8[k]) / h
}

/// A generic off-reference state.
fn generic_state(d: &Reference) -> RigidBodyState {
    RigidBodyState {
        p: d.x[0] + Vector3::new(0.1, -0.2, 0.3),
        v: d.x[1] + Vector3::new(-0.3, 0.5, 0.2),
        r: so3::exp(&Vector3::new(0.3, -0.4, 1.1)),
        omega: Vector3::new(0.4, -0.9, 1.3),
    }
}

/// Flatness with zero yaw rate (independent of the law): the thrust vector
/// `F = m (g e3 - a_d) = f R e3` fixes `f = |F|` and `R e3`; `R' e3 = R (Omega x e3)` and
/// its derivative give `Omega_1,2` and `Omega_1,2'`, with `Omega_3 = 0`. Returns
/// `(f, f', R, Omega, Omega')` for a rotation `R` with that third column and yaw `psi`.
fn flat_state(k: &Params, d: &Reference, psi: f64) -> (f64, f64, Matrix3<f64>, Vector3<f64>, Vector3<f64>) {
    let e3 = Vector3::z();
    let force = (e3 * k.g - d.x[2]) * k.m;
    let force_dot = -d.x[3] * k.m;
    let force_ddot = -d.x[4] * k.m;
    let f = force.norm();
    let r3 = force / f;
    let f_dot = r3.dot(&force_dot);
    let r3_dot = (force_dot - r3 * f_dot) / f;
    // a rotation with third column r3: heading psi projected
    let hint = Vector3::new(psi.cos(), psi.sin(), 0.0);
    let b2 = r3.cross(&hint).normalize();
    let b1 = b2.cross(&r3);
    let r = Matrix3::from_columns(&[b1, b2, r3]);
    // R^T r3' = Omega x e3 = (Omega_2, -Omega_1, 0)
    let q = r.transpose() * r3_dot;
    let omega = Vector3::new(-q.y, q.x, 0.0);
    // f r3'' = F'' - f'' r3 - 2 f' r3';  R^T r3'' = Omega x (Omega x e3) + Omega' x e3
    let r3_ddot_perp = (force_ddot - r3_dot * (2.0 * f_dot)) / f;
    let qq = r.transpose() * r3_ddot_perp - omega.cross(&omega.cross(&e3));
    let omega_dot = Vector3::new(-qq.y, qq.x, 0.0);
    (f, f_dot, r, omega, omega_dot)
}

fn close(a: Vector3<f64>, b: Vector3<f64>, tol: f64, what: &str) {
    assert!((a - b).norm() <= tol * b.norm().max(1.0), "{what}: {a:?} vs {b:?}");
}

// ---------------------------------------------------------------------------------------
// the law

#[test]
fn hover_gives_exactly_m_g_and_zero_torque() {
    let k = Params::seed001();
    let p = Vector3::new(1.0, -2.0, -3.0);
    let x = RigidBodyState {
        p,
        v: Vector3::zeros(),
        r: Matrix3::identity(),
        omega: Vector3::zeros(),
    };
    let d = Reference::hover(p);
    let f = law::least_squares_thrust(&k, &x, &d);
    assert_eq!(f, k.m * k.g);
    let out = control(&k, &x, &d, f);
    assert_eq!(out.f_dot, 0.0);
    assert_eq!(out.tau, Vector3::zeros());
    assert_eq!(out.omega_d, Vector3::zeros());
    assert_eq!(out.e_a, Vector3::zeros());
    assert_eq!(law::advance_thrust(&k, &x, &d, f, 1e-3), f);
    // through the model, with the default parameters and inputs, after some steps
    let mut c = Local::<ExponentialFt>::new(|s| s.set_vec3(vr::P, p.into())).unwrap();
    c.store.set_vec3(vr::P_D, p.into());
    for _ in 0..100 {
        c.step(1e-3).unwrap();
    }
    assert_eq!(c.get("f"), 4.34 * 9.81);
    assert_eq!(c.store.vec3(vr::TAU), [0.0; 3]);
    let w_hover = (4.34 * 9.81 / 4.0 / plant_physics::rotors::IRIS_ROTORS.k_f).sqrt();
    for i in 0..4 {
        assert!((c.store.real[vr::W_CMD as usize + i] - w_hover).abs() < 1e-9 * w_hover);
    }
    assert_eq!(c.get("V_rot"), 0.0);
    assert_eq!(c.get("T_settle"), 0.0);
}

#[test]
fn on_the_helix_the_law_is_the_flatness_feedforward() {
    let k = Params::seed001();
    let mut worst: f64 = 0.0;
    for i in 0..40 {
        let t = 0.137 * i as f64;
        let d = helix(t);
        for psi in [0.0, 0.7, -2.0] {
            let (f, f_dot, r, omega, omega_dot) = flat_state(&k, &d, psi);
            // Omega^d does not depend on Omega: with Omega = Omega^d the error is exactly 0
            let mut x = RigidBodyState {
                p: d.x[0],
                v: d.x[1],
                r,
                omega: Vector3::zeros(),
            };
            x.omega = control(&k, &x, &d, f).omega_d;
            close(x.omega, omega, 1e-12, "Omega^d vs flatness");
            let out = control(&k, &x, &d, f);
            assert_eq!(out.e_omega, Vector3::zeros());
            assert!(out.e_a.norm() < 1e-14 && out.e_b.norm() == 0.0 && out.e_v.norm() == 0.0);
            assert!(
                (out.f_dot - f_dot).abs() < 1e-12 * f,
                "t = {t}: f' {} vs {f_dot}",
                out.f_dot
            );
            close(out.omega_d, omega, 1e-12, "Omega^d");
            close(out.omega_d_dot, omega_dot, 1e-11, "Omega^d'");
            assert_eq!(out.v_rot, 0.0);
            let tau_flat = omega.cross(&(k.j * omega)) + k.j * omega_dot;
            close(out.tau, tau_flat, 1e-11, "tau");
            worst = worst.max((out.tau - tau_flat).norm()).max((out.f_dot - f_dot).abs());
        }
        // f' = d/dt m |g e3 - a_d| (finite differences of the reference alone)
        let fm = |s: f64| (Vector3::z() * k.g - helix(s).x[2]).norm() * k.m;
        let h = 1e-3;
        let fd = (0..4).fold(0.0, |acc, j| {
            let o = (j + 1) as f64 * h;
            acc + (fm(t + o) - fm(t - o)) * FD8[j]
        }) / h;
        let (_, f_dot, ..) = flat_state(&k, &d, 0.0);
        assert!((fd - f_dot).abs() < 1e-9, "t = {t}: {fd} vs {f_dot}");
    }
    println!("seed 001 helix on track: worst |tau - tau_flat|, |f' - f'_flat| = {worst:.2e}");
}

/// The derivation of the module docs (and the sign the seed prints inconsistently): along
/// the exact kinematics with `Omega_1,2 = Omega^d_1,2` and `f' = f'(law)`, the error obeys
/// `(a~ + alpha v~)' = -zeta (a~ + alpha v~) - lambda (v~ + alpha b~)` at any state.
#[test]
fn the_thrust_rate_and_omega_d_close_the_linear_error_dynamics() {
    let k = Params::seed001();
    let e3 = Vector3::z();
    let mut worst: f64 = 0.0;
    for i in 0..25 {
        let t = 0.31 * i as f64;
        let d = helix(t);
        let mut x = generic_state(&d);
        x.r = so3::exp(&Vector3::new(0.2 * (i as f64).sin(), -0.3, 0.1 * i as f64));
        let f = 30.0 + 2.0 * i as f64;
        let out = control(&k, &x, &d, f);
        // any yaw rate: it does not move R e3
        let omega = out.omega_d + e3 * (0.5 - 0.1 * i as f64);
        let e_a = |s: f64| {
            let r = x.r * so3::exp(&(omega * s));
            let fs = f + out.f_dot * s;
            e3 * k.g - r.column(2) * (fs / k.m) - helix(t + s).x[2]
        };
        let h = 1e-3;
        let plus: Vec<_> = (1..=4).map(|j| e_a(j as f64 * h)).collect();
        let minus: Vec<_> = (1..=4).map(|j| e_a(-(j as f64) * h)).collect();
        let lhs = fd8(&plus, &minus, h) + out.e_a * k.alpha;
        let rhs = -(out.sigma_dot * k.zeta + out.sigma * k.lambda);
        close(lhs, rhs, 1e-9, "closed-loop error dynamics");
        worst = worst.max((lhs - rhs).norm());
        // the other sign of alpha v_d' would leave a residual 2 alpha a_d
        assert!(d.x[2].norm() * 2.0 * k.alpha > 1.0);
    }
    println!("(a~ + alpha v~)' + zeta (a~ + alpha v~) + lambda (v~ + alpha b~): worst {worst:.2e}");
}

/// The plant's kinematics from `(x0, f0)` at `t0` with constant `Omega = x0.omega` and
/// `f' = f'(law)`, integrated finely by RK4 over `target` seconds (either sign):
/// `p' = v`, `v' = g e3 - (f/m) R e3`, `R(s) = R0 exp(s Omega)`, reference `helix(t0 + s)`.
fn flow(k: &Params, x0: &RigidBodyState, f0: f64, t0: f64, target: f64) -> (RigidBodyState, f64) {
    let e3 = Vector3::z();
    let omega = x0.omega;
    let deriv = |s: f64, p: Vector3<f64>, v: Vector3<f64>, f: f64| {
        let r = x0.r * so3::exp(&(omega * s));
        let x = RigidBodyState { p, v, r, omega };
        let fd = law::f_dot_raw(k, &x, &helix(t0 + s), f);
        (v, e3 * k.g - r.column(2) * (f / k.m), fd)
    };
    let n = 40;
    let dt = target / n as f64;
    let (mut p, mut v, mut f) = (x0.p, x0.v, f0);
    for j in 0..n {
        let s = j as f64 * dt;
        let k1 = deriv(s, p, v, f);
        let k2 = deriv(
            s + dt / 2.0,
            p + k1.0 * (dt / 2.0),
            v + k1.1 * (dt / 2.0),
            f + k1.2 * dt / 2.0,
        );
        let k3 = deriv(
            s + dt / 2.0,
            p + k2.0 * (dt / 2.0),
            v + k2.1 * (dt / 2.0),
            f + k2.2 * dt / 2.0,
        );
        let k4 = deriv(s + dt, p + k3.0 * dt, v + k3.1 * dt, f + k3.2 * dt);
        p += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (dt / 6.0);
        v += (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (dt / 6.0);
        f += (k1.2 + k2.2 * 2.0 + k3.2 * 2.0 + k4.2) * (dt / 6.0);
    }
    let x = RigidBodyState {
        p,
        v,
        r: x0.r * so3::exp(&(omega * target)),
        omega,
    };
    (x, f)
}

/// `Omega^d'` and `f''` of the law equal the derivatives of `Omega^d` and `f'` along a
/// trajectory of the plant kinematics with the law's `f'`, any angular velocity.
#[test]
fn omega_d_dot_and_f_ddot_match_finite_differences() {
    let k = Params::seed001();
    let (mut worst, mut worst_f): (f64, f64) = (0.0, 0.0);
    for i in 0..12 {
        let t0 = 0.4 + 0.53 * i as f64;
        let d0 = helix(t0);
        let mut x0 = generic_state(&d0);
        x0.omega *= 1.0 - 0.1 * i as f64;
        let f0 = 38.0 + i as f64;
        let at = |s: f64| {
            let (x, f) = flow(&k, &x0, f0, t0, s);
            (
                control(&k, &x, &helix(t0 + s), f).omega_d,
                law::f_dot_raw(&k, &x, &helix(t0 + s), f),
            )
        };
        let h = 2e-3;
        let plus: Vec<_> = (1..=4).map(|j| at(j as f64 * h)).collect();
        let minus: Vec<_> = (1..=4).map(|j| at(-(j as f64) * h)).collect();
        let fd = fd8(
            &plus.iter().map(|a| a.0).collect::<Vec<_>>(),
            &minus.iter().map(|a| a.0).collect::<Vec<_>>(),
            h,
        );
        let an = control(&k, &x0, &d0, f0).omega_d_dot;
        close(an, fd, 1e-7, "Omega^d'");
        worst = worst.max((an - fd).norm() / fd.norm().max(1.0));
        let fdd = (0..4).fold(0.0, |acc, j| acc + (plus[j].1 - minus[j].1) * FD8[j]) / h;
        let an = law::f_ddot_raw(&k, &x0, &d0, f0);
        assert!((an - fdd).abs() < 1e-7 * fdd.abs().max(1.0), "f'': {an} vs {fdd}");
        worst_f = worst_f.max((an - fdd).abs() / fdd.abs().max(1.0));
    }
    println!("Omega^d', f'' vs finite differences along the kinematics: worst relative {worst:.2e}, {worst_f:.2e}");
}

/// One controller step against the thrust the continuous loop would have: the first-order
/// extension of the forcing has a local error O(h^3), the held-input update O(h^2).
#[test]
fn the_thrust_update_follows_the_moving_inputs() {
    let k = Params::seed001();
    let mut ratio: f64 = 0.0;
    for i in 0..10 {
        let t0 = 0.3 + 0.7 * i as f64;
        let d0 = helix(t0);
        let mut x0 = generic_state(&d0);
        x0.omega *= 0.5 + 0.1 * i as f64;
        let f0 = 36.0 + i as f64;
        let errs: Vec<(f64, f64)> = [4e-3, 2e-3, 1e-3]
            .iter()
            .map(|&h| {
                let (_, exact) = flow(&k, &x0, f0, t0, h);
                let one = law::advance_thrust(&k, &x0, &d0, f0, h) - exact;
                let held = law::advance_thrust_held(&k, &x0, &d0, f0, h) - exact;
                (one.abs(), held.abs())
            })
            .collect();
        // halving h divides the errors by ~8 and ~4
        for w in errs.windows(2) {
            assert!(w[1].0 < w[0].0 / 6.0 && w[1].1 < w[0].1 / 3.0, "{errs:?}");
        }
        assert!(errs[2].0 < 0.05 * errs[2].1, "{errs:?}");
        ratio = ratio.max(errs[2].0 / errs[2].1);
    }
    println!("thrust update at h = 1 ms: error with the first-order forcing / held inputs <= {ratio:.1e}");
}

#[test]
fn the_thrust_state_is_integrated_exactly_with_held_inputs() {
    let k = Params::seed001();
    let d = helix(1.3);
    let x = generic_state(&d);
    // f' is affine in f with slope -(alpha + zeta)
    let s0 = law::f_dot_raw(&k, &x, &d, 10.0);
    let s1 = law::f_dot_raw(&k, &x, &d, 50.0);
    assert!(((s1 - s0) / 40.0 + k.alpha + k.zeta).abs() < 1e-12);
    // exact solution vs a fine RK4
    let (f0, h) = (35.0, 0.05);
    let mut f = f0;
    let n = 1000;
    let dt = h / n as f64;
    for _ in 0..n {
        let k1 = law::f_dot_raw(&k, &x, &d, f);
        let k2 = law::f_dot_raw(&k, &x, &d, f + k1 * dt / 2.0);
        let k3 = law::f_dot_raw(&k, &x, &d, f + k2 * dt / 2.0);
        let k4 = law::f_dot_raw(&k, &x, &d, f + k3 * dt);
        f += (k1 + 2.0 * k2 + 2.0 * k3 + k4) * dt / 6.0;
    }
    let exact = law::advance_thrust_held(&k, &x, &d, f0, h);
    assert!((exact - f).abs() < 1e-11 * f, "{exact} vs {f}");
    // the clip
    let mut kl = k;
    kl.thrust_limits = Some((0.0, 36.0));
    let big = law::advance_thrust(&kl, &x, &d, 35.9, 10.0);
    assert!(big == 36.0 || big == 0.0, "{big}");
}

#[test]
fn the_finite_time_term_and_its_lyapunov_derivative() {
    // J e' = -L e / (e^T L e)^(1-1/p)  =>  V' = -(e^T L e)^(1/p); and the term vanishes at 0
    let k = Params::seed001();
    let l = Matrix3::new(2.0, 0.3, 0.0, 0.3, 1.0, 0.1, 0.0, 0.1, 1.5);
    for e in [Vector3::new(0.3, -0.2, 1.0), Vector3::new(1e-6, 0.0, -2e-6)] {
        let term = law::ft_term(&l, &e, k.p);
        let v_dot = -e.dot(&term);
        let q: f64 = e.dot(&(l * e));
        assert!((v_dot + q.powf(1.0 / k.p)).abs() < 1e-14 * q.powf(1.0 / k.p).max(1e-300));
    }
    assert_eq!(law::ft_term(&l, &Vector3::zeros(), k.p), Vector3::zeros());
    // continuity: |term| = O(|e|^(2/p - 1))
    let small = law::ft_term(&l, &Vector3::new(1e-12, 0.0, 0.0), k.p).norm();
    assert!(small < 1e-3, "{small}");
}

#[test]
fn mirrored_inputs_give_mirrored_outputs() {
    // Mirror about the x-z plane: S = diag(1, -1, 1). Polar vectors map by S, attitudes by
    // S R S, body angular quantities (axial vectors) by -S.
    let s = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
    let k = Params::seed001();
    let d = helix(0.7);
    let x = generic_state(&d);
    let xm = RigidBodyState {
        p: s * x.p,
        v: s * x.v,
        r: s * x.r * s,
        omega: -(s * x.omega),
    };
    let dm = Reference { x: d.x.map(|v| s * v) };
    let f = 41.0;
    let (a, b) = (control(&k, &x, &d, f), control(&k, &xm, &dm, f));
    assert!((a.f_dot - b.f_dot).abs() < 1e-12 * a.f_dot.abs().max(1.0));
    assert!((a.v_rot - b.v_rot).abs() < 1e-14);
    close(b.tau, -(s * a.tau), 1e-12, "tau");
    close(b.e_b, s * a.e_b, 1e-14, "e_b");
    close(b.e_a, s * a.e_a, 1e-14, "e_a");
    close(b.omega_d, -(s * a.omega_d), 1e-12, "Omega^d");
    close(b.omega_d_dot, -(s * a.omega_d_dot), 1e-12, "Omega^d'");
    close(b.e_omega, -(s * a.e_omega), 1e-12, "e_Omega");
    assert!((law::advance_thrust(&k, &x, &d, f, 0.01) - law::advance_thrust(&k, &xm, &dm, f, 0.01)).abs() < 1e-12);
    assert!(a.tau.norm() > 0.5, "a non-trivial case");
    // and a symmetric situation gives a symmetric command: hover mirrored onto itself
    let hx = RigidBodyState {
        p: Vector3::new(0.2, 0.0, -1.0),
        v: Vector3::new(0.1, 0.0, 0.0),
        r: so3::rotation_about_axis(&Vector3::y(), 0.2),
        omega: Vector3::new(0.0, 0.3, 0.0),
    };
    let out = control(&k, &hx, &Reference::hover(Vector3::new(0.0, 0.0, -1.0)), 40.0);
    // S-invariant inputs: polar outputs have no y component, axial ones only a y component
    assert!(out.e_a.y.abs() < 1e-15 && out.omega_d.x.abs() < 1e-15 && out.omega_d.z.abs() < 1e-15);
    assert!(out.tau.x.abs() < 1e-14 && out.tau.z.abs() < 1e-14 && out.tau.y.abs() > 1e-3);
}

#[test]
fn small_thrust_stays_finite() {
    let k = Params::seed001();
    let d = helix(0.2);
    let x = generic_state(&d);
    for f in [0.0, -5.0, 1e-9] {
        let out = control(&k, &x, &d, f);
        assert!(out.small_thrust);
        assert!(out.tau.iter().chain(out.omega_d_dot.iter()).all(|v| v.is_finite()));
    }
}

// ---------------------------------------------------------------------------------------
// the model interface

fn set_generic_inputs(s: &mut Store) {
    let d = helix(0.4);
    for (k, base) in [vr::P_D, vr::V_D, vr::A_D, vr::J_D, vr::S_D].into_iter().enumerate() {
        s.set_vec3(base, d.x[k].into());
    }
    s.set_vec3(vr::P, [0.1, 0.2, 0.3]);
    s.set_vec3(vr::V, [0.3, -0.1, 0.2]);
    s.set_mat3(vr::R, rows(&so3::exp(&Vector3::new(0.2, -0.3, 0.9))));
    s.set_vec3(vr::OMEGA, [0.5, -0.4, 2.0]);
}

#[test]
fn declared_feedthrough_covers_every_dependency() {
    let mut c = Local::<ExponentialFt>::new(set_generic_inputs).unwrap();
    for r in c.feedthrough_reactions() {
        let cut = r.name.starts_with("w_cmd") && r.value == 0.0;
        if ["f", "Omega_d[3]", "Omega_d_dot[3]"].contains(&r.name.as_str()) {
            // f is a state; the third components of Omega^d and its derivative are 0
            assert!(r.inputs_moving_it == 0 && !r.declares_any, "{}", r.name);
        } else {
            assert!((r.inputs_moving_it > 0 || cut) && r.declares_any, "output {}", r.name);
        }
    }
}

#[test]
fn w_cmd_realises_thrust_and_torque_through_the_allocation() {
    for frame in [0, 1, 2] {
        let mut c = Local::<ExponentialFt>::new(|s| s.integer[vr::FRAME as usize] = frame).unwrap();
        c.store.set_vec3(vr::P, [0.02, -0.01, 0.01]);
        c.store.set_vec3(vr::OMEGA, [0.01, 0.02, -0.01]);
        c.refresh();
        let preset = [FramePreset::QuadPlus, FramePreset::QuadX, FramePreset::Hexa][frame as usize];
        let rf = RotorFrame::iris(preset);
        let mut w = [0.0; MAX_ROTORS];
        w.copy_from_slice(&c.store.real[vr::W_CMD as usize..vr::W_CMD as usize + MAX_ROTORS]);
        let (f, tau) = rf.wrench_from_speeds(&w);
        assert!((f - c.get("f")).abs() < 1e-9 * f, "frame {frame}");
        let t = v3(c.store.vec3(vr::TAU));
        assert!((tau - t).norm() < 1e-9 * f, "frame {frame}: {tau:?} vs {t:?}");
    }
}

#[test]
fn gain_conditions_are_refused_with_their_name() {
    type Set = Box<dyn Fn(&mut Store)>;
    let cases: Vec<(Set, &str)> = vec![
        (Box::new(|s| s.real[vr::P_FT as usize] = 1.0), "p_ft"),
        (Box::new(|s| s.real[vr::P_FT as usize] = 2.0), "(1, 2)"),
        (Box::new(|s| s.real[vr::P_FT as usize] = 0.7), "p_ft"),
        (
            Box::new(|s| s.real[vr::L as usize + 8] = -0.1),
            "L is not positive definite",
        ),
        (Box::new(|s| s.real[vr::L as usize + 1] = 0.2), "L is not symmetric"),
        (Box::new(|s| s.real[vr::ALPHA as usize] = 0.0), "alpha"),
        (Box::new(|s| s.real[vr::ZETA as usize] = -1.0), "zeta"),
        (Box::new(|s| s.real[vr::LAMBDA as usize] = 0.0), "lambda"),
        (Box::new(|s| s.real[vr::J as usize + 1] = 0.01), "J"),
        (Box::new(|s| s.real[vr::M as usize] = 0.0), "m"),
        (Box::new(|s| s.real[vr::F_EPS as usize] = 0.0), "f_eps"),
        (Box::new(|s| s.integer[vr::FRAME as usize] = 9), "frame"),
        (
            Box::new(|s| {
                s.boolean[vr::LIMIT_THRUST as usize] = true;
                s.real[vr::F_MIN as usize] = 10.0;
                s.real[vr::F_MAX as usize] = 1.0;
            }),
            "f_min",
        ),
    ];
    for (set, what) in cases {
        let e = Local::<ExponentialFt>::new(|s| set(s)).expect_err("refused");
        assert!(matches!(e, ModelError::Error(_)));
        assert!(e.to_string().contains(what), "{what}: {e}");
    }
    // a tunable gain changed after initialization is re-checked
    let mut c = Local::<ExponentialFt>::new(|_| {}).unwrap();
    c.store.real[vr::P_FT as usize] = 2.5;
    let e = c.parameters_changed().unwrap_err();
    assert!(e.to_string().contains("(1, 2)"), "{e}");
}

#[test]
fn repeated_roots_and_small_thrust_are_warned() {
    let c = Local::<ExponentialFt>::new(|_| {}).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Ok, "{:?}", c.logger.recent);
    assert!(c.logger.recent.iter().any(|m| m.contains("roots of eq. (3)")));
    // zeta^2 = 4 lambda
    let c = Local::<ExponentialFt>::new(|s| {
        s.real[vr::ZETA as usize] = 4.0;
        s.real[vr::LAMBDA as usize] = 4.0;
    })
    .unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Warning);
    c.assert_logged("repeated roots");
    // alpha a root: s^2 + 4 s + 3 = (s + 1)(s + 3), alpha = 1
    let c = Local::<ExponentialFt>::new(|s| {
        s.real[vr::ALPHA as usize] = 1.0;
        s.real[vr::LAMBDA as usize] = 3.0;
    })
    .unwrap();
    c.assert_logged("repeated roots");
    // f(0) below f_eps
    let c = Local::<ExponentialFt>::new(|s| {
        s.boolean[vr::F0_AUTO as usize] = false;
        s.real[vr::F0 as usize] = 0.0;
    })
    .unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Warning);
    assert!(c.logger.recent.iter().any(|m| m.contains("f_eps")));
}

#[test]
fn serialized_state_restores_the_thrust_state() {
    use fmu_export::{Instance, describe};
    let guid = describe::describe::<ExponentialFt>().unwrap().guid;
    let mut inst = Instance::<ExponentialFt>::new("c", &guid, None, Logger::new(None, false)).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization().unwrap();
    inst.exit_initialization().unwrap();
    inst.set_real(&[vr::P, vr::V + 2, vr::OMEGA + 2], &[0.3, -0.4, 0.5])
        .unwrap();
    inst.do_step(0.0, 0.01).unwrap();
    inst.do_step(0.01, 0.01).unwrap();
    let bytes = inst.serialize(&inst.snapshot());
    let vrs: Vec<u32> = (vr::F..=vr::THRUST_ANGLE).collect();
    let mut before = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut before).unwrap();
    assert!(
        (before[0] - 4.34 * 9.81).abs() > 1e-3,
        "the thrust state moved: {}",
        before[0]
    );
    inst.do_step(0.02, 0.01).unwrap();
    let mut next = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut next).unwrap();
    inst.set_real(&[vr::P], &[-1.0]).unwrap();
    inst.do_step(0.03, 0.01).unwrap();
    let core = inst.deserialize(&bytes).unwrap();
    inst.restore(&core);
    let mut after = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut after).unwrap();
    assert_eq!(before, after);
    // and the continuation from the restored state is the same as the first time
    inst.do_step(0.02, 0.01).unwrap();
    inst.get_real(&vrs, &mut after).unwrap();
    assert_eq!(next, after);
}

// ---------------------------------------------------------------------------------------
// closed loop: multirotor + reference + exponential_ft at 1 kHz, through their Model impls

type Loop = ClosedLoop<multirotor::Multirotor, reference::Reference, ExponentialFt>;

/// Seed 001 setup: helix (reference trajectory 2), b(0) = [0, 0.35, 0], Omega(0) = [0, 0, 1].
fn seed001_loop() -> Loop {
    let l = Loop::new(
        |s| {
            s.set_vec3(multirotor::vr::P0, [0.0, 0.35, 0.0]);
            s.set_vec3(multirotor::vr::OMEGA0, [0.0, 0.0, 1.0]);
        },
        |s| s.integer[reference::vr::TRAJECTORY as usize] = 2,
        |_| {},
    )
    .unwrap();
    assert_eq!(l.link_counts(), [3 + 3 + 9 + 3, 5 * 3, 1 + 3 + 8]);
    l
}

/// `b~(t0 + tau)` from `(b~, v~, a~)(t0)` by eq. (3), `b~''' = -(alpha + zeta) b~'' - (zeta
/// alpha + lambda) b~' - alpha lambda b~` (RK4, fine steps).
fn eq3_prediction(k: &Params, x0: [Vector3<f64>; 3], tau: f64) -> Vector3<f64> {
    let (c2, c1, c0) = (k.alpha + k.zeta, k.zeta * k.alpha + k.lambda, k.alpha * k.lambda);
    let f = |x: [Vector3<f64>; 3]| [x[1], x[2], -(x[2] * c2 + x[1] * c1 + x[0] * c0)];
    let n = 20_000;
    let h = tau / n as f64;
    let mut x = x0;
    let add = |a: [Vector3<f64>; 3], b: [Vector3<f64>; 3], s: f64| [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s];
    for _ in 0..n {
        let k1 = f(x);
        let k2 = f(add(x, k1, h / 2.0));
        let k3 = f(add(x, k2, h / 2.0));
        let k4 = f(add(x, k3, h));
        for i in 0..3 {
            x[i] += (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (h / 6.0);
        }
    }
    x[0]
}

/// Measurements of one closed-loop run on the seed 001 setup.
#[derive(Debug)]
struct Run {
    v0: f64,
    bound: f64,
    e_omega0: f64,
    t_settle: Option<f64>,
    max_e_omega_after: f64,
    worst_bound_excess: f64,
    /// |b~| at 1, 3, 5, 10 s.
    eb: [f64; 4],
    /// max |b~| over [8, 10] s.
    floor: f64,
    /// (b~, v~, a~) at 1 s and b~ at 3 s.
    at1: [Vector3<f64>; 3],
    eb3: Vector3<f64>,
    yaw_rate_end: f64,
}

fn run_seed001(h: f64) -> Run {
    let mut l = seed001_loop();
    assert_eq!(
        l.ctrl.logger.worst,
        fmu_export::Status::Ok,
        "{:?}",
        l.ctrl.logger.recent
    );
    let cfg = l.ctrl.cfg.clone();
    let k = cfg.params;
    let v0 = l.ctrl.get("V_rot");
    let settle = cfg.settling(v0);
    let bound = l.ctrl.get("T_settle");
    let b = 1.0 - 1.0 / k.p;
    let mut r = Run {
        v0,
        bound,
        e_omega0: l.ctrl.get("e_Omega_norm"),
        t_settle: None,
        max_e_omega_after: 0.0,
        worst_bound_excess: f64::NEG_INFINITY,
        eb: [0.0; 4],
        floor: 0.0,
        at1: [Vector3::zeros(); 3],
        eb3: Vector3::zeros(),
        yaw_rate_end: 0.0,
    };
    let n = (10.0 / h).round() as usize;
    let at = |ts: f64| (ts / h).round() as usize;
    for i in 0..n {
        let t = i as f64 * h;
        l.step(h).unwrap();
        let tn = t + h;
        let e = l.ctrl.get("e_Omega_norm");
        let v = l.ctrl.get("V_rot");
        if tn <= bound {
            // V^(1-1/p) lies below the line of the comparison lemma (small ZOH slack)
            let line = v0.powf(b) - b * settle.c.powf(1.0 / k.p) * tn;
            r.worst_bound_excess = r.worst_bound_excess.max(v.powf(b) - line.max(0.0));
        }
        if r.t_settle.is_none() && e < 1e-3 {
            r.t_settle = Some(tn);
        }
        if tn >= 2.0 * bound {
            r.max_e_omega_after = r.max_e_omega_after.max(e);
        }
        if i + 1 == at(1.0) {
            r.at1 = [
                v3(l.ctrl.store.vec3(vr::E_B)),
                v3(l.ctrl.store.vec3(vr::E_V)),
                v3(l.ctrl.store.vec3(vr::E_A)),
            ];
        }
        if i + 1 == at(3.0) {
            r.eb3 = v3(l.ctrl.store.vec3(vr::E_B));
        }
        for (j, ts) in [1.0, 3.0, 5.0, 10.0].into_iter().enumerate() {
            if i + 1 == at(ts) {
                r.eb[j] = l.ctrl.get("e_b_norm");
            }
        }
        if i + 1 >= at(8.0) {
            r.floor = r.floor.max(l.ctrl.get("e_b_norm"));
        }
    }
    r.yaw_rate_end = l.plant.store.vec3(multirotor::vr::OMEGA)[2];
    r
}

#[test]
fn closed_loop_seed001_helix_converges_and_e_omega_settles_in_finite_time() {
    let k = Params::seed001();
    let r = run_seed001(1e-3);
    let fine = run_seed001(2.5e-4);
    let t_settle = r.t_settle.expect("e_Omega settles");
    let predicted = eq3_prediction(&k, r.at1, 2.0);
    println!(
        "seed 001 helix, exponential_ft at 1 kHz: |e_Omega(0)| = {:.4} rad/s, V_rot(0) = {:.4e} J; |e_Omega| < 1e-3 \
         rad/s from t = {t_settle:.3} s (finite-time bound {:.3} s), max |e_Omega| after twice the bound {:.2e} rad/s; \
         V^(1-1/p) above the comparison line by at most {:.2e}; |b~| at 1, 3, 5, 10 s = {:.3e}, {:.3e}, {:.3e}, \
         {:.3e} m; max |b~| over [8, 10] s = {:.3e} m (at 4 kHz: {:.3e} m, settled at {:.3} s); eq. (3) from the \
         errors at 1 s predicts |b~(3 s)| = {:.3e} m, difference {:.2e} m; yaw rate at 10 s {:.1e} rad/s",
        r.e_omega0,
        r.v0,
        r.bound,
        r.max_e_omega_after,
        r.worst_bound_excess,
        r.eb[0],
        r.eb[1],
        r.eb[2],
        r.eb[3],
        r.floor,
        fine.floor,
        fine.t_settle.unwrap_or(f64::NAN),
        predicted.norm(),
        (r.eb3 - predicted).norm(),
        r.yaw_rate_end,
    );
    assert!(t_settle <= r.bound, "settled at {t_settle} s, bound {} s", r.bound);
    assert!(r.max_e_omega_after < 1e-4, "{}", r.max_e_omega_after);
    // V^(1-1/p) stays below the comparison-lemma line up to 1 % of its initial value (hold)
    assert!(
        r.worst_bound_excess < 0.01 * r.v0.powf(1.0 - 1.0 / k.p),
        "{}",
        r.worst_bound_excess
    );
    assert!(
        r.eb[1] < 0.03 && r.eb[2] < 1e-3 && r.floor < 5e-4,
        "{:?} {}",
        r.eb,
        r.floor
    );
    // the floor is the zero-order hold's, O(h): a quarter of the step, a quarter of the floor
    assert!(fine.floor < 0.3 * r.floor, "{} vs {}", fine.floor, r.floor);
    // from 1 s on (e_Omega settled) the position error is the solution of eq. (3)
    assert!(
        (r.eb3 - predicted).norm() < 2.0 * r.floor,
        "{:?} vs {predicted:?}",
        r.eb3
    );
    // yaw rate stabilized to zero
    assert!(r.yaw_rate_end.abs() < 1e-3);
}

/// The thrust state integrates the values of the start of the step whether the master steps the
/// controller with the inputs of the start of the step (Jacobi) or, after the plant, with those of
/// its end (Gauss-Seidel): both runs agree to round-off. (Integrating the inputs present at
/// fmi2DoStep, the Gauss-Seidel run left the Jacobi one by 6e-4 m on the seed's helix.)
#[test]
fn jacobi_and_gauss_seidel_sweeps_give_the_same_loop() {
    let mut a = seed001_loop();
    let mut b = seed001_loop();
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for _ in 0..2000 {
        a.step(h).unwrap();
        b.step_gauss_seidel(h).unwrap();
        worst = worst.max((a.ctrl.real(vr::F) - b.ctrl.real(vr::F)).abs());
        worst = worst.max((Vector3::from(a.ctrl.vec3(vr::TAU)) - Vector3::from(b.ctrl.vec3(vr::TAU))).norm());
        worst = worst.max((Vector3::from(a.ctrl.vec3(vr::E_B)) - Vector3::from(b.ctrl.vec3(vr::E_B))).norm());
    }
    println!("Jacobi vs Gauss-Seidel sweep over 2 s of the seed 001 helix: max difference {worst:.2e}");
    assert!(worst < 1e-12, "{worst}");
}
