//! # multirotor: the rigid-body multirotor plant of the `multirotor` FMU
//!
//! NED world frame (e3 down), FRD body frame, thrust `f > 0` along `-b3`, scalar-first
//! quaternions, ZYX Euler angles, SI units (seed 004; seed 002 eq. (1); Lee et al. 2010):
//!
//! ```text
//! p' = v
//! m v' = m g e3 - f R e3 + f_ext + b                 (world frame)
//! R' = R S(omega)
//! J omega' = -omega x J omega + tau + tau_ext + theta (body frame)
//! ```
//!
//! Two actuation modes (parameter `actuation`): 0 = wrench (`f`, `tau` are inputs and are
//! applied as given, negative thrust too, unless `limit_thrust` is set), 1 = rotors (rotor
//! speed commands `w_cmd[i]` through first-order motors and the allocation matrix of the
//! frame). Optional ground and ceiling effect scale the thrust.
//!
//! The model is FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod rotor_params;
pub mod signals;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use nalgebra::{Matrix3, Vector3};
use plant_physics::ground_effect::{self, MultirotorGroundParams};
use plant_physics::linalg::{mat3, v3};
use plant_physics::rotors::MAX_ROTORS;
use plant_physics::{Motor, RigidBody, RigidBodyState, RotorFrame, Wrench, so3};

pub use vars::vr;

/// Parameters derived at initialization (rebuilt from the store, never serialized).
#[derive(Debug, Clone)]
pub struct Config {
    /// Findings of the parameter checks, logged at initialization (`warning: ` or a note).
    notes: Vec<String>,
    body: RigidBody,
    g: f64,
    h_max: f64,
    rotors: Option<(RotorFrame, Motor)>,
    thrust_limits: Option<(f64, f64)>,
    ground: Option<Ground>,
    ceiling: Option<Ceiling>,
    max_ratio: f64,
}

#[derive(Debug, Clone, Copy)]
struct Ground {
    z: f64,
    multirotor: Option<MultirotorGroundParams>,
    radius: f64,
}

#[derive(Debug, Clone, Copy)]
struct Ceiling {
    z: f64,
    radius: f64,
    k1: f64,
    k2: f64,
}

/// The multirotor plant model.
#[derive(Debug, Clone)]
pub struct Multirotor {
    x: RigidBodyState,
    /// Rotor speeds [rad/s] (rotor mode).
    w: [f64; MAX_ROTORS],
}

fn err(msg: String) -> ModelError {
    ModelError::Error(msg)
}

impl Config {
    fn from_store(s: &Store) -> Result<(Self, Vec<String>), String> {
        use vr::*;
        let mut notes = Vec::new();
        let body = RigidBody::new(s.real[M as usize], mat3(s.mat3(J))).map_err(|e| format!("parameters m, J: {e}"))?;
        if let Err(e) = body.principal_moments_physical() {
            notes.push(format!("warning: J: {e}"));
        }
        let h_max = s.real[H_MAX as usize];
        if h_max.is_nan() || h_max <= 0.0 {
            return Err(format!("parameter h_max = {h_max} s must be positive"));
        }
        let rotors = match s.integer[ACTUATION as usize] {
            0 => None,
            1 => {
                let frame = vars::ROTORS.frame(s)?;
                let rank = frame.rank();
                notes.push(format!(
                    "rotor frame with {} rotors, allocation matrix rank {rank}",
                    frame.count()
                ));
                if rank < 4 {
                    notes.push(format!(
                        "warning: allocation matrix rank {rank} < 4: thrust and torques are not independently controllable"
                    ));
                }
                let motor = Motor::new(
                    s.real[TAU_UP as usize],
                    s.real[TAU_DOWN as usize],
                    s.real[W_MIN as usize],
                    s.real[W_MAX as usize],
                )
                .map_err(|e| format!("motor: {e}"))?;
                Some((frame, motor))
            }
            a => return Err(format!("parameter actuation = {a}: 0 wrench, 1 rotors")),
        };
        let thrust_limits = s.boolean[LIMIT_THRUST as usize].then(|| (s.real[F_MIN as usize], s.real[F_MAX as usize]));
        if let Some((lo, hi)) = thrust_limits
            && lo > hi
        {
            return Err(format!("thrust limits f_min = {lo} N > f_max = {hi} N"));
        }
        let radius = s.real[ROTOR_RADIUS as usize];
        let ground = s.boolean[GROUND_EFFECT as usize].then(|| Ground {
            z: s.real[GROUND_Z as usize],
            radius,
            multirotor: (s.integer[GROUND_MODEL as usize] == 1).then(|| MultirotorGroundParams {
                rotor_radius: radius,
                d: s.real[GE_D as usize],
                b: s.real[GE_B as usize],
                k_b: s.real[GE_KB as usize],
            }),
        });
        if ground.is_some() && !(0..=1).contains(&s.integer[GROUND_MODEL as usize]) {
            return Err(format!(
                "parameter ground_model = {}: 0 single rotor, 1 multirotor",
                s.integer[GROUND_MODEL as usize]
            ));
        }
        let ceiling = s.boolean[CEILING_EFFECT as usize].then(|| Ceiling {
            z: s.real[CEILING_Z as usize],
            radius,
            k1: s.real[CE_K1 as usize],
            k2: s.real[CE_K2 as usize],
        });
        Ok((
            Config {
                notes: Vec::new(),
                body,
                g: s.real[G as usize],
                h_max,
                rotors,
                thrust_limits,
                ground,
                ceiling,
                max_ratio: s.real[EFFECT_MAX_RATIO as usize],
            },
            notes,
        ))
    }

