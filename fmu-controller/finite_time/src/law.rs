//! The control law of seed 001, second talk (Prabhakaran, Sanyal, Warier, "Integrated
//! guidance and nonlinear feedback control of underactuated unmanned aerial vehicles in
//! SE(3)"), NED world frame, FRD body frame, thrust `f > 0` along `-b3`:
//!
//! ```text
//! b' = v,  m v' = m g e3 - f R e3,  R' = R hat(Omega),  J Omega' = J Omega x Omega + tau
//! ```
//!
//! ## Finite-time translational law (eq. 4-6)
//!
//! ```text
//! b~ = b - b_d,  v~ = v - v_d,  v~' = g e3 - v_d' - u  with  m u = f R e3          (eq. 4)
//! z  = b~ / (b~^T b~)^(1 - 1/p)                                                    (eq. 5)
//! u  = g e3 - v_d' + k z' + k b~ + k P (v~ + k z) / ((v~ + k z)^T P (v~ + k z))^(1 - 1/p)   (eq. 6)
//! ```
//!
//! With `V_tr = 1/2 (k b~^T b~ + sigma^T sigma)`, `sigma = v~ + k z` (eq. 11), and `m u = f R e3`:
//! `V_tr' = -k^2 b~ . z - k (sigma^T P sigma)^(1/p) = -k^2 |b~|^(2/p) - k (sigma^T P sigma)^(1/p)`.
//! `z' = (b~^T b~)^-(1-1/p) H(b~) v~` with `H` of eq. (10).
//!
//! **Regularisation (this FMU's, documented).** `z'` is unbounded as `b~ -> 0` with `v~ != 0`,
//! and the attitude command needs `u'` and `u''`, i.e. `z'''`. The norms are therefore
//! evaluated as `b~^T b~ + eps_b^2` and `sigma^T P sigma + eps_sigma^2` (both `eps` are
//! parameters; 0 gives the paper's law, whose terms are then set to 0 exactly at zero
//! error). The Lyapunov identity keeps its form: `V_tr' = -k^2 |b~|^2 / (|b~|^2 +
//! eps_b^2)^(1-1/p) - k sigma^T P sigma / (sigma^T P sigma + eps_sigma^2)^(1-1/p)`: finite-time
//! convergence into the `eps` balls, exponential inside.
//!
//! The thrust is `f = m u . R e3` (projection on the body axis, default) or `f = m |u|`.
//!
//! ## Desired attitude (eq. 7-8)
//!
//! ```text
//! r3d = R_d e3 = u / |u|                                                           (eq. 7)
//! s_d = (a2 + a3, a3 - a1, -a1 - a2) = r3d x (1, -1, 1),  r3d = (a1, a2, a3)        (eq. 8)
//! r2d = r3d x s_d / |r3d x s_d|,   r1d = r2d x r3d,   R_d = [r1d, r2d, r3d]
//! ```
//!
//! (`s_d` here is eq. 8's transverse vector, not the reference's snap input of the same
//! name.) Optionally (`heading = 1`) the reference heading `b1d` replaces `s_d`, which gives
//! `R_d = I` at hover with `b1d = e1`; eq. 8 gives a 45 degree heading at hover.
//! `Omega_d = (R_d^T R_d')^vee` and `Omega_d' = (R_d^T R_d'')^vee` (the other term of the
//! derivative, `R_d'^T R_d'`, is symmetric) come from the jets of `u` ([`crate::jet`]): `u`
//! depends on `b~, v~, v~', v~''` and `v_d', v_d'', v_d'''`, where
//! `v~' = g e3 - v_d' - (f/m) R e3` and `v~'' = -v_d'' - (f' R e3 + f R (Omega x e3))/m` (the
//! model with the commanded thrust and the measured `Omega`), and `f'` from `u'`. No numerical
//! differentiation.
//!
//! ## Finite-time attitude tracking on TSO(3) (eq. 9-10, 12)
//!
//! ```text
//! Q = R_d^T R,   omega = Omega - Q^T Omega_d   (so Q' = Q hat(omega))
//! s_K = sum_i K_i (Q^T e_i) x e_i = (K Q - Q^T K)^vee      (d/dt <K, I - Q> = omega . s_K)
//! w   = s_K' = sum_i K_i ((Q^T e_i) x omega) x e_i
//! z_K = s_K / (s_K^T s_K)^(1-1/p),  z_K' = H(s_K) w / (s_K^T s_K)^(1-1/p),
//! H(x) = I - 2 (1 - 1/p) x x^T / (x^T x)                                            (eq. 10)
//! Psi = omega + kappa z_K                                                          (eq. 10)
//! tau = J (Q^T Omega_d' - kappa z_K') + (Q^T Omega_d) x J (Q^T Omega_d - kappa z_K)
//!       + kappa J (z_K x Q^T Omega_d) + kappa (J (omega + Q^T Omega_d)) x z_K
//!       - k_p s_K - L Psi / (Psi^T L Psi)^(1-1/p)                                 (eq. 9)
//! ```
//!
//! The term `kappa J (omega + Q^T Omega_d) x z_K` is read as `kappa (J Omega) x z_K`: with it,
//! `J Psi' = X - k_p s_K - L Psi/(Psi^T L Psi)^(1-1/p)` with `Psi . X = 0` identically (the
//! gyroscopic remainder), so `V_rot = k_p <K, I - Q> + 1/2 Psi^T J Psi` has
//! `V_rot' = -k_p kappa s_K . z_K - (Psi^T L Psi)^(1/p)`. The seed's eq. (12) prints
//! `Psi^T J Psi` without the 1/2; with eq. (9)'s `-k_p s_K` only the 1/2 makes the cross terms
//! cancel, so the diagnostic `V_rot` uses it. `s_K^T s_K` is regularised with `eps_s^2` as above.

