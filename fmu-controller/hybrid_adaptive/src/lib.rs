//! # hybrid-adaptive: the tuning-function adaptive hybrid controller of seed 002
//!
//! Basso, Schmidt-Didlaukies, Pettersen, "Global asymptotic position and heading tracking for
//! multirotors using tuning function-based adaptive hybrid feedback" (seed 002), eq. (14)-(33),
//! in NED/FRD with thrust `f > 0` along `-b3`: the plant is `m v' = m g e3 - f R e3 + b`,
//! `I w' = mu - w x I w + theta` (the `multirotor` FMU with its `b[i]`, `theta[i]`).
//!
//! Controller states: `zeta` (eq. 14), `b-hat`, `theta-hat` (projection, eq. 7), the logic
//! variable `q` (eq. 28-29) and the memory of the path-lifted error quaternion `z`. They are
//! integrated inside the FMU with RK4 in substeps no longer than `h_max`, inputs held over the
//! communication step, and serialized with the FMU state. See [`law`] for the equations, [`ad`]
//! for the exact derivatives.
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

pub mod ad;
mod doc;
pub mod law;
mod vars;

use ad::{V3, v};
use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use law::{Extra, Out, Params, X};

pub use vars::vr;

/// What the controller derives from its parameters (rebuilt from the store, never
/// serialized): the law's parameters, the gain check's acceleration bound, the substep and
/// the true disturbances of the Lyapunov diagnostic.
#[derive(Debug, Clone)]
pub struct Config {
    p: Params,
    accel_bound: f64,
    h_max: f64,
    b_true: V3<f64>,
    th_true: V3<f64>,
}

/// `a < b`, false when either is NaN.
fn lt(a: f64, b: f64) -> bool {
    a < b
}

fn pos3(s: &Store, vr: u32, name: &str) -> Result<[f64; 3], String> {
    let a = s.vec3(vr);
    if a.iter().all(|&x| x > 0.0 && x.is_finite()) {
        Ok(a)
    } else {
        Err(format!("parameter {name} = {a:?}: every entry must be positive"))
    }
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let r = |vr: u32| s.real[vr as usize];
        let pos = |vr: u32, name: &str| {
            let x = r(vr);
            if x > 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(format!("parameter {name} = {x} must be positive"))
            }
        };
        let inertia = s.mat3(J);
        let jm = nalgebra::Matrix3::from_fn(|i, j| inertia[i][j]);
        if (jm - jm.transpose()).norm() > 1e-12 * jm.norm() || jm.symmetric_eigenvalues().min() <= 0.0 {
            return Err(format!("parameter J = {inertia:?} must be symmetric positive definite"));
        }
        let p = Params {
            m: pos(M, "m")?,
            g: r(G),
            inertia,
            k1: pos(K1, "k1")?,
            k: pos3(s, K, "K")?,
            xi: pos3(s, XI, "Xi")?,
            lambda: pos3(s, LAMBDA, "Lambda")?,
            k2m: pos3(s, K2M, "K2")?,
            kz: pos(KZ, "kz")?,
            k2: pos(K2, "k2")?,
            gamma: pos3(s, GAMMA, "Gamma")?,
            gamma2: pos3(s, GAMMA2, "Gamma2")?,
            b_lo: s.vec3(B_MIN),
            b_hi: s.vec3(B_MAX),
            th_lo: s.vec3(TH_MIN),
            th_hi: s.vec3(TH_MAX),
            delta: r(DELTA),
        };
        if !(p.delta > 0.0 && p.delta < 1.0) {
            return Err(format!(
                "parameter delta = {} must be in (0, 1) (seed 002 eq. 28-29)",
                p.delta
            ));
        }
        for i in 0..3 {
            if !lt(p.b_lo[i], p.b_hi[i]) || !lt(p.th_lo[i], p.th_hi[i]) {
                return Err(format!(
                    "bounds: b_min[{0}] < b_max[{0}] and theta_min[{0}] < theta_max[{0}] required",
                    i + 1
                ));
            }
        }
        let (lhs, c) = p.gain_condition(r(ACCEL_BOUND));
        if !lt(0.0, c) {
            return Err(format!(
                "Assumption 2 (seed 002 eq. 10) violated: c = m (g - accel_bound) + b_min[3] = {c} must be positive"
            ));
        }
        if !lt(lhs, c) {
            return Err(format!(
                "gain condition (seed 002 eq. 36) violated: k1 + K33 + m k1/Lambda33 + m Xi33/Lambda33 = {lhs} must be \
                 < c = m (g - accel_bound) + b_min[3] = {c}"
            ));
        }
        let h_max = r(H_MAX);
        if !lt(0.0, h_max) {
            return Err(format!("parameter h_max = {h_max} must be positive"));
        }
        Ok(Config {
            p,
            accel_bound: r(ACCEL_BOUND),
            h_max,
            b_true: s.vec3(B_TRUE),
            th_true: s.vec3(TH_TRUE),
        })
    }
}

