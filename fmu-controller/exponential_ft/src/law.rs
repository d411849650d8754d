//! The control law of seed 001, first talk (Warier, Sanyal, Sukumar, Prabhakaran, "Feedback
//! tracking control schemes for a class of underactuated vehicles in SE(3)"), NED world
//! frame, FRD body frame, thrust `f > 0` along `-b3`:
//!
//! ```text
//! b' = v,  m v' = m g e3 - f R e3,  R' = R hat(Omega),  J Omega' = J Omega x Omega + tau
//! ```
//!
//! ## Translational errors and the dynamic extension (seed 001, first talk, eq. 2)
//!
//! ```text
//! b~ = b - b_d,   v~ = v - v_d,   a~ = v~' = g e3 - (f/m) R e3 - v_d'
//! ```
//!
//! `a~` is computed from the model with the controller's own thrust state `f` (it is
//! exact for the plant and needs no acceleration measurement, and keeps the loop free of
//! algebraic dependencies). Differentiating once more, with `R' e3 = R (Omega x e3)`:
//!
//! ```text
//! m a~' = -f' R e3 - f R (Omega x e3) - m v_d''
//! m (a~ + alpha v~)' = -m (v_d'' + alpha v_d') + alpha m g e3 - (f' + alpha f) R e3 - f R (Omega x e3)
//! ```
//!
//! (the second line adds `alpha m a~ = alpha (m g e3 - f R e3 - m v_d')`). This fixes the
//! sign that the seed writes inconsistently: the term is `+ alpha v_d'`, as in the
//! theorem's `f'` line; the `- alpha v_d'` of the printed `Omega_(1), Omega_(2)` line and
//! of `Omega^d` is a transcription slip (seed README). With
//!
//! ```text
//! W := m (zeta (a~ + alpha v~) + lambda (v~ + alpha b~)) - m (v_d'' + alpha v_d') + alpha m g e3
//! ```
//!
//! the closed loop `m (a~ + alpha v~)' = -m (zeta (a~ + alpha v~) + lambda (v~ + alpha b~))`
//! holds iff `(f' + alpha f) R e3 + f R (Omega x e3) = W`. In the body frame, with
//! `Omega x e3 = (Omega_2, -Omega_1, 0)` and `w := R^T W`:
//!
//! ```text
//! e3 row:    f' = -alpha f + w . e3                                 (theorem, f' line)
//! e1, e2:    f Omega_2 = w_1,  -f Omega_1 = w_2  <=>  (Omega_1, Omega_2, 0) = (1/f) e3 x w
//! ```
//!
//! so `Omega^d = (1/f) e3 x R^T W` (third component 0: "yaw rate stabilized to zero"). Then
//! `(d/dt + alpha)(d^2/dt^2 + zeta d/dt + lambda) b~ = 0`, the seed's eq. (3).
//!
//! `f` is the state of the dynamic extension. Since `a~` contains `-f R e3/m`, `f'` is affine
//! in `f` with slope `-(alpha + zeta)`: `f' = c(t) - (alpha + zeta) f`. [`advance_thrust`]
//! integrates it exactly over a step for a forcing `c` extended to first order from the model
//! (`c' = f'' + (alpha + zeta) f'`, [`f_ddot_raw`]); [`advance_thrust_held`] is the plain
//! zero-order-hold version.
//!
//! ## Omega^d' analytically
//!
//! ```text
//! a~'  = -(f' R e3 + f R (Omega x e3))/m - v_d''            (model, measured Omega)
//! W'   = m (zeta (a~' + alpha a~) + lambda (a~ + alpha v~)) - m (v_d''' + alpha v_d'')
//! w'   = -Omega x w + R^T W'
//! Omega^d' = (e3 x w' - f' Omega^d) / f
//! ```
//!
//! with `v_d' = a_d`, `v_d'' = j_d`, `v_d''' = s_d` from the reference (no numerical
//! differentiation; the tests compare with finite differences).
//!
//! ## Finite-time angular-velocity tracking (seed 001, first talk, theorem and eq. 4)
//!
//! ```text
//! e_Omega = Omega - Omega^d
//! tau = -(J Omega) x Omega + J Omega^d' - L e_Omega / (e_Omega^T L e_Omega)^(1 - 1/p)
//! ```
//!
//! gives `J e_Omega' = -L e / (e^T L e)^(1-1/p)`, so `V_rot = 1/2 e^T J e` obeys
//! `V_rot' = -(e^T L e)^(1/p) <= -(c V_rot)^(1/p)`, `c = 2 lambda_min(L)/lambda_max(J)`, and
//! `e_Omega = 0` after at most `T = V_rot(0)^(1-1/p) / ((1 - 1/p) c^(1/p))`.
//!
//! ## Degenerate thrust
//!
//! `Omega^d` divides by `f`. Below `f_eps` the division uses `f_eps` (and `f' = 0` in
//! `Omega^d'`), which keeps every output finite; it never happens on the seed's helix.

