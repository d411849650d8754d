//! Tests of the arm dynamics. Every check compares the RNEA-based model against an independent
//! computation (the energy form, finite differences of the kinematics, a rigid body, the
//! parallel-axis theorem, conservation laws), so a wrong equation fails it.

use super::*;

/// SplitMix64 (as the crate's integration tests use): deterministic, no dependency.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64))
    }
    fn vec(&mut self, a: f64) -> Vector3<f64> {
        Vector3::new(self.uniform(-a, a), self.uniform(-a, a), self.uniform(-a, a))
    }
    fn unit(&mut self) -> Vector3<f64> {
        loop {
            let v = self.vec(1.0);
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
    fn rotation(&mut self) -> Matrix3<f64> {
        so3::exp(&(self.unit() * self.uniform(0.0, 3.1)))
    }
    /// Random symmetric PSD inertia `A A^T` of size `s` \[kg m^2\].
    fn inertia(&mut self, s: f64) -> Matrix3<f64> {
        let a = Matrix3::from_fn(|_, _| self.uniform(-1.0, 1.0));
        a * a.transpose() * s
    }
}

const G: f64 = 9.81;

fn e3() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, 1.0)
}

fn body(rng: &mut Rng) -> RigidBody {
    let j = Matrix3::from_diagonal(&Vector3::new(0.03, 0.04, 0.07)) + rng.inertia(0.002);
    RigidBody::new(1.5, j).unwrap()
}

/// A random arm of `n` joints; `massive`: link masses 0.2..0.8 kg, else all links massless.
fn arm(rng: &mut Rng, n: usize, massive: bool) -> ArmParams {
    let joints = (0..n)
        .map(|i| {
            let mut j = Joint::massless(
                rng.unit(),
                if i == 0 {
                    Vector3::new(0.02, -0.01, 0.1) + rng.vec(0.02)
                } else {
                    rng.vec(0.25)
                },
            );
            if massive {
                j.mass = rng.uniform(0.2, 0.8);
                j.com = rng.vec(0.15);
                j.inertia = rng.inertia(0.003);
            }
            j
        })
        .collect();
    ArmParams {
        joints,
        ee_offset: rng.vec(0.2),
    }
}

fn state(rng: &mut Rng) -> UamState {
    UamState {
        base: RigidBodyState {
            p: rng.vec(5.0),
            v: rng.vec(2.0),
            r: rng.rotation(),
            omega: rng.vec(1.5),
        },
        q: rng.vec(3.0),
        qd: rng.vec(2.0),
    }
}

fn uam(rng: &mut Rng, n: usize, massive: bool) -> Uam {
    let b = body(rng);
    Uam::new(b, &arm(rng, n, massive)).unwrap()
}

fn with_nu(s: &UamState, nu: &VecNu) -> UamState {
    UamState {
        base: RigidBodyState {
            v: nu.fixed_rows::<3>(0).into_owned(),
            omega: nu.fixed_rows::<3>(3).into_owned(),
            ..s.base
        },
        qd: nu.fixed_rows::<3>(6).into_owned(),
        ..*s
    }
}

/// The configuration moved along the velocity for time `t`: `p + t v`, `R exp(t omega)`,
/// `q + t q'` (a curve with the state's velocity at `t = 0`).
fn moved(s: &UamState, t: f64) -> UamState {
    UamState {
        base: RigidBodyState {
            p: s.base.p + s.base.v * t,
            r: s.base.r * so3::exp(&(s.base.omega * t)),
            ..s.base
        },
        q: s.q + s.qd * t,
        ..*s
    }
}

