//! The hierarchical controller through its law and its model interface, and in closed loop
//! with the `multirotor` plant and the `reference` trajectory (in process, via their `Model`
//! impls, stepped at 1 kHz).

use super::*;
use crate::law::{Common, Estimate, Memory, Reference, State, control};
use fmu_export::local::{ClosedLoop, Local};
use fmu_export::{Logger, Model};
use plant_physics::linalg::rows;
use plant_physics::{rpy, so3};
use reference::trajectory::{self, Flat};

type H = FeedbackLinearization;

fn reference_of(f: &Flat) -> Reference {
    Reference {
        p: [f.p(0), f.p(1), f.p(2)],
        psi: [f.psi(0), f.psi(1), f.psi(2)],
    }
}

/// The desired roll and pitch of the flat outputs with their exact first two derivatives
/// (8th-order central differences of the flatness map at h = 1e-3; the map is smooth).
fn tilt_jet(eval: &dyn Fn(f64) -> Reference, c: &Common, t: f64) -> [Vector3<f64>; 3] {
    let z = Vector3::zeros();
    let angles = |t: f64| {
        let d = eval(t);
        let o = outer::outer(&c.outer, &z, &z, &z, &d.p[2], &z, d.psi[0]);
        Vector3::new(o.roll_d, o.pitch_d, d.psi[0])
    };
    let h = 1e-3;
    const W1: [f64; 4] = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];
    const W2: [f64; 4] = [8.0 / 5.0, -1.0 / 5.0, 8.0 / 315.0, -1.0 / 560.0];
    let a0 = angles(t);
    let mut d1 = Vector3::zeros();
    let mut d2 = a0 * (-205.0 / 72.0);
    for k in 0..4 {
        let (ap, am) = (angles(t + (k + 1) as f64 * h), angles(t - (k + 1) as f64 * h));
        d1 += (ap - am) * W1[k];
        d2 += (ap + am) * W2[k];
    }
    [a0, d1 / h, d2 / (h * h)]
}

/// The state exactly on the reference (p = p_d, v = v_d, eta = eta_d, eta' = eta_d') and the
/// differentiator memory whose outputs are the exact derivatives of the desired angles.
fn on_track(c: &Common, d: &Reference, jet: &[Vector3<f64>; 3]) -> (State, Memory) {
    let eta = jet[0];
    let r = so3::rotation_from_euler_zyx(eta.x, eta.y, eta.z);
    let ed = Vector3::new(jet[1].x, jet[1].y, d.psi[1]);
    let w = c.filter.wn;
    let mem_of = |k: usize| differentiator::State {
        x: jet[0][k] - (jet[2][k] + 2.0 * c.filter.zeta * w * jet[1][k]) / (w * w),
        x_dot: jet[1][k],
        u: jet[0][k],
    };
    (
        State {
            p: d.p[0],
            v: d.p[1],
            r,
            omega: rpy::q(&eta) * ed,
        },
        Memory {
            roll: mem_of(0),
            pitch: mem_of(1),
            xi: Vector3::zeros(),
        },
    )
}

// ---------------------------------------------------------------------------------------
// the law

#[test]
fn hover_gives_exactly_m_g_and_zero_torque() {
    let c = Common::lee();
    let g = FlGains::default();
    for psi in [0.0, 0.7, -2.9] {
        let p = Vector3::new(1.0, -2.0, -3.0);
        let mut x = State::at_rest(p);
        x.r = so3::rotation_from_euler_zyx(0.0, 0.0, psi);
        let d = Reference::hover(p, psi);
        let out = control::<H>(&c, &g, &x, &d, &Estimate::default(), &Memory::default());
        assert_eq!(out.f, c.outer.m * c.outer.g);
        assert!(out.tau.norm() < 1e-15, "{:?}", out.tau);
        assert!(out.att.e.norm() < 1e-15);
    }
    // through the model, with the default parameters and inputs
    let mut m = Local::<Hierarchical>::new(|_| {}).unwrap();
    m.model.outputs(&m.cfg, &mut m.store, 0.0);
    assert_eq!(m.get("f"), 4.34 * 9.81);
    assert_eq!(m.store.vec3(vr::TAU), [0.0; 3]);
    let w_hover = (4.34 * 9.81 / 4.0 / plant_physics::rotors::IRIS_ROTORS.k_f).sqrt();
    for i in 0..4 {
        assert!((m.store.real[vr::W_CMD as usize + i] - w_hover).abs() < 1e-9 * w_hover);
    }
}

