//! The control law of seed 003 sec. 3.2 as a pure function of the measurements, the path
//! quantities and the parameters. Every time derivative is analytic (chain rule with the
//! model's accelerations and the error kinematics); see `doc.rs` for the derivation.

use marine::wrap_pi;

/// Gains, desired speed and the model data the law inverts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Desired surge speed u_d > 0 (constant, so u_d' = 0) [m/s].
    pub u_d: f64,
    /// Along-track gain k_tau of U_p = U_d + k_tau tau_e [1/s].
    pub k_tau: f64,
    /// Cross-track gain k_n of Psi_d = -atan(k_n n_e) [1/m].
    pub k_n: f64,
    /// Surge-speed gain k_u [1/s].
    pub k_u: f64,
    /// Heading-rate gain k_R [1/s].
    pub k_r: f64,
    /// Heading gain k_Psi [1/s^2].
    pub k_psi: f64,
    /// Inertias including added mass m11, m22, m33.
    pub m: [f64; 3],
    /// Linear damping d11, d22, d33.
    pub d: [f64; 3],
}

/// What the law reads: plant outputs and path outputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// Position north, east [m].
    pub p: [f64; 2],
    /// Heading psi [rad].
    pub psi: f64,
    /// Surge u, sway v [m/s], yaw rate r [rad/s].
    pub nu: [f64; 3],
    /// Path point north, east [m].
    pub p_d: [f64; 2],
    /// Path tangent azimuth psi_p [rad].
    pub psi_p: f64,
    /// Signed horizontal curvature kappa_h = d psi_p / ds [1/m].
    pub kappa_h: f64,
    /// d kappa_h / ds [1/m^2].
    pub dkappa_h: f64,
}

/// Everything the law computes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    /// Path speed U_p = U_d + k_tau tau_e [m/s].
    pub u_p: f64,
    /// Surge force X [N].
    pub x: f64,
    /// Yaw moment N [N m].
    pub n: f64,
    /// Along-track error tau_e [m].
    pub tau_e: f64,
    /// Cross-track error n_e [m].
    pub n_e: f64,
    /// Heading error psi - psi_p [rad].
    pub psi_e: f64,
    /// Psi = psi - psi_p + beta_d [rad].
    pub psi_big: f64,
    /// Desired Psi_d = -atan(k_n n_e) [rad].
    pub psi_d: f64,
    /// Psi_e = Psi - Psi_d [rad].
    pub psi_err: f64,
    /// Omega_e = r - r_p + beta_d' - Psi_d' [rad/s].
    pub omega_e: f64,
    /// Surge error u_e = u - u_d [m/s].
    pub u_e: f64,
    /// Sideslip beta_d = atan(v / u_d) [rad].
    pub beta_d: f64,
    /// U_d = sqrt(u_d^2 + v^2) [m/s].
    pub u_dd: f64,
    /// Path yaw rate r_p = kappa_h U_p [rad/s].
    pub r_p: f64,
    /// The factor 1 + b of the implicit beta_d'' equation (see doc.rs), before its floor.
    pub den: f64,
}

/// Smallest |1 + b| used when solving the implicit beta_d'' equation (see doc.rs).
pub const DEN_MIN: f64 = 0.05;

impl Params {
    /// U_d = sqrt(u_d^2 + v^2).
    pub fn u_dd(&self, v: f64) -> f64 {
        self.u_d.hypot(v)
    }

    /// The gain condition of seed 003 sec. 3.2 step 1: k_tau > U_d k_n.
    pub fn check_gain(&self, v: f64) -> Result<(), String> {
        let ud = self.u_dd(v);
        if self.k_tau > ud * self.k_n {
            Ok(())
        } else {
            Err(format!(
                "gain condition k_tau > U_d k_n violated: parameters k_tau = {} and k_n = {} with U_d = sqrt(u_d^2 + v^2) = {ud} \
                 (u_d = {}, v = {v}): need k_tau > {}",
                self.k_tau,
                self.k_n,
                self.u_d,
                ud * self.k_n
            ))
        }
    }

    /// Validates the parameters (positive inertias and gains, u_d > 0).
    pub fn check(&self) -> Result<(), String> {
        let pos = [
            ("u_d", self.u_d),
            ("k_tau", self.k_tau),
            ("k_n", self.k_n),
            ("k_u", self.k_u),
            ("k_R", self.k_r),
            ("k_Psi", self.k_psi),
            ("m11", self.m[0]),
            ("m22", self.m[1]),
            ("m33", self.m[2]),
        ];
        for (n, v) in pos {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("parameter {n} = {v} must be positive"));
            }
        }
        for (n, v) in [("d11", self.d[0]), ("d22", self.d[1]), ("d33", self.d[2])] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("parameter {n} = {v} must be finite and >= 0"));
            }
        }
        Ok(())
    }
}