#[test]
fn arm_validation_rejects_bad_parameters() {
    let mut rng = Rng(1);
    let good = arm(&mut rng, 2, true);
    assert!(good.validate().is_ok());
    let check = |f: &dyn Fn(&mut ArmParams), word: &str| {
        let mut a = good.clone();
        f(&mut a);
        let e = a.validate().unwrap_err();
        assert!(e.contains(word), "{e:?} lacks {word:?}");
        assert!(Uam::new(body(&mut Rng(2)), &a).is_err());
    };
    check(&|a| a.joints.clear(), "1 to 3 joints");
    check(&|a| a.joints = vec![a.joints[0]; 4], "1 to 3 joints");
    check(&|a| a.joints[1].axis *= 1.001, "not unit");
    check(&|a| a.joints[0].mass = -0.1, "negative link mass");
    check(&|a| a.joints[1].inertia[(0, 1)] += 1e-3, "not symmetric");
    check(
        &|a| a.joints[1].inertia = Matrix3::from_diagonal(&Vector3::new(1e-3, -1e-4, 1e-3)),
        "not positive semidefinite",
    );
    check(&|a| a.joints[0].limits = Some([1.0, -1.0]), "lower < upper");
    check(&|a| a.joints[0].offset.x = f64::NAN, "non-finite");
    // Mass 0 and inertia 0 are allowed.
    let mut z = good.clone();
    z.joints[1] = Joint::massless(Vector3::x(), Vector3::zeros());
    assert!(z.validate().is_ok());
}

#[test]
fn arm_mass_matrix_symmetric_positive_definite() {
    let mut rng = Rng(10);
    let mut worst_asym: f64 = 0.0;
    let mut worst_cond: f64 = 0.0;
    for n in 1..=3 {
        let u = uam(&mut rng, n, true);
        for _ in 0..20 {
            let s = state(&mut rng);
            let m = u.mass_matrix(&s.base.r, &s.q);
            assert_eq!(m.nrows(), 6 + n);
            let asym = (&m - m.transpose()).amax() / m.amax();
            worst_asym = worst_asym.max(asym);
            assert!(asym <= 1e-14, "asymmetry {asym:.3e}");
            let ev = m.clone().symmetric_eigen().eigenvalues;
            assert!(ev.min() > 1e-6, "min eigenvalue {:.3e}", ev.min());
            assert!(m.clone().cholesky().is_some());
            worst_cond = worst_cond.max(ev.max() / ev.min());
        }
    }
    println!("M: worst relative asymmetry {worst_asym:.2e}, worst condition number {worst_cond:.2e}");
}

/// The seed's kinetic energy `K_b + sum K_li`, written independently of the model's hot path:
/// nalgebra body-frame kinematics and Jacobians, link angular velocity in **link** axes,
/// `K_li = m_i |v + R (omega x x_i + J_p q')|^2 / 2 + w_i^T I_i w_i / 2`,
/// `w_i = R_i^T (omega + J_o q')`.
fn seed_kinetic_energy(u: &Uam, s: &UamState) -> f64 {
    let k = u.kinematics(&s.q);
    let b = &s.base;
    let mut t = 0.5 * u.body().mass() * b.v.norm_squared() + 0.5 * b.omega.dot(&(u.body().inertia() * b.omega));
    for (i, j) in u.joints().iter().enumerate() {
        let (jp, jo) = k.com_jacobian(i);
        let vc = b.v + b.r * (b.omega.cross(&k.com[i]) + jp * s.qd);
        let wl = k.rot[i].transpose() * (b.omega + jo * s.qd);
        t += 0.5 * j.mass * vc.norm_squared() + 0.5 * wl.dot(&(j.inertia * wl));
    }
    t
}

