//! Structural properties of the Fossen matrices: M symmetric positive definite, C skew,
//! restoring forces equal to Fossen's component form and the gradient of their potential,
//! damping dissipative.

use marine::current::SplitMix64;
use marine::hydro::{self, Damping};
use marine::nalgebra::{Matrix3, Vector3};
use marine::{Matrix6, Vector6, Vehicle6, remus};
use plant_physics::{quat, so3};

fn uniform(r: &mut SplitMix64, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * (r.unit() - f64::EPSILON)
}

fn random_vec6(r: &mut SplitMix64, scale: f64) -> Vector6 {
    Vector6::from_fn(|_, _| uniform(r, -scale, scale))
}

/// A random but physical vehicle: mass, CG and CB offsets, a symmetric positive definite
/// inertia about the CG, a symmetric positive semi-definite added-mass matrix.
fn random_vehicle(r: &mut SplitMix64) -> Vehicle6 {
    let m = uniform(r, 5.0, 100.0);
    let r_g = Vector3::new(uniform(r, -0.1, 0.1), uniform(r, -0.1, 0.1), uniform(r, 0.0, 0.1));
    let r_b = Vector3::new(uniform(r, -0.1, 0.1), uniform(r, -0.1, 0.1), uniform(r, -0.1, 0.0));
    let a = Matrix3::from_fn(|_, _| uniform(r, -1.0, 1.0));
    let i_g = a * a.transpose() + Matrix3::identity() * 0.1;
    let b = Matrix6::from_fn(|_, _| uniform(r, -1.0, 1.0));
    let m_a = b * b.transpose() * uniform(r, 0.0, 10.0);
    let d = Damping {
        linear: Vector6::from_fn(|_, _| uniform(r, 0.0, 5.0)),
        quadratic: Vector6::from_fn(|_, _| uniform(r, 0.0, 50.0)),
        decay: Vector6::from_fn(|_, _| uniform(r, 0.0, 3.0)),
    };
    let w = m * 9.81;
    Vehicle6::new(m, r_g, r_b, i_g, m_a, w, w * uniform(r, 0.9, 1.1), d).unwrap()
}

#[test]
fn remus_data_match_reference() {
    // REFERENCE.md: m = 4/3 pi rho a b^2 = 31.03 kg, W = B, r_bg = [0, 0, 0.02]
    assert!((remus::mass() - 31.03).abs() < 0.005, "{}", remus::mass());
    let v = remus::vehicle();
    assert_eq!(v.w, v.b);
    assert_eq!(v.r_g, Vector3::new(0.0, 0.0, 0.02));
    let m = remus::mass();
    let (a, b) = (0.8, 0.095);
    let i = remus::inertia_cg();
    assert!((i[(0, 0)] - 0.4 * m * b * b).abs() < 1e-12);
    assert!((i[(1, 1)] - 0.2 * m * (a * a + b * b)).abs() < 1e-12);
    // CD0 = Cd pi b^2 / S with Allen et al.'s Cd = 0.42 on the frontal area
    let s = 0.7 * 1.6 * 0.19;
    assert!((0.42 * std::f64::consts::PI * b * b / s - remus::CD0).abs() < 1e-5);
    let d = v.damping;
    // linear surge damping M11/20 with the speed decay exp(-3 U)
    assert!((d.linear[0] - (m + 0.83891) / 20.0).abs() < 1e-12);
    assert_eq!(d.decay[0], 3.0);
    // quadratic surge drag 1/2 rho S CD0 = 6.109 kg/m
    assert!((d.quadratic[0] - 0.5 * 1026.0 * s * 0.05596).abs() < 1e-12);
    assert!((d.quadratic[0] - 6.109).abs() < 1e-3);
    // roll: 2 zeta w M44 with w^2 = W z_g / M44
    let m44 = v.m_total[(3, 3)];
    let w_roll = (v.w * 0.02 / m44).sqrt();
    assert!((d.linear[3] - 2.0 * 0.3 * w_roll * m44).abs() < 1e-12);
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = SplitMix64(1);
    let mut vehicles = vec![remus::vehicle()];
    vehicles.extend((0..200).map(|_| random_vehicle(&mut rng)));
    for v in &vehicles {
        let m = v.m_total;
        assert!((m - m.transpose()).amax() < 1e-12 * (1.0 + m.amax()), "{m}");
        let eig = m.symmetric_eigen().eigenvalues;
        assert!(eig.min() > 0.0, "{eig}");
        // M_RB alone is positive definite too (mass, inertia about CO from Huygens-Steiner)
        assert!(v.m_rb.symmetric_eigen().eigenvalues.min() > 0.0);
        // M_RB about CO has the seed's structure: m I, -m S(r_g), m S(r_g)
        assert!((v.m_rb[(0, 4)] - v.m * v.r_g.z).abs() < 1e-12);
        assert!((v.m_rb[(1, 3)] + v.m * v.r_g.z).abs() < 1e-12);
        assert!((v.m_rb[(0, 5)] + v.m * v.r_g.y).abs() < 1e-12);
    }
    // a non-symmetric added-mass matrix and an indefinite one are refused with a message
    let mut ma = remus::added_mass();
    ma[(0, 1)] = 1.0;
    let e = Vehicle6::new(
        31.0,
        Vector3::zeros(),
        Vector3::zeros(),
        Matrix3::identity(),
        ma,
        1.0,
        1.0,
        remus::damping(),
    )
    .unwrap_err();
    assert!(e.contains("M_A is not symmetric"), "{e}");
    let ma = Matrix6::identity() * -100.0;
    let e = Vehicle6::new(
        31.0,
        Vector3::zeros(),
        Vector3::zeros(),
        Matrix3::identity(),
        ma,
        1.0,
        1.0,
        remus::damping(),
    )
    .unwrap_err();
    assert!(e.contains("not positive definite"), "{e}");
}

