//! # wrench-estimator: the momentum-based external wrench estimator of the `wrench_estimator` FMU
//!
//! Seed 004 ("Estimator of external wrench"), NED world frame, FRD body frame, thrust
//! `f > 0` along `-b3`. The generalised momentum of the RPY model and its rate without the
//! external wrench,
//!
//! ```text
//! q    = [ m v ; M(eta) eta' ]            = [ m v ; Q^T J omega ]
//! beta = [ m g e3 - f R e3 ; C^T eta' + Q^T tau ]
//! q'   = beta + [ f_e ; tau_e ],          tau_e = Q^T tau_ext (generalised, RPY coordinates)
//! ```
//!
//! (`C^T eta' = Q'^T J omega - Q^T (omega x J omega)`, with the skew-compatible `C` of
//! [`plant_physics::rpy`]: seed 004 uses `M' = C + C^T`, which the `C` it prints does not
//! satisfy), feed the r-th order cascade of [`filter`], one per channel: the estimate obeys
//! `w_hat = G(s) w_e` with `G(s) = c_0/(s^r + ... + c_0)`, for r = 1 `K/(s + K)`. The outputs are
//! the external force in the world frame `f_ext_hat` (the plant's `b` + `f_ext`) and the
//! external torque in the body frame `tau_ext_hat = Q^-T tau_e_hat` (the plant's
//! `theta + tau_ext`), and the generalised `tau_e_hat`.
//!
//! With `formulation = 1` the angular momentum is the coordinate-free `J omega` with rate
//! `tau - omega x J omega` (seed 004: "the same estimator can be obtained from the
//! coordinate-free dynamic model"): then the body torque itself obeys `G(s)`, at any attitude.
//! In the RPY formulation it is the generalised torque `Q^T tau_ext` that obeys `G(s)`, so a
//! constant body torque is estimated exactly while roll and pitch are constant (the body torque
//! converges as the attitude settles).
//!
//! ## Discretisation and sample timing
//!
//! The cascade advances by its exact discretisation (see [`filter`]) with
//! `e_bar = (q_{k+1} - q_k)/h - (beta(x_k, u_k) + beta(x_{k+1}, u_k))/2`: the applied thrust and
//! torque `u_k` held over the step (as the plant holds them), the state-dependent part of `beta`
//! by the trapezoidal rule. The step from `t_k` needs the sample `x_{k+1}` at its end, which
//! the estimator only sees at the next communication point, so the update is completed there:
//!
//! - `fmi2DoStep(t_k)` takes `u_k` from the inputs then present and, as `x_k`, the sample the
//!   outputs at `t_k` were last computed from (the inputs present when no output was read at
//!   `t_k`); it commits the update of the previous step with that `x_k` as its end;
//! - the outputs at `t_{k+1}` are computed from the pending update with the current inputs as
//!   `x_{k+1}` (direct feedthrough of v, R, omega), and that sample is remembered.
//!
//! After the master's exchange at `t_k` the last evaluated outputs come from the plant state at
//! `t_k`, whether the estimator is stepped with the inputs of the start of the step (Jacobi) or,
//! in a Gauss-Seidel sweep, after the plant with those of its end: the estimate is the same in
//! both (test). `u_k` must be the command of `t_k`: the estimator steps before the controller
//! that reads its estimate (Gauss-Seidel orders it so; declare it first if the estimate is not
//! fed back). `q(0)` need not be zero (the seed assumes the estimation starts at rest): the first
//! sample is the reference, and the estimate starts at 0.
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod filter;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use nalgebra::{Matrix3, SVector, Vector3};
use plant_physics::linalg::{mat3, v3};
use plant_physics::{rpy, so3};

use filter::{Cascade, Gammas, MAX_ORDER, Poles, Zoh};
pub use vars::{DEFAULT_BANDWIDTH_FORCE, DEFAULT_BANDWIDTH_TORQUE, vr};

/// Which momentum (Integer parameter `formulation`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Formulation {
    /// 0: RPY model, `q_ang = M(eta) eta'` (seed 004).
    Rpy,
    /// 1: coordinate-free, `q_ang = J omega`.
    CoordinateFree,
}

/// Model parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// Mass \[kg\].
    pub m: f64,
    /// Gravitational acceleration along +e3 \[m/s^2\].
    pub g: f64,
    /// Inertia, body frame \[kg m^2\].
    pub j: Matrix3<f64>,
    /// Momentum formulation.
    pub formulation: Formulation,
}