#[test]
fn arm_mass_matrix_equals_seed_blocks() {
    // The seed's B(zeta) blocks in zeta' = (p', eta', q') (ZYX Euler eta, omega = Q(eta) eta',
    // T_b = R Q the world angular-velocity map, p_bli = x_i, R_li = R_i, H_li = I_i), against
    // T^T M T with T = diag(I, Q, I). (The seed's minus sign in omega_li is a slip; the blocks
    // below are the seed's as printed, which use +R J_o.)
    let mut rng = Rng(25);
    let mut worst: f64 = 0.0;
    for n in 1..=3 {
        let u = uam(&mut rng, n, true);
        for _ in 0..10 {
            let s = state(&mut rng);
            let r = s.base.r;
            let eta = so3::euler_zyx_from_rotation(&r);
            let q = crate::rpy::q(&eta);
            let tb = r * q;
            let k = u.kinematics(&s.q);
            let d = 6 + n;
            let mut b = DMatrix::<f64>::zeros(d, d);
            let mut put = |i: usize, j: usize, m: &nalgebra::DMatrix<f64>| {
                b.view_mut((i, j), (m.nrows(), m.ncols())).copy_from(m);
            };
            let dm = |m: &Matrix3<f64>, cols: usize| DMatrix::from_fn(3, cols, |i, j| m[(i, j)]);
            let mt = u.total_mass();
            let (mut b12, mut b13, mut b22, mut b23, mut b33) = (
                Matrix3::zeros(),
                Matrix3::zeros(),
                q.transpose() * u.body().inertia() * q,
                Matrix3::zeros(),
                Matrix3::zeros(),
            );
            for (i, j) in u.joints().iter().enumerate() {
                let (jp, jo) = k.com_jacobian(i);
                let srp = so3::hat(&(r * k.com[i]));
                let h = k.rot[i] * j.inertia * k.rot[i].transpose();
                b12 -= srp * tb * j.mass;
                b13 += r * jp * j.mass;
                b22 += tb.transpose() * srp.transpose() * srp * tb * j.mass + q.transpose() * h * q;
                b23 += q.transpose() * h * jo - tb.transpose() * srp.transpose() * r * jp * j.mass;
                b33 += jp.transpose() * jp * j.mass + jo.transpose() * h * jo;
            }
            put(0, 0, &dm(&(Matrix3::identity() * mt), 3));
            put(0, 3, &dm(&b12, 3));
            put(3, 0, &dm(&b12.transpose(), 3));
            put(0, 6, &dm(&b13, n));
            put(6, 0, &dm(&b13, n).transpose());
            put(3, 3, &dm(&b22, 3));
            put(3, 6, &dm(&b23, n));
            put(6, 3, &dm(&b23, n).transpose());
            put(6, 6, &DMatrix::from_fn(n, n, |i, j| b33[(i, j)]));
            let mut tm = DMatrix::<f64>::identity(d, d);
            tm.view_mut((3, 3), (3, 3)).copy_from(&q);
            let m = u.mass_matrix(&r, &s.q);
            let bm = tm.transpose() * m * &tm;
            let err = (&bm - &b).amax() / b.amax();
            worst = worst.max(err);
            assert!(err <= 1e-13, "T^T M T differs from the seed's B by {err:.3e} (n = {n})");
        }
    }
    println!("seed B blocks vs T^T M T: worst {worst:.2e} relative");
}

#[test]
fn arm_mass_matrix_equals_energy_form() {
    // Polarisation: M_jk = T(e_j + e_k) - T(e_j) - T(e_k) with T the kinetic energy summed over
    // the bodies (m v_c^2 / 2 + w^T I w / 2 from the kinematics), for every entry.
    let mut rng = Rng(20);
    let mut worst: f64 = 0.0;
    for n in 1..=3 {
        let u = uam(&mut rng, n, true);
        for _ in 0..10 {
            let s = state(&mut rng);
            let m = u.mass_matrix_padded(&s.base.r, &s.q);
            let t = |nu: &VecNu| {
                let sv = with_nu(&s, nu);
                let te = seed_kinetic_energy(&u, &sv);
                // The model's own (world-axes) kinetic energy agrees with the link-axes form.
                assert!((u.kinetic_energy(&sv) - te).abs() <= 1e-14 * te.max(1.0));
                te
            };
            let d = 6 + n;
            let e = |k: usize| {
                let mut x = VecNu::zeros();
                x[k] = 1.0;
                x
            };
            for j in 0..d {
                for k in 0..d {
                    let mjk = if j == k {
                        2.0 * t(&e(j))
                    } else {
                        t(&(e(j) + e(k))) - t(&e(j)) - t(&e(k))
                    };
                    let err = (m[(j, k)] - mjk).abs() / m.amax();
                    worst = worst.max(err);
                    assert!(
                        err <= 1e-13,
                        "M[{j},{k}] = {} vs energy form {mjk} (n = {n})",
                        m[(j, k)]
                    );
                }
            }
            // And the quadratic form at the state's own velocity.
            let nu = nu_of(&s, n);
            let tq = 0.5 * nu.dot(&(m * nu));
            let te = u.kinetic_energy(&s);
            assert!((tq - te).abs() <= 1e-13 * te, "{tq} vs {te}");
        }
    }
    println!("M vs energy form: worst error {worst:.2e} of max |M|");
}