/// A straight line at constant velocity (a_d = 0) on track: the pure feedforward is hover
/// thrust and no torque, at any heading.
#[test]
fn straight_line_at_constant_velocity_gives_m_g_and_zero_torque() {
    let c = Common::lee();
    let g = FlGains::default();
    let v = Vector3::new(1.5, -0.7, -0.4);
    for k in 0..10 {
        let t = 0.9 * k as f64;
        let d = Reference {
            p: [Vector3::new(0.2, 0.1, -1.0) + v * t, v, Vector3::zeros()],
            psi: [0.4, 0.0, 0.0],
        };
        let x = State {
            p: d.p[0],
            v,
            r: so3::rotation_from_euler_zyx(0.0, 0.0, 0.4),
            omega: Vector3::zeros(),
        };
        let mem = law::at_rest::<H>(&c, &g, &x, &d, &Estimate::default());
        let out = control::<H>(&c, &g, &x, &d, &Estimate::default(), &mem);
        assert!((out.f - c.outer.m * c.outer.g).abs() < 1e-12, "{}", out.f);
        assert!(out.tau.norm() < 1e-13, "{:?}", out.tau);
    }
}

/// On the seed 001 helix, exactly on track and with the differentiator holding the exact
/// derivatives, the law is the flatness feedforward: u_T = m |g e3 - a_d| and the inverse
/// dynamics tau = J omega' + omega x J omega, with omega, omega' from finite differences of
/// R(eta_d(t)) (independent of Q, Q' and the RPY model).
#[test]
fn on_the_helix_the_law_is_the_flatness_feedforward() {
    let c = Common::lee();
    let g = FlGains::default();
    let eval = |t: f64| reference_of(&trajectory::seed001_helix(t, 0.3));
    let rot = |t: f64| {
        let j = tilt_jet(&eval, &c, t);
        so3::rotation_from_euler_zyx(j[0].x, j[0].y, j[0].z)
    };
    let h = 1e-3;
    let omega_at = |t: f64| {
        let rd = (rot(t + h) - rot(t - h)) / (2.0 * h);
        so3::vee(&(rot(t).transpose() * rd))
    };
    let mut worst: f64 = 0.0;
    for i in 0..25 {
        let t = 0.5 + 0.37 * i as f64;
        let d = eval(t);
        let jet = tilt_jet(&eval, &c, t);
        let (x, mem) = on_track(&c, &d, &jet);
        let out = control::<H>(&c, &g, &x, &d, &Estimate::default(), &mem);
        let f_flat = c.outer.m * (Vector3::new(0.0, 0.0, c.outer.g) - d.p[2]).norm();
        assert!((out.f - f_flat).abs() < 1e-12 * f_flat);
        assert!(out.att.e.norm() < 1e-14 && out.att.e_dot.norm() < 1e-9);
        let w = omega_at(t);
        assert!((w - x.omega).norm() < 1e-5, "omega {w:?} vs {:?}", x.omega);
        let w_dot = (omega_at(t + h) - omega_at(t - h)) / (2.0 * h);
        let tau_flat = c.j * w_dot + w.cross(&(c.j * w));
        let e = (out.tau - tau_flat).norm();
        assert!(e < 1e-5, "t = {t}: tau {:?} vs {tau_flat:?}", out.tau);
        worst = worst.max(e);
    }
    println!("seed 001 helix on track: worst |tau - J omega' - omega x J omega| = {worst:.2e} N m (FD step 1e-3)");
}