/// The plant quantities the estimator reads: velocity, attitude, angular velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Velocity, NED \[m/s\].
    pub v: Vector3<f64>,
    /// Attitude `world_from_body`.
    pub r: Matrix3<f64>,
    /// Angular velocity, body frame \[rad/s\].
    pub omega: Vector3<f64>,
}

/// The applied thrust and torque.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Applied {
    /// Thrust along `-b3` \[N\].
    pub f: f64,
    /// Body torque \[N m\].
    pub tau: Vector3<f64>,
}

/// `|cos theta|` below which the pitch used in `Q` is clamped (gimbal lock; RPY only).
pub const COS_PITCH_MIN: f64 = 1e-6;

/// The ZYX angles of `r`, the pitch clamped away from gimbal lock.
fn euler(r: &Matrix3<f64>) -> Vector3<f64> {
    let mut eta = so3::euler_zyx_from_rotation(r);
    if eta.y.cos().abs() < COS_PITCH_MIN {
        let lim = COS_PITCH_MIN.acos();
        eta.y = eta.y.clamp(-lim, lim);
    }
    eta
}

impl Params {
    /// The generalised momentum `[q_lin, q_ang]`.
    pub fn momentum(&self, x: &Sample) -> [Vector3<f64>; 2] {
        let ang = match self.formulation {
            Formulation::Rpy => rpy::momentum(&self.j, &euler(&x.r), &x.omega),
            Formulation::CoordinateFree => self.j * x.omega,
        };
        [x.v * self.m, ang]
    }

    /// The momentum rate without the external wrench, `beta(x, u)`.
    pub fn rate(&self, x: &Sample, u: &Applied) -> [Vector3<f64>; 2] {
        let lin = Vector3::new(0.0, 0.0, self.m * self.g) - x.r.column(2) * u.f;
        let ang = match self.formulation {
            Formulation::Rpy => rpy::momentum_rate(&self.j, &euler(&x.r), &x.omega, &u.tau),
            Formulation::CoordinateFree => u.tau - x.omega.cross(&(self.j * x.omega)),
        };
        [lin, ang]
    }

    /// `(tau_ext_hat body, tau_e_hat generalised)` from the angular-channel estimate.
    pub fn torques(&self, x: &Sample, ang: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let eta = euler(&x.r);
        match self.formulation {
            Formulation::Rpy => (rpy::q_inv(&eta).transpose() * ang, *ang),
            Formulation::CoordinateFree => (*ang, rpy::q(&eta).transpose() * ang),
        }
    }
}

/// The step in progress: from the sample `x` at time `t`, the applied wrench `u` held for `h`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Pending {
    t: f64,
    x: Sample,
    u: Applied,
    h: f64,
}

/// Whether two FMU times are the same communication point.
fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + b.abs())
}

/// The configuration of the [`WrenchEstimator`]: its parameters checked, the model and the
/// force and torque cascades (rebuilt from the store, never serialized).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    params: Params,
    force: Cascade,
    torque: Cascade,
}

fn positive(x: f64, what: &str) -> Result<f64, String> {
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(format!("parameter {what} = {x} must be positive"))
    }
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let m = positive(s.real[M as usize], "m")?;
        let g = s.real[G as usize];
        if !(g >= 0.0 && g.is_finite()) {
            return Err(format!("parameter g = {g} m/s2 must be >= 0"));
        }
        let j = mat3(s.mat3(J));
        if j.iter().any(|x| !x.is_finite()) || (j - j.transpose()).amax() > 1e-12 * j.amax().max(1e-300) {
            return Err("parameter J: not a finite symmetric matrix".into());
        }
        let lo = nalgebra::SymmetricEigen::new(j).eigenvalues.min();
        if lo.is_nan() || lo <= 0.0 {
            return Err(format!(
                "parameter J: not positive definite (smallest eigenvalue {lo:.3e} kg.m2)"
            ));
        }
        let formulation = match s.integer[FORMULATION as usize] {
            0 => Formulation::Rpy,
            1 => Formulation::CoordinateFree,
            f => return Err(format!("parameter formulation = {f}: 0 RPY, 1 coordinate-free")),
        };
        let r = s.integer[ORDER as usize];
        if !(1..=MAX_ORDER as i32).contains(&r) {
            return Err(format!("parameter order = {r} must be 1..={MAX_ORDER}"));
        }
        let r = r as usize;
        let poles = match s.integer[POLES as usize] {
            0 => Poles::Repeated,
            1 => Poles::Butterworth,
            2 => Poles::Explicit,
            p => {
                return Err(format!(
                    "parameter poles = {p}: 0 repeated, 1 Butterworth, 2 explicit gains"
                ));
            }
        };
        let cascade = |bw: u32, bw_name: &str, k: u32, k_name: &str| -> Result<Cascade, String> {
            let gains = if poles == Poles::Explicit {
                (0..r)
                    .map(|i| positive(s.real[k as usize + i], &format!("{k_name}[{}]", i + 1)))
                    .collect::<Result<Vec<_>, _>>()?
            } else {
                let w = positive(s.real[bw as usize], bw_name)?;
                filter::gains_from_coefficients(&filter::pattern(poles, r, w))
            };
            let c = filter::coefficients_from_gains(&gains);
            if !filter::hurwitz(&c) {
                return Err(format!(
                    "{k_name} gains {gains:?}: the estimator polynomial with coefficients c_0..c_{} = {c:?} is not \
                     Hurwitz (seed 004: G(s) must have a Hurwitz denominator)",
                    r - 1
                ));
            }
            Ok(Cascade::new(gains))
        };
        Ok(Config {
            params: Params { m, g, j, formulation },
            force: cascade(BANDWIDTH_FORCE, "bandwidth_force", K_FORCE, "k_force")?,
            torque: cascade(BANDWIDTH_TORQUE, "bandwidth_torque", K_TORQUE, "k_torque")?,
        })
    }
}