#[test]
fn arm_jacobians_match_finite_differences() {
    // Central differences (step 1e-6 s) of the world CoM / end-effector positions and link
    // attitudes along the motion: truncation ~h^2 |x'''| ~ 1e-12, round-off ~1e-16 |x| / h
    // ~ 1e-9 at |x| ~ 5 m. Tolerance 1e-8 m/s, rad/s.
    let mut rng = Rng(30);
    let h = 1e-6;
    let mut worst: f64 = 0.0;
    for n in 1..=3 {
        let u = uam(&mut rng, n, true);
        for _ in 0..10 {
            let s = state(&mut rng);
            let (sp, sm) = (moved(&s, h), moved(&s, -h));
            let (kp, km, k) = (u.kinematics(&sp.q), u.kinematics(&sm.q), u.kinematics(&s.q));
            for i in 0..n {
                let (jp, jo) = k.com_jacobian(i);
                let v = s.base.v + s.base.r * (s.base.omega.cross(&k.com[i]) + jp * s.qd);
                let xp = sp.base.p + sp.base.r * kp.com[i];
                let xm = sm.base.p + sm.base.r * km.com[i];
                let v_fd = (xp - xm) / (2.0 * h);
                let w = s.base.r * (s.base.omega + jo * s.qd);
                let rp = sp.base.r * kp.rot[i];
                let rm = sm.base.r * km.rot[i];
                let w_fd = so3::log(&(rp * rm.transpose())) / (2.0 * h);
                worst = worst.max((v - v_fd).amax()).max((w - w_fd).amax());
                // The world-axes path used by the energy and momenta.
                let (v2, w2) = u.link_velocities(&s, i);
                assert!((v2 - v).amax() <= 1e-13 && (w2 - w).amax() <= 1e-13, "{v2:?} {w2:?}");
                assert!((v - v_fd).amax() <= 1e-8, "link {i} CoM velocity {v:?} vs {v_fd:?}");
                assert!((w - w_fd).amax() <= 1e-8, "link {i} angular velocity {w:?} vs {w_fd:?}");
            }
            let je = u.ee_jacobian_world(&s.base.r, &s.q);
            let ve = je * nu_of(&s, n);
            let ((pp, rp), (pm, rm)) = (u.ee_pose(&sp), u.ee_pose(&sm));
            let ve_fd = (pp - pm) / (2.0 * h);
            let we_fd = so3::log(&(rp * rm.transpose())) / (2.0 * h);
            let err = (ve.fixed_rows::<3>(0) - ve_fd)
                .amax()
                .max((ve.fixed_rows::<3>(3) - we_fd).amax());
            worst = worst.max(err);
            assert!(err <= 1e-8, "end effector {ve:?} vs {ve_fd:?} {we_fd:?}");
            // The end-effector pose agrees with the body-frame kinematics.
            let (pe, re) = u.ee_pose(&s);
            assert!((pe - (s.base.p + s.base.r * k.ee_pos)).amax() <= 1e-14);
            assert!((re - s.base.r * k.ee_rot).amax() <= 1e-15);
            // The direct generalised input of an end-effector wrench is J_e^T w_e.
            let inp = inputs(0.3);
            let mut we = SVector::<f64, 6>::zeros();
            we.fixed_rows_mut::<3>(0).copy_from(&inp.ee_force_world);
            we.fixed_rows_mut::<3>(3).copy_from(&inp.ee_moment_world);
            let mut direct = inp;
            direct.ee_force_world = Vector3::zeros();
            direct.ee_moment_world = Vector3::zeros();
            let gi = u.generalized_input(&s, &inp) - u.generalized_input(&s, &direct);
            let jt = je.transpose() * we;
            assert!((gi - jt).amax() <= 1e-14, "{gi:?} vs J_e^T w_e {jt:?}");
        }
    }
    println!("Jacobians vs finite differences: worst {worst:.2e}");
}

