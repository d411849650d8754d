//! # hierarchical: the hierarchical controller with feedback linearisation of the `hierarchical` FMU
//!
//! Seed 004 ("Hierarchical controller of a quadcopter"; K. Nonami et al. 2010), in the
//! project's NED/FRD convention with thrust `u_T > 0` along `-b3`, on the RPY model
//!
//! ```text
//! m p'' = m g e3 - u_T R_b(eta) e3 + f_e,    M(eta) eta'' + C(eta, eta') eta' = Q^T tau + Q^T tau_e
//! ```
//!
//! - outer loop ([`outer`]): `mu_d = p_d'' - kp e_p - kd e_p' - ki xi` (seed eq. (5), optional
//!   integral), thrust and desired roll/pitch from the flatness map (seed eq. (6)) with the
//!   desired yaw, the estimated external force subtracted when a wrench estimator is
//!   connected;
//! - desired roll/pitch rates and accelerations from a second-order low-pass differentiator
//!   ([`differentiator`]), part of the controller's state;
//! - inner loop, feedback linearisation (seed: `tau = I_b Q tau~ + Q^-T C eta' - Q^-T tau_e_hat`)
//!   with `tau~ = eta_d'' - k_eta e_eta - k_eta_dot e_eta'` (seed eq. (5)):
//!
//! ```text
//! tau = J (Q tau~ + Q' eta') + omega x J omega - tau_ext_hat
//! ```
//!
//!   which is the seed's expression: `Q^-T C eta' = omega x J omega + J Q' eta'` and
//!   `Q^-T (Q^T tau_ext_hat) = tau_ext_hat` for the body-frame estimate. With it the attitude
//!   obeys `eta'' = tau~` exactly, i.e. `e_eta'' + k_eta_dot e_eta' + k_eta e_eta = 0` (up to the
//!   differentiator's estimate of `eta_d''`).
//!
//! The RPY core (outer loop, differentiator, errors, the FMU model [`RpyController`]) is shared
//! with the passivity-based controller (crate `passivity`), which supplies its own
//! [`law::InnerLaw`]. FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

pub mod differentiator;
mod doc;
pub mod gains;
pub mod law;
pub mod model;
pub mod outer;
pub mod vars;

use fmu_export::{ModelInfo, Store, Variable};
use nalgebra::{Matrix3, Vector3};

pub use law::InnerLaw;
pub use model::RpyController;
pub use vars::{Deps, vr};

/// Value references of the hierarchical law's own variables.
pub use law_vars::vr as hvr;

mod law_vars {
    use super::{DEFAULT_K_ETA, DEFAULT_K_ETA_DOT};
    use crate::vars::{EULER, outputs_each};

    fmu_export::variables! {
        K_ETA = 40: tunable Real "k_eta"[3] = DEFAULT_K_ETA,
            "Attitude gain of tau~ = eta_d'' - k_eta e_eta - k_eta_dot e_eta', {label} (default: poles at 20 rad/s)",
            labels &EULER, unit "1/s2", min 0.0;
        K_ETA_DOT = 43: tunable Real "k_eta_dot"[3] = DEFAULT_K_ETA_DOT,
            "Attitude-rate gain of tau~, {label} (default: damping 0.8)", labels &EULER, unit "1/s", min 0.0;
        use [TAU_TILDE = 243] outputs_each(TAU_TILDE, "tau_tilde",
            "Virtual control tau~ (commanded eta'' after feedback linearisation), {label}", &EULER, "rad/s2",
            |d, i| d.attitude_axis(i));
    }
}

/// Default `k_eta`: attitude poles at 20 rad/s (`s^2 + 32 s + 400`, damping 0.8).
pub const DEFAULT_K_ETA: f64 = 400.0;
/// Default `k_eta_dot` (see [`DEFAULT_K_ETA`]).
pub const DEFAULT_K_ETA_DOT: f64 = 32.0;

/// The feedback-linearising inner law of seed 004's hierarchical controller.
#[derive(Debug, Clone)]
pub struct FeedbackLinearization;

/// Gains of [`FeedbackLinearization`] (per axis roll, pitch, yaw).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlGains {
    /// Attitude gain \[1/s^2\].
    pub k_eta: Vector3<f64>,
    /// Attitude-rate gain \[1/s\].
    pub k_eta_dot: Vector3<f64>,
}

impl Default for FlGains {
    fn default() -> Self {
        FlGains {
            k_eta: Vector3::repeat(DEFAULT_K_ETA),
            k_eta_dot: Vector3::repeat(DEFAULT_K_ETA_DOT),
        }
    }
}

impl InnerLaw for FeedbackLinearization {
    type Gains = FlGains;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "hierarchical",
            name: "Tern hierarchical RPY controller with feedback linearisation",
            description: "Hierarchical controller of seed 004 for a quadrotor in NED (thrust along -b3): PD(+I) outer \
                          position loop, thrust and desired roll/pitch by flatness, second-order low-pass \
                          differentiator for their rates, feedback-linearising inner loop on the ZYX Euler (RPY) \
                          model; optional compensation of an estimated external wrench; rotor-speed commands \
                          through the inverse allocation.",
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        law_vars::table()
    }

    fn gains(s: &Store) -> Result<FlGains, String> {
        let mut g = FlGains::default();
        for i in 0..3 {
            g.k_eta[i] = gains::positive(s.real[hvr::K_ETA as usize + i], &format!("k_eta[{}]", i + 1), "1/s2")?;
            g.k_eta_dot[i] = gains::positive(
                s.real[hvr::K_ETA_DOT as usize + i],
                &format!("k_eta_dot[{}]", i + 1),
                "1/s",
            )?;
        }
        Ok(g)
    }

    fn attitude_poles(g: &FlGains, _j: &Vector3<f64>) -> [(f64, f64); 3] {
        std::array::from_fn(|i| gains::magnitudes(&gains::quadratic_roots(g.k_eta_dot[i], g.k_eta[i])))
    }

    fn torque(g: &FlGains, j: &Matrix3<f64>, a: &law::Attitude) -> (Vector3<f64>, Vector3<f64>) {
        let tau_tilde = a.eta_d[2] - g.k_eta.component_mul(&a.e) - g.k_eta_dot.component_mul(&a.e_dot);
        let tau = j * (a.q * tau_tilde + a.q_dot * a.eta_dot) + a.omega.cross(&(j * a.omega)) - a.tau_hat;
        (tau, tau_tilde)
    }

    fn write_extra(s: &mut Store, extra: &Vector3<f64>) {
        s.set_vec3(hvr::TAU_TILDE, (*extra).into());
    }
}

/// The `hierarchical` FMU model.
pub type Hierarchical = RpyController<FeedbackLinearization>;

#[cfg(test)]
mod tests;