/// The controller state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct St {
    /// zeta (eq. 14).
    pub zeta: V3<f64>,
    /// b-hat.
    pub bh: V3<f64>,
    /// theta-hat.
    pub thh: V3<f64>,
    /// Memory of the lifted error quaternion.
    pub z: [f64; 4],
    /// Logic variable.
    pub q: f64,
    /// Number of jumps.
    pub jumps: f64,
}

impl St {
    fn to_vec(self) -> Vec<f64> {
        let mut v = Vec::with_capacity(18);
        v.extend(self.zeta);
        v.extend(self.bh);
        v.extend(self.thh);
        v.extend(self.z);
        v.push(self.q);
        v.push(self.jumps);
        v
    }
    fn from_vec(v: &[f64]) -> Self {
        let a = |k: usize| [v[k], v[k + 1], v[k + 2]];
        St {
            zeta: a(0),
            bh: a(3),
            thh: a(6),
            z: [v[9], v[10], v[11], v[12]],
            q: v[13],
            jumps: v[14],
        }
    }
}

/// The controller.
#[derive(Debug, Clone)]
pub struct HybridAdaptive {
    st: St,
    warned_accel: bool,
}

/// One evaluation of the law at the current inputs and controller state.
#[derive(Debug)]
pub struct Eval {
    /// The law.
    pub out: Out,
    /// Its arguments.
    pub x: X<f64>,
    /// Extra signals.
    pub ex: Extra,
}

fn wrap(a: f64) -> f64 {
    let t = a.rem_euclid(2.0 * std::f64::consts::PI);
    if t > std::f64::consts::PI {
        t - 2.0 * std::f64::consts::PI
    } else {
        t
    }
}

impl HybridAdaptive {
    /// The law at the inputs in `s` and state `st` (z lifted against `st.z`).
    pub fn eval(p: &Params, st: &St, s: &Store, need_mu: bool) -> Eval {
        use vr::*;
        let [psi, psi_dot, psi_ddot] = vars::YAW.read(s);
        let mut x = X {
            pt: v::sub(&s.vec3(P), &s.vec3(P_D)),
            vt: v::sub(&s.vec3(V), &s.vec3(V_D)),
            zeta: st.zeta,
            z: st.z,
            bh: st.bh,
            a_d: s.vec3(A_D),
            j_d: s.vec3(J_D),
            psi,
            psi_dot,
        };
        let (u, _, _) = law::force(p, &x);
        let rd = law::desired_rotation(&u, x.psi);
        x.z = law::lift_quat(&s.mat3(R), &rd, &st.z);
        let ex = Extra {
            omega: s.vec3(OMEGA),
            thh: st.thh,
            s_d: s.vec3(S_D),
            psi_ddot,
        };
        let out = law::law(p, st.q, &x, &ex, need_mu);
        Eval { out, x, ex }
    }

    /// The state derivative (zeta, b-hat, theta-hat) at `st`.
    fn deriv(p: &Params, st: &St, s: &Store) -> [f64; 9] {
        let e = Self::eval(p, st, s, false);
        let mut d = [0.0; 9];
        d[..3].copy_from_slice(&e.out.core.zd);
        d[3..6].copy_from_slice(&e.out.bh_dot);
        d[6..].copy_from_slice(&e.out.thh_dot);
        d
    }

    fn add(st: &St, d: &[f64; 9], h: f64) -> St {
        let mut n = *st;
        for i in 0..3 {
            n.zeta[i] += h * d[i];
            n.bh[i] += h * d[3 + i];
            n.thh[i] += h * d[6 + i];
        }
        n
    }

    /// Relifts z at the new state and applies the jump rule (eq. 28-29).
    fn settle(p: &Params, st: &mut St, s: &Store) {
        let e = Self::eval(p, st, s, false);
        st.z = e.x.z;
        if st.q * e.out.psi_jump <= -p.delta {
            st.q = -st.q;
            st.jumps += 1.0;
        }
    }

