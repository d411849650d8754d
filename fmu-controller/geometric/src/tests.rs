//! The controller through its law and its model interface, and in closed loop with the
//! `multirotor` plant and the `reference` trajectory (in process, via their `Model` impls).

use super::*;
use fmu_export::Logger;
use fmu_export::local::{ClosedLoop, Local};
use law::{Params, Reference, control};
use nalgebra::{Matrix3, Vector3};
use plant_physics::FramePreset;
use plant_physics::linalg::{mat3, rows, v3};
use plant_physics::rotors::MAX_ROTORS;
use plant_physics::{RigidBody, RigidBodyState, Wrench, so3};
use reference::trajectory::{self, Flat};

// ---------------------------------------------------------------------------------------
// helpers

fn reference_of(f: &Flat) -> Reference {
    Reference {
        x: std::array::from_fn(|k| f.p(k)),
        b1d: f.b1d(),
    }
}

/// The state on the reference: x = x_d, v = v_d, R = R_c, Omega = Omega_c (a fixed point:
/// R_c does not depend on R, Omega_c not on Omega).
fn on_track(k: &Params, d: &Reference) -> RigidBodyState {
    let mut x = RigidBodyState {
        p: d.x[0],
        v: d.x[1],
        r: Matrix3::identity(),
        omega: Vector3::zeros(),
    };
    for _ in 0..3 {
        let out = control(k, &x, d);
        x.r = out.cmd.r_c;
        x.omega = out.cmd.omega_c;
    }
    x
}

/// 8th-order central difference weights for the first derivative (offsets 1..=4).
const FD8: [f64; 4] = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];

fn fd8<T>(samples_plus: &[T], samples_minus: &[T], h: f64) -> T
where
    T: Copy + std::ops::Sub<Output = T> + std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
{
    let mut acc = (samples_plus[0] - samples_minus[0]) * FD8[0];
    for k in 1..4 {
        acc = acc + (samples_plus[k] - samples_minus[k]) * FD8[k];
    }
    acc * (1.0 / h)
}

fn rel(a: Vector3<f64>, b: Vector3<f64>) -> f64 {
    (a - b).norm() / b.norm().max(1.0)
}

// ---------------------------------------------------------------------------------------
// the law

#[test]
fn hover_gives_exactly_m_g_and_zero_torque() {
    let k = Params::lee();
    let p = Vector3::new(1.0, -2.0, -3.0);
    let x = RigidBodyState {
        p,
        v: Vector3::zeros(),
        r: Matrix3::identity(),
        omega: Vector3::zeros(),
    };
    let out = control(&k, &x, &Reference::hover(p));
    assert_eq!(out.f, k.m * k.g);
    assert_eq!(out.tau, Vector3::zeros());
    assert_eq!(out.cmd.r_c, Matrix3::identity());
    assert_eq!(out.psi, 0.0);
    // through the model, with the default parameters (Lee et al.) and default inputs
    let mut c = Local::<Geometric>::new(|s| s.set_vec3(vr::P, p.into())).unwrap();
    c.store.set_vec3(vr::P_D, p.into());
    c.refresh();
    assert_eq!(c.get("f"), 4.34 * 9.81);
    assert_eq!(c.store.vec3(vr::TAU), [0.0; 3]);
    let w_hover = (4.34 * 9.81 / 4.0 / plant_physics::rotors::IRIS_ROTORS.k_f).sqrt();
    for i in 0..4 {
        assert!((c.store.real[vr::W_CMD as usize + i] - w_hover).abs() < 1e-9 * w_hover);
    }
    assert!(
        c.store.real[vr::W_CMD as usize + 4..vr::W_CMD as usize + 8]
            .iter()
            .all(|&w| w == 0.0)
    );
}

