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

use fmu_export::{
    Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError, vector,
};
use nalgebra::Vector3;

pub use eight::Eight;

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const CENTER: u32 = 0; // 0..=2
    pub const A: u32 = 3;
    pub const B: u32 = 4;
    pub const C: u32 = 5;
    pub const W: u32 = 6;
    pub const T_RAMP: u32 = 7;
    pub const T_START: u32 = 8;
    // Real outputs
    pub const P_D: u32 = 100;
    pub const V_D: u32 = 103;
    pub const A_D: u32 = 106;
    pub const J_D: u32 = 109;
    pub const S_D: u32 = 112;
    pub const PHASE: u32 = 115;
    pub const PHASE_RATE: u32 = 116;
    pub const T_END: u32 = 117;
    // Integer parameters
    pub const LOOPS: u32 = 0;
}

const AXES: [&str; 3] = ["north (world x)", "east (world y)", "down (world z)"];

/// The figure-eight reference (stateless).
#[derive(Debug, Clone)]
pub struct FigureEight {
    eight: Option<Eight>,
}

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
        use vr::*;
        let mut t = Vec::new();
        t.extend(vector(CENTER, "center", 3, |vr, n, i| {
            Variable::parameter(
                vr,
                n,
                &format!("Centre (crossing point, start and end), NED, {}", AXES[i]),
                if i == 2 { -2.0 } else { 0.0 },
            )
            .unit("m")
        }));
        t.push(Variable::parameter(A, "a", "North amplitude: a sin(phi)", 2.0).unit("m"));
        t.push(Variable::parameter(B, "b", "East amplitude: b sin(2 phi)", 1.0).unit("m"));
        t.push(Variable::parameter(C, "c", "Down amplitude: c sin(phi)", 0.0).unit("m"));
        t.push(
            Variable::parameter(W, "w", "Phase rate at full speed", 1.6)
                .unit("rad/s")
                .min(1e-9),
        );
        t.push(Variable::parameter(LOOPS, "loops", "Number of loops (the phase ends at 2 pi loops)", 2).min(1.0));
        t.push(
            Variable::parameter(
                T_RAMP,
                "t_ramp",
                "Duration of the smooth ramp of the phase rate at each end",
                2.5,
            )
            .unit("s")
            .min(1e-9),
        );
        t.push(
            Variable::parameter(
                T_START,
                "t_start",
                "Time at which the figure starts (hover at the centre before)",
                0.0,
            )
            .unit("s"),
        );
        let outs: [(u32, &str, &str, &str); 5] = [
            (P_D, "p_d", "Desired position", "m"),
            (V_D, "v_d", "Desired velocity", "m/s"),
            (A_D, "a_d", "Desired acceleration", "m/s2"),
            (J_D, "j_d", "Desired jerk (3rd derivative of p_d)", "m/s3"),
            (S_D, "s_d", "Desired snap (4th derivative of p_d)", "m/s4"),
        ];
        for (base, name, what, unit) in outs {
            t.extend(vector(base, name, 3, |vr, n, i| {
                Variable::output(vr, n, &format!("{what}, NED, {}", AXES[i])).unit(unit)
            }));
        }
        t.push(Variable::output(PHASE, "phase", "Phase phi of the lemniscate").unit("rad"));
        t.push(Variable::output(PHASE_RATE, "phase_rate", "Phase rate phi'").unit("rad/s"));
        t.push(Variable::output(T_END, "t_end", "Time at which the figure ends at rest at the centre").unit("s"));
        t
    }

    fn new(store: &Store) -> Self {
        FigureEight {
            eight: from_store(store).ok(),
        }
    }

    fn initialize(&mut self, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let e = from_store(s).map_err(ModelError::Error)?;
        ctx.info(&format!(
            "figure-eight from t = {} s to {} s; at full rate: speed {:.3} m/s at the crossing, cross acceleration {:.3} m/s2",
            e.t_start,
            e.t_end(),
            e.w * (e.a * e.a + 4.0 * e.b * e.b).sqrt(),
            4.0 * e.b * e.w * e.w
        ));
        write(&e, s, 0.0);
        self.eight = Some(e);
        Ok(())
    }

    fn step(&mut self, _s: &mut Store, _t: f64, _dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        if self.eight.is_none() {
            return Err(ModelError::Error("model used before initialization".into()));
        }
        Ok(())
    }

    fn outputs(&mut self, s: &mut Store, t: f64) {
        if let Some(e) = &self.eight {
            write(e, s, t);
        }
    }

    fn save(&self, _w: &mut StateWriter) {}

    fn load(&mut self, _r: &mut StateReader<'_>) -> Result<(), StateError> {
        Ok(())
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
