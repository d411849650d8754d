//! # consensus: the `consensus` FMU, seed 003 sec. 4.2
//!
//! The per-vehicle controller of the consensus-based decentralised formation of underactuated
//! AUVs (seed 003 sec. 4.2) for the `auv3` plant, NED horizontal plane, SI units:
//! path following of the formation reference `eta_id(w_i) = eta_d(w_i) + R(psi_d(w_i)) l_i` by
//! backstepping with estimation of the world-frame current force `b` and of the yaw disturbance
//! `w3` ([`law::tracking`], [`law::yaw_moment`], [`law::adaptation`]), and the path-parameter
//! consensus law inside ([`law::sign_consensus`] for fixed/switching topologies,
//! [`law::delayed_consensus`] for delayed communication). Neighbours' `w_j`, `w_j'` and link
//! status arrive through ordinary inputs (8 slots + the virtual leader); the master models the
//! links.
//!
//! The consensus law is sampled: at the end of each step the rate for the next step is computed
//! from the own `w_i(t+h)` and the neighbours' values received at `t`, extrapolated by `h` with
//! their announced rate (exact for neighbours running this law and for the `path` FMU with
//! constant `U_p`). `varpi_dot` is that held rate: no direct feedthrough, no algebraic loop
//! between vehicles, and the path-following law uses exactly the rate the path parameter moves
//! with.
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod law;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use nalgebra::Vector2;
use path::Path;

pub use vars::{K, vr};

/// Parameters parsed at initialization (rebuilt from the store, never serialized).
#[derive(Debug, Clone)]
pub struct Config {
    path: Path,
    plant: law::Plant,
    gains: law::Gains,
    l: [f64; 2],
    a: [f64; K],
    a0: f64,
    law: i32,
    alpha: f64,
    beta: f64,
    sign_eps: f64,
    t_filter: f64,
    t_speed: f64,
    /// Projection bounds `(b_max, w3_max)` of the adaptive estimates.
    bounds: (f64, f64),
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let path = vars::PATH.parse(s)?;
        let names = ["m11", "m22", "m33", "d11", "d22", "d33"];
        let mut md = [0.0; 6];
        for k in 0..6 {
            md[k] = if k < 3 {
                s.positive(M11 + k as u32, names[k])?
            } else {
                s.non_negative(M11 + k as u32, names[k])?
            };
        }
        let plant = law::Plant {
            m: [md[0], md[1], md[2]],
            d: [md[3], md[4], md[5]],
        };
        let gains = law::Gains {
            k_e: s.positive(K_E, "k_e")?,
            k_mu: s.positive(K_MU, "k_mu")?,
            k_z2: s.positive(K_Z2, "k_z2")?,
            lambda: s.positive(LAMBDA, "Lambda")?,
            sigma: s.positive(SIGMA, "sigma")?,
            delta: [s.real[DELTA as usize], s.real[DELTA as usize + 1]],
            gamma2_min: s.positive(GAMMA2_MIN, "gamma2_min")?,
            r_max: s.positive(R_MAX, "r_max")?,
        };
        let bounds = (s.positive(B_MAX, "b_max")?, s.positive(W3_MAX, "w3_max")?);
        let mut a = [0.0; K];
        for (k, ak) in a.iter_mut().enumerate() {
            *ak = s.non_negative(A + k as u32, &format!("a[{}]", k + 1))?;
        }
        let law = s.integer[LAW as usize];
        let alpha = s.non_negative(ALPHA, "alpha")?;
        let beta = s.non_negative(BETA, "beta")?;
        let v_l_max = s.non_negative(V_L_MAX, "v_l_max")?;
        match law {
            0 if beta <= v_l_max => {
                return Err(format!(
                    "law 0 needs beta > v_l_max (seed 003 sec. 4.2, lemma of the fixed topology): beta = {beta}, \
                     v_l_max = {v_l_max}"
                ));
            }
            0 => {}
            1 if alpha <= 0.0 => return Err("law 1 needs alpha (the gain gamma of the delayed law) > 0".into()),
            1 => {}
            k => return Err(format!("parameter law = {k}: 0 sign consensus, 1 delayed law")),
        }
        Ok(Config {
            path,
            plant,
            gains,
            l: [s.real[L as usize], s.real[L as usize + 1]],
            a,
            a0: s.non_negative(A0, "a0")?,
            law,
            alpha,
            beta,
            sign_eps: s.non_negative(SIGN_EPS, "sign_eps")?,
            t_filter: s.positive(T_FILTER, "t_filter")?,
            t_speed: s.positive(T_SPEED, "t_speed")?,
            bounds,
        })
    }

    /// Neighbours (and the leader, last) with weights times link status, their path parameters
    /// extrapolated by `h` with their announced rates.
    fn neighbours(&self, s: &Store, h: f64) -> [law::Neighbour; K + 1] {
        use vr::*;
        let r = |v: u32| s.real[v as usize];
        let ok = |v: f64| if v > 0.5 { 1.0 } else { 0.0 };
        std::array::from_fn(|k| {
            let (a, w, wd) = if k < K {
                let k = k as u32;
                (
                    self.a[k as usize] * ok(r(NBR_OK + k)),
                    r(NBR_VARPI + k),
                    r(NBR_VARPI_DOT + k),
                )
            } else {
                (self.a0 * ok(r(LEADER_OK)), r(LEADER_VARPI), r(LEADER_VARPI_DOT))
            };
            law::Neighbour {
                a,
                w: w + h * wd,
                w_dot: wd,
            }
        })
    }
}

