//! Dynamics of the 6-DOF model integrated with RK4: energy, equilibria, the roll mode,
//! drift in a current, quaternion norm.

use marine::current::SplitMix64;
use marine::hydro::Damping;
use marine::nalgebra::{Matrix3, Vector3};
use marine::vehicle::RIGID_STATES;
use marine::{Vector6, Vehicle6, remus, rk4};
use plant_physics::{quat, so3};

type X = [f64; RIGID_STATES];

fn state(p: [f64; 3], q: [f64; 4], nu: Vector6) -> X {
    let mut x = [0.0; RIGID_STATES];
    x[0..3].copy_from_slice(&p);
    x[3..7].copy_from_slice(&q);
    x[7..13].copy_from_slice(nu.as_slice());
    x
}

fn parts(x: &X) -> (Vector3<f64>, [f64; 4], Vector6) {
    (
        Vector3::new(x[0], x[1], x[2]),
        [x[3], x[4], x[5], x[6]],
        Vector6::from_column_slice(&x[7..13]),
    )
}

/// One RK4 step under a constant NED current and force, quaternion renormalised after it.
fn step(v: &Vehicle6, x: &X, h: f64, v_c: &Vector3<f64>, tau: &Vector6) -> X {
    let zero = Vector3::zeros();
    let mut y = rk4::step(x, 0.0, h, |_, s| v.derivative(s, v_c, &zero, tau));
    let q = quat::normalize(&[y[3], y[4], y[5], y[6]]);
    y[3..7].copy_from_slice(&q);
    y
}

fn energy(v: &Vehicle6, x: &X) -> f64 {
    let (p, q, nu) = parts(x);
    v.kinetic_energy(&nu) + v.potential_energy(p.z, &so3::rotation_from_quat(&q))
}

fn uniform(r: &mut SplitMix64, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * (r.unit() - f64::EPSILON)
}

#[test]
fn unforced_energy_never_increases_with_damping_and_is_kept_without() {
    let mut rng = SplitMix64(21);
    for munk in [false, true] {
        let damped = remus::vehicle().with_munk_moment(munk);
        let v = &damped;
        let undamped = Vehicle6::new(
            v.m,
            v.r_g,
            v.r_b,
            remus::inertia_cg(),
            v.m_a,
            v.w,
            v.b,
            Damping::linear(Vector6::zeros()),
        )
        .unwrap()
        .with_munk_moment(munk);
        let h = 0.005;
        for case in 0..6 {
            let q = quat::from_euler_zyx(
                uniform(&mut rng, -0.8, 0.8),
                uniform(&mut rng, -0.8, 0.8),
                uniform(&mut rng, -3.0, 3.0),
            );
            let nu = Vector6::from_fn(|i, _| uniform(&mut rng, -1.0, 1.0) * if i < 3 { 1.5 } else { 0.8 });
            let x0 = state([0.0, 0.0, 5.0], q, nu);
            // damped: non-increasing at every step (to round-off), and decays substantially
            let mut x = x0;
            let e0 = energy(&damped, &x);
            let mut e_prev = e0;
            for _ in 0..(40.0 / h) as usize {
                x = step(&damped, &x, h, &Vector3::zeros(), &Vector6::zeros());
                let e = energy(&damped, &x);
                assert!(
                    e <= e_prev + 1e-10 * e0.abs().max(1.0),
                    "case {case}: energy rose from {e_prev} to {e}"
                );
                e_prev = e;
            }
            let min_u = -damped.w * 0.02; // potential at upright rest
            assert!(e_prev - min_u < 0.2 * (e0 - min_u), "case {case}: {e0} -> {e_prev}");
            // undamped: kept up to the RK4 truncation error, which falls as h^4
            let drift = |h: f64| {
                let mut x = x0;
                let e0 = energy(&undamped, &x);
                let mut worst: f64 = 0.0;
                for _ in 0..(20.0 / h).round() as usize {
                    x = step(&undamped, &x, h, &Vector3::zeros(), &Vector6::zeros());
                    worst = worst.max((energy(&undamped, &x) - e0).abs());
                    let qn = quat::norm(&[x[3], x[4], x[5], x[6]]);
                    assert!((qn - 1.0).abs() < 1e-15, "quaternion norm {qn}");
                }
                worst / e0.abs().max(1.0)
            };
            let (d1, d2) = (drift(h), drift(h / 2.0));
            assert!(
                d1 < 1e-6,
                "case {case}: relative energy drift {d1} over 20 s at h = {h} s"
            );
            assert!(
                d1 / d2 > 12.0,
                "case {case}: drift {d1} -> {d2} when halving h: not 4th order"
            );
        }
    }
}

#[test]
fn neutral_buoyancy_with_low_cg_is_an_equilibrium() {
    let v = remus::vehicle();
    assert_eq!(v.w, v.b);
    assert!(v.r_g.z > v.r_b.z, "CG below CB");
    let x0 = state([1.0, 2.0, 30.0], quat::from_euler_zyx(0.0, 0.0, 0.7), Vector6::zeros());
    let mut x = x0;
    for _ in 0..20_000 {
        x = step(&v, &x, 0.005, &Vector3::zeros(), &Vector6::zeros());
    }
    for i in 0..RIGID_STATES {
        assert!((x[i] - x0[i]).abs() < 1e-15, "state {i}: {} -> {}", x0[i], x[i]);
    }
}

