//! # nn-path3d: 3-D path following with RBF neural-network adaptive control (`nn_path3d` FMU)
//!
//! Seed 003 sec. 3.3 for the 6-DOF REMUS 100 (`auv6`, torpedo actuation) following the path of
//! the `path` FMU (NED world, FRD body, ZYX Euler angles, SI units):
//!
//! * outer loop ([`law::kinematics`]): Serret-Frenet errors `l_n`, `l_b`, velocity-frame attitude
//!   errors `theta_e`, `psi_e`, the path-parameter law `U_p = varpi'`, and line-of-sight references
//!   `theta_e_d = atan(l_b/Delta)`, `psi_e_d = -atan(l_n/Delta)`;
//! * inner loop ([`law::channel`], [`law::adapt`]): per channel (pitch with the stern planes, yaw with
//!   the rudder) the RBF-NN adaptive law `u = (1/g_hat)(-f_hat + y_r'' + K_c^T e - u_r)` with
//!   `u_r = -B^T P e/eta`, weight laws with box projection, `P` from the Lyapunov equation;
//! * speed: `n_cmd = n_ff(U_d) + kp_U e_U + ki_U int e_U` with the REMUS 100 thrust-drag balance as
//!   feed-forward ([`law::Surge`]).
//!
//! The NN weights and the speed integral are the controller's state (saved with the FMU state).
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod law;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use law::{ChannelGains, ChannelOut, Guidance, Kinematics, MAX_NODES, PathPoint, Rbf, Surge, Vehicle};
use plant_physics::linalg::v3;

pub use vars::{U_D_DEFAULT, nominal_g, vr};

/// Parameters derived at initialization (rebuilt from the store, never serialized).
#[derive(Debug, Clone)]
pub struct Config {
    guidance: Guidance,
    gains: [ChannelGains; 2],
    rbf: Rbf,
    g0: [f64; 2],
    delta_max: f64,
    surge: Surge,
    kp_u: f64,
    ki_u: f64,
    n_max: f64,
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let guidance = Guidance {
            delta: s.positive(DELTA, "Delta")?,
            k_s: s.non_negative(K_S, "k_s")?,
            min_denominator: s.positive(MIN_DEN, "min_denominator")?,
        };
        let q1 = s.positive(Q1, "q1")?;
        let q2 = s.positive(Q2, "q2")?;
        let mut gains = Vec::with_capacity(2);
        let mut g0 = [0.0; 2];
        for i in 0..2u32 {
            let ch = i + 1;
            let k = [
                s.positive(K1 + i, &format!("k1[{ch}]"))?,
                s.positive(K2 + i, &format!("k2[{ch}]"))?,
            ];
            let p = law::lyapunov2(k[0], k[1], q1, q2)?;
            let g_box = [
                s.positive(G_MIN + i, &format!("g_min[{ch}]"))?,
                s.positive(G_MAX + i, &format!("g_max[{ch}]"))?,
            ];
            if g_box[0] >= g_box[1] {
                return Err(format!(
                    "g_min[{ch}] = {} must be below g_max[{ch}] = {}",
                    g_box[0], g_box[1]
                ));
            }
            let g = s.positive(G0 + i, &format!("g0[{ch}]"))?;
            if !(g_box[0]..=g_box[1]).contains(&g) {
                return Err(format!(
                    "g0[{ch}] = {g} must lie in [g_min, g_max] = [{}, {}]",
                    g_box[0], g_box[1]
                ));
            }
            g0[i as usize] = g;
            gains.push(ChannelGains {
                k,
                p,
                eta: s.positive(ETA + i, &format!("eta[{ch}]"))?,
                mu: [
                    s.non_negative(MU1 + i, &format!("mu1[{ch}]"))?,
                    s.non_negative(MU2 + i, &format!("mu2[{ch}]"))?,
                ],
                f_max: s.non_negative(F_MAX + i, &format!("f_max[{ch}]"))?,
                g_box,
            });
        }
        let rbf = Rbf::new(
            s.integer[RBF_NODES as usize],
            [s.real[RBF_SPAN as usize], s.real[RBF_SPAN as usize + 1]],
            s.real[RBF_WIDTH as usize],
        )?;
        let surge = Surge {
            rho: s.positive(RHO, "rho")?,
            diameter: s.positive(D_PROP, "D_prop")?,
            kt_0: s.positive(KT_0, "kt_0")?,
            kt_max: s.real[KT_MAX as usize],
            j_max: s.positive(J_MAX, "J_max")?,
            thrust_deduction: s.real[T_PROP as usize],
            wake: s.real[WAKE as usize],
            d_lin: s.non_negative(D_LIN_U, "d_lin_u")?,
            d_decay: s.non_negative(D_DECAY_U, "d_decay_u")?,
            d_quad: s.non_negative(D_QUAD_U, "d_quad_u")?,
        };
        if !(surge.thrust_deduction < 1.0 && surge.kt_max.is_finite() && surge.wake.is_finite()) {
            return Err(format!(
                "feed-forward model: t_prop = {} must be < 1, kt_max and wake finite",
                surge.thrust_deduction
            ));
        }
        Ok(Config {
            guidance,
            gains: [gains[0], gains[1]],
            rbf,
            g0,
            delta_max: s.non_negative(DELTA_MAX, "delta_max")?,
            surge,
            kp_u: s.non_negative(KP_U, "kp_U")?,
            ki_u: s.non_negative(KI_U, "ki_U")?,
            n_max: s.non_negative(N_MAX, "n_max")?,
        })
    }
}

