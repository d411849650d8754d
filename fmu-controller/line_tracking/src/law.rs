//! The control law of seed 003 sec. 3.1 ("Control design"), pure functions.
//!
//! Vertical plane (seed 003, "Control Design - vertical plane"):
//!
//! ```text
//! theta_d = arctan(k_theta z),   q_d = theta_d' = k_theta z' / (1 + k_theta^2 z^2)
//! z'  = -u_c sin(theta) + w cos(theta)
//! z'' = -(u_c cos(theta) + w sin(theta)) q + w' cos(theta),  m33 w' = m11 u_c q - d33 w
//! theta_d'' = k_theta z'' / (1 + k_theta^2 z^2) - 2 k_theta^3 z z'^2 / (1 + k_theta^2 z^2)^2
//! M = m55 theta_d'' - k_M1 m55 theta_e - k_M2 m55 q_e + (m11 - m33) u_c w + d55 q
//! ```
//!
//! which gives `theta_e'' + k_M2 theta_e' + k_M1 theta_e = 0` exactly on the seed's model.
//!
//! Horizontal plane (the seed's `Sigma_H1` is written with `psi_d` but the slides do not give it):
//! `y' = u_c sin(psi) + v cos(psi)` at `theta = 0`, so the mirror image of the vertical case (where
//! `z' = -u_c sin(theta) + ...` and `theta_d = +arctan(k_theta z)`) is
//!
//! ```text
//! psi_d = -arctan(k_psi y),   psi_d' = -k_psi y' / (1 + k_psi^2 y^2)
//! psi_d'' = -k_psi y'' / (1 + k_psi^2 y^2) + 2 k_psi^3 y y'^2 / (1 + k_psi^2 y^2)^2
//! r_d = cos(theta) psi_d'   (so that r = r_d gives psi' = r / cos(theta) = psi_d')
//! r_d' = cos(theta) psi_d'' - sin(theta) q psi_d'
//! ```
//!
//! With `theta = 0` and `r = r_d`, `v' = -m11/m22 u_c r_d - d22/m22 v` is then exactly the seed's
//! `Sigma_H1` second row `m11/m22 u_c k_psi / (1 + (k_psi y)^2) (u_c sin psi_d + v cos psi_d) - ...`,
//! the check that fixes the sign. The errors are `psi_e = wrap(psi - psi_d)`, `r_e = r - r_d`, and
//! the yaw law is the seed's "Step 1" as printed:
//!
//! ```text
//! alpha = -k_N1 psi_e
//! N = cos(theta) (-k_N2 (r_e - alpha) - (m11 - m22) u_c v + d66 r + m66 r_d') - m66 k_N1 r_e - psi_e
//! ```
//!
//! Everything is in the line frame: the line through `o` with azimuth `psi_l`, the seed's x axis.

/// Model data (the diagonal 5-DOF model) and gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Inertias with added mass m11, m22, m33 \[kg\], m55, m66 \[kg m^2\].
    pub m: [f64; 5],
    /// Linear damping d22, d33 \[N s/m\], d55, d66 \[N m s/rad\].
    pub d: [f64; 4],
    /// Constant surge speed \[m/s\].
    pub u_c: f64,
    /// Pitch and heading guidance gains \[1/m\].
    pub k_theta: f64,
    /// See [`Params::k_theta`].
    pub k_psi: f64,
    /// Pitch error gains k_M1 \[1/s^2\], k_M2 \[1/s\].
    pub k_m: [f64; 2],
    /// Yaw gains k_N1 \[1/s\], k_N2.
    pub k_n: [f64; 2],
    /// Line origin (NED) \[m\] and azimuth \[rad\].
    pub origin: [f64; 3],
    /// See [`Params::origin`].
    pub psi_l: f64,
}

/// Measured state (plant outputs, world frame).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// Position NED \[m\].
    pub p: [f64; 3],
    /// Pitch and yaw \[rad\].
    pub theta: f64,
    /// See [`State::theta`].
    pub psi: f64,
    /// Sway, heave \[m/s\], pitch and yaw rates \[rad/s\].
    pub v: f64,
    /// See [`State::v`].
    pub w: f64,
    /// See [`State::v`].
    pub q: f64,
    /// See [`State::v`].
    pub r: f64,
}

/// Controls and errors.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Output {
    /// Pitch moment M \[N m\].
    pub m: f64,
    /// Yaw moment N \[N m\].
    pub n: f64,
    /// Along-track, cross-track and vertical position in the line frame \[m\].
    pub x_e: f64,
    /// See [`Output::x_e`].
    pub y_e: f64,
    /// See [`Output::x_e`].
    pub z_e: f64,
    /// Desired pitch and heading (line frame) \[rad\].
    pub theta_d: f64,
    /// See [`Output::theta_d`].
    pub psi_d: f64,
    /// Errors theta_e, psi_e \[rad\], q_e, r_e \[rad/s\].
    pub theta_e: f64,
    /// See [`Output::theta_e`].
    pub q_e: f64,
    /// See [`Output::theta_e`].
    pub psi_e: f64,
    /// See [`Output::theta_e`].
    pub r_e: f64,
    /// Desired rates q_d, r_d \[rad/s\].
    pub q_d: f64,
    /// See [`Output::q_d`].
    pub r_d: f64,
}

