//! The passivity-based controller through its law and its model interface, and in closed loop
//! with the `multirotor` plant, the `reference` trajectory and the `wrench_estimator` (in
//! process, via their `Model` impls, 1 kHz, Jacobi exchange).

use super::*;
use fmu_export::Model;
use fmu_export::local::{ClosedLoop, Links, Local};
use fmu_export::{ModelError, Table};
use hierarchical::law::{Estimate, Memory, Reference, State, at_rest, control};
use hierarchical::{FeedbackLinearization, FlGains, differentiator};
use multirotor::Multirotor;
use plant_physics::linalg::rows;
use plant_physics::{rpy, so3};
use wrench_estimator::WrenchEstimator;

type P = PassivityLaw;

fn helix(t: f64) -> Reference {
    let f = reference::trajectory::seed001_helix(t, 0.3);
    Reference {
        p: [f.p(0), f.p(1), f.p(2)],
        psi: [f.psi(0), f.psi(1), f.psi(2)],
    }
}

#[test]
fn hover_and_straight_line_give_m_g_and_zero_torque() {
    let c = Common::lee();
    let g = PbGains::lee();
    let p = Vector3::new(1.0, -2.0, -3.0);
    let x = State::at_rest(p);
    let out = control::<P>(
        &c,
        &g,
        &x,
        &Reference::hover(p, 0.0),
        &Estimate::default(),
        &Memory::default(),
    );
    assert_eq!(out.f, 4.34 * 9.81);
    assert!(out.tau.norm() < 1e-15);
    let v = Vector3::new(1.5, -0.7, -0.4);
    for k in 0..10 {
        let t = 0.9 * k as f64;
        let d = Reference {
            p: [p + v * t, v, Vector3::zeros()],
            psi: [-0.6, 0.0, 0.0],
        };
        let x = State {
            p: d.p[0],
            v,
            r: so3::rotation_from_euler_zyx(0.0, 0.0, -0.6),
            omega: Vector3::zeros(),
        };
        let mem = at_rest::<P>(&c, &g, &x, &d, &Estimate::default());
        let out = control::<P>(&c, &g, &x, &d, &Estimate::default(), &mem);
        assert!(
            (out.f - 4.34 * 9.81).abs() < 1e-12 && out.tau.norm() < 1e-13,
            "{} {:?}",
            out.f,
            out.tau
        );
    }
    let mut m = Local::<Passivity>::new(|_| {}).unwrap();
    m.model.outputs(&m.cfg, &mut m.store, 0.0);
    assert_eq!(m.get("f"), 4.34 * 9.81);
    assert_eq!(m.store.vec3(vr::TAU), [0.0; 3]);
    assert_eq!(m.logger.worst, fmu_export::Status::Ok, "{:?}", m.logger.recent);
}

/// With zero attitude error (eta = eta_d, eta' = eta_d') the passivity law reduces to the
/// same inverse dynamics as the feedback-linearising law (tau = J omega' + omega x J omega,
/// checked against finite differences in the hierarchical crate), for any differentiator
/// memory; off the reference the two laws differ.
#[test]
fn zero_error_gives_the_inverse_dynamics_feedforward() {
    let c = Common::lee();
    let (g, fl) = (PbGains::lee(), FlGains::default());
    for k in 0..20 {
        let t = 0.4 * k as f64;
        let d = helix(t);
        let mem = Memory {
            roll: differentiator::State {
                x: 0.01 * (t + 1.0).sin(),
                x_dot: 0.05 * t.cos(),
                u: 0.02,
            },
            pitch: differentiator::State {
                x: -0.02,
                x_dot: -0.04 * (2.0 * t).sin(),
                u: 0.01 * t.cos(),
            },
            xi: Vector3::zeros(),
        };
        // put the vehicle on the desired attitude and rates of this memory
        let mut at_ref = State::at_rest(d.p[0]);
        at_ref.v = d.p[1];
        let probe = control::<P>(&c, &g, &at_ref, &d, &Estimate::default(), &mem);
        let (eta_d, eta_d_dot) = (probe.att.eta_d[0], probe.att.eta_d[1]);
        let x = State {
            p: d.p[0],
            v: d.p[1],
            r: so3::rotation_from_euler_zyx(eta_d.x, eta_d.y, eta_d.z),
            omega: rpy::q(&eta_d) * eta_d_dot,
        };
        let a = control::<P>(&c, &g, &x, &d, &Estimate::default(), &mem);
        let b = control::<FeedbackLinearization>(&c, &fl, &x, &d, &Estimate::default(), &mem);
        assert!(a.att.e.norm() < 1e-12 && a.att.e_dot.norm() < 1e-12);
        assert!((a.tau - b.tau).norm() < 1e-12, "t = {t}: {:?} vs {:?}", a.tau, b.tau);
        assert!(a.extra.norm() < 1e-12, "v_eta = 0");
        // off the reference the laws differ
        let mut y = x;
        y.omega += Vector3::new(0.1, -0.05, 0.2);
        let (a2, b2) = (
            control::<P>(&c, &g, &y, &d, &Estimate::default(), &mem),
            control::<FeedbackLinearization>(&c, &fl, &y, &d, &Estimate::default(), &mem),
        );
        assert!((a2.tau - b2.tau).norm() > 1e-3);
    }
}

