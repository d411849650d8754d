//! # finite-time: the controller of the `finite_time` FMU
//!
//! Seed 001, second talk (Prabhakaran, Sanyal, Warier, "Integrated guidance and nonlinear
//! feedback control of underactuated unmanned aerial vehicles in SE(3)"): finite-time
//! translational guidance (eq. 5-6), the desired attitude from the thrust direction
//! (eq. 7-8) and finite-time attitude tracking on TSO(3) (eq. 9-10). NED world frame, FRD
//! body frame, thrust `f > 0` along `-b3`: the plant is `m v' = m g e3 - f R e3`,
//! `J Omega' = J Omega x Omega + tau`. See [`law`] for the equations, their reading and the
//! regularisation, [`jet`] for the analytic derivatives, [`gains`] for the checks.
//!
//! Inputs are the `multirotor` outputs (`p`, `v`, `R`, `omega`) and the `reference` outputs
//! (`p_d`, `v_d`, `a_d`, `j_d`, `s_d`, `b1d`, `b1d_dot`, `b1d_ddot`); outputs are the plant's
//! inputs `f`, `tau[i]`, `w_cmd[i]` plus diagnostics. The controller is stateless and every
//! output is direct feedthrough.
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod gains;
pub mod jet;
pub mod law;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, Store, Variable};
use multirotor::signals::gains as checks;
use plant_physics::linalg::{mat3, rows, v3};
use plant_physics::{RigidBodyState, RotorFrame};

pub use vars::vr;

/// What the finite-time controller derives from its parameters: the law's parameters and the
/// rotor frame of the inverse allocation.
#[derive(Debug, Clone)]
pub struct Config {
    params: law::Params,
    frame: RotorFrame,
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
        gains::spd_bounds(&j, "J").map_err(|e| format!("parameter J: {e}"))?;
        let tr = "seed 001, second talk: translational theorem, eq. (5)-(6)";
        let att = "seed 001, second talk: attitude theorem, eq. (9)-(10)";
        let k = gains::positive(s.real[K as usize], "k", tr)?;
        let pm = mat3(s.mat3(PM));
        gains::spd_bounds(&pm, "P").map_err(|e| format!("gain P: {e} ({tr})"))?;
        let p_tr = gains::exponent(s.real[P_TR as usize], "p_tr", tr)?;
        let kappa = gains::positive(s.real[KAPPA as usize], "kappa", att)?;
        let kp = gains::positive(s.real[KP as usize], "k_p", att)?;
        let kk = v3(s.vec3(KK));
        for i in 0..3 {
            gains::positive(kk[i], &format!("K[{}]", i + 1), att)?;
        }
        let l = mat3(s.mat3(L));
        gains::spd_bounds(&l, "L").map_err(|e| format!("gain L: {e} ({att})"))?;
        let p_att = gains::exponent(s.real[P_ATT as usize], "p_att", att)?;
        let eps_b = gains::regularisation(s.real[EPS_B as usize], "eps_b")?;
        let eps_sigma = gains::regularisation(s.real[EPS_SIGMA as usize], "eps_sigma")?;
        let eps_s = gains::regularisation(s.real[EPS_S as usize], "eps_s")?;
        let heading = match s.integer[HEADING as usize] {
            0 => law::Heading::Seed,
            1 => law::Heading::Reference,
            h => return Err(format!("parameter heading = {h}: 0 eq. (8), 1 reference b1d")),
        };
        let thrust_limits = s.boolean[LIMIT_THRUST as usize].then(|| (s.real[F_MIN as usize], s.real[F_MAX as usize]));
        if let Some((lo, hi)) = thrust_limits
            && (lo.is_nan() || hi.is_nan() || lo > hi)
        {
            return Err(format!("thrust limits f_min = {lo} N > f_max = {hi} N"));
        }
        Ok(Config {
            params: law::Params {
                m,
                g,
                j,
                k,
                pm,
                p_tr,
                kappa,
                kp,
                kk,
                l,
                p_att,
                eps_b,
                eps_sigma,
                eps_s,
                heading,
                projection: s.boolean[THRUST_PROJECTION as usize],
                thrust_limits,
            },
            frame: crate::vars::ROTORS.frame(s)?,
        })
    }
}

/// The finite-time controller (stateless: its configuration is all it needs).
#[derive(Debug, Clone)]
pub struct FiniteTime;

impl FiniteTime {
    /// The measured state from the inputs.
    pub fn state(s: &Store) -> RigidBodyState {
        vars::STATE.read(s)
    }

    /// The reference from the inputs.
    pub fn reference(s: &Store) -> law::Reference {
        law::Reference {
            x: vars::FLAT.read(s).x,
            b1d: vars::B1D_HEADING.read(s),
        }
    }

    fn compute(cfg: &Config, s: &mut Store) -> law::Output {
        use vr::*;
        let out = law::control(&cfg.params, &Self::state(s), &Self::reference(s));
        vars::COMMAND.write(s, &cfg.frame, out.f, &out.tau);
        s.real[F_DOT as usize] = out.f_dot;
        s.set_vec3(E_B, out.e_b.into());
        s.real[E_B_NORM as usize] = out.e_b.norm();
        s.set_vec3(E_V, out.e_v.into());
        s.set_vec3(SIGMA, out.sigma.into());
        s.set_vec3(U, out.u[0].into());
        s.set_mat3(R_D, rows(&out.r_d[0]));
        s.set_vec3(OMEGA_D, out.omega_d.into());
        s.set_vec3(OMEGA_D_DOT, out.omega_d_dot.into());
        s.set_vec3(E_OMEGA, out.omega_err.into());
        s.real[E_OMEGA_NORM as usize] = out.omega_err.norm();
        s.set_vec3(PSI, out.psi.into());
        s.set_vec3(S_K, out.s_k.into());
        s.real[ATT_ERR as usize] = out.att_angle;
        s.real[PHI as usize] = out.phi;
        s.real[V_TR as usize] = out.v_tr;
        s.real[V_ROT as usize] = out.v_rot;
        out
    }
}

impl Model for FiniteTime {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "finite_time",
            name: "Tern finite-time guidance and attitude tracking controller on TSE(3) (seed 001, second talk)",
            description: "Prabhakaran, Sanyal, Warier (seed 001, second talk) in NED with thrust along -b3: \
                          finite-time translational law (eq. 5-6), desired attitude from the thrust direction \
                          (eq. 7-8), finite-time attitude tracking on TSO(3) (eq. 9-10); thrust, body moment and \
                          rotor-speed commands.",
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
        // complete.
        FiniteTime
    }

    /// Computes the outputs and runs the checks of [`gains`] on the initial inputs.
    fn initialize(&mut self, cfg: &Config, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let out = Self::compute(cfg, s);
        let p = &cfg.params;
        let eps = [(p.eps_b, "eps_b"), (p.eps_sigma, "eps_sigma"), (p.eps_s, "eps_s")];
        checks::log(
            ctx,
            gains::findings(&p.kk, eps, out.phi, out.s_k.norm(), out.v_tr, out.v_rot),
        );
        if out.degenerate.force || out.degenerate.heading {
            ctx.info(&format!(
                "initial command is degenerate ({:?}): fallback axes are used (see the documentation)",
                out.degenerate
            ));
        }
        Ok(())
    }

    fn step(&mut self, _: &Config, _s: &mut Store, _t: f64, _dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        Ok(())
    }

    /// The tunable gains are re-validated by [`Model::configure`], so the default
    /// `parameters_changed` is right.
    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        Self::compute(cfg, s);
    }
}

#[cfg(test)]
mod tests;