use nalgebra::{Matrix3, Vector3};
use plant_physics::RigidBodyState;
use plant_physics::so3;

use crate::jet::V;

/// How `R_d e2` is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Heading {
    /// Eq. (8): `s_d = r3d x (1, -1, 1)`.
    Seed,
    /// The reference heading `b1d` (with its derivatives).
    Reference,
}

/// Physical parameters and gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Mass \[kg\].
    pub m: f64,
    /// Gravitational acceleration along +e3 \[m/s^2\].
    pub g: f64,
    /// Inertia about the centre of mass, body frame \[kg m^2\].
    pub j: Matrix3<f64>,
    /// Translational gain `k > 0`.
    pub k: f64,
    /// Translational gain matrix `P`, symmetric positive definite.
    pub pm: Matrix3<f64>,
    /// Exponent `p` of eq. (5)-(6), in (1, 2).
    pub p_tr: f64,
    /// `kappa > 0` of eq. (9)-(10).
    pub kappa: f64,
    /// `k_p > 0` of eq. (9).
    pub kp: f64,
    /// Diagonal of `K` (distinct positive entries: a Morse function `<K, I - Q>`).
    pub kk: Vector3<f64>,
    /// `L`, symmetric positive definite.
    pub l: Matrix3<f64>,
    /// Exponent `p` of eq. (9)-(10), in (1, 2).
    pub p_att: f64,
    /// Regularisation of `|b~|` \[m\].
    pub eps_b: f64,
    /// Regularisation of `sigma^T P sigma`.
    pub eps_sigma: f64,
    /// Regularisation of `|s_K|`.
    pub eps_s: f64,
    /// Heading choice.
    pub heading: Heading,
    /// `f = m u . R e3` (true) or `f = m |u|`.
    pub projection: bool,
    /// Thrust clip `[f_min, f_max]` \[N\].
    pub thrust_limits: Option<(f64, f64)>,
}

