//! The RPY controller core shared by the hierarchical and the passivity-based controllers of
//! seed 004: the outer loop of [`crate::outer`], the differentiator of
//! [`crate::differentiator`] for the desired roll and pitch rates, the attitude errors in
//! ZYX Euler coordinates, and an [`InnerLaw`] for the torque.
//!
//! ```text
//! eta   = [phi, theta, psi] of R (ZYX),     eta' = Q(eta)^-1 omega       (seed 004 RPY model)
//! eta_d = [phi_d, theta_d, psi_d]           (phi_d, theta_d from the outer loop, psi_d given)
//! eta_d'  = [x_dot_phi, x_dot_theta, psi_d'],  eta_d'' = [x_ddot_phi, x_ddot_theta, psi_d'']
//! e_eta = wrap(eta - eta_d),  e_eta' = eta' - eta_d'                     (seed eq. (2))
//! ```
//!
//! `x_dot`, `x_ddot` are the differentiator's estimates of the derivatives of `phi_d` and
//! `theta_d` (its input is the raw angle; the error uses the raw angle). Each component of
//! `e_eta` is wrapped to `(-pi, pi]`, so a yaw reference that grows without bound (a heading
//! turning at a constant rate) is tracked by the shortest way. Near gimbal lock
//! (`|cos theta| < 1e-6`) the pitch used in `Q` is clamped to keep every output finite
//! (`singular` is set); the RPY laws are not meant to be used there (seed 004: "not suitable for
//! acrobatic flights").

use fmu_export::{ModelInfo, Store, Variable};
use nalgebra::{Matrix3, Vector3};
use plant_physics::{rpy, so3};

use crate::differentiator::{self, Filter};
use crate::gains::Level;
use crate::outer::{self, wrap_pi};

/// Measured state (the plant's outputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Position, NED \[m\].
    pub p: Vector3<f64>,
    /// Velocity, NED \[m/s\].
    pub v: Vector3<f64>,
    /// Attitude `world_from_body`.
    pub r: Matrix3<f64>,
    /// Angular velocity, body frame \[rad/s\].
    pub omega: Vector3<f64>,
}

impl State {
    /// At rest at `p`, level, heading north.
    pub fn at_rest(p: Vector3<f64>) -> Self {
        State {
            p,
            v: Vector3::zeros(),
            r: Matrix3::identity(),
            omega: Vector3::zeros(),
        }
    }
}

/// Reference (the reference FMU's outputs): position to acceleration and yaw to its second
/// derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// Desired position, velocity, acceleration, NED \[m, m/s, m/s^2\].
    pub p: [Vector3<f64>; 3],
    /// Desired yaw, yaw rate, yaw acceleration \[rad, rad/s, rad/s^2\].
    pub psi: [f64; 3],
}

impl Reference {
    /// Hover at `p` with yaw `psi`.
    pub fn hover(p: Vector3<f64>, psi: f64) -> Self {
        let z = Vector3::zeros();
        Reference {
            p: [p, z, z],
            psi: [psi, 0.0, 0.0],
        }
    }
}

/// Estimated external wrench (the wrench estimator's outputs; zero without one).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Estimate {
    /// External force, world frame \[N\].
    pub f: Vector3<f64>,
    /// External torque, body frame \[N m\].
    pub tau: Vector3<f64>,
}

/// The controller's continuous state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Memory {
    /// Differentiator of the desired roll.
    pub roll: differentiator::State,
    /// Differentiator of the desired pitch.
    pub pitch: differentiator::State,
    /// Integral of the position error \[m s\].
    pub xi: Vector3<f64>,
}

/// Parameters common to both controllers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Common {
    /// Outer loop (mass, gravity, gains).
    pub outer: outer::Params,
    /// Inertia, body frame \[kg m^2\].
    pub j: Matrix3<f64>,
    /// Differentiator.
    pub filter: Filter,
}

impl Common {
    /// The Lee et al. 2010 quadrotor (m = 4.34 kg, J = diag(0.0820, 0.0845, 0.1377)) with the
    /// default outer gains and differentiator of the FMUs.
    pub fn lee() -> Self {
        Common {
            outer: outer::Params {
                m: 4.34,
                g: 9.81,
                kp: crate::vars::DEFAULT_KP,
                kd: crate::vars::DEFAULT_KD,
                ki: 0.0,
            },
            j: Matrix3::from_diagonal(&Vector3::from(crate::vars::LEE_J)),
            filter: Filter {
                wn: crate::vars::DEFAULT_OMEGA_F,
                zeta: crate::vars::DEFAULT_ZETA_F,
            },
        }
    }
}

/// Everything the inner law needs, in ZYX Euler coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attitude {
    /// Measured `eta` \[rad\].
    pub eta: Vector3<f64>,
    /// Measured `eta'` \[rad/s\].
    pub eta_dot: Vector3<f64>,
    /// Desired `eta_d`, `eta_d'`, `eta_d''`.
    pub eta_d: [Vector3<f64>; 3],
    /// `e_eta` (wrapped) and `e_eta'`.
    pub e: Vector3<f64>,
    /// `e_eta'` \[rad/s\].
    pub e_dot: Vector3<f64>,
    /// Body angular velocity \[rad/s\].
    pub omega: Vector3<f64>,
    /// `Q(eta)`.
    pub q: Matrix3<f64>,
    /// `Q'(eta, eta')`.
    pub q_dot: Matrix3<f64>,
    /// `Q(eta)^-1`.
    pub q_inv: Matrix3<f64>,
    /// Estimated external torque, body frame \[N m\].
    pub tau_hat: Vector3<f64>,
}

