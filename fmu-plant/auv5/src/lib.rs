//! # auv5: the 5-DOF underwater-vehicle plant of the `auv5` FMU
//!
//! The decoupled 5-DOF model of seed 003, section 3.1 (no roll, `phi = p = 0`), in NED/FRD
//! with ZYX Euler angles (`theta`, `psi`), SI units:
//!
//! ```text
//! x' = u c_th c_psi - v s_psi + w s_th c_psi     theta' = q
//! y' = u c_th s_psi + v c_psi + w s_th s_psi     psi'   = r / c_th
//! z' = -u s_th + w c_th
//! m11 u' = m22 v r - m33 w q - d11 u + X         (u = u_c constant when constant_surge)
//! m22 v' = -m11 u r - d22 v + Y
//! m33 w' = m11 u q - d33 w + Z
//! m55 q' = (m33 - m11) u w - d55 q - k_theta sin(theta) + M
//! m66 r' = (m11 - m22) u v - d66 r + N
//! ```
//!
//! In a constant current `v_c` (inputs, NED) these equations hold for the velocity relative to
//! the water (the state) and the kinematics add `v_c`; the velocity outputs are over ground.
//!
//! Default data: the REMUS 100 diagonal (`marine::reduced::Auv5::remus100`). RK4 with substeps of
//! at most `h_max`. its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod params;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use marine::reduced::{AUV5_STATES, Auv5};
use marine::rk4;
use plant_physics::quat;

pub use vars::vr;

type X = [f64; AUV5_STATES];

/// The plant's data derived from the parameters: the checked model, the constant surge speed
/// (when `constant_surge`) and the longest RK4 step.
#[derive(Debug, Clone)]
pub struct Config {
    model: Auv5,
    u_c: Option<f64>,
    h_max: f64,
}

/// The 5-DOF AUV plant.
#[derive(Debug, Clone)]
pub struct Auv5Plant {
    x: X,
}

fn err(msg: String) -> ModelError {
    ModelError::Error(msg)
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let r = |vr: u32| s.real[vr as usize];
        let model = Auv5 {
            k_theta: r(K_THETA),
            ..params::DiagonalParams { base: M11 }.parse(s)?
        };
        model.check()?;
        let h_max = r(H_MAX);
        if !(h_max > 0.0 && h_max.is_finite()) {
            return Err(format!("parameter h_max = {h_max} s must be positive"));
        }
        let u_c = s.boolean[CONSTANT_SURGE as usize].then(|| r(U_C));
        Ok(Config { model, u_c, h_max })
    }

    fn tau(s: &Store) -> [f64; 5] {
        use vr::*;
        [TAU_X, TAU_Y, TAU_Z, TAU_M, TAU_N].map(|v| s.real[v as usize])
    }

    /// The state derivative in the current `v_c` (NED): the 5-DOF equations for the velocity
    /// relative to the water (the state), the kinematics plus `v_c`.
    fn derivative(&self, x: &X, tau: &[f64; 5], v_c: &[f64; 3]) -> X {
        let mut d = self.model.derivative(x, tau, self.u_c);
        for i in 0..3 {
            d[i] += v_c[i];
        }
        d
    }
}

/// The current in the body frame, `R^T v_c` with `R = Rz(psi) Ry(theta)`, and its rate for
/// the Euler rates `theta'`, `psi'` (constant `v_c`).
fn current_body(theta: f64, psi: f64, theta_dot: f64, psi_dot: f64, v_c: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    // a = Rz^T v_c, a' = psi' [a2, -a1, 0]; b = Ry^T a
    let a = [cp * v_c[0] + sp * v_c[1], -sp * v_c[0] + cp * v_c[1], v_c[2]];
    let da = [psi_dot * a[1], -psi_dot * a[0], 0.0];
    let b = [ct * a[0] - st * a[2], a[1], st * a[0] + ct * a[2]];
    let db = [
        ct * da[0] - st * da[2] + theta_dot * (-st * a[0] - ct * a[2]),
        da[1],
        st * da[0] + ct * da[2] + theta_dot * (ct * a[0] - st * a[2]),
    ];
    (b, db)
}

impl Auv5Plant {
    fn state_from_store(s: &Store) -> X {
        use vr::*;
        let r = |vr: u32| s.real[vr as usize];
        let u0 = if s.boolean[CONSTANT_SURGE as usize] {
            r(U_C)
        } else {
            r(NU0_U)
        };
        [
            r(P0),
            r(P0 + 1),
            r(P0 + 2),
            r(THETA0),
            r(PSI0),
            u0,
            r(NU0_V),
            r(NU0_W),
            r(NU0_Q),
            r(NU0_R),
        ]
    }
}

impl Model for Auv5Plant {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "auv5",
            name: "Tern 5-DOF underwater vehicle (seed 003 sec. 3.1, no roll)",
            description: "Five-degree-of-freedom AUV model of seed 003 section 3.1 (surge, sway, heave, pitch, yaw; roll \
                          neglected) in NED/FRD with ZYX Euler kinematics, diagonal inertia and linear damping, optional \
                          constant surge speed and pitch restoring; REMUS 100 diagonal data by default.",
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
        Auv5Plant {
            x: Self::state_from_store(store),
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let x = Self::state_from_store(s);
        if x[3].cos().abs() < 1e-6 {
            return Err(err(format!(
                "initial pitch euler0[2] = {} rad: the 5-DOF Euler kinematics are singular at +-90 deg",
                x[3]
            )));
        }
        self.x = x;
        self.outputs(cfg, s, 0.0);
        Ok(())
    }

    fn max_step(&self, cfg: &Config, _s: &Store) -> f64 {
        cfg.h_max
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let tau = Config::tau(s);
        let v_c = s.vec3(vr::V_C);
        let y = rk4::step(&self.x, t, dt, |_, x| cfg.derivative(x, &tau, &v_c));
        if y.iter().any(|v| !v.is_finite()) || y[3].cos().abs() < 1e-6 {
            return Err(ModelError::Discard(format!(
                "state not finite or pitch at +-90 deg (theta = {} rad, where psi' = r/cos(theta) is singular) after a step of \
                 {dt} s at t = {t} s",
                y[3]
            )));
        }
        self.x = y;
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        use vr::*;
        let x = &self.x;
        let tau = Config::tau(s);
        let v_c = s.vec3(V_C);
        let d = cfg.derivative(x, &tau, &v_c);
        let (c, dc) = current_body(x[3], x[4], d[3], d[4], &v_c);
        let u = cfg.u_c.unwrap_or(x[5]);
        s.set_vec3(P, [x[0], x[1], x[2]]);
        let psi = marine::wrap_pi(x[4]);
        s.set_vec3(EULER, [0.0, x[3], psi]);
        s.real[Q as usize..Q as usize + 4].copy_from_slice(&quat::from_euler_zyx(0.0, x[3], x[4]));
        let nu = [u + c[0], x[6] + c[1], x[7] + c[2], 0.0, x[8], x[9]];
        s.real[NU as usize..NU as usize + 6].copy_from_slice(&nu);
        s.set_vec3(V_WORLD, [d[0], d[1], d[2]]);
        s.real[U as usize] = (nu[0] * nu[0] + nu[1] * nu[1] + nu[2] * nu[2]).sqrt();
        let nu_dot = [d[5] + dc[0], d[6] + dc[1], d[7] + dc[2], 0.0, d[8], d[9]];
        s.real[NU_DOT as usize..NU_DOT as usize + 6].copy_from_slice(&nu_dot);
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.x);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        r.f64s_into(&mut self.x)
    }
}

#[cfg(test)]
mod tests;