/// The momentum-based wrench estimator.
#[derive(Debug, Clone)]
pub struct WrenchEstimator {
    /// Cascade states: force channels, torque channels.
    gamma: [Gammas; 2],
    /// The force and torque cascades' `(Phi, Gamma)` for the step length of the last update
    /// (a cache of their matrix exponentials).
    zoh: Option<(f64, [Zoh; 2])>,
    pending: Option<Pending>,
    /// The latest sample the outputs were computed from, with its FMU time.
    latest: Option<(f64, Sample)>,
}

impl WrenchEstimator {
    /// The sample from the inputs.
    pub fn sample(s: &Store) -> Sample {
        use vr::*;
        Sample {
            v: v3(s.vec3(V)),
            r: mat3(s.mat3(R)),
            omega: v3(s.vec3(OMEGA)),
        }
    }

    /// The applied wrench from the inputs.
    pub fn applied(s: &Store) -> Applied {
        use vr::*;
        Applied {
            f: s.real[F as usize],
            tau: v3(s.vec3(TAU)),
        }
    }

    /// The cascade states after the step `p`, given the sample `x` at its end.
    fn advanced(
        cfg: &Config,
        zoh: &mut Option<(f64, [Zoh; 2])>,
        gamma: &[Gammas; 2],
        p: &Pending,
        x: &Sample,
    ) -> [Gammas; 2] {
        let k = &cfg.params;
        let (q0, q1) = (k.momentum(&p.x), k.momentum(x));
        let (b0, b1) = (k.rate(&p.x, &p.u), k.rate(x, &p.u));
        let z = match zoh {
            Some((h, z)) if *h == p.h => *z,
            _ => {
                let z = [cfg.force.zoh(p.h), cfg.torque.zoh(p.h)];
                *zoh = Some((p.h, z));
                z
            }
        };
        let mut out = *gamma;
        for (ch, (phi, gam)) in z.into_iter().enumerate() {
            let e_bar = (q1[ch] - q0[ch]) / p.h - (b0[ch] + b1[ch]) * 0.5;
            for i in 0..3 {
                out[ch][i] = phi * gamma[ch][i] + gam * e_bar[i];
            }
        }
        out
    }

    fn write(cfg: &Config, gamma: &[Gammas; 2], x: &Sample, s: &mut Store) {
        use vr::*;
        let f = cfg.force.output(&gamma[0]);
        let ang = Vector3::from(cfg.torque.output(&gamma[1]));
        let (body, generalised) = cfg.params.torques(x, &ang);
        s.set_vec3(F_EXT_HAT, f);
        s.set_vec3(TAU_EXT_HAT, body.into());
        s.set_vec3(TAU_E_HAT, generalised.into());
    }

    /// The cascade states `[force, torque]`, three channels each (`gamma_1..gamma_r`).
    pub fn gammas(&self) -> &[Gammas; 2] {
        &self.gamma
    }
}