#[test]
fn mirrored_inputs_give_mirrored_outputs() {
    let s = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
    let c = Common::lee();
    let g = PbGains::lee();
    let d = helix(0.9);
    let x = State {
        p: d.p[0] + Vector3::new(0.1, -0.2, 0.3),
        v: d.p[1] + Vector3::new(-0.3, 0.5, 0.2),
        r: so3::rotation_from_euler_zyx(0.2, -0.15, 0.9),
        omega: Vector3::new(0.4, -0.9, 1.3),
    };
    let est = Estimate {
        f: Vector3::new(0.5, -0.4, 0.3),
        tau: Vector3::new(0.02, 0.03, -0.01),
    };
    let mem = Memory {
        roll: differentiator::State {
            x: 0.05,
            x_dot: -0.2,
            u: 0.04,
        },
        pitch: differentiator::State {
            x: -0.03,
            x_dot: 0.1,
            u: -0.02,
        },
        xi: Vector3::zeros(),
    };
    let xm = State {
        p: s * x.p,
        v: s * x.v,
        r: s * x.r * s,
        omega: -(s * x.omega),
    };
    let dm = Reference {
        p: d.p.map(|v| s * v),
        psi: d.psi.map(|v| -v),
    };
    let estm = Estimate {
        f: s * est.f,
        tau: -(s * est.tau),
    };
    let memm = Memory {
        roll: differentiator::State {
            x: -0.05,
            x_dot: 0.2,
            u: -0.04,
        },
        pitch: mem.pitch,
        xi: Vector3::zeros(),
    };
    let (a, b) = (
        control::<P>(&c, &g, &x, &d, &est, &mem),
        control::<P>(&c, &g, &xm, &dm, &estm, &memm),
    );
    assert!((a.f - b.f).abs() < 1e-12 * a.f);
    assert!(
        (b.tau + s * a.tau).norm() < 1e-12 * a.tau.norm().max(1.0),
        "{:?} {:?}",
        a.tau,
        b.tau
    );
    let euler = Vector3::new(-1.0, 1.0, -1.0);
    assert!((b.extra - a.extra.component_mul(&euler)).norm() < 1e-12, "v_eta");
    assert!(a.tau.norm() > 0.1);
}

#[test]
fn declared_feedthrough_is_exact() {
    let mut c = Local::<Passivity>::new(|s| s.real[vr::KI as usize] = 0.5).unwrap();
    let d = helix(0.7);
    for (k, b) in [vr::P_D, vr::V_D, vr::A_D].into_iter().enumerate() {
        c.store.set_vec3(b, d.p[k].into());
    }
    c.store.real[vr::PSI_D as usize] = 0.3;
    c.store.real[vr::PSI_D_DOT as usize] = 0.2;
    c.store.real[vr::PSI_D_DDOT as usize] = -0.1;
    c.store.set_vec3(vr::P, [0.1, 0.2, 0.3]);
    c.store.set_vec3(vr::V, [0.3, -0.1, 0.2]);
    c.store
        .set_mat3(vr::R, rows(&so3::rotation_from_euler_zyx(0.2, -0.3, 0.9)));
    c.store.set_vec3(vr::OMEGA, [0.5, -0.4, 2.0]);
    c.store.set_vec3(vr::F_EXT_HAT, [0.3, -0.2, 0.5]);
    c.store.set_vec3(vr::TAU_EXT_HAT, [0.01, 0.02, -0.03]);
    for _ in 0..20 {
        c.step(1e-3).unwrap();
    }
    c.model.outputs(&c.cfg, &mut c.store, 0.02);
    c.check_feedthrough(&["w_cmd"]);
}

