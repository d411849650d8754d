//! # auv3: the 3-DOF horizontal-plane plant of the `auv3` FMU
//!
//! The model of seed 003, sections 3.2 and 4 (surge, sway, yaw), NED horizontal plane, SI:
//!
//! ```text
//! x' = u c_psi - v s_psi,  y' = u s_psi + v c_psi,  psi' = r
//! M nu' + C(nu) nu + D(nu) nu = tau + tau_d + R(psi)^T b
//! ```
//!
//! With an ocean current `v_c` (world frame, constant and irrotational) the dynamics act on the
//! velocity relative to the water `nu_r = nu - R(psi)^T v_c` and the position moves with
//! `R(psi) nu_r + v_c` (Fossen's relative-velocity model); the state holds `nu_r`.
//!
//! `data_set` 0: diagonal `M`, `D` from the parameters (the formation-paper set by default);
//! 1: CyberShip II with its full nonlinear damping (`marine::reduced::Ship3`). RK4 with substeps
//! of at most `h_max`. its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use marine::nalgebra::Vector3;
use marine::reduced::{SHIP3_STATES, Ship3};
use marine::rk4;

pub use vars::{STATE_OUTPUTS, diagonal_parameters, state_inputs, vr};

type X = [f64; SHIP3_STATES];

/// The plant's data derived from the parameters: the ship model and the longest RK4 step.
#[derive(Debug, Clone)]
pub struct Config {
    ship: Ship3,
    h_max: f64,
}

/// The 3-DOF plant.
#[derive(Debug, Clone)]
pub struct Auv3 {
    x: X,
}

fn err(msg: String) -> ModelError {
    ModelError::Error(msg)
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let r = |vr: u32| s.real[vr as usize];
        let ship = match s.integer[DATA_SET as usize] {
            0 => Ship3::diagonal([r(M11), r(M22), r(M33)], [r(D11), r(D22), r(D33)])?,
            1 => Ship3::cybership2(),
            d => {
                return Err(format!(
                    "parameter data_set = {d}: 0 diagonal (parameters), 1 CyberShip II"
                ));
            }
        };
        let h_max = r(H_MAX);
        if !(h_max > 0.0 && h_max.is_finite()) {
            return Err(format!("parameter h_max = {h_max} s must be positive"));
        }
        Ok(Config { ship, h_max })
    }
}

/// Control plus disturbance in the body frame: `tau + tau_d + R(psi)^T b`.
fn body_force(s: &Store, psi: f64) -> Vector3<f64> {
    use vr::*;
    let r = |vr: u32| s.real[vr as usize];
    let (sn, c) = psi.sin_cos();
    let (bn, be) = (r(B_N), r(B_E));
    Vector3::new(
        r(TAU_X) + r(TAU_D_X) + c * bn + sn * be,
        r(TAU_Y) + r(TAU_D_Y) - sn * bn + c * be,
        r(TAU_N) + r(TAU_D_N),
    )
}

/// The current v_c (world frame) in the body frame: R(psi)^T v_c.
fn current_body(s: &Store, psi: f64) -> [f64; 2] {
    use vr::*;
    let (sn, c) = psi.sin_cos();
    let (vn, ve) = (s.real[V_C_N as usize], s.real[V_C_E as usize]);
    [c * vn + sn * ve, -sn * vn + c * ve]
}

/// State derivative of `[x, y, psi, u_r, v_r, r]` with the relative-velocity model of a
/// constant irrotational current (Fossen): `M nu_r' + C(nu_r) nu_r + D(nu_r) nu_r = tau + ...`,
/// `eta' = R(psi) nu_r + v_c`.
fn derivative(cfg: &Config, s: &Store, x: &X) -> X {
    let mut d = cfg.ship.derivative(x, &body_force(s, x[2]));
    d[0] += s.real[vr::V_C_N as usize];
    d[1] += s.real[vr::V_C_E as usize];
    d
}

impl Model for Auv3 {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "auv3",
            name: "Tern 3-DOF horizontal marine craft (seed 003 sec. 3.2 and 4)",
            description: "Surge-sway-yaw model M nu' + C(nu) nu + D(nu) nu = tau + disturbances in the NED horizontal plane \
                          (seed 003 sections 3.2, 4.1, 4.2): the formation-paper diagonal data set by default, CyberShip II \
                          (Skjetne, Fossen, Kokotovic 2005) with full nonlinear damping as the second set; bounded body-frame \
                          and world-frame disturbance inputs.",
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 0.05,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        vars::table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Config, ModelError> {
        Config::from_store(s).map_err(err)
    }

    fn new(store: &Store) -> Self {
        Auv3 {
            x: state_from_store(store),
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.x = state_from_store(s);
        self.outputs(cfg, s, 0.0);
        Ok(())
    }

    fn max_step(&self, cfg: &Config, _s: &Store) -> f64 {
        cfg.h_max
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let store: &Store = s;
        let y = rk4::step(&self.x, t, dt, |_, x| derivative(cfg, store, x));
        if y.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Discard(format!(
                "state is not finite after a step of {dt} s at t = {t} s"
            )));
        }
        self.x = y;
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        use vr::*;
        let x = self.x;
        let d = derivative(cfg, s, &x);
        let nu_r = Vector3::new(x[3], x[4], x[5]);
        // current in the body frame R^T(psi) v_c and its rate d/dt(R^T v_c) = r [c2, -c1]
        let c = current_body(s, x[2]);
        s.real[X as usize] = x[0];
        s.real[Y as usize] = x[1];
        s.real[PSI as usize] = marine::wrap_pi(x[2]);
        s.real[U as usize] = x[3] + c[0];
        s.real[V as usize] = x[4] + c[1];
        s.real[R as usize] = x[5];
        s.real[V_NORTH as usize] = d[0];
        s.real[V_EAST as usize] = d[1];
        s.real[ENERGY as usize] = cfg.ship.kinetic_energy(&nu_r);
        s.real[U_DOT as usize] = d[3] + x[5] * c[1];
        s.real[V_DOT as usize] = d[4] - x[5] * c[0];
        s.real[R_DOT as usize] = d[5];
        s.real[U_R as usize] = x[3];
        s.real[V_R as usize] = x[4];
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.x);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        r.f64s_into(&mut self.x)
    }
}

fn state_from_store(s: &Store) -> X {
    use vr::*;
    [X0, Y0, PSI0, U0, V0, R0].map(|v| s.real[v as usize])
}

#[cfg(test)]
mod tests;
