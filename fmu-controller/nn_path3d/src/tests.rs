//! Unit tests of the law and closed loops with the auv6 plant and the path model.

use super::*;
use auv6::Auv6;
use fmu_export::local::Local;
use fmu_export::{StateReader, StateWriter};
use nalgebra::Vector3;
use path::PathModel;

/// Helix of the scenario: radius 25 m, 4 m descent per turn, clockwise seen from above,
/// starting at (0, 0, 20) heading north.
const RADIUS: f64 = 25.0;
const CLIMB: f64 = 4.0 / (2.0 * std::f64::consts::PI);

#[derive(Debug, Clone, Copy)]
struct Case {
    clockwise: bool,
    current: [f64; 3],
    tau_d: [f64; 6],
    mu_scale: f64,
    stop: f64,
    p0: [f64; 3],
}

impl Default for Case {
    fn default() -> Self {
        Case {
            clockwise: true,
            current: [0.0; 3],
            tau_d: [0.0; 6],
            mu_scale: 1.0,
            stop: 200.0,
            p0: [0.0, -4.0, 17.0],
        }
    }
}

#[derive(Debug, Default)]
struct Trace {
    t: Vec<f64>,
    l_n: Vec<f64>,
    l_b: Vec<f64>,
    s_1: Vec<f64>,
    e_u: Vec<f64>,
    fins: Vec<[f64; 2]>,
    w_norm: Vec<[f64; 4]>,
}

impl Trace {
    fn max_after(v: &[f64], t: &[f64], t0: f64) -> f64 {
        v.iter()
            .zip(t)
            .filter(|(_, t)| **t >= t0)
            .map(|(x, _)| x.abs())
            .fold(0.0, f64::max)
    }
    fn rms_after(v: &[f64], t: &[f64], t0: f64) -> f64 {
        let xs: Vec<f64> = v.iter().zip(t).filter(|(_, t)| **t >= t0).map(|(x, _)| *x).collect();
        (xs.iter().map(|x| x * x).sum::<f64>() / xs.len() as f64).sqrt()
    }
}

fn run(case: Case) -> Trace {
    use path::vr as pv;
    let h = 0.05;
    let sg = if case.clockwise { 1.0 } else { -1.0 };
    let mut path = Local::<PathModel>::new(|s| {
        s.integer[pv::PATH.shape as usize] = 2;
        s.set_vec3(pv::PATH.origin, [0.0, sg * RADIUS, 20.0]);
        s.real[pv::PATH.radius as usize] = RADIUS;
        s.real[pv::PATH.climb as usize] = CLIMB;
        s.real[pv::PATH.phase0 as usize] = -sg * std::f64::consts::FRAC_PI_2;
        s.boolean[pv::PATH.clockwise as usize] = case.clockwise;
    })
    .expect("path");
    let n0 = law::Surge {
        rho: 1026.0,
        ..surge_remus()
    }
    .shaft_speed(U_D_DEFAULT);
    let mut plant = Local::<Auv6>::new(|s| {
        s.set_vec3(auv6::vr::P0, [case.p0[0], sg * case.p0[1], case.p0[2]]);
        s.real[auv6::vr::NU0 as usize] = U_D_DEFAULT;
        s.real[auv6::vr::N0 as usize] = n0;
        s.set_vec3(auv6::vr::V_C_IN, case.current);
        s.real[auv6::vr::TAU_D as usize..auv6::vr::TAU_D as usize + 6].copy_from_slice(&case.tau_d);
    })
    .expect("plant");
    let mut ctl = Local::<NnPath3d>::new(|s| {
        for i in 0..2 {
            s.real[vr::MU1 as usize + i] *= case.mu_scale;
            s.real[vr::MU2 as usize + i] *= case.mu_scale;
        }
    })
    .expect("controller");
    let mut tr = Trace::default();
    let steps = (case.stop / h).round() as usize;
    for k in 0..=steps {
        plant.copy_to(auv6::vr::P, &mut ctl, vr::P, 3);
        plant.copy_to(auv6::vr::EULER, &mut ctl, vr::EULER, 3);
        plant.copy_to(auv6::vr::NU, &mut ctl, vr::NU, 6);
        plant.copy_to(auv6::vr::NU_DOT, &mut ctl, vr::NU_DOT, 6);
        plant.copy_to(auv6::vr::U, &mut ctl, vr::U, 1);
        path.copy_to(pv::P_D, &mut ctl, vr::P_D, 3);
        path.copy_to(pv::T, &mut ctl, vr::T, 3);
        path.copy_to(pv::N, &mut ctl, vr::N, 3);
        path.copy_to(pv::B, &mut ctl, vr::B, 3);
        path.copy_to(pv::KAPPA, &mut ctl, vr::KAPPA, 2);
        ctl.refresh();
        ctl.copy_to(vr::U_P, &mut path, pv::U_P, 1);
        ctl.copy_to(vr::N_CMD, &mut plant, auv6::vr::N_CMD, 1);
        ctl.copy_to(vr::DELTA_R_CMD, &mut plant, auv6::vr::DELTA_R_CMD, 1);
        ctl.copy_to(vr::DELTA_S_CMD, &mut plant, auv6::vr::DELTA_S_CMD, 1);
        tr.t.push(k as f64 * h);
        tr.l_n.push(ctl.real(vr::L_N));
        tr.l_b.push(ctl.real(vr::L_B));
        tr.s_1.push(ctl.real(vr::S_1));
        tr.e_u.push(ctl.real(vr::E_U));
        tr.fins.push([ctl.real(vr::DELTA_S_CMD), ctl.real(vr::DELTA_R_CMD)]);
        let w = |b: u32, i: u32| ctl.real(b + i);
        tr.w_norm.push([
            w(vr::W_F_NORM, 0),
            w(vr::W_F_NORM, 1),
            w(vr::W_G_NORM, 0),
            w(vr::W_G_NORM, 1),
        ]);
        if k == steps {
            break;
        }
        ctl.step(h).expect("controller step");
        path.step(h).expect("path step");
        plant.step(h).expect("plant step");
    }
    tr
}

