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

fn reference_of(f: &Flat) -> Reference {
    Reference {
        x: std::array::from_fn(|k| f.p(k)),
        b1d: f.b1d(),
    }
}

fn helix(t: f64) -> Reference {
    reference_of(&trajectory::seed001_helix(t, 0.0))
}

type Loop = ClosedLoop<multirotor::Multirotor, reference::Reference, FiniteTime>;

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

// ---------------------------------------------------------------------------------------
// helpers of the law tests

/// 8th-order central difference weights for the first derivative (offsets 1..=4).
const FD8: [f64; 4] = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];

fn fd8<T>(plus: &[T], minus: &[T], h: f64) -> T
where
    T: Copy + std::ops::Sub<Output = T> + std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
{
    let mut acc = (plus[0] - minus[0]) * FD8[0];
    for k in 1..4 {
        acc = acc + (plus[k] - minus[k]) * FD8[k];
    }
    acc * (1.0 / h)
}

fn fd8_of<T>(f: impl Fn(f64) -> T, h: f64) -> T
where
    T: Copy + std::ops::Sub<Output = T> + std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
{
    let plus: Vec<T> = (1..=4).map(|j| f(j as f64 * h)).collect();
    let minus: Vec<T> = (1..=4).map(|j| f(-(j as f64) * h)).collect();
    fd8(&plus, &minus, h)
}

fn close(a: Vector3<f64>, b: Vector3<f64>, tol: f64, what: &str) {
    assert!((a - b).norm() <= tol * b.norm().max(1.0), "{what}: {a:?} vs {b:?}");
}

fn with_heading(h: law::Heading) -> Params {
    Params {
        heading: h,
        ..Params::seed001()
    }
}

/// The state on the reference: b = b_d, v = v_d, R = R_d, Omega = Omega_d (a fixed point:
/// R_d depends on R only through the thrust in u', Omega_d on Omega not at all).
fn on_track(k: &Params, d: &Reference) -> RigidBodyState {
    let mut x = RigidBodyState {
        p: d.x[0],
        v: d.x[1],
        r: Matrix3::identity(),
        omega: Vector3::zeros(),
    };
    for _ in 0..4 {
        let out = control(k, &x, d);
        x.r = out.r_d[0];
        x.omega = out.omega_d;
    }
    x
}

/// Eq. (7)-(8) written independently: R_d of the thrust direction u.
fn eq8_frame(u: Vector3<f64>) -> Matrix3<f64> {
    let r3 = u.normalize();
    let (a1, a2, a3) = (r3.x, r3.y, r3.z);
    let s_d = Vector3::new(a2 + a3, a3 - a1, -a1 - a2);
    let r2 = r3.cross(&s_d).normalize();
    Matrix3::from_columns(&[r2.cross(&r3), r2, r3])
}

fn generic_state(d: &Reference) -> RigidBodyState {
    RigidBodyState {
        p: d.x[0] + Vector3::new(0.1, -0.2, 0.3),
        v: d.x[1] + Vector3::new(-0.3, 0.5, 0.2),
        r: so3::exp(&Vector3::new(0.3, -0.4, 1.1)),
        omega: Vector3::new(0.4, -0.9, 1.3),
    }
}

// ---------------------------------------------------------------------------------------
// the law

#[test]
fn hover_with_the_reference_heading_is_exactly_m_g_and_zero_torque() {
    let k = with_heading(law::Heading::Reference);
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
    assert_eq!(out.r_d[0], Matrix3::identity());
    assert_eq!((out.omega_d, out.omega_d_dot), (Vector3::zeros(), Vector3::zeros()));
    assert_eq!((out.v_tr, out.v_rot, out.att_angle), (0.0, 0.0, 0.0));
    // through the model
    let mut c = Local::<FiniteTime>::new(|s| {
        s.integer[vr::HEADING as usize] = 1;
        s.set_vec3(vr::P, p.into());
    })
    .unwrap();
    c.store.set_vec3(vr::P_D, p.into());
    c.step(1e-3).unwrap();
    assert_eq!(c.get("f"), 4.34 * 9.81);
    assert_eq!(c.store.vec3(vr::TAU), [0.0; 3]);
    let w_hover = (4.34 * 9.81 / 4.0 / plant_physics::rotors::IRIS_ROTORS.k_f).sqrt();
    for i in 0..4 {
        assert!((c.store.real[vr::W_CMD as usize + i] - w_hover).abs() < 1e-9 * w_hover);
    }
}

