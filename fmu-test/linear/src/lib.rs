//! # linear: the smallest useful FMU
//!
//! `y = k u + c` (direct feedthrough from `u`) and `x' = u` (no feedthrough), exactly
//! integrated for piecewise-constant `u` (`x += u dt`). It exists to test and measure the
//! master: per-step overhead, algebraic loops through feedthrough (two `linear` FMUs with
//! `y1 = k1 y2 + c1`, `y2 = k2 y1 + c2` have the fixed point
//! `y1 = (k1 c2 + c1)/(1 - k1 k2)`), ordering, and cross-validation against fmpy.
#![forbid(unsafe_code)]

use fmu_export::state::StateError;
use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable};

fmu_export::variables! {
    K = 0: tunable Real "k" = 1.0, "Gain of y = k u + c";
    C = 1: tunable Real "c" = 0.0, "Offset of y = k u + c";
    X0 = 2: parameter Real "x0" = 0.0, "Initial value of the integrator";
    U = 3: input Real "u" = 0.0, "Input";
    Y = 4: output Real "y", "k u + c", feeds &["u"];
    X = 5: output Real "x", "Integral of u";
}

/// The model: the integrator state.
#[derive(Debug, Clone)]
pub struct Linear {
    x: f64,
}

impl Model for Linear {
    type Config = ();

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "linear",
            name: "Tern linear test unit",
            description: "y = k u + c (direct feedthrough) and x' = u (integrator): the smallest FMU, for master tests and benchmarks.",
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 1e-3,
            documentation: "<h2>Equations</h2><pre>y = k u + c      (direct feedthrough from u)\nx' = u, x(0) = x0 (exact for u held over a step)</pre>\
                            <p>Dimensionless. Two instances connected y1 -&gt; u2, y2 -&gt; u1 form an algebraic loop with the fixed point \
                            y1 = (k1 c2 + c1)/(1 - k1 k2) when |k1 k2| &lt; 1.</p>",
        }
    }

    fn variables() -> Vec<Variable> {
        table()
    }

    fn configure(_store: &Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        Ok(())
    }

    fn new(store: &Store) -> Self {
        Linear {
            x: store.real[vr::X0 as usize],
        }
    }

    fn initialize(&mut self, _: &(), s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.x = s.real[vr::X0 as usize];
        self.outputs(&(), s, 0.0);
        Ok(())
    }

    fn step(&mut self, _: &(), s: &mut Store, _t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.x += s.real[vr::U as usize] * dt;
        Ok(())
    }

    fn outputs(&mut self, _: &(), s: &mut Store, _t: f64) {
        s.real[vr::Y as usize] = s.real[vr::K as usize] * s.real[vr::U as usize] + s.real[vr::C as usize];
        s.real[vr::X as usize] = self.x;
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64(self.x);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.x = r.f64()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_export::{Logger, Table};

    #[test]
    fn gain_and_integral() {
        let table = Table::new(Linear::variables()).unwrap();
        let mut s = table.start_store();
        s.real[vr::K as usize] = 2.0;
        s.real[vr::C as usize] = 0.5;
        s.real[vr::X0 as usize] = 1.0;
        let mut m = Linear::new(&s);
        let mut log = Logger::new(None, false);
        m.initialize(
            &(),
            &mut s,
            &mut Ctx {
                logger: &mut log,
                resources: None,
            },
        )
        .unwrap();
        s.real[vr::U as usize] = 3.0;
        for _ in 0..4 {
            m.step(
                &(),
                &mut s,
                0.0,
                0.25,
                &mut Ctx {
                    logger: &mut log,
                    resources: None,
                },
            )
            .unwrap();
        }
        m.outputs(&(), &mut s, 1.0);
        assert_eq!(s.real[vr::Y as usize], 6.5);
        assert_eq!(s.real[vr::X as usize], 4.0);
    }
}
