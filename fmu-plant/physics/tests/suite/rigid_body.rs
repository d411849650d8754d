//! Rigid-body dynamics and the RKMK4 integrator against exact solutions and invariants.

use crate::common::{Rng, max_abs_diff};
use plant_physics::elliptic::{ellip_k, sn_cn_dn};
use plant_physics::nalgebra::{Matrix3, Vector3};
use plant_physics::so3;
use plant_physics::{RigidBody, RigidBodyState, Wrench};

const G: f64 = 9.81;

/// Lee et al. (2010) quadrotor inertia [kg m^2] (REFERENCE.md).
fn lee_body() -> RigidBody {
    RigidBody::with_diagonal_inertia(4.34, 0.0820, 0.0845, 0.1377).unwrap()
}

fn torque_free(_: f64, _: &RigidBodyState) -> Wrench {
    Wrench::zero()
}

#[test]
fn construction_is_validated() {
    assert!(RigidBody::with_diagonal_inertia(0.0, 1.0, 1.0, 1.0).is_err());
    assert!(RigidBody::with_diagonal_inertia(-1.0, 1.0, 1.0, 1.0).is_err());
    assert!(RigidBody::with_diagonal_inertia(f64::NAN, 1.0, 1.0, 1.0).is_err());
    assert!(RigidBody::with_diagonal_inertia(1.0, 1.0, 0.0, 1.0).is_err());
    assert!(RigidBody::with_diagonal_inertia(1.0, 1.0, -1.0, 1.0).is_err());
    assert!(RigidBody::with_diagonal_inertia(1.0, 1.0, f64::INFINITY, 1.0).is_err());
    let mut asym = Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0));
    asym[(0, 1)] = 0.1;
    let e = RigidBody::new(1.0, asym).unwrap_err();
    assert!(e.contains("symmetric"), "{e}");
    // Symmetric but indefinite.
    let indefinite = Matrix3::new(1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    assert!(
        RigidBody::new(1.0, indefinite)
            .unwrap_err()
            .contains("positive definite")
    );
    // A full (rotated) tensor is accepted and its inverse is right.
    let r = so3::rotation_from_euler_zyx(0.3, -0.2, 1.1);
    let j = r * Matrix3::from_diagonal(&Vector3::new(0.02, 0.03, 0.04)) * r.transpose();
    let body = RigidBody::new(2.0, j).unwrap();
    assert!((body.inertia() * body.inertia_inv() - Matrix3::identity()).amax() < 1e-13);
    assert_eq!(body.mass(), 2.0);
}

#[test]
fn triangle_inequality_of_principal_moments() {
    let m = lee_body().principal_moments_physical().unwrap();
    assert_eq!(m, [0.0820, 0.0845, 0.1377]);
    // RotorS iris violates it (0.0347563 + 0.0458929 < 0.0977): advisory error.
    let iris = RigidBody::with_diagonal_inertia(1.5, 0.0347563, 0.0458929, 0.0977).unwrap();
    let e = iris.principal_moments_physical().unwrap_err();
    assert!(e.contains("triangle"), "{e}");
    // A thin plate (I1 + I2 = I3) is physical.
    let plate = RigidBody::with_diagonal_inertia(1.0, 1.0, 2.0, 3.0).unwrap();
    assert!(plate.principal_moments_physical().is_ok());
}

#[test]
fn hover_equilibrium_stays_put() {
    let body = RigidBody::with_diagonal_inertia(1.5, 0.0347563, 0.0458929, 0.0977).unwrap();
    let m = body.mass();
    let f = m * G;
    // Level hover, and hover while yawing at 0.5 rad/s from a yawed attitude (R e3 = e3).
    for (r0, omega) in [
        (Matrix3::identity(), Vector3::zeros()),
        (
            so3::rotation_about_axis(&Vector3::z(), 0.7),
            Vector3::new(0.0, 0.0, 0.5),
        ),
    ] {
        let p0 = Vector3::new(1.0, 2.0, -3.0);
        let mut s = RigidBodyState {
            p: p0,
            v: Vector3::zeros(),
            r: r0,
            omega,
        };
        let dt = 1e-3;
        for _ in 0..10_000 {
            s = body.step(&s, dt, |_, st| Wrench {
                force_world: Vector3::new(0.0, 0.0, m * G) - st.r * Vector3::new(0.0, 0.0, f),
                torque_body: Vector3::zeros(),
            });
        }
        assert!((s.p - p0).amax() < 1e-12, "{:?}", s.p - p0);
        assert!(s.v.amax() < 1e-12, "{:?}", s.v);
        assert!((s.omega - omega).amax() < 1e-15);
        // The yaw angle advanced by 0.5 * 10 s.
        let yaw = so3::euler_zyx_from_rotation(&s.r).z;
        let expected = (0.7 + 5.0_f64).sin().atan2((0.7 + 5.0_f64).cos());
        assert!((yaw - if omega.z > 0.0 { expected } else { 0.0 }).abs() < 1e-11);
    }
}

