//! The law against closed forms (planar pendulum, flatness feedforward), its analytic
//! derivatives against finite differences, the model interface, and closed loops with the
//! `tailsitter` plant (in process).

use super::*;
use law::{Params, Reference, State, actuation, attitude, control};
use nalgebra::Matrix3;
use plant_physics::linalg::rows;
use plant_physics::{RigidBody, RigidBodyState, Wrench, elliptic, so3};

use fmu_export::local::{ClosedLoop, Local};
use fmu_export::{StateReader, StateWriter};

type Ctrl = Local<TailsitterGeometric>;

// ---------------------------------------------------------------------------------------
// helpers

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

/// The default parameters of the FMU as law parameters.
fn params() -> Params {
    let s = fmu_export::Table::new(vars::table()).unwrap().start_store();
    Config::from_store(&s).unwrap().params
}

/// Gerono lemniscate `x = A sin(w t), y = A/2 sin(2 w t)` at altitude `z0` (NED), with its
/// derivatives 0..=4.
fn lemniscate(a: f64, w: f64, z0: f64, t: f64) -> [Vector3<f64>; 5] {
    let (s1, c1) = (w * t).sin_cos();
    let (s2, c2) = (2.0 * w * t).sin_cos();
    let w2 = 2.0 * w;
    let x = [
        a * s1,
        a * w * c1,
        -a * w * w * s1,
        -a * w.powi(3) * c1,
        a * w.powi(4) * s1,
    ];
    let b = a / 2.0;
    let y = [
        b * s2,
        b * w2 * c2,
        -b * w2 * w2 * s2,
        -b * w2.powi(3) * c2,
        b * w2.powi(4) * s2,
    ];
    std::array::from_fn(|k| Vector3::new(x[k], y[k], if k == 0 { z0 } else { 0.0 }))
}

/// The rotation with -R e3 = q whose b1 is as close as possible to e1 (any will do).
fn rotation_with_axis(q: &Vector3<f64>) -> Matrix3<f64> {
    let b3 = -q;
    let b2 = b3.cross(&Vector3::x()).normalize();
    let b1 = b2.cross(&b3);
    Matrix3::from_columns(&[b1, b2, b3])
}

/// 8th-order central difference weights for the first derivative (offsets 1..=4).
const FD8: [f64; 4] = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];

fn fd8(f: impl Fn(f64) -> Vector3<f64>, t: f64, h: f64) -> Vector3<f64> {
    let mut acc = Vector3::zeros();
    for (k, c) in FD8.iter().enumerate() {
        let o = (k + 1) as f64 * h;
        acc += (f(t + o) - f(t - o)) * *c;
    }
    acc / h
}

/// The wrench the tail-sitter plant applies for the command (f, tau), no limits (seed 000 eq. 1).
fn wrench(k: &Params, r: &Matrix3<f64>, f: &Vector3<f64>, tau: f64) -> Wrench {
    Wrench {
        force_world: Vector3::new(0.0, 0.0, k.m * k.g) + r * f,
        torque_body: Vector3::new(-f.y, f.x, 0.0) * k.r + Vector3::new(0.0, 0.0, tau),
    }
}

/// The continuous-time closed loop (the law evaluated at every integrator stage) from `x`
/// at time `t` for `n` steps of `dt`, with the reference `refr(t)`.
fn flow(k: &Params, x: RigidBodyState, t: f64, dt: f64, n: usize, refr: &impl Fn(f64) -> Reference) -> RigidBodyState {
    let body = RigidBody::with_diagonal_inertia(k.m, k.j1, k.j1, k.j2).unwrap();
    let mut x = x;
    for i in 0..n {
        let t0 = t + i as f64 * dt;
        x = body.step(&x, dt, |off, st| {
            let out = control(k, &state_of(st), &refr(t0 + off));
            wrench(k, &st.r, &out.f, out.tau)
        });
    }
    x
}

fn state_of(x: &RigidBodyState) -> State {
    State {
        p: x.p,
        v: x.v,
        r: x.r,
        omega: x.omega,
    }
}

// ---------------------------------------------------------------------------------------
// the law at and near the reference

