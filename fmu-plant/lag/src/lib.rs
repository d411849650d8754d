//! # lag: first-order lag on 8 channels
//!
//! `y_i' = (u_i - y_i)/tau`, `y_i(0) = y0_i`, the transfer function `1/(tau s + 1)` per channel:
//! the actuator or sensor dynamics that the seeds' laws neglect (a fin servo between the
//! `depth_heading` autopilot and the `auv6` planes, a filtered measurement between a plant and a
//! controller), placed between two FMUs by the system file. Not taken from a seed. The signals
//! are whatever the connected variables are (the channels carry no unit); `tau` is in seconds.
//!
//! Integration is exact for an input held over the step:
//! `y(t+h) = u + (y(t) - u) exp(-h/tau)`, so the result does not depend on the communication
//! step.
//!
//! This crate was added with the README's "Adding a model" recipe: this folder and nothing
//! else (the workspace lists `fmu-plant/*`, and `fmu-pack` finds the built binary).
#![forbid(unsafe_code)]

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};

/// The number of channels.
pub const CHANNELS: usize = 8;

fmu_export::variables! {
    TAU = 0: parameter Real "tau" = 0.02,
        "Time constant of every channel's lag y' = (u - y)/tau (the -3 dB bandwidth is 1/(2 pi tau))",
        unit "s", min 0.0;
    Y0 = 1: parameter Real "y0"[CHANNELS] = 0.0, "Output of channel {i} at the start time";
    U = 100: input Real "u"[CHANNELS] = 0.0, "Input of channel {i}";
    Y = 200: output Real "y"[CHANNELS], "Output of channel {i}: the lagged input (a state, no feedthrough)";
    Y_DOT = 208: output Real "y_dot"[CHANNELS], "Rate (u - y)/tau of channel {i} (the unit of u per second)",
        feeds &["u[{i}]"];
}

/// The channels' outputs (the model's state).
#[derive(Debug, Clone)]
pub struct Lag {
    y: [f64; CHANNELS],
}

const DOC: &str = "<h2>Equations</h2>\
<pre>y_i' = (u_i - y_i) / tau,  y_i(0) = y0_i,  i = 1..8        (1/(tau s + 1) per channel)\n\
y(t+h) = u + (y(t) - u) exp(-h/tau)   (exact for u held over the step)</pre>\
<p>The step response of channel i from rest is y_i(t) = u_i (1 - exp(-t/tau)). <code>y</code> is a state \
(no direct feedthrough); <code>y_dot[i]</code> depends on <code>u[i]</code> directly. Use it for the \
actuator or sensor dynamics the seeds' laws neglect, between two FMUs of a system. Not from a seed. The \
channels carry no unit (they pass whatever the connected variables are); tau is in seconds.</p>";

impl Model for Lag {
    /// The time constant `tau` [s], checked positive.
    type Config = f64;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "lag",
            name: "Tern first-order lag",
            description: "First-order lag y' = (u - y)/tau on 8 channels, exactly integrated: actuator or sensor \
                          dynamics between two FMUs.",
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 1e-3,
            documentation: DOC,
        }
    }

    fn variables() -> Vec<Variable> {
        table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<f64, ModelError> {
        s.positive(vr::TAU, "tau").map_err(ModelError::Error)
    }

    fn new(store: &Store) -> Self {
        Lag { y: store.get(var::Y0) }
    }

    fn initialize(&mut self, tau: &f64, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.y = s.get(var::Y0);
        self.outputs(tau, s, 0.0);
        Ok(())
    }

    fn step(&mut self, tau: &f64, s: &mut Store, _t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let decay = (-dt / tau).exp();
        for (y, u) in self.y.iter_mut().zip(s.get(var::U)) {
            *y = u + (*y - u) * decay;
        }
        Ok(())
    }

    fn outputs(&mut self, &tau: &f64, s: &mut Store, _t: f64) {
        let u = s.get(var::U);
        s.set(var::Y, self.y);
        s.set(var::Y_DOT, std::array::from_fn(|i| (u[i] - self.y[i]) / tau));
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.y);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        r.f64s_into(&mut self.y)
    }
}

#[cfg(test)]
mod tests;
