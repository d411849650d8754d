//! # vanderpol: the Van der Pol oscillator
//!
//! `x1' = x2`, `x2' = mu (1 - x1^2) x2 - x1`, `mu = 1`, `x(0) = (2, 0)`: the equations of the
//! Modelica Reference FMU `VanDerPol` (which cannot be downloaded here), integrated with
//! classical fixed-step RK4 in equal substeps of at most `h_max` (default 1e-3 s). It has no
//! closed form; it is tested on its limit cycle (period and amplitude for mu = 1) here and
//! against a tight scipy solution in `tests/python/test_results_formats.py`. It exists to
//! measure result writing (`scripts/bench-results`: 100 s at a 1e-4 s step, three columns).
#![forbid(unsafe_code)]

use fmu_export::state::StateError;
use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable};

fmu_export::variables! {
    MU = 0: parameter Real "mu" = 1.0, "Damping of x2' = mu (1 - x1^2) x2 - x1";
    X1_0 = 1: parameter Real "x1_0" = 2.0, "Initial value of x1";
    X2_0 = 2: parameter Real "x2_0" = 0.0, "Initial value of x2";
    H_MAX = 3: parameter Real "h_max" = 1e-3, "Longest internal RK4 step", unit "s";
    X1 = 4: output Real "x1", "Position-like state x1";
    X2 = 5: output Real "x2", "Velocity-like state x2 = x1'";
}

/// The model: the state (x1, x2).
#[derive(Debug, Clone)]
pub struct VanDerPol {
    x: [f64; 2],
}

fn derivative(mu: f64, x: [f64; 2]) -> [f64; 2] {
    [x[1], mu * (1.0 - x[0] * x[0]) * x[1] - x[0]]
}

/// One classical RK4 step of length `h`.
pub fn rk4(mu: f64, x: [f64; 2], h: f64) -> [f64; 2] {
    let add = |a: [f64; 2], k: [f64; 2], s: f64| [a[0] + s * k[0], a[1] + s * k[1]];
    let k1 = derivative(mu, x);
    let k2 = derivative(mu, add(x, k1, h / 2.0));
    let k3 = derivative(mu, add(x, k2, h / 2.0));
    let k4 = derivative(mu, add(x, k3, h));
    [
        x[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
        x[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
    ]
}

/// The checked parameters.
#[derive(Debug, Clone)]
pub struct Config {
    mu: f64,
    h_max: f64,
}

impl Model for VanDerPol {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "vanderpol",
            name: "Tern Van der Pol oscillator",
            description: "Van der Pol oscillator x1' = x2, x2' = mu (1 - x1^2) x2 - x1 (the Modelica Reference FMU's equations), RK4 in substeps of at most h_max.",
            start_time: 0.0,
            stop_time: 20.0,
            step_size: 1e-3,
            documentation: "<h2>Equations</h2><pre>x1' = x2\nx2' = mu (1 - x1^2) x2 - x1\nx1(0) = x1_0 = 2, x2(0) = x2_0 = 0, mu = 1</pre>\
                            <p>Dimensionless. Classical RK4 in equal substeps of at most h_max per communication step. \
                            For mu = 1 every solution but the origin tends to the limit cycle of period 6.6633 and amplitude 2.0086.</p>",
        }
    }

    fn variables() -> Vec<Variable> {
        table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Config, ModelError> {
        let h_max = s.positive(vr::H_MAX, "h_max").map_err(ModelError::Error)?;
        let mu = s.real[vr::MU as usize];
        if !mu.is_finite() {
            return Err(ModelError::Error(format!("parameter mu = {mu} must be finite")));
        }
        Ok(Config { mu, h_max })
    }

    fn new(store: &Store) -> Self {
        VanDerPol {
            x: [store.real[vr::X1_0 as usize], store.real[vr::X2_0 as usize]],
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.x = [s.real[vr::X1_0 as usize], s.real[vr::X2_0 as usize]];
        self.outputs(cfg, s, 0.0);
        Ok(())
    }

    fn max_step(&self, cfg: &Config, _s: &Store) -> f64 {
        cfg.h_max
    }

    fn step(&mut self, cfg: &Config, _s: &mut Store, _t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.x = rk4(cfg.mu, self.x, dt);
        Ok(())
    }

    fn outputs(&mut self, _cfg: &Config, s: &mut Store, _t: f64) {
        s.real[vr::X1 as usize] = self.x[0];
        s.real[vr::X2 as usize] = self.x[1];
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64(self.x[0]);
        w.f64(self.x[1]);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.x = [r.f64()?, r.f64()?];
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// For mu = 1 the limit cycle has period T = 6.66328685932 and amplitude (largest x1)
    /// 2.00861986087 (the well-known values; computed independently with scipy's DOP853 at
    /// rtol = atol = 1e-13 over 200 s: 6.66328685932308, 2.0086198608748362). From x(0) = (2, 0), after 60 s of
    /// transient, the upward zero crossings of x1 are one period apart and the maxima of x1
    /// equal the amplitude.
    #[test]
    fn limit_cycle_period_and_amplitude_for_mu_1() {
        let h = 1e-3;
        let mut x = [2.0, 0.0];
        let mut t = 0.0;
        let mut crossings = Vec::new();
        let mut max_x1: f64 = 0.0;
        for k in 1..=100_000 {
            let next = rk4(1.0, x, h);
            let t_next = k as f64 * h;
            if t > 60.0 {
                if x[0] < 0.0 && next[0] >= 0.0 {
                    // Linear interpolation of the crossing: x1 moves at about x2 ~ 2.7 per s
                    // there, the error is O(h^2 x1'') (x1'' = -x1 + ... ~ 0 at the crossing).
                    crossings.push(t + h * (-x[0]) / (next[0] - x[0]));
                }
                // The largest sample is below the true maximum by at most (h/2)^2 |x1''| / 2
                // = 2.5e-7 (x1'' = -x1 = -2 there).
                max_x1 = max_x1.max(next[0]);
            }
            x = next;
            t = t_next;
        }
        assert!(crossings.len() >= 5, "{crossings:?}");
        for w in crossings.windows(2) {
            let period = w[1] - w[0];
            assert!((period - 6.663_286_859).abs() < 1e-6, "period {period}");
        }
        assert!((max_x1 - 2.008_619_860).abs() < 1e-6, "amplitude {max_x1}");
    }

    #[test]
    fn rk4_is_fourth_order() {
        // Error against a 1e-5 s solution at t = 1 s shrinks 16-fold when h halves.
        let run = |h: f64| {
            let n = (1.0 / h).round() as usize;
            (0..n).fold([2.0, 0.0], |x, _| rk4(1.0, x, h))
        };
        let fine = run(1e-5);
        let e = |h: f64| {
            let x = run(h);
            ((x[0] - fine[0]).powi(2) + (x[1] - fine[1]).powi(2)).sqrt()
        };
        let ratio = e(0.02) / e(0.01);
        assert!((ratio - 16.0).abs() < 1.5, "ratio {ratio}");
    }
}
