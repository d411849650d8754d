//! # passivity: the passivity-based controller of the `passivity` FMU
//!
//! Seed 004 ("Passivity-based controller"), NED/FRD, thrust `u_T > 0` along `-b3`, on the RPY
//! model `m p'' = m g e3 - u_T R_b e3 + f_e`, `M eta'' + C eta' = Q^T tau + tau_e`. It avoids the
//! feedback linearisation of the attitude and compensates the external wrench estimated by the
//! momentum-based estimator (`wrench_estimator` FMU, connected to the inputs `f_ext_hat`
//! world frame and `tau_ext_hat` body frame).
//!
//! Outer loop: the RPY core of the `hierarchical` crate, `mu_d = p_d'' - kp e_p - kd e_p'`,
//! `mu = mu_d - f_ext_hat/m`, thrust and desired roll/pitch from `mu` (seed: `mu_bar`), their
//! rates from the second-order differentiator. Inner loop:
//!
//! ```text
//! eta_r'  = eta_d'  - sigma e_eta,     eta_r'' = eta_d'' - sigma e_eta',    v_eta = e_eta' + sigma e_eta
//! tau     = Q^-T ( M eta_r'' + C eta_r' - tau_e_hat - D_o v_eta - K_o e_eta )
//!         = J (Q eta_r'' + Q' eta_r') - (J omega) x (Q eta_r') - Q^-T (D_o v_eta + K_o e_eta) - tau_ext_hat
//! ```
//!
//! with `C = -Q^T S(J omega) Q + Q^T J Q'` (the factorisation with `M' - 2C` skew-symmetric, see
//! `plant_physics::rpy`; the passivity argument needs it, the `C` printed in the seed does not
//! have it) and `tau_e_hat = Q^T tau_ext_hat`. The seed writes `eta_r'' = eta_d'' - nu e_eta'`:
//! `eta_r''` is the derivative of `eta_r'`, so `nu` is `sigma`. Closed loop (seed):
//! `M v_eta' + (C + D_o) v_eta + K_o e_eta = tau_e - tau_e_hat`, passive from the torque
//! estimation error to `v_eta`; at hover, per axis, `e'' + (sigma + D/M) e' + (sigma D + K)/M e = 0`.
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;

use fmu_export::{ModelInfo, Store, Variable};
use hierarchical::gains::{self, Level};
use hierarchical::law::{Attitude, Common, InnerLaw};
use hierarchical::vars::LEE_J;
use nalgebra::{Matrix3, Vector3};

pub use hierarchical::vr;

/// Value references of the passivity law's own variables.
pub use law_vars::vr as pvr;

mod law_vars {
    use super::{DEFAULT_ESTIMATOR_BANDWIDTH, DEFAULT_SIGMA, PbGains};
    use hierarchical::vars::{EULER, outputs_each};

    fmu_export::variables! {
        SIGMA = 40: tunable Real "sigma" = DEFAULT_SIGMA,
            "Coupling sigma of eta_r' = eta_d' - sigma e_eta and v_eta = e_eta' + sigma e_eta (seed 004; small \
             values let the vehicle vibrate, larger ones improve tracking)",
            unit "1/s", min 0.0;
        K_O = 41: tunable Real "K_o"[3] = <[f64; 3]>::from(PbGains::lee().k_o),
            "Attitude stiffness K_o, {label} (default sigma D_o, the seed's common choice)", labels &EULER,
            unit "N.m/rad", min 0.0;
        D_O = 44: tunable Real "D_o"[3] = <[f64; 3]>::from(PbGains::lee().d_o),
            "Attitude damping D_o, {label} (default 20 J_ii: hover poles at 20 rad/s with the default sigma)",
            labels &EULER, unit "N.m.s/rad", min 0.0;
        ESTIMATOR_BANDWIDTH = 47: parameter Real "estimator_bandwidth" = DEFAULT_ESTIMATOR_BANDWIDTH,
            "Force-channel bandwidth of the connected wrench estimator, for the initialization check that it is \
             faster than the position loop (seed 004); 0: not checked",
            unit "rad/s", min 0.0;
        use [V_ETA = 243] outputs_each(V_ETA, "v_eta", "Sliding variable v_eta = e_eta' + sigma e_eta, {label}",
            &EULER, "rad/s", |d, i| {
                let mut dep = d.e_eta(i);
                for x in d.e_eta_dot(i) {
                    if !dep.contains(&x) {
                        dep.push(x);
                    }
                }
                dep
            });
    }
}

/// Default coupling `sigma` \[1/s\].
pub const DEFAULT_SIGMA: f64 = 10.0;
/// Default `D_o / M` per axis \[1/s\]: with `K_o = sigma D_o` the hover poles are the roots of
/// `s^2 + (sigma + d) s + 2 sigma d = s^2 + 30 s + 400` (20 rad/s, damping 0.75), as the
/// hierarchical controller's default attitude loop.
pub const DEFAULT_D_OVER_M: f64 = 20.0;

/// Default `estimator_bandwidth` \[rad/s\]: the `wrench_estimator` FMU's default force bandwidth.
pub const DEFAULT_ESTIMATOR_BANDWIDTH: f64 = 10.0;