#[test]
fn coriolis_matrices_are_skew_symmetric() {
    let mut rng = SplitMix64(2);
    for _ in 0..200 {
        let v = random_vehicle(&mut rng);
        for _ in 0..20 {
            let nu = random_vec6(&mut rng, 3.0);
            let nu_r = random_vec6(&mut rng, 3.0);
            let no_munk = v.clone().with_munk_moment(false).c_a(&nu_r);
            for c in [v.c_rb(&nu), v.c_a(&nu_r), no_munk] {
                assert!((c + c.transpose()).amax() < 1e-12 * (1.0 + c.amax()));
            }
            let scale = nu.norm_squared() * (v.m_total.amax() + 1.0);
            assert!((nu.dot(&(v.c_rb(&nu) * nu))).abs() < 1e-13 * scale);
            let scale_r = nu_r.norm_squared() * (v.m_total.amax() + 1.0);
            assert!((nu_r.dot(&(v.c_a(&nu_r) * nu_r))).abs() < 1e-13 * scale_r);
        }
    }
}

#[test]
fn rigid_body_coriolis_is_the_momentum_theorem_of_seed_003() {
    // m nu2 x nu1 + m nu2 x (nu2 x r_g)   and   m r_g x (nu2 x nu1) + nu2 x (I_o nu2)
    let mut rng = SplitMix64(3);
    for _ in 0..500 {
        let v = random_vehicle(&mut rng);
        let nu = random_vec6(&mut rng, 2.0);
        let (v1, v2) = (Vector3::new(nu[0], nu[1], nu[2]), Vector3::new(nu[3], nu[4], nu[5]));
        let f = v2.cross(&v1) * v.m + v2.cross(&v2.cross(&v.r_g)) * v.m;
        let t = v.r_g.cross(&v2.cross(&v1)) * v.m + v2.cross(&(v.i_o * v2));
        let c = v.c_rb(&nu) * nu;
        let expect = Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z);
        assert!((c - expect).amax() < 1e-11 * (1.0 + expect.amax()), "{c} vs {expect}");
    }
}

