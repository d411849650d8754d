//! The successive-loop depth, heading and speed autopilot, pure functions.
//!
//! ```text
//! depth (outer):  e_z = z - z_d,            theta_c = sat_{theta_max}(kp_z e_z + ki_z int e_z)
//! pitch (inner):  e_theta = theta_c - theta, delta_s = sat_{delta_max}(kp_theta e_theta + ki_theta int e_theta - kd_theta q)
//! heading:        e_psi = wrap(psi_d - psi), delta_r = sat_{delta_max}(kp_psi e_psi + ki_psi int e_psi - kd_psi r)
//! speed:          e_u = u_d - u,            n = sat_[0, n_max](n_ff(u_d) + kp_u e_u + ki_u int e_u)
//! ```
//!
//! Signs (NED, FRD, auv6): a vehicle too deep (`e_z > 0`) must pitch the bow up (`theta_c > 0`),
//! `delta_s > 0` pitches the bow up, `delta_r > 0` turns the bow to starboard (psi increasing).
//! Anti-windup by conditional integration: an integrator is frozen while its loop's output is
//! saturated and the error would drive it further into the limit; the depth and heading
//! integrators moreover only run inside an integral zone `|e_z| < z_band`, `|e_psi| < psi_band`
//! (large set-point changes would wind them up while the loop is still travelling).

use marine::hydro::Damping;
use marine::remus::Propeller;

/// Loop gains and limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Depth loop: proportional \[rad/m\], integral \[rad/(m s)\], pitch-command limit \[rad\].
    pub kp_z: f64,
    /// See [`Gains::kp_z`].
    pub ki_z: f64,
    /// Integral zones of the depth \[m\] and heading \[rad\] loops.
    pub z_band: f64,
    /// See [`Gains::z_band`].
    pub psi_band: f64,
    /// See [`Gains::kp_z`].
    pub theta_max: f64,
    /// Pitch loop: proportional \[-\], integral \[1/s\], derivative \[s\].
    pub kp_theta: f64,
    /// See [`Gains::kp_theta`].
    pub ki_theta: f64,
    /// See [`Gains::kp_theta`].
    pub kd_theta: f64,
    /// Heading loop: proportional \[-\], integral \[1/s\], derivative \[s\].
    pub kp_psi: f64,
    /// See [`Gains::kp_psi`].
    pub ki_psi: f64,
    /// See [`Gains::kp_psi`].
    pub kd_psi: f64,
    /// Speed loop: proportional \[rad/m\], integral \[rad/m/s\] (shaft rad/s per m/s of error).
    pub kp_u: f64,
    /// See [`Gains::kp_u`].
    pub ki_u: f64,
    /// Fin angle limit \[rad\] and shaft speed limit \[rad/s\].
    pub delta_max: f64,
    /// See [`Gains::delta_max`].
    pub n_max: f64,
}

/// Measurements (auv6 outputs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Meas {
    /// Depth \[m\], pitch, yaw \[rad\], surge \[m/s\], pitch and yaw rates \[rad/s\].
    pub z: f64,
    /// See [`Meas::z`].
    pub theta: f64,
    /// See [`Meas::z`].
    pub psi: f64,
    /// See [`Meas::z`].
    pub u: f64,
    /// See [`Meas::z`].
    pub q: f64,
    /// See [`Meas::z`].
    pub r: f64,
}

/// Set-points: depth \[m\], heading \[rad\], surge speed \[m/s\].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Setpoint {
    /// Depth.
    pub depth: f64,
    /// Heading.
    pub heading: f64,
    /// Surge speed.
    pub u: f64,
}

/// Integrator states `[depth, pitch, heading, speed]`.
pub type Integrators = [f64; 4];

/// Commands and errors.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Output {
    /// Pitch command of the depth loop \[rad\].
    pub theta_c: f64,
    /// Stern-plane, rudder commands \[rad\], shaft speed command \[rad/s\].
    pub delta_s: f64,
    /// See [`Output::delta_s`].
    pub delta_r: f64,
    /// See [`Output::delta_s`].
    pub n: f64,
    /// Errors `[e_z, e_theta, e_psi, e_u]`.
    pub e: [f64; 4],
    /// Integrator rates (error, or 0 when frozen by the anti-windup).
    pub di: [f64; 4],
}

/// `v` cut to `[lo, hi]`, and the integrator rate: `e` unless the output is cut and `e` pushes further out.
fn sat(v: f64, lo: f64, hi: f64, e: f64) -> (f64, f64) {
    let out = v.clamp(lo, hi);
    let frozen = (v > hi && e > 0.0) || (v < lo && e < 0.0);
    (out, if frozen { 0.0 } else { e })
}

/// The law; `n_ff` is the shaft-speed feed-forward of the speed set-point.
pub fn control(g: &Gains, sp: &Setpoint, m: &Meas, i: &Integrators, n_ff: f64) -> Output {
    let e_z = m.z - sp.depth;
    let (theta_c, di_z) = sat(g.kp_z * e_z + g.ki_z * i[0], -g.theta_max, g.theta_max, e_z);
    let e_theta = theta_c - m.theta;
    let dm = g.delta_max;
    let (delta_s, di_t) = sat(
        g.kp_theta * e_theta + g.ki_theta * i[1] - g.kd_theta * m.q,
        -dm,
        dm,
        e_theta,
    );
    let e_psi = marine::wrap_pi(sp.heading - m.psi);
    let (delta_r, di_p) = sat(g.kp_psi * e_psi + g.ki_psi * i[2] - g.kd_psi * m.r, -dm, dm, e_psi);
    let e_u = sp.u - m.u;
    let (n, di_u) = sat(n_ff + g.kp_u * e_u + g.ki_u * i[3], 0.0, g.n_max, e_u);
    // integral zones: the outer integrators only act near their set-points
    let di_z = if e_z.abs() < g.z_band { di_z } else { 0.0 };
    let di_p = if e_psi.abs() < g.psi_band { di_p } else { 0.0 };
    Output {
        theta_c,
        delta_s,
        delta_r,
        n,
        e: [e_z, e_theta, e_psi, e_u],
        di: [di_z, di_t, di_p, di_u],
    }
}

/// Shaft speed \[rad/s\] at which the propeller's surge force `(1 - t) T(n, u)` balances the hull's
/// surge drag `D(u) u` in straight, level flight at speed `u` through the water (fins at 0):
/// `(1 - t) rho D^4 (kt_0 n^2 + (kt_max - kt_0)/J_max (V_a/D) n) = d_x(u) u`, `n` in rev/s, solved
/// as the positive root of the quadratic.
pub fn feed_forward_n(prop: &Propeller, damping: &Damping, u: f64) -> f64 {
    let drag = damping.force(&marine::Vector6::new(u, 0.0, 0.0, 0.0, 0.0, 0.0))[0];
    if drag <= 0.0 {
        return 0.0;
    }
    let d = prop.diameter;
    let rhs = drag / ((1.0 - prop.thrust_deduction) * prop.rho * d * d * d * d);
    let b = (prop.kt_max - prop.kt_0) / prop.j_max * (1.0 - prop.wake) * u / d;
    let n_rps = (-b + (b * b + 4.0 * prop.kt_0 * rhs).sqrt()) / (2.0 * prop.kt_0);
    2.0 * std::f64::consts::PI * n_rps
}
