//! # figure-eight: a smooth figure-eight reference, the `figure_eight` FMU
//!
//! A Gerono lemniscate `center + (a sin(phi), b sin(2 phi), c sin(phi))` (NED) whose phase
//! rate ramps smoothly up to `w`, holds, and ramps down, from rest at the centre to rest at
//! the centre after `loops` loops, with exact velocity, acceleration, jerk and snap (see
//! [`eight`]). Its outputs carry the names of the `reference` FMU's (`p_d`, `v_d`, `a_d`,
//! `j_d`, `s_d`), so it drives any controller of the project that reads them; it was written
//! for the aggressive tail-sitter scenario (seed 000).
//!
//! Stateless; FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod eight;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, Store, Variable};
use nalgebra::Vector3;

pub use eight::Eight;

fmu_export::variables! {
    CENTER = 0: parameter Real "center"[3] = [0.0, 0.0, -2.0], "Centre (crossing point, start and end), NED, {axis}",
        unit "m";
    A = 3: parameter Real "a" = 2.0, "North amplitude: a sin(phi)", unit "m";
    B = 4: parameter Real "b" = 1.0, "East amplitude: b sin(2 phi)", unit "m";
    C = 5: parameter Real "c" = 0.0, "Down amplitude: c sin(phi)", unit "m";
    W = 6: parameter Real "w" = 1.6, "Phase rate at full speed", unit "rad/s", min 1e-9;
    LOOPS = 0: parameter Integer "loops" = 2, "Number of loops (the phase ends at 2 pi loops)", min 1.0;
    T_RAMP = 7: parameter Real "t_ramp" = 2.5, "Duration of the smooth ramp of the phase rate at each end",
        unit "s", min 1e-9;
    T_START = 8: parameter Real "t_start" = 0.0, "Time at which the figure starts (hover at the centre before)",
        unit "s";
    P_D = 100: output Real "p_d"[3], "Desired position, NED, {axis}", unit "m";
    V_D = 103: output Real "v_d"[3], "Desired velocity, NED, {axis}", unit "m/s";
    A_D = 106: output Real "a_d"[3], "Desired acceleration, NED, {axis}", unit "m/s2";
    J_D = 109: output Real "j_d"[3], "Desired jerk (3rd derivative of p_d), NED, {axis}", unit "m/s3";
    S_D = 112: output Real "s_d"[3], "Desired snap (4th derivative of p_d), NED, {axis}", unit "m/s4";
    PHASE = 115: output Real "phase", "Phase phi of the lemniscate", unit "rad";
    PHASE_RATE = 116: output Real "phase_rate", "Phase rate phi'", unit "rad/s";
    T_END = 117: output Real "t_end", "Time at which the figure ends at rest at the centre", unit "s";
}

/// The figure-eight reference (stateless: its configuration is the [`Eight`]).
#[derive(Debug, Clone)]
pub struct FigureEight;

fn from_store(s: &Store) -> Result<Eight, String> {
    use vr::*;
    let loops = s.integer[LOOPS as usize];
    if loops < 1 {
        return Err(format!("parameter loops = {loops} must be at least 1"));
    }
    Eight {
        center: Vector3::from(s.vec3(CENTER)),
        a: s.real[A as usize],
        b: s.real[B as usize],
        c: s.real[C as usize],
        w: s.real[W as usize],
        loops: loops as u32,
        t_ramp: s.real[T_RAMP as usize],
        t_start: s.real[T_START as usize],
    }
    .new()
}

fn write(e: &Eight, s: &mut Store, t: f64) {
    use vr::*;
    let d = e.eval(t);
    for (k, base) in [P_D, V_D, A_D, J_D, S_D].into_iter().enumerate() {
        s.set_vec3(base, d[k].into());
    }
    let ph = e.phase(t);
    s.real[PHASE as usize] = ph[0];
    s.real[PHASE_RATE as usize] = ph[1];
    s.real[T_END as usize] = e.t_end();
}

impl Model for FigureEight {
    type Config = Eight;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "figure_eight",
            name: "Tern figure-eight reference (Gerono lemniscate, derivatives to snap)",
            description: "Smooth figure-eight reference trajectory in NED from rest to rest: Gerono lemniscate with C^4 \
                          phase ramps and exact velocity, acceleration, jerk and snap.",
            start_time: 0.0,
            stop_time: 12.0,
            step_size: 1e-3,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Eight, ModelError> {
        from_store(s).map_err(ModelError::Error)
    }

    fn new(_store: &Store) -> Self {
        FigureEight
    }

    fn initialize(&mut self, e: &Eight, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        ctx.info(&format!(
            "figure-eight from t = {} s to {} s; at full rate: speed {:.3} m/s at the crossing, cross acceleration {:.3} m/s2",
            e.t_start,
            e.t_end(),
            e.w * (e.a * e.a + 4.0 * e.b * e.b).sqrt(),
            4.0 * e.b * e.w * e.w
        ));
        write(e, s, 0.0);
        Ok(())
    }

    fn step(&mut self, _: &Eight, _s: &mut Store, _t: f64, _dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        Ok(())
    }

    fn outputs(&mut self, e: &Eight, s: &mut Store, t: f64) {
        write(e, s, t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_writes_the_trajectory_and_refuses_bad_parameters() {
        let mut m = fmu_export::local::Local::<FigureEight>::new(|_| {}).unwrap();
        assert_eq!(m.vec3(vr::P_D), [0.0, 0.0, -2.0]);
        m.step(5.0).unwrap();
        let e = from_store(&m.store).unwrap();
        let d = e.eval(5.0);
        assert_eq!(m.vec3(vr::P_D), <[f64; 3]>::from(d[0]));
        assert_eq!(m.vec3(vr::S_D), <[f64; 3]>::from(d[4]));
        assert!((m.real(vr::T_END) - (2.0 * 2.0 * std::f64::consts::PI / 1.6 + 2.5)).abs() < 1e-12);
        let err = fmu_export::local::Local::<FigureEight>::new(|s| s.integer[vr::LOOPS as usize] = 0).unwrap_err();
        assert!(err.to_string().contains("loops"), "{err}");
        let err = fmu_export::local::Local::<FigureEight>::new(|s| s.real[vr::T_RAMP as usize] = 20.0).unwrap_err();
        assert!(err.to_string().contains("t_ramp"), "{err}");
    }
}