#[test]
fn gain_conditions_are_checked_at_initialization() {
    type Set = Box<dyn Fn(&mut Store)>;
    let refused: Vec<(Set, &str)> = vec![
        (Box::new(|s| s.real[pvr::SIGMA as usize] = 0.0), "sigma"),
        (Box::new(|s| s.real[pvr::K_O as usize + 2] = -1.0), "K_o[3]"),
        (Box::new(|s| s.real[pvr::D_O as usize] = 0.0), "D_o[1]"),
        (
            Box::new(|s| s.real[pvr::ESTIMATOR_BANDWIDTH as usize] = -1.0),
            "estimator_bandwidth",
        ),
        (Box::new(|s| s.real[vr::KI as usize] = 40.0), "not Hurwitz"),
    ];
    for (set, what) in refused {
        let e = Local::<Passivity>::new(|s| set(s)).expect_err("refused");
        assert!(e.to_string().contains(what), "{what}: {e}");
    }
    // an estimator slower than the position loop
    let c = Local::<Passivity>::new(|s| s.real[pvr::ESTIMATOR_BANDWIDTH as usize] = 2.0).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Warning);
    c.assert_logged("faster than the closed-loop linear");
    // not checked with 0
    let c = Local::<Passivity>::new(|s| s.real[pvr::ESTIMATOR_BANDWIDTH as usize] = 0.0).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Ok);
    // K_o != sigma D_o is reported
    let c = Local::<Passivity>::new(|s| s.real[pvr::K_O as usize] = 30.0).unwrap();
    c.assert_logged("common choice");
    // a differentiator slower than the attitude loop
    let c = Local::<Passivity>::new(|s| s.real[vr::OMEGA_F as usize] = 12.0).unwrap();
    assert!(
        c.logger
            .recent
            .iter()
            .any(|m| m.contains("differentiator natural frequency"))
    );
}

// ---------------------------------------------------------------------------------------
// closed loops

/// Parameters of the estimator, or no estimator.
type EstimatorSetup = Option<Box<dyn FnOnce(&mut Store)>>;

/// The estimator in the loop: what it reads from the plant and the controller, what it feeds
/// back to the controller.
struct Estimator {
    model: Local<WrenchEstimator>,
    from_plant: Links,
    from_ctrl: Links,
    to_ctrl: Links,
}

/// Plant, reference and the passivity controller, with the estimator between plant and
/// controller (optional).
struct Loop {
    inner: ClosedLoop<Multirotor, reference::Reference, Passivity>,
    est: Option<Estimator>,
}

impl std::ops::Deref for Loop {
    type Target = ClosedLoop<Multirotor, reference::Reference, Passivity>;
    fn deref(&self) -> &Self::Target {
        &self.inner
    }
}

impl Loop {
    fn new(
        plant: impl FnOnce(&mut Store),
        reference: impl FnOnce(&mut Store),
        ctrl: impl FnOnce(&mut Store),
        est: EstimatorSetup,
    ) -> Loop {
        let inner = ClosedLoop::new(plant, reference, ctrl).unwrap();
        let table = Table::new(WrenchEstimator::variables()).unwrap();
        let to_ctrl = Links::by_name(&table, &inner.ctrl.table);
        assert_eq!(to_ctrl.len(), 6, "f_ext_hat, tau_ext_hat");
        let (from_plant, from_ctrl) = (
            Links::by_name(&inner.plant.table, &table),
            Links::by_name(&inner.ctrl.table, &table),
        );
        // the estimator reads the plant and the controller's initial command (its estimate
        // starts at zero, as the controller's estimate inputs do)
        let est = est.map(|set| {
            let mut model = Local::new(|s| {
                set(s);
                from_plant.copy(&inner.plant.store, s);
                from_ctrl.copy(&inner.ctrl.store, s);
            })
            .unwrap();
            // the master's exchange after initialization evaluates the outputs at t = 0
            model.refresh();
            Estimator {
                model,
                from_plant,
                from_ctrl,
                to_ctrl,
            }
        });
        Loop { inner, est }
    }

