//! The control law of seed 000 in NED (see the documentation fragment for the derivation).
//!
//! Plant (the `tailsitter` FMU): `m x'' = m g e3 + R f`, `J Omega' = J Omega x Omega +
//! r (-f2, f1, 0) + tau e3`, thrust axis `q = -R e3`, thrust point `+r b3`. Through the
//! Huygens centre of oscillation `y = x + l q`, `l = J1/(r m)` (eq. 3):
//!
//! ```text
//! m y'' = m g e3 + T q + alpha_y Omega3 R (Omega1, Omega2, 0)     T = -f3 - (J1/r)|Omega_12|^2, alpha_y = -J2/r   (eq. 4)
//! q'    = Omega1 r2 - Omega2 r1                                   r_i = R e_i                                      (eq. 6)
//! ```
//!
//! Law, in order of evaluation:
//!
//! ```text
//! e_x = y - y_d, e_v = y' - y_d'                                                        (errors of the flat output)
//! s   = k2 m e_v + k1 e_x,  z = (k1/k2) e_v + sigma1(s),  sigma_bar = -sigma2(z)        (eq. 26, per component)
//! f_d = m y_d'' - m g e3                                                                (eq. 25 in NED)
//! f^  = sigma_bar + f_d,   q_d = f^/|f^|                                                (eq. 24, 27)
//! T   = H(<f^, q>)                                                                      (eq. 28)
//! e_q = d1 Psi(q, q_d),  w = T(q, q_d) q_d' - k_q e_q                                   (eq. 10, 13, 18)
//! Omega_d = (<r2, w>, -<r1, w>),  e_Omega = (Omega1, Omega2) - Omega_d                  (eq. 19)
//! U_Delta = e_Omega/|e_Omega| or e_Omega/tol                                            (eq. 20)
//! U   = -alpha (<e_q, r2>, -<e_q, r1>) - k_Omega e_Omega + Omega_d' - U_Delta (|Omega| + |Omega|^2) Delta   (eq. 21)
//! tau = -(k3 + k4 (|U|^2 + Delta)) Omega3                                               (eq. 29)
//! f1  = (J1/r) U2,  f2 = -(J1/r) U1,  f3 = -(T + (J1/r)(Omega1^2 + Omega2^2))
//! ```
//!
//! `q_d'`, `q_d''` and `Omega_d'` are analytic: `f^'` and `f^''` follow from the chain rule
//! through the saturations with `y''` from eq. (4) at the current `T` and
//! `y''' = (T' q + T q')/m` (the derivative of the `Omega3` coupling term, which would need
//! the current torque, is left out: it vanishes on the invariant submanifold `Omega3 = 0`).

use nalgebra::{Matrix3, Vector3};

use crate::s2;
use crate::sat::{Saturation, SmoothClip};

/// Parameters of the law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Mass \[kg\].
    pub m: f64,
    /// Gravity along +e3 (down) \[m/s^2\].
    pub g: f64,
    /// Transverse moment of inertia \[kg m^2\].
    pub j1: f64,
    /// Axial moment of inertia \[kg m^2\].
    pub j2: f64,
    /// Distance of the thrust point from the centre of mass \[m\].
    pub r: f64,
    /// Position gain k1 \[N/m\] (eq. 26).
    pub k1: f64,
    /// Gain k2 \[1/s\] (eq. 26).
    pub k2: f64,
    /// Inner saturation sigma_1 (a1, b1) \[N\].
    pub sigma1: Saturation,
    /// Outer saturation sigma_2 (a2, b2) \[N\].
    pub sigma2: Saturation,
    /// The thrust law's smooth clip H \[N\] (eq. 28).
    pub h: SmoothClip,
    /// Reduced-attitude gain k_q \[1/s\] (eq. 17-19).
    pub kq: f64,
    /// Gain alpha of eq. (21) \[rad/s^2\].
    pub alpha: f64,
    /// Angular-velocity gain k_Omega \[1/s\] (eq. 21).
    pub komega: f64,
    /// Uncertainty bound Delta of eq. (7), (21), (29).
    pub delta: f64,
    /// Boundary layer of U_Delta \[rad/s\] (eq. 20).
    pub tol: f64,
    /// Axial gain k3 \[N m s/rad\] (eq. 29).
    pub k3: f64,
    /// Axial gain k4 (the seed's k2 in eq. 29, renamed: it is not the position gain).
    pub k4: f64,
    /// Cancel the gyroscopic coupling `(J1 - J2)/J1 Omega3 (Omega2, -Omega1)` exactly in the
    /// mapping to f1, f2 instead of leaving it to the robust term (default off: the seed's design).
    pub cancel_gyro: bool,
}