#[test]
fn free_fall_is_exact() {
    let body = lee_body();
    let m = body.mass();
    for v0 in [Vector3::zeros(), Vector3::new(3.0, -1.5, -12.0)] {
        let p0 = Vector3::new(10.0, -20.0, -100.0);
        let mut s = RigidBodyState {
            p: p0,
            v: v0,
            r: so3::rotation_from_euler_zyx(0.1, 0.2, 0.3),
            omega: Vector3::new(0.3, -0.2, 0.1),
        };
        let dt = 1e-3;
        let n = 10_000;
        for _ in 0..n {
            s = body.step(&s, dt, |_, _| Wrench::gravity(m, G));
        }
        let t = n as f64 * dt;
        let p = p0 + v0 * t + Vector3::new(0.0, 0.0, 0.5 * G * t * t);
        let v = v0 + Vector3::new(0.0, 0.0, G * t);
        assert!((s.p - p).norm() < 1e-12 * p.norm(), "{:?}", s.p - p);
        assert!((s.v - v).norm() < 1e-12 * v.norm(), "{:?}", s.v - v);
    }
}

#[test]
fn stage_times_and_quadratic_in_time_force_are_exact() {
    let body = RigidBody::with_diagonal_inertia(2.0, 1.0, 1.0, 1.0).unwrap();
    let mut times = [0.0; 4];
    let mut k = 0;
    let s0 = RigidBodyState::default();
    let _ = body.step(&s0, 0.01, |t, _| {
        times[k] = t;
        k += 1;
        Wrench::zero()
    });
    assert_eq!(k, 4);
    assert_eq!(times, [0.0, 0.005, 0.005, 0.01]);

    // F(t) = c0 + c1 t + c2 t^2 (absolute time): RK4 reproduces v and p exactly.
    let (c0, c1, c2) = (
        Vector3::new(1.0, -2.0, 3.0),
        Vector3::new(0.5, 0.25, -1.0),
        Vector3::new(-0.3, 0.2, 0.1),
    );
    let m = body.mass();
    let dt = 0.01;
    let mut s = s0;
    for n in 0..500 {
        let t0 = n as f64 * dt;
        s = body.step(&s, dt, |tau, _| {
            let t = t0 + tau;
            Wrench {
                force_world: c0 + c1 * t + c2 * (t * t),
                torque_body: Vector3::zeros(),
            }
        });
    }
    let t: f64 = 5.0;
    let v = (c0 * t + c1 * (t * t / 2.0) + c2 * (t.powi(3) / 3.0)) / m;
    let p = (c0 * (t * t / 2.0) + c1 * (t.powi(3) / 6.0) + c2 * (t.powi(4) / 12.0)) / m;
    assert!((s.v - v).norm() < 1e-13 * v.norm(), "{:?}", s.v - v);
    assert!((s.p - p).norm() < 1e-13 * p.norm(), "{:?}", s.p - p);
}