#[test]
fn added_mass_coriolis_gives_the_munk_moment() {
    // diagonal M_A, pure surge + sway: yaw component of C_A nu is (Y_a - X_a) u v, so the
    // Munk moment on the vehicle is -(Y_a - X_a) u v (destabilising for Y_a > X_a)
    let ma = remus::added_mass();
    let nu = Vector6::new(2.0, 0.1, 0.0, 0.0, 0.0, 0.0);
    let c = hydro::coriolis_added(&ma, &nu) * nu;
    let expect = (ma[(1, 1)] - ma[(0, 0)]) * 2.0 * 0.1;
    assert!((c[5] - expect).abs() < 1e-12, "{c}");
    assert!(c.rows(0, 5).amax() < 1e-12);
    // without the Munk moments: no yaw moment from any translation and, in pitch, only the
    // X_a u w part that remus100.py keeps (X_a = 0.84 against Z_a = 29.4)
    let nu = Vector6::new(2.0, 0.3, -0.4, 0.0, 0.0, 0.0);
    let c = hydro::coriolis_added_without_munk(&ma, &nu) * nu;
    assert!((c[4] - ma[(0, 0)] * 2.0 * -0.4).abs() < 1e-12, "{c}");
    assert!(c[5].abs() < 1e-12 && c.rows(0, 4).amax() < 1e-12, "{c}");
    // the full matrix has the pitch Munk moment (Z_a - X_a) u w (sign as in C_A nu)
    let c = hydro::coriolis_added(&ma, &nu) * nu;
    assert!((c[4] - (ma[(0, 0)] - ma[(2, 2)]) * 2.0 * -0.4).abs() < 1e-12, "{c}");
}

#[test]
fn restoring_vector_form_equals_fossen_component_form() {
    let mut rng = SplitMix64(4);
    for _ in 0..2000 {
        let w = uniform(&mut rng, 0.0, 500.0);
        let b = uniform(&mut rng, 0.0, 500.0);
        let r_g = Vector3::from_fn(|_, _| uniform(&mut rng, -0.2, 0.2));
        let r_b = Vector3::from_fn(|_, _| uniform(&mut rng, -0.2, 0.2));
        let (phi, theta, psi) = (
            uniform(&mut rng, -3.0, 3.0),
            uniform(&mut rng, -1.5, 1.5),
            uniform(&mut rng, -3.0, 3.0),
        );
        let r = so3::rotation_from_euler_zyx(phi, theta, psi);
        let g = hydro::restoring(w, b, &r_g, &r_b, &r);
        let ge = hydro::restoring_euler(w, b, &r_g, &r_b, phi, theta);
        assert!((g - ge).amax() < 1e-11, "{g} vs {ge}");
    }
}

#[test]
fn restoring_forces_are_the_gradient_of_the_potential() {
    // d/dt U(p, R) = nu^T g along any motion p' = R nu1, R' = R S(nu2)
    let mut rng = SplitMix64(5);
    for _ in 0..500 {
        let v = random_vehicle(&mut rng);
        let q = quat::normalize(&[
            uniform(&mut rng, -1.0, 1.0),
            uniform(&mut rng, -1.0, 1.0),
            uniform(&mut rng, -1.0, 1.0),
            uniform(&mut rng, -1.0, 1.0),
        ]);
        let nu = random_vec6(&mut rng, 1.0);
        let z = uniform(&mut rng, -10.0, 10.0);
        let r = so3::rotation_from_quat(&q);
        let h = 1e-6;
        let step = |s: f64| {
            let rs = r * so3::exp(&(Vector3::new(nu[3], nu[4], nu[5]) * s));
            let zs = z + s * (r * Vector3::new(nu[0], nu[1], nu[2])).z;
            v.potential_energy(zs, &rs)
        };
        let du = (step(h) - step(-h)) / (2.0 * h);
        let g = v.restoring(&r);
        assert!((du - nu.dot(&g)).abs() < 1e-6 * (1.0 + v.w), "{du} vs {}", nu.dot(&g));
    }
}

#[test]
fn damping_is_dissipative_and_has_the_seed_form() {
    let mut rng = SplitMix64(6);
    let d = remus::damping();
    for _ in 0..1000 {
        let nu = random_vec6(&mut rng, 3.0);
        assert!(nu.dot(&d.force(&nu)) >= 0.0);
        // D(nu) nu component-wise: d_lin e^{-k U} x + d_quad |x| x
        let ur = nu.fixed_rows::<3>(0).norm();
        for i in 0..6 {
            let e = (d.linear[i] * (-d.decay[i] * ur).exp() + d.quadratic[i] * nu[i].abs()) * nu[i];
            assert!((d.force(&nu)[i] - e).abs() < 1e-12 * (1.0 + e.abs()));
        }
    }
    let mut bad = d;
    bad.quadratic[2] = -1.0;
    assert!(bad.check().unwrap_err().contains("d_quad[3]"));
}