#[test]
fn arm_bias_satisfies_power_identities() {
    // h = h_v (velocity terms, g = 0) + h_g (gravity, nu = 0). Energy balance requires, for every
    // state (the quasi-velocity form of "B' - 2C is skew"):
    //   nu^T h_v = nu^T Mdot nu / 2      and      nu^T h_g = dU/dt.
    // Mdot and dU/dt by central differences along the motion with step 1e-4 s: truncation
    // ~h^2/6 |M'''| |nu|^2 ~ 1e-9 |M| |nu|^2 (|omega|, |q'| ~ 2); tolerance 1e-7 of |nu|^2 max|M|.
    let mut rng = Rng(40);
    let h = 1e-4;
    let mut worst: f64 = 0.0;
    let mut smallest = f64::INFINITY;
    for n in 1..=3 {
        let u = uam(&mut rng, n, true);
        for _ in 0..10 {
            let s = state(&mut rng);
            let nu = nu_of(&s, n);
            let hv = u.bias(&s, 0.0);
            let mut rest = s;
            rest.base.v = Vector3::zeros();
            rest.base.omega = Vector3::zeros();
            rest.qd = Vector3::zeros();
            let hg = u.bias(&rest, G);
            // h is affine in g and quadratic in nu: the split is exact.
            let hsum = u.bias(&s, G);
            assert!((hsum - hv - hg).amax() <= 1e-12 * hsum.amax());
            let (sp, sm) = (moved(&s, h), moved(&s, -h));
            let mdot = (u.mass_matrix_padded(&sp.base.r, &sp.q) - u.mass_matrix_padded(&sm.base.r, &sm.q)) / (2.0 * h);
            let lhs = nu.dot(&hv);
            let rhs = 0.5 * nu.dot(&(mdot * nu));
            let scale = nu.norm_squared() * u.mass_matrix_padded(&s.base.r, &s.q).amax();
            let err = (lhs - rhs).abs() / scale;
            worst = worst.max(err);
            assert!(err <= 1e-7, "nu.h_v = {lhs} vs nu.Mdot.nu/2 = {rhs} (n = {n})");
            smallest = smallest.min(lhs.abs() / scale);
            let du = (u.potential_energy(&sp, G) - u.potential_energy(&sm, G)) / (2.0 * h);
            let pg = nu.dot(&hg);
            assert!(
                (pg - du).abs() <= 1e-6 * (1.0 + du.abs()),
                "nu.h_g = {pg} vs dU/dt = {du}"
            );
        }
    }
    println!("power identity: worst error {worst:.2e}, smallest |nu.h_v| {smallest:.2e} (of |nu|^2 max|M|)");
    // Each side is far from zero compared with the tolerance, so a wrong h_v cannot pass.
    assert!(smallest > 1e2 * 1e-7, "identity nearly trivial: {smallest:.3e}");
}

#[test]
fn arm_energy_conserved_without_gravity_and_inputs() {
    // 3 massive links, zero inputs, g = 0, dt = 1 ms, 10 s: energy to 1e-9 relative, and the
    // linear and angular momentum (about the world origin) to 1e-9 of their scale.
    let mut rng = Rng(50);
    let u = uam(&mut rng, 3, true);
    let mut s = state(&mut rng);
    let (e0, p0, l0) = (u.energy(&s, 0.0), u.linear_momentum(&s), u.angular_momentum(&s));
    let (mut de, mut dp, mut dl): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let dt = 1e-3;
    for _ in 0..10_000 {
        s = u.step(&s, dt, 0.0, |_, _| UamInput::default());
        de = de.max((u.energy(&s, 0.0) - e0).abs() / e0);
        dp = dp.max((u.linear_momentum(&s) - p0).norm() / p0.norm());
        dl = dl.max((u.angular_momentum(&s) - l0).norm() / l0.norm());
    }
    println!("10 s, dt 1 ms: energy {de:.2e}, linear momentum {dp:.2e}, angular momentum {dl:.2e} relative");
    assert!(de <= 1e-9, "energy drift {de:.3e}");
    assert!(dp <= 1e-9 && dl <= 1e-9, "momentum drift {dp:.3e} {dl:.3e}");
    assert!(so3::orthonormality_error(&s.base.r) < 1e-14);
    // The joints really moved (a frozen arm would conserve energy trivially).
    assert!((s.qd).norm() > 0.1);
}