/// The internal state.
#[derive(Debug, Clone, Copy, PartialEq)]
struct State {
    varpi: f64,
    rate: f64,
    v_r: f64,
    s: f64,
    b_hat: Vector2<f64>,
    w3_hat: f64,
    zeta: f64,
}

/// Everything the outputs need at one instant.
#[derive(Debug, Clone, Copy)]
struct Eval {
    trk: law::Tracking,
    tau_r: f64,
    z2: f64,
}

/// The consensus formation controller.
#[derive(Debug, Clone)]
pub struct Consensus {
    x: State,
}

fn vehicle(s: &Store) -> law::Vehicle {
    use vr::*;
    let r = |v: u32| s.real[v as usize];
    law::Vehicle {
        eta: Vector2::new(r(X), r(Y)),
        psi: r(PSI),
        nu: Vector2::new(r(U), r(V)),
        r: r(R),
    }
}

impl Consensus {
    fn eval(cfg: &Config, x: &State, s: &Store) -> Eval {
        let veh = vehicle(s);
        let rf = law::reference(&cfg.path, x.varpi, cfg.l);
        let trk = law::tracking(&cfg.plant, &cfg.gains, &veh, &rf, x.v_r, &x.b_hat);
        let r_d_dot = (trk.r_d - x.zeta) / cfg.t_filter;
        let (tau_r, z2) = law::yaw_moment(&cfg.plant, &cfg.gains, &veh, &trk, r_d_dot, x.w3_hat);
        Eval { trk, tau_r, z2 }
    }

    /// The rate for the coming step from the own path parameter and the neighbours' data
    /// extrapolated by `h`; law 1 holds the previous rate while no edge is up.
    fn consensus(cfg: &Config, s: &Store, varpi: f64, h: f64, last: f64) -> (f64, f64) {
        match cfg.law {
            0 => law::sign_consensus(varpi, &cfg.neighbours(s, h), cfg.alpha, cfg.beta, cfg.sign_eps),
            // No extrapolation: w_j(t - tau) and w_j'(t - tau) (the rate over [t - tau, t - tau + h])
            // then lag the rate applied over [t + h, t + 2h] by the same tau + h, so the sampled law
            // keeps the factorisation of the continuous one (see the documentation).
            _ => law::delayed_consensus(varpi, &cfg.neighbours(s, 0.0), cfg.alpha).unwrap_or((last, 0.0)),
        }
    }
}

