//! # tailsitter: the axis-symmetric thrust-vectored rigid body of the `tailsitter` FMU
//!
//! Seed 000, eq. (1), in the project's conventions (NED world frame, e3 down; FRD body
//! frame; scalar-first quaternions; ZYX Euler angles; SI units):
//!
//! ```text
//! m x''    = m g e3 + R f + f_ext + R f_aero              (world frame)
//! R'       = R hat(Omega)
//! J Omega' = J Omega x Omega + r (-f2, f1, 0) + tau e3 + tau_ext + x_cp e3 x f_aero   (body)
//! J        = diag(J1, J1, J2)
//! ```
//!
//! `f = (f1, f2, f3)` is the body-frame thrust vector; the thrust axis is `-b3` (hovering,
//! `f = (0, 0, -m g)`), and the thrust acts at the point `+r b3`, on the other side of the
//! centre of mass (the vanes that turn the slipstream sit in the tail), which gives the
//! seed's moment `r e3 x f = r (-f2, f1, 0)` literally. The Huygens centre of oscillation,
//! the point whose acceleration does not depend on `f1, f2`, is then at `J1/(r m)` along the
//! thrust axis: `y = x - J1/(r m) R e3` (seed 000 eq. 3 with `R e3` read as the thrust axis).
//! The derivation is in the documentation fragment (`doc.rs`, the FMU's `index.html`).
//!
//! The command `f` is projected onto the admissible set (`|f| <= f_max`, angle to `-b3` at
//! most `delta_max`, [`limits`]); an optional flat-plate aerodynamic force ([`aero`]) models
//! cruise flight. Dynamics: [`plant_physics::RigidBody`] (RKMK4 on SO(3)).
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

pub mod aero;
mod doc;
pub mod limits;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use nalgebra::{Matrix3, Vector3};
use plant_physics::linalg::{mat3, rows, v3};
use plant_physics::{RigidBody, RigidBodyState, Wrench, so3};

use aero::FlatPlate;
use limits::{Limited, ThrustLimits};
pub use vars::{DEFAULT_J1, DEFAULT_J2, DEFAULT_M, DEFAULT_R, vr};

/// The configuration of the [`Tailsitter`]: its parameters checked, the rigid body, the thrust
/// limits and the optional flat plate (rebuilt from the store, never serialized).
#[derive(Debug, Clone)]
pub struct Config {
    body: RigidBody,
    g: f64,
    j1: f64,
    r: f64,
    h_max: f64,
    limits: ThrustLimits,
    aero: Option<FlatPlate>,
}

/// The tail-sitter plant model.
#[derive(Debug, Clone)]
pub struct Tailsitter {
    x: RigidBodyState,
}

fn err(msg: String) -> ModelError {
    ModelError::Error(msg)
}

/// The Huygens centre of oscillation `y = x + l q` and its velocity `y' = v + l q'`, with
/// the thrust axis `q = -R e3`, `q' = -R (Omega x e3)` and `l = J1/(r m)` \[m\].
pub fn huygens(x: &RigidBodyState, l: f64) -> (Vector3<f64>, Vector3<f64>) {
    let q = -x.r.column(2).into_owned();
    let q_dot = -(x.r * x.omega.cross(&Vector3::z()));
    (x.p + q * l, x.v + q_dot * l)
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let pos = |vr: u32, name: &str, unit: &str| {
            let x = s.real[vr as usize];
            if x > 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(format!("parameter {name} = {x} {unit} must be positive and finite"))
            }
        };
        let m = pos(M, "m", "kg")?;
        let j1 = pos(J1, "J1", "kg.m2")?;
        let j2 = pos(J2, "J2", "kg.m2")?;
        let r = pos(R_ARM, "r", "m")?;
        let h_max = pos(H_MAX, "h_max", "s")?;
        let g = s.real[G as usize];
        if !(g >= 0.0 && g.is_finite()) {
            return Err(format!("parameter g = {g} m/s2 must be >= 0"));
        }
        let body = RigidBody::with_diagonal_inertia(m, j1, j1, j2).map_err(|e| format!("parameters m, J1, J2: {e}"))?;
        let limits = ThrustLimits::new(s.real[F_MAX as usize], s.real[DELTA_MAX as usize])?;
        let aero = if s.boolean[AERO as usize] {
            let plate = FlatPlate {
                rho: s.real[RHO as usize],
                area: s.real[AREA as usize],
                c_n: s.real[C_N as usize],
                c_d0: s.real[C_D0 as usize],
                x_cp: s.real[X_CP as usize],
            };
            for (name, x) in [
                ("rho", plate.rho),
                ("S", plate.area),
                ("c_n", plate.c_n),
                ("c_d0", plate.c_d0),
            ] {
                if !(x >= 0.0 && x.is_finite()) {
                    return Err(format!("parameter {name} = {x} must be >= 0 and finite"));
                }
            }
            if !plate.x_cp.is_finite() {
                return Err(format!("parameter x_cp = {} m must be finite", plate.x_cp));
            }
            Some(plate)
        } else {
            None
        };
        Ok(Config {
            body,
            g,
            j1,
            r,
            h_max,
            limits,
            aero,
        })
    }

    /// Distance from the centre of mass to the Huygens centre of oscillation \[m\].
    fn huygens_distance(&self) -> f64 {
        self.j1 / (self.r * self.body.mass())
    }

    /// The aerodynamic force and moment at a state (zero without aero).
    fn aero(&self, s: &Store, x: &RigidBodyState) -> aero::AeroForce {
        match &self.aero {
            Some(plate) => {
                let u = x.r.transpose() * (x.v - v3(s.vec3(vr::WIND)));
                plate.force(&u)
            }
            None => aero::AeroForce {
                force: Vector3::zeros(),
                torque: Vector3::zeros(),
                alpha: 0.0,
                airspeed: (x.r.transpose() * (x.v - v3(s.vec3(vr::WIND)))).norm(),
            },
        }
    }

    /// Total wrench for the applied thrust `f` (body).
    fn wrench(&self, s: &Store, x: &RigidBodyState, f: &Vector3<f64>) -> Wrench {
        let a = self.aero(s, x);
        let m = self.body.mass();
        let force_world = Vector3::new(0.0, 0.0, m * self.g) + x.r * (f + a.force) + v3(s.vec3(vr::F_EXT));
        let torque_body = Vector3::new(-f.y, f.x, 0.0) * self.r
            + Vector3::new(0.0, 0.0, s.real[vr::TAU as usize])
            + v3(s.vec3(vr::TAU_EXT))
            + a.torque;
        Wrench {
            force_world,
            torque_body,
        }
    }

    fn limited(&self, s: &Store) -> Limited {
        self.limits.apply(&v3(s.vec3(vr::F)))
    }
}