#[test]
fn on_the_helix_the_law_is_the_flatness_feedforward() {
    let k = Params::lee();
    let e3 = Vector3::z();
    let mut worst: f64 = 0.0;
    for i in 0..40 {
        let t = 0.137 * i as f64;
        let d = reference_of(&trajectory::lee_helix(t));
        let x = on_track(&k, &d);
        let out = control(&k, &x, &d);
        let f_flat = k.m * (e3 * k.g - d.x[2]).norm();
        let (w, dw) = (out.cmd.omega_c, out.cmd.omega_c_dot);
        let tau_flat = w.cross(&(k.j * w)) + k.j * dw;
        assert!(
            (out.f - f_flat).abs() < 1e-12 * f_flat,
            "t = {t}: f {} vs {f_flat}",
            out.f
        );
        let e = (out.tau - tau_flat).norm();
        assert!(
            e < 1e-12 * tau_flat.norm().max(1.0),
            "t = {t}: tau {:?} vs {tau_flat:?}",
            out.tau
        );
        assert!(out.e_x.norm() == 0.0 && out.e_r.norm() < 1e-15 && out.e_omega.norm() < 1e-13);
        // independent check of the roll/pitch rates from the jerk: with f b3 = m (g e3 - a),
        // b3' = -(m/f) (j - (j.b3) b3) = R_c (Omega_c x e3) = R_c (Omega_2, -Omega_1, 0)
        let b3 = out.cmd.r_c.column(2).into_owned();
        let b3_dot = -(d.x[3] - b3 * d.x[3].dot(&b3)) * (k.m / f_flat);
        let w1 = -out.cmd.r_c.column(1).dot(&b3_dot);
        let w2 = out.cmd.r_c.column(0).dot(&b3_dot);
        assert!(
            (w[0] - w1).abs() < 1e-12 && (w[1] - w2).abs() < 1e-12,
            "t = {t}: {w:?} vs {w1} {w2}"
        );
        worst = worst.max(e).max((out.f - f_flat).abs());
    }
    println!("helix on track: worst |f - f_flat|, |tau - tau_flat| = {worst:.2e}");
}

/// hat(Omega) from R, R' samples: vee(R^T R').
fn omega_from(r: &Matrix3<f64>, r_dot: &Matrix3<f64>) -> Vector3<f64> {
    so3::vee(&(r.transpose() * r_dot))
}

#[test]
fn omega_c_and_omega_c_dot_match_finite_differences_on_the_helix() {
    let k = Params::lee();
    let h = 1e-3;
    let eval = |t: f64| {
        let d = reference_of(&trajectory::lee_helix(t));
        control(&k, &on_track(&k, &d), &d).cmd
    };
    let mut worst: f64 = 0.0;
    for i in 0..30 {
        let t = 0.05 + 0.21 * i as f64;
        let c = eval(t);
        let plus: Vec<_> = (1..=4).map(|j| eval(t + j as f64 * h)).collect();
        let minus: Vec<_> = (1..=4).map(|j| eval(t - j as f64 * h)).collect();
        let rp: Vec<_> = plus.iter().map(|c| c.r_c).collect();
        let rm: Vec<_> = minus.iter().map(|c| c.r_c).collect();
        let w_fd = omega_from(&c.r_c, &fd8(&rp, &rm, h));
        let wp: Vec<_> = plus.iter().map(|c| c.omega_c).collect();
        let wm: Vec<_> = minus.iter().map(|c| c.omega_c).collect();
        let dw_fd = fd8(&wp, &wm, h);
        let e1 = rel(w_fd, c.omega_c);
        let e2 = rel(dw_fd, c.omega_c_dot);
        assert!(e1 < 1e-6, "t = {t}: Omega_c {:?} vs FD {w_fd:?}", c.omega_c);
        assert!(e2 < 1e-6, "t = {t}: Omega_c_dot {:?} vs FD {dw_fd:?}", c.omega_c_dot);
        worst = worst.max(e1).max(e2);
    }
    println!("helix on track: Omega_c, Omega_c_dot vs finite differences of R_c: worst relative {worst:.2e}");
}