#[test]
fn hovering_on_target_gives_exactly_the_hover_thrust() {
    let k = params();
    let p = Vector3::new(1.0, -2.0, -3.0);
    let x = State {
        p,
        v: Vector3::zeros(),
        r: Matrix3::identity(),
        omega: Vector3::zeros(),
    };
    // reference_point = 1: y_d = p_d - l e3
    let out = control(&k, &x, &Reference::hover(p - Vector3::z() * k.huygens_distance()));
    assert_eq!(out.e_x, Vector3::zeros());
    assert_eq!(out.f, Vector3::new(0.0, 0.0, -k.m * k.g));
    assert_eq!(out.tau, 0.0);
    assert_eq!(out.psi, 0.0);
    assert_eq!(out.x_d, p);
    // through the model with its defaults
    let c = Ctrl::new(|s| {
        s.set_vec3(vr::P, p.into());
        s.set_vec3(vr::P_D, p.into());
    })
    .unwrap();
    assert_eq!(c.vec3(vr::F), [0.0, 0.0, -1.5 * 9.81]);
    assert_eq!(c.real(vr::TAU), 0.0);
    assert_eq!(c.real(vr::E_P_NORM), 0.0);
}

#[test]
fn zero_error_gives_the_flatness_feedforward() {
    // On the reference (y = y_d, y' = y_d', q = q_ff = f_d/|f_d|, Omega_12 from q_ff',
    // Omega3 = 0) the law must reduce to the feedforward: f^ = f_d, T = |f_d|,
    // U = Omega' with q_ff'' = Omega1' r2 - Omega2' r1 - |Omega|^2 q, tau = 0,
    // f3 = -(|f_d| + (J1/r)|Omega|^2). q_ff' and q_ff'' by finite differences of f_d(t).
    let k = params();
    let (a, w, z0) = (2.0, 1.6, -2.0);
    let l = k.huygens_distance();
    let q_ff = |t: f64| {
        let d = lemniscate(a, w, z0, t);
        (d[2] * k.m - Vector3::z() * (k.m * k.g)).normalize()
    };
    let h = 1e-3;
    let mut worst_u: f64 = 0.0;
    for i in 0..25 {
        let t = 0.173 * i as f64;
        let d = lemniscate(a, w, z0, t);
        let q = q_ff(t);
        let q1 = fd8(q_ff, t, h);
        let q2 = fd8(|s| fd8(q_ff, s, h), t, h);
        let r = rotation_with_axis(&q);
        let (r1, r2) = (r.column(0).into_owned(), r.column(1).into_owned());
        let omega = Vector3::new(r2.dot(&q1), -r1.dot(&q1), 0.0);
        let x = State {
            p: d[0] - q * l,
            v: d[1] - q1 * l,
            r,
            omega,
        };
        let out = control(&k, &x, &Reference { y: d });
        assert!(
            out.e_x.norm() < 1e-14 && out.e_v.norm() < 1e-9,
            "t {t}: {:?} {:?}",
            out.e_x,
            out.e_v
        );
        let f_d = d[2] * k.m - Vector3::z() * (k.m * k.g);
        assert!((out.f_hat[0] - f_d).norm() < 1e-8 * f_d.norm());
        assert!((out.t - f_d.norm()).abs() < 1e-8 * f_d.norm());
        assert!(out.psi < 1e-15 && out.e_q.norm() < 1e-8);
        assert!(
            out.e_omega[0].hypot(out.e_omega[1]) < 1e-8,
            "t {t}: e_Omega {:?}",
            out.e_omega
        );
        let u_ff = [r2.dot(&q2), -r1.dot(&q2)];
        let du = (out.u[0] - u_ff[0]).hypot(out.u[1] - u_ff[1]);
        worst_u = worst_u.max(du / (1.0 + u_ff[0].hypot(u_ff[1])));
        assert_eq!(out.tau, 0.0);
        let cj = k.j1 / k.r;
        let f_ff = Vector3::new(cj * u_ff[1], -cj * u_ff[0], -(f_d.norm() + cj * omega.norm_squared()));
        assert!(
            (out.f - f_ff).norm() < 1e-5 * (1.0 + f_ff.norm()),
            "t {t}: f {:?} vs {f_ff:?}",
            out.f
        );
        // x_d is the centre of mass of this state
        assert!((out.x_d - x.p).norm() < 1e-14);
    }
    assert!(worst_u < 1e-5, "U vs the feedforward: {worst_u:e}");
}