#[test]
fn small_roll_decays_with_the_linearised_roll_mode() {
    // Linearised about rest: sway and roll couple through M_RB (-m z_g), states [v, p, phi]:
    // M2 [v', p']^T = -diag(d22, d44) [v, p]^T - [0, W z_g phi]^T, phi' = p.
    let v = remus::vehicle();
    let m2 = Matrix3::new(
        v.m_total[(1, 1)],
        v.m_total[(1, 3)],
        0.0,
        v.m_total[(3, 1)],
        v.m_total[(3, 3)],
        0.0,
        0.0,
        0.0,
        1.0,
    );
    let k = Matrix3::new(
        -v.damping.linear[1],
        0.0,
        0.0,
        0.0,
        -v.damping.linear[3],
        -v.w * v.r_g.z,
        0.0,
        0.0,
        0.0,
    );
    let mut a = m2.try_inverse().unwrap() * k;
    a[(2, 1)] = 1.0; // phi' = p
    let eig = a.complex_eigenvalues();
    let lam = eig.iter().find(|l| l.im > 0.0).expect("an oscillatory roll mode");
    let (sigma, omega) = (lam.re, lam.im);
    assert!(sigma < 0.0);
    // simulate from 1 degree of roll at rest
    let phi0 = 1f64.to_radians();
    let mut x = state([0.0; 3], quat::from_euler_zyx(phi0, 0.0, 0.0), Vector6::zeros());
    let h = 0.001;
    let mut roll = vec![phi0];
    for _ in 0..(6.0 / h) as usize {
        x = step(&v, &x, h, &Vector3::zeros(), &Vector6::zeros());
        roll.push(quat::euler_zyx(&[x[3], x[4], x[5], x[6]]).x);
    }
    // downward zero crossings (interpolated) give the damped period
    let mut cross = Vec::new();
    for k in 1..roll.len() {
        if roll[k - 1] > 0.0 && roll[k] <= 0.0 {
            cross.push(h * ((k - 1) as f64 + roll[k - 1] / (roll[k - 1] - roll[k])));
        }
    }
    assert!(cross.len() >= 3, "roll must oscillate: {cross:?}");
    let period = (cross[cross.len() - 1] - cross[0]) / (cross.len() - 1) as f64;
    let t_expect = 2.0 * std::f64::consts::PI / omega;
    assert!(
        (period / t_expect - 1.0).abs() < 0.005,
        "period {period} s, linearisation {t_expect} s"
    );
    // envelope: successive positive peaks decay by exp(sigma T)
    let peaks: Vec<f64> = (1..roll.len() - 1)
        .filter(|&k| roll[k] > roll[k - 1] && roll[k] >= roll[k + 1] && roll[k] > 0.0)
        .map(|k| roll[k])
        .collect();
    assert!(peaks.len() >= 2);
    let ratio = peaks[1] / peaks[0];
    let expect = (sigma * t_expect).exp();
    assert!(
        (ratio / expect - 1.0).abs() < 0.02,
        "peak ratio {ratio}, linearisation {expect}"
    );
    assert!(roll.last().unwrap().abs() < 0.05 * phi0);
}

#[test]
fn vehicle_at_rest_ends_up_drifting_with_a_constant_current() {
    // Fossen Property 10.1: for a constant NED current the relative-velocity energy
    // 1/2 nu_r^T M nu_r + U never increases (W = B), so nu_r -> 0: the vehicle drifts with
    // the current, whatever the Munk moment does to its heading on the way.
    let v = remus::vehicle();
    let v_c = Vector3::new(0.3 * 100f64.to_radians().cos(), 0.3 * 100f64.to_radians().sin(), 0.0);
    let mut x = state(
        [0.0; 3],
        quat::from_euler_zyx(0.0, 0.0, 30f64.to_radians()),
        Vector6::zeros(),
    );
    let h = 0.01;
    let e_rel = |x: &X| {
        let (p, q, nu) = parts(x);
        let r = so3::rotation_from_quat(&q);
        let vb = r.transpose() * v_c;
        let nu_r = nu - Vector6::new(vb.x, vb.y, vb.z, 0.0, 0.0, 0.0);
        v.kinetic_energy(&nu_r) + v.potential_energy(p.z, &r)
    };
    let mut prev = e_rel(&x);
    for _ in 0..(400.0 / h) as usize {
        x = step(&v, &x, h, &v_c, &Vector6::zeros());
        let e = e_rel(&x);
        assert!(e <= prev + 1e-12, "relative energy rose {prev} -> {e}");
        prev = e;
    }
    let (_, q, nu) = parts(&x);
    let v_world = so3::rotation_from_quat(&q) * Vector3::new(nu[0], nu[1], nu[2]);
    assert!((v_world - v_c).norm() < 1e-3, "{v_world} vs {v_c}");
}

#[test]
fn constant_force_in_the_body_gives_the_closed_form_surge() {
    // Zero CG offset decouples surge: (m + X_a) u' = X - d11 u - d_quad |u| u.
    let r = remus::vehicle();
    let d = Damping {
        linear: Vector6::new(4.0, 1.0, 1.0, 1.0, 1.0, 1.0),
        quadratic: Vector6::new(6.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        decay: Vector6::zeros(),
    };
    let v = Vehicle6::new(
        r.m,
        Vector3::zeros(),
        Vector3::zeros(),
        remus::inertia_cg(),
        r.m_a,
        r.w,
        r.b,
        d,
    )
    .unwrap();
    let x_force = 30.0;
    let u_ss = (-4.0 + (16.0f64 + 4.0 * 6.0 * x_force).sqrt()) / (2.0 * 6.0);
    let mut x = state([0.0; 3], quat::IDENTITY, Vector6::zeros());
    let tau = Vector6::new(x_force, 0.0, 0.0, 0.0, 0.0, 0.0);
    for _ in 0..10_000 {
        x = step(&v, &x, 0.01, &Vector3::zeros(), &tau);
    }
    assert!((x[7] - u_ss).abs() < 1e-10, "{} vs {u_ss}", x[7]);
    assert!(x[8..13].iter().all(|y| y.abs() < 1e-15));
}
