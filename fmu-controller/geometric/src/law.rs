//! The control law: Lee, Leok, McClamroch 2010 "Geometric tracking control of a quadrotor
//! UAV on SE(3)", as written in seed 004 ("Geometric controller on SE(3)" slides), NED world
//! frame, FRD body frame, thrust `f > 0` along `-b3`:
//!
//! ```text
//! m x'' = m g e3 - f R e3,   R' = R hat(Omega),   J Omega' + Omega x J Omega = M
//!
//! e_x = x - x_d,  e_v = v - v_d                                   (seed 004: e_p, e_p')
//! A   = -kx e_x - kv e_v - m g e3 + m a_d                         (desired force)
//! f   = -A . R e3                                                 (seed 004: u_T)
//! b3c = -A / |A|                                                  (seed 004: z_{b,d})
//! b2c = (b3c x b1d) / |b3c x b1d|,  b1c = b2c x b3c               (seed 004: y_{b,d}, x_{b,d})
//! R_c = [b1c, b2c, b3c]
//! e_R = 1/2 (R_c^T R - R^T R_c)^vee,  e_Omega = Omega - R^T R_c Omega_c
//! M   = -kR e_R - kOmega e_Omega + Omega x J Omega
//!       - J (hat(Omega) R^T R_c Omega_c - R^T R_c Omega_c')       (seed 004: tau^b)
//! Psi = 1/2 tr(I - R_c^T R) = 1/4 |R_c - R|_F^2                   (attitude error function)
//! ```
//!
//! `b1c = b2c x b3c` is the paper's `-(b3c x (b3c x b1d))/|b3c x b1d|`: the projection of
//! `b1d` onto the plane normal to `b3c`, normalised, so `R_c` is right-handed.
//!
//! ## Omega_c and Omega_c' analytically
//!
//! `hat(Omega_c) = R_c^T R_c'` and `hat(Omega_c') = skew(R_c^T R_c'')` (the other term of the
//! derivative, `R_c'^T R_c'`, is symmetric). `R_c'` and `R_c''` come column by column from
//! the first two derivatives of `b3c` and `b2c`, which come from those of `A` and of `b1d`:
//!
//! ```text
//! a     = g e3 - (f/m) R e3                       model acceleration (the plant's law)
//! e_v'  = a - a_d
//! A'    = -kx e_v - kv e_v' + m j_d
//! f'    = -A' . R e3 - A . R hat(Omega) e3        (0 while a thrust limit is active)
//! a'    = -(f' R e3 + f R hat(Omega) e3)/m
//! e_v'' = a' - j_d
//! A''   = -kx e_v' - kv e_v'' + m s_d
//! ```
//!
//! and for a unit vector `b = u/|u|` with `n = |u|`:
//! `b' = (u' - b n')/n`, `b'' = (u'' - 2 b' n' - b n'')/n`, `n' = b . u'`,
//! `n'' = b' . u' + b . u''`. Cross products differentiate by the product rule. No
//! numerical differentiation anywhere; the tests compare against finite differences.
//!
//! ## Degenerate commands (documented fallbacks, outputs stay finite)
//!
//! - `|A| <= 1e-9 (1 + m g)` (the law asks for zero force, e.g. free fall demanded): `b3c`
//!   is the current body axis `R e3`, with zero derivatives.
//! - `|b3c x b1d| <= 1e-9` (heading parallel to the thrust axis, or `b1d = 0`): the heading
//!   hint is the current body axis `R e1` (or `R e2` if that is parallel too), with zero
//!   derivatives.

use nalgebra::{Matrix3, Vector3};
use plant_physics::RigidBodyState;
use plant_physics::so3;

/// A vector and its first two time derivatives.
pub type Jet3 = [Vector3<f64>; 3];

/// Physical parameters and gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Mass \[kg\].
    pub m: f64,
    /// Gravitational acceleration along +e3 \[m/s^2\].
    pub g: f64,
    /// Inertia about the centre of mass, body frame \[kg m^2\].
    pub j: Matrix3<f64>,
    /// Position gain \[N/m\].
    pub kx: f64,
    /// Velocity gain \[N s/m\].
    pub kv: f64,
    /// Attitude gain \[N m\].
    pub kr: f64,
    /// Angular-velocity gain \[N m s/rad\].
    pub komega: f64,
    /// Thrust clip `[f_min, f_max]` \[N\] (`None`: signed thrust, as in the paper).
    pub thrust_limits: Option<(f64, f64)>,
}