impl Tailsitter {
    fn state_from_store(s: &Store) -> RigidBodyState {
        use vr::*;
        RigidBodyState {
            p: v3(s.vec3(P0)),
            v: v3(s.vec3(V0)),
            r: mat3(s.mat3(R0)),
            omega: v3(s.vec3(OMEGA0)),
        }
    }

    /// The current rigid-body state (for tests and closed loops in Rust).
    pub fn state(&self) -> &RigidBodyState {
        &self.x
    }
}

impl Model for Tailsitter {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "tailsitter",
            name: "Tern tail-sitter: axis-symmetric thrust-vectored rigid body",
            description: "Axis-symmetric rigid body J = diag(J1, J1, J2) with a body-frame thrust vector applied at \
                          distance r from the centre of mass on the symmetry axis and an axial torque (seed 000 eq. 1) \
                          in NED with thrust along -b3; Huygens centre of oscillation; thrust magnitude and vectoring \
                          limits; optional flat-plate aerodynamics.",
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
        Config::from_store(s).map_err(err)
    }

    fn new(store: &Store) -> Self {
        Tailsitter {
            x: Self::state_from_store(store),
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let r0 = mat3(s.mat3(vr::R0));
        so3::check_rotation(&r0, 1e-9)
            .map_err(|e| err(format!("parameter R0 is not a rotation matrix within 1e-9: {e}")))?;
        if cfg.body.principal_moments_physical().is_err() {
            ctx.warn(&format!(
                "J = diag({0}, {0}, {1}) kg.m2 violates the triangle inequality J2 <= 2 J1 of a real mass distribution",
                cfg.j1,
                s.real[vr::J2 as usize]
            ));
        }
        ctx.info(&format!(
            "Huygens centre of oscillation at J1/(r m) = {:.6} m along the thrust axis -b3",
            cfg.huygens_distance()
        ));
        self.x = Self::state_from_store(s);
        // exactly orthonormal start (R0 is accepted within 1e-9)
        self.x.r = so3::reorthonormalize(&self.x.r);
        self.outputs(cfg, s, 0.0);
        Ok(())
    }

    fn max_step(&self, cfg: &Config, _s: &Store) -> f64 {
        cfg.h_max
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, _t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let f = cfg.limited(s).f;
        let store: &Store = s;
        let next = cfg.body.step(&self.x, dt, |_, stage| cfg.wrench(store, stage, &f));
        let finite = next
            .p
            .iter()
            .chain(next.v.iter())
            .chain(next.omega.iter())
            .chain(next.r.iter())
            .all(|v| v.is_finite());
        if !finite {
            return Err(ModelError::Discard(format!(
                "state is not finite after a step of {dt} s"
            )));
        }
        self.x = next;
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        use vr::*;
        let x = &self.x;
        s.set_vec3(P, x.p.into());
        s.set_vec3(V, x.v.into());
        let r = x.r;
        s.set_mat3(R, rows(&r));
        let q = so3::quat_from_rotation(&r);
        s.real[Q as usize..Q as usize + 4].copy_from_slice(&q);
        s.set_vec3(EULER, so3::euler_zyx_from_rotation(&r).into());
        s.set_vec3(OMEGA, x.omega.into());
        let l = cfg.huygens_distance();
        let (y, y_dot) = huygens(x, l);
        s.set_vec3(Y, y.into());
        s.set_vec3(Y_DOT, y_dot.into());
        s.set_vec3(AXIS, (-r.column(2).into_owned()).into());
        let lim = cfg.limited(s);
        s.set_vec3(F_APPLIED, lim.f.into());
        s.real[F_NORM as usize] = lim.f.norm();
        s.real[DELTA_CMD as usize] = lim.delta_cmd;
        s.real[DELTA_APPLIED as usize] = lim.delta_applied;
        s.boolean[SAT_THRUST as usize] = lim.magnitude_clipped;
        s.boolean[SAT_ANGLE as usize] = lim.angle_clipped;
        let a = cfg.aero(s, x);
        s.set_vec3(F_AERO, a.force.into());
        s.real[ALPHA_AERO as usize] = a.alpha;
        s.real[AIRSPEED as usize] = a.airspeed;
        s.real[HUYGENS_DISTANCE as usize] = l;
    }

    fn save(&self, w: &mut StateWriter) {
        let x = &self.x;
        for v in [&x.p, &x.v, &x.omega] {
            w.f64s(v.as_slice());
        }
        w.f64s(x.r.as_slice());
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
        Ok(())
    }
}

#[cfg(test)]
mod tests;