#[test]
fn derived_quantities() {
    let body = lee_body();
    let s = RigidBodyState {
        p: Vector3::zeros(),
        v: Vector3::new(1.0, 2.0, 2.0),
        r: so3::rotation_about_axis(&Vector3::x(), 0.5),
        omega: Vector3::new(1.0, 0.0, -2.0),
    };
    let e = body.energy(&s);
    assert!((e - (0.5 * 4.34 * 9.0 + 0.5 * (0.0820 + 4.0 * 0.1377))).abs() < 1e-14);
    let l = body.angular_momentum_world(&s);
    assert!((l - s.r * Vector3::new(0.0820, 0.0, -2.0 * 0.1377)).amax() < 1e-16);
    let w = Wrench {
        force_world: Vector3::new(0.0, 4.34, 4.34 * G),
        torque_body: Vector3::new(0.1, 0.0, 0.0),
    };
    assert!((body.acceleration(&s, &w) - Vector3::new(0.0, 1.0, G)).amax() < 1e-14);
    // Free fall: the accelerometer reads zero; at rest it reads -g along world Down.
    assert!(body.specific_force_body(&s, &Wrench::gravity(4.34, G), G).amax() < 1e-14);
    let at_rest = Wrench::zero();
    let f = body.specific_force_body(&s, &at_rest, G);
    assert!((s.r * f - Vector3::new(0.0, 0.0, -G)).amax() < 1e-14);
    // J omega' = tau - omega x J omega.
    let alpha = body.angular_acceleration(&s, &w);
    let j = body.inertia();
    let residual = j * alpha + s.omega.cross(&(j * s.omega)) - w.torque_body;
    assert!(residual.amax() < 1e-15);
}

/// ||R^T R - I|| stays at round-off level over 10^6 steps of a fast, asymmetric tumble.
#[test]
fn attitude_stays_orthonormal_over_a_million_steps() {
    let body = RigidBody::with_diagonal_inertia(1.5, 0.0347563, 0.0458929, 0.0977).unwrap();
    let mut s = RigidBodyState {
        p: Vector3::zeros(),
        v: Vector3::zeros(),
        r: so3::rotation_from_euler_zyx(0.4, -0.3, 2.0),
        omega: Vector3::new(4.0, -6.0, 3.0),
    };
    let e0 = body.energy(&s);
    let mut worst: f64 = 0.0;
    for i in 0..1_000_000 {
        s = body.step(&s, 1e-3, torque_free);
        if i % 1000 == 0 {
            worst = worst.max(so3::orthonormality_error(&s.r));
        }
    }
    worst = worst.max(so3::orthonormality_error(&s.r));
    println!("max ||R^T R - I||_F over 1e6 steps: {worst:.3e}");
    assert!(worst < 1e-12, "{worst:e}");
    so3::check_rotation(&s.r, 1e-12).unwrap();
    // Sanity: still the same motion (energy to RK4 accuracy over 1000 s of fast tumbling).
    let de = (body.energy(&s) - e0).abs() / e0;
    println!("relative energy drift over 1000 s at |omega| ~ 7.8 rad/s: {de:.3e}");
    assert!(de < 1e-6, "{de:e}");
}

/// Torque-free body with the Lee inertia: energy and the world angular-momentum vector.
#[test]
fn torque_free_conserves_energy_and_angular_momentum() {
    let body = lee_body();
    let mut s = RigidBodyState {
        p: Vector3::zeros(),
        v: Vector3::zeros(),
        r: so3::rotation_from_euler_zyx(0.2, 0.5, -1.0),
        omega: Vector3::new(0.9, -1.7, 1.3),
    };
    let e0 = body.energy(&s);
    let l0 = body.angular_momentum_world(&s);
    let (mut de, mut dl): (f64, f64) = (0.0, 0.0);
    for _ in 0..100_000 {
        s = body.step(&s, 1e-3, torque_free);
        de = de.max((body.energy(&s) - e0).abs() / e0);
        dl = dl.max((body.angular_momentum_world(&s) - l0).norm() / l0.norm());
    }
    println!("torque-free 100 s: max rel. energy error {de:.3e}, max rel. |L - L0| {dl:.3e}");
    assert!(de < 1e-9, "{de:e}");
    assert!(dl < 1e-9, "{dl:e}");
}