fn inputs(t: f64) -> UamInput {
    UamInput {
        force_world: Vector3::new(
            2.0 * (1.3 * t).sin(),
            -1.5 * (0.7 * t).cos(),
            -14.0 + 3.0 * (2.1 * t).sin(),
        ),
        torque_body: Vector3::new(0.05 * (1.9 * t).sin(), -0.04 * (1.1 * t).cos(), 0.03 * (0.5 * t).sin()),
        joint_torque: Vector3::new(0.3 * (2.3 * t).sin(), -0.2 * (1.7 * t).cos(), 0.1 * (3.1 * t).sin()),
        ee_force_world: Vector3::new(0.5 * (0.9 * t).cos(), 0.4 * (1.4 * t).sin(), -0.3),
        ee_moment_world: Vector3::new(0.02, -0.03 * (1.2 * t).sin(), 0.01 * (2.0 * t).cos()),
    }
}

#[test]
fn arm_energy_balance_with_inputs() {
    // Gravity on, all inputs time-varying (the end-effector wrench included): E(t) - E(0) equals
    // the trapezoid integral of the input power u^T nu + f_e.v_e + m_e.omega_e. The trapezoid
    // error is about dt^2/12 int |P''| dt (estimated from the samples' second differences);
    // tolerance 2x that plus 1e-9 of the energy scale (RK4).
    let mut rng = Rng(60);
    let u = uam(&mut rng, 3, true);
    let mut s = state(&mut rng);
    let dt = 1e-3;
    let e0 = u.energy(&s, G);
    let mut powers = vec![u.input_power(&s, &inputs(0.0))];
    let mut work = 0.0;
    let mut worst: f64 = 0.0;
    let mut t = 0.0;
    let mut escale = e0.abs() + u.kinetic_energy(&s);
    for _ in 0..3000 {
        let t0 = t;
        s = u.step(&s, dt, G, |tau, _| inputs(t0 + tau));
        t += dt;
        let p = u.input_power(&s, &inputs(t));
        work += 0.5 * dt * (p + powers[powers.len() - 1]);
        powers.push(p);
        escale = escale.max(u.kinetic_energy(&s));
        worst = worst.max((u.energy(&s, G) - e0 - work).abs());
    }
    let p2: f64 = powers.windows(3).map(|w| (w[2] - 2.0 * w[1] + w[0]).abs()).sum::<f64>() / dt;
    let tol = 2.0 * dt * dt / 12.0 * p2 + 1e-9 * escale;
    println!("3 s, dt 1 ms: max |E - E0 - W| = {worst:.2e} J, tolerance {tol:.2e} J, work {work:.3} J");
    assert!(worst <= tol, "energy balance error {worst:.3e} J > {tol:.3e} J");
    assert!(work.abs() > 1e3 * tol, "inputs did too little work to test anything");
}

#[test]
fn arm_free_fall_momenta() {
    // Gravity, zero inputs, arm swinging: P(t) = P(0) + m g e3 t, and the angular momentum about
    // the system's centre of mass is constant. dt = 1 ms, 3 s; tolerance 1e-9 of the scale.
    let mut rng = Rng(70);
    let u = uam(&mut rng, 3, true);
    let mut s = state(&mut rng);
    let m = u.total_mass();
    let l_cm = |s: &UamState| u.angular_momentum(s) - u.center_of_mass(s).cross(&u.linear_momentum(s));
    let (p0, l0) = (u.linear_momentum(&s), l_cm(&s));
    let (mut dp, mut dl): (f64, f64) = (0.0, 0.0);
    let dt = 1e-3;
    for k in 1..=3000 {
        s = u.step(&s, dt, G, |_, _| UamInput::default());
        let t = k as f64 * dt;
        let p_exp = p0 + e3() * (m * G * t);
        dp = dp.max((u.linear_momentum(&s) - p_exp).norm() / p_exp.norm());
        dl = dl.max((l_cm(&s) - l0).norm() / l0.norm());
    }
    println!("free fall 3 s: linear momentum {dp:.2e}, angular momentum about CoM {dl:.2e} relative");
    assert!(dp <= 1e-9 && dl <= 1e-9, "{dp:.3e} {dl:.3e}");
}