#[test]
fn eq8_gives_a_transverse_vector_and_a_45_degree_heading_at_hover() {
    // s_d of eq. (8) is orthogonal to r3d and equals r3d x (1, -1, 1)
    for i in 0..20 {
        let a = so3::exp(&Vector3::new(0.3 * i as f64, -0.2 * i as f64, 0.1))
            .column(2)
            .into_owned();
        let s_d = Vector3::new(a.y + a.z, a.z - a.x, -a.x - a.y);
        assert!(s_d.dot(&a).abs() < 1e-15);
        close(s_d, a.cross(&Vector3::new(1.0, -1.0, 1.0)), 1e-15, "eq. 8");
    }
    let k = Params::seed001();
    let p = Vector3::new(0.0, 0.0, -1.0);
    let d = Reference::hover(p);
    let x0 = RigidBodyState {
        p,
        v: Vector3::zeros(),
        r: Matrix3::identity(),
        omega: Vector3::zeros(),
    };
    let r_d = control(&k, &x0, &d).r_d[0];
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let expected = Matrix3::new(s, -s, 0.0, s, s, 0.0, 0.0, 0.0, 1.0);
    assert!((r_d - expected).amax() < 1e-15, "{r_d}");
    assert!((r_d - eq8_frame(Vector3::z())).amax() < 1e-15);
    // with R = R_d the law is hover: f = m g, tau = 0 up to the rounding the non-Lipschitz
    // finite-time term amplifies (|Psi| ~ 1e-15 gives |Psi|^(2/p - 1) ~ 1e-9)
    let out = control(&k, &RigidBodyState { r: r_d, ..x0 }, &d);
    assert_eq!(out.f, k.m * k.g);
    assert!(out.tau.norm() < 1e-8 && out.att_angle < 1e-15, "{:?}", out.tau);
    // and from R = I the error is the 45 degree yaw
    let out = control(&k, &x0, &d);
    assert!((out.att_angle - std::f64::consts::FRAC_PI_4).abs() < 1e-14);
}

#[test]
fn on_the_helix_the_law_is_the_flatness_feedforward() {
    let k = Params::seed001();
    let e3 = Vector3::z();
    let mut worst: f64 = 0.0;
    for i in 0..30 {
        let t = 0.211 * i as f64;
        let d = helix(t);
        let x = on_track(&k, &d);
        let out = control(&k, &x, &d);
        // flatness thrust
        let f_flat = k.m * (e3 * k.g - d.x[2]).norm();
        assert!(
            (out.f - f_flat).abs() < 1e-12 * f_flat,
            "t = {t}: {} vs {f_flat}",
            out.f
        );
        close(out.u[0], e3 * k.g - d.x[2], 1e-14, "u");
        // R_d, Omega_d, Omega_d' against the independent eq. (7)-(8) frame of g e3 - a_d(t)
        let frame = |s: f64| eq8_frame(e3 * k.g - helix(t + s).x[2]);
        assert!((out.r_d[0] - frame(0.0)).amax() < 1e-14);
        let h = 1e-3;
        let w_fd = so3::vee(&(frame(0.0).transpose() * fd8_of(frame, h)));
        close(out.omega_d, w_fd, 1e-9, "Omega_d");
        let omega_of = |s: f64| so3::vee(&(frame(s).transpose() * fd8_of(|q| frame(s + q), h)));
        let dw_fd = fd8_of(omega_of, 5e-3);
        close(out.omega_d_dot, dw_fd, 1e-6, "Omega_d'");
        // flatness torque, up to the amplified rounding of the finite-time term
        let (w, dw) = (out.omega_d, out.omega_d_dot);
        let tau_flat = w.cross(&(k.j * w)) + k.j * dw;
        close(out.tau, tau_flat, 1e-7, "tau");
        assert!(out.att_angle < 1e-14 && out.v_tr == 0.0);
        worst = worst.max((out.tau - tau_flat).norm());
    }
    println!("seed 001 helix on track: worst |tau - tau_flat| = {worst:.2e} N m");
}

