//! Tests of the law and of the controller in closed loop with the `multirotor` plant and the
//! `reference` trajectory (in process, through their `Model` impls).
use super::*;
use fmu_export::Table;
use fmu_export::local::{ClosedLoop, Local};

type Loop = ClosedLoop<multirotor::Multirotor, reference::Reference, HybridAdaptive>;

const B: [f64; 3] = [0.3, -0.2, 1.7];
const TH: [f64; 3] = [0.05, 0.0, -0.02];

/// Plant with the paper's m, I and the disturbances b, theta of the scenario.
fn paper_plant(s: &mut Store) {
    use multirotor::vr;
    s.real[vr::M as usize] = 1.4;
    s.set_mat3(vr::J, [[0.029, 0.0, 0.0], [0.0, 0.029, 0.0], [0.0, 0.0, 0.052]]);
    s.set_vec3(vr::B, B);
    s.set_vec3(vr::THETA, TH);
}

fn true_values(s: &mut Store) {
    s.set_vec3(vr::B_TRUE, B);
    s.set_vec3(vr::TH_TRUE, TH);
}

/// Runs `n` steps of `h`, returning the largest step-to-step increase of V over flow steps
/// (steps without a jump) and the number of jumps seen.
fn run_checking_v(l: &mut Loop, n: usize, h: f64, mut each: impl FnMut(f64, &Loop)) -> (f64, usize) {
    let mut worst = f64::NEG_INFINITY;
    let mut jumps = 0;
    let mut vprev = l.ctrl.real(vr::V_LYAP);
    for i in 0..n {
        let t = i as f64 * h;
        let qb = l.ctrl.real(vr::Q_LOGIC);
        l.step(h).unwrap();
        let vn = l.ctrl.real(vr::V_LYAP);
        if l.ctrl.real(vr::Q_LOGIC) == qb {
            worst = worst.max(vn - vprev);
        } else {
            jumps += 1;
            assert!(vn < vprev, "V increased across a jump: {vprev} -> {vn}");
        }
        vprev = vn;
        each(t + h, l);
    }
    (worst, jumps)
}

#[test]
fn closed_loop_paper_gains_v_decreases_along_the_flow() {
    // the paper's gains and trajectory (switch at 10 s), plant with b, theta: V of Theorem 1 never
    // increases between communication points (1 kHz, inputs held, RK4 inside the controller)
    let mut l = Loop::new(
        paper_plant,
        |s| {
            s.integer[reference::vr::TRAJECTORY as usize] = 3;
            s.real[reference::vr::T_SWITCH as usize] = 10.0;
        },
        true_values,
    )
    .unwrap();
    assert_eq!(l.link_counts(), [3 + 3 + 9 + 3, 5 * 3 + 3, 1 + 3]);
    let v0 = l.ctrl.real(vr::V_LYAP);
    let (worst, jumps) = run_checking_v(&mut l, 40_000, 1e-3, |_, _| {});
    let v40 = l.ctrl.real(vr::V_LYAP);
    let b3 = l.ctrl.store.vec3(vr::B_HAT)[2];
    println!(
        "paper gains, 40 s: V {v0:.4} -> {v40:.4}, largest V increase over a step {worst:.2e}, jumps {jumps}, \
         b_hat3 = {b3:.4}, |e_p| = {:.2e} m",
        l.ctrl.real(vr::E_P_NORM)
    );
    assert!(worst <= 1e-12, "V increased by {worst}");
    assert_eq!(jumps, 0);
    assert!(v40 < 0.1 * v0);
    assert!((b3 - 1.7).abs() < 0.1 && l.ctrl.real(vr::E_P_NORM) < 0.03);
}

fn rz(a: f64) -> [[f64; 3]; 3] {
    let (s, c) = a.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}

