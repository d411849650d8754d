//! The FMU model of an RPY controller: parameters and inputs from the store, the law of
//! [`crate::law`] with an [`InnerLaw`], the differentiator and integral as the continuous state
//! (advanced in `step` with the values of the start of the step held, see [`RpyController`]
//! for which; saved and restored with the FMU state), outputs and initialization-time checks.

use std::marker::PhantomData;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use nalgebra::Vector3;
use plant_physics::RotorFrame;
use plant_physics::linalg::{mat3, v3};
use plant_physics::rotors::MAX_ROTORS;

use crate::differentiator::{Filter, Zoh};
use crate::gains::{self, Level};
use crate::law::{self, Common, Estimate, Held, InnerLaw, Memory, Output, Reference, State};
use crate::outer;
use crate::vars::{self, vr};

/// The configuration of an [`RpyController`]: its parameters checked (outer loop, inertia,
/// differentiator, the inner law's gains, the rotor frame), rebuilt from the store, never serialized.
#[derive(Debug, Clone)]
pub struct Config<L: InnerLaw> {
    common: Common,
    gains: L::Gains,
    frame: RotorFrame,
}

/// The rotor frame of the `frame` parameters (identical to the multirotor plant's).
pub fn rotor_frame(s: &Store) -> Result<RotorFrame, String> {
    crate::vars::ROTORS.frame(s)
}

impl<L: InnerLaw> Config<L> {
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
        gains::inertia_bounds(&j).map_err(|e| format!("parameter J: {e}"))?;
        let (kp, kd, ki) = (s.real[KP as usize], s.real[KD as usize], s.real[KI as usize]);
        gains::check_position(kp, kd, ki)?;
        let wn = gains::positive(s.real[OMEGA_F as usize], "omega_f", "rad/s")?;
        let zeta = gains::positive(s.real[ZETA_F as usize], "zeta_f", "")?;
        Ok(Config {
            common: Common {
                outer: outer::Params { m, g, kp, kd, ki },
                j,
                filter: Filter { wn, zeta },
            },
            gains: L::gains(s)?,
            frame: rotor_frame(s)?,
        })
    }
}

/// Whether two FMU times are the same communication point.
fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + b.abs())
}

/// An RPY controller with the inner law `L` (the `hierarchical` and `passivity` FMUs).
///
/// Sample timing: the memory integrates, over the step from `t`, the desired angles and the
/// position error of the last evaluation of the outputs at FMU time `t` (after the master's
/// exchange at `t` these come from the plant state and the reference at `t`, under Jacobi and
/// under a Gauss-Seidel sweep that steps the plant first alike), and the inputs present at
/// `fmi2DoStep` when the outputs were not evaluated at `t`.
#[derive(Debug, Clone)]
pub struct RpyController<L: InnerLaw> {
    mem: Memory,
    zoh: Option<Zoh>,
    /// The held values of the last output evaluation, with its FMU time.
    sample: Option<(f64, Held)>,
    law: PhantomData<L>,
}

impl<L: InnerLaw> RpyController<L> {
    /// The measured state from the inputs.
    pub fn state(s: &Store) -> State {
        use vr::*;
        State {
            p: v3(s.vec3(P)),
            v: v3(s.vec3(V)),
            r: mat3(s.mat3(R)),
            omega: v3(s.vec3(OMEGA)),
        }
    }

    /// The reference from the inputs.
    pub fn reference(s: &Store) -> Reference {
        use vr::*;
        Reference {
            p: [P_D, V_D, A_D].map(|b| v3(s.vec3(b))),
            psi: [PSI_D, PSI_D_DOT, PSI_D_DDOT].map(|b| s.real[b as usize]),
        }
    }

    /// The wrench estimate from the inputs.
    pub fn estimate(s: &Store) -> Estimate {
        use vr::*;
        Estimate {
            f: v3(s.vec3(F_EXT_HAT)),
            tau: v3(s.vec3(TAU_EXT_HAT)),
        }
    }

    /// The controller's continuous state (differentiators and integral).
    pub fn memory(&self) -> &Memory {
        &self.mem
    }

    fn law(cfg: &Config<L>, mem: &Memory, s: &Store) -> Output {
        law::control::<L>(
            &cfg.common,
            &cfg.gains,
            &Self::state(s),
            &Self::reference(s),
            &Self::estimate(s),
            mem,
        )
    }

    fn write(cfg: &Config<L>, mem: &Memory, s: &mut Store) -> Output {
        use vr::*;
        let out = Self::law(cfg, mem, s);
        s.real[F as usize] = out.f;
        s.set_vec3(TAU, out.tau.into());
        let w = cfg
            .frame
            .speeds_from_thrusts(&cfg.frame.thrusts_from_wrench(out.f, &out.tau));
        s.real[W_CMD as usize..W_CMD as usize + MAX_ROTORS].copy_from_slice(&w);
        s.set_vec3(E_P, out.e_p.into());
        s.real[E_P_NORM as usize] = out.e_p.norm();
        s.set_vec3(E_V, out.e_v.into());
        let a = &out.att;
        s.set_vec3(ETA, a.eta.into());
        s.set_vec3(ETA_D, a.eta_d[0].into());
        s.set_vec3(ETA_D_DOT, a.eta_d[1].into());
        s.set_vec3(ETA_D_DDOT, a.eta_d[2].into());
        s.set_vec3(E_ETA, a.e.into());
        s.set_vec3(E_ETA_DOT, a.e_dot.into());
        s.set_vec3(MU, out.outer.mu_d.into());
        s.set_vec3(XI, mem.xi.into());
        L::write_extra(s, &out.extra);
        out
    }