#[test]
fn analytic_derivatives_match_finite_differences_along_the_closed_loop() {
    // The continuous closed loop from a perturbed, tumbling start on the lemniscate: f^',
    // q_d' and Omega_d' (analytic) against 5-point central differences of f^, q_d and
    // Omega_d along the flow. Omega3 = 0 (the neglected coupling derivative vanishes there).
    let k = params();
    let (a, w, z0) = (2.0, 1.6, -2.0);
    let refr = |t: f64| Reference {
        y: lemniscate(a, w, z0, t),
    };
    let mut seed = 17u64;
    let mut worst = [0.0f64; 3];
    for _ in 0..12 {
        let t0 = 3.0 * rng(&mut seed);
        let axis = Vector3::new(sym(&mut seed, 1.0), sym(&mut seed, 1.0), 0.0);
        let x0 = RigidBodyState {
            p: lemniscate(a, w, z0, t0)[0]
                + Vector3::new(sym(&mut seed, 0.3), sym(&mut seed, 0.3), sym(&mut seed, 0.3)),
            v: Vector3::new(sym(&mut seed, 1.0), sym(&mut seed, 1.0), sym(&mut seed, 1.0)),
            r: so3::rotation_about_axis(&axis, sym(&mut seed, 0.6)),
            omega: Vector3::new(sym(&mut seed, 1.0), sym(&mut seed, 1.0), 0.0),
        };
        // 5-point differences converge as eps^4 (checked: the error drops 16-fold per halving
        // of eps); eps = 5e-4 keeps the truncation below the tolerances even where a
        // saturation's C^3 transition lies within the stencil
        let eps = 2.5e-4;
        let sub = 5;
        let mut xs = vec![x0];
        for i in 0..4 {
            let x = flow(&k, xs[i], t0 + i as f64 * eps, eps / sub as f64, sub, &refr);
            xs.push(x);
        }
        let outs: Vec<_> = xs
            .iter()
            .enumerate()
            .map(|(i, x)| control(&k, &state_of(x), &refr(t0 + i as f64 * eps)))
            .collect();
        let c5 = |f: &dyn Fn(&law::Output) -> Vector3<f64>| {
            (f(&outs[0]) - f(&outs[1]) * 8.0 + f(&outs[3]) * 8.0 - f(&outs[4])) / (12.0 * eps)
        };
        let mid = &outs[2];
        let checks: [(Vector3<f64>, Vector3<f64>); 3] = [
            (c5(&|o| o.f_hat[0]), mid.f_hat[1]),
            (c5(&|o| o.q_d[0]), mid.q_d[1]),
            (
                c5(&|o| Vector3::new(o.omega_d[0][0], o.omega_d[0][1], 0.0)),
                Vector3::new(mid.omega_d[1][0], mid.omega_d[1][1], 0.0),
            ),
        ];
        for (j, (fd, an)) in checks.iter().enumerate() {
            let e = (fd - an).norm() / (1.0 + an.norm());
            worst[j] = worst[j].max(e);
        }
        // and the second derivative of q_d against a difference of q_d'
        let fd2 = (outs[0].q_d[1] - outs[1].q_d[1] * 8.0 + outs[3].q_d[1] * 8.0 - outs[4].q_d[1]) / (12.0 * eps);
        let e = (fd2 - mid.q_d[2]).norm() / (1.0 + mid.q_d[2].norm());
        assert!(e < 1e-5, "q_d'' {:?} vs {fd2:?}", mid.q_d[2]);
    }
    assert!(
        worst.iter().all(|&e| e < 1e-6),
        "relative errors f^', q_d', Omega_d': {worst:?}"
    );
}

#[test]
fn saturations_bound_the_commanded_thrust_vector() {
    // Far from the reference and fast: |f^ - f_d|_inf <= b2, T in [T_min, T_max], q_d defined.
    let k = params();
    let mut seed = 23u64;
    for _ in 0..5000 {
        let axis = Vector3::new(sym(&mut seed, 1.0), sym(&mut seed, 1.0), sym(&mut seed, 1.0));
        let x = State {
            p: Vector3::new(sym(&mut seed, 50.0), sym(&mut seed, 50.0), sym(&mut seed, 50.0)),
            v: Vector3::new(sym(&mut seed, 20.0), sym(&mut seed, 20.0), sym(&mut seed, 20.0)),
            r: so3::rotation_about_axis(&axis, sym(&mut seed, 3.1)),
            omega: Vector3::new(sym(&mut seed, 5.0), sym(&mut seed, 5.0), sym(&mut seed, 5.0)),
        };
        let d = Reference {
            y: lemniscate(2.0, 1.6, -2.0, 10.0 * rng(&mut seed)),
        };
        let out = control(&k, &x, &d);
        assert!(
            (out.f_hat[0] - out.f_d).amax() <= k.sigma2.b * (1.0 + 1e-12),
            "{:?}",
            out.f_hat[0] - out.f_d
        );
        assert!(out.t >= k.h.lo && out.t <= k.h.hi);
        assert!(!out.degenerate && out.q_d[0].norm() > 0.999_999);
        assert!(out.f.iter().all(|v| v.is_finite()) && out.tau.is_finite());
    }
}