/// Closed-form torque-free motion for `I1 < I2 < I3` in the case `L^2 > 2 T I2`
/// (Landau-Lifshitz, Mechanics, section 37), checked against Euler's equations by the test
/// itself through the integrator:
///
/// ```text
/// omega1 = a1 cn(tau|m),  a1 = sqrt((2T I3 - L^2) / (I1 (I3 - I1)))
/// omega2 = a2 sn(tau|m),  a2 = sqrt((2T I3 - L^2) / (I2 (I3 - I2)))
/// omega3 = a3 dn(tau|m),  a3 = sqrt((L^2 - 2T I1) / (I3 (I3 - I1)))
/// tau = lambda t + tau0,  lambda = sqrt((I3 - I2)(L^2 - 2T I1) / (I1 I2 I3))
/// m = (I2 - I1)(2T I3 - L^2) / ((I3 - I2)(L^2 - 2T I1))
/// ```
///
/// (Derivation: with `d sn = cn dn`, `d cn = -sn dn`, `d dn = -m sn cn`, the three Euler
/// equations `I1 w1' = (I2 - I3) w2 w3` etc. reduce to `a2 lambda I2 = (I3 - I1) a1 a3`,
/// `a1 lambda I1 = (I3 - I2) a2 a3`, `a3 lambda m I3 = (I2 - I1) a1 a2`, which the expressions
/// satisfy; `2T` and `L^2` evaluate to the given invariants.) Starting at
/// `omega0 = (0, W, e)` with `e > 0` small (spin about the intermediate axis) gives
/// `L^2 - 2T I2 = I3 (I3 - I2) e^2 > 0`, `tau0 = K(m)`, `a2 = W`, `a3 sqrt(1-m) = e`, and
/// `omega2 = W sn(K + lambda t)` reverses sign every `2K/lambda`: the Dzhanibekov flip.
fn flip_exact(j: [f64; 3], w0: [f64; 3], t: f64) -> Vector3<f64> {
    let [i1, i2, i3] = j;
    let two_t = i1 * w0[0] * w0[0] + i2 * w0[1] * w0[1] + i3 * w0[2] * w0[2];
    let l2 = (i1 * w0[0]).powi(2) + (i2 * w0[1]).powi(2) + (i3 * w0[2]).powi(2);
    let m = (i2 - i1) * (two_t * i3 - l2) / ((i3 - i2) * (l2 - two_t * i1));
    let lambda = ((i3 - i2) * (l2 - two_t * i1) / (i1 * i2 * i3)).sqrt();
    let a1 = ((two_t * i3 - l2) / (i1 * (i3 - i1))).sqrt();
    let a2 = ((two_t * i3 - l2) / (i2 * (i3 - i2))).sqrt();
    let a3 = ((l2 - two_t * i1) / (i3 * (i3 - i1))).sqrt();
    let (sn, cn, dn) = sn_cn_dn(ellip_k(m) + lambda * t, m);
    Vector3::new(a1 * cn, a2 * sn, a3 * dn)
}

fn flip_max_error(dt: f64, t_end: f64) -> (f64, usize) {
    let j = [0.0820, 0.0845, 0.1377];
    let w0 = [0.0, 5.0, 0.1];
    let body = RigidBody::with_diagonal_inertia(1.0, j[0], j[1], j[2]).unwrap();
    let mut s = RigidBodyState {
        omega: Vector3::from(w0),
        ..RigidBodyState::default()
    };
    let e0 = flip_exact(j, w0, 0.0) - s.omega;
    assert!(e0.amax() < 1e-13, "{e0:?}");
    let n = (t_end / dt).round() as usize;
    let mut err: f64 = 0.0;
    let mut flips = 0;
    for k in 1..=n {
        let prev = s.omega.y;
        s = body.step(&s, dt, torque_free);
        if prev.signum() != s.omega.y.signum() {
            flips += 1;
        }
        err = err.max((s.omega - flip_exact(j, w0, k as f64 * dt)).amax());
    }
    (err, flips)
}