fn mm(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// Upside down (body z up) with the body x axis 179 degrees from the desired heading pi/2.
fn upside_down_179() -> [[f64; 3]; 3] {
    let rx = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
    mm(&rz(std::f64::consts::FRAC_PI_2 + 179f64.to_radians()), &rx)
}

#[test]
fn closed_loop_recovers_from_upside_down_and_jumps_lower_v() {
    for (q0, r0, name) in [
        (1, upside_down_179(), "upside down, 179 deg heading error, q0 = 1"),
        (-1, upside_down_179(), "upside down, 179 deg heading error, q0 = -1"),
        (
            -1,
            rz(std::f64::consts::FRAC_PI_2 + 120f64.to_radians()),
            "120 deg heading error, q0 = -1",
        ),
    ] {
        let mut l = Loop::new(
            |s| {
                paper_plant(s);
                s.set_mat3(multirotor::vr::R0, r0);
                s.set_vec3(multirotor::vr::P0, [0.0, 0.0, -0.75]);
            },
            |s| s.integer[reference::vr::TRAJECTORY as usize] = 3,
            |s| {
                true_values(s);
                s.integer[vr::Q0 as usize] = q0;
            },
        )
        .unwrap();
        let init_jumps = l.ctrl.real(vr::JUMPS);
        let mut t_rec = f64::NAN;
        let (worst, jumps) = run_checking_v(&mut l, 10_000, 1e-3, |t, l| {
            if t_rec.is_nan() && l.ctrl.real(vr::Q_LOGIC) * l.ctrl.real(vr::ETA) > 0.99 {
                t_rec = t;
            }
        });
        println!(
            "{name}: jumps at initialization {init_jumps}, in flight {jumps}, q = {}, q eta > 0.99 from {t_rec:.3} s, \
             largest flow V increase {worst:.2e}, |e_p(10 s)| = {:.3} m",
            l.ctrl.real(vr::Q_LOGIC),
            l.ctrl.real(vr::E_P_NORM)
        );
        assert!(init_jumps + jumps as f64 <= 1.0);
        assert!(worst <= 1e-12 && t_rec < 1.0 && l.ctrl.real(vr::E_P_NORM) < 0.2);
        if q0 == -1 && name.starts_with("120") {
            assert_eq!(init_jumps, 1.0, "eta(0) = 0.5 with q0 = -1 lies in the jump set");
        }
    }
}

// ---------------------------------------------------------------------------------------
// exact derivatives against independent checks

/// A small deterministic generator (xorshift) for random samples.
struct Rng(u64);
impl Rng {
    fn u(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn r(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.u()
    }
    fn v(&mut self, a: f64) -> [f64; 3] {
        [self.r(-a, a), self.r(-a, a), self.r(-a, a)]
    }
}

/// 8th-order central difference weights for the first derivative (offsets 1..=4).
const FD8: [f64; 4] = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];

fn fd8<const N: usize>(f: impl Fn(f64) -> [f64; N], h: f64) -> [f64; N] {
    let mut acc = [0.0; N];
    for (k, w) in FD8.iter().enumerate() {
        let t = (k + 1) as f64 * h;
        let (a, b) = (f(t), f(-t));
        for i in 0..N {
            acc[i] += w * (a[i] - b[i]);
        }
    }
    acc.map(|a| a / h)
}

fn axpy(x: &X<f64>, t: f64, d: &X<f64>) -> X<f64> {
    let a = |u: &[f64; 3], w: &[f64; 3]| -> [f64; 3] { std::array::from_fn(|i| u[i] + t * w[i]) };
    X {
        pt: a(&x.pt, &d.pt),
        vt: a(&x.vt, &d.vt),
        zeta: a(&x.zeta, &d.zeta),
        z: std::array::from_fn(|i| x.z[i] + t * d.z[i]),
        bh: a(&x.bh, &d.bh),
        a_d: a(&x.a_d, &d.a_d),
        j_d: a(&x.j_d, &d.j_d),
        psi: x.psi + t * d.psi,
        psi_dot: x.psi_dot + t * d.psi_dot,
    }
}

fn random_x(g: &mut Rng) -> (X<f64>, Extra) {
    let z0 = [g.r(-1.0, 1.0), g.r(-1.0, 1.0), g.r(-1.0, 1.0), g.r(-1.0, 1.0)];
    let n = z0.iter().map(|a| a * a).sum::<f64>().sqrt();
    let x = X {
        pt: g.v(1.5),
        vt: g.v(1.0),
        zeta: g.v(0.5),
        z: z0.map(|a| a / n),
        bh: [g.r(-1.0, 1.0), g.r(-1.0, 1.0), g.r(-0.3, 3.0)],
        a_d: g.v(0.3),
        j_d: g.v(0.3),
        psi: g.r(-3.0, 3.0),
        psi_dot: g.r(-0.5, 0.5),
    };
    let ex = Extra {
        omega: g.v(1.0),
        thh: [g.r(-0.3, 0.2), g.r(-0.12, 0.2), g.r(-0.3, 0.2)],
        s_d: g.v(0.3),
        psi_ddot: g.r(-0.5, 0.5),
    };
    (x, ex)
}

fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    let d = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt();
    let n = b.iter().map(|y| y * y).sum::<f64>().sqrt();
    d / n.max(1.0)
}