#[test]
fn mirrored_inputs_give_mirrored_outputs() {
    // Mirror about the x-z plane, S = diag(1, -1, 1): polar vectors map by S, attitudes by
    // S R S (roll and yaw change sign), body angular quantities by -S.
    let s = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
    let c = Common::lee();
    let g = FlGains::default();
    let d = reference_of(&trajectory::seed001_helix(0.8, 0.4));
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
        xi: Vector3::new(0.01, -0.02, 0.03),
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
    let flip = |st: differentiator::State| differentiator::State {
        x: -st.x,
        x_dot: -st.x_dot,
        u: -st.u,
    };
    let memm = Memory {
        roll: flip(mem.roll),
        pitch: mem.pitch,
        xi: s * mem.xi,
    };
    let (a, b) = (
        control::<H>(&c, &g, &x, &d, &est, &mem),
        control::<H>(&c, &g, &xm, &dm, &estm, &memm),
    );
    let euler = Vector3::new(-1.0, 1.0, -1.0);
    let close = |u: Vector3<f64>, w: Vector3<f64>, what: &str| {
        assert!((u - w).norm() < 1e-12 * w.norm().max(1.0), "{what}: {u:?} vs {w:?}");
    };
    assert!((a.f - b.f).abs() < 1e-12 * a.f);
    close(b.tau, -(s * a.tau), "tau");
    close(b.e_p, s * a.e_p, "e_p");
    close(b.att.e, a.att.e.component_mul(&euler), "e_eta");
    close(b.att.eta_d[2], a.att.eta_d[2].component_mul(&euler), "eta_d''");
    assert!(a.tau.norm() > 0.1, "a non-trivial case");
}

// ---------------------------------------------------------------------------------------
// the model interface

/// A generic operating point: off the helix, tilted, rotating, with an estimate and a
/// non-trivial memory (after a few steps).
fn generic_point() -> Local<Hierarchical> {
    let mut c = Local::<Hierarchical>::new(|s| s.real[vr::KI as usize] = 0.5).unwrap();
    let d = trajectory::seed001_helix(0.7, 0.3);
    for (k, b) in [vr::P_D, vr::V_D, vr::A_D].into_iter().enumerate() {
        c.store.set_vec3(b, d.p(k).into());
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
    c
}

/// Every output reacts to exactly the inputs it declares (perturbing each input at a generic
/// operating point), except the rotor speeds, whose declaration is a superset.
#[test]
fn declared_feedthrough_is_exact() {
    generic_point().check_feedthrough(&["w_cmd"]);
}

#[test]
fn bad_parameters_are_refused_with_their_name() {
    type Set = Box<dyn Fn(&mut Store)>;
    let cases: Vec<(Set, &str)> = vec![
        (Box::new(|s| s.real[vr::KP as usize] = 0.0), "kp"),
        (Box::new(|s| s.real[vr::KD as usize] = -1.0), "kd"),
        (Box::new(|s| s.real[vr::KI as usize] = 30.0), "not Hurwitz"),
        (Box::new(|s| s.real[hvr::K_ETA as usize + 1] = 0.0), "k_eta[2]"),
        (Box::new(|s| s.real[hvr::K_ETA_DOT as usize + 2] = -3.0), "k_eta_dot[3]"),
        (Box::new(|s| s.real[vr::OMEGA_F as usize] = 0.0), "omega_f"),
        (Box::new(|s| s.real[vr::ZETA_F as usize] = 0.0), "zeta_f"),
        (Box::new(|s| s.real[vr::J as usize + 1] = 0.01), "J"),
        (Box::new(|s| s.real[vr::M as usize] = 0.0), "m"),
        (Box::new(|s| s.integer[vr::FRAME as usize] = 9), "frame"),
    ];
    for (set, what) in cases {
        let e = Local::<Hierarchical>::new(|s| set(s)).expect_err("refused");
        assert!(e.to_string().contains(what), "{what}: {e}");
    }
}

#[test]
fn gain_conditions_are_checked_at_initialization() {
    // defaults: no warning, the poles reported
    let c = Local::<Hierarchical>::new(|_| {}).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Ok, "{:?}", c.logger.recent);
    c.assert_logged("pole magnitudes");
    // a differentiator slower than the attitude loop
    let c = Local::<Hierarchical>::new(|s| s.real[vr::OMEGA_F as usize] = 15.0).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Warning);
    assert!(
        c.logger
            .recent
            .iter()
            .any(|m| m.contains("differentiator natural frequency"))
    );
    // an attitude loop as slow as the position loop
    let c = Local::<Hierarchical>::new(|s| {
        for i in 0..3 {
            s.real[hvr::K_ETA as usize + i] = 4.0;
            s.real[hvr::K_ETA_DOT as usize + i] = 3.0;
        }
    })
    .unwrap();
    c.assert_logged("time-scale separation");
    // initial attitude near the RPY singularity, and a reference demanding mu_z >= g
    let c =
        Local::<Hierarchical>::new(|s| s.set_mat3(vr::R, rows(&so3::rotation_from_euler_zyx(0.0, 1.52, 0.0)))).unwrap();
    c.assert_logged("RPY singularity");
    let c = Local::<Hierarchical>::new(|s| s.real[vr::A_D as usize + 2] = 12.0).unwrap();
    c.assert_logged("mu_z < g");
}