#[test]
fn arm_massless_reduces_to_rigid_body() {
    let mut rng = Rng(80);
    let mut worst: f64 = 0.0;
    for n in 1..=3 {
        let u = uam(&mut rng, n, false);
        let rb = *u.body();
        for k in 0..20 {
            let s = state(&mut rng);
            let mut inp = inputs(k as f64 * 0.37);
            inp.ee_force_world = Vector3::zeros();
            inp.ee_moment_world = Vector3::zeros();
            let acc = u.forward_dynamics(&s, &inp, G);
            let w = Wrench {
                force_world: inp.force_world + Vector3::new(0.0, 0.0, rb.mass() * G),
                torque_body: inp.torque_body,
            };
            let a = rb.acceleration(&s.base, &w);
            let wd = rb.angular_acceleration(&s.base, &w);
            let err = (acc.a - a).amax().max((acc.omega_dot - wd).amax());
            worst = worst.max(err);
            assert!(err <= 1e-12, "{acc:?} vs {a:?} {wd:?}");
            assert_eq!(acc.qdd, Vector3::zeros());
        }
        // Steps agree too.
        let s0 = state(&mut rng);
        let (mut s, mut b) = (s0, s0.base);
        for _ in 0..200 {
            s = u.step(&s, 1e-3, G, |_, _| UamInput {
                force_world: Vector3::new(0.5, 0.2, -10.0),
                torque_body: Vector3::new(0.01, 0.02, -0.01),
                ..Default::default()
            });
            b = rb.step(&b, 1e-3, |_, _| Wrench {
                force_world: Vector3::new(0.5, 0.2, -10.0 + rb.mass() * G),
                torque_body: Vector3::new(0.01, 0.02, -0.01),
            });
        }
        let err = (s.base.p - b.p)
            .amax()
            .max((s.base.v - b.v).amax())
            .max((s.base.r - b.r).amax())
            .max((s.base.omega - b.omega).amax());
        assert!(err <= 1e-12, "step differs by {err:.3e}");
    }
    println!("massless arm vs rigid body: worst {worst:.2e}");
}