impl Params {
    /// Distance from the centre of mass to the Huygens centre of oscillation `J1/(r m)` \[m\].
    pub fn huygens_distance(&self) -> f64 {
        self.j1 / (self.r * self.m)
    }
}

/// The measured state (the plant's outputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Position of the centre of mass, NED \[m\].
    pub p: Vector3<f64>,
    /// Velocity, NED \[m/s\].
    pub v: Vector3<f64>,
    /// Attitude world_from_body.
    pub r: Matrix3<f64>,
    /// Body angular velocity \[rad/s\].
    pub omega: Vector3<f64>,
}

/// The desired flat output `y_d` with its derivatives 0..=4 (NED).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// `[y_d, y_d', y_d'', y_d''', y_d'''']`.
    pub y: [Vector3<f64>; 5],
}

impl Reference {
    /// Hovering at `y`.
    pub fn hover(y: Vector3<f64>) -> Self {
        let z = Vector3::zeros();
        Reference { y: [y, z, z, z, z] }
    }
}

/// Everything the law computes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Output {
    /// Thrust vector command, body frame FRD \[N\].
    pub f: Vector3<f64>,
    /// Axial torque command \[N m\].
    pub tau: f64,
    /// Pseudo-thrust T \[N\] (eq. 28).
    pub t: f64,
    /// Huygens centre of oscillation and its velocity (from the state).
    pub y: Vector3<f64>,
    /// Velocity of y.
    pub y_dot: Vector3<f64>,
    /// `e_x = y - y_d`.
    pub e_x: Vector3<f64>,
    /// `e_v = y' - y_d'`.
    pub e_v: Vector3<f64>,
    /// `f_d = m y_d'' - m g e3`.
    pub f_d: Vector3<f64>,
    /// Commanded thrust vector f^ (world) and its two derivatives.
    pub f_hat: [Vector3<f64>; 3],
    /// Thrust axis q = -R e3.
    pub q: Vector3<f64>,
    /// Desired thrust axis and its two derivatives.
    pub q_d: [Vector3<f64>; 3],
    /// Psi(q, q_d).
    pub psi: f64,
    /// e_q = d1 Psi.
    pub e_q: Vector3<f64>,
    /// Omega_d and its derivative.
    pub omega_d: [[f64; 2]; 2],
    /// e_Omega.
    pub e_omega: [f64; 2],
    /// U_Delta.
    pub u_delta: [f64; 2],
    /// U (commanded transverse angular acceleration).
    pub u: [f64; 2],
    /// The centre of mass that goes with the flat output on the reference:
    /// `x_d = y_d - l f_d/|f_d|` (flatness map).
    pub x_d: Vector3<f64>,
    /// `q` was antipodal to `q_d` (e_q undefined; a fixed tangent direction was used).
    pub antipodal: bool,
    /// `|f^|` was too small for a direction (the previous axis was kept).
    pub degenerate: bool,
}

/// A unit vector `b = u/|u|` and its first two derivatives from those of `u`.
fn unit_jet(u: &[Vector3<f64>; 3]) -> Option<[Vector3<f64>; 3]> {
    let n = u[0].norm();
    if n.is_nan() || n <= 1e-9 {
        return None;
    }
    let b = u[0] / n;
    let n1 = b.dot(&u[1]);
    let b1 = (u[1] - b * n1) / n;
    let n2 = b1.dot(&u[1]) + b.dot(&u[2]);
    let b2 = (u[2] - b1 * (2.0 * n1) - b * n2) / n;
    Some([b, b1, b2])
}

fn v2(a: [f64; 2]) -> nalgebra::Vector2<f64> {
    nalgebra::Vector2::new(a[0], a[1])
}