impl Params {
    /// Seed 001 vehicle with this FMU's default gains (the seed prints none).
    pub fn seed001() -> Self {
        Params {
            m: 4.34,
            g: 9.81,
            j: Matrix3::from_diagonal(&Vector3::new(0.0820, 0.0845, 0.1377)),
            k: 1.0,
            pm: Matrix3::identity() * 1.5,
            p_tr: 1.25,
            kappa: 2.0,
            kp: 2.0,
            kk: Vector3::new(0.9, 1.0, 1.1),
            l: Matrix3::identity() * 0.5,
            p_att: 1.25,
            eps_b: 1e-3,
            eps_sigma: 1e-3,
            eps_s: 1e-3,
            heading: Heading::Seed,
            projection: true,
            thrust_limits: None,
        }
    }
}

/// Reference (the reference FMU's outputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// Desired position, velocity, acceleration, jerk, snap, NED \[m/s^k\].
    pub x: [Vector3<f64>; 5],
    /// Heading direction `b1d` and its two derivatives (used with [`Heading::Reference`]).
    pub b1d: [Vector3<f64>; 3],
}

impl Reference {
    /// Hover at `p` with `b1d = e1`.
    pub fn hover(p: Vector3<f64>) -> Self {
        let z = Vector3::zeros();
        Reference {
            x: [p, z, z, z, z],
            b1d: [Vector3::x(), z, z],
        }
    }
}

/// Which fallback was taken (both false in normal operation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Degenerate {
    /// `|u|` too small: `r3d = R e3`.
    pub force: bool,
    /// `|r3d x s_d|` too small: the transverse hint is a body axis.
    pub heading: bool,
}

/// Everything the controller computes at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Output {
    /// Thrust along `-b3` \[N\].
    pub f: f64,
    /// `f'` (from `u'`) \[N/s\].
    pub f_dot: f64,
    /// Control moment, body frame \[N m\].
    pub tau: Vector3<f64>,
    /// `b~` \[m\].
    pub e_b: Vector3<f64>,
    /// `v~` \[m/s\].
    pub e_v: Vector3<f64>,
    /// `z` of eq. (5).
    pub z: Vector3<f64>,
    /// `sigma = v~ + k z`.
    pub sigma: Vector3<f64>,
    /// `u` of eq. (6) and its first two derivatives \[m/s^2, m/s^3, m/s^4\].
    pub u: [Vector3<f64>; 3],
    /// `R_d`, `R_d'`, `R_d''`.
    pub r_d: [Matrix3<f64>; 3],
    /// `Omega_d` \[rad/s\].
    pub omega_d: Vector3<f64>,
    /// `Omega_d'` \[rad/s^2\].
    pub omega_d_dot: Vector3<f64>,
    /// `Q = R_d^T R`.
    pub q: Matrix3<f64>,
    /// `omega = Omega - Q^T Omega_d` \[rad/s\].
    pub omega_err: Vector3<f64>,
    /// `s_K(Q)`.
    pub s_k: Vector3<f64>,
    /// `z_K(Q)`.
    pub z_k: Vector3<f64>,
    /// `Psi = omega + kappa z_K` \[rad/s\].
    pub psi: Vector3<f64>,
    /// `<K, I - Q>`.
    pub phi: f64,
    /// Rotation angle of `Q` \[rad\].
    pub att_angle: f64,
    /// `V_tr` of eq. (11).
    pub v_tr: f64,
    /// `V_rot = k_p <K, I - Q> + 1/2 Psi^T J Psi` (eq. 12 with the 1/2, module docs).
    pub v_rot: f64,
    /// Fallbacks taken.
    pub degenerate: Degenerate,
}

/// `L e / (e^T L e)^(1 - 1/p)`, 0 at `e = 0`.
pub fn ft_term(l: &Matrix3<f64>, e: &Vector3<f64>, p: f64) -> Vector3<f64> {
    let le = l * e;
    let q = e.dot(&le);
    if q > 0.0 {
        le / q.powf(1.0 - 1.0 / p)
    } else {
        Vector3::zeros()
    }
}

