//! # exponential-ft: the controller of the `exponential_ft` FMU
//!
//! Seed 001, first talk (Warier, Sanyal, Sukumar, Prabhakaran, "Feedback tracking control
//! schemes for a class of underactuated vehicles in SE(3)"): exponential position tracking
//! through a dynamic extension of the thrust (`f'` is the control, `f` a controller state)
//! and finite-time tracking of the desired angular velocity `Omega^d` it produces. NED world
//! frame, FRD body frame, thrust `f > 0` along `-b3`: the plant is `m v' = m g e3 - f R e3`,
//! `J Omega' = J Omega x Omega + tau`. See [`law`] for the equations and the derivation of
//! the sign the seed prints inconsistently, [`gains`] for the initialization-time checks.
//!
//! Inputs are the `multirotor` outputs (`p`, `v`, `R`, `omega`) and the `reference` outputs
//! (`p_d`, `v_d`, `a_d`, `j_d`, `s_d`; the law needs no heading); outputs are the plant's
//! inputs `f`, `tau[i]` (wrench mode) and `w_cmd[i]` (rotor mode, through the inverse of the
//! plant's allocation matrix), plus diagnostics. The thrust `f` is the controller's state
//! (no direct feedthrough), saved and restored with the FMU state; every other output is
//! direct feedthrough.
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod gains;
pub mod law;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use multirotor::signals::gains as checks;
use nalgebra::{Matrix3, Vector3};
use plant_physics::linalg::mat3;
use plant_physics::{RigidBodyState, RotorFrame};

pub use vars::vr;

/// What the controller derives from its parameters: the law's parameters, the rotor frame of
/// the inverse allocation and the bounds of the settling-time estimate.
#[derive(Debug, Clone)]
pub struct Config {
    params: law::Params,
    frame: RotorFrame,
    /// `(lambda_min(L), lambda_max(J))` for the settling-time bound.
    l_min: f64,
    j_max: f64,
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
        let (_, j_max) = gains::spd_bounds(&j, "J").map_err(|e| format!("parameter J: {e}"))?;
        let l = mat3(s.mat3(L));
        let (l_min, _) = gains::spd_bounds(&l, "L").map_err(|e| {
            format!("gain L: {e} (seed 001, first talk: the angular-velocity theorem needs L positive definite)")
        })?;
        let pos = "seed 001, first talk: position theorem, alpha > 0 and zeta, lambda in R+";
        let alpha = gains::positive(s.real[ALPHA as usize], "alpha", pos)?;
        let zeta = gains::positive(s.real[ZETA as usize], "zeta", pos)?;
        let lambda = gains::positive(s.real[LAMBDA as usize], "lambda", pos)?;
        let p = gains::exponent(s.real[P_FT as usize], "p_ft")?;
        let f_eps = s.real[F_EPS as usize];
        if !(f_eps > 0.0 && f_eps.is_finite()) {
            return Err(format!("parameter f_eps = {f_eps} N must be positive"));
        }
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
            alpha,
            zeta,
            lambda,
            l,
            p,
            f_eps,
            thrust_limits,
        };
        Ok(Config {
            params,
            frame: crate::vars::ROTORS.frame(s)?,
            l_min,
            j_max,
        })
    }
}

/// The controller: its state is the thrust `f` of the dynamic extension (plus the sample it
/// integrates over the next step).
///
/// Sample timing: `step` from `t` integrates `f` with the measured state and the reference of the
/// last evaluation of the outputs at FMU time `t` (after the master's exchange at `t`: the plant
/// and the reference at `t`, under Jacobi and under a Gauss-Seidel sweep that steps the plant
/// first alike), else with the inputs present at `fmi2DoStep`. With the inputs present at
/// `fmi2DoStep` alone, a Gauss-Seidel run (plant first) would pair `f(t)` with the plant at
/// `t + h` and depart from the Jacobi run by 6e-4 m on the seed's helix.
#[derive(Debug, Clone)]
pub struct ExponentialFt {
    /// Thrust state \[N\].
    f: f64,
    /// The inputs of the last output evaluation, with its FMU time.
    sample: Option<(f64, RigidBodyState, law::Reference)>,
}

fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + b.abs())
}

impl ExponentialFt {
    /// The measured state from the inputs.
    pub fn state(s: &Store) -> RigidBodyState {
        vars::STATE.read(s)
    }

    /// The reference from the inputs.
    pub fn reference(s: &Store) -> law::Reference {
        law::Reference {
            x: vars::FLAT.read(s).x,
        }
    }

    /// The thrust state \[N\].
    pub fn thrust(&self) -> f64 {
        self.f
    }