/// The law: thrust vector, axial torque and the intermediate quantities.
pub fn control(k: &Params, x: &State, d: &Reference) -> Output {
    let (m, g) = (k.m, k.g);
    let e3 = Vector3::z();
    let l = k.huygens_distance();
    let (r1, r2) = (x.r.column(0).into_owned(), x.r.column(1).into_owned());
    let q = -x.r.column(2).into_owned();
    let w = x.omega;
    // eq. (6): q' = Omega1 r2 - Omega2 r1
    let q_dot = r2 * w.x - r1 * w.y;
    let y = x.p + q * l;
    let y_dot = x.v + q_dot * l;
    let e_x = y - d.y[0];
    let e_v = y_dot - d.y[1];

    // eq. (25) in NED and its derivatives
    let f_d = d.y[2] * m - e3 * (m * g);
    let f_d1 = d.y[3] * m;
    let f_d2 = d.y[4] * m;

    // eq. (26): sigma_bar and the inner arguments, per component
    let c12 = k.k1 / k.k2;
    let s = e_v * (k.k2 * m) + e_x * k.k1;
    let sig1: [[f64; 3]; 3] = std::array::from_fn(|i| k.sigma1.eval(s[i]));
    let z = Vector3::from_fn(|i, _| c12 * e_v[i] + sig1[i][0]);
    let sig2: [[f64; 3]; 3] = std::array::from_fn(|i| k.sigma2.eval(z[i]));
    let sigma_bar = Vector3::from_fn(|i, _| -sig2[i][0]);
    let f_hat = sigma_bar + f_d;

    // eq. (28): pseudo-thrust
    let proj = f_hat.dot(&q);
    let [t, dt_ds, _] = k.h.eval(proj);

    // y'' from eq. (4) at the current T, then the first derivative of f^
    let coupling = x.r * Vector3::new(w.x, w.y, 0.0) * (-k.j2 / k.r * w.z);
    let y_acc = e3 * g + (q * t + coupling) / m;
    let e_a = y_acc - d.y[2];
    let s1 = e_a * (k.k2 * m) + e_v * k.k1;
    let z1 = Vector3::from_fn(|i, _| c12 * e_a[i] + sig1[i][1] * s1[i]);
    let f_hat1 = Vector3::from_fn(|i, _| -sig2[i][1] * z1[i]) + f_d1;

    // T' and y''' = (T' q + T q')/m, then the second derivative of f^
    let proj1 = f_hat1.dot(&q) + f_hat.dot(&q_dot);
    let t1 = dt_ds * proj1;
    let y_jerk = (q * t1 + q_dot * t) / m;
    let e_j = y_jerk - d.y[3];
    let s2v = e_j * (k.k2 * m) + e_a * k.k1;
    let z2 = Vector3::from_fn(|i, _| c12 * e_j[i] + sig1[i][2] * s1[i] * s1[i] + sig1[i][1] * s2v[i]);
    let f_hat2 = Vector3::from_fn(|i, _| -sig2[i][2] * z1[i] * z1[i] - sig2[i][1] * z2[i]) + f_d2;

    // eq. (27): desired thrust axis and its derivatives
    let (q_d, degenerate) = match unit_jet(&[f_hat, f_hat1, f_hat2]) {
        Some(j) => (j, false),
        None => ([q, Vector3::zeros(), Vector3::zeros()], true),
    };

    let att = attitude(k, &x.r, &w, &q_d);
    let (f, tau) = actuation(k, &w, &att.u, t);

    let x_d = match unit_jet(&[f_d, f_d1, f_d2]) {
        Some(j) => d.y[0] - j[0] * l,
        None => d.y[0],
    };

    Output {
        f,
        tau,
        t,
        y,
        y_dot,
        e_x,
        e_v,
        f_d,
        f_hat: [f_hat, f_hat1, f_hat2],
        q,
        q_d,
        psi: att.psi,
        e_q: att.e_q,
        omega_d: att.omega_d,
        e_omega: att.e_omega,
        u_delta: att.u_delta,
        u: att.u,
        x_d,
        antipodal: att.antipodal,
        degenerate,
    }
}

/// The reduced-attitude part, eq. (8)-(21).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attitude {
    /// Psi(q, q_d).
    pub psi: f64,
    /// e_q = d1 Psi.
    pub e_q: Vector3<f64>,
    /// Omega_d and its derivative.
    pub omega_d: [[f64; 2]; 2],
    /// e_Omega.
    pub e_omega: [f64; 2],
    /// U_Delta.
    pub u_delta: [f64; 2],
    /// U.
    pub u: [f64; 2],
    /// q = -q_d exactly.
    pub antipodal: bool,
}