/// `x (x^T M x + eps^2)^(-beta)` as a jet, 0 where the regularised norm is 0.
fn scaled(x: &V, mx: &V, eps: f64, beta: f64) -> V {
    let n = x.dot(mx).plus(eps * eps);
    if n.value() > 0.0 {
        mx.scale(&n.powf(-beta))
    } else {
        V::zero()
    }
}

/// `u` of eq. (6) as a jet, from the jets of `b~` (valid to order 3), `v~` and `v_d'`
/// (valid to order 2); the result is valid to order 2. Also `z` and `sigma` (values).
fn guidance(k: &Params, b: &V, v: &V, a_d: &V) -> (V, Vector3<f64>, Vector3<f64>) {
    let beta = 1.0 - 1.0 / k.p_tr;
    let z = scaled(b, b, k.eps_b, beta);
    let sigma = *v + z * k.k;
    let ps = scaled(&sigma, &sigma.left(&k.pm), k.eps_sigma, beta);
    let u = V::constant(Vector3::z() * k.g) - *a_d + z.d() * k.k + *b * k.k + ps * k.k;
    (u, z.value(), sigma.value())
}

/// Thrust from `u` (and `R e3`), with the clip; and whether the clip is active.
fn thrust(k: &Params, u: &Vector3<f64>, r3: &Vector3<f64>) -> (f64, bool) {
    let raw = if k.projection { k.m * u.dot(r3) } else { k.m * u.norm() };
    match k.thrust_limits {
        Some((lo, _)) if raw < lo => (lo, true),
        Some((_, hi)) if raw > hi => (hi, true),
        _ => (raw, false),
    }
}

/// Threshold on `|r3d x s_d|` below which the heading fallback is used.
const HEADING_EPS: f64 = 1e-9;

/// `R_d` with two derivatives from the jet of `u` and the heading, and the fallbacks.
pub fn desired_attitude(
    k: &Params,
    u: &V,
    b1d: &[Vector3<f64>; 3],
    r: &Matrix3<f64>,
) -> ([Matrix3<f64>; 3], Degenerate) {
    let mut degenerate = Degenerate::default();
    let r3d = if u.value().norm() > 1e-9 * (1.0 + k.g) {
        u.normalize()
    } else {
        degenerate.force = true;
        V::constant(r.column(2).into_owned())
    };
    let s = match k.heading {
        Heading::Seed => r3d.cross(&V::constant(Vector3::new(1.0, -1.0, 1.0))),
        Heading::Reference => V::from_derivs([b1d[0], b1d[1], b1d[2], Vector3::zeros()]),
    };
    let mut c = r3d.cross(&s);
    let cn = c.value().norm();
    if cn.is_nan() || cn <= HEADING_EPS {
        degenerate.heading = true;
        let hint = if r3d.value().cross(&r.column(0)).norm() > 1e-3 {
            r.column(0).into_owned()
        } else {
            r.column(1).into_owned()
        };
        c = r3d.cross(&V::constant(hint));
    }
    let r2d = c.normalize();
    let r1d = r2d.cross(&r3d);
    let (d1, d2, d3) = (r1d.derivs(), r2d.derivs(), r3d.derivs());
    let cols = |i: usize| Matrix3::from_columns(&[d1[i], d2[i], d3[i]]);
    ([cols(0), cols(1), cols(2)], degenerate)
}

/// `s_K(Q) = sum_i K_i (Q^T e_i) x e_i`.
pub fn s_k(kk: &Vector3<f64>, q: &Matrix3<f64>) -> Vector3<f64> {
    (0..3).fold(Vector3::zeros(), |acc, i| {
        let e = Vector3::ith(i, 1.0);
        acc + q.row(i).transpose().cross(&e) * kk[i]
    })
}

/// `s_K' = sum_i K_i ((Q^T e_i) x omega) x e_i` for `Q' = Q hat(omega)`.
pub fn s_k_dot(kk: &Vector3<f64>, q: &Matrix3<f64>, omega: &Vector3<f64>) -> Vector3<f64> {
    (0..3).fold(Vector3::zeros(), |acc, i| {
        let e = Vector3::ith(i, 1.0);
        acc + q.row(i).transpose().cross(omega).cross(&e) * kk[i]
    })
}