fn surge_remus() -> law::Surge {
    let p = marine::remus::Propeller::REMUS100;
    let d = marine::remus::damping();
    law::Surge {
        rho: p.rho,
        diameter: p.diameter,
        kt_0: p.kt_0,
        kt_max: p.kt_max,
        j_max: p.j_max,
        thrust_deduction: p.thrust_deduction,
        wake: p.wake,
        d_lin: d.linear[0],
        d_decay: d.decay[0],
        d_quad: d.quadratic[0],
    }
}

// ---------------------------------------------------------------------------------------------
// the law

#[test]
fn lyapunov_solution_solves_the_equation_and_is_positive_definite() {
    for (k1, k2, q1, q2) in [(1.0, 1.8, 1.0, 1.0), (4.0, 0.5, 2.0, 0.1), (0.2, 3.0, 0.7, 5.0)] {
        let p = law::lyapunov2(k1, k2, q1, q2).unwrap();
        let a = nalgebra::Matrix2::new(0.0, 1.0, -k1, -k2);
        let pm = nalgebra::Matrix2::new(p[0][0], p[0][1], p[1][0], p[1][1]);
        let res = a.transpose() * pm + pm * a + nalgebra::Matrix2::new(q1, 0.0, 0.0, q2);
        assert!(res.amax() < 1e-12, "{res}");
        assert!(pm.cholesky().is_some());
    }
    assert!(law::lyapunov2(0.0, 1.0, 1.0, 1.0).is_err());
    assert!(law::lyapunov2(1.0, 1.0, -1.0, 1.0).is_err());
}