#[test]
fn s_k_is_the_gradient_of_the_morse_function_and_w_its_rate() {
    let kk = Vector3::new(0.9, 1.0, 1.1);
    let kmat = Matrix3::from_diagonal(&kk);
    let phi = |q: &Matrix3<f64>| (kmat * (Matrix3::identity() - q)).trace();
    for i in 0..15 {
        let q0 = so3::exp(&Vector3::new(0.5 * i as f64, -0.3, 0.2 * i as f64));
        let omega = Vector3::new(0.7, -1.1 + 0.1 * i as f64, 0.4);
        let s = law::s_k(&kk, &q0);
        close(
            s,
            so3::vee(&(kmat * q0 - q0.transpose() * kmat)),
            1e-14,
            "(KQ - Q^T K)^vee",
        );
        let q = |t: f64| q0 * so3::exp(&(omega * t));
        let dphi = fd8_of(|t| phi(&q(t)), 1e-3);
        assert!((dphi - omega.dot(&s)).abs() < 1e-10, "{dphi} vs {}", omega.dot(&s));
        let ds = fd8_of(|t| law::s_k(&kk, &q(t)), 1e-3);
        close(law::s_k_dot(&kk, &q0, &omega), ds, 1e-10, "s_K'");
    }
}

/// The closed loop with the law at every integrator stage (continuous-time feedback) on the
/// seed 001 setup, sampled every `h`.
fn continuous_run(k: &Params, h: f64, n: usize) -> Vec<(f64, RigidBodyState, law::Output)> {
    let body = plant_physics::RigidBody::new(k.m, k.j).unwrap();
    let mut s = plant_physics::RigidBodyState {
        p: Vector3::new(0.0, 0.35, 0.0),
        v: Vector3::zeros(),
        r: Matrix3::identity(),
        omega: Vector3::new(0.0, 0.0, 1.0),
    };
    let state = |s: &plant_physics::RigidBodyState| RigidBodyState {
        p: s.p,
        v: s.v,
        r: s.r,
        omega: s.omega,
    };
    let mut out = Vec::with_capacity(n + 1);
    for i in 0..=n {
        let t = i as f64 * h;
        out.push((t, state(&s), control(k, &state(&s), &helix(t))));
        s = body.step(&s, h, |dt, st| {
            let o = control(k, &state(st), &helix(t + dt));
            plant_physics::Wrench {
                force_world: Vector3::new(0.0, 0.0, k.m * k.g) - st.r.column(2) * o.f,
                torque_body: o.tau,
            }
        });
    }
    out
}