/// The adaptive state: NN weights per channel and the speed-loop integral.
#[derive(Debug, Clone, PartialEq)]
struct Weights {
    w_f: [[f64; MAX_NODES]; 2],
    w_g: [[f64; MAX_NODES]; 2],
    xi_u: f64,
}

impl Weights {
    fn initial(g0: [f64; 2]) -> Self {
        Weights {
            w_f: [[0.0; MAX_NODES]; 2],
            w_g: [[g0[0]; MAX_NODES], [g0[1]; MAX_NODES]],
            xi_u: 0.0,
        }
    }
}

/// Everything computed from the inputs and the state at one instant.
#[derive(Debug, Clone, Copy)]
struct Eval {
    kin: Kinematics,
    ch: [ChannelOut; 2],
    /// Applied (saturated) channel controls.
    u_applied: [f64; 2],
    delta_s: f64,
    delta_r: f64,
    n_ff: f64,
    e_u: f64,
    n_cmd: f64,
    /// The speed integral may grow (not saturated in the direction of e_U).
    integrate_u: bool,
}

/// The RBF-NN adaptive 3-D path-following controller.
#[derive(Debug, Clone)]
pub struct NnPath3d {
    w: Weights,
}

impl NnPath3d {
    /// The measured vehicle (inputs).
    pub fn vehicle(s: &Store) -> Vehicle {
        use vr::*;
        Vehicle {
            p: v3(s.vec3(P)),
            euler: v3(s.vec3(EULER)),
            nu1: v3(s.vec3(NU)),
            nu2: v3(s.vec3(NU + 3)),
            nu1_dot: v3(s.vec3(NU_DOT)),
        }
    }

    /// The path point (inputs).
    pub fn path(s: &Store) -> PathPoint {
        use vr::*;
        PathPoint {
            p_d: v3(s.vec3(P_D)),
            t: v3(s.vec3(T)),
            n: v3(s.vec3(N)),
            b: v3(s.vec3(B)),
            kappa: s.real[KAPPA as usize],
            torsion: s.real[TORSION as usize],
        }
    }

    fn eval(cfg: &Config, w: &Weights, s: &Store) -> Eval {
        let veh = Self::vehicle(s);
        let kin = law::kinematics(&veh, &Self::path(s), &cfg.guidance);
        let sg = kin.sigma;
        let y = [
            [sg * kin.theta_e, sg * kin.theta_e_dot],
            [sg * kin.psi_e, sg * kin.psi_e_dot],
        ];
        let y_r = [kin.theta_ref.map(|x| sg * x), kin.psi_ref.map(|x| sg * x)];
        let ch: [ChannelOut; 2] =
            std::array::from_fn(|i| law::channel(&cfg.gains[i], &cfg.rbf, &w.w_f[i], &w.w_g[i], y[i], y_r[i]));
        let phi = veh.euler[0];
        let (ds, dr) = law::mix(phi, ch[0].u, ch[1].u);
        let lim = cfg.delta_max;
        let (delta_s, delta_r) = (ds.clamp(-lim, lim), dr.clamp(-lim, lim));
        let (u0, u1) = law::unmix(phi, delta_s, delta_r);
        let u_d = s.real[vr::U_D as usize];
        let e_u = u_d - s.real[vr::U as usize];
        let n_ff = cfg.surge.shaft_speed(u_d);
        let raw = n_ff + cfg.kp_u * e_u + cfg.ki_u * w.xi_u;
        let n_cmd = raw.clamp(0.0, cfg.n_max);
        let integrate_u = !((raw >= cfg.n_max && e_u > 0.0) || (raw <= 0.0 && e_u < 0.0));
        Eval {
            kin,
            ch,
            u_applied: [u0, u1],
            delta_s,
            delta_r,
            n_ff,
            e_u,
            n_cmd,
            integrate_u,
        }
    }