impl Model for WrenchEstimator {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "wrench_estimator",
            name: "Tern momentum-based external wrench estimator",
            description: "Momentum-based estimator of the external force (world frame) and torque (body frame) on a \
                          multirotor, of order r with G(s) = c_0/(s^r + ... + c_0) per channel (seed 004), from \
                          velocity, attitude, angular velocity and the applied thrust and torque; RPY or \
                          coordinate-free momentum; exact discretisation.",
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
        WrenchEstimator {
            gamma: [[SVector::zeros(); 3]; 2],
            zoh: None,
            pending: None,
            latest: None,
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.gamma = [[SVector::zeros(); 3]; 2];
        self.zoh = None;
        self.pending = None;
        self.latest = None;
        let x = Self::sample(s);
        if cfg.params.formulation == Formulation::Rpy && euler(&x.r).y.cos().abs() < 0.1 {
            ctx.warn(&format!(
                "initial pitch {:.4} rad is close to +-pi/2, where the RPY momentum M(eta) eta' is singular; use \
                 formulation = 1 (coordinate-free) for such attitudes",
                euler(&x.r).y
            ));
        }
        let gains = |c: &Cascade| {
            let coeff = filter::coefficients_from_gains(&c.k);
            format!(
                "K = {:?}, G(s) = {:.6}/(s^{} + ...) with c = {:?}",
                c.k,
                coeff[0],
                c.order(),
                coeff
            )
        };
        ctx.info(&format!(
            "force channels: {}; torque channels: {}",
            gains(&cfg.force),
            gains(&cfg.torque)
        ));
        Self::write(cfg, &self.gamma, &x, s);
        Ok(())
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        // The sample at t: the one the outputs at t were last computed from (after the
        // master's exchange at t it is the plant state at t under any algorithm), else the
        // inputs present now. The applied wrench held over the step: the inputs present now.
        let x = match self.latest {
            Some((tl, x)) if same_time(tl, t) => x,
            _ => Self::sample(s),
        };
        if let Some(p) = &self.pending {
            self.gamma = Self::advanced(cfg, &mut self.zoh, &self.gamma, p, &x);
        }
        if self.gamma.iter().flatten().any(|g| g.iter().any(|v| !v.is_finite())) {
            return Err(ModelError::Discard("estimator state is not finite".into()));
        }
        self.pending = Some(Pending {
            t,
            x,
            u: Self::applied(s),
            h: dt,
        });
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, t: f64) {
        let x = Self::sample(s);
        self.latest = Some((t, x));
        let gamma = match &self.pending {
            Some(p) if same_time(t, p.t + p.h) => Self::advanced(cfg, &mut self.zoh, &self.gamma, p, &x),
            _ => self.gamma,
        };
        Self::write(cfg, &gamma, &x, s);
    }

    fn save(&self, w: &mut StateWriter) {
        fn sample(w: &mut StateWriter, x: &Sample) {
            w.f64s(x.v.as_slice());
            w.f64s(x.r.as_slice());
            w.f64s(x.omega.as_slice());
        }
        for g in self.gamma.iter().flatten() {
            w.f64s(g.as_slice());
        }
        w.bool(self.pending.is_some());
        if let Some(p) = &self.pending {
            w.f64(p.t);
            sample(w, &p.x);
            w.f64(p.u.f);
            w.f64s(p.u.tau.as_slice());
            w.f64(p.h);
        }
        w.bool(self.latest.is_some());
        if let Some((t, x)) = &self.latest {
            w.f64(*t);
            sample(w, x);
        }
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        fn sample(r: &mut StateReader<'_>) -> Result<Sample, StateError> {
            let (mut v, mut m, mut w) = ([0.0; 3], [0.0; 9], [0.0; 3]);
            r.f64s_into(&mut v)?;
            r.f64s_into(&mut m)?;
            r.f64s_into(&mut w)?;
            Ok(Sample {
                v: Vector3::from(v),
                r: Matrix3::from_column_slice(&m),
                omega: Vector3::from(w),
            })
        }
        for g in self.gamma.iter_mut().flatten() {
            r.f64s_into(g.as_mut_slice())?;
        }
        self.pending = if r.bool()? {
            let t = r.f64()?;
            let x = sample(r)?;
            let f = r.f64()?;
            let mut tau = [0.0; 3];
            r.f64s_into(&mut tau)?;
            let h = r.f64()?;
            Some(Pending {
                t,
                x,
                u: Applied {
                    f,
                    tau: Vector3::from(tau),
                },
                h,
            })
        } else {
            None
        };
        self.latest = if r.bool()? {
            let t = r.f64()?;
            Some((t, sample(r)?))
        } else {
            None
        };
        Ok(())
    }
}

#[cfg(test)]
mod tests;