#[test]
fn omega_d_and_the_lyapunov_rates_match_finite_differences_in_a_transient() {
    let k = Params::seed001();
    let h = 2e-4;
    let run = continuous_run(&k, h, 5000);
    let beta = 1.0 - 1.0 / k.p_att;
    let (mut worst_w, mut worst_dw, mut worst_v): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut checked = 0;
    for i in (4..run.len() - 4).step_by(37) {
        let o = &run[i].2;
        if o.psi.norm() < 1e-3 {
            continue; // the finite-time term is not differentiable at Psi = 0
        }
        checked += 1;
        let rp: Vec<_> = (1..=4).map(|j| run[i + j].2.r_d[0]).collect();
        let rm: Vec<_> = (1..=4).map(|j| run[i - j].2.r_d[0]).collect();
        let w_fd = so3::vee(&(o.r_d[0].transpose() * fd8(&rp, &rm, h)));
        let wp: Vec<_> = (1..=4).map(|j| run[i + j].2.omega_d).collect();
        let wm: Vec<_> = (1..=4).map(|j| run[i - j].2.omega_d).collect();
        let dw_fd = fd8(&wp, &wm, h);
        let vp: Vec<_> = (1..=4).map(|j| run[i + j].2.v_rot).collect();
        let vm: Vec<_> = (1..=4).map(|j| run[i - j].2.v_rot).collect();
        let v_fd = fd8(&vp, &vm, h);
        // V_rot' = -k_p kappa s_K . z_K - (Psi^T L Psi)^(1/p)   (module docs, eq. 9 and 12)
        let v_dot = -k.kp * k.kappa * o.s_k.dot(&o.z_k) - o.psi.dot(&(k.l * o.psi)).powf(1.0 - beta);
        let t = run[i].0;
        let ew = (w_fd - o.omega_d).norm() / o.omega_d.norm().max(1.0);
        let edw = (dw_fd - o.omega_d_dot).norm() / o.omega_d_dot.norm().max(1.0);
        let ev = (v_fd - v_dot).abs() / v_dot.abs().max(1e-3);
        assert!(ew < 1e-6, "t = {t}: Omega_d {:?} vs {w_fd:?}", o.omega_d);
        assert!(edw < 1e-4, "t = {t}: Omega_d' {:?} vs {dw_fd:?}", o.omega_d_dot);
        assert!(ev < 1e-4, "t = {t}: V_rot' {v_fd} vs {v_dot}");
        worst_w = worst_w.max(ew);
        worst_dw = worst_dw.max(edw);
        worst_v = worst_v.max(ev);
    }
    assert!(checked > 50, "{checked}");
    println!(
        "continuous closed loop, first second: Omega_d, Omega_d', V_rot' vs finite differences, worst relative \
         {worst_w:.1e}, {worst_dw:.1e}, {worst_v:.1e} ({checked} instants)"
    );
}

/// Eq. (6) on its own (ideal attitude, v' = g e3 - u): `V_tr' = -k^2 b~ . z - k sigma^T P
/// sigma / (sigma^T P sigma + eps^2)^(1-1/p)` along the flow, and finite-time arrival.
#[test]
fn the_translational_law_decreases_v_tr_as_derived_and_arrives_in_finite_time() {
    let k = Params::seed001();
    let e3 = Vector3::z();
    let beta = 1.0 - 1.0 / k.p_tr;
    let u_of = |t: f64, p: Vector3<f64>, v: Vector3<f64>| {
        let x = RigidBodyState {
            p,
            v,
            r: Matrix3::identity(),
            omega: Vector3::zeros(),
        };
        control(&k, &x, &helix(t))
    };
    let h = 4e-4;
    let (mut p, mut v) = (Vector3::new(0.0, 0.35, 0.0), Vector3::zeros());
    let mut samples = Vec::new();
    for i in 0..10_000 {
        let t = i as f64 * h;
        samples.push(u_of(t, p, v));
        let acc = |t: f64, p: Vector3<f64>, v: Vector3<f64>| e3 * k.g - u_of(t, p, v).u[0];
        let k1 = (v, acc(t, p, v));
        let k2 = (
            v + k1.1 * (h / 2.0),
            acc(t + h / 2.0, p + k1.0 * (h / 2.0), v + k1.1 * (h / 2.0)),
        );
        let k3 = (
            v + k2.1 * (h / 2.0),
            acc(t + h / 2.0, p + k2.0 * (h / 2.0), v + k2.1 * (h / 2.0)),
        );
        let k4 = (v + k3.1 * h, acc(t + h, p + k3.0 * h, v + k3.1 * h));
        p += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0);
        v += (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0);
    }
    let mut worst: f64 = 0.0;
    for i in (4..samples.len() - 4).step_by(25) {
        let o = &samples[i];
        if o.e_b.norm() < 1e-2 {
            break;
        }
        let vp: Vec<_> = (1..=4).map(|j| samples[i + j].v_tr).collect();
        let vm: Vec<_> = (1..=4).map(|j| samples[i - j].v_tr).collect();
        let fd = fd8(&vp, &vm, h);
        let q = o.sigma.dot(&(k.pm * o.sigma));
        let rate = -k.k * k.k * o.e_b.dot(&o.z) - k.k * q / (q + k.eps_sigma * k.eps_sigma).powf(beta);
        assert!(
            (fd - rate).abs() < 1e-6 * rate.abs().max(1e-3),
            "t = {}: {fd} vs {rate}",
            i as f64 * h
        );
        worst = worst.max((fd - rate).abs());
    }
    // finite-time signature: the time per decade of V_tr shrinks (until the eps ball)
    let cross = |level: f64| samples.iter().position(|o| o.v_tr < level).map(|i| i as f64 * h);
    let times: Vec<f64> = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6]
        .iter()
        .map(|&l| cross(l).unwrap())
        .collect();
    let decades: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    println!(
        "eq. (6) with ideal attitude: |V_tr' - formula| <= {worst:.1e}; V_tr below 1e-2 .. 1e-6 at {times:.3?} s, \
         decade durations {decades:.3?} s; |b~(4 s)| = {:.2e} m",
        samples.last().unwrap().e_b.norm()
    );
    assert!(decades.windows(2).all(|w| w[1] < w[0]), "{decades:?}");
    assert!(samples.last().unwrap().e_b.norm() < 1e-8);
}