use nalgebra::{Matrix3, Vector3};
use plant_physics::RigidBodyState;

/// Physical parameters and gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Mass \[kg\].
    pub m: f64,
    /// Gravitational acceleration along +e3 \[m/s^2\].
    pub g: f64,
    /// Inertia about the centre of mass, body frame \[kg m^2\].
    pub j: Matrix3<f64>,
    /// `alpha > 0` \[1/s\].
    pub alpha: f64,
    /// `zeta > 0` \[1/s\].
    pub zeta: f64,
    /// `lambda > 0` \[1/s^2\].
    pub lambda: f64,
    /// Finite-time gain `L`, symmetric positive definite.
    pub l: Matrix3<f64>,
    /// Finite-time exponent `p` in (1, 2).
    pub p: f64,
    /// Smallest thrust used as a divisor in `Omega^d` \[N\].
    pub f_eps: f64,
    /// Thrust-state clip `[f_min, f_max]` \[N\] (`None`: unclipped, as in the paper).
    pub thrust_limits: Option<(f64, f64)>,
}

impl Params {
    /// Seed 001 vehicle (m = 4.34 kg, J = diag(0.0820, 0.0845, 0.1377) kg m^2) with the
    /// default gains of this FMU (the seed's slides do not print gains).
    pub fn seed001() -> Self {
        Params {
            m: 4.34,
            g: 9.81,
            j: Matrix3::from_diagonal(&Vector3::new(0.0820, 0.0845, 0.1377)),
            alpha: 2.0,
            zeta: 4.0,
            lambda: 5.0,
            l: Matrix3::identity(),
            p: 1.25,
            f_eps: 1e-3 * 4.34 * 9.81,
            thrust_limits: None,
        }
    }
}

/// Reference (the reference FMU's outputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// Desired position, velocity, acceleration, jerk, snap, NED \[m/s^k\].
    pub x: [Vector3<f64>; 5],
}

impl Reference {
    /// Hover at `p`.
    pub fn hover(p: Vector3<f64>) -> Self {
        let z = Vector3::zeros();
        Reference { x: [p, z, z, z, z] }
    }
}

/// Everything the controller computes at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Output {
    /// `f'` of the dynamic extension (0 while a thrust limit holds it) \[N/s\].
    pub f_dot: f64,
    /// Control moment, body frame \[N m\].
    pub tau: Vector3<f64>,
    /// `b~` \[m\].
    pub e_b: Vector3<f64>,
    /// `v~` \[m/s\].
    pub e_v: Vector3<f64>,
    /// `a~` (model) \[m/s^2\].
    pub e_a: Vector3<f64>,
    /// `v~ + alpha b~` \[m/s\].
    pub sigma: Vector3<f64>,
    /// `a~ + alpha v~` \[m/s^2\].
    pub sigma_dot: Vector3<f64>,
    /// `Omega^d`, body frame \[rad/s\].
    pub omega_d: Vector3<f64>,
    /// `Omega^d'` \[rad/s^2\].
    pub omega_d_dot: Vector3<f64>,
    /// `e_Omega = Omega - Omega^d` \[rad/s\].
    pub e_omega: Vector3<f64>,
    /// `V_rot = 1/2 e_Omega^T J e_Omega` (seed 001, first talk, eq. 4) \[J\].
    pub v_rot: f64,
    /// Angle between the body axis `R e3` and the direction `g e3 - a_d` that `a~ = 0` needs \[rad\].
    pub thrust_angle: f64,
    /// `f < f_eps`: the `Omega^d` division used `f_eps`.
    pub small_thrust: bool,
}