#[test]
fn serialized_state_restores_the_differentiators_and_the_integral() {
    use fmu_export::{Instance, describe};
    let guid = describe::describe::<Hierarchical>().unwrap().guid;
    let mut inst = Instance::<Hierarchical>::new("c", &guid, None, Logger::new(None, false)).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization().unwrap();
    inst.set_real(&[vr::KI], &[0.8]).unwrap();
    inst.exit_initialization().unwrap();
    // a tilt command that changes: the differentiators and the integral move
    inst.set_real(&[vr::P, vr::P + 1, vr::V_D], &[0.3, -0.2, 0.5]).unwrap();
    for k in 0..30 {
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let bytes = inst.serialize(&inst.snapshot());
    let vrs: Vec<u32> = (vr::F..vr::XI + 3).collect();
    let mut before = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut before).unwrap();
    assert!(
        before[(vr::ETA_D_DOT - vr::F) as usize].abs() > 1e-3,
        "the roll rate estimate moved"
    );
    assert!(before[(vr::XI - vr::F) as usize].abs() > 1e-3, "the integral moved");
    inst.set_real(&[vr::P], &[-1.0]).unwrap();
    for k in 30..40 {
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let core = inst.deserialize(&bytes).unwrap();
    inst.restore(&core);
    let mut after = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut after).unwrap();
    assert_eq!(before, after);
}