/// Eq. (8)-(21): the commanded transverse angular acceleration U that makes the thrust axis
/// `q = -R e3` track `q_d` (given with its first two derivatives).
pub fn attitude(k: &Params, r: &Matrix3<f64>, w: &Vector3<f64>, q_d: &[Vector3<f64>; 3]) -> Attitude {
    let (r1, r2) = (r.column(0).into_owned(), r.column(1).into_owned());
    let q = -r.column(2).into_owned();
    let q_dot = r2 * w.x - r1 * w.y;
    let psi = s2::psi(&q, &q_d[0]);
    let c = q.dot(&q_d[0]).clamp(-1.0, 1.0);
    let (e_q, e_q_dot, antipodal) = match s2::d1_psi(&q, &q_d[0]) {
        Some(e) => {
            // e_q = (c q - q_d)/N, N = sqrt(2 (1 + c)) = |q + q_d|, N' = c'/N
            let nn = (q + q_d[0]).norm();
            let c_dot = q_dot.dot(&q_d[0]) + q.dot(&q_d[1]);
            let n_dot = c_dot / nn;
            let num = q * c - q_d[0];
            let num_dot = q * c_dot + q_dot * c - q_d[1];
            (e, num_dot / nn - num * (n_dot / (nn * nn)), false)
        }
        // the antipode: |e_q| -> 1 from every side; any tangent direction will do
        None => (r1, Vector3::zeros(), true),
    };
    // eq. (18): w = T(q, q_d) q_d' - k_q e_q, and its derivative
    let tq = s2::transport(&q, &q_d[0], &q_d[1]);
    let wv = tq - e_q * k.kq;
    let tq_dot = q_d[0].cross(&q_d[2]).cross(&q) + q_d[0].cross(&q_d[1]).cross(&q_dot);
    let wv_dot = tq_dot - e_q_dot * k.kq;
    let r1_dot = r * w.cross(&Vector3::x());
    let r2_dot = r * w.cross(&Vector3::y());
    // eq. (19)
    let omega_d = [r2.dot(&wv), -r1.dot(&wv)];
    let omega_d_dot = [r2_dot.dot(&wv) + r2.dot(&wv_dot), -r1_dot.dot(&wv) - r1.dot(&wv_dot)];
    let e_omega = [w.x - omega_d[0], w.y - omega_d[1]];
    // eq. (20), (21) with Omega~ = Omega
    let eo = v2(e_omega);
    let n_eo = eo.norm();
    let u_delta = if n_eo > k.tol { eo / n_eo } else { eo / k.tol };
    let wn = w.norm();
    let rho = (wn + wn * wn) * k.delta;
    let grad = nalgebra::Vector2::new(e_q.dot(&r2), -e_q.dot(&r1));
    let u = -grad * k.alpha - eo * k.komega + v2(omega_d_dot) - u_delta * rho;
    Attitude {
        psi,
        e_q,
        omega_d: [omega_d, omega_d_dot],
        e_omega,
        u_delta: [u_delta.x, u_delta.y],
        u: [u.x, u.y],
        antipodal,
    }
}

/// Eq. (29) and the map back to the thrust vector: `tau`, and `f` from `U` and the
/// pseudo-thrust `T`: `J1 Omega_12' = J1 U` needs `r f1 = J1 U2`, `-r f2 = J1 U1` (plus the
/// gyroscopic terms when cancelled), and `T = -f3 - (J1/r)|Omega_12|^2` gives `f3`.
pub fn actuation(k: &Params, w: &Vector3<f64>, u: &[f64; 2], t: f64) -> (Vector3<f64>, f64) {
    let un2 = u[0] * u[0] + u[1] * u[1];
    let tau = -(k.k3 + k.k4 * (un2 + k.delta)) * w.z;
    let a = k.j1 / k.r;
    let (mut f1, mut f2) = (a * u[1], -a * u[0]);
    if k.cancel_gyro {
        f1 -= (k.j2 - k.j1) / k.r * w.x * w.z;
        f2 += (k.j1 - k.j2) / k.r * w.y * w.z;
    }
    let f3 = -(t + a * (w.x * w.x + w.y * w.y));
    (Vector3::new(f1, f2, f3), tau)
}