/// Lee Case I with the law evaluated at every integrator stage (continuous-time feedback):
/// the samples are a solution of the closed-loop ODE, off the reference during the
/// transient, so R_c(t) along them must differentiate to Omega_c and Omega_c_dot.
#[test]
fn omega_c_and_omega_c_dot_match_finite_differences_in_a_closed_loop_transient() {
    let k = Params::lee();
    let body = RigidBody::new(k.m, k.j).unwrap();
    let h = 1e-3;
    let wrench = |t: f64, s: &RigidBodyState| {
        let d = reference_of(&trajectory::lee_helix(t));
        let x = RigidBodyState {
            p: s.p,
            v: s.v,
            r: s.r,
            omega: s.omega,
        };
        let out = control(&k, &x, &d);
        Wrench {
            force_world: Vector3::new(0.0, 0.0, k.m * k.g) - s.r.column(2) * out.f,
            torque_body: out.tau,
        }
    };
    let mut s = RigidBodyState::at_rest(Vector3::zeros(), Matrix3::identity());
    let n = 3000;
    let mut cmds = Vec::with_capacity(n + 1);
    let mut max_ex: f64 = 0.0;
    for i in 0..=n {
        let t = i as f64 * h;
        let d = reference_of(&trajectory::lee_helix(t));
        let out = control(
            &k,
            &RigidBodyState {
                p: s.p,
                v: s.v,
                r: s.r,
                omega: s.omega,
            },
            &d,
        );
        max_ex = max_ex.max(out.e_x.norm());
        cmds.push(out.cmd);
        s = body.step(&s, h, |tau, st| wrench(t + tau, st));
    }
    let mut worst: f64 = 0.0;
    for i in (4..n - 4).step_by(7) {
        let c = &cmds[i];
        let rp: Vec<_> = (1..=4).map(|j| cmds[i + j].r_c).collect();
        let rm: Vec<_> = (1..=4).map(|j| cmds[i - j].r_c).collect();
        let w_fd = omega_from(&c.r_c, &fd8(&rp, &rm, h));
        let wp: Vec<_> = (1..=4).map(|j| cmds[i + j].omega_c).collect();
        let wm: Vec<_> = (1..=4).map(|j| cmds[i - j].omega_c).collect();
        let dw_fd = fd8(&wp, &wm, h);
        let (e1, e2) = (rel(w_fd, c.omega_c), rel(dw_fd, c.omega_c_dot));
        assert!(
            e1 < 1e-6,
            "t = {}: Omega_c {:?} vs FD {w_fd:?}",
            i as f64 * h,
            c.omega_c
        );
        assert!(
            e2 < 1e-6,
            "t = {}: Omega_c_dot {:?} vs FD {dw_fd:?}",
            i as f64 * h,
            c.omega_c_dot
        );
        worst = worst.max(e1).max(e2);
    }
    assert!(max_ex > 0.5, "the run starts off the reference (|e_x(0)| = 0.6 m)");
    println!("closed-loop transient: Omega_c, Omega_c_dot vs finite differences of R_c: worst relative {worst:.2e}");
}

/// Continuous-time feedback (the law at every integrator stage): once R = R_c the coupling
/// term X vanishes and the position error obeys m e'' + kv e' + kx e = 0 exactly (seed 004,
/// closed-loop linear part). From the state at 5 s, the closed form must predict 10 s.
#[test]
fn closed_loop_position_error_is_the_linear_error_dynamics_once_attitude_converged() {
    let k = Params::lee();
    let body = RigidBody::new(k.m, k.j).unwrap();
    let h = 1e-3;
    let law = |t: f64, s: &RigidBodyState| {
        let d = reference_of(&trajectory::lee_helix(t));
        control(
            &k,
            &RigidBodyState {
                p: s.p,
                v: s.v,
                r: s.r,
                omega: s.omega,
            },
            &d,
        )
    };
    let mut s = RigidBodyState::at_rest(Vector3::zeros(), Matrix3::identity());
    let mut e5 = (Vector3::zeros(), Vector3::zeros());
    for i in 0..10_000 {
        let t = i as f64 * h;
        if i == 5000 {
            let o = law(t, &s);
            assert!(o.psi < 1e-12, "attitude converged by 5 s: Psi = {}", o.psi);
            e5 = (o.e_x, o.e_v);
        }
        s = body.step(&s, h, |tau, st| {
            let o = law(t + tau, st);
            Wrench {
                force_world: Vector3::new(0.0, 0.0, k.m * k.g) - st.r.column(2) * o.f,
                torque_body: o.tau,
            }
        });
    }
    let e10 = law(10.0, &s).e_x;
    let predicted = linear_error(&k, e5.0, e5.1, 5.0);
    println!(
        "continuous feedback: |e_x(5 s)| = {:.3e} m, |e_x(10 s)| = {:.3e} m, linear prediction {:.3e} m, difference \
         {:.2e} m",
        e5.0.norm(),
        e10.norm(),
        predicted.norm(),
        (e10 - predicted).norm()
    );
    assert!((e10 - predicted).norm() < 1e-9, "{e10:?} vs {predicted:?}");
}