// ---------------------------------------------------------------------------------------
// the planar closed loop: a damped pendulum in the half angle

/// Planar closed loop of the attitude law with q_d = -e3 fixed: the body turns about
/// b1 = e1, theta = angle from q_d to q (R = Rx(theta)). Continuous (law at every stage).
fn planar_loop(k: &Params, theta0: f64, t_end: f64, dt: f64) -> Vec<(f64, f64)> {
    let body = RigidBody::with_diagonal_inertia(k.m, k.j1, k.j1, k.j2).unwrap();
    let q_d = [-Vector3::z(), Vector3::zeros(), Vector3::zeros()];
    let mut x = RigidBodyState::at_rest(Vector3::zeros(), so3::rotation_about_axis(&Vector3::x(), theta0));
    let n = (t_end / dt).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    let theta = |x: &RigidBodyState| {
        let q = -x.r.column(2).into_owned();
        q.y.atan2(-q.z)
    };
    out.push((0.0, theta(&x)));
    for i in 0..n {
        x = body.step(&x, dt, |_, st| {
            let a = attitude(k, &st.r, &st.omega, &q_d);
            let (f, tau) = actuation(k, &st.omega, &a.u, 10.0);
            Wrench {
                force_world: Vector3::zeros(),
                torque_body: Vector3::new(-f.y, f.x, 0.0) * k.r + Vector3::new(0.0, 0.0, tau),
            }
        });
        assert!(
            x.omega.y.abs() < 1e-12 && x.omega.z.abs() < 1e-12,
            "the motion stays planar"
        );
        out.push(((i + 1) as f64 * dt, theta(&x)));
    }
    out
}

/// RK4 of the half-angle pendulum phi'' + (k_Omega + k_q/2 cos phi) phi' + omega0^2 sin phi = 0.
fn pendulum(k: &Params, phi0: f64, t_end: f64, dt: f64) -> Vec<f64> {
    let w2 = 0.5 * (k.alpha + k.komega * k.kq);
    let rhs = |p: f64, v: f64| (v, -(k.komega + 0.5 * k.kq * p.cos()) * v - w2 * p.sin());
    let (mut p, mut v) = (phi0, 0.0);
    let n = (t_end / dt).round() as usize;
    let mut out = vec![2.0 * p];
    for _ in 0..n {
        let (a1, b1) = rhs(p, v);
        let (a2, b2) = rhs(p + 0.5 * dt * a1, v + 0.5 * dt * b1);
        let (a3, b3) = rhs(p + 0.5 * dt * a2, v + 0.5 * dt * b2);
        let (a4, b4) = rhs(p + dt * a3, v + dt * b3);
        p += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        v += dt / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4);
        out.push(2.0 * p);
    }
    out
}