#[test]
fn mirrored_inputs_give_mirrored_outputs() {
    // With the reference heading (eq. 8 uses the fixed world vector (1, -1, 1), which the
    // mirror does not keep). Mirror about the x-z plane: S = diag(1, -1, 1); polar vectors
    // map by S, attitudes by S R S, body angular quantities by -S.
    let s = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
    let k = with_heading(law::Heading::Reference);
    let mut d = helix(0.7);
    d.b1d = reference_of(&trajectory::lee_helix(0.3)).b1d;
    let x = generic_state(&d);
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
    assert!((a.f - b.f).abs() < 1e-12 * a.f.abs());
    assert!((a.v_rot - b.v_rot).abs() < 1e-12 && (a.att_angle - b.att_angle).abs() < 1e-12);
    close(b.tau, -(s * a.tau), 1e-10, "tau");
    close(b.u[0], s * a.u[0], 1e-12, "u");
    close(b.omega_d, -(s * a.omega_d), 1e-11, "Omega_d");
    close(b.omega_d_dot, -(s * a.omega_d_dot), 1e-10, "Omega_d'");
    close(b.psi, -(s * a.psi), 1e-11, "Psi");
    close(b.s_k, -(s * a.s_k), 1e-12, "s_K");
    assert!((b.r_d[0] - s * a.r_d[0] * s).amax() < 1e-13);
    assert!(a.tau.norm() > 0.5, "a non-trivial case");
}

#[test]
fn degenerate_commands_stay_finite() {
    let k = Params::seed001();
    // free fall demanded: u = 0
    let mut d = Reference::hover(Vector3::zeros());
    d.x[2] = Vector3::new(0.0, 0.0, k.g);
    let x = RigidBodyState {
        p: Vector3::zeros(),
        v: Vector3::zeros(),
        r: so3::exp(&Vector3::new(0.2, 0.0, 0.0)),
        omega: Vector3::zeros(),
    };
    let out = control(&k, &x, &d);
    assert!(out.degenerate.force && out.f.abs() < 1e-12);
    // thrust direction along (1, -1, 1): eq. (8)'s s_d vanishes
    let mut d = Reference::hover(Vector3::zeros());
    d.x[2] = Vector3::z() * k.g - Vector3::new(1.0, -1.0, 1.0) * 3.0;
    let out = control(&k, &x, &d);
    assert!(out.degenerate.heading);
    // heading along the thrust axis (reference heading)
    let kr = with_heading(law::Heading::Reference);
    let mut d = Reference::hover(Vector3::zeros());
    d.b1d[0] = Vector3::z();
    let out = control(&kr, &x, &d);
    assert!(out.degenerate.heading);
    for out in [out, control(&k, &x, &Reference::hover(Vector3::zeros()))] {
        assert!(out.tau.iter().chain(out.omega_d_dot.iter()).all(|v| v.is_finite()));
        so3::check_rotation(&out.r_d[0], 1e-12).unwrap();
    }
    // zero regularisation at exactly zero error: the exact law's terms are set to 0
    let k0 = Params {
        eps_b: 0.0,
        eps_sigma: 0.0,
        eps_s: 0.0,
        ..with_heading(law::Heading::Reference)
    };
    let x0 = RigidBodyState {
        r: Matrix3::identity(),
        ..x
    };
    let out = control(&k0, &x0, &Reference::hover(Vector3::zeros()));
    assert_eq!((out.f, out.tau), (k.m * k.g, Vector3::zeros()));
}