    /// One Jacobi step: the estimator steps with the values of the step's start and its new
    /// estimate reaches the controller with the plant's new outputs.
    fn step(&mut self, h: f64) -> Result<(), ModelError> {
        let est = &mut self.est;
        self.inner.step_with(h, |plant, ctrl| {
            if let Some(e) = est {
                e.model.step(h)?;
                e.from_plant.copy(&plant.store, &mut e.model.store);
                e.model.refresh();
                e.to_ctrl.copy(&e.model.store, &mut ctrl.store);
            }
            Ok(())
        })?;
        if let Some(e) = &mut self.est {
            e.from_ctrl.copy(&self.inner.ctrl.store, &mut e.model.store);
        }
        Ok(())
    }
}

/// A yaw step at hover: the yaw axis is decoupled (level, Q = I, C eta' = 0), so the error
/// obeys J_zz (e'' + sigma e') + D (e' + sigma e) + K e = 0; the closed form predicts the
/// response (with the torque held over each 1 ms step: agreement to 1 % of the step, the
/// hold's half-step delay in a 20 rad/s loop).
#[test]
fn yaw_step_follows_the_closed_loop_mass_damper_spring() {
    let e0 = 0.3;
    let mut l = Loop::new(
        |_| {},
        |s| {
            s.integer[reference::vr::TRAJECTORY as usize] = 0;
            s.real[reference::vr::PSI_SET as usize] = -e0;
        },
        |_| {},
        None,
    );
    let g = PbGains::lee();
    let m = LEE_J[2];
    let (a1, a0) = (g.sigma + g.d_o[2] / m, (g.sigma * g.d_o[2] + g.k_o[2]) / m);
    let (alpha, wd) = (a1 / 2.0, (a0 - a1 * a1 / 4.0).sqrt());
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for k in 0..1000 {
        l.step(h).unwrap();
        let t = (k + 1) as f64 * h;
        let exact = e0 * (-alpha * t).exp() * ((wd * t).cos() + alpha / wd * (wd * t).sin());
        worst = worst.max((Vector3::from(l.ctrl.vec3(vr::E_ETA)).z - exact).abs());
    }
    println!(
        "yaw step of {e0} rad: roots of s^2 + {a1:.1} s + {a0:.1}; worst deviation from the closed form {worst:.2e} rad"
    );
    assert!(worst < 1e-2 * e0, "{worst}");
    assert!(l.ctrl.get("e_p_norm") < 1e-12, "the position is not disturbed");
}