/// The differentiator inside the model: on a reference whose tilt varies slowly, eta_d_dot
/// and eta_d_ddot converge to the derivatives of the desired roll and pitch.
#[test]
fn the_model_differentiates_the_desired_tilt() {
    let c = Common::lee();
    let mut m = Local::<Hierarchical>::new(|_| {}).unwrap();
    let eval = |t: f64| reference_of(&trajectory::seed001_helix(t, 0.0));
    let h = 1e-3;
    let mut worst = [0.0f64; 2];
    for k in 0..4000 {
        let t = k as f64 * h;
        let d = eval(t);
        for (i, b) in [vr::P_D, vr::V_D, vr::A_D].into_iter().enumerate() {
            m.store.set_vec3(b, d.p[i].into());
        }
        // the vehicle sits on the reference position (no feedback part): mu_d = a_d
        m.store.set_vec3(vr::P, d.p[0].into());
        m.store.set_vec3(vr::V, d.p[1].into());
        m.model.outputs(&m.cfg, &mut m.store, t);
        if t > 1.0 {
            let jet = tilt_jet(&eval, &c, t);
            // lag of the filter on a 1 rad/s signal: 2 zeta / wn = 23 ms of phase
            let lag = 2.0 * c.filter.zeta / c.filter.wn;
            let jet_lag = tilt_jet(&eval, &c, t - lag);
            let rate = Vector3::from(m.vec3(vr::ETA_D_DOT));
            let acc = Vector3::from(m.vec3(vr::ETA_D_DDOT));
            for i in 0..2 {
                worst[0] = worst[0].max((rate[i] - jet_lag[1][i]).abs());
                worst[1] = worst[1].max((acc[i] - jet[2][i]).abs());
            }
        }
        m.step(h).unwrap();
    }
    println!(
        "differentiator on the seed 001 helix: max |rate - lagged exact| = {:.2e} rad/s, max |acc - exact| = {:.2e} rad/s2",
        worst[0], worst[1]
    );
    assert!(worst[0] < 2e-4 && worst[1] < 5e-3, "{worst:?}");
}

// ---------------------------------------------------------------------------------------
// closed loop: multirotor + reference + hierarchical at 1 kHz, through their Model impls

type Loop = ClosedLoop<multirotor::Multirotor, reference::Reference, Hierarchical>;

/// The seed 001 setup: helix [0.4 t, 0.4 cos t, 0.6 sin t] (reference trajectory 2, yaw 0),
/// from p(0) = (0, 0.35, 0), v(0) = 0, R(0) = I, omega(0) = (0, 0, 1) rad/s.
fn seed001_loop(ctrl: impl FnOnce(&mut Store)) -> Loop {
    Loop::new(
        |s| {
            s.set_vec3(multirotor::vr::P0, [0.0, 0.35, 0.0]);
            s.set_vec3(multirotor::vr::OMEGA0, [0.0, 0.0, 1.0]);
        },
        |s| s.integer[reference::vr::TRAJECTORY as usize] = 2,
        ctrl,
    )
    .unwrap()
}

#[test]
fn closed_loop_tracks_the_seed_001_helix() {
    let mut l = seed001_loop(|_| {});
    assert_eq!(
        l.ctrl.logger.worst,
        fmu_export::Status::Ok,
        "{:?}",
        l.ctrl.logger.recent
    );
    let e0 = l.ctrl.get("e_p_norm");
    assert!(
        (e0 - 0.05).abs() < 1e-12,
        "|e_p(0)| = |(0, 0.35, 0) - (0, 0.4, 0)| = {e0}"
    );
    let h = 1e-3;
    let (mut max_all, mut max_5, mut max_10, mut max_yaw_5): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
    let mut max_tilt: f64 = 0.0;
    for i in 0..20_000 {
        let t = i as f64 * h;
        l.step(h).unwrap();
        let e = l.ctrl.get("e_p_norm");
        max_all = max_all.max(e);
        let tt = t + h;
        if tt >= 5.0 {
            max_5 = max_5.max(e);
            max_yaw_5 = max_yaw_5.max(Vector3::from(l.ctrl.vec3(vr::E_ETA)).norm());
        }
        if tt >= 10.0 {
            max_10 = max_10.max(e);
        }
        max_tilt = max_tilt.max(Vector3::from(l.ctrl.vec3(vr::ETA)).xy().norm());
    }
    println!(
        "seed 001 helix, hierarchical at 1 kHz: |e_p(0)| = 0.05 m, max |e_p| = {max_all:.4} m, max |e_p| for t >= 5 s = \
         {max_5:.3e} m, for t >= 10 s = {max_10:.3e} m, max |e_eta| for t >= 5 s = {max_yaw_5:.3e} rad, max tilt {max_tilt:.3} rad"
    );
    // Stated bounds: the initial velocity error 0.72 m/s gives a transient below 0.2 m; the
    // outer poles at 2.5 rad/s decay it to below 1 mm by 5 s; what remains is the lag of the
    // 60 rad/s differentiator on the 1 rad/s tilt and the 1 kHz hold (below 0.2 mm after 10 s).
    assert!(max_all < 0.2, "{max_all}");
    assert!(max_5 < 1e-3, "{max_5}");
    assert!(max_10 < 2e-4, "{max_10}");
    assert!(max_yaw_5 < 1e-3, "{max_yaw_5}");
}