#[test]
fn mirrored_inputs_give_mirrored_outputs() {
    // Mirror about the x-z plane: S = diag(1, -1, 1). Polar vectors map by S, attitudes by
    // S R S, body angular quantities (axial vectors) by -S.
    let s = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
    let k = Params::lee();
    let d = reference_of(&trajectory::lee_helix(0.7));
    let x = RigidBodyState {
        p: d.x[0] + Vector3::new(0.1, -0.2, 0.3),
        v: d.x[1] + Vector3::new(-0.3, 0.5, 0.2),
        r: so3::exp(&Vector3::new(0.3, -0.4, 1.1)),
        omega: Vector3::new(0.4, -0.9, 1.3),
    };
    let xm = RigidBodyState {
        p: s * x.p,
        v: s * x.v,
        r: s * x.r * s,
        omega: -(s * x.omega),
    };
    let dm = Reference {
        x: d.x.map(|v| s * v),
        b1d: d.b1d.map(|v| s * v),
    };
    let (a, b) = (control(&k, &x, &d), control(&k, &xm, &dm));
    let close = |u: Vector3<f64>, w: Vector3<f64>, what: &str| {
        assert!((u - w).norm() < 1e-12 * w.norm().max(1.0), "{what}: {u:?} vs {w:?}");
    };
    assert!((a.f - b.f).abs() < 1e-12 * a.f.abs());
    assert!((a.psi - b.psi).abs() < 1e-14);
    close(b.tau, -(s * a.tau), "tau");
    close(b.e_x, s * a.e_x, "e_x");
    close(b.e_v, s * a.e_v, "e_v");
    close(b.e_r, -(s * a.e_r), "e_R");
    close(b.e_omega, -(s * a.e_omega), "e_Omega");
    close(b.cmd.omega_c, -(s * a.cmd.omega_c), "Omega_c");
    close(b.cmd.omega_c_dot, -(s * a.cmd.omega_c_dot), "Omega_c_dot");
    assert!((b.cmd.r_c - s * a.cmd.r_c * s).amax() < 1e-14);
    assert!(a.tau.norm() > 1.0, "a non-trivial case");
}

#[test]
fn degenerate_commands_stay_finite() {
    let k = Params::lee();
    // free fall demanded: A = 0 (a_d = g e3)
    let mut d = Reference::hover(Vector3::zeros());
    d.x[2] = Vector3::new(0.0, 0.0, k.g);
    let x = RigidBodyState {
        p: Vector3::zeros(),
        v: Vector3::zeros(),
        r: so3::exp(&Vector3::new(0.2, 0.0, 0.0)),
        omega: Vector3::zeros(),
    };
    let out = control(&k, &x, &d);
    assert!(out.cmd.degenerate.force && out.f.abs() < 1e-12);
    assert!((out.cmd.r_c.column(2) - x.r.column(2)).norm() < 1e-15);
    // heading along the thrust axis
    let mut d = Reference::hover(Vector3::zeros());
    d.b1d[0] = Vector3::z();
    let out = control(&k, &x, &d);
    assert!(out.cmd.degenerate.heading);
    assert!(out.tau.iter().chain(out.cmd.omega_c_dot.iter()).all(|v| v.is_finite()));
    so3::check_rotation(&out.cmd.r_c, 1e-12).unwrap();
}

#[test]
fn thrust_clip_applies_only_when_asked() {
    let mut k = Params::lee();
    let x = RigidBodyState {
        p: Vector3::zeros(),
        v: Vector3::zeros(),
        r: so3::rotation_about_axis(&Vector3::x(), 178.2f64.to_radians()),
        omega: Vector3::zeros(),
    };
    let d = Reference::hover(Vector3::zeros());
    let free = control(&k, &x, &d);
    assert!(
        (free.f - k.m * k.g * 178.2f64.to_radians().cos()).abs() < 1e-12,
        "{}",
        free.f
    );
    k.thrust_limits = Some((0.0, 80.0));
    let clipped = control(&k, &x, &d);
    assert_eq!(clipped.f, 0.0);
    assert_eq!(clipped.f_unclipped, free.f);
}

// ---------------------------------------------------------------------------------------
// the model interface