/// Tolerance: the error has two parts. (1) RK4 truncation, which the test measures at
/// `dt = 8e-3` and `16e-3` (where it dominates; the ratio must be ~2^4 = 16) and which
/// extrapolates to ~`e(8e-3)/4096 ~ 2e-13` at `dt = 1e-3`. (2) A round-off floor: the invariants drift
/// by ~1e-14..1e-13 relative over 1e5 steps, and this close to the separatrix (`m = 0.986`)
/// the flip phase is sensitive to them (`dK/dm ~ 1/(2(1-m)) ~ 35`), giving ~1e-11 rad/s.
/// The bound 1e-9 rad/s at `dt = 1e-3` is a 10-50x margin over both, while any wrong sign or
/// coefficient in the equations gives errors of order `|omega| = 5 rad/s`.
#[test]
fn intermediate_axis_flip_matches_jacobi_elliptic_solution() {
    // Lee inertia, omega0 = (0, 5, 0.1) rad/s: m = 0.98569, period 4K/lambda = 25.75 s.
    // 4 full periods = 8 flips of omega2 in 103 s.
    let t_end = 103.0;
    let (e1, flips) = flip_max_error(1e-3, t_end);
    let (e8, flips8) = flip_max_error(8e-3, t_end);
    let (e16, _) = flip_max_error(16e-3, t_end);
    println!(
        "flip: {flips} sign changes of omega2 in {t_end} s; max |omega - exact| [rad/s] = \
         {e1:.3e} (dt 1e-3), {e8:.3e} (dt 8e-3), {e16:.3e} (dt 16e-3), ratio e16/e8 {:.2}",
        e16 / e8
    );
    assert_eq!(flips, 8);
    assert_eq!(flips8, 8);
    assert!(e16 / e8 > 13.0 && e16 / e8 < 19.0, "ratio {}", e16 / e8);
    assert!(e8 < 2e-9, "{e8:e}");
    assert!(e1 < 1e-9, "{e1:e}");
}

/// Fourth-order convergence of the coupled system (attitude-dependent torque: a body pulled by
/// a world-fixed force applied off the centre of mass).
#[test]
fn rkmk4_converges_at_fourth_order() {
    let body = RigidBody::with_diagonal_inertia(1.2, 0.02, 0.035, 0.05).unwrap();
    let lever = Vector3::new(0.05, -0.02, 0.1);
    let force = Vector3::new(1.0, -0.5, 12.0);
    let wrench = |t: f64| {
        move |tau: f64, st: &RigidBodyState| Wrench {
            force_world: force * (1.0 + 0.3 * (t + tau).sin()),
            torque_body: lever.cross(&(st.r.transpose() * force)),
        }
    };
    let run = |dt: f64| {
        let mut s = RigidBodyState {
            p: Vector3::zeros(),
            v: Vector3::new(0.5, 0.0, -1.0),
            r: so3::rotation_from_euler_zyx(0.3, -0.4, 0.2),
            omega: Vector3::new(2.0, -1.0, 3.0),
        };
        let n = (2.0 / dt).round() as usize;
        for k in 0..n {
            s = body.step(&s, dt, wrench(k as f64 * dt));
        }
        s
    };
    let reference = run(1.0 / 5120.0);
    let err = |s: &RigidBodyState| {
        let dr = so3::log(&(reference.r.transpose() * s.r)).norm();
        dr.max((s.omega - reference.omega).norm())
            .max((s.p - reference.p).norm())
            .max((s.v - reference.v).norm())
    };
    let errors: Vec<f64> = [0.02, 0.01, 0.005].iter().map(|&dt| err(&run(dt))).collect();
    println!("RKMK4 errors at dt = 0.02, 0.01, 0.005: {errors:?}");
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!(ratio > 13.0 && ratio < 19.0, "ratio {ratio}, {errors:?}");
    }
}

#[test]
fn step_handles_random_states_and_keeps_them_finite() {
    let body = lee_body();
    let mut rng = Rng::new(11);
    for _ in 0..200 {
        let s = RigidBodyState {
            p: rng.unit_vector() * 10.0,
            v: rng.unit_vector() * 5.0,
            r: rng.rotation(),
            omega: rng.unit_vector() * rng.uniform(0.0, 50.0),
        };
        let n = body.step(&s, 1e-3, torque_free);
        assert!(so3::orthonormality_error(&n.r) < 1e-14);
        assert!((body.energy(&n) - body.energy(&s)).abs() < 1e-9 * body.energy(&s));
        // dt = 0 is the identity map.
        let z = body.step(&s, 0.0, torque_free);
        assert!((z.p - s.p).amax() == 0.0 && max_abs_diff(&z.r, &s.r) < 1e-15);
    }
}