    fn findings(cfg: &Config<L>, out: &Output) -> Vec<(Level, String)> {
        let c = &cfg.common;
        let jd = Vector3::new(c.j[(0, 0)], c.j[(1, 1)], c.j[(2, 2)]);
        let pos = gains::position_roots(c.outer.kp, c.outer.kd, c.outer.ki);
        let mut f = gains::time_scales(&pos, &L::attitude_poles(&cfg.gains, &jd), c.filter.wn);
        f.extend(L::findings(&cfg.gains, c));
        let cp = out.att.eta.y.cos();
        if out.singular || cp.abs() < 0.1 {
            f.push((
                Level::Warning,
                format!(
                    "initial pitch {:.4} rad is within {:.4} rad of the RPY singularity theta = +-pi/2, where Q(eta) is \
                     not invertible (seed 004: the controller is not suitable for acrobatic flight)",
                    out.att.eta.y,
                    std::f64::consts::FRAC_PI_2 - out.att.eta.y.abs()
                ),
            ));
        }
        if out.outer.inverted || out.outer.degenerate {
            f.push((
                Level::Warning,
                format!(
                    "initial virtual acceleration mu_z = {:.4} m/s2 is not below g = {:.4} m/s2: the thrust would have to \
                     point down (seed 004: the planner must keep mu_z < g)",
                    out.outer.mu.z, c.outer.g
                ),
            ));
        }
        f
    }
}

impl<L: InnerLaw> Model for RpyController<L> {
    type Config = Config<L>;

    fn info() -> ModelInfo {
        L::info()
    }

    fn variables() -> Vec<Variable> {
        vars::table(L::variables())
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Config<L>, ModelError> {
        Config::from_store(s).map_err(ModelError::Error)
    }

    fn new(_store: &Store) -> Self {
        RpyController {
            mem: Memory::default(),
            zoh: None,
            sample: None,
            law: PhantomData,
        }
    }

    fn initialize(&mut self, cfg: &Config<L>, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.mem = law::at_rest::<L>(
            &cfg.common,
            &cfg.gains,
            &Self::state(s),
            &Self::reference(s),
            &Self::estimate(s),
        );
        let out = Self::write(cfg, &self.mem, s);
        for (level, msg) in Self::findings(cfg, &out) {
            match level {
                Level::Warning => ctx.warn(&msg),
                Level::Info => ctx.info(&msg),
            }
        }
        self.zoh = None;
        self.sample = None;
        Ok(())
    }

    fn step(&mut self, cfg: &Config<L>, s: &mut Store, t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let zoh = match self.zoh {
            Some(z) if z.dt == dt => z,
            _ => {
                let z = cfg.common.filter.zoh(dt);
                self.zoh = Some(z);
                z
            }
        };
        let held = match self.sample {
            Some((ts, h)) if same_time(ts, t) => h,
            _ => Held::of(&Self::law(cfg, &self.mem, s)),
        };
        self.mem = law::advance(&zoh, &self.mem, &held, dt);
        Ok(())
    }

    /// The tunable gains are re-validated by [`Model::configure`] and the state (differentiators,
    /// integral) is kept, so the default `parameters_changed` (nothing to rebuild) is right.
    fn outputs(&mut self, cfg: &Config<L>, s: &mut Store, t: f64) {
        let out = Self::write(cfg, &self.mem, s);
        self.sample = Some((t, Held::of(&out)));
    }

    fn save(&self, w: &mut StateWriter) {
        let m = &self.mem;
        w.f64s(&[m.roll.x, m.roll.x_dot, m.roll.u, m.pitch.x, m.pitch.x_dot, m.pitch.u]);
        w.f64s(m.xi.as_slice());
        w.bool(self.sample.is_some());
        if let Some((t, h)) = &self.sample {
            w.f64s(&[*t, h.roll_d, h.pitch_d, h.e_p.x, h.e_p.y, h.e_p.z]);
        }
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        let mut f = [0.0; 6];
        r.f64s_into(&mut f)?;
        let mut xi = [0.0; 3];
        r.f64s_into(&mut xi)?;
        let st = |k: usize| crate::differentiator::State {
            x: f[k],
            x_dot: f[k + 1],
            u: f[k + 2],
        };
        self.mem.roll = st(0);
        self.mem.pitch = st(3);
        self.mem.xi = Vector3::from(xi);
        self.sample = if r.bool()? {
            let mut v = [0.0; 6];
            r.f64s_into(&mut v)?;
            Some((
                v[0],
                Held {
                    roll_d: v[1],
                    pitch_d: v[2],
                    e_p: Vector3::new(v[3], v[4], v[5]),
                },
            ))
        } else {
            None
        };
        self.zoh = None;
        Ok(())
    }
}