    fn compute(cfg: &Config, f: f64, s: &mut Store) -> law::Output {
        use vr::*;
        let out = law::control(&cfg.params, &Self::state(s), &Self::reference(s), f);
        vars::COMMAND.write(s, &cfg.frame, f, &out.tau);
        s.real[F_DOT as usize] = out.f_dot;
        s.set_vec3(E_B, out.e_b.into());
        s.real[E_B_NORM as usize] = out.e_b.norm();
        s.set_vec3(E_V, out.e_v.into());
        s.set_vec3(E_A, out.e_a.into());
        s.set_vec3(SIGMA, out.sigma.into());
        s.set_vec3(SIGMA_DOT, out.sigma_dot.into());
        s.set_vec3(OMEGA_D, out.omega_d.into());
        s.set_vec3(OMEGA_D_DOT, out.omega_d_dot.into());
        s.set_vec3(E_OMEGA, out.e_omega.into());
        s.real[E_OMEGA_NORM as usize] = out.e_omega.norm();
        s.real[V_ROT as usize] = out.v_rot;
        s.real[T_SETTLE as usize] = cfg.settling(out.v_rot).bound(out.v_rot);
        s.real[THRUST_ANGLE as usize] = out.thrust_angle;
        out
    }

    fn initial_thrust(cfg: &Config, s: &Store) -> f64 {
        if s.boolean[vr::F0_AUTO as usize] {
            law::least_squares_thrust(&cfg.params, &Self::state(s), &Self::reference(s))
        } else {
            s.real[vr::F0 as usize]
        }
    }
}

impl Config {
    fn settling(&self, v0: f64) -> gains::Settling {
        gains::Settling::new(self.l_min, self.j_max, self.params.p, v0)
    }
}

impl Model for ExponentialFt {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "exponential_ft",
            name: "Tern exponential position / finite-time angular-velocity tracking controller (seed 001, first talk)",
            description: "Warier, Sanyal, Sukumar, Prabhakaran (seed 001, first talk) in NED with thrust along -b3: \
                          exponential position tracking with the thrust rate f' as control (dynamic extension, f \
                          integrated inside the FMU) and finite-time tracking of the desired angular velocity; \
                          thrust, body moment and rotor-speed commands.",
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

    fn new(store: &Store) -> Self {
        // The thrust state of the start values; initialize derives f(0) (f0 or the least
        // squares fit), load restores it.
        ExponentialFt {
            f: store.real[vr::F0 as usize],
            sample: None,
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let mut f = Self::initial_thrust(cfg, s);
        if !f.is_finite() {
            return Err(ModelError::Error(format!("initial thrust f(0) = {f} N is not finite")));
        }
        if let Some((lo, hi)) = cfg.params.thrust_limits {
            f = f.clamp(lo, hi);
        }
        let out = Self::compute(cfg, f, s);
        let p = &cfg.params;
        checks::log(
            ctx,
            gains::findings(p.alpha, p.zeta, p.lambda, f, p.f_eps, cfg.settling(out.v_rot)),
        );
        self.f = f;
        Ok(())
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let (x, d) = match self.sample {
            Some((ts, x, d)) if same_time(ts, t) => (x, d),
            _ => (Self::state(s), Self::reference(s)),
        };
        let f = law::advance_thrust(&cfg.params, &x, &d, self.f, dt);
        if !f.is_finite() {
            return Err(ModelError::Discard(format!("thrust state became {f} N")));
        }
        self.f = f;
        Ok(())
    }

    /// The tunable gains are re-validated by [`Model::configure`] (positivity, p in (1, 2), L
    /// positive definite) and the thrust state carries on, so the default `parameters_changed`
    /// is right.
    fn outputs(&mut self, cfg: &Config, s: &mut Store, t: f64) {
        Self::compute(cfg, self.f, s);
        self.sample = Some((t, Self::state(s), Self::reference(s)));
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64(self.f);
        w.bool(self.sample.is_some());
        if let Some((t, x, d)) = &self.sample {
            w.f64(*t);
            for v in [x.p, x.v, x.omega].iter().chain(d.x.iter()) {
                w.f64s(v.as_slice());
            }
            // row-major, as the inputs R[i,j]
            w.f64s(x.r.transpose().as_slice());
        }
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.f = r.f64()?;
        self.sample = if r.bool()? {
            let t = r.f64()?;
            let mut v = [[0.0; 3]; 8];
            for a in v.iter_mut() {
                r.f64s_into(a)?;
            }
            let mut m = [0.0; 9];
            r.f64s_into(&mut m)?;
            let x = RigidBodyState {
                p: Vector3::from(v[0]),
                v: Vector3::from(v[1]),
                r: Matrix3::from_row_slice(&m),
                omega: Vector3::from(v[2]),
            };
            let d = law::Reference {
                x: [v[3], v[4], v[5], v[6], v[7]].map(Vector3::from),
            };
            Some((t, x, d))
        } else {
            None
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests;