/// `L e / (e^T L e)^(1 - 1/p)`, and 0 at `e = 0` (its continuous extension: the norm is
/// `O(|e|^(2/p - 1))`).
pub fn ft_term(l: &Matrix3<f64>, e: &Vector3<f64>, p: f64) -> Vector3<f64> {
    let le = l * e;
    let q = e.dot(&le);
    if q > 0.0 {
        le / q.powf(1.0 - 1.0 / p)
    } else {
        Vector3::zeros()
    }
}

/// `W` of the module docs (world frame) for thrust state `f`, with `a~`, `v~ + alpha b~`,
/// `a~ + alpha v~` \[N\].
fn w_world(k: &Params, x: &RigidBodyState, d: &Reference, f: f64) -> [Vector3<f64>; 5] {
    let e3 = Vector3::z();
    let mg = k.m * k.g;
    let r3 = x.r.column(2).into_owned();
    let e_b = x.p - d.x[0];
    let e_v = x.v - d.x[1];
    // written as force/m so that exact hover gives exactly 0
    let e_a = (e3 * mg - r3 * f) / k.m - d.x[2];
    let sigma = e_v + e_b * k.alpha;
    let sigma_dot = e_a + e_v * k.alpha;
    let w = (sigma_dot * k.zeta + sigma * k.lambda - d.x[3] - d.x[2] * k.alpha) * k.m + e3 * (k.alpha * mg);
    [w, e_a, sigma, sigma_dot, e_b]
}

/// `f' = -alpha f + (R^T W) . e3` before any thrust limit \[N/s\].
pub fn f_dot_raw(k: &Params, x: &RigidBodyState, d: &Reference, f: f64) -> f64 {
    let w = w_world(k, x, d, f)[0];
    -k.alpha * f + x.r.column(2).dot(&w)
}

/// `f''` along the plant's motion (model acceleration, measured `Omega`, the reference's
/// jerk and snap) when `f' = f'_raw`: `f'' = -alpha f' + (R e3)' . W + R e3 . W'` \[N/s^2\].
pub fn f_ddot_raw(k: &Params, x: &RigidBodyState, d: &Reference, f: f64) -> f64 {
    let e3 = Vector3::z();
    let [w, e_a, _, sigma_dot, _] = w_world(k, x, d, f);
    let r3 = x.r.column(2).into_owned();
    let r3_dot = x.r * x.omega.cross(&e3);
    let f_dot = -k.alpha * f + r3.dot(&w);
    let e_a_dot = -(r3 * f_dot + r3_dot * f) / k.m - d.x[3];
    let w_dot = ((e_a_dot + e_a * k.alpha) * k.zeta + sigma_dot * k.lambda - d.x[4] - d.x[3] * k.alpha) * k.m;
    -k.alpha * f_dot + r3_dot.dot(&w) + r3.dot(&w_dot)
}

/// The thrust state after `dt` with the inputs held (zero-order hold): `f' = c - (alpha +
/// zeta) f` is affine in `f` (`a~` contains `-f R e3/m`), so
/// `f(dt) = f + f'(f) (1 - exp(-r dt)) / r`, `r = alpha + zeta`, exactly; then the clip.
pub fn advance_thrust_held(k: &Params, x: &RigidBodyState, d: &Reference, f: f64, dt: f64) -> f64 {
    let rate = k.alpha + k.zeta;
    let e = -(-rate * dt).exp_m1();
    clip(k, f + f_dot_raw(k, x, d, f) * e / rate)
}

