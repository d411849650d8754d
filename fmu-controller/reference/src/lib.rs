//! # reference: the reference-trajectory model of the `reference` FMU
//!
//! Flat outputs of a multirotor (seed 004, "differential flatness": position and yaw are
//! flat outputs) as a function of the FMU time: the desired position `p_d` (NED, e3 down)
//! with its exact derivatives velocity, acceleration, jerk and snap, the desired heading
//! `psi_d` (from north towards east) with two derivatives, and the heading direction
//! `b1d = (cos psi_d, sin psi_d, 0)` with two derivatives, as the geometric controller of
//! seed 004 (Lee, Leok, McClamroch 2010) needs them. Every derivative is analytic.
//!
//! Trajectories (Integer parameter `trajectory`):
//!
//! | # | trajectory | source |
//! |---|---|---|
//! | 0 | hover at `p_set`, heading `psi_set` | |
//! | 1 | `[0.4 t, 0.4 sin(pi t), 0.6 cos(pi t)]`, `b1d = [cos(pi t), sin(pi t), 0]` | Lee et al. 2010 Case I (REFERENCE.md) |
//! | 2 | `[0.4 t, 0.4 cos t, 0.6 sin t]`, heading `psi_set` | seed 001 |
//! | 3 | hover, then circle; C^4 blend at the switch | seed 002 eq. (38)-(40) |
//! | 4 | minimum-snap septic spline through `waypoints` | [`minsnap`] |
//!
//! The model has no state: `step` does nothing and the outputs at time `t` are computed in
//! `outputs` from `t` alone. FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod minsnap;
pub mod trajectory;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, Store, Variable};

use minsnap::MinSnap;
use trajectory::Flat;
pub use vars::{DEFAULT_WAYPOINTS, vr};

/// The selected trajectory with its fixed data.
#[derive(Debug, Clone, PartialEq)]
pub enum Trajectory {
    /// 0: hover at a point with a heading (both tunable: read at every evaluation).
    Hover,
    /// 1: Lee et al. 2010 Case I helix.
    LeeHelix,
    /// 2: seed 001 helix with the heading `psi_set`.
    Seed001Helix,
    /// 3: seed 002 eq. (38)-(40), switch at `t_switch` blended over `blend_time` \[s\].
    Seed002 {
        /// Switch time \[s\].
        t_switch: f64,
        /// Blend duration \[s\] (0: the paper's discontinuous switch).
        blend_time: f64,
    },
    /// 4: minimum-snap polynomial.
    MinSnap(MinSnap),
}

impl Trajectory {
    /// Builds the trajectory selected by the store's parameters (solving the minimum-snap
    /// problem for trajectory 4).
    pub fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        Ok(match s.integer[TRAJECTORY as usize] {
            0 => Trajectory::Hover,
            1 => Trajectory::LeeHelix,
            2 => Trajectory::Seed001Helix,
            3 => {
                let t_switch = s.real[T_SWITCH as usize];
                let blend_time = s.real[BLEND_TIME as usize];
                if !(blend_time >= 0.0 && blend_time.is_finite()) {
                    return Err(format!("parameter blend_time = {blend_time} s must be >= 0"));
                }
                Trajectory::Seed002 { t_switch, blend_time }
            }
            4 => {
                let text = &s.string[WAYPOINTS as usize];
                let wps = minsnap::parse_waypoints(text).map_err(|e| format!("parameter waypoints: {e}"))?;
                Trajectory::MinSnap(MinSnap::new(&wps).map_err(|e| format!("parameter waypoints: {e}"))?)
            }
            k => {
                return Err(format!(
                    "parameter trajectory = {k}: 0 hover, 1 Lee helix, 2 seed 001 helix, 3 seed 002, 4 minimum snap"
                ));
            }
        })
    }

    /// The flat outputs at time `t` \[s\]; `s` supplies the tunable set point.
    pub fn eval(&self, s: &Store, t: f64) -> Flat {
        use vr::*;
        match self {
            Trajectory::Hover => trajectory::hover(s.vec3(P_SET), s.real[PSI_SET as usize]),
            Trajectory::LeeHelix => trajectory::lee_helix(t),
            Trajectory::Seed001Helix => trajectory::seed001_helix(t, s.real[PSI_SET as usize]),
            Trajectory::Seed002 { t_switch, blend_time } => trajectory::seed002(t, *t_switch, *blend_time),
            Trajectory::MinSnap(ms) => Flat { ch: ms.eval(t) },
        }
    }
}

/// The reference-trajectory model (stateless: its configuration is the [`Trajectory`]).
#[derive(Debug, Clone)]
pub struct Reference;

impl Reference {
    /// Writes every output for time `t` \[s\].
    fn write(traj: &Trajectory, s: &mut Store, t: f64) {
        use vr::*;
        let f = traj.eval(s, t);
        for (k, base) in [P_D, V_D, A_D, J_D, S_D].into_iter().enumerate() {
            s.set_vec3(base, f.p(k).into());
        }
        let b = f.b1d();
        s.set_vec3(B1D, b[0].into());
        s.set_vec3(B1D_DOT, b[1].into());
        s.set_vec3(B1D_DDOT, b[2].into());
        s.real[PSI_D as usize] = f.psi(0);
        s.real[PSI_D_DOT as usize] = f.psi(1);
        s.real[PSI_D_DDOT as usize] = f.psi(2);
    }
}

impl Model for Reference {
    type Config = Trajectory;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "reference",
            name: "Tern reference trajectory (flat outputs to snap)",
            description: "Desired position (NED) with analytic velocity, acceleration, jerk and snap, and desired \
                          heading with two derivatives: hover, Lee et al. 2010 helix, seed 001 helix, seed 002 \
                          eq. 38-40 with a C^4-smoothed switch, minimum-snap waypoints (seed 004 flatness).",
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        vars::table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Trajectory, ModelError> {
        Trajectory::from_store(s).map_err(ModelError::Error)
    }

    fn new(_store: &Store) -> Self {
        Reference
    }

    fn initialize(&mut self, traj: &Trajectory, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        match traj {
            Trajectory::Seed002 { blend_time, .. } if *blend_time == 0.0 => ctx.warn(
                "trajectory 3 with blend_time = 0: the reference jumps at t_switch (position by 0.05 m, velocity by \
                 0.5 m/s) and its derivatives are not consistent there",
            ),
            Trajectory::MinSnap(ms) => ctx.info(&format!(
                "minimum-snap trajectory through {} waypoints, t = {} s to {} s",
                ms.times().len(),
                ms.times()[0],
                ms.times()[ms.times().len() - 1]
            )),
            _ => {}
        }
        // Model::initialize has no start time; outputs are those at t = 0 until the first step.
        Self::write(traj, s, 0.0);
        Ok(())
    }

    fn step(
        &mut self,
        _: &Trajectory,
        _s: &mut Store,
        _t: f64,
        _dt: f64,
        _ctx: &mut Ctx<'_>,
    ) -> Result<(), ModelError> {
        Ok(())
    }

    /// The tunable `p_set` and `psi_set` are read at every evaluation, so the default
    /// `parameters_changed` (nothing to rebuild) is right.
    fn outputs(&mut self, traj: &Trajectory, s: &mut Store, t: f64) {
        Self::write(traj, s, t);
    }
}

#[cfg(test)]
mod tests;