    /// Thrust ratio of ground and ceiling effect at the vehicle's position.
    fn thrust_ratio(&self, p: &Vector3<f64>) -> f64 {
        let mut r = 1.0;
        if let Some(g) = &self.ground {
            let h = g.z - p.z; // height above the ground (NED: down is +z)
            r *= match &g.multirotor {
                None => ground_effect::cheeseman_bennett(h, g.radius, self.max_ratio).ratio,
                Some(mp) => ground_effect::multirotor_ground_effect(h, mp, self.max_ratio).ratio,
            };
        }
        if let Some(c) = &self.ceiling {
            let d = p.z - c.z; // distance below the ceiling
            r *= ground_effect::ceiling_effect(d, c.radius, c.k1, c.k2, self.max_ratio).ratio;
        }
        r
    }
}

/// Thrust and body torque produced by the actuators (before ground effect), and the
/// rotor speeds they come from.
#[derive(Debug, Clone, Copy)]
struct Actuation {
    f: f64,
    tau: Vector3<f64>,
}

impl Multirotor {
    /// Actuator thrust and torque with rotor speeds `w` (rotor mode) or the inputs.
    fn actuation(cfg: &Config, s: &Store, w: &[f64; MAX_ROTORS]) -> Actuation {
        use vr::*;
        match &cfg.rotors {
            Some((frame, _)) => {
                let (f, tau) = frame.wrench_from_speeds(w);
                Actuation { f, tau }
            }
            None => {
                let mut f = s.real[F as usize];
                if let Some((lo, hi)) = cfg.thrust_limits {
                    f = f.clamp(lo, hi);
                }
                Actuation {
                    f,
                    tau: v3(s.vec3(TAU)),
                }
            }
        }
    }

    /// Total wrench on the body: gravity, thrust (with ground/ceiling effect), external
    /// inputs and constant disturbances b (world) and theta (body).
    fn wrench(cfg: &Config, s: &Store, x: &RigidBodyState, act: &Actuation) -> (Wrench, f64) {
        use vr::*;
        let ratio = cfg.thrust_ratio(&x.p);
        let m = cfg.body.mass();
        let thrust = ratio * act.f;
        let force_world =
            Vector3::new(0.0, 0.0, m * cfg.g) - x.r.column(2) * thrust + v3(s.vec3(F_EXT)) + v3(s.vec3(B));
        let torque_body = act.tau + v3(s.vec3(TAU_EXT)) + v3(s.vec3(THETA));
        (
            Wrench {
                force_world,
                torque_body,
            },
            ratio,
        )
    }

    fn state_from_store(s: &Store) -> RigidBodyState {
        use vr::*;
        RigidBodyState {
            p: v3(s.vec3(P0)),
            v: v3(s.vec3(V0)),
            r: mat3(s.mat3(R0)),
            omega: v3(s.vec3(OMEGA0)),
        }
    }
}