// ---------------------------------------------------------------------------------------
// the model interface

fn set_generic_inputs(s: &mut Store) {
    let d = helix(0.4);
    for (k, base) in [vr::P_D, vr::V_D, vr::A_D, vr::J_D, vr::S_D].into_iter().enumerate() {
        s.set_vec3(base, d.x[k].into());
    }
    let b = reference_of(&trajectory::lee_helix(0.3)).b1d;
    for (k, base) in [vr::B1D, vr::B1D_DOT, vr::B1D_DDOT].into_iter().enumerate() {
        s.set_vec3(base, b[k].into());
    }
    s.set_vec3(vr::P, [0.1, 0.2, 0.3]);
    s.set_vec3(vr::V, [0.3, -0.1, 0.2]);
    s.set_mat3(vr::R, rows(&so3::exp(&Vector3::new(0.2, -0.3, 0.9))));
    s.set_vec3(vr::OMEGA, [0.5, -0.4, 2.0]);
}

#[test]
fn declared_feedthrough_covers_every_dependency() {
    for heading in [0, 1] {
        let mut c = Local::<FiniteTime>::new(|s| {
            s.integer[vr::HEADING as usize] = heading;
            set_generic_inputs(s);
        })
        .unwrap();
        for r in c.feedthrough_reactions() {
            let cut = r.name.starts_with("w_cmd") && r.value == 0.0;
            assert!(
                (r.inputs_moving_it > 0 || cut) && r.declares_any,
                "heading {heading}: output {}",
                r.name
            );
        }
    }
}

#[test]
fn w_cmd_realises_thrust_and_torque_through_the_allocation() {
    for frame in [0, 1, 2] {
        // the reference heading keeps the command small enough for positive rotor thrusts
        let mut c = Local::<FiniteTime>::new(|s| {
            s.integer[vr::FRAME as usize] = frame;
            s.integer[vr::HEADING as usize] = 1;
        })
        .unwrap();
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
        (Box::new(|s| s.real[vr::P_TR as usize] = 1.0), "p_tr"),
        (Box::new(|s| s.real[vr::P_TR as usize] = 2.0), "(1, 2)"),
        (Box::new(|s| s.real[vr::P_ATT as usize] = 2.3), "p_att"),
        (Box::new(|s| s.real[vr::P_ATT as usize] = 0.5), "attitude theorem"),
        (
            Box::new(|s| s.real[vr::PM as usize + 4] = -1.0),
            "P is not positive definite",
        ),
        (Box::new(|s| s.real[vr::PM as usize + 1] = 0.3), "P is not symmetric"),
        (Box::new(|s| s.real[vr::L as usize] = 0.0), "L is not positive definite"),
        (Box::new(|s| s.real[vr::K as usize] = 0.0), "gain k"),
        (Box::new(|s| s.real[vr::KAPPA as usize] = -2.0), "kappa"),
        (Box::new(|s| s.real[vr::KP as usize] = 0.0), "k_p"),
        (Box::new(|s| s.real[vr::KK as usize + 1] = 0.0), "K[2]"),
        (Box::new(|s| s.real[vr::EPS_B as usize] = -1e-3), "eps_b"),
        (Box::new(|s| s.real[vr::J as usize + 1] = 0.01), "J"),
        (Box::new(|s| s.real[vr::M as usize] = 0.0), "m"),
        (Box::new(|s| s.integer[vr::HEADING as usize] = 2), "heading"),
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
        let e = Local::<FiniteTime>::new(|s| set(s)).expect_err("refused");
        assert!(matches!(e, ModelError::Error(_)));
        assert!(e.to_string().contains(what), "{what}: {e}");
    }
    let mut c = Local::<FiniteTime>::new(|_| {}).unwrap();
    c.store.real[vr::P_TR as usize] = 2.5;
    let e = c.parameters_changed().unwrap_err();
    assert!(e.to_string().contains("(1, 2)"), "{e}");
}