impl Params {
    /// Lee, Leok, McClamroch 2010 quadrotor and gains (REFERENCE.md): kx = 16*m, kv = 5.6*m
    /// with m = 4.34 kg, kR = 8.81, kOmega = 2.54.
    pub fn lee() -> Self {
        Params {
            m: crate::vars::LEE_MASS,
            g: 9.81,
            j: Matrix3::from_diagonal(&Vector3::new(0.0820, 0.0845, 0.1377)),
            kx: crate::vars::LEE_KX,
            kv: crate::vars::LEE_KV,
            kr: 8.81,
            komega: 2.54,
            thrust_limits: None,
        }
    }
}

/// Reference (the reference FMU's outputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// Desired position, velocity, acceleration, jerk, snap, NED \[m/s^k\].
    pub x: [Vector3<f64>; 5],
    /// Desired heading direction and its two derivatives \[1, 1/s, 1/s^2\].
    pub b1d: Jet3,
}

impl Reference {
    /// Hover at `p` with heading `b1d = e1`.
    pub fn hover(p: Vector3<f64>) -> Self {
        let z = Vector3::zeros();
        Reference {
            x: [p, z, z, z, z],
            b1d: [Vector3::x(), z, z],
        }
    }
}

/// Which fallback of the module docs was taken (both false in normal operation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Degenerate {
    /// `|A|` too small: `b3c = R e3`.
    pub force: bool,
    /// `b3c x b1d` too small: heading hint from the body axes.
    pub heading: bool,
}

/// The commanded attitude with its angular velocity and acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// `R_c = [b1c, b2c, b3c]`.
    pub r_c: Matrix3<f64>,
    /// `R_c'`.
    pub r_c_dot: Matrix3<f64>,
    /// `R_c''`.
    pub r_c_ddot: Matrix3<f64>,
    /// `Omega_c = (R_c^T R_c')^vee` \[rad/s\].
    pub omega_c: Vector3<f64>,
    /// `Omega_c' = skew(R_c^T R_c'')^vee` \[rad/s^2\].
    pub omega_c_dot: Vector3<f64>,
    /// Fallbacks taken.
    pub degenerate: Degenerate,
}

/// Everything the controller computes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Output {
    /// Total thrust along `-b3` after the optional clip \[N\].
    pub f: f64,
    /// Thrust before the clip \[N\].
    pub f_unclipped: f64,
    /// Control moment, body frame \[N m\].
    pub tau: Vector3<f64>,
    /// Position error \[m\].
    pub e_x: Vector3<f64>,
    /// Velocity error \[m/s\].
    pub e_v: Vector3<f64>,
    /// Attitude error.
    pub e_r: Vector3<f64>,
    /// Angular-velocity error, body frame \[rad/s\].
    pub e_omega: Vector3<f64>,
    /// Attitude error function `1/2 tr(I - R_c^T R)`, in `[0, 2]`.
    pub psi: f64,
    /// The commanded attitude.
    pub cmd: Command,
}

/// `u/|u|` and its first two derivatives from those of `u` (module docs).
pub fn unit_jet(u: &Jet3) -> Jet3 {
    let n = u[0].norm();
    let b = u[0] / n;
    let n1 = b.dot(&u[1]);
    let b1 = (u[1] - b * n1) / n;
    let n2 = b1.dot(&u[1]) + b.dot(&u[2]);
    let b2 = (u[2] - b1 * (2.0 * n1) - b * n2) / n;
    [b, b1, b2]
}

/// `a x b` and its first two derivatives.
pub fn cross_jet(a: &Jet3, b: &Jet3) -> Jet3 {
    [
        a[0].cross(&b[0]),
        a[1].cross(&b[0]) + a[0].cross(&b[1]),
        a[2].cross(&b[0]) + a[1].cross(&b[1]) * 2.0 + a[0].cross(&b[2]),
    ]
}

