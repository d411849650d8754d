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

use fmu_export::{Ctx, Model, ModelError, ModelInfo, Store, Variable};
use plant_physics::linalg::{mat3, rows};
use plant_physics::{RigidBodyState, RotorFrame};

pub use vars::vr;

/// What the geometric controller derives from its parameters: the law's parameters, the rotor
/// frame of the inverse allocation and the inertia bounds of the gain checks.
#[derive(Debug, Clone)]
pub struct Config {
    params: law::Params,
    frame: RotorFrame,
    inertia_bounds: (f64, f64),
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

/// The geometric tracking controller (stateless: its configuration is all it needs).
#[derive(Debug, Clone)]
pub struct Geometric;

impl Geometric {
    /// The measured state from the inputs.
    pub fn state(s: &Store) -> RigidBodyState {
        vars::STATE.read(s)
    }

    /// The reference from the inputs.
    pub fn reference(s: &Store) -> law::Reference {
        law::Reference {
            x: vars::FLAT.read(s).x,
            b1d: vars::HEADING.read(s),
        }
    }

    fn compute(cfg: &Config, s: &mut Store) -> law::Output {
        use vr::*;
        let out = law::control(&cfg.params, &Self::state(s), &Self::reference(s));
        vars::COMMAND.write(s, &cfg.frame, out.f, &out.tau);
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
}

impl Model for Geometric {
    type Config = Config;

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

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Config, ModelError> {
        Config::from_store(s).map_err(ModelError::Error)
    }

    fn new(_store: &Store) -> Self {
        // The configuration is rebuilt from the parameters, so a deserialized FMU state is
        // complete: the controller has no state to save.
        Geometric
    }

    /// Computes the outputs and runs the checks of [`gains`] on the initial inputs.
    fn initialize(&mut self, cfg: &Config, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let out = Self::compute(cfg, s);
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
        multirotor::signals::gains::log(ctx, cond.findings());
        if out.cmd.degenerate.force || out.cmd.degenerate.heading {
            ctx.info(&format!(
                "initial command is degenerate ({:?}): fallback axes are used (see the documentation)",
                out.cmd.degenerate
            ));
        }
        Ok(())
    }

    fn step(&mut self, _: &Config, _s: &mut Store, _t: f64, _dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        Ok(())
    }

    /// The tunable gains are re-validated by [`Model::configure`] (without the initial-condition
    /// checks), so the default `parameters_changed` is right.
    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        Self::compute(cfg, s);
    }
}

#[cfg(test)]
mod tests;