/// A constant external force b (the plant's seed 002 disturbance): with PD the hover offset is
/// the closed form e_p = b / (m kp); with the integral action it goes to 0.
#[test]
fn closed_loop_hover_offset_under_a_constant_force_and_its_integral_removal() {
    let b = [1.2, -0.8, 2.0];
    let run = |ki: f64| {
        let mut l = Loop::new(
            |s| s.set_vec3(multirotor::vr::B, b),
            |s| s.integer[reference::vr::TRAJECTORY as usize] = 0,
            |s| s.real[vr::KI as usize] = ki,
        )
        .unwrap();
        assert_eq!(l.link_counts(), [3 + 3 + 9 + 3, 3 * 3 + 3, 1 + 3 + 8]);
        let h = 1e-3;
        for _ in 0..30_000 {
            l.step(h).unwrap();
        }
        (Vector3::from(l.ctrl.vec3(vr::E_P)), Vector3::from(l.ctrl.vec3(vr::XI)))
    };
    let (e_pd, _) = run(0.0);
    let predicted = Vector3::from(b) / (4.34 * crate::vars::DEFAULT_KP);
    println!("constant force {b:?} N: PD hover offset {e_pd:?} m, closed form b/(m kp) = {predicted:?} m");
    assert!((e_pd - predicted).norm() < 1e-6, "{e_pd:?} vs {predicted:?}");
    let (e_pid, xi) = run(6.0);
    // at the PID equilibrium the integral carries the force: ki xi = b/m
    let xi_eq = Vector3::from(b) / (4.34 * 6.0);
    println!("with ki = 6: offset {e_pid:?} m after 30 s, xi = {xi:?} (equilibrium b/(m ki) = {xi_eq:?})");
    assert!(e_pid.norm() < 1e-4, "{e_pid:?}");
    assert!((xi - xi_eq).norm() < 1e-3, "{xi:?}");
}

/// The estimate inputs are compensated: a known external wrench applied to the plant and fed
/// to f_ext_hat, tau_ext_hat, from the attitude whose thrust cancels the force, leaves the
/// vehicle exactly at rest (no offset, no rotation).
#[test]
fn closed_loop_compensates_a_known_external_wrench() {
    let (b, th) = ([1.5, -1.0, 2.0], [0.05, -0.04, 0.03]);
    let c = Common::lee();
    let z = Vector3::zeros();
    let o = outer::outer(&c.outer, &z, &z, &z, &z, &Vector3::from(b), 0.0);
    let r0 = so3::rotation_from_euler_zyx(o.roll_d, o.pitch_d, 0.0);
    let mut l = Loop::new(
        |s| {
            s.set_vec3(multirotor::vr::B, b);
            s.set_vec3(multirotor::vr::THETA, th);
            s.set_mat3(multirotor::vr::R0, rows(&r0));
        },
        |s| s.integer[reference::vr::TRAJECTORY as usize] = 0,
        |s| {
            s.set_vec3(vr::F_EXT_HAT, b);
            s.set_vec3(vr::TAU_EXT_HAT, th);
        },
    )
    .unwrap();
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    let mut worst_w: f64 = 0.0;
    for _ in 0..5000 {
        l.step(h).unwrap();
        worst = worst.max(l.ctrl.get("e_p_norm"));
        worst_w = worst_w.max(Vector3::from(l.plant.store.vec3(multirotor::vr::OMEGA)).norm());
    }
    println!(
        "known wrench compensated from the trim attitude (roll {:.4}, pitch {:.4} rad): max |e_p| = {worst:.3e} m, max \
         |omega| = {worst_w:.3e} rad/s over 5 s",
        o.roll_d, o.pitch_d
    );
    assert!(worst < 1e-10 && worst_w < 1e-10, "{worst} {worst_w}");
}