#[test]
fn saturation_jacobian_matches_closed_form() {
    let mut g = Rng(7);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let x = g.v(2.0);
        let s = v::dot(&x, &x).sqrt();
        if s < 0.05 {
            continue;
        }
        let phi = s.tanh() / s;
        let dphi = (s / s.cosh().powi(2) - s.tanh()) / (s * s);
        for k in 0..3 {
            let mut ek = [0.0; 3];
            ek[k] = 1.0;
            let ad = ad::eps(&law::sat(&ad::seed(&x, &ek)));
            let cf: [f64; 3] = std::array::from_fn(|i| phi * ek[i] + dphi / s * x[i] * x[k]);
            worst = worst.max(rel_err(&ad, &cf));
        }
    }
    // the series branch near 0: J(0) = I, continuity across |x| = 1e-4
    let j0 = ad::eps(&law::sat(&ad::seed(&[0.0; 3], &[1.0, 0.0, 0.0])));
    assert_eq!(j0, [1.0, 0.0, 0.0]);
    for s in [0.99999e-4, 0.5e-4, 1e-6] {
        let a = law::sat(&[s, 0.0, 0.0])[0] / s;
        assert!((a - s.tanh() / s).abs() < 1e-15, "series branch at {s}");
    }
    println!("J(x) AD vs closed form: worst relative error {worst:.2e}");
    assert!(worst < 1e-14);
}

#[test]
fn desired_angular_velocity_matches_rd_transpose_rd_dot() {
    // omega_d = A(w) w' (eq. 18) against vee(R_d^T R_d') with R_d' by 8th-order differences
    let p = Params::paper();
    let mut g = Rng(11);
    let mut worst: f64 = 0.0;
    for _ in 0..50 {
        let (x, _) = random_x(&mut g);
        let c = law::core(&p, 1.0, &x);
        let du = g.v(2.0);
        let om = {
            let m = v::from_cols(&c.m_cols);
            v::add(&v::mat(&m, &du), &c.bnu)
        };
        let u = c.u;
        let rd_of = |t: f64| -> [f64; 9] {
            let ut: [f64; 3] = std::array::from_fn(|i| u[i] + t * du[i]);
            let r = law::desired_rotation(&ut, x.psi + t * x.psi_dot);
            std::array::from_fn(|k| r[k / 3][k % 3])
        };
        let d = fd8(rd_of, 1e-2);
        let r = rd_of(0.0);
        // (R^T R')_{ij} = sum_k R_ki R'_kj; omega = (m32, m13, m21)
        let m = |i: usize, j: usize| (0..3).map(|k| r[3 * k + i] * d[3 * k + j]).sum::<f64>();
        let fdw = [m(2, 1), m(0, 2), m(1, 0)];
        worst = worst.max(rel_err(&om, &fdw));
        // R_d is a rotation whose third column is rho and whose first column heads along nu_d
        let rd = law::desired_rotation(&u, x.psi);
        let nu = [x.psi.cos(), x.psi.sin()];
        let head = rd[0][0] * nu[1] - rd[1][0] * nu[0];
        assert!(head.abs() < 1e-12 && rd[0][0] * nu[0] + rd[1][0] * nu[1] > 0.0);
    }
    println!("omega_d AD vs vee(R_d^T R_d'), FD8: worst relative error {worst:.2e}");
    assert!(worst < 1e-10);
}

