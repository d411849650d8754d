//! # leader-follower: the `leader_follower` FMU, seed 003 sec. 4.1
//!
//! Leader-follower formation control of underactuated AUVs (seed 003 sec. 4.1) for the `auv3`
//! plant, NED horizontal plane, SI units. The follower tracks the virtual point
//! `eta_r = eta_m + R(psi_m) l`, `l = [d cos theta, d sin theta]`, of its leader: line-of-sight
//! kinematic control (`rho -> delta`, `alpha -> 0`, [`law::kinematic`]) and the adaptive dynamic
//! control `tau = -diag(k6, k7) z + cross terms + W_hat^T S(Z)` with an RBF network `S(Z)`
//! ([`law::Rbf`]) compensating the unknown model and bounded disturbances,
//! `W_hat_i' = -Gamma_i (S(Z) z_i + sigma_i W_hat_i)`. The NN input is
//! `Z = [u, v, r, alpha_u', alpha_r']`, the derivatives from dirty-derivative filters (so no leader
//! accelerations are needed).
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod law;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};

pub use vars::vr;

/// Parameters parsed at initialization (rebuilt from the store, never serialized).
#[derive(Debug, Clone)]
pub struct Config {
    d: f64,
    theta: f64,
    delta: f64,
    k: [f64; 4],
    gamma: [f64; 2],
    sigma: [f64; 2],
    rbf: law::Rbf,
    t_filter: f64,
    rho_min: f64,
}

fn real(s: &Store, v: u32) -> f64 {
    s.real[v as usize]
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let pos = |v: u32, n: &str| {
            let x = real(s, v);
            if x > 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(format!("parameter {n} = {x} must be positive"))
            }
        };
        let nonneg = |v: u32, n: &str| {
            let x = real(s, v);
            if x >= 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(format!("parameter {n} = {x} must be >= 0"))
            }
        };
        let delta = pos(DELTA, "delta")?;
        let k5 = real(s, K5);
        law::k5_condition(
            k5,
            nonneg(D22, "d22")?,
            pos(M11, "m11")?,
            nonneg(U_R_MAX, "U_r_max")?,
            delta,
        )?;
        let range: Vec<f64> = (0..5).map(|k| real(s, NN_RANGE + k)).collect();
        let levels = s.integer[NN_LEVELS as usize];
        let rbf = law::Rbf::grid(usize::try_from(levels).unwrap_or(0), &range, real(s, NN_WIDTH))?;
        Ok(Config {
            d: nonneg(D, "d")?,
            theta: real(s, THETA),
            delta,
            k: [pos(K4, "k4")?, k5, pos(K6, "k6")?, pos(K7, "k7")?],
            gamma: [nonneg(GAMMA, "Gamma[1]")?, nonneg(GAMMA + 1, "Gamma[2]")?],
            sigma: [nonneg(SIGMA, "sigma[1]")?, nonneg(SIGMA + 1, "sigma[2]")?],
            rbf,
            t_filter: pos(T_FILTER, "t_filter")?,
            rho_min: pos(RHO_MIN, "rho_min")?,
        })
    }
}

fn state(s: &Store, base: [u32; 6]) -> law::State {
    let r = |k: usize| real(s, base[k]);
    law::State {
        p: [r(0), r(1)],
        psi: r(2),
        nu: [r(3), r(4)],
        r: r(5),
    }
}

/// What the outputs and the adaptation need at one instant.
#[derive(Debug, Clone)]
struct Eval {
    kin: law::Kinematic,
    z: [f64; 2],
    tau: [f64; 2],
    s: Vec<f64>,
}

/// The leader-follower controller.
#[derive(Debug, Clone)]
pub struct LeaderFollower {
    /// `W_hat_1`, `W_hat_2` (sized by `initialize` from the NN of the configuration; by `load`
    /// from the saved state).
    w: [Vec<f64>; 2],
    /// Dirty-derivative filter states of `alpha_u`, `alpha_r`.
    zeta: [f64; 2],
}

