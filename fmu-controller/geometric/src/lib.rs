//! # geometric: the geometric tracking controller on SE(3) of the `geometric` FMU
//!
//! Lee, Leok, McClamroch 2010, "Geometric tracking control of a quadrotor UAV on SE(3)"
//! (seed 004, "Geometric controller on SE(3)"), in the project's NED/FRD convention with
//! thrust `f > 0` along `-b3`: the plant is `m x'' = m g e3 - f R e3`,
//! `J Omega' + Omega x J Omega = M`. See [`law`] for the equations and their derivation,
//! [`gains`] for the initialization-time checks of the paper's stability conditions.
//!
//! Inputs are the `multirotor` outputs (`p`, `v`, `R`, `omega`) and the `reference` outputs
//! (`p_d`, `v_d`, `a_d`, `j_d`, `s_d`, `b1d`, `b1d_dot`, `b1d_ddot`); outputs are the plant's
//! inputs `f`, `tau[i]` (wrench mode) and `w_cmd[i]` (rotor mode, through the inverse of the
//! plant's allocation matrix), plus diagnostics. The controller is stateless and every output
//! is direct feedthrough.
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod gains;
pub mod law;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use nalgebra::{Matrix3, Vector3};
use plant_physics::RotorFrame;
use plant_physics::rotors::MAX_ROTORS;

pub use vars::vr;

/// Parameters derived at initialization (rebuilt from the store, never serialized).
#[derive(Debug, Clone)]
struct Config {
    params: law::Params,
    frame: RotorFrame,
    inertia_bounds: (f64, f64),
}

fn mat3(a: [[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::from_row_slice(&[
        a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2],
    ])
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::from(a)
}

fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let m = s.real[M as usize];
        if !(m > 0.0 && m.is_finite()) {
            return Err(format!("parameter m = {m} kg must be positive"));
        }
        let g = s.real[G as usize];
        if !(g >= 0.0 && g.is_finite()) {
            return Err(format!("parameter g = {g} m/s2 must be >= 0"));
        }
        let j = mat3(s.mat3(J));
        let inertia_bounds = gains::inertia_bounds(&j).map_err(|e| format!("parameter J: {e}"))?;
        let gain = |vr: u32, name: &str| {
            let k = s.real[vr as usize];
            if k > 0.0 && k.is_finite() {
                Ok(k)
            } else {
                Err(format!(
                    "gain {name} = {k} must be positive (Lee et al. 2010 assume kx, kv, kR, kOmega > 0)"
                ))
            }
        };
        let thrust_limits = s.boolean[LIMIT_THRUST as usize].then(|| (s.real[F_MIN as usize], s.real[F_MAX as usize]));
        if let Some((lo, hi)) = thrust_limits
            && (lo.is_nan() || hi.is_nan() || lo > hi)
        {
            return Err(format!("thrust limits f_min = {lo} N > f_max = {hi} N"));
        }
        let params = law::Params {
            m,
            g,
            j,
            kx: gain(KX, "kx")?,
            kv: gain(KV, "kv")?,
            kr: gain(KR, "kR")?,
            komega: gain(KOMEGA, "kOmega")?,
            thrust_limits,
        };
        let frame = crate::vars::ROTORS.frame(s)?;
        Ok(Config {
            params,
            frame,
            inertia_bounds,
        })
    }
}

/// The geometric tracking controller (stateless).
#[derive(Debug, Clone)]
pub struct Geometric {
    cfg: Option<Config>,
}

impl Geometric {
    /// The measured state from the inputs.
    pub fn state(s: &Store) -> law::State {
        use vr::*;
        law::State {
            p: v3(s.vec3(P)),
            v: v3(s.vec3(V)),
            r: mat3(s.mat3(R)),
            omega: v3(s.vec3(OMEGA)),
        }
    }

    /// The reference from the inputs.
    pub fn reference(s: &Store) -> law::Reference {
        use vr::*;
        law::Reference {
            x: [P_D, V_D, A_D, J_D, S_D].map(|b| v3(s.vec3(b))),
            b1d: [B1D, B1D_DOT, B1D_DDOT].map(|b| v3(s.vec3(b))),
        }
    }