#[test]
fn w_gamma_and_n_match_independent_differentiation() {
    let p = Params::paper();
    let mut g = Rng(3);
    let (mut w_worst, mut g_worst, mut n_worst): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for q in [1.0, -1.0] {
        for _ in 0..25 {
            let (x, ex) = random_x(&mut g);
            let out = law::law(&p, q, &x, &ex, true);
            let c = &out.core;
            let alpha_along = |d: &X<f64>| fd8(|t| law::core(&p, q, &axpy(&x, t, d)).alpha, 1e-3);
            // W^T columns (eq. 27): derivative of alpha_q along the b~ directions
            for k in 0..3 {
                let mut d = X::zero();
                d.vt[k] = 1.0 / p.m;
                let mu = v::mat(&v::from_cols(&c.m_cols), &c.uxi_cols[k]);
                let tz = law::t_z(&x.z, &v::mat(&c.rd, &mu));
                d.z = tz.map(|a| -a / p.m);
                w_worst = w_worst.max(rel_err(&out.w_t[k], &alpha_along(&d)));
            }
            // gamma_q (eq. 33): derivative along the known vector field
            let om_known = v::add(&v::mat(&v::from_cols(&c.m_cols), &v::add(&out.bh_dot, &c.n)), &c.bnu);
            let d = X {
                pt: x.vt,
                vt: c.vtd_hat,
                zeta: c.zd,
                z: law::t_z(&x.z, &v::mat(&c.rd, &v::sub(&ex.omega, &om_known))),
                bh: out.bh_dot,
                a_d: x.j_d,
                j_d: ex.s_d,
                psi: x.psi_dot,
                psi_dot: ex.psi_ddot,
            };
            g_worst = g_worst.max(rel_err(&out.gamma, &alpha_along(&d)));
            // N: the known part of u' (b-hat frozen)
            let mut dn = d;
            dn.bh = [0.0; 3];
            let fu = fd8(|t| law::force(&p, &axpy(&x, t, &dn)).0, 1e-3);
            n_worst = n_worst.max(rel_err(&c.n, &fu));
        }
    }
    println!("AD vs FD8 of alpha_q: W worst {w_worst:.2e}, gamma_q worst {g_worst:.2e}; N vs FD8 of u: {n_worst:.2e}");
    assert!(w_worst < 1e-10 && g_worst < 1e-10 && n_worst < 1e-10);
}

#[test]
fn quaternion_kinematics_t_z_is_the_derivative_of_r_z() {
    // d/dt R(z) = R(z) (x)_x for z' = T(z) x: the sign convention of eq. (19) used here
    let mut g = Rng(5);
    for _ in 0..20 {
        let (x, _) = random_x(&mut g);
        let w = g.v(1.0);
        let zd = law::t_z(&x.z, &w);
        let a = g.v(1.0);
        let lhs = fd8(
            |t| {
                let z: [f64; 4] = std::array::from_fn(|i| x.z[i] + t * zd[i]);
                law::rot_z(&z, &a)
            },
            1e-3,
        );
        let rhs = law::rot_z(&x.z, &v::cross(&w, &a));
        assert!(rel_err(&lhs, &rhs) < 1e-10, "{lhs:?} vs {rhs:?}");
    }
}

// ---------------------------------------------------------------------------------------
// projection, jumps, Lyapunov function

#[test]
fn projection_keeps_estimates_in_the_box_and_satisfies_lemma_1() {
    let p = Params::paper();
    let mut g = Rng(99);
    for _ in 0..5000 {
        // estimate in the box, a third of the components on a bound
        let s: [f64; 3] = std::array::from_fn(|i| match (g.u() * 3.0) as u32 {
            0 => p.b_lo[i],
            1 => p.b_hi[i],
            _ => g.r(p.b_lo[i], p.b_hi[i]),
        });
        let sigma = g.v(5.0);
        let d = law::proj(&sigma, &s, &p.b_lo, &p.b_hi);
        for i in 0..3 {
            let outward = (s[i] >= p.b_hi[i] && d[i] > 0.0) || (s[i] <= p.b_lo[i] && d[i] < 0.0);
            assert!(!outward);
            assert!(d[i] == sigma[i] || d[i] == 0.0);
        }
        // Lemma 1 (eq. 8) for a true b in the box
        let b: [f64; 3] = std::array::from_fn(|i| g.r(p.b_lo[i], p.b_hi[i]));
        let bt = v::sub(&b, &s);
        let l = |w: &[f64; 3]| -(0..3).map(|i| bt[i] * w[i] / p.gamma[i]).sum::<f64>();
        assert!(l(&d) <= l(&sigma) + 1e-12);
    }
    // the integrator with random rates: estimates never leave the box
    let table = Table::new(HybridAdaptive::variables()).unwrap();
    let s = table.start_store();
    let mut st = St {
        zeta: [0.0; 3],
        bh: [0.9, -0.95, 2.9],
        thh: [0.19, -0.11, -0.29],
        z: [1.0, 0.0, 0.0, 0.0],
        q: 1.0,
        jumps: 0.0,
    };
    let mut inp = s.clone();
    for _ in 0..300 {
        // random measured states push the estimates around
        inp.set_vec3(vr::P, g.v(3.0));
        inp.set_vec3(vr::V, g.v(3.0));
        inp.set_vec3(vr::OMEGA, g.v(5.0));
        HybridAdaptive::rk4(&p, &mut st, &inp, 0.05);
        for i in 0..3 {
            assert!(p.b_lo[i] <= st.bh[i] && st.bh[i] <= p.b_hi[i], "{:?}", st.bh);
            assert!(p.th_lo[i] <= st.thh[i] && st.thh[i] <= p.th_hi[i], "{:?}", st.thh);
        }
    }
}