/// The attitude (inner) law of a controller.
pub trait InnerLaw: Clone + std::fmt::Debug + 'static {
    /// Its gains.
    type Gains: Clone + std::fmt::Debug + PartialEq;
    /// Static facts of the FMU.
    fn info() -> ModelInfo;
    /// Its parameters (value references 40 to 99) and extra outputs (243 to 299).
    fn variables() -> Vec<Variable>;
    /// Its gains from the store, or why they are refused.
    fn gains(s: &Store) -> Result<Self::Gains, String>;
    /// `(min, max)` magnitudes of the closed-loop attitude poles per axis (roll, pitch, yaw),
    /// linearised at hover with inertia diagonal `j`.
    fn attitude_poles(g: &Self::Gains, j: &Vector3<f64>) -> [(f64, f64); 3];
    /// Further initialization-time findings (beyond positivity and time scales).
    fn findings(_g: &Self::Gains, _c: &Common) -> Vec<(Level, String)> {
        Vec::new()
    }
    /// The body torque, and up to three diagnostics written by [`InnerLaw::write_extra`].
    fn torque(g: &Self::Gains, j: &Matrix3<f64>, a: &Attitude) -> (Vector3<f64>, Vector3<f64>);
    /// Writes the diagnostics of [`InnerLaw::torque`].
    fn write_extra(_s: &mut Store, _extra: &Vector3<f64>) {}
}

/// Everything the controller computes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Output {
    /// Total thrust along `-b3` \[N\].
    pub f: f64,
    /// Body torque \[N m\].
    pub tau: Vector3<f64>,
    /// Position and velocity errors \[m, m/s\].
    pub e_p: Vector3<f64>,
    /// Velocity error \[m/s\].
    pub e_v: Vector3<f64>,
    /// The outer loop.
    pub outer: outer::Outer,
    /// The attitude quantities.
    pub att: Attitude,
    /// The law's diagnostics.
    pub extra: Vector3<f64>,
    /// Gimbal lock: the pitch used in Q was clamped.
    pub singular: bool,
}

/// `|cos theta|` below which the pitch used in `Q` is clamped.
pub const COS_PITCH_MIN: f64 = 1e-6;

fn clamp_pitch(eta: Vector3<f64>) -> (Vector3<f64>, bool) {
    if rpy::cos_pitch(&eta).abs() >= COS_PITCH_MIN {
        return (eta, false);
    }
    let lim = COS_PITCH_MIN.acos();
    (Vector3::new(eta.x, eta.y.clamp(-lim, lim), eta.z), true)
}

/// The complete law of the module docs with the inner law `L`.
pub fn control<L: InnerLaw>(
    c: &Common,
    gains: &L::Gains,
    x: &State,
    d: &Reference,
    est: &Estimate,
    mem: &Memory,
) -> Output {
    let e_p = x.p - d.p[0];
    let e_v = x.v - d.p[1];
    let o = outer::outer(&c.outer, &e_p, &e_v, &mem.xi, &d.p[2], &est.f, d.psi[0]);
    let (eta, singular) = clamp_pitch(so3::euler_zyx_from_rotation(&x.r));
    let q_inv = rpy::q_inv(&eta);
    let eta_dot = q_inv * x.omega;
    let (_, r1, r2) = c.filter.outputs(&mem.roll, o.roll_d);
    let (_, p1, p2) = c.filter.outputs(&mem.pitch, o.pitch_d);
    let eta_d = [
        Vector3::new(o.roll_d, o.pitch_d, d.psi[0]),
        Vector3::new(r1, p1, d.psi[1]),
        Vector3::new(r2, p2, d.psi[2]),
    ];
    let diff = eta - eta_d[0];
    let e = Vector3::new(wrap_pi(diff.x), wrap_pi(diff.y), wrap_pi(diff.z));
    let att = Attitude {
        eta,
        eta_dot,
        eta_d,
        e,
        e_dot: eta_dot - eta_d[1],
        omega: x.omega,
        q: rpy::q(&eta),
        q_dot: rpy::q_dot(&eta, &eta_dot),
        q_inv,
        tau_hat: est.tau,
    };
    let (tau, extra) = L::torque(gains, &c.j, &att);
    Output {
        f: o.u_t,
        tau,
        e_p,
        e_v,
        outer: o,
        att,
        extra,
        singular,
    }
}

/// What the memory integrates over a step: the raw desired roll and pitch and the position
/// error at the start of the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Held {
    /// Desired roll \[rad\].
    pub roll_d: f64,
    /// Desired pitch \[rad\].
    pub pitch_d: f64,
    /// Position error \[m\].
    pub e_p: Vector3<f64>,
}

impl Held {
    /// The values of an evaluation of the law.
    pub fn of(out: &Output) -> Self {
        Held {
            roll_d: out.outer.roll_d,
            pitch_d: out.outer.pitch_d,
            e_p: out.e_p,
        }
    }
}

/// The memory one step of `dt` later (zero-order hold): the differentiators advance with the
/// raw desired angles held, the integral with `e_p` held.
pub fn advance(zoh: &differentiator::Zoh, mem: &Memory, held: &Held, dt: f64) -> Memory {
    Memory {
        roll: Filter::step(zoh, &mem.roll, held.roll_d),
        pitch: Filter::step(zoh, &mem.pitch, held.pitch_d),
        xi: mem.xi + held.e_p * dt,
    }
}

/// The memory at rest on the current command (differentiators at the desired angles with zero
/// rates, no integral): the controller's state after initialization.
pub fn at_rest<L: InnerLaw>(c: &Common, gains: &L::Gains, x: &State, d: &Reference, est: &Estimate) -> Memory {
    let out = control::<L>(c, gains, x, d, est, &Memory::default());
    Memory {
        roll: Filter::rest(out.outer.roll_d),
        pitch: Filter::rest(out.outer.pitch_d),
        xi: Vector3::zeros(),
    }
}