/// The complete law of the module docs.
pub fn control(k: &Params, x: &RigidBodyState, d: &Reference) -> Output {
    let e3 = Vector3::z();
    let z3 = Vector3::zeros();
    let r3 = x.r.column(2).into_owned();
    let r3_dot = x.r * x.omega.cross(&e3);
    let e_b = x.p - d.x[0];
    let e_v = x.v - d.x[1];
    let a_d = V::from_derivs([d.x[2], d.x[3], d.x[4], z3]);
    let jets = |ev1: Vector3<f64>, ev2: Vector3<f64>| {
        guidance(
            k,
            &V::from_derivs([e_b, e_v, ev1, ev2]),
            &V::from_derivs([e_v, ev1, ev2, z3]),
            &a_d,
        )
    };
    // pass 0: u (does not depend on v~', v~'')
    let (u0, _, _) = jets(z3, z3);
    let (f, clipped) = thrust(k, &u0.value(), &r3);
    let ev1 = e3 * k.g - d.x[2] - r3 * (f / k.m);
    // pass 1: u' (does not depend on v~'')
    let (u1, _, _) = jets(ev1, z3);
    let ud = u1.derivs();
    let f_dot = if clipped {
        0.0
    } else if k.projection {
        k.m * (ud[1].dot(&r3) + ud[0].dot(&r3_dot))
    } else {
        k.m * ud[0].dot(&ud[1]) / ud[0].norm().max(1e-300)
    };
    let ev2 = -d.x[3] - (r3 * f_dot + r3_dot * f) / k.m;
    // pass 2: u''
    let (u, z, sigma) = jets(ev1, ev2);
    let (r_d, degenerate) = desired_attitude(k, &u, &d.b1d, &x.r);
    let omega_d = so3::vee(&(r_d[0].transpose() * r_d[1]));
    let omega_d_dot = so3::vee(&(r_d[0].transpose() * r_d[2]));
    // attitude
    let beta = 1.0 - 1.0 / k.p_att;
    let q = r_d[0].transpose() * x.r;
    let a = q.transpose() * omega_d;
    let omega = x.omega - a;
    let s = s_k(&k.kk, &q);
    let w = s_k_dot(&k.kk, &q, &omega);
    let n = s.norm_squared() + k.eps_s * k.eps_s;
    let (z_k, z_k_dot) = if n > 0.0 {
        let g = n.powf(-beta);
        (s * g, (w - s * (2.0 * beta * s.dot(&w) / n)) * g)
    } else {
        (z3, z3)
    };
    let psi = omega + z_k * k.kappa;
    let jm = &k.j;
    let tau = jm * (q.transpose() * omega_d_dot - z_k_dot * k.kappa)
        + a.cross(&(jm * (a - z_k * k.kappa)))
        + jm * z_k.cross(&a) * k.kappa
        + (jm * x.omega).cross(&z_k) * k.kappa
        - s * k.kp
        - ft_term(&k.l, &psi, k.p_att);
    // diagnostics
    let phi = (0..3).map(|i| k.kk[i] * (1.0 - q[(i, i)])).sum::<f64>();
    let att_angle = (2.0 * so3::vee(&q).norm()).atan2(q.trace() - 1.0);
    Output {
        f,
        f_dot,
        tau,
        e_b,
        e_v,
        z,
        sigma,
        u: [u.derivs()[0], u.derivs()[1], u.derivs()[2]],
        r_d,
        omega_d,
        omega_d_dot,
        q,
        omega_err: omega,
        s_k: s,
        z_k,
        psi,
        phi,
        att_angle,
        v_tr: 0.5 * (k.k * e_b.norm_squared() + sigma.norm_squared()),
        v_rot: k.kp * phi + 0.5 * psi.dot(&(jm * psi)),
        degenerate,
    }
}
