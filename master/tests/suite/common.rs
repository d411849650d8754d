//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test module uses a part

use tern_master::algorithm::{Extrapolation, RunError, RunSummary, Scheme, Simulation, SimulationConfig};
use tern_master::mock::{Gain, Integrator, MassSpringDamper, MockFactory, Ramp};
use tern_master::observer::{MemoryObserver, RecordFilter};
use tern_master::system::{LinearTransformation, System};

/// `x'' = -x` as two integrators: `a.x` (x, x0 = 1) and `b.x` (v, v0 = 0), with `b.u = -a.x`
/// (a linear transformation) and `a.u = b.x`. Analytic: `a.x = cos t`, `b.x = -sin t`.
pub fn oscillator() -> System {
    let mut s = System::new();
    s.add_component("a", MockFactory::new(Integrator { x0: 1.0 }).shared())
        .unwrap();
    s.add_component("b", MockFactory::new(Integrator { x0: 0.0 }).shared())
        .unwrap();
    s.connect_with("a.x", "b.u", LinearTransformation::new(-1.0, 0.0))
        .unwrap();
    s.connect("b.x", "a.u").unwrap();
    s
}

/// Runs and returns the rows and summary.
pub fn run(system: &System, config: SimulationConfig) -> (MemoryObserver, RunSummary) {
    let sim = Simulation::new(system, config).expect("valid simulation");
    let mut obs = MemoryObserver::new();
    let summary = sim.run(&mut [&mut obs]).expect("run succeeds");
    (obs, summary)
}

/// Runs and returns the error and the rows written before it.
pub fn run_err(system: &System, config: SimulationConfig) -> (RunError, MemoryObserver) {
    let sim = Simulation::new(system, config).expect("valid simulation");
    let mut obs = MemoryObserver::new();
    let err = sim.run(&mut [&mut obs]).expect_err("run fails");
    (err, obs)
}

pub fn config(stop: f64, step: f64, scheme: Scheme) -> SimulationConfig {
    SimulationConfig::fixed_step(0.0, stop, step)
        .unwrap()
        .with_scheme(scheme)
}

pub fn config_all(stop: f64, step: f64, scheme: Scheme, e: Extrapolation) -> SimulationConfig {
    config(stop, step, scheme)
        .with_extrapolation(e)
        .with_record(RecordFilter::patterns(&["*"]))
}

/// Bit patterns of every recorded value and time.
pub fn bits(obs: &MemoryObserver) -> Vec<Vec<u64>> {
    obs.times
        .iter()
        .zip(&obs.rows)
        .map(|(t, r)| {
            std::iter::once(t.0 as u64)
                .chain(r.iter().map(|v| v.to_bits()))
                .collect()
        })
        .collect()
}

pub const GS: Scheme = Scheme::GaussSeidel;

pub fn jacobi(threads: usize) -> Scheme {
    Scheme::Jacobi { threads }
}

/// A wider system: two oscillators, a feedthrough chain, a loop and a slow component.
pub fn wide_system() -> System {
    let mut s = System::new();
    for (name, x0) in [("i1", 1.0), ("i2", 0.0), ("i3", 0.5), ("i4", -0.5)] {
        s.add_component(name, MockFactory::new(Integrator { x0 }).shared())
            .unwrap();
    }
    s.add_component(
        "msd",
        MockFactory::new(MassSpringDamper {
            m: 2.0,
            c: 3.0,
            d: 0.1,
            x0: 0.2,
            v0: 0.0,
        })
        .shared(),
    )
    .unwrap();
    for (name, k, b) in [
        ("g1", -1.0, 0.0),
        ("g2", 0.5, 0.1),
        ("g3", 2.0, 0.0),
        ("l1", 0.5, 1.0),
        ("l2", 0.25, 0.0),
    ] {
        s.add_component(name, MockFactory::new(Gain { k, b }).shared()).unwrap();
    }
    s.add_component("slow", MockFactory::new(Ramp { a: 0.0, b: 1.0 }).shared())
        .unwrap();
    s.set_step_multiple("slow", 3).unwrap();
    s.set_step_multiple("i4", 2).unwrap();
    // i1/i2 oscillator through g1.
    s.connect("i1.x", "g1.u").unwrap();
    s.connect("g1.y", "i2.u").unwrap();
    s.connect("i2.x", "i1.u").unwrap();
    // chain i3 -> g2 -> g3 -> msd
    s.connect("i3.x", "g2.u").unwrap();
    s.connect("g2.y", "g3.u").unwrap();
    s.connect("g3.y", "msd.F").unwrap();
    s.connect("msd.x", "i3.u").unwrap();
    // loop l1 <-> l2, fed into i4
    s.connect("l1.y", "l2.u").unwrap();
    s.connect("l2.y", "l1.u").unwrap();
    s.connect("l2.y", "i4.u").unwrap();
    s
}