#[test]
fn declared_feedthrough_covers_every_dependency() {
    let mut c = Local::<Geometric>::new(|_| {}).unwrap();
    // a generic operating point: off the helix, tilted, rotating
    let d = trajectory::lee_helix(0.4);
    for k in 0..5 {
        c.store
            .set_vec3([vr::P_D, vr::V_D, vr::A_D, vr::J_D, vr::S_D][k], d.p(k).into());
    }
    let b = d.b1d();
    for (k, base) in [vr::B1D, vr::B1D_DOT, vr::B1D_DDOT].into_iter().enumerate() {
        c.store.set_vec3(base, b[k].into());
    }
    c.store.set_vec3(vr::P, [0.1, 0.2, 0.3]);
    c.store.set_vec3(vr::V, [0.3, -0.1, 0.2]);
    c.store.set_mat3(vr::R, rows(&so3::exp(&Vector3::new(0.2, -0.3, 0.9))));
    c.store.set_vec3(vr::OMEGA, [0.5, -0.4, 2.0]);
    let reactions = c.feedthrough_reactions();
    for r in &reactions {
        // a rotor whose thrust is cut to 0 (negative demand, or beyond the frame's rotors)
        // does not move; every other output must react to some input
        let cut = r.name.starts_with("w_cmd") && r.value == 0.0;
        assert!(
            (r.inputs_moving_it > 0 || cut) && r.declares_any,
            "output {} is feedthrough",
            r.name
        );
    }
    assert!(reactions.iter().filter(|r| r.inputs_moving_it > 0).count() >= reactions.len() - 6);
}

#[test]
fn w_cmd_realises_thrust_and_torque_through_the_allocation() {
    for frame in [0, 1, 2] {
        let mut c = Local::<Geometric>::new(|s| s.integer[vr::FRAME as usize] = frame).unwrap();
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
fn bad_parameters_are_refused_with_their_name() {
    for (set, what) in [
        (
            Box::new(|s: &mut Store| s.real[vr::KX as usize] = 0.0) as Box<dyn Fn(&mut Store)>,
            "kx",
        ),
        (Box::new(|s: &mut Store| s.real[vr::KOMEGA as usize] = -1.0), "kOmega"),
        (Box::new(|s: &mut Store| s.real[vr::J as usize + 1] = 0.01), "J"),
        (Box::new(|s: &mut Store| s.real[vr::M as usize] = 0.0), "m"),
        (Box::new(|s: &mut Store| s.integer[vr::FRAME as usize] = 9), "frame"),
        (
            Box::new(|s: &mut Store| {
                s.boolean[vr::LIMIT_THRUST as usize] = true;
                s.real[vr::F_MIN as usize] = 10.0;
                s.real[vr::F_MAX as usize] = 1.0;
            }),
            "f_min",
        ),
    ] {
        let e = Local::<Geometric>::new(|s| set(s)).expect_err("refused");
        assert!(e.to_string().contains(what), "{what}: {e}");
    }
}

#[test]
fn gain_conditions_are_checked_at_initialization() {
    // hover, no error: nothing to warn about
    let c = Local::<Geometric>::new(|_| {}).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Ok, "{:?}", c.logger.recent);
    c.assert_logged("position-tracking theorem");
    // Case II attitude: outside the position theorem's region, inside the attitude one
    let r0 = so3::rotation_about_axis(&Vector3::x(), 178.2f64.to_radians());
    let c = Local::<Geometric>::new(|s| s.set_mat3(vr::R, rows(&r0))).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Warning);
    c.assert_logged(">= 1: outside the region");
    assert!(!c.logger.recent.iter().any(|m| m.contains("region of attraction of")));
    // a large initial angular-velocity error leaves the attitude region too
    let c = Local::<Geometric>::new(|s| s.set_vec3(vr::OMEGA, [0.0, 0.0, 40.0])).unwrap();
    c.assert_logged("region of attraction of");
}

#[test]
fn serialized_state_restores_the_controller() {
    use fmu_export::{Instance, describe};
    let guid = describe::describe::<Geometric>().unwrap().guid;
    let mut inst = Instance::<Geometric>::new("c", &guid, None, Logger::new(None, false)).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization().unwrap();
    inst.set_integer(&[vr::FRAME], &[1]).unwrap();
    inst.exit_initialization().unwrap();
    inst.set_real(&[vr::P, vr::OMEGA + 2], &[0.3, 0.5]).unwrap();
    inst.do_step(0.0, 0.01).unwrap();
    let bytes = inst.serialize(&inst.snapshot());
    let vrs: Vec<u32> = (vr::F..vr::OMEGA_C_DOT + 3).collect();
    let mut before = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut before).unwrap();
    inst.set_real(&[vr::P], &[-1.0]).unwrap();
    inst.do_step(0.01, 0.01).unwrap();
    let core = inst.deserialize(&bytes).unwrap();
    inst.restore(&core);
    let mut after = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut after).unwrap();
    assert_eq!(before, after);
}