/// The passivity-based inner law.
#[derive(Debug, Clone)]
pub struct PassivityLaw;

/// Gains of [`PassivityLaw`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PbGains {
    /// Coupling `sigma` \[1/s\].
    pub sigma: f64,
    /// Stiffness `K_o` per axis \[N m/rad\].
    pub k_o: Vector3<f64>,
    /// Damping `D_o` per axis \[N m s/rad\].
    pub d_o: Vector3<f64>,
    /// Bandwidth of the connected estimator's force channels \[rad/s\] (0: not checked).
    pub estimator_bandwidth: f64,
}

impl PbGains {
    /// The defaults for the Lee et al. 2010 inertia.
    pub fn lee() -> Self {
        let d = Vector3::from(LEE_J) * DEFAULT_D_OVER_M;
        PbGains {
            sigma: DEFAULT_SIGMA,
            k_o: d * DEFAULT_SIGMA,
            d_o: d,
            estimator_bandwidth: DEFAULT_ESTIMATOR_BANDWIDTH,
        }
    }
}

impl InnerLaw for PassivityLaw {
    type Gains = PbGains;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "passivity",
            name: "Tern passivity-based RPY controller with wrench compensation",
            description: "Passivity-based controller of seed 004 for a quadrotor in NED (thrust along -b3): PD outer \
                          position loop compensating the estimated external force, thrust and desired roll/pitch by \
                          flatness, second-order differentiator, passivity-based inner loop on the RPY model \
                          (reference rates eta_r, sliding variable v_eta) compensating the estimated external \
                          torque; rotor-speed commands through the inverse allocation.",
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        law_vars::table()
    }

    fn gains(s: &Store) -> Result<PbGains, String> {
        let sigma = gains::positive(s.real[pvr::SIGMA as usize], "sigma", "1/s")?;
        let mut g = PbGains::lee();
        g.sigma = sigma;
        for i in 0..3 {
            g.k_o[i] = gains::positive(s.real[pvr::K_O as usize + i], &format!("K_o[{}]", i + 1), "N.m/rad")?;
            g.d_o[i] = gains::positive(s.real[pvr::D_O as usize + i], &format!("D_o[{}]", i + 1), "N.m.s/rad")?;
        }
        let eb = s.real[pvr::ESTIMATOR_BANDWIDTH as usize];
        if !(eb >= 0.0 && eb.is_finite()) {
            return Err(format!("parameter estimator_bandwidth = {eb} rad/s must be >= 0"));
        }
        g.estimator_bandwidth = eb;
        Ok(g)
    }

    fn attitude_poles(g: &PbGains, j: &Vector3<f64>) -> [(f64, f64); 3] {
        std::array::from_fn(|i| {
            let m = j[i];
            gains::magnitudes(&gains::quadratic_roots(
                g.sigma + g.d_o[i] / m,
                (g.sigma * g.d_o[i] + g.k_o[i]) / m,
            ))
        })
    }

    fn findings(g: &PbGains, c: &Common) -> Vec<(Level, String)> {
        let mut out = Vec::new();
        let (_, pos_fast) = gains::magnitudes(&gains::position_roots(c.outer.kp, c.outer.kd, c.outer.ki));
        if g.estimator_bandwidth > 0.0 && g.estimator_bandwidth <= pos_fast {
            out.push((
                Level::Warning,
                format!(
                    "estimator_bandwidth = {:.4} rad/s is not above the fastest position pole ({pos_fast:.4} rad/s): \
                     seed 004 asks for an estimator faster than the closed-loop linear dynamics",
                    g.estimator_bandwidth
                ),
            ));
        }
        let ratio = g.k_o.component_div(&g.d_o);
        if (ratio - Vector3::repeat(g.sigma)).amax() > 1e-9 * g.sigma {
            out.push((
                Level::Info,
                format!(
                    "K_o / D_o = {:?} differs from sigma = {} (the seed's common choice K_o = sigma D_o)",
                    ratio.as_slice(),
                    g.sigma
                ),
            ));
        }
        out
    }

    fn torque(g: &PbGains, j: &Matrix3<f64>, a: &Attitude) -> (Vector3<f64>, Vector3<f64>) {
        let eta_r1 = a.eta_d[1] - a.e * g.sigma;
        let eta_r2 = a.eta_d[2] - a.e_dot * g.sigma;
        let v = a.e_dot + a.e * g.sigma;
        let jw = j * a.omega;
        let tau = j * (a.q * eta_r2 + a.q_dot * eta_r1)
            - jw.cross(&(a.q * eta_r1))
            - a.q_inv.transpose() * (g.d_o.component_mul(&v) + g.k_o.component_mul(&a.e))
            - a.tau_hat;
        (tau, v)
    }

    fn write_extra(s: &mut Store, extra: &Vector3<f64>) {
        s.set_vec3(pvr::V_ETA, (*extra).into());
    }
}

/// The `passivity` FMU model.
pub type Passivity = hierarchical::RpyController<PassivityLaw>;

#[cfg(test)]
mod tests;