impl Model for Multirotor {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "multirotor",
            name: "Tern multirotor rigid-body plant",
            description: "Multirotor rigid body in NED (thrust along -b3) with wrench or rotor-speed actuation, \
                          first-order motors, constant disturbances b and theta, optional ground and ceiling effect \
                          (seed 004; seed 002 eq. 1; Lee, Leok, McClamroch 2010).",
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
        let (mut cfg, notes) = Config::from_store(s).map_err(err)?;
        cfg.notes = notes;
        Ok(cfg)
    }

    fn new(store: &Store) -> Self {
        Multirotor {
            x: Self::state_from_store(store),
            w: [0.0; MAX_ROTORS],
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        for n in &cfg.notes {
            match n.strip_prefix("warning: ") {
                Some(w) => ctx.warn(w),
                None => ctx.info(n),
            }
        }
        let r0 = mat3(s.mat3(vr::R0));
        so3::check_rotation(&r0, 1e-9)
            .map_err(|e| err(format!("parameter R0 is not a rotation matrix within 1e-9: {e}")))?;
        self.x = Self::state_from_store(s);
        self.w = [0.0; MAX_ROTORS];
        if let Some((frame, motor)) = &cfg.rotors {
            // Rotors start at their (clamped) initial commands: a hover command gives a
            // vehicle in trim at t = 0.
            for i in 0..frame.count() {
                self.w[i] = motor.clamp_command(s.real[vr::W_CMD as usize + i]);
            }
        }
        self.outputs(cfg, s, 0.0);
        Ok(())
    }

    fn max_step(&self, cfg: &Config, _s: &Store) -> f64 {
        cfg.h_max
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, _t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let Multirotor { x, w } = self;
        let n = cfg.rotors.as_ref().map_or(0, |(f, _)| f.count());
        // Rotor speeds at the three distinct stage offsets 0, dt/2, dt (exact motor lag).
        let mut stages = [[0.0; MAX_ROTORS]; 3];
        if let Some((_, motor)) = &cfg.rotors {
            for i in 0..n {
                let sp = motor.stage_speeds(w[i], s.real[vr::W_CMD as usize + i], dt);
                for (k, st) in stages.iter_mut().enumerate() {
                    st[i] = sp[k];
                }
            }
        }
        let store: &Store = s;
        let next = cfg.body.step(x, dt, |tau, stage| {
            let k = if tau == 0.0 {
                0
            } else if tau < dt {
                1
            } else {
                2
            };
            let act = Self::actuation(cfg, store, &stages[k]);
            Self::wrench(cfg, store, stage, &act).0
        });
        if cfg.rotors.is_some() {
            *w = stages[2];
        }
        // NaN and infinity propagate through the sum: one test for all nine values.
        let finite = (next.p.sum() + next.v.sum() + next.omega.sum()).is_finite();
        if !finite {
            let named = [("p", &next.p), ("v", &next.v), ("omega", &next.omega)]
                .into_iter()
                .flat_map(|(name, x)| (0..3).map(move |i| (name, i, x[i])))
                .find(|&(_, _, x)| !x.is_finite());
            let which = named.map_or(String::new(), |(name, i, x)| format!(": {name}[{}] = {x}", i + 1));
            return Err(ModelError::Discard(format!(
                "state is not finite after a step of {dt} s{which}"
            )));
        }
        *x = next;
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        use vr::*;
        let x = &self.x;
        let act = Self::actuation(cfg, s, &self.w);
        let (wr, ratio) = Self::wrench(cfg, s, x, &act);
        let a = cfg.body.acceleration(x, &wr);
        let fs = cfg.body.specific_force_body(x, &wr, cfg.g);
        s.set_vec3(P, x.p.into());
        s.set_vec3(V, x.v.into());
        let r = x.r;
        s.set_mat3(
            R,
            [
                [r[(0, 0)], r[(0, 1)], r[(0, 2)]],
                [r[(1, 0)], r[(1, 1)], r[(1, 2)]],
                [r[(2, 0)], r[(2, 1)], r[(2, 2)]],
            ],
        );
        let q = so3::quat_from_rotation(&r);
        s.real[Q as usize..Q as usize + 4].copy_from_slice(&q);
        s.set_vec3(EULER, so3::euler_zyx_from_rotation(&r).into());
        s.set_vec3(OMEGA, x.omega.into());
        s.set_vec3(A, a.into());
        s.set_vec3(F_SPECIFIC, fs.into());
        s.real[F_APPLIED as usize] = ratio * act.f;
        s.set_vec3(TAU_APPLIED, act.tau.into());
        s.real[THRUST_RATIO as usize] = ratio;
        s.real[W_ROTOR as usize..W_ROTOR as usize + MAX_ROTORS].copy_from_slice(&self.w);
    }

    fn save(&self, w: &mut StateWriter) {
        let x = &self.x;
        for v in [&x.p, &x.v, &x.omega] {
            w.f64s(v.as_slice());
        }
        w.f64s(x.r.as_slice());
        w.f64s(&self.w);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        let mut buf = [0.0; 9];
        r.f64s_into(&mut buf[..3])?;
        self.x.p = Vector3::from_column_slice(&buf[..3]);
        r.f64s_into(&mut buf[..3])?;
        self.x.v = Vector3::from_column_slice(&buf[..3]);
        r.f64s_into(&mut buf[..3])?;
        self.x.omega = Vector3::from_column_slice(&buf[..3]);
        r.f64s_into(&mut buf)?;
        self.x.r = Matrix3::from_column_slice(&buf);
        r.f64s_into(&mut self.w)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