// ---------------------------------------------------------------------------------------
// closed loop: multirotor + reference + geometric at 1 kHz, through their Model impls

type Loop = ClosedLoop<multirotor::Multirotor, reference::Reference, Geometric>;

fn norm3(s: &Local<Geometric>, vr: u32) -> f64 {
    v3(s.store.vec3(vr)).norm()
}

/// Closed form of the translational error dynamics once the attitude has converged
/// (R = R_c makes the coupling term X vanish): m e'' + kv e' + kx e = 0 from (e0, e0') after
/// `tau` seconds, underdamped for Lee's gains.
fn linear_error(k: &Params, e0: Vector3<f64>, de0: Vector3<f64>, tau: f64) -> Vector3<f64> {
    let a = k.kv / (2.0 * k.m);
    let wd = (k.kx / k.m - a * a).sqrt();
    let (s, c) = (wd * tau).sin_cos();
    (e0 * c + (de0 + e0 * a) * (s / wd)) * (-a * tau).exp()
}

#[test]
fn closed_loop_lee_case_i_tracks_the_helix() {
    let mut l = Loop::new(|_| {}, |_| {}, |_| {}).unwrap();
    assert_eq!(l.link_counts(), [3 + 3 + 9 + 3, 8 * 3, 1 + 3 + 8]);
    // the initial conditions are inside the theorem's attitude region (no warning); the
    // coupling conditions are reported for information
    assert_eq!(l.ctrl.logger.worst, fmu_export::Status::Ok);
    let note = l
        .ctrl
        .logger
        .recent
        .iter()
        .find(|m| m.contains("position-tracking theorem"));
    println!("gain check at initialization: {note:?}");
    assert!(note.is_some());
    let h = 1e-3;
    let mut ex5 = 0.0;
    let mut max_after_5: f64 = 0.0;
    let mut max_after_15: f64 = 0.0;
    let mut max_psi_after_5: f64 = 0.0;
    let mut max_ex_transient: f64 = 0.0;
    for i in 0..20_000 {
        l.step(h).unwrap();
        let ex = norm3(&l.ctrl, vr::E_X);
        if i + 1 == 5000 {
            ex5 = ex;
        }
        if i + 1 >= 5000 {
            max_after_5 = max_after_5.max(ex);
            max_psi_after_5 = max_psi_after_5.max(l.ctrl.get("Psi"));
        } else {
            max_ex_transient = max_ex_transient.max(ex);
        }
        if i + 1 >= 15_000 {
            max_after_15 = max_after_15.max(ex);
        }
    }
    println!(
        "Lee Case I at 1 kHz (zero-order hold): |e_x(0)| = 0.6 m, max |e_x| in [0, 5) s = {max_ex_transient:.4} m, \
         |e_x(5 s)| = {ex5:.3e} m, max |e_x| in [5, 20] s = {max_after_5:.3e} m, max |e_x| in [15, 20] s = \
         {max_after_15:.3e} m, max Psi in [5, 20] s = {max_psi_after_5:.3e}"
    );
    // Stated bounds: Lee's gains kx = 16*m, kv = 5.6*m decay the translational error at
    // kv/(2m) = 2.8 1/s (omega_n = 4 rad/s, zeta = 0.7), so by 5 s only the 1 kHz hold's floor
    // against the moving helix is left: below 1 mm (tests/reference/lee_geometric.py, the
    // independent re-simulation, gives 0.49 mm).
    assert!(max_after_5 < 1e-3, "position error after 5 s: {max_after_5} m");
    assert!(max_after_15 < 1e-3, "position error after 15 s: {max_after_15} m");
    assert!(max_psi_after_5 < 1e-6, "attitude error after 5 s: {max_psi_after_5}");
}