/// The Lee et al. helix turns the heading at pi rad/s without bound: the wrapped yaw error
/// keeps the loop on track across the +-pi seam.
#[test]
fn closed_loop_tracks_an_unbounded_heading() {
    let mut l = Loop::new(|_| {}, |s| s.integer[reference::vr::TRAJECTORY as usize] = 1, |_| {}).unwrap();
    let h = 1e-3;
    let mut max_after: f64 = 0.0;
    let mut max_yaw: f64 = 0.0;
    for i in 0..10_000 {
        let t = i as f64 * h;
        l.step(h).unwrap();
        if t + h >= 6.0 {
            max_after = max_after.max(l.ctrl.get("e_p_norm"));
            max_yaw = max_yaw.max(Vector3::from(l.ctrl.vec3(vr::E_ETA)).z.abs());
        }
    }
    println!(
        "Lee helix (psi = pi t) with the hierarchical controller: max |e_p| for t >= 6 s = {max_after:.3e} m, max |e_psi| = {max_yaw:.3e} rad"
    );
    assert!(max_after < 0.02 && max_yaw < 0.01, "{max_after} {max_yaw}");
}

/// A yaw step at hover: the feedback linearisation makes the yaw error obey
/// e'' + k_eta_dot e' + k_eta e = 0 (level, the yaw axis decoupled); the closed form predicts
/// the response (torque held over each 1 ms step: agreement to 1 % of the step).
#[test]
fn yaw_step_follows_the_linearised_error_dynamics() {
    let e0 = 0.3;
    let mut l = Loop::new(
        |_| {},
        |s| {
            s.integer[reference::vr::TRAJECTORY as usize] = 0;
            s.real[reference::vr::PSI_SET as usize] = -e0;
        },
        |_| {},
    )
    .unwrap();
    let (a1, a0) = (DEFAULT_K_ETA_DOT, DEFAULT_K_ETA);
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
        "hierarchical yaw step of {e0} rad: roots of s^2 + {a1} s + {a0}; worst deviation from the closed form {worst:.2e} rad"
    );
    assert!(worst < 1e-2 * e0, "{worst}");
    assert!(l.ctrl.get("e_p_norm") < 1e-12);
}

/// The differentiator and the integral integrate the values of the start of the step whether
/// the master steps the controller with the inputs of the start of the step (Jacobi) or, after
/// the plant, with those of its end (Gauss-Seidel): both runs agree to round-off.
#[test]
fn jacobi_and_gauss_seidel_sweeps_give_the_same_loop() {
    let mut a = seed001_loop(|s| s.real[vr::KI as usize] = 1.0);
    let mut b = seed001_loop(|s| s.real[vr::KI as usize] = 1.0);
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for _ in 0..3000 {
        a.step(h).unwrap();
        b.step_gauss_seidel(h).unwrap();
        worst = worst.max((Vector3::from(a.ctrl.vec3(vr::E_P)) - Vector3::from(b.ctrl.vec3(vr::E_P))).norm());
        worst = worst.max((Vector3::from(a.ctrl.vec3(vr::TAU)) - Vector3::from(b.ctrl.vec3(vr::TAU))).norm());
    }
    println!("Jacobi vs Gauss-Seidel sweep over 3 s of the seed 001 helix: max difference {worst:.2e}");
    assert!(worst < 1e-12, "{worst}");
}