    fn compute(cfg: &Config, s: &mut Store) -> law::Output {
        use vr::*;
        let out = law::control(&cfg.params, &Self::state(s), &Self::reference(s));
        s.real[F as usize] = out.f;
        s.set_vec3(TAU, out.tau.into());
        let w = cfg
            .frame
            .speeds_from_thrusts(&cfg.frame.thrusts_from_wrench(out.f, &out.tau));
        s.real[W_CMD as usize..W_CMD as usize + MAX_ROTORS].copy_from_slice(&w);
        s.set_vec3(E_X, out.e_x.into());
        s.real[E_X_NORM as usize] = out.e_x.norm();
        s.set_vec3(E_V, out.e_v.into());
        s.set_vec3(E_R, out.e_r.into());
        s.set_vec3(E_OMEGA, out.e_omega.into());
        s.real[PSI as usize] = out.psi;
        s.set_mat3(R_C, rows(&out.cmd.r_c));
        s.set_vec3(OMEGA_C, out.cmd.omega_c.into());
        s.set_vec3(OMEGA_C_DOT, out.cmd.omega_c_dot.into());
        out
    }

    /// Validates the parameters and runs the checks of [`gains`] on the current inputs.
    fn configure(s: &mut Store, ctx: &mut Ctx<'_>) -> Result<Config, ModelError> {
        let cfg = Config::from_store(s).map_err(ModelError::Error)?;
        let out = Self::compute(&cfg, s);
        let p = &cfg.params;
        let cond = gains::Conditions {
            m: p.m,
            kx: p.kx,
            kv: p.kv,
            kr: p.kr,
            komega: p.komega,
            lmin: cfg.inertia_bounds.0,
            lmax: cfg.inertia_bounds.1,
            psi0: out.psi,
            e_omega0: out.e_omega.norm(),
            e_x0: out.e_x.norm(),
            b: p.m * (p.g + s.real[vr::ACCEL_BOUND as usize]),
        };
        for (level, msg) in cond.findings() {
            match level {
                gains::Level::Warning => ctx.warn(&msg),
                gains::Level::Info => ctx.info(&msg),
            }
        }
        if out.cmd.degenerate.force || out.cmd.degenerate.heading {
            ctx.info(&format!(
                "initial command is degenerate ({:?}): fallback axes are used (see the documentation)",
                out.cmd.degenerate
            ));
        }
        Ok(cfg)
    }
}

impl Model for Geometric {
    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "geometric",
            name: "Tern geometric tracking controller on SE(3)",
            description: "Lee, Leok, McClamroch 2010 geometric tracking controller (seed 004) in NED with thrust along \
                          -b3: thrust, body moment and rotor-speed commands from position, velocity, attitude and \
                          angular velocity and a reference to snap; analytic commanded angular velocity and \
                          acceleration.",
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        vars::table()
    }

    fn new(store: &Store) -> Self {
        // Rebuilt from the parameters, so a deserialized FMU state is complete: the
        // controller has no state to save.
        Geometric {
            cfg: Config::from_store(store).ok(),
        }
    }

    fn initialize(&mut self, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.cfg = Some(Self::configure(s, ctx)?);
        Ok(())
    }

    fn step(&mut self, _s: &mut Store, _t: f64, _dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        if self.cfg.is_none() {
            return Err(ModelError::Error("model used before initialization".into()));
        }
        Ok(())
    }

    fn outputs(&mut self, s: &mut Store, _t: f64) {
        if let Some(cfg) = &self.cfg {
            Self::compute(cfg, s);
        }
    }

    fn parameters_changed(&mut self, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        // Tunable gains: re-validate (positivity) without the initial-condition checks.
        self.cfg = Some(Config::from_store(s).map_err(ModelError::Error)?);
        Ok(())
    }

    fn save(&self, _w: &mut StateWriter) {}

    fn load(&mut self, _r: &mut StateReader<'_>) -> Result<(), StateError> {
        Ok(())
    }
}

#[cfg(test)]
mod tests;