#[test]
fn closed_loop_lee_case_ii_recovers_from_178_2_degrees() {
    let r0 = so3::rotation_about_axis(&Vector3::x(), 178.2f64.to_radians());
    let mut l = Loop::new(
        |s| s.set_mat3(multirotor::vr::R0, rows(&r0)),
        |s| s.integer[reference::vr::TRAJECTORY as usize] = 0,
        |_| {},
    )
    .unwrap();
    // the controller saw the flipped initial attitude at initialization
    l.ctrl.assert_logged("outside the region");
    assert!(l.ctrl.get("f") < 0.0, "the ideal law commands negative thrust at t = 0");
    let psi0 = l.ctrl.get("Psi");
    assert!((psi0 - (1.0 - 178.2f64.to_radians().cos())).abs() < 1e-12);
    let h = 1e-3;
    let mut first_below = None;
    let mut max_ex: f64 = 0.0;
    for i in 0..10_000 {
        let t = i as f64 * h;
        l.step(h).unwrap();
        let psi = l.ctrl.get("Psi");
        if psi < 1e-3 && first_below.is_none() {
            first_below = Some(t + h);
        }
        max_ex = max_ex.max(norm3(&l.ctrl, vr::E_X));
    }
    let psi_end = l.ctrl.get("Psi");
    let ex_end = norm3(&l.ctrl, vr::E_X);
    println!(
        "Lee Case II at 1 kHz: Psi(0) = {psi0:.6}, Psi < 1e-3 from t = {:.3} s, Psi(10 s) = {psi_end:.3e}, max |e_x| \
         = {max_ex:.3} m, |e_x(10 s)| = {ex_end:.3e} m",
        first_below.unwrap_or(f64::NAN)
    );
    assert!(psi_end < 1e-9, "Psi(10 s) = {psi_end}");
    // the independent re-simulation: Psi < 1e-3 from 2.27 s
    assert!(first_below.is_some_and(|t| t < 2.5), "{first_below:?}");
    // the reference x_d = 0 is at rest: no hold floor, the error decays at kv/(2m) = 2.8 1/s
    // (the independent re-simulation gives a peak of 1.0015 m and 1.2e-10 m at 10 s)
    assert!(
        max_ex < 1.01 && ex_end < 1e-9,
        "max |e_x| = {max_ex}, |e_x(10 s)| = {ex_end}"
    );
}

#[test]
fn closed_loop_rotor_mode_iris_reaches_a_set_point() {
    use plant_physics::rotors::{IRIS_INERTIA_DIAG, IRIS_MASS};
    let iris = |s: &mut Store, m: u32, j: u32| {
        s.real[m as usize] = IRIS_MASS;
        for (i, ji) in IRIS_INERTIA_DIAG.iter().enumerate() {
            s.real[j as usize + 4 * i] = *ji;
        }
    };
    let w_hover = (IRIS_MASS * 9.81 / 4.0 / plant_physics::rotors::IRIS_ROTORS.k_f).sqrt();
    let mut l = Loop::new(
        |s| {
            iris(s, multirotor::vr::M, multirotor::vr::J);
            s.integer[multirotor::vr::ACTUATION as usize] = 1;
            for i in 0..4 {
                s.real[multirotor::vr::W_CMD as usize + i] = w_hover;
            }
        },
        |s| {
            s.integer[reference::vr::TRAJECTORY as usize] = 0;
            s.set_vec3(reference::vr::P_SET, [0.5, -0.5, -0.5]);
            s.real[reference::vr::PSI_SET as usize] = 0.5;
        },
        |s| {
            iris(s, vr::M, vr::J);
            // well-damped gains for the 1.5 kg vehicle: translational omega_n = 2 rad/s,
            // zeta = 0.9; attitude about 10 rad/s
            s.real[vr::KX as usize] = IRIS_MASS * 4.0;
            s.real[vr::KV as usize] = IRIS_MASS * 2.0 * 0.9 * 2.0;
            s.real[vr::KR as usize] = 3.5;
            s.real[vr::KOMEGA as usize] = 1.0;
        },
    )
    .unwrap();
    let h = 1e-3;
    for _ in 0..10_000 {
        l.step(h).unwrap();
    }
    let ex = norm3(&l.ctrl, vr::E_X);
    let psi = l.ctrl.get("Psi");
    let w: Vec<f64> = (0..4)
        .map(|i| l.plant.store.real[multirotor::vr::W_ROTOR as usize + i])
        .collect();
    println!(
        "iris rotor mode, 0.87 m set-point step with 0.5 rad yaw: |e_x(10 s)| = {ex:.3e} m, Psi = {psi:.3e}, w = {w:?}"
    );
    assert!(ex < 1e-3 && psi < 1e-6, "{ex} {psi}");
    let yaw = so3::euler_zyx_from_rotation(&mat3(l.plant.store.mat3(multirotor::vr::R))).z;
    assert!((yaw - 0.5).abs() < 1e-3, "{yaw}");
}
