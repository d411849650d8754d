//! # depth-heading: the depth, heading and speed autopilot of the `depth_heading` FMU
//!
//! A classic successive-loop autopilot for the 6-DOF REMUS 100 torpedo (`auv6`, actuation 2):
//! outer depth loop (PI) to a pitch command, inner pitch PID to the stern planes `delta_s_cmd`,
//! heading PID with wrap-around to the rudder `delta_r_cmd`, and the shaft speed `n_cmd` from the
//! thrust-drag balance of the REMUS 100 data at the speed set-point plus a PI on the surge speed.
//! Not from the seeds: the structure is the textbook one (Fossen, "Handbook of Marine Craft
//! Hydrodynamics and Motion Control", 2nd ed. 2021, ch. 15-16, successive loop closure for
//! depth and heading autopilots; the same loops as Fossen's `remus100.py`). NED/FRD, ZYX Euler,
//! SI units. See [`law`] for the equations, [`schedule`] for the set-point schedule.
//!
//! The integrators are the FMU's state (explicit Euler over each communication step, with the
//! errors at the step's start). its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod law;
pub mod schedule;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use marine::remus::{self, Propeller};

pub use vars::vr;

/// The checked parameters: gains, set-points, schedule and the shaft-speed feed-forward
/// (rebuilt from the store).
#[derive(Debug, Clone)]
pub struct Config {
    gains: law::Gains,
    u_d: f64,
    initial: (f64, f64),
    schedule: Vec<schedule::Entry>,
    n_ff: f64,
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let r = |vr: u32| s.real[vr as usize];
        let names = [
            "u_d",
            "depth_d",
            "heading_d",
            "kp_z",
            "ki_z",
            "theta_max",
            "kp_theta",
            "ki_theta",
            "kd_theta",
            "kp_psi",
            "ki_psi",
            "kd_psi",
            "kp_u",
            "ki_u",
            "delta_max",
            "n_max",
            "z_band",
            "psi_band",
        ];
        for (i, n) in names.iter().enumerate() {
            let v = r(i as u32);
            if !v.is_finite() || (i != DEPTH_D as usize && i != HEADING_D as usize && v < 0.0) {
                return Err(format!("parameter {n} = {v} must be finite and >= 0"));
            }
        }
        let gains = law::Gains {
            kp_z: r(KP_Z),
            ki_z: r(KI_Z),
            z_band: r(Z_BAND),
            psi_band: r(PSI_BAND),
            theta_max: r(THETA_MAX),
            kp_theta: r(KP_THETA),
            ki_theta: r(KI_THETA),
            kd_theta: r(KD_THETA),
            kp_psi: r(KP_PSI),
            ki_psi: r(KI_PSI),
            kd_psi: r(KD_PSI),
            kp_u: r(KP_U),
            ki_u: r(KI_U),
            delta_max: r(DELTA_MAX),
            n_max: r(N_MAX),
        };
        if !(gains.theta_max > 0.0 && gains.theta_max < std::f64::consts::FRAC_PI_2) {
            return Err(format!(
                "parameter theta_max = {} rad must be in (0, pi/2)",
                gains.theta_max
            ));
        }
        if !(gains.delta_max > 0.0 && gains.n_max > 0.0) {
            return Err("parameters delta_max and n_max must be positive".into());
        }
        let schedule = schedule::parse(&s.string[SCHEDULE as usize]).map_err(|e| format!("parameter {e}"))?;
        let u_d = r(U_D);
        let n_ff = law::feed_forward_n(&Propeller::REMUS100, &remus::damping(), u_d).min(gains.n_max);
        Ok(Config {
            gains,
            u_d,
            initial: (r(DEPTH_D), r(HEADING_D)),
            schedule,
            n_ff,
        })
    }
}

/// The autopilot; its state is the four integrators.
#[derive(Debug, Clone)]
pub struct DepthHeading {
    integ: law::Integrators,
}

impl DepthHeading {
    /// The measurements from the inputs.
    pub fn meas(s: &Store) -> law::Meas {
        use vr::*;
        let r = |vr: u32| s.real[vr as usize];
        law::Meas {
            z: r(Z),
            theta: r(THETA),
            psi: r(PSI),
            u: r(U),
            q: r(Q),
            r: r(R),
        }
    }

    fn law(cfg: &Config, integ: &law::Integrators, s: &Store, t: f64) -> (law::Setpoint, law::Output) {
        let (depth, heading) = schedule::at(&cfg.schedule, cfg.initial, t);
        let sp = law::Setpoint {
            depth,
            heading,
            u: cfg.u_d,
        };
        (sp, law::control(&cfg.gains, &sp, &Self::meas(s), integ, cfg.n_ff))
    }

    fn compute(cfg: &Config, integ: &law::Integrators, s: &mut Store, t: f64) {
        use vr::*;
        let (sp, o) = Self::law(cfg, integ, s, t);
        for (vr, v) in [
            (N_CMD, o.n),
            (DELTA_R_CMD, o.delta_r),
            (DELTA_S_CMD, o.delta_s),
            (THETA_C, o.theta_c),
            (E_Z, o.e[0]),
            (E_THETA, o.e[1]),
            (E_PSI, o.e[2]),
            (E_U, o.e[3]),
            (DEPTH_REF, sp.depth),
            (HEADING_REF, sp.heading),
            (N_FF, cfg.n_ff),
        ] {
            s.real[vr as usize] = v;
        }
    }
}

impl Model for DepthHeading {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "depth_heading",
            name: "Tern depth, heading and speed autopilot for the REMUS 100 torpedo",
            description: "Successive-loop autopilot (not from the seeds; Fossen's textbook structure): depth PI to a pitch \
                          command, pitch PID to the stern planes, heading PID with wrap-around to the rudder, shaft speed \
                          from the thrust-drag balance plus a speed PI; set-points from parameters and a schedule.",
            start_time: 0.0,
            stop_time: 200.0,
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
        DepthHeading { integ: [0.0; 4] }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.integ = [0.0; 4];
        Self::compute(cfg, &self.integ, s, 0.0);
        Ok(())
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let (_, o) = Self::law(cfg, &self.integ, s, t);
        for (i, d) in self.integ.iter_mut().zip(o.di) {
            *i += d * dt;
        }
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, t: f64) {
        Self::compute(cfg, &self.integ, s, t);
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.integ);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        r.f64s_into(&mut self.integ)
    }
}

#[cfg(test)]
mod tests;