/// Threshold on `|b3c x b1d|` below which the heading fallback is used.
const HEADING_EPS: f64 = 1e-9;

/// `R_c`, `Omega_c`, `Omega_c'` from the thrust-direction vector `u = -A` (with two
/// derivatives) and the heading `b1d` (with two derivatives); `r` (current attitude) and
/// `force_eps` serve the fallbacks of the module docs.
pub fn command(u: &Jet3, b1d: &Jet3, r: &Matrix3<f64>, force_eps: f64) -> Command {
    let z = Vector3::zeros();
    let mut degenerate = Degenerate::default();
    let b3c = if u[0].norm() > force_eps {
        unit_jet(u)
    } else {
        degenerate.force = true;
        [r.column(2).into_owned(), z, z]
    };
    let mut c = cross_jet(&b3c, b1d);
    let cn = c[0].norm();
    if cn.is_nan() || cn <= HEADING_EPS {
        degenerate.heading = true;
        let hint = if b3c[0].cross(&r.column(0)).norm() > 1e-3 {
            r.column(0).into_owned()
        } else {
            r.column(1).into_owned()
        };
        c = cross_jet(&b3c, &[hint, z, z]);
    }
    let b2c = unit_jet(&c);
    let b1c = cross_jet(&b2c, &b3c);
    let cols = |k: usize| Matrix3::from_columns(&[b1c[k], b2c[k], b3c[k]]);
    let (r_c, r_c_dot, r_c_ddot) = (cols(0), cols(1), cols(2));
    Command {
        r_c,
        r_c_dot,
        r_c_ddot,
        omega_c: so3::vee(&(r_c.transpose() * r_c_dot)),
        omega_c_dot: so3::vee(&(r_c.transpose() * r_c_ddot)),
        degenerate,
    }
}

/// The complete law of the module docs.
pub fn control(k: &Params, x: &RigidBodyState, d: &Reference) -> Output {
    let e3 = Vector3::z();
    let m = k.m;
    let mg = m * k.g;
    let e_x = x.p - d.x[0];
    let e_v = x.v - d.x[1];
    let a0 = -k.kx * e_x - k.kv * e_v - e3 * mg + d.x[2] * m;
    let b3 = x.r.column(2).into_owned();
    let f_unclipped = -a0.dot(&b3);
    let (f, clipped) = match k.thrust_limits {
        Some((lo, _)) if f_unclipped < lo => (lo, true),
        Some((_, hi)) if f_unclipped > hi => (hi, true),
        _ => (f_unclipped, false),
    };
    let b3_dot = x.r * x.omega.cross(&e3);
    // model acceleration, written as force/m so that exact hover gives exactly 0
    let ev_dot = (e3 * mg - b3 * f) / m - d.x[2];
    let a1 = -k.kx * e_v - k.kv * ev_dot + d.x[3] * m;
    let f_dot = if clipped { 0.0 } else { -a1.dot(&b3) - a0.dot(&b3_dot) };
    let ev_ddot = -(b3 * f_dot + b3_dot * f) / m - d.x[3];
    let a2 = -k.kx * ev_dot - k.kv * ev_ddot + d.x[4] * m;
    let cmd = command(&[-a0, -a1, -a2], &d.b1d, &x.r, 1e-9 * (1.0 + mg));
    let rt_rc = x.r.transpose() * cmd.r_c;
    let e_r = so3::vee(&(cmd.r_c.transpose() * x.r));
    let w_d = rt_rc * cmd.omega_c;
    let e_omega = x.omega - w_d;
    let tau = -k.kr * e_r - k.komega * e_omega + x.omega.cross(&(k.j * x.omega))
        - k.j * (x.omega.cross(&w_d) - rt_rc * cmd.omega_c_dot);
    // 1/2 tr(I - R_c^T R) = 1/4 |R_c - R|_F^2 for rotations: non-negative, no cancellation
    let psi = 0.25 * (cmd.r_c - x.r).norm_squared();
    Output {
        f,
        f_unclipped,
        tau,
        e_x,
        e_v,
        e_r,
        e_omega,
        psi,
        cmd,
    }
}