/// Constant wind at hover: without the estimator the PD loop keeps the offset b/(m kp) under a
/// force b (closed form); with the estimator connected and b, theta applied, the estimates
/// converge to b and theta and the offset and the attitude error vanish.
#[test]
fn wind_is_rejected_with_the_estimator() {
    let (b, theta) = ([2.0, -1.5, 1.0], [0.1, -0.08, 0.05]);
    let reference = |s: &mut Store| {
        s.integer[reference::vr::TRAJECTORY as usize] = 0;
        s.set_vec3(reference::vr::P_SET, [0.0, 0.0, -1.0]);
    };
    let h = 1e-3;
    let mut no_est = Loop::new(
        |s| {
            s.set_vec3(multirotor::vr::B, b);
            s.set_vec3(multirotor::vr::P0, [0.0, 0.0, -1.0]);
        },
        reference,
        |_| {},
        None,
    );
    for _ in 0..20_000 {
        no_est.step(h).unwrap();
    }
    let offset = Vector3::from(no_est.ctrl.vec3(vr::E_P));
    let predicted = Vector3::from(b) / (4.34 * hierarchical::vars::DEFAULT_KP);
    println!("force b without estimator: hover offset {offset:?} m, closed form b/(m kp) = {predicted:?} m");
    assert!((offset - predicted).norm() < 1e-6);

    let plant = |s: &mut Store| {
        s.set_vec3(multirotor::vr::B, b);
        s.set_vec3(multirotor::vr::THETA, theta);
        s.set_vec3(multirotor::vr::P0, [0.0, 0.0, -1.0]);
    };
    let mut l = Loop::new(plant, reference, |_| {}, Some(Box::new(|_| {})));
    let (mut t_f, mut t_tau) = (None, None);
    let mut max_e: f64 = 0.0;
    for k in 0..10_000 {
        l.step(h).unwrap();
        let t = (k + 1) as f64 * h;
        let e = &l.est.as_ref().unwrap().model;
        let ef = (Vector3::from(e.vec3(wrench_estimator::vr::F_EXT_HAT)) - Vector3::from(b)).norm()
            / Vector3::from(b).norm();
        let et = (Vector3::from(e.vec3(wrench_estimator::vr::TAU_EXT_HAT)) - Vector3::from(theta)).norm()
            / Vector3::from(theta).norm();
        if ef < 0.01 && t_f.is_none() {
            t_f = Some(t);
        }
        if et < 0.01 && t_tau.is_none() {
            t_tau = Some(t);
        }
        max_e = max_e.max(l.ctrl.get("e_p_norm"));
    }
    let e = &l.est.as_ref().unwrap().model;
    let (ef, et) = (
        (Vector3::from(e.vec3(wrench_estimator::vr::F_EXT_HAT)) - Vector3::from(b)).norm(),
        (Vector3::from(e.vec3(wrench_estimator::vr::TAU_EXT_HAT)) - Vector3::from(theta)).norm(),
    );
    let (ep, eeta) = (l.ctrl.get("e_p_norm"), Vector3::from(l.ctrl.vec3(vr::E_ETA)).norm());
    println!(
        "wind with estimator (K = 10, 20 rad/s): estimates within 1 % from t = {t_f:?} s (force) and {t_tau:?} s \
         (torque); at 10 s |f_hat - b| = {ef:.2e} N, |tau_hat - theta| = {et:.2e} N m, |e_p| = {ep:.2e} m (max \
         {max_e:.4} m), |e_eta| = {eeta:.2e} rad"
    );
    assert!(ef < 1e-8 && et < 1e-8 && ep < 1e-8 && eeta < 1e-8);
    assert!(
        max_e < 0.5 * predicted.norm(),
        "the transient stays below the uncompensated offset"
    );
    // a first-order estimator of a step reaches 1 % at ln(100)/K = 0.46 s; closed loop slightly later
    assert!(t_f.unwrap() < 0.8 && t_tau.unwrap() < 0.5, "{t_f:?} {t_tau:?}");
}

/// Seed 001 helix with wind and the estimator: the tracking error goes to zero.
#[test]
fn helix_with_wind_and_estimator() {
    let (b, theta) = ([1.0, 0.5, -0.8], [0.05, 0.03, -0.02]);
    let mut l = Loop::new(
        |s| {
            s.set_vec3(multirotor::vr::B, b);
            s.set_vec3(multirotor::vr::THETA, theta);
            s.set_vec3(multirotor::vr::P0, [0.0, 0.35, 0.0]);
            s.set_vec3(multirotor::vr::OMEGA0, [0.0, 0.0, 1.0]);
        },
        |s| s.integer[reference::vr::TRAJECTORY as usize] = 2,
        |_| {},
        Some(Box::new(|_| {})),
    );
    let h = 1e-3;
    let (mut max_5, mut max_10): (f64, f64) = (0.0, 0.0);
    for k in 0..15_000 {
        l.step(h).unwrap();
        let t = (k + 1) as f64 * h;
        let e = l.ctrl.get("e_p_norm");
        if t >= 5.0 {
            max_5 = max_5.max(e);
        }
        if t >= 10.0 {
            max_10 = max_10.max(e);
        }
    }
    println!(
        "seed 001 helix with wind, passivity + estimator: max |e_p| for t >= 5 s = {max_5:.3e} m, t >= 10 s = {max_10:.3e} m"
    );
    assert!(max_5 < 2e-3 && max_10 < 5e-4, "{max_5} {max_10}");
}