#[test]
fn theorem_hypotheses_outside_the_refusals_are_warned() {
    let c = Local::<FiniteTime>::new(|_| {}).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Ok, "{:?}", c.logger.recent);
    assert!(c.logger.recent.iter().any(|m| m.contains("initial Lyapunov values")));
    // repeated K
    let c = Local::<FiniteTime>::new(|s| s.real[vr::KK as usize + 2] = 0.9).unwrap();
    assert_eq!(c.logger.worst, fmu_export::Status::Warning);
    c.assert_logged("Morse function");
    // eps = 0
    let c = Local::<FiniteTime>::new(|s| s.real[vr::EPS_S as usize] = 0.0).unwrap();
    c.assert_logged("eps_s = 0");
    // initial attitude at a critical point: R = rotation by pi about e1, R_d = I
    let c = Local::<FiniteTime>::new(|s| {
        s.integer[vr::HEADING as usize] = 1;
        s.set_mat3(
            vr::R,
            rows(&so3::rotation_about_axis(&Vector3::x(), std::f64::consts::PI)),
        );
    })
    .unwrap();
    c.assert_logged("critical point");
}

#[test]
fn serialized_state_restores_the_controller() {
    use fmu_export::{Instance, describe};
    let guid = describe::describe::<FiniteTime>().unwrap().guid;
    let mut inst = Instance::<FiniteTime>::new("c", &guid, None, Logger::new(None, false)).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization().unwrap();
    inst.set_integer(&[vr::FRAME], &[1]).unwrap();
    inst.exit_initialization().unwrap();
    inst.set_real(&[vr::P, vr::OMEGA + 2], &[0.3, 0.5]).unwrap();
    inst.do_step(0.0, 0.01).unwrap();
    let bytes = inst.serialize(&inst.snapshot());
    let vrs: Vec<u32> = (vr::F..=vr::F_DOT).collect();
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
// closed loop at 1 kHz on the seed 001 setup

/// First times at which `x` drops below each level.
fn crossings(series: &[(f64, f64)], levels: &[f64]) -> Vec<f64> {
    levels
        .iter()
        .map(|&l| series.iter().find(|(_, x)| *x < l).map_or(f64::NAN, |(t, _)| *t))
        .collect()
}

#[test]
fn closed_loop_seed001_helix_converges_in_finite_time() {
    let h = 1e-3;
    let mut l = seed001_loop(|_| {});
    assert_eq!(
        l.ctrl.logger.worst,
        fmu_export::Status::Ok,
        "{:?}",
        l.ctrl.logger.recent
    );
    let att0 = l.ctrl.get("att_err");
    let mut att = Vec::new();
    let mut vrot = Vec::new();
    let mut eb = Vec::new();
    let mut max_tau_late: f64 = 0.0;
    let mut max_late = [0.0f64; 3];
    for i in 0..10_000 {
        let t = i as f64 * h;
        l.step(h).unwrap();
        let tn = t + h;
        att.push((tn, l.ctrl.get("att_err")));
        vrot.push((tn, l.ctrl.get("V_rot")));
        eb.push((tn, l.ctrl.get("e_b_norm")));
        if tn >= 3.0 {
            max_late[0] = max_late[0].max(l.ctrl.get("e_b_norm"));
            max_late[1] = max_late[1].max(l.ctrl.get("att_err"));
            max_late[2] = max_late[2].max(l.ctrl.get("e_Omega_norm"));
            max_tau_late = max_tau_late.max(v3(l.ctrl.store.vec3(vr::TAU)).norm());
        }
    }
    let att_levels = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6];
    let t_att = crossings(&att, &att_levels);
    let t_vrot = crossings(&vrot, &[1e-2, 1e-4, 1e-6, 1e-8, 1e-10]);
    let t_eb = crossings(&eb, &[1e-2, 1e-3, 1e-4, 1e-5, 1e-6]);
    let last_above = |s: &[(f64, f64)], level: f64| s.iter().rev().find(|(_, x)| *x >= level).map_or(0.0, |(t, _)| *t);
    let settle_att = last_above(&att, 1e-4);
    let settle_eb = last_above(&eb, 1e-4);
    println!(
        "seed 001 helix, finite_time at 1 kHz: attitude error {att0:.4} rad at t = 0 (45 deg heading of eq. 8 and the \
         tilt); att_err below 1e-1 .. 1e-6 rad first at {t_att:.3?} s, below 1e-4 for good from {settle_att:.3} s; \
         V_rot below 1e-2 .. 1e-10 at {t_vrot:.3?} s; |b~| below 1e-2 .. 1e-6 m at {t_eb:.3?} s, below 1e-4 for good \
         from {settle_eb:.3} s; on [3, 10] s: max |b~| {:.2e} m, max att_err {:.2e} rad, max |omega| {:.2e} rad/s, \
         max |tau| {max_tau_late:.3} N m",
        max_late[0], max_late[1], max_late[2]
    );
    // finite time: each further decade of V_rot is reached faster than the previous one
    let dv: Vec<f64> = t_vrot.windows(2).map(|w| w[1] - w[0]).collect();
    assert!(
        dv.iter().all(|d| d.is_finite()) && dv.windows(2).all(|w| w[1] <= w[0] + 2e-3),
        "{dv:?}"
    );
    assert!(settle_att < 1.5 && settle_eb < 3.0, "{settle_att} {settle_eb}");
    assert!(
        max_late[0] < 1e-5 && max_late[1] < 1e-6 && max_late[2] < 1e-4,
        "{max_late:?}"
    );
    // the 1 kHz hold leaves a small chatter of the non-Lipschitz terms, not a bang-bang torque
    assert!(max_tau_late < 0.1, "{max_tau_late}");
}