/// The thrust state after `dt`, with the forcing `c(s) = f' + (alpha + zeta) f` of the affine
/// equation `f' = c(s) - r f` extended to first order over the step: `c(s) = c_0 + c_1 s`, with
/// `c_1 = f'' + r f'` from [`f_ddot_raw`] (the inputs' drift predicted from the model and the
/// reference's derivatives, the same information `Omega^d'` uses). The exact solution is
/// `f(dt) = f + f' E / r + c_1 (dt - E / r) / r`, `E = 1 - exp(-r dt)`; then the clip. Its
/// local error is `O(dt^3)` where the held-input update's is `O(dt^2)`.
pub fn advance_thrust(k: &Params, x: &RigidBodyState, d: &Reference, f: f64, dt: f64) -> f64 {
    let rate = k.alpha + k.zeta;
    let e = -(-rate * dt).exp_m1();
    let fd = f_dot_raw(k, x, d, f);
    let c1 = f_ddot_raw(k, x, d, f) + rate * fd;
    clip(k, f + fd * e / rate + c1 * (dt - e / rate) / rate)
}

fn clip(k: &Params, f: f64) -> f64 {
    match k.thrust_limits {
        Some((lo, hi)) => f.clamp(lo, hi),
        None => f,
    }
}

/// The complete law of the module docs for thrust state `f`.
pub fn control(k: &Params, x: &RigidBodyState, d: &Reference, f: f64) -> Output {
    let e3 = Vector3::z();
    let m = k.m;
    let [w, e_a, sigma, sigma_dot, e_b] = w_world(k, x, d, f);
    let e_v = x.v - d.x[1];
    let r3 = x.r.column(2).into_owned();
    let raw = -k.alpha * f + r3.dot(&w);
    let f_dot = match k.thrust_limits {
        Some((lo, _)) if f <= lo && raw < 0.0 => 0.0,
        Some((_, hi)) if f >= hi && raw > 0.0 => 0.0,
        _ => raw,
    };
    let small_thrust = f < k.f_eps || f.is_nan();
    let (fs, fs_dot) = if small_thrust { (k.f_eps, 0.0) } else { (f, f_dot) };
    let w_b = x.r.transpose() * w;
    let omega_d = e3.cross(&w_b) / fs;
    // derivatives (module docs)
    let r3_dot = x.r * x.omega.cross(&e3);
    let e_a_dot = -(r3 * f_dot + r3_dot * f) / m - d.x[3];
    let sigma_ddot = e_a_dot + e_a * k.alpha;
    let w_dot = (sigma_ddot * k.zeta + sigma_dot * k.lambda - d.x[4] - d.x[3] * k.alpha) * m;
    let w_b_dot = -x.omega.cross(&w_b) + x.r.transpose() * w_dot;
    let omega_d_dot = (e3.cross(&w_b_dot) - omega_d * fs_dot) / fs;
    let e_omega = x.omega - omega_d;
    let tau = x.omega.cross(&(k.j * x.omega)) + k.j * omega_d_dot - ft_term(&k.l, &e_omega, k.p);
    let need = e3 * k.g - d.x[2];
    let thrust_angle = r3.cross(&need).norm().atan2(r3.dot(&need));
    Output {
        f_dot,
        tau,
        e_b,
        e_v,
        e_a,
        sigma,
        sigma_dot,
        omega_d,
        omega_d_dot,
        e_omega,
        v_rot: 0.5 * e_omega.dot(&(k.j * e_omega)),
        thrust_angle,
        small_thrust,
    }
}

/// The initial thrust state that minimises `|a~(0)|`: `f0 = m (g e3 - a_d) . R e3`.
pub fn least_squares_thrust(k: &Params, x: &RigidBodyState, d: &Reference) -> f64 {
    let e3 = Vector3::z();
    (e3 * (k.m * k.g) - d.x[2] * k.m).dot(&x.r.column(2))
}