/// The law.
pub fn law(k: &Params, i: &Inputs) -> Outputs {
    let [m11, m22, m33] = k.m;
    let [d11, d22, d33] = k.d;
    let [u, v, r] = i.nu;
    let u_d = k.u_d;
    // Serret-Frenet errors: [tau_e, n_e] = R(psi_p)^T (p - p_d)
    let (sp, cp) = i.psi_p.sin_cos();
    let (ex, ey) = (i.p[0] - i.p_d[0], i.p[1] - i.p_d[1]);
    let tau_e = cp * ex + sp * ey;
    let n_e = -sp * ex + cp * ey;
    let psi_e = wrap_pi(i.psi - i.psi_p);
    let (se, ce) = psi_e.sin_cos();
    // sideslip and path speed
    let u_dd = k.u_dd(v);
    let u_dd2 = u_dd * u_dd;
    let beta_d = v.atan2(u_d);
    let psi_big = wrap_pi(psi_e + beta_d);
    let u_p = u_dd + k.k_tau * tau_e;
    let r_p = i.kappa_h * u_p;
    let u_e = u - u_d;
    // surge law: X = m11(-k_u u_e + u_d') - m22 v r + d11 u, so u' = -k_u u_e
    let x = m11 * (-k.k_u * u_e) - m22 * v * r + d11 * u;
    let u_dot = (m22 * v * r - d11 * u + x) / m11;
    // sway (unactuated): v' = (-m11 u r - d22 v) / m22
    let v_dot = (-m11 * u * r - d22 * v) / m22;
    // error kinematics
    let tau_e_dot = -u_p + r_p * n_e + u * ce - v * se;
    let n_e_dot = -r_p * tau_e + u * se + v * ce;
    let psi_e_dot = r - r_p;
    // U_d' = v v' / U_d, U_p' = U_d' + k_tau tau_e', r_p' = dkappa_h U_p^2 + kappa_h U_p'
    let u_dd_dot = v * v_dot / u_dd;
    let u_p_dot = u_dd_dot + k.k_tau * tau_e_dot;
    let r_p_dot = i.dkappa_h * u_p * u_p + i.kappa_h * u_p_dot;
    // beta_d = atan(v/u_d): beta_d' = u_d v' / U_d^2
    let beta_d_dot = u_d * v_dot / u_dd2;
    // Psi_d = -atan(k_n n_e), g = 1 + (k_n n_e)^2
    let g = 1.0 + (k.k_n * n_e).powi(2);
    let psi_d = -(k.k_n * n_e).atan();
    let psi_d_dot = -k.k_n * n_e_dot / g;
    let n_e_ddot = -r_p_dot * tau_e - r_p * tau_e_dot + u_dot * se + v_dot * ce + (u * ce - v * se) * psi_e_dot;
    let psi_d_ddot = -k.k_n * n_e_ddot / g + 2.0 * k.k_n.powi(3) * n_e * n_e_dot * n_e_dot / (g * g);
    let psi_err = wrap_pi(psi_big - psi_d);
    let omega_e = r - r_p + beta_d_dot - psi_d_dot;
    // beta_d'' = u_d v'' / U_d^2 - 2 u_d v v'^2 / U_d^4 with v'' = (-m11 (u' r + u r') - d22 v') / m22:
    // beta_d'' = a + b r'
    let a = u_d * (-m11 * u_dot * r - d22 * v_dot) / (m22 * u_dd2) - 2.0 * u_d * v * v_dot * v_dot / (u_dd2 * u_dd2);
    let b = -u_d * m11 * u / (m22 * u_dd2);
    // the seed's N makes r' = -k_R Omega_e - k_Psi Psi_e + r_p' - beta_d'' + Psi_d''; with
    // beta_d'' = a + b r' this is linear in r': (1 + b) r' = -k_R Omega_e - k_Psi Psi_e + r_p' - a + Psi_d''
    let den = 1.0 + b;
    let den_used = if den.abs() >= DEN_MIN {
        den
    } else {
        DEN_MIN.copysign(den)
    };
    let r_dot = (-k.k_r * omega_e - k.k_psi * psi_err + r_p_dot - a + psi_d_ddot) / den_used;
    let n = m33 * r_dot - (m11 - m22) * u * v + d33 * r;
    Outputs {
        u_p,
        x,
        n,
        tau_e,
        n_e,
        psi_e,
        psi_big,
        psi_d,
        psi_err,
        omega_e,
        u_e,
        beta_d,
        u_dd,
        r_p,
        den,
    }
}