/// The reading of eq. (9) (module docs): with `kappa (J Omega) x z_K` the remainder
/// `X = J Psi' + k_p s_K + L Psi/(Psi^T L Psi)^(1-1/p)` of the closed loop is orthogonal to
/// `Psi` at every state; the other reading `kappa J (Omega x z_K)` is not.
#[test]
fn the_reading_of_eq9_makes_the_gyroscopic_remainder_orthogonal_to_psi() {
    let k = Params::seed001();
    let mut worst: f64 = 0.0;
    let mut other: f64 = 0.0;
    for i in 0..20 {
        let d = helix(0.3 * i as f64);
        let mut x = generic_state(&d);
        x.omega = Vector3::new(0.3 * i as f64, -1.0, 0.5 - 0.1 * i as f64);
        x.r = so3::exp(&Vector3::new(0.1 * i as f64, 0.4, -0.3));
        let o = control(&k, &x, &d);
        let beta = 1.0 - 1.0 / k.p_att;
        let n = o.s_k.norm_squared() + k.eps_s * k.eps_s;
        let w = law::s_k_dot(&k.kk, &o.q, &o.omega_err);
        let z_k_dot = (w - o.s_k * (2.0 * beta * o.s_k.dot(&w) / n)) * n.powf(-beta);
        let a = o.q.transpose() * o.omega_d;
        // J Psi' with the plant J Omega' = J Omega x Omega + tau and d/dt(Q^T Omega_d) =
        // Q^T Omega_d' - omega x Q^T Omega_d
        let j_psi_dot = |tau: Vector3<f64>| {
            (k.j * x.omega).cross(&x.omega) + tau - k.j * (o.q.transpose() * o.omega_d_dot - o.omega_err.cross(&a))
                + k.j * z_k_dot * k.kappa
        };
        let rest = o.s_k * k.kp + law::ft_term(&k.l, &o.psi, k.p_att);
        let x_ours = j_psi_dot(o.tau) + rest;
        worst = worst.max(o.psi.dot(&x_ours).abs() / (o.psi.norm() * x_ours.norm()).max(1e-300));
        let tau_other = o.tau - (k.j * x.omega).cross(&o.z_k) * k.kappa + k.j * x.omega.cross(&o.z_k) * k.kappa;
        let x_other = j_psi_dot(tau_other) + rest;
        other = other.max(o.psi.dot(&x_other).abs() / (o.psi.norm() * x_other.norm()));
    }
    println!("|Psi . X| / (|Psi| |X|): {worst:.1e} with the reading used, {other:.2} with the other reading");
    assert!(worst < 1e-12 && other > 1e-2, "{worst} {other}");
}