#[test]
fn jump_changes_v_by_4_kz_q_psi_and_decreases_it_in_the_jump_set() {
    let p = Params::paper();
    let mut g = Rng(17);
    let (b, th) = ([0.3, -0.2, 1.7], [0.05, 0.0, -0.02]);
    let mut worst: f64 = 0.0;
    let mut in_d = 0;
    for _ in 0..200 {
        let (x, ex) = random_x(&mut g);
        for q in [1.0, -1.0] {
            let a = law::law(&p, q, &x, &ex, false);
            let bq = law::law(&p, -q, &x, &ex, false);
            assert!(
                (a.psi_jump - bq.psi_jump).abs() < 1e-12 * a.psi_jump.abs().max(1.0),
                "Psi depends on q"
            );
            let vq = law::lyapunov(&p, q, &x, &ex, &a.alpha, &b, &th);
            let vmq = law::lyapunov(&p, -q, &x, &ex, &bq.alpha, &b, &th);
            let jump = vmq - vq;
            worst = worst.max((jump - 4.0 * p.kz * q * a.psi_jump).abs() / vq.max(1.0));
            if q * a.psi_jump <= -p.delta {
                in_d += 1;
                assert!(jump <= -4.0 * p.kz * p.delta * (1.0 - 1e-12), "jump {jump}");
            }
        }
    }
    println!("V(x,-q) - V(x,q) vs 4 kz q Psi: worst relative error {worst:.2e}; {in_d} samples in D");
    assert!(worst < 1e-12 && in_d > 10);
}

#[test]
fn gain_condition_36_is_checked_at_initialization() {
    let p = Params::paper();
    let (lhs, c) = p.gain_condition(0.125);
    assert!((lhs - 13.2).abs() < 1e-12 && (c - (1.4 * (9.81 - 0.125) - 0.3)).abs() < 1e-12 && lhs < c);
    assert!(Local::<HybridAdaptive>::new(|_| {}).is_ok());
    let err = Local::<HybridAdaptive>::new(|s| s.real[vr::K as usize + 2] = 3.4).err();
    match err {
        Some(ModelError::Error(m)) => assert!(m.contains("eq. 36"), "{m}"),
        other => panic!("expected ModelError::Error, got {other:?}"),
    }
    let err = Local::<HybridAdaptive>::new(|s| s.real[vr::B_MIN as usize + 2] = -14.0).err();
    assert!(matches!(err, Some(ModelError::Error(m)) if m.contains("eq. 10")));
}

#[test]
fn save_load_restores_the_controller_state() {
    let mut l = Loop::new(
        paper_plant,
        |s| s.integer[reference::vr::TRAJECTORY as usize] = 3,
        true_values,
    )
    .unwrap();
    let h = 1e-3;
    for _ in 0..500 {
        l.step(h).unwrap();
    }
    let mut w = StateWriter::new();
    l.ctrl.model.save(&mut w);
    let bytes = w.into_bytes();
    let saved = l.ctrl.model.state();
    let store = l.ctrl.store.clone();
    for _ in 500..700 {
        l.step(h).unwrap();
    }
    assert_ne!(l.ctrl.model.state(), saved);
    l.ctrl.model.load(&mut StateReader::new(&bytes)).unwrap();
    assert_eq!(l.ctrl.model.state(), saved);
    l.ctrl.store = store;
    let f0 = l.ctrl.store.real[vr::F as usize];
    l.ctrl.model.outputs(&l.ctrl.cfg, &mut l.ctrl.store, 0.5);
    assert_eq!(l.ctrl.store.real[vr::F as usize], f0);
}