#[test]
fn rbf_activations_are_normalized_gaussians() {
    let rbf = law::Rbf::new(5, [0.5, 0.2], 1.0).unwrap();
    assert_eq!(rbf.nodes(), 25);
    assert_eq!(rbf.centre(0), [-0.5, -0.2]);
    assert_eq!(rbf.centre(24), [0.5, 0.2]);
    assert_eq!(rbf.centre(12), [0.0, 0.0]);
    for z in [[0.0, 0.0], [0.3, -0.1], [100.0, -100.0]] {
        let phi = rbf.phi(z);
        assert!((phi.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(phi.iter().all(|p| *p >= 0.0));
        assert!(phi[25..].iter().all(|p| *p == 0.0));
    }
    // the ratio of two activations is the ratio of the unnormalized Gaussians
    let z = [0.1, 0.05];
    let phi = rbf.phi(z);
    let gauss = |c: [f64; 2]| {
        (-((z[0] - c[0]) / rbf.sigma[0]).powi(2) / 2.0 - ((z[1] - c[1]) / rbf.sigma[1]).powi(2) / 2.0).exp()
    };
    assert!((phi[12] / phi[13] - gauss(rbf.centre(12)) / gauss(rbf.centre(13))).abs() < 1e-12);
    // one node: a constant
    assert_eq!(law::Rbf::new(1, [1.0, 1.0], 1.0).unwrap().phi([3.0, 4.0])[0], 1.0);
    assert!(law::Rbf::new(8, [1.0, 1.0], 1.0).is_err());
    assert!(law::Rbf::new(3, [0.0, 1.0], 1.0).is_err());
}

#[test]
fn mixing_inverts_and_decouples_the_roll() {
    for phi in [0.0, 0.2, -0.7] {
        let (ds, dr) = law::mix(phi, 0.1, -0.04);
        let (a, b) = law::unmix(phi, ds, dr);
        assert!((a - 0.1).abs() < 1e-15 && (b + 0.04).abs() < 1e-15);
        // theta'' = cos(phi) q' - sin(phi) r' and psi'' cos(theta) = sin(phi) q' + cos(phi) r' with q' = ds, r' = dr
        let (s, c) = f64::sin_cos(phi);
        assert!((c * ds - s * dr - 0.1).abs() < 1e-15);
        assert!((s * ds + c * dr + 0.04).abs() < 1e-15);
    }
}

#[test]
fn speed_feed_forward_balances_thrust_and_drag() {
    let m = surge_remus();
    for u in [0.5, 1.5, 2.0] {
        let n = m.shaft_speed(u);
        assert!((m.thrust_force(n, u) - m.drag(u)).abs() < 1e-9 * m.drag(u), "u = {u}");
    }
    // the auv6 steady surge at 1525 rpm is 2.5536 m/s (its documentation and scenario tests)
    assert!((m.shaft_speed(2.5536) / marine::remus::N_MAX - 1.0).abs() < 1e-3);
    assert_eq!(m.shaft_speed(0.0), 0.0);
}

/// A constant-velocity-and-acceleration vehicle (level body, R = I, no rotation) against a helix:
/// the errors are the projections and their rates match central differences along the motion
/// (vehicle moved by v h + a h^2/2, path parameter by U_p h).
#[test]
fn serret_frenet_errors_and_rates_match_finite_differences() {
    let path = path::Path::new(path::Shape::Helix {
        center: Vector3::new(0.0, 25.0, 20.0),
        radius: RADIUS,
        climb: CLIMB,
        phase0: -std::f64::consts::FRAC_PI_2,
        clockwise: false,
    })
    .unwrap();
    let g = law::Guidance {
        delta: 8.0,
        k_s: 0.0,
        min_denominator: 0.2,
    };
    let (w0, p0) = (3.0, Vector3::new(3.3, 1.2, 18.9));
    let (v, a) = (Vector3::new(1.4, 0.3, -0.1), Vector3::new(0.02, -0.05, 0.01));
    let at = |h: f64, w: f64| {
        let f = path.frame(w);
        let veh = law::Vehicle {
            p: p0 + v * h + a * (h * h / 2.0),
            euler: Vector3::zeros(),
            nu1: v + a * h,
            nu2: Vector3::zeros(),
            nu1_dot: a,
        };
        let pp = law::PathPoint {
            p_d: f.p,
            t: f.t,
            n: f.n,
            b: f.b,
            kappa: f.kappa,
            torsion: f.torsion,
        };
        law::kinematics(&veh, &pp, &g)
    };
    let k0 = at(0.0, w0);
    let f = path.frame(w0);
    let d = p0 - f.p;
    assert!((k0.l_n - f.n.dot(&d)).abs() < 1e-12 && (k0.l_b - f.b.dot(&d)).abs() < 1e-12);
    assert_eq!(
        k0.sigma, -1.0,
        "counter-clockwise helix: normal to the left, binormal up"
    );
    // velocity components in SF: V_t [cos th cos ps, cos th sin ps, -sin th] (seed 003)
    let vt = v.norm();
    assert!((f.t.dot(&v) - vt * k0.theta_e.cos() * k0.psi_e.cos()).abs() < 1e-12);
    assert!((f.n.dot(&v) - vt * k0.theta_e.cos() * k0.psi_e.sin()).abs() < 1e-12);
    assert!((f.b.dot(&v) + vt * k0.theta_e.sin()).abs() < 1e-12);
    let h = 1e-4;
    let (kp, km) = (
        at(h, w0 + k0.u_p * h / path.speed(w0)),
        at(-h, w0 - k0.u_p * h / path.speed(w0)),
    );
    let fd = |x: f64, y: f64| (x - y) / (2.0 * h);
    assert!((fd(kp.theta_e, km.theta_e) - k0.theta_e_dot).abs() < 1e-6);
    assert!((fd(kp.psi_e, km.psi_e) - k0.psi_e_dot).abs() < 1e-6);
    assert!((fd(kp.psi_ref[0], km.psi_ref[0]) - k0.psi_ref[1]).abs() < 1e-6);
    assert!((fd(kp.theta_ref[0], km.theta_ref[0]) - k0.theta_ref[1]).abs() < 1e-6);
    // the seed's l_n', l_b' (with the path speed of the law, s_1 from the start point)
    let (dln, dlb) = (fd(kp.l_n, km.l_n), fd(kp.l_b, km.l_b));
    let kap = f.kappa;
    assert!((dln - (f.n.dot(&v) + f.torsion * k0.l_b * k0.u_p - kap * k0.s_1 * k0.u_p)).abs() < 1e-6);
    assert!((dlb - (f.b.dot(&v) - f.torsion * k0.l_n * k0.u_p)).abs() < 1e-6);
    // the path-parameter law keeps the along-track error: s_1' = -k_s s_1 = 0 here
    assert!(fd(kp.s_1, km.s_1).abs() < 1e-6);
}

/// Along the LOS references the Lyapunov function (l_n^2 + l_b^2)/2 decreases: the torsion terms
/// cancel and what is left is negative definite.
#[test]
fn line_of_sight_decreases_the_cross_track_lyapunov_function() {
    let (delta, v_t, tau, w_dot): (f64, f64, f64, f64) = (8.0, 1.5, 0.3, 1.4);
    for (l_n, l_b) in [(3.0_f64, -2.0_f64), (-0.1, 0.05), (10.0, 10.0), (0.0, -1.0)] {
        let psi_e: f64 = -(l_n / delta).atan();
        let theta_e: f64 = (l_b / delta).atan();
        let ln_dot = v_t * theta_e.cos() * psi_e.sin() + tau * l_b * w_dot;
        let lb_dot = -v_t * theta_e.sin() - tau * l_n * w_dot;
        let vdot = l_n * ln_dot + l_b * lb_dot;
        let expect = -v_t * theta_e.cos() * l_n * l_n / (delta * delta + l_n * l_n).sqrt()
            - v_t * l_b * l_b / (delta * delta + l_b * l_b).sqrt();
        assert!((vdot - expect).abs() < 1e-12);
        assert!(vdot < 0.0);
    }
}

/// The adaptive law on y'' = f + g u with unknown constant f, g (off the initial estimates): the error
/// converges, the Lyapunov function V = e^T P e/2 + |w~_f|^2/(2 mu1) + |w~_g|^2/(2 mu2) does not grow
/// (to the Euler discretisation), and the projection holds g_hat in its box. With the sign of either
/// weight law flipped the error does not converge.
#[test]
fn adaptive_channel_tracks_a_plant_with_unknown_drift_and_gain() {
    let p = law::lyapunov2(1.0, 1.8, 1.0, 1.0).unwrap();
    let gains = law::ChannelGains {
        k: [1.0, 1.8],
        p,
        eta: 4.0,
        mu: [3.0, 0.5],
        f_max: 2.0,
        g_box: [0.2, 4.0],
    };
    let rbf = law::Rbf::new(1, [0.5, 0.5], 1.0).unwrap();
    let run = |flip: f64| {
        let (f, g) = (-0.3, 0.6);
        let (mut wf, mut wg) = ([0.0; law::MAX_NODES], [1.2; law::MAX_NODES]);
        let (mut y, mut yd) = (0.5, 0.0);
        let dt = 1e-3;
        let mut v_max_late = 0.0_f64;
        let mut v0 = f64::NAN;
        let mut prediction = f64::NAN;
        for k in 0..60_000 {
            let t = k as f64 * dt;
            let y_r = [0.2 * (0.3 * t).sin(), 0.06 * (0.3 * t).cos(), -0.018 * (0.3 * t).sin()];
            let out = law::channel(&gains, &rbf, &wf, &wg, [y, yd], y_r);
            let e = out.e;
            let lyap = 0.5 * (p[0][0] * e[0] * e[0] + 2.0 * p[0][1] * e[0] * e[1] + p[1][1] * e[1] * e[1])
                + (wf[0] - f).powi(2) / (2.0 * gains.mu[0])
                + (wg[0] - g).powi(2) / (2.0 * gains.mu[1]);
            if k == 0 {
                v0 = lyap;
            }
            assert!(lyap <= v0 * (1.0 + 1e-3) + 1e-9 || flip < 0.0, "V grew at t = {t}");
            if t > 50.0 {
                v_max_late = v_max_late.max(e[0].abs());
            }
            prediction = (out.f_hat + out.g_hat * out.u) - (f + g * out.u);
            let mut o = out;
            o.bpe *= flip;
            law::adapt(&gains, &rbf, &o, out.u, dt, &mut wf, &mut wg);
            assert!(wg[0] >= 0.2 && wg[0] <= 4.0);
            let ydd = f + g * out.u;
            y += dt * yd;
            yd += dt * ydd;
        }
        // the learned model predicts the acceleration at the final control (f and g u are not
        // separately identifiable without persistent excitation)
        (v_max_late, prediction)
    };
    let (e_late, prediction) = run(1.0);
    assert!(e_late < 0.01, "error {e_late}");
    assert!(prediction.abs() < 0.01, "prediction error {prediction}");
    let (e_flipped, _) = run(-1.0);
    assert!(e_flipped > 5.0 * e_late, "flipped {e_flipped} vs {e_late}");
}

#[test]
fn projection_bounds_the_weights_and_mu_zero_freezes_them() {
    let p = law::lyapunov2(1.0, 1.0, 1.0, 1.0).unwrap();
    let rbf = law::Rbf::new(3, [1.0, 1.0], 1.0).unwrap();
    let mut gains = law::ChannelGains {
        k: [1.0, 1.0],
        p,
        eta: 1.0,
        mu: [1e3, 1e3],
        f_max: 0.5,
        g_box: [0.3, 0.9],
    };
    let (mut wf, mut wg) = ([0.0; law::MAX_NODES], [0.5; law::MAX_NODES]);
    for sign in [1.0, -1.0] {
        let out = law::channel(&gains, &rbf, &wf, &wg, [0.0, 0.0], [sign * 0.8, 0.0, 0.0]);
        law::adapt(&gains, &rbf, &out, sign, 1.0, &mut wf, &mut wg);
        assert!(wf[..9].iter().all(|w| w.abs() <= 0.5));
        assert!(wg[..9].iter().all(|w| (0.3..=0.9).contains(w)));
        let g_hat = law::channel(&gains, &rbf, &wf, &wg, [2.0, -3.0], [0.0; 3]).g_hat;
        assert!((0.3..=0.9).contains(&g_hat));
    }
    gains.mu = [0.0, 0.0];
    let (f0, g0) = (wf, wg);
    let out = law::channel(&gains, &rbf, &wf, &wg, [0.1, 0.0], [0.5, 0.0, 0.0]);
    law::adapt(&gains, &rbf, &out, 0.2, 1.0, &mut wf, &mut wg);
    assert_eq!((wf, wg), (f0, g0));
}

// ---------------------------------------------------------------------------------------------
// closed loops with auv6 and the path model

#[test]
fn follows_the_helix_in_still_water() {
    let tr = run(Case::default());
    assert!(Trace::max_after(&tr.l_n, &tr.t, 100.0) < 0.01);
    assert!(Trace::max_after(&tr.l_b, &tr.t, 100.0) < 0.01);
    assert!(Trace::max_after(&tr.s_1, &tr.t, 100.0) < 0.01);
    assert!(Trace::max_after(&tr.e_u, &tr.t, 100.0) < 1e-3);
}

/// The counter-clockwise helix: normal to the left, binormal up (sigma = -1), so the channel signs flip.
#[test]
fn follows_the_counter_clockwise_helix_in_current() {
    let tr = run(Case {
        clockwise: false,
        current: [0.3, 0.0, 0.0],
        ..Case::default()
    });
    assert!(Trace::max_after(&tr.l_n, &tr.t, 100.0) < 0.2);
    assert!(Trace::max_after(&tr.l_b, &tr.t, 100.0) < 0.2);
    assert!(
        tr.fins
            .iter()
            .all(|f| f[0].abs() <= marine::remus::DELTA_MAX && f[1].abs() <= marine::remus::DELTA_MAX)
    );
}

#[test]
fn adaptation_removes_the_error_of_an_unknown_disturbance() {
    let dist = [0.0, 0.0, 0.0, 0.0, 0.3, 0.3];
    let adaptive = run(Case {
        tau_d: dist,
        ..Case::default()
    });
    let frozen = run(Case {
        tau_d: dist,
        mu_scale: 0.0,
        ..Case::default()
    });
    let rms = |tr: &Trace| Trace::rms_after(&tr.l_n, &tr.t, 100.0) + Trace::rms_after(&tr.l_b, &tr.t, 100.0);
    assert!(rms(&adaptive) < 0.01, "{}", rms(&adaptive));
    assert!(
        rms(&frozen) > 50.0 * rms(&adaptive),
        "{} vs {}",
        rms(&frozen),
        rms(&adaptive)
    );
    // weights bounded in both
    for tr in [&adaptive, &frozen] {
        assert!(
            tr.w_norm
                .iter()
                .flatten()
                .all(|w| w.is_finite() && *w <= 4.0 * 5.0 + 1e-9)
        );
    }
}

#[test]
fn state_save_and_load_cover_the_weights() {
    let mut c = Local::<NnPath3d>::new(|s| {
        s.set_vec3(vr::P, [0.0, 1.0, 0.5]);
    })
    .unwrap();
    for _ in 0..20 {
        c.step(0.05).unwrap();
    }
    let mut w = StateWriter::new();
    c.model.save(&mut w);
    let bytes = w.into_bytes();
    let mut first = Vec::new();
    for _ in 0..20 {
        c.step(0.05).unwrap();
        first.push((c.real(vr::DELTA_S_CMD), c.real(vr::W_F_NORM), c.real(vr::N_CMD)));
    }
    assert!(first[19].1 > 0.0, "the weights moved");
    c.model.load(&mut StateReader::new(&bytes)).unwrap();
    for f in &first {
        c.step(0.05).unwrap();
        assert_eq!((c.real(vr::DELTA_S_CMD), c.real(vr::W_F_NORM), c.real(vr::N_CMD)), *f);
    }
}

#[test]
fn invalid_parameters_are_errors() {
    assert!(Local::<NnPath3d>::new(|s| s.real[vr::DELTA as usize] = 0.0).is_err());
    assert!(Local::<NnPath3d>::new(|s| s.real[vr::G_MIN as usize] = 10.0).is_err());
    assert!(Local::<NnPath3d>::new(|s| s.real[vr::G0 as usize + 1] = 100.0).is_err());
    assert!(Local::<NnPath3d>::new(|s| s.integer[vr::RBF_NODES as usize] = 0).is_err());
}

#[test]
fn nominal_fin_effectiveness_matches_the_plant_data() {
    // -x_fin rho A CL U^2 / M_jj with the REMUS 100 numbers: 0.8 * 1026 * 0.00665 * CL * 2.25 / M
    let m = marine::remus::vehicle().m_total;
    let g = nominal_g(1.5);
    assert!((g[0] - 0.8 * 1026.0 * 0.00665 * 0.7 * 2.25 / m[(4, 4)]).abs() < 1e-12);
    assert!((g[1] - 0.8 * 1026.0 * 0.00665 * 0.5 * 2.25 / m[(5, 5)]).abs() < 1e-12);
}