    /// One RK4 step of `h` with the inputs in `s` held, then projection onto the boxes
    /// (componentwise saturation), relifting and the jump rule.
    pub fn rk4(p: &Params, st: &mut St, s: &Store, h: f64) {
        let k1 = Self::deriv(p, st, s);
        let k2 = Self::deriv(p, &Self::add(st, &k1, 0.5 * h), s);
        let k3 = Self::deriv(p, &Self::add(st, &k2, 0.5 * h), s);
        let k4 = Self::deriv(p, &Self::add(st, &k3, h), s);
        let d: [f64; 9] = std::array::from_fn(|i| (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]) / 6.0);
        let mut n = Self::add(st, &d, h);
        for i in 0..3 {
            n.bh[i] = n.bh[i].clamp(p.b_lo[i], p.b_hi[i]);
            n.thh[i] = n.thh[i].clamp(p.th_lo[i], p.th_hi[i]);
        }
        Self::settle(p, &mut n, s);
        *st = n;
    }

    /// The controller state.
    pub fn state(&self) -> St {
        self.st
    }

    fn write(cfg: &Config, st: &St, s: &mut Store) {
        use vr::*;
        let e = Self::eval(&cfg.p, st, s, true);
        let o = &e.out;
        s.real[F as usize] = o.f;
        s.set_vec3(TAU, o.mu);
        s.set_vec3(B_HAT, st.bh);
        s.set_vec3(TH_HAT, st.thh);
        s.real[Q_LOGIC as usize] = st.q;
        s.real[JUMPS as usize] = st.jumps;
        s.real[V_LYAP as usize] = law::lyapunov(&cfg.p, st.q, &e.x, &e.ex, &o.alpha, &cfg.b_true, &cfg.th_true);
        s.set_vec3(E_P, e.x.pt);
        s.real[E_P_NORM as usize] = v::dot(&e.x.pt, &e.x.pt).sqrt();
        let r = s.mat3(R);
        s.real[E_PSI as usize] = wrap(r[1][0].atan2(r[0][0]) - e.x.psi);
        s.real[PSI_JUMP as usize] = o.psi_jump;
        s.real[ETA as usize] = e.x.z[0];
        s.set_vec3(ZETA, st.zeta);
    }
}

impl Model for HybridAdaptive {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "hybrid_adaptive",
            name: "Tern tuning-function adaptive hybrid position and heading tracking controller",
            description: "Basso, Schmidt-Didlaukies, Pettersen (seed 002): globally asymptotically stable position and \
                          heading tracking for multirotors with unknown constant force and torque disturbances; \
                          saturated translational law, projection-based estimates, heading-based desired rotation, \
                          quaternion hysteresis switching and tuning-function backstepping, exact derivatives by \
                          forward-mode automatic differentiation.",
            start_time: 0.0,
            stop_time: 60.0,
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
        HybridAdaptive {
            st: St {
                zeta: [0.0; 3],
                bh: store.vec3(vr::B_HAT0),
                thh: store.vec3(vr::TH_HAT0),
                z: [1.0, 0.0, 0.0, 0.0],
                q: 1.0,
                jumps: 0.0,
            },
            warned_accel: false,
        }
    }

    /// Checks the initial conditions (`q0`, the initial estimates in their boxes, a finite law)
    /// and derives the initial controller state.
    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        use vr::*;
        let q0 = s.integer[Q0 as usize];
        if q0 != 1 && q0 != -1 {
            return Err(ModelError::Error(format!("parameter q0 = {q0} must be -1 or 1")));
        }
        let (bh, thh) = (s.vec3(B_HAT0), s.vec3(TH_HAT0));
        let p = &cfg.p;
        for i in 0..3 {
            if !(p.b_lo[i] <= bh[i] && bh[i] <= p.b_hi[i] && p.th_lo[i] <= thh[i] && thh[i] <= p.th_hi[i]) {
                return Err(ModelError::Error(format!(
                    "initial estimates b_hat0 = {bh:?}, theta_hat0 = {thh:?} must lie in the boxes P and Theta"
                )));
            }
        }
        let mut st = St {
            zeta: [0.0; 3],
            bh,
            thh,
            z: [1.0, 0.0, 0.0, 0.0],
            q: q0 as f64,
            jumps: 0.0,
        };
        Self::settle(p, &mut st, s);
        let e = Self::eval(p, &st, s, true);
        if !(e.out.f.is_finite() && e.out.mu.iter().all(|x| x.is_finite())) {
            return Err(ModelError::Error("the law is not finite at the initial inputs".into()));
        }
        Self::write(cfg, &st, s);
        self.st = st;
        Ok(())
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, t: f64, dt: f64, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let a3 = s.vec3(vr::A_D)[2];
        if a3 > cfg.accel_bound + 1e-9 && !self.warned_accel {
            self.warned_accel = true;
            ctx.warn(&format!(
                "t = {t} s: a_d3 = {a3} m/s2 exceeds accel_bound = {} m/s2: the gain check (seed 002 eq. 36) was made \
                 for a smaller sup a_d3",
                cfg.accel_bound
            ));
        }
        // One RK4 step: the layer splits the communication step into substeps no longer
        // than h_max (max_step), and bounds their number (max_substeps).
        let mut st = self.st;
        Self::rk4(&cfg.p, &mut st, s, dt);
        if !st.to_vec().iter().all(|x| x.is_finite()) {
            return Err(ModelError::Discard("controller state not finite".into()));
        }
        self.st = st;
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        Self::write(cfg, &self.st, s);
    }

    fn max_step(&self, cfg: &Config, _s: &Store) -> f64 {
        cfg.h_max
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.st.to_vec());
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        let v = r.f64s()?;
        if v.len() != 15 {
            return Err(StateError(format!(
                "hybrid_adaptive state: {} values, expected 15",
                v.len()
            )));
        }
        self.st = St::from_vec(&v);
        Ok(())
    }
}

#[cfg(test)]
mod tests;
