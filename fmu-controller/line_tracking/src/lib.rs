//! # line-tracking: the 3-D straight-line tracking controller of the `line_tracking` FMU
//!
//! Seed 003 section 3.1 ("3D Straight-line tracking"): cascaded design for the 5-DOF AUV at
//! constant surge speed `u_c` (the `auv5` plant), pitch moment `M = tau[5]` from the guidance
//! `theta_d = arctan(k_theta z)` and yaw moment `N = tau[6]` from `psi_d = -arctan(k_psi y)` and
//! the backstepping law of "Step 1". NED world frame, FRD body frame, ZYX Euler angles, SI units.
//! The line is horizontal, through `line_origin` with azimuth `line_psi`; positions and heading
//! are transformed into the line frame (the seed's x axis). See [`law`] for the equations.
//!
//! The gain conditions `k_theta < d33 / (3 m11 u_c)` and `k_psi < d22 / (3 m11 u_c)` of the seed
//! are checked at initialization (`fmi2Error` naming the parameter and the bound). Stateless but
//! for the proof's rate `c_z` of the initial inputs; every output is direct feedthrough. its
//! `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod law;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};

pub use vars::{U_C_DEFAULT, vr};

/// The law's parameters, checked, and the weight `lambda_z` of the proof's `V_z` (rebuilt from
/// the store, never serialized).
#[derive(Debug, Clone)]
pub struct Config {
    params: law::Params,
    lambda_z: f64,
}

impl Config {
    fn params(s: &Store) -> Result<law::Params, String> {
        use vr::*;
        let r = |vr: u32| s.real[vr as usize];
        let model = auv5::params::DiagonalParams { base: M11 }.parse(s)?;
        let p = law::Params {
            m: [model.m11, model.m22, model.m33, model.m55, model.m66],
            d: [model.d22, model.d33, model.d55, model.d66],
            u_c: r(U_C),
            k_theta: r(K_THETA),
            k_psi: r(K_PSI),
            k_m: [r(K_M1), r(K_M2)],
            k_n: [r(K_N1), r(K_N2)],
            origin: s.vec3(LINE_ORIGIN),
            psi_l: r(LINE_PSI),
        };
        if !(p.origin.iter().all(|v| v.is_finite()) && p.psi_l.is_finite()) {
            return Err("line_origin and line_psi must be finite".into());
        }
        law::check_gains(&p)?;
        Ok(p)
    }

    fn from_store(s: &Store) -> Result<Self, String> {
        let params = Self::params(s)?;
        let [m11, _, m33, _, _] = params.m;
        let d33 = params.d[1];
        let (lo, hi) = law::lambda_interval(m11, m33, d33, params.u_c, params.k_theta);
        let lambda_z = 0.5 * (lo + hi);
        Ok(Config { params, lambda_z })
    }

    /// The proof's rate `c` of `V_z' <= -c V_z` for the inputs in `s` (the initial ones).
    fn decay_rate(&self, s: &Store) -> f64 {
        let p = &self.params;
        let (m33, d33) = (p.m[2], p.d[1]);
        let z = s.real[vr::P as usize + 2] - p.origin[2];
        let w = s.real[vr::W as usize];
        let r = (z * z + w * w / self.lambda_z).sqrt();
        law::decay_rate(m33, d33, p.u_c, p.k_theta, self.lambda_z, r)
    }
}

/// The line-tracking controller (stateless but for the proof's rate `c_z`, fixed by the initial
/// inputs).
#[derive(Debug, Clone)]
pub struct LineTracking {
    c_z: f64,
}

impl LineTracking {
    /// The measured state from the inputs.
    pub fn state(s: &Store) -> law::State {
        use vr::*;
        let r = |vr: u32| s.real[vr as usize];
        law::State {
            p: s.vec3(P),
            theta: r(THETA),
            psi: r(PSI),
            v: r(V),
            w: r(W),
            q: r(Q),
            r: r(R),
        }
    }

    fn compute(cfg: &Config, c_z: f64, s: &mut Store) {
        use vr::*;
        let o = law::control(&cfg.params, &Self::state(s));
        let z = o.z_e;
        let w = s.real[W as usize];
        for (vr, v) in [
            (TAU_M, o.m),
            (TAU_N, o.n),
            (X_E, o.x_e),
            (Y_E, o.y_e),
            (Z_E, z),
            (THETA_D, o.theta_d),
            (PSI_D, o.psi_d),
            (THETA_E, o.theta_e),
            (Q_E, o.q_e),
            (PSI_E, o.psi_e),
            (R_E, o.r_e),
            (Q_D, o.q_d),
            (R_D, o.r_d),
            (V_Z, 0.5 * cfg.lambda_z * z * z + 0.5 * w * w),
            (LAMBDA_Z, cfg.lambda_z),
            (C_Z, c_z),
        ] {
            s.real[vr as usize] = v;
        }
    }
}

impl Model for LineTracking {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "line_tracking",
            name: "Tern 3-D straight-line tracking controller (seed 003 sec. 3.1)",
            description: "Cascaded straight-line tracking for the 5-DOF AUV at constant surge speed (seed 003 sec. 3.1): \
                          pitch moment from theta_d = arctan(k_theta z), yaw moment from psi_d = -arctan(k_psi y) and the \
                          backstepping law of 'Step 1'; gain conditions checked at initialization.",
            start_time: 0.0,
            stop_time: 300.0,
            step_size: 0.02,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        vars::table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Config, ModelError> {
        Config::from_store(s).map_err(ModelError::Error)
    }

    fn new(_store: &Store) -> Self {
        LineTracking { c_z: 0.0 }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.c_z = cfg.decay_rate(s);
        Self::compute(cfg, self.c_z, s);
        Ok(())
    }

    fn step(&mut self, _cfg: &Config, _s: &mut Store, _t: f64, _dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        Self::compute(cfg, self.c_z, s);
    }

    fn save(&self, w: &mut StateWriter) {
        // c_z comes from the initial inputs: keep it with the state
        w.f64(self.c_z);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.c_z = r.f64()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
