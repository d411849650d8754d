//! The estimator against the in-process `multirotor` plant (its constant disturbances `b`,
//! `theta`), open loop and in closed loop with the `hierarchical` and `geometric` controllers,
//! stepped at 1 kHz through the models' `Model` impls (Jacobi: every model steps with the values
//! of the start of the step).

use super::*;
use fmu_export::Table;
use fmu_export::local::{ClosedLoop, Links, Local};
use fmu_export::{Logger, Model};
use multirotor::Multirotor;
use plant_physics::linalg::rows;

const M: f64 = 4.34;
const G: f64 = 9.81;

/// Plant and estimator; the applied thrust and torque are set on both.
struct Open {
    plant: Local<Multirotor>,
    est: Local<WrenchEstimator>,
    links: Links,
}

impl Open {
    fn new(plant: impl FnOnce(&mut Store), est: impl FnOnce(&mut Store), f: f64, tau: [f64; 3]) -> Open {
        let plant = Local::<Multirotor>::new(|s| {
            plant(s);
            s.real[multirotor::vr::F as usize] = f;
            s.set_vec3(multirotor::vr::TAU, tau);
        })
        .unwrap();
        let links = Links::by_name(&plant.table, &Table::new(WrenchEstimator::variables()).unwrap());
        assert_eq!(links.len(), 3 + 9 + 3, "v, R, omega");
        let mut est = Local::<WrenchEstimator>::new(|s| {
            est(s);
            s.real[vr::F as usize] = f;
            s.set_vec3(vr::TAU, tau);
            links.copy(&plant.store, s);
        })
        .unwrap();
        // the master's exchange after initialization evaluates the outputs at t = 0
        est.refresh();
        Open { plant, est, links }
    }

    fn step(&mut self, h: f64) {
        self.plant.step(h).unwrap();
        self.est.step(h).unwrap();
        self.links.copy(&self.plant.store, &mut self.est.store);
        self.est.refresh();
    }

    /// The Gauss-Seidel sweep with the plant first: the estimator steps with the plant state
    /// of the end of the step (and the applied wrench of its start), then the exchange.
    fn step_gauss_seidel(&mut self, h: f64) {
        self.plant.step(h).unwrap();
        self.links.copy(&self.plant.store, &mut self.est.store);
        self.est.step(h).unwrap();
    }

    fn f_hat(&self) -> Vector3<f64> {
        Vector3::from(self.est.vec3(vr::F_EXT_HAT))
    }

    fn tau_hat(&self) -> Vector3<f64> {
        Vector3::from(self.est.vec3(vr::TAU_EXT_HAT))
    }
}

/// First order, K = 10 (force) and 20 (torque): a constant force b and a yaw torque applied
/// from t = 0 are estimated as b (1 - exp(-K t)) at every sample, to round-off (the plant's
/// RKMK4 step is exact for these motions, the estimator's discretisation is exact for a
/// constant wrench), under a Jacobi exchange and under a Gauss-Seidel sweep that steps the
/// plant first alike. The time constant is 1/K: 63.2 % at t = 1/K.
#[test]
fn first_order_estimate_is_the_exponential_with_gain_k() {
    let b = Vector3::new(2.0, -1.5, 1.0);
    let theta = Vector3::new(0.0, 0.0, 0.05);
    for (formulation, gauss_seidel) in [(0, false), (1, false), (0, true)] {
        let mut l = Open::new(
            |s| {
                s.set_vec3(multirotor::vr::B, b.into());
                s.set_vec3(multirotor::vr::THETA, theta.into());
            },
            |s| s.integer[vr::FORMULATION as usize] = formulation,
            M * G,
            [0.0; 3],
        );
        assert_eq!(l.f_hat(), Vector3::zeros());
        let h = 1e-3;
        let mut worst: f64 = 0.0;
        let mut at_tau = (Vector3::zeros(), Vector3::zeros());
        for k in 0..1000 {
            let t = (k + 1) as f64 * h;
            if gauss_seidel {
                l.step_gauss_seidel(h);
            } else {
                l.step(h);
            }
            let ef = (l.f_hat() - b * (1.0 - (-10.0 * t).exp())).norm();
            let et = (l.tau_hat() - theta * (1.0 - (-20.0 * t).exp())).norm();
            worst = worst.max(ef / b.norm()).max(et / theta.norm());
            if k + 1 == 100 {
                at_tau.0 = l.f_hat();
            }
            if k + 1 == 50 {
                at_tau.1 = l.tau_hat();
            }
        }
        let frac = (at_tau.0.component_div(&b), at_tau.1.z / theta.z);
        println!(
            "formulation {formulation}, {}: worst relative error against w (1 - exp(-K t)) = {worst:.2e}; at t = 1/K \
             the estimate is {:.6} of b and {:.6} of theta (1 - 1/e = 0.632121)",
            if gauss_seidel { "Gauss-Seidel sweep" } else { "Jacobi" },
            frac.0.x,
            frac.1
        );
        assert!(worst < 1e-10, "{worst}");
        let e = 1.0 - (-1.0f64).exp();
        assert!((frac.0.x - e).abs() < 1e-10 && (frac.0.y - e).abs() < 1e-10 && (frac.1 - e).abs() < 1e-10);
    }
}