/// The gain conditions of the seed: `k_theta < d33 / (3 m11 u_c)` (theorem of the vertical plane)
/// and `k_psi < d22 / (3 m11 u_c)` ("Step 2"), both gains positive, `u_c > 0`.
pub fn check_gains(p: &Params) -> Result<(), String> {
    let [m11, ..] = p.m;
    let [d22, d33, ..] = p.d;
    if !(p.u_c > 0.0 && p.u_c.is_finite()) {
        return Err(format!(
            "u_c = {} m/s must be positive (seed 003 sec. 3.1 assumes u_c > 0)",
            p.u_c
        ));
    }
    for (name, k, d, dn) in [("k_theta", p.k_theta, d33, "d33"), ("k_psi", p.k_psi, d22, "d22")] {
        let bound = d / (3.0 * m11 * p.u_c);
        if !(k > 0.0 && k < bound) {
            return Err(format!(
                "gain condition violated: {name} = {k} 1/m must satisfy 0 < {name} < {dn} / (3 m11 u_c) = {bound} 1/m \
                 ({dn} = {d}, m11 = {m11}, u_c = {}; seed 003 sec. 3.1)",
                p.u_c
            ));
        }
    }
    for (name, k) in [
        ("k_M1", p.k_m[0]),
        ("k_M2", p.k_m[1]),
        ("k_N1", p.k_n[0]),
        ("k_N2", p.k_n[1]),
    ] {
        if !(k > 0.0 && k.is_finite()) {
            return Err(format!("gain {name} = {k} must be positive (seed 003 sec. 3.1)"));
        }
    }
    Ok(())
}

/// The interval `(m11/m33 u_c^2 k^2, u_c k (d33/m33 - 2 m11/m33 u_c k))` of the weight `lambda_z`
/// of `V_z = lambda_z/2 z^2 + 1/2 w^2` in the proof; not empty iff `k < d33 / (3 m11 u_c)`.
pub fn lambda_interval(m11: f64, m33: f64, d33: f64, u_c: f64, k: f64) -> (f64, f64) {
    (
        m11 / m33 * u_c * u_c * k * k,
        u_c * k * (d33 / m33 - 2.0 * m11 / m33 * u_c * k),
    )
}

/// The proof's decay rate `c = min(u_c k lambda / sqrt(1 + (k R)^2), d33/m33)` of `V' <= -c V`.
pub fn decay_rate(m33: f64, d33: f64, u_c: f64, k: f64, lambda: f64, r: f64) -> f64 {
    (u_c * k * lambda / (1.0 + (k * r) * (k * r)).sqrt()).min(d33 / m33)
}

/// Wraps an angle to `[-pi, pi]`.
fn wrap(a: f64) -> f64 {
    marine::wrap_pi(a)
}

/// Guidance `arctan(k e)` for a position error `e` and its first two derivatives: returns
/// `(arctan(k e), k e' / (1 + k^2 e^2), k e'' / (1 + k^2 e^2) - 2 k^3 e e'^2 / (1 + k^2 e^2)^2)`.
pub fn atan_guidance(k: f64, e: [f64; 3]) -> [f64; 3] {
    let [e0, e1, e2] = e;
    let s = 1.0 + k * k * e0 * e0;
    [
        (k * e0).atan(),
        k * e1 / s,
        k * e2 / s - 2.0 * k * k * k * e0 * e1 * e1 / (s * s),
    ]
}

/// The law.
pub fn control(p: &Params, x: &State) -> Output {
    let [m11, m22, m33, m55, m66] = p.m;
    let [d22, d33, d55, d66] = p.d;
    let u = p.u_c;
    let (sl, cl) = p.psi_l.sin_cos();
    let dn = x.p[0] - p.origin[0];
    let de = x.p[1] - p.origin[1];
    let x_e = cl * dn + sl * de;
    let y = -sl * dn + cl * de;
    let z = x.p[2] - p.origin[2];
    let psi = wrap(x.psi - p.psi_l);
    let (st, ct) = x.theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    let (v, w, q, r) = (x.v, x.w, x.q, x.r);
    // model rates that do not depend on M or N
    let v_dot = (-m11 * u * r - d22 * v) / m22;
    let w_dot = (m11 * u * q - d33 * w) / m33;
    let psi_dot = r / ct;

    // vertical plane
    let z1 = -u * st + w * ct;
    let z2 = -(u * ct + w * st) * q + w_dot * ct;
    let [theta_d, q_d, theta_d_ddot] = atan_guidance(p.k_theta, [z, z1, z2]);
    let theta_e = x.theta - theta_d;
    let q_e = q - q_d;
    let m = m55 * theta_d_ddot - p.k_m[0] * m55 * theta_e - p.k_m[1] * m55 * q_e + (m11 - m33) * u * w + d55 * q;

    // horizontal plane
    let y1 = u * sp * ct + v * cp + w * st * sp;
    let y2 = u * (cp * psi_dot * ct - sp * st * q) + v_dot * cp - v * sp * psi_dot
        + w_dot * st * sp
        + w * (ct * q * sp + st * cp * psi_dot);
    let [g0, g1, g2] = atan_guidance(p.k_psi, [y, y1, y2]);
    let (psi_d, psi_d_dot, psi_d_ddot) = (-g0, -g1, -g2);
    let r_d = ct * psi_d_dot;
    let r_d_dot = ct * psi_d_ddot - st * q * psi_d_dot;
    let psi_e = wrap(psi - psi_d);
    let r_e = r - r_d;
    let alpha = -p.k_n[0] * psi_e;
    let n =
        ct * (-p.k_n[1] * (r_e - alpha) - (m11 - m22) * u * v + d66 * r + m66 * r_d_dot) - m66 * p.k_n[0] * r_e - psi_e;
    Output {
        m,
        n,
        x_e,
        y_e: y,
        z_e: z,
        theta_d,
        psi_d,
        theta_e,
        q_e,
        psi_e,
        r_e,
        q_d,
        r_d,
    }
}