#[test]
fn arm_locked_equals_composite_rigid_body() {
    // Parallel-axis theorem: the composite body about p (body axes) has mass m_t, CoM c and
    //   J_p = J_b + sum ( R_i I_i R_i^T + m_i (|x_i|^2 I - x_i x_i^T) ),
    // so its mass matrix in (v world, omega body) is [[m_t I, -m_t R hat(c)], [m_t hat(c) R^T, J_p]].
    // And with q' = 0 the accelerations of the composite rigid body (from RigidBody about its CoM)
    // need exactly the applied base wrench from the RNEA, and the holding joint torques it returns
    // make forward dynamics give q'' = 0 and the same base accelerations.
    let mut rng = Rng(90);
    let mut worst: f64 = 0.0;
    for n in 1..=3 {
        let u = uam(&mut rng, n, true);
        for k in 0..10 {
            let mut s = state(&mut rng);
            s.qd = Vector3::zeros();
            let kin = u.kinematics(&s.q);
            let mt = u.total_mass();
            let mut c = Vector3::zeros();
            let mut jp = *u.body().inertia();
            for (i, j) in u.joints().iter().enumerate() {
                let x = kin.com[i];
                c += x * j.mass;
                jp += kin.rot[i] * j.inertia * kin.rot[i].transpose()
                    + (Matrix3::identity() * x.norm_squared() - x * x.transpose()) * j.mass;
            }
            c /= mt;
            let r = s.base.r;
            let m = u.mass_matrix_padded(&r, &s.q);
            let mut mb = SMatrix::<f64, 6, 6>::zeros();
            mb.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * mt));
            mb.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-r * so3::hat(&c) * mt));
            mb.fixed_view_mut::<3, 3>(3, 0)
                .copy_from(&(so3::hat(&c) * r.transpose() * mt));
            mb.fixed_view_mut::<3, 3>(3, 3).copy_from(&jp);
            let err = (m.fixed_view::<6, 6>(0, 0) - mb).amax() / mb.amax();
            worst = worst.max(err);
            assert!(err <= 1e-13, "base block differs by {err:.3e}");

            // Dynamics of the locked arm against the composite rigid body about its CoM.
            let j_cm = jp - (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * mt;
            let comp = RigidBody::new(mt, j_cm).unwrap();
            let inp = inputs(k as f64 * 0.41);
            let f_tot = inp.force_world + e3() * (mt * G);
            let tau_cm = inp.torque_body - c.cross(&(r.transpose() * inp.force_world));
            let w = Wrench {
                force_world: f_tot,
                torque_body: tau_cm,
            };
            let a_cm = comp.acceleration(&s.base, &w);
            let al = comp.angular_acceleration(&s.base, &w);
            let om = s.base.omega;
            let a_p = a_cm - r * (al.cross(&c) + om.cross(&om.cross(&c)));
            let acc = UamAccel {
                a: a_p,
                omega_dot: al,
                qdd: Vector3::zeros(),
            };
            let tau = u.inverse_dynamics(&s, &acc, G);
            let base_err = (tau.fixed_rows::<3>(0) - inp.force_world)
                .amax()
                .max((tau.fixed_rows::<3>(3) - inp.torque_body).amax());
            assert!(base_err <= 1e-11, "RNEA base wrench off by {base_err:.3e}");
            let held = UamInput {
                joint_torque: tau.fixed_rows::<3>(6).into_owned(),
                ee_force_world: Vector3::zeros(),
                ee_moment_world: Vector3::zeros(),
                ..inp
            };
            let fd = u.forward_dynamics(&s, &held, G);
            let fd_err = (fd.a - a_p).amax().max((fd.omega_dot - al).amax()).max(fd.qdd.amax());
            worst = worst.max(fd_err);
            assert!(fd_err <= 1e-10, "locked forward dynamics off by {fd_err:.3e}");
        }
    }
    println!("locked arm vs composite body: worst {worst:.2e}");
}

#[test]
fn arm_reaction_wrench_drives_the_body_alone() {
    // The decoupled split: the body under its own inputs, gravity and the arm's reaction wrench
    // obeys RigidBody's equations with the coupled model's accelerations.
    let mut rng = Rng(100);
    let mut worst: f64 = 0.0;
    for n in 1..=3 {
        let u = uam(&mut rng, n, true);
        let rb = *u.body();
        for k in 0..10 {
            let s = state(&mut rng);
            let inp = inputs(0.7 * k as f64);
            let acc = u.forward_dynamics(&s, &inp, G);
            let re = u.reaction_wrench(&s, &acc, G, &inp);
            let w = Wrench {
                force_world: inp.force_world + e3() * (rb.mass() * G) + re.force_world,
                torque_body: inp.torque_body + re.torque_body,
            };
            let err = (rb.acceleration(&s.base, &w) - acc.a)
                .amax()
                .max((rb.angular_acceleration(&s.base, &w) - acc.omega_dot).amax());
            worst = worst.max(err);
            assert!(err <= 1e-10, "body alone differs by {err:.3e}");
            // At rest, level, arm static and no end-effector wrench the reaction is the arm's weight.
            let mut rest = UamState {
                base: RigidBodyState::at_rest(Vector3::zeros(), Matrix3::identity()),
                ..s
            };
            rest.qd = Vector3::zeros();
            let still = UamAccel::default();
            let re0 = u.reaction_wrench(&rest, &still, G, &UamInput::default());
            let m_arm = u.total_mass() - rb.mass();
            assert!((re0.force_world - e3() * (m_arm * G)).amax() <= 1e-12);
        }
    }
    println!("reaction wrench: worst {worst:.2e}");
}