/// The step response of c_0 / (s^r + c_{r-1} s^{r-1} + ... + c_0) by RK4 of the companion-form
/// ODE at 1/100 of `h` (an independent realisation).
fn reference_step(c: &[f64], t_end: f64, h: f64) -> Vec<f64> {
    let r = c.len();
    let f = |y: &[f64]| -> Vec<f64> {
        let mut d: Vec<f64> = y[1..].to_vec();
        let top = c[0] - (0..r).map(|i| c[i] * y[i]).sum::<f64>();
        d.push(top);
        d
    };
    let mut y = vec![0.0; r];
    let n = (t_end / h).round() as usize;
    let sub = 100;
    let dt = h / sub as f64;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        for _ in 0..sub {
            let k1 = f(&y);
            let y2: Vec<f64> = y.iter().zip(&k1).map(|(a, b)| a + 0.5 * dt * b).collect();
            let k2 = f(&y2);
            let y3: Vec<f64> = y.iter().zip(&k2).map(|(a, b)| a + 0.5 * dt * b).collect();
            let k3 = f(&y3);
            let y4: Vec<f64> = y.iter().zip(&k3).map(|(a, b)| a + dt * b).collect();
            let k4 = f(&y4);
            for i in 0..r {
                y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        out.push(y[0]);
    }
    out
}

/// Orders 2 to 6 and the three gain patterns: the estimate of a constant force follows the
/// step response of G(s) (closed forms for r = 2 repeated and r = 3 Butterworth, the companion
/// ODE otherwise).
#[test]
fn higher_orders_follow_the_step_response_of_g() {
    let b = Vector3::new(1.0, -2.0, 0.5);
    let h = 1e-3;
    let n = 2000;
    type Setup = (i32, i32, Box<dyn Fn(&mut Store)>, Box<dyn Fn(f64) -> Option<f64>>);
    let cases: Vec<Setup> = vec![
        (
            2,
            0,
            Box::new(|_| {}),
            // (s + 10)^2: 1 - e^{-wt} (1 + w t)
            Box::new(|t: f64| Some(1.0 - (-10.0 * t).exp() * (1.0 + 10.0 * t))),
        ),
        (
            3,
            1,
            Box::new(|_| {}),
            // Butterworth 3, w = 10: 1 - e^{-wt} - 2/sqrt3 e^{-wt/2} sin(sqrt3/2 w t)
            Box::new(|t: f64| {
                let w = 10.0;
                Some(
                    1.0 - (-w * t).exp() - 2.0 / 3f64.sqrt() * (-w * t / 2.0).exp() * (3f64.sqrt() / 2.0 * w * t).sin(),
                )
            }),
        ),
        (
            2,
            2,
            // the seed's second-order gains: K2 = 2 zeta wn, K1 K2 = wn^2 with wn = 12, zeta = 0.5
            Box::new(|s: &mut Store| {
                s.real[vr::K_FORCE as usize] = 12.0 / (2.0 * 0.5);
                s.real[vr::K_FORCE as usize + 1] = 2.0 * 0.5 * 12.0;
            }),
            Box::new(|t: f64| {
                let (wn, z) = (12.0f64, 0.5f64);
                let wd = wn * (1.0 - z * z).sqrt();
                Some(1.0 - (-z * wn * t).exp() * ((wd * t).cos() + z * wn / wd * (wd * t).sin()))
            }),
        ),
        (4, 1, Box::new(|_| {}), Box::new(|_| None)),
        (
            5,
            2,
            Box::new(|s: &mut Store| {
                for (i, k) in [3.0, 5.0, 8.0, 12.0, 30.0].into_iter().enumerate() {
                    s.real[vr::K_FORCE as usize + i] = k;
                }
            }),
            Box::new(|_| None),
        ),
        (6, 0, Box::new(|_| {}), Box::new(|_| None)),
    ];
    for (order, poles, set, closed) in cases {
        let mut l = Open::new(
            |s| s.set_vec3(multirotor::vr::B, b.into()),
            |s| {
                s.integer[vr::ORDER as usize] = order;
                s.integer[vr::POLES as usize] = poles;
                set(s);
            },
            M * G,
            [0.0; 3],
        );
        let cfg = l.est.cfg.clone();
        let c = filter::coefficients_from_gains(&cfg.force.k);
        let reference = reference_step(&c, n as f64 * h, h);
        let mut worst: f64 = 0.0;
        for (k, &y_ode) in reference.iter().enumerate() {
            l.step(h);
            let t = (k + 1) as f64 * h;
            let y = closed(t).unwrap_or(y_ode);
            worst = worst.max((l.f_hat() - b * y).norm() / b.norm());
            assert!((y_ode - y).abs() < 1e-9, "order {order}: closed form vs ODE at t = {t}");
        }
        println!(
            "order {order}, poles {poles}: K = {:?}, worst relative error against G(s) step response {worst:.2e}",
            cfg.force.k
        );
        assert!(worst < 1e-9, "order {order} poles {poles}: {worst}");
    }
}

/// Coordinate-free formulation with the body tumbling (open loop, no thrust, a control torque
/// that the estimator must subtract): the body torque estimate follows theta (1 - exp(-K t))
/// up to the trapezoidal integration of the rate over each 1 ms step.
#[test]
fn coordinate_free_estimate_holds_while_tumbling() {
    let theta = Vector3::new(0.03, -0.02, 0.04);
    let b = Vector3::new(0.5, 0.2, -0.3);
    let mut l = Open::new(
        |s| {
            s.set_vec3(multirotor::vr::THETA, theta.into());
            s.set_vec3(multirotor::vr::B, b.into());
            s.set_vec3(multirotor::vr::OMEGA0, [1.0, -0.5, 2.0]);
        },
        |s| s.integer[vr::FORMULATION as usize] = 1,
        3.0,
        [0.1, 0.0, -0.05],
    );
    let h = 1e-3;
    let (mut wt, mut wf): (f64, f64) = (0.0, 0.0);
    for k in 0..3000 {
        l.step(h);
        let t = (k + 1) as f64 * h;
        wt = wt.max((l.tau_hat() - theta * (1.0 - (-20.0 * t).exp())).norm());
        wf = wf.max((l.f_hat() - b * (1.0 - (-10.0 * t).exp())).norm());
    }
    let w = Vector3::from(l.plant.store.vec3(multirotor::vr::OMEGA));
    println!(
        "tumbling at |omega| = {:.3} rad/s: worst |tau_hat - theta (1 - e^-Kt)| = {wt:.2e} N m, force {wf:.2e} N",
        w.norm()
    );
    // trapezoidal rule on beta over a step: error ~ h^2/12 |beta''|; for the force f h^2 |omega|^2 / 12
    // = 3e-6 N at 3.3 rad/s, for the torque far less
    assert!(wt < 1e-7 && wf < 1e-5, "{wt} {wf}");
}

/// No external wrench, a vehicle moving and rotating at t = 0 (q(0) != 0): the estimate stays
/// at zero (the seed's q(0) = 0 is not needed).
#[test]
fn no_wrench_no_estimate_from_any_initial_momentum() {
    for formulation in [0, 1] {
        let mut l = Open::new(
            |s| {
                s.set_vec3(multirotor::vr::V0, [1.0, 0.0, -0.5]);
                s.set_vec3(multirotor::vr::OMEGA0, [0.0, 0.0, 0.7]);
            },
            |s| s.integer[vr::FORMULATION as usize] = formulation,
            M * G,
            [0.0; 3],
        );
        let h = 1e-3;
        let mut worst: f64 = 0.0;
        for _ in 0..500 {
            l.step(h);
            worst = worst.max(l.f_hat().norm()).max(l.tau_hat().norm());
        }
        assert!(worst < 1e-12, "formulation {formulation}: {worst}");
    }
}

// ---------------------------------------------------------------------------------------
// closed loops with the controllers

/// Plant, reference, controller `C` and estimator (not fed back: the controller's estimate
/// inputs, if any, are left at zero).
struct Closed<C: Model> {
    inner: ClosedLoop<Multirotor, reference::Reference, C>,
    est: Local<WrenchEstimator>,
    from_plant: Links,
    from_ctrl: Links,
}

impl<C: Model> std::ops::Deref for Closed<C> {
    type Target = ClosedLoop<Multirotor, reference::Reference, C>;
    fn deref(&self) -> &Self::Target {
        &self.inner
    }
}

impl<C: Model> Closed<C> {
    fn new(
        plant: impl FnOnce(&mut Store),
        reference: impl FnOnce(&mut Store),
        ctrl: impl FnOnce(&mut Store),
        est: impl FnOnce(&mut Store),
    ) -> Self {
        let inner = ClosedLoop::new(plant, reference, ctrl).unwrap();
        let table = Table::new(WrenchEstimator::variables()).unwrap();
        let (from_plant, from_ctrl) = (
            Links::by_name(&inner.plant.table, &table),
            Links::by_name(&inner.ctrl.table, &table),
        );
        assert_eq!(from_ctrl.len(), 4, "f, tau");
        let mut est = Local::<WrenchEstimator>::new(|s| {
            est(s);
            from_plant.copy(&inner.plant.store, s);
            from_ctrl.copy(&inner.ctrl.store, s);
        })
        .unwrap();
        est.refresh();
        Closed {
            inner,
            est,
            from_plant,
            from_ctrl,
        }
    }

    /// One Jacobi step: the estimator steps with the values of the step's start.
    fn step(&mut self, h: f64) {
        self.est.step(h).unwrap();
        self.inner.step(h).unwrap();
        self.from_plant.copy(&self.inner.plant.store, &mut self.est.store);
        self.from_ctrl.copy(&self.inner.ctrl.store, &mut self.est.store);
        self.est.refresh();
    }
}

/// RPY formulation, hierarchical controller holding hover against b and theta (the estimate
/// is not fed back): the attitude settles, so the body torque estimate converges to theta and
/// the force estimate to b.
#[test]
fn rpy_estimate_converges_in_closed_loop_hover() {
    let (b, theta) = (Vector3::new(2.0, -1.5, 1.0), Vector3::new(0.08, -0.06, 0.04));
    let mut l = Closed::<hierarchical::Hierarchical>::new(
        |s| {
            s.set_vec3(multirotor::vr::B, b.into());
            s.set_vec3(multirotor::vr::THETA, theta.into());
        },
        |s| s.integer[reference::vr::TRAJECTORY as usize] = 0,
        |_| {},
        |_| {},
    );
    let h = 1e-3;
    for _ in 0..8000 {
        l.step(h);
    }
    let (ef, et) = (
        (Vector3::from(l.est.vec3(vr::F_EXT_HAT)) - b).norm(),
        (Vector3::from(l.est.vec3(vr::TAU_EXT_HAT)) - theta).norm(),
    );
    println!(
        "RPY estimator, hierarchical hover against b, theta: |f_hat - b| = {ef:.2e} N, |tau_hat - theta| = {et:.2e} N m at 8 s"
    );
    assert!(ef < 1e-8 && et < 1e-8, "{ef} {et}");
}

/// Both formulations along the seed 001 helix flown by the hierarchical controller, b and
/// theta applied: the force estimate is exact up to the discretisation; in the RPY formulation
/// the body torque estimate lags the rotation of Q^T theta (bounded by |d/dt (Q^T theta)| / K).
#[test]
fn estimates_along_the_seed_001_helix() {
    let (b, theta) = (Vector3::new(1.0, 0.5, -0.8), Vector3::new(0.05, 0.03, -0.02));
    for formulation in [0, 1] {
        let mut l = Closed::<hierarchical::Hierarchical>::new(
            |s| {
                s.set_vec3(multirotor::vr::B, b.into());
                s.set_vec3(multirotor::vr::THETA, theta.into());
                s.set_vec3(multirotor::vr::P0, [0.0, 0.35, 0.0]);
                s.set_vec3(multirotor::vr::OMEGA0, [0.0, 0.0, 1.0]);
            },
            |s| s.integer[reference::vr::TRAJECTORY as usize] = 2,
            |_| {},
            |s| s.integer[vr::FORMULATION as usize] = formulation,
        );
        let h = 1e-3;
        let (mut wf, mut wt): (f64, f64) = (0.0, 0.0);
        for k in 0..10_000 {
            l.step(h);
            if (k + 1) as f64 * h >= 3.0 {
                wf = wf.max((Vector3::from(l.est.vec3(vr::F_EXT_HAT)) - b).norm());
                wt = wt.max((Vector3::from(l.est.vec3(vr::TAU_EXT_HAT)) - theta).norm());
            }
        }
        println!(
            "formulation {formulation} on the seed 001 helix: max |f_hat - b| = {wf:.2e} N, max |tau_hat - theta| = \
             {wt:.2e} N m for t >= 3 s"
        );
        assert!(wf < 1e-4, "{wf}");
        assert!(wt < if formulation == 0 { 1e-3 } else { 1e-5 }, "{wt}");
    }
}

/// Ground effect seen as an external force: the geometric controller hovering 0.2 m above the
/// ground commands f while the plant applies thrust_ratio f, so the estimator reports the extra
/// lift -(ratio - 1) f e3 (world frame, up).
#[test]
fn ground_effect_is_estimated_as_an_external_lift() {
    let mut l = Closed::<geometric::Geometric>::new(
        |s| {
            s.boolean[multirotor::vr::GROUND_EFFECT as usize] = true;
            s.set_vec3(multirotor::vr::P0, [0.0, 0.0, -0.2]);
        },
        |s| {
            s.integer[reference::vr::TRAJECTORY as usize] = 0;
            s.set_vec3(reference::vr::P_SET, [0.0, 0.0, -0.2]);
        },
        |_| {},
        |_| {},
    );
    let h = 1e-3;
    for _ in 0..20_000 {
        l.step(h);
    }
    let ratio = l.plant.get("thrust_ratio");
    let f = l.ctrl.get("f");
    let lift = Vector3::from(l.est.vec3(vr::F_EXT_HAT));
    println!(
        "ground effect at hover: ratio {ratio:.6}, commanded f = {f:.6} N, estimated external force {lift:?} N, -(ratio - 1) f = {:.6} N",
        -(ratio - 1.0) * f
    );
    assert!(ratio > 1.01);
    assert!(
        (lift - Vector3::new(0.0, 0.0, -(ratio - 1.0) * f)).norm() < 1e-6,
        "{lift:?}"
    );
}

// ---------------------------------------------------------------------------------------
// the model interface

#[test]
fn bad_parameters_are_refused_with_their_name() {
    type Set = Box<dyn Fn(&mut Store)>;
    let cases: Vec<(Set, &str)> = vec![
        (Box::new(|s| s.integer[vr::ORDER as usize] = 0), "order"),
        (Box::new(|s| s.integer[vr::ORDER as usize] = 7), "order"),
        (Box::new(|s| s.integer[vr::POLES as usize] = 3), "poles"),
        (Box::new(|s| s.integer[vr::FORMULATION as usize] = 2), "formulation"),
        (
            Box::new(|s| s.real[vr::BANDWIDTH_FORCE as usize] = 0.0),
            "bandwidth_force",
        ),
        (
            Box::new(|s| s.real[vr::BANDWIDTH_TORQUE as usize] = -1.0),
            "bandwidth_torque",
        ),
        (Box::new(|s| s.real[vr::M as usize] = 0.0), "m"),
        (Box::new(|s| s.real[vr::J as usize + 1] = 0.01), "J"),
        (
            Box::new(|s| {
                s.integer[vr::ORDER as usize] = 2;
                s.integer[vr::POLES as usize] = 2;
                s.real[vr::K_TORQUE as usize + 1] = 0.0;
            }),
            "k_torque[2]",
        ),
        (
            // K = (5, 1, 1): s^3 + s^2 + s + 5, positive but not Hurwitz
            Box::new(|s| {
                s.integer[vr::ORDER as usize] = 3;
                s.integer[vr::POLES as usize] = 2;
                for (i, k) in [5.0, 1.0, 1.0].into_iter().enumerate() {
                    s.real[vr::K_FORCE as usize + i] = k;
                }
            }),
            "not Hurwitz",
        ),
    ];
    for (set, what) in cases {
        let e = Local::<WrenchEstimator>::new(|s| set(s)).expect_err("refused");
        assert!(e.to_string().contains(what), "{what}: {e}");
    }
    // near gimbal lock the RPY formulation warns
    let r = plant_physics::so3::rotation_from_euler_zyx(0.0, 1.5, 0.0);
    let c = Local::<WrenchEstimator>::new(|s| s.set_mat3(vr::R, rows(&r))).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Warning, "{:?}", c.logger.recent);
}