impl Model for Consensus {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "consensus",
            name: "Tern consensus-based decentralised formation controller (seed 003 sec. 4.2)",
            description: "Per-vehicle controller of the consensus formation of underactuated AUVs (seed 003 sec. 4.2) for the \
                          auv3 plant: backstepping path following of eta_id = eta_d(w) + R(psi_d) l with adaptive \
                          estimation of the current force b and yaw disturbance w3, and the path-parameter consensus law \
                          (sign law for fixed/switching topologies, delayed law) over neighbour inputs.",
            start_time: 0.0,
            stop_time: 120.0,
            step_size: 0.1,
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
        Consensus {
            x: State {
                varpi: store.real[vr::VARPI0 as usize],
                rate: 0.0,
                v_r: 0.0,
                s: 0.0,
                b_hat: Vector2::zeros(),
                w3_hat: 0.0,
                zeta: 0.0,
            },
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let varpi = s.real[vr::VARPI0 as usize];
        let (rate, cs) = Self::consensus(cfg, s, varpi, 0.0, 0.0);
        let mut x = State {
            varpi,
            rate,
            v_r: 0.0,
            s: cs,
            b_hat: Vector2::zeros(),
            w3_hat: 0.0,
            zeta: 0.0,
        };
        x.zeta = Self::eval(cfg, &x, s).trk.r_d;
        self.x = x;
        self.outputs(cfg, s, 0.0);
        Ok(())
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, _t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let x = self.x;
        let ev = Self::eval(cfg, &x, s);
        let (b_dot, w3_dot) = law::adaptation(&cfg.plant, &cfg.gains, s.real[vr::PSI as usize], &ev.trk.mu, ev.z2);
        let varpi = x.varpi + dt * x.rate;
        let (rate, cs) = Self::consensus(cfg, s, varpi, dt, x.rate);
        let y = State {
            varpi,
            rate,
            v_r: x.v_r + (x.rate - x.v_r) * (1.0 - (-dt / cfg.t_speed).exp()),
            s: cs,
            b_hat: law::project_disc(x.b_hat + b_dot * dt, cfg.bounds.0),
            w3_hat: (x.w3_hat + w3_dot * dt).clamp(-cfg.bounds.1, cfg.bounds.1),
            zeta: x.zeta + (ev.trk.r_d - x.zeta) * (1.0 - (-dt / cfg.t_filter).exp()),
        };
        let finite = [y.varpi, y.rate, y.b_hat.x, y.b_hat.y, y.w3_hat, y.zeta]
            .iter()
            .all(|v| v.is_finite());
        if !finite {
            return Err(ModelError::Discard(format!(
                "controller state is not finite after a step of {dt} s"
            )));
        }
        self.x = y;
        Ok(())
    }

    /// The tunable weights and gains are read from the configuration, which the layer rebuilds
    /// after a change, so the default `parameters_changed` (nothing else to update) is right.
    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        use vr::*;
        let x = self.x;
        let ev = Self::eval(cfg, &x, s);
        let mut w = |v: u32, val: f64| s.real[v as usize] = val;
        w(TAU_X, ev.trk.tau_u);
        w(TAU_N, ev.tau_r);
        w(VARPI, x.varpi);
        w(VARPI_DOT, x.rate);
        w(E, ev.trk.e.x);
        w(E + 1, ev.trk.e.y);
        w(B_HAT, x.b_hat.x);
        w(B_HAT + 1, x.b_hat.y);
        w(W3_HAT, x.w3_hat);
        w(FORMATION_ERROR, ev.trk.e.norm());
        w(MU, ev.trk.mu.x);
        w(MU + 1, ev.trk.mu.y);
        w(Z2, ev.z2);
        w(R_D, ev.trk.r_d);
        w(CONSENSUS_S, x.s);
        w(V_R, x.v_r);
    }

    fn save(&self, w: &mut StateWriter) {
        let x = &self.x;
        w.f64s(&[x.varpi, x.rate, x.v_r, x.s, x.b_hat.x, x.b_hat.y, x.w3_hat, x.zeta]);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        let mut a = [0.0; 8];
        r.f64s_into(&mut a)?;
        self.x = State {
            varpi: a[0],
            rate: a[1],
            v_r: a[2],
            s: a[3],
            b_hat: Vector2::new(a[4], a[5]),
            w3_hat: a[6],
            zeta: a[7],
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests;