impl LeaderFollower {
    fn eval(&self, cfg: &Config, s: &Store) -> Eval {
        use vr::*;
        let f = state(s, [X, Y, PSI, U, V, R]);
        let m = state(s, [LEADER_X, LEADER_Y, LEADER_PSI, LEADER_U, LEADER_V, LEADER_R]);
        let rf = law::reference(&m, cfg.d, cfg.theta);
        let [k4, k5, k6, k7] = cfg.k;
        let kin = law::kinematic(&f, &rf, cfg.delta, k4, k5, cfg.rho_min);
        let z = [f.nu[0] - kin.alpha_u, f.r - kin.alpha_r];
        let da = [
            (kin.alpha_u - self.zeta[0]) / cfg.t_filter,
            (kin.alpha_r - self.zeta[1]) / cfg.t_filter,
        ];
        let mut sv = Vec::with_capacity(cfg.rbf.len());
        cfg.rbf.eval(&[f.nu[0], f.nu[1], f.r, da[0], da[1]], &mut sv);
        let cross = law::cross_terms(&kin, cfg.delta, cfg.rho_min);
        let nn = |w: &[f64]| w.iter().zip(&sv).map(|(a, b)| a * b).sum::<f64>();
        let tau = [
            -k6 * z[0] + cross[0] + nn(&self.w[0]),
            -k7 * z[1] + cross[1] + nn(&self.w[1]),
        ];
        Eval { kin, z, tau, s: sv }
    }
}

impl Model for LeaderFollower {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "leader_follower",
            name: "Tern leader-follower formation controller (seed 003 sec. 4.1)",
            description: "Leader-follower formation of underactuated AUVs (seed 003 sec. 4.1) for the auv3 plant: reference \
                          eta_r = eta_m + R(psi_m) l, line-of-sight kinematic control (rho -> delta, alpha -> 0) and the \
                          adaptive dynamic control with RBF neural-network compensation of the unknown model and bounded \
                          disturbances.",
            start_time: 0.0,
            stop_time: 120.0,
            step_size: 0.05,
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
        LeaderFollower {
            w: [Vec::new(), Vec::new()],
            zeta: [0.0; 2],
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let n = cfg.rbf.len();
        self.w = [vec![0.0; n], vec![0.0; n]];
        self.zeta = [0.0; 2];
        let ev = self.eval(cfg, s);
        // Start the filters at the current virtual controls: alpha' estimates start at 0.
        self.zeta = [ev.kin.alpha_u, ev.kin.alpha_r];
        self.outputs(cfg, s, 0.0);
        Ok(())
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, _t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let ev = self.eval(cfg, s);
        for i in 0..2 {
            let (g, sg) = (cfg.gamma[i], cfg.sigma[i]);
            for (w, sj) in self.w[i].iter_mut().zip(&ev.s) {
                *w -= dt * g * (sj * ev.z[i] + sg * *w);
            }
        }
        let a = 1.0 - (-dt / cfg.t_filter).exp();
        self.zeta[0] += (ev.kin.alpha_u - self.zeta[0]) * a;
        self.zeta[1] += (ev.kin.alpha_r - self.zeta[1]) * a;
        if self.w.iter().flatten().chain(&self.zeta).any(|v| !v.is_finite()) {
            return Err(ModelError::Discard(format!(
                "controller state is not finite after a step of {dt} s"
            )));
        }
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        use vr::*;
        let ev = self.eval(cfg, s);
        let norm = self.w.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
        for (v, x) in [
            (TAU_X, ev.tau[0]),
            (TAU_N, ev.tau[1]),
            (RHO, ev.kin.rho),
            (ALPHA, ev.kin.alpha),
            (RHO_BAR, ev.kin.rho - cfg.delta),
            (Z1, ev.z[0]),
            (Z2, ev.z[1]),
            (W_HAT_NORM, norm),
            (CHI, ev.kin.chi),
            (ALPHA_U, ev.kin.alpha_u),
            (ALPHA_R, ev.kin.alpha_r),
        ] {
            s.real[v as usize] = x;
        }
    }

    fn parameters_changed(&mut self, cfg: &Config, _s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        if cfg.rbf.len() != self.w[0].len() {
            return Err(ModelError::Error(
                "the NN size cannot change after initialization".into(),
            ));
        }
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.zeta);
        w.f64s(&self.w[0]);
        w.f64s(&self.w[1]);
    }

    /// The weights come back with the length they were saved with: that of the NN the
    /// restored parameters configure.
    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        r.f64s_into(&mut self.zeta)?;
        let w = [r.f64s()?, r.f64s()?];
        if w[0].len() != w[1].len() {
            return Err(StateError(format!(
                "serialized state: W_hat_1 has {} weights, W_hat_2 {}",
                w[0].len(),
                w[1].len()
            )));
        }
        self.w = w;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