#[test]
fn planar_closed_loop_is_the_damped_half_angle_pendulum() {
    let k = Params { delta: 0.0, ..params() };
    let theta0 = 150f64.to_radians();
    let dt = 1e-4;
    let sim = planar_loop(&k, theta0, 3.0, dt);
    let ode = pendulum(&k, 0.5 * theta0, 3.0, dt);
    let worst = sim
        .iter()
        .zip(&ode)
        .map(|((_, a), b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "closed loop vs pendulum ODE: {worst:e} rad");
    assert!(
        sim.last().unwrap().1.abs() < 1e-5,
        "converged to q_d: {}",
        sim.last().unwrap().1
    );
}

#[test]
fn planar_closed_loop_without_damping_is_the_exact_pendulum() {
    // k_q = k_Omega = 0: phi'' + (alpha/2) sin phi = 0, from rest at phi0:
    // sin(phi/2) = k sn(K(k^2) - omega0 t | k^2), k = sin(phi0/2), period 4 K/omega0.
    let k = Params {
        delta: 0.0,
        kq: 0.0,
        komega: 0.0,
        ..params()
    };
    let theta0 = 120f64.to_radians();
    let phi0 = 0.5 * theta0;
    let w0 = (0.5 * k.alpha).sqrt();
    let kk = (0.5 * phi0).sin();
    let m = kk * kk;
    let big_k = elliptic::ellip_k(m);
    let period = 4.0 * big_k / w0;
    let dt = 1e-4;
    let sim = planar_loop(&k, theta0, 2.0 * period, dt);
    let mut worst: f64 = 0.0;
    for (t, theta) in &sim {
        let (sn, _, _) = elliptic::sn_cn_dn(big_k - w0 * t, m);
        let exact = 4.0 * (kk * sn).asin();
        worst = worst.max((theta - exact).abs());
    }
    assert!(worst < 1e-8, "closed loop vs elliptic closed form: {worst:e} rad");
    // one period later it is back at the start (period 4K/omega0 = {period} s)
    let i = (period / dt).round() as usize;
    assert!((sim[i].1 - theta0).abs() < 1e-5, "{} vs {theta0}", sim[i].1);
}

/// The linear oscillator phi'' + 2 zeta w0 phi' + w0^2 phi = 0 from rest at phi0.
fn linear_oscillator(phi0: f64, w0: f64, zeta: f64, t: f64) -> f64 {
    if zeta < 1.0 {
        let wd = w0 * (1.0 - zeta * zeta).sqrt();
        phi0 * (-zeta * w0 * t).exp() * ((wd * t).cos() + zeta * w0 / wd * (wd * t).sin())
    } else {
        let r = w0 * (zeta * zeta - 1.0).sqrt();
        let (l1, l2) = (-zeta * w0 + r, -zeta * w0 - r);
        phi0 * (l2 * (l1 * t).exp() - l1 * (l2 * t).exp()) / (l2 - l1)
    }
}

#[test]
fn planar_closed_loop_small_angles_is_the_linear_damped_oscillator() {
    // the defaults (zeta slightly above 1) and an underdamped set
    for (kq, alpha, komega) in [(defaults::KQ, defaults::ALPHA, defaults::KOMEGA), (3.0, 50.0, 8.0)] {
        let k = Params {
            delta: 0.0,
            kq,
            alpha,
            komega,
            ..params()
        };
        let w0 = (0.5 * (k.alpha + k.komega * k.kq)).sqrt();
        let zeta = (k.komega + 0.5 * k.kq) / (2.0 * w0);
        let theta0 = 1e-3;
        let sim = planar_loop(&k, theta0, 1.5, 1e-4);
        let mut worst: f64 = 0.0;
        for (t, theta) in &sim {
            worst = worst.max((theta - 2.0 * linear_oscillator(0.5 * theta0, w0, zeta, *t)).abs());
        }
        assert!(
            worst < 1e-6 * theta0,
            "zeta {zeta}: closed loop vs linear oscillator: {worst:e} rad"
        );
    }
}

// ---------------------------------------------------------------------------------------
// mapping back to the thrust vector

#[test]
fn thrust_vector_realises_u_and_t_in_the_plant() {
    // One short step of the plant with the command: Omega_12' = U + d (d the gyroscopic
    // coupling, zero with cancel_gyro) and the pseudo-thrust along q is T (eq. 4).
    let mut seed = 31u64;
    for cancel in [false, true] {
        let k = Params {
            cancel_gyro: cancel,
            ..params()
        };
        for _ in 0..20 {
            let axis = Vector3::new(sym(&mut seed, 1.0), sym(&mut seed, 1.0), sym(&mut seed, 1.0));
            let x = RigidBodyState {
                p: Vector3::new(sym(&mut seed, 1.0), sym(&mut seed, 1.0), sym(&mut seed, 1.0)),
                v: Vector3::new(sym(&mut seed, 1.0), sym(&mut seed, 1.0), sym(&mut seed, 1.0)),
                r: so3::rotation_about_axis(&axis, sym(&mut seed, 1.0)),
                omega: Vector3::new(sym(&mut seed, 2.0), sym(&mut seed, 2.0), sym(&mut seed, 3.0)),
            };
            let out = control(&k, &state_of(&x), &Reference::hover(Vector3::zeros()));
            let body = RigidBody::with_diagonal_inertia(k.m, k.j1, k.j1, k.j2).unwrap();
            let wr = wrench(&k, &x.r, &out.f, out.tau);
            let dw = body.angular_acceleration(&x, &wr);
            let beta = (k.j1 - k.j2) / k.j1;
            let d = if cancel {
                [0.0, 0.0]
            } else {
                [beta * x.omega.y * x.omega.z, -beta * x.omega.x * x.omega.z]
            };
            assert!((dw.x - out.u[0] - d[0]).abs() < 1e-10 && (dw.y - out.u[1] - d[1]).abs() < 1e-10);
            assert!((dw.z - out.tau / k.j2).abs() < 1e-12);
            // eq. (4): m y'' = m g e3 + T q + alpha_y Omega3 R (Omega1, Omega2, 0), with y'' from the
            // rigid body: y'' = x'' + l q'', q'' = -R (Omega' x e3 + Omega x (Omega x e3))
            let acc = body.acceleration(&x, &wr);
            let e3 = Vector3::z();
            let q_dd = -(x.r * (dw.cross(&e3) + x.omega.cross(&x.omega.cross(&e3))));
            let y_dd = acc + q_dd * k.huygens_distance();
            let w = x.omega;
            let expect = e3 * k.g + (out.q * out.t + x.r * Vector3::new(w.x, w.y, 0.0) * (-k.j2 / k.r * w.z)) / k.m;
            assert!(
                (y_dd - expect).norm() < 1e-10 * (1.0 + expect.norm()),
                "{y_dd:?} vs {expect:?}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// the model interface

#[test]
fn declared_feedthrough_covers_every_dependency() {
    use fmu_export::model_description::Causality;
    let table = fmu_export::Table::new(vars::table()).unwrap();
    let mut seed = 41u64;
    let base = |s: &mut Store| {
        let r = so3::rotation_about_axis(&Vector3::new(0.3, -0.5, 0.2), 0.7);
        s.set_mat3(vr::R, rows(&r));
        s.set_vec3(vr::P, [0.2, -0.1, -1.8]);
        s.set_vec3(vr::V, [0.5, 0.3, -0.2]);
        s.set_vec3(vr::OMEGA, [0.4, -0.6, 0.8]);
        let d = lemniscate(2.0, 1.6, -2.0, 0.7);
        for (i, b) in [vr::P_D, vr::V_D, vr::A_D, vr::J_D, vr::S_D].into_iter().enumerate() {
            s.set_vec3(b, d[i].into());
        }
    };
    let c0 = Ctrl::new(base).unwrap();
    let inputs: Vec<_> = table
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .cloned()
        .collect();
    let outputs: Vec<_> = table
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.start.kind() == fmu_export::Kind::Real)
        .cloned()
        .collect();
    for inp in &inputs {
        let mut c = Ctrl::new(base).unwrap();
        c.store.real[inp.vr as usize] += 0.01 + 0.02 * rng(&mut seed);
        c.refresh();
        for out in &outputs {
            let changed = c.real(out.vr) != c0.real(out.vr);
            if changed {
                assert!(
                    out.depends_on.contains(&inp.name),
                    "output {} changes with input {} but does not declare it",
                    out.name,
                    inp.name
                );
            }
        }
    }
}

#[test]
fn bad_parameters_are_refused_with_their_name() {
    for (v, name) in [
        (vr::M, "m"),
        (vr::K1, "k1"),
        (vr::ALPHA, "alpha"),
        (vr::TOL, "tol"),
        (vr::A1, "sigma_1"),
    ] {
        let e = Ctrl::new(|s| s.real[v as usize] = -1.0).unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
    }
    let e = Ctrl::new(|s| s.real[vr::T_MIN as usize] = 40.0).unwrap_err();
    assert!(e.to_string().contains("thrust law H"), "{e}");
    let e = Ctrl::new(|s| s.integer[vr::REFERENCE_POINT as usize] = 2).unwrap_err();
    assert!(e.to_string().contains("reference_point"), "{e}");
}

#[test]
fn gain_conditions_are_reported_at_initialization() {
    let log = |c: &Ctrl| c.logger.recent.iter().cloned().collect::<Vec<_>>().join("\n");
    // hovering on target: eq. (22) and (23) hold, eq. (31) is reported
    let c = Ctrl::new(|s| s.set_vec3(vr::P_D, [0.0, 0.0, 0.0])).unwrap();
    let l = log(&c);
    assert!(
        l.contains("eq. (22) holds") && l.contains("eq. (23) holds") && l.contains("eq. (31)"),
        "{l}"
    );
    // upside down and spinning: eq. (22) violated
    let r = so3::rotation_about_axis(&Vector3::x(), 179f64.to_radians());
    let c = Ctrl::new(|s| {
        s.set_mat3(vr::R, rows(&r));
        s.set_vec3(vr::OMEGA, [3.0, 0.0, 0.0]);
    })
    .unwrap();
    assert!(log(&c).contains("eq. (22) violated"), "{}", log(&c));
    // b1 >= a2/2
    let c = Ctrl::new(|s| s.real[vr::B1 as usize] = 4.3).unwrap();
    assert!(log(&c).contains("eq. (23) violated"), "{}", log(&c));
}

// ---------------------------------------------------------------------------------------
// closed loops with the plant FMU model

/// Plant, reference and controller stepped together (Jacobi, as tern does by default).
type Loop<R> = ClosedLoop<tailsitter::Tailsitter, R, TailsitterGeometric>;

/// Least-squares slope of ln(e) over the samples (t, e).
fn log_slope(s: &[(f64, f64)]) -> f64 {
    let n = s.len() as f64;
    let (mt, ml) = s.iter().fold((0.0, 0.0), |(a, b), (t, e)| (a + t / n, b + e.ln() / n));
    let (num, den) = s.iter().fold((0.0, 0.0), |(a, b), (t, e)| {
        (a + (t - mt) * (e.ln() - ml), b + (t - mt) * (t - mt))
    });
    num / den
}

#[test]
fn closed_loop_recovers_from_near_inverted_with_exponential_position_convergence() {
    // Hover target 1.5 m north, 1 m west, 0.5 m above the start; the thrust axis starts
    // 172 degrees from q_d(0) (computed from the controller's own q_d at t = 0) with a spin of
    // 3 rad/s about the symmetry axis.
    use tailsitter::vr as pv;
    let target = [1.5, -1.0, -10.5];
    let probe = Ctrl::new(|s| {
        s.set_vec3(vr::P, [0.0, 0.0, -10.0]);
        s.set_vec3(vr::P_D, target);
    })
    .unwrap();
    let q_d0 = v3(probe.vec3(vr::AXIS_D));
    // R0 e3 = q_d0 tilted by 8 degrees, so that q(0) = -R0 e3 is 172 degrees from q_d0
    let tilt = so3::rotation_about_axis(&q_d0.cross(&Vector3::y()), 8f64.to_radians());
    let u = tilt * q_d0;
    let r0 = so3::rotation_about_axis(&Vector3::z().cross(&u), Vector3::z().dot(&u).acos());
    let mut l = Loop::<reference::Reference>::new(
        |s| {
            s.set_vec3(pv::P0, [0.0, 0.0, -10.0]);
            s.set_mat3(pv::R0, rows(&r0));
            s.set_vec3(pv::OMEGA0, [0.0, 0.0, 3.0]);
        },
        |s| {
            s.integer[reference::vr::TRAJECTORY as usize] = 0;
            s.set_vec3(reference::vr::P_SET, target);
        },
        |_| {},
    )
    .unwrap();
    assert_eq!(l.link_counts(), [3 + 3 + 9 + 3, 5 * 3, 3 + 1]);
    let psi0 = l.ctrl.real(vr::PSI);
    assert!(psi0 > 1.85, "starts near the antipode: Psi(0) = {psi0}");
    let log: Vec<_> = l.ctrl.logger.recent.iter().cloned().collect();
    assert!(log.iter().any(|m| m.contains("eq. (22) holds")), "{log:?}");
    let h = 1e-3;
    let mut psi_max: f64 = 0.0;
    let mut v_prev = l.ctrl.real(vr::V_LYAP);
    let mut v_rise: f64 = 0.0;
    let mut f_max: f64 = 0.0;
    let mut tail = Vec::new();
    let mut angle_clipped_after = None;
    let mut psi_clipped: f64 = 2.0;
    for _ in 0..10_000 {
        l.step(h).unwrap();
        let t = l.ctrl.time;
        psi_max = psi_max.max(l.ctrl.real(vr::PSI));
        let v = l.ctrl.real(vr::V_LYAP);
        v_rise = v_rise.max(v - v_prev);
        v_prev = v;
        f_max = f_max.max(v3(l.ctrl.vec3(vr::F)).norm());
        if l.plant.store.boolean[pv::SAT_ANGLE as usize] {
            angle_clipped_after = Some(t);
            psi_clipped = psi_clipped.min(l.ctrl.real(vr::PSI));
        }
        // sigma_1 saturates while the body climbs back (constant approach speed b1 k2/k1);
        // the linear region is entered after about 5 s, and the -3 1/s mode has died out by 7.5 s
        if t >= 7.5 {
            tail.push((t, l.ctrl.real(vr::E_P_NORM)));
        }
    }
    assert!(psi_max < 2.0, "Psi stays below 2 ({psi_max})");
    assert!(l.ctrl.real(vr::PSI) < 1e-10, "Psi -> 0: {}", l.ctrl.real(vr::PSI));
    assert!(
        l.plant.vec3(pv::OMEGA)[2].abs() < 1e-8,
        "Omega3 -> 0: {}",
        l.plant.vec3(pv::OMEGA)[2]
    );
    assert!(
        l.ctrl.real(vr::E_P_NORM) < 1e-3,
        "position converged: {}",
        l.ctrl.real(vr::E_P_NORM)
    );
    let rate = -log_slope(&tail);
    let k = params();
    let expect = (k.k1 / (k.m * k.k2)).min(k.k2);
    assert!(
        (rate - expect).abs() < 0.05 * expect,
        "fitted rate {rate} vs min(k2, k1/(m k2)) = {expect}"
    );
    assert!(f_max <= 36.8, "commanded |f| stays within the plant's f_max: {f_max}");
    // the attitude Lyapunov function decreases (up to the sampled-data error of the 1 ms hold)
    assert!(v_rise < 0.05, "V_att rose by {v_rise}");
    // the vane limit (45 degrees) is active only at the start, while the thrust axis is
    // turned more than about 120 degrees (Psi > 1.5) away from q_d and T = T_min
    if let Some(t) = angle_clipped_after {
        assert!(
            t < 0.15 && psi_clipped > 1.5,
            "vectoring angle clipped until {t} s, down to Psi = {psi_clipped}"
        );
    }
}

#[test]
fn closed_loop_tracks_a_fast_figure_eight_up_to_the_sampled_data_error() {
    // The figure_eight reference (4 m x 2 m, 4.5 m/s, 10.2 m/s2, two loops from hover to hover)
    // with the law's full feedforward: the only tracking error left is that of holding the
    // command over each communication step, so it halves with the step.
    let e = figure_eight::Eight {
        center: Vector3::new(0.0, 0.0, -2.0),
        a: 2.0,
        b: 1.0,
        c: 0.0,
        w: 1.6,
        loops: 2,
        t_ramp: 2.5,
        t_start: 0.0,
    }
    .new()
    .unwrap();
    let mut worst = Vec::new();
    for h in [1e-3, 5e-4] {
        // the figure_eight model's defaults are this figure
        let mut l = Loop::<figure_eight::FigureEight>::new(
            |s| s.set_vec3(tailsitter::vr::P0, [0.0, 0.0, -2.0]),
            |_| {},
            |_| {},
        )
        .unwrap();
        let mut w: f64 = 0.0;
        let n = ((e.t_end() + 0.5) / h).round() as usize;
        for _ in 0..n {
            w = w.max(l.ctrl.real(vr::E_Y_NORM)).max(l.ctrl.real(vr::E_P_NORM));
            l.step(h).unwrap();
        }
        worst.push(w);
    }
    assert!(worst[0] < 5e-4, "tracking error at a 1 ms step: {} m", worst[0]);
    let ratio = worst[0] / worst[1];
    assert!(
        (1.8..2.2).contains(&ratio),
        "error ratio for halving the step: {ratio} ({worst:?})"
    );
}

#[test]
fn serialized_state_restores_the_controller() {
    let mut a = Ctrl::new(|s| s.set_vec3(vr::P, [1.0, 2.0, 3.0])).unwrap();
    let mut w = StateWriter::new();
    a.model.save(&mut w);
    let bytes = w.into_bytes();
    let mut b = Ctrl::new(|_| {}).unwrap();
    b.store = a.store.clone();
    b.model.load(&mut StateReader::new(&bytes)).unwrap();
    a.refresh();
    b.refresh();
    assert_eq!(a.store, b.store);
}