    fn write(&self, cfg: &Config, s: &mut Store) {
        use vr::*;
        let e = Self::eval(cfg, &self.w, s);
        let n = cfg.rbf.nodes();
        let r = &mut s.real;
        r[U_P as usize] = e.kin.u_p;
        r[N_CMD as usize] = e.n_cmd;
        r[DELTA_R_CMD as usize] = e.delta_r;
        r[DELTA_S_CMD as usize] = e.delta_s;
        r[L_N as usize] = e.kin.l_n;
        r[L_B as usize] = e.kin.l_b;
        r[S_1 as usize] = e.kin.s_1;
        r[THETA_E as usize] = e.kin.theta_e;
        r[PSI_E as usize] = e.kin.psi_e;
        r[THETA_E_D as usize] = e.kin.theta_ref[0];
        r[PSI_E_D as usize] = e.kin.psi_ref[0];
        r[E_U as usize] = e.e_u;
        r[N_FF as usize] = e.n_ff;
        for i in 0..2 {
            r[F_HAT as usize + i] = e.ch[i].f_hat;
            r[G_HAT as usize + i] = e.ch[i].g_hat;
            r[E_ATT as usize + i] = e.ch[i].e[0];
            r[W_F_NORM as usize + i] = law::dot(&self.w.w_f[i], &self.w.w_f[i], n).sqrt();
            r[W_G_NORM as usize + i] = law::dot(&self.w.w_g[i], &self.w.w_g[i], n).sqrt();
        }
    }
}

impl Model for NnPath3d {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "nn_path3d",
            name: "Tern 3-D path following with RBF neural-network adaptive control (REMUS 100)",
            description: "Seed 003 sec. 3.3: Serret-Frenet path-following errors and path-parameter law, line-of-sight \
                          outer loop on the velocity-frame attitude errors, RBF neural-network adaptive inner loop \
                          (f_hat, g_hat with projection, robust term, P from the Lyapunov equation) to rudder and \
                          stern-plane commands, and surge-speed control with a thrust-drag feed-forward, for the auv6 \
                          plant and the path FMU.",
            start_time: 0.0,
            stop_time: 200.0,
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

    /// The weights of the start values' `g0`; [`Model::initialize`] (or a loaded state) sets them.
    fn new(store: &Store) -> Self {
        NnPath3d {
            w: Weights::initial(store.get(vars::var::G0)),
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.w = Weights::initial(cfg.g0);
        self.write(cfg, s);
        Ok(())
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, _t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let e = Self::eval(cfg, &self.w, s);
        let mut w = self.w.clone();
        for i in 0..2 {
            law::adapt(
                &cfg.gains[i],
                &cfg.rbf,
                &e.ch[i],
                e.u_applied[i],
                dt,
                &mut w.w_f[i],
                &mut w.w_g[i],
            );
        }
        if e.integrate_u {
            w.xi_u += dt * e.e_u;
        }
        if w.w_f.iter().chain(&w.w_g).flatten().any(|x| !x.is_finite()) || !w.xi_u.is_finite() {
            return Err(ModelError::Discard("adaptive weights are not finite".into()));
        }
        self.w = w;
        Ok(())
    }

    /// `U_d`, the only tunable parameter, is read at every evaluation and the weights are kept,
    /// so the default `parameters_changed` (nothing to rebuild) is right.
    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        self.write(cfg, s);
    }

    fn max_step(&self, _cfg: &Config, _s: &Store) -> f64 {
        // the adaptation is integrated with explicit Euler at the inputs of the step
        0.05
    }

    fn save(&self, w: &mut StateWriter) {
        for i in 0..2 {
            w.f64s(&self.w.w_f[i]);
            w.f64s(&self.w.w_g[i]);
        }
        w.f64(self.w.xi_u);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        for i in 0..2 {
            r.f64s_into(&mut self.w.w_f[i])?;
            r.f64s_into(&mut self.w.w_g[i])?;
        }
        self.w.xi_u = r.f64()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