/// Every output reacts to exactly the inputs it declares (RPY formulation, mid-step; the
/// coordinate-free formulation reads a subset: the body torque does not depend on R).
#[test]
fn declared_feedthrough_is_exact() {
    let mut l = Open::new(
        |s| {
            s.set_vec3(multirotor::vr::B, [1.0, 2.0, -1.0]);
            s.set_vec3(multirotor::vr::THETA, [0.02, -0.03, 0.01]);
            s.set_vec3(multirotor::vr::OMEGA0, [0.3, -0.2, 0.5]);
            let r = plant_physics::so3::rotation_from_euler_zyx(0.2, -0.3, 0.7);
            s.set_mat3(multirotor::vr::R0, rows(&r));
        },
        |_| {},
        40.0,
        [0.01, 0.02, -0.01],
    );
    for _ in 0..5 {
        l.step(1e-3);
    }
    l.est.check_feedthrough(&[]);
}

#[test]
fn serialized_state_restores_the_estimate() {
    use fmu_export::{Instance, describe};
    let guid = describe::describe::<WrenchEstimator>().unwrap().guid;
    let mut inst = Instance::<WrenchEstimator>::new("e", &guid, None, Logger::new(None, false)).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization().unwrap();
    inst.set_integer(&[vr::ORDER], &[3]).unwrap();
    inst.exit_initialization().unwrap();
    // a velocity ramp: a constant external force of m * 2 m/s2 along north
    for k in 0..40 {
        let t = k as f64 * 1e-3;
        inst.set_real(&[vr::V, vr::F], &[2.0 * t, M * G]).unwrap();
        inst.do_step(t, 1e-3).unwrap();
    }
    inst.set_real(&[vr::V], &[2.0 * 0.04]).unwrap();
    let vrs: Vec<u32> = (vr::F_EXT_HAT..vr::TAU_E_HAT + 3).collect();
    let mut before = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut before).unwrap();
    // third order, poles at 10 rad/s: 1 - e^-0.4 (1 + 0.4 + 0.08) = 0.79 % of 8.68 N after 40 ms
    assert!(before[0] > 0.05, "{before:?}");
    let bytes = inst.serialize(&inst.snapshot());
    for k in 40..60 {
        let t = k as f64 * 1e-3;
        inst.set_real(&[vr::V], &[-3.0 * t]).unwrap();
        inst.do_step(t, 1e-3).unwrap();
    }
    let core = inst.deserialize(&bytes).unwrap();
    inst.restore(&core);
    let mut after = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut after).unwrap();
    assert_eq!(before, after);
    // and the next step continues identically
    inst.do_step(0.04, 1e-3).unwrap();
    inst.set_real(&[vr::V], &[2.0 * 0.041]).unwrap();
    let mut next = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut next).unwrap();
    assert!(next[0] > before[0]);
}
