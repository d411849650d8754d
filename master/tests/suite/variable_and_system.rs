//! Variable step with rollback; system validation; typed connections and transformations.

use crate::common::*;
use tern_master::algorithm::{RunError, Simulation, SimulationConfig, Stepping, VariableStep};
use tern_master::mock::{Counter, Gain, IntDouble, Integrator, MassSpringDamper, MockFactory, Ramp, Trace};
use tern_master::observer::RecordFilter;
use tern_master::slave::Value;
use tern_master::system::{LinearTransformation, System, SystemError};
use tern_master::time::Ticks;

fn secs(s: f64) -> Ticks {
    Ticks::from_secs_f64("t", s).unwrap()
}

fn msd_feedback(save_state: bool, trace: Option<&Trace>) -> System {
    let mut s = System::new();
    let mut msd = MockFactory::new(MassSpringDamper {
        m: 1.0,
        c: 1.0,
        d: 0.4,
        x0: 1.0,
        v0: 0.0,
    });
    if !save_state {
        msd = msd.without_save_state();
    }
    if let Some(t) = trace {
        msd = msd.traced(t);
    }
    s.add_component("msd", msd.shared()).unwrap();
    s.add_component("ctrl", MockFactory::new(Gain { k: -3.0, b: 0.0 }).shared())
        .unwrap();
    s.connect("msd.x", "ctrl.u").unwrap();
    s.connect("ctrl.y", "msd.F").unwrap();
    s
}

fn msd_analytic(t: f64) -> f64 {
    let w = (4.0f64 - 0.04).sqrt();
    (-0.2 * t).exp() * ((w * t).cos() + 0.2 / w * (w * t).sin())
}

fn variable(stop: f64, output: f64, rel_tol: f64) -> SimulationConfig {
    let mut c = SimulationConfig::fixed_step(0.0, stop, 0.1).unwrap();
    c.stepping = Stepping::Variable(VariableStep {
        initial: secs(0.5),
        min: secs(1e-6),
        max: secs(0.5),
        abs_tol: 1e-9,
        rel_tol,
    });
    c.output_interval = Some(secs(output));
    c
}

fn max_error(obs: &tern_master::observer::MemoryObserver) -> f64 {
    obs.times
        .iter()
        .zip(obs.series("msd.x"))
        .map(|(t, x)| (x - msd_analytic(t.as_secs_f64())).abs())
        .fold(0.0, f64::max)
}

#[test]
fn variable_step_hits_every_output_point_and_the_stop_time_exactly() {
    let (obs, summary) = run(&msd_feedback(true, None), variable(2.0, 0.1, 1e-4));
    let expected: Vec<Ticks> = (0..=20).map(|i| Ticks(i * 100_000_000)).collect();
    assert_eq!(obs.times, expected);
    assert_eq!(summary.end, Ticks(2_000_000_000));
    assert!(summary.rejected_steps > 0, "a 0.5 s first step must be rejected");
    assert!(summary.step_range.0 < summary.step_range.1);

    // A stop time that is no multiple of anything.
    let (obs, _) = run(&msd_feedback(true, None), variable(1.2345, 0.5, 1e-4));
    let times: Vec<f64> = obs.times.iter().map(|t| t.as_secs_f64()).collect();
    assert_eq!(times, [0.0, 0.5, 1.0, 1.2345]);
}

#[test]
fn variable_step_error_control_tracks_the_tolerance() {
    let (loose, s_loose) = run(&msd_feedback(true, None), variable(2.0, 0.5, 1e-3));
    let (tight, s_tight) = run(&msd_feedback(true, None), variable(2.0, 0.5, 1e-6));
    let (e_loose, e_tight) = (max_error(&loose), max_error(&tight));
    // The estimate sees connected outputs only (here x, not v), so the global error is
    // larger than the tolerance, but it follows it.
    assert!(e_tight < 6e-3, "{e_tight}");
    assert!(e_tight < e_loose / 4.0, "{e_tight} vs {e_loose}");
    assert!(s_tight.steps > 3 * s_loose.steps);
    assert!(s_tight.rejected_steps < s_tight.steps / 4, "{s_tight:?}");
}

#[test]
fn variable_step_rolls_back_through_saved_states() {
    let trace = Trace::default();
    run(&msd_feedback(true, Some(&trace)), variable(0.5, 0.5, 1e-4));
    let calls = trace.lock().unwrap().clone();
    // Every attempt starts at the same point twice: once for the full step and once for the
    // first half step after the rollback. (The mock refuses a step from the wrong time, so a
    // missing restore would have failed the run.)
    assert_eq!(calls[0], "msd.do_step(0)");
    assert_eq!(calls[1], "msd.do_step(0)");
    let repeated = calls.windows(2).filter(|w| w[0] == w[1]).count();
    assert!(repeated >= 3, "{calls:?}");
}

#[test]
fn variable_step_refuses_a_slave_that_cannot_save_its_state() {
    let err = Simulation::new(&msd_feedback(false, None), variable(1.0, 0.1, 1e-4)).unwrap_err();
    assert!(matches!(&err, RunError::CannotSaveState { component } if component == "msd"));
    assert!(err.to_string().contains("'msd'"), "{err}");
    // A fixed step is fine without it.
    run(&msd_feedback(false, None), config(1.0, 0.1, GS));
}

#[test]
fn variable_step_that_cannot_meet_the_tolerance_fails_clearly() {
    let mut c = variable(1.0, 0.1, 0.0);
    if let Stepping::Variable(vs) = &mut c.stepping {
        vs.abs_tol = 1e-300;
        vs.min = secs(0.1);
        vs.initial = secs(0.1);
        vs.max = secs(0.1);
    }
    let (err, _) = run_err(&msd_feedback(true, None), c);
    match &err {
        RunError::StepTooSmall { time, variable, .. } => {
            assert_eq!(*time, Ticks(0));
            assert!(variable == "msd.x" || variable == "msd.v" || variable == "ctrl.y");
        }
        other => panic!("unexpected {other}"),
    }
}

#[test]
fn variable_step_with_multi_rate_or_threads_is_refused() {
    let mut s = msd_feedback(true, None);
    s.set_step_multiple("ctrl", 2).unwrap();
    let err = Simulation::new(&s, variable(1.0, 0.1, 1e-4)).unwrap_err();
    assert!(err.to_string().contains("multi-rate"), "{err}");
    let c = variable(1.0, 0.1, 1e-4).with_scheme(jacobi(2));
    let err = Simulation::new(&msd_feedback(true, None), c).unwrap_err();
    assert!(err.to_string().contains("one thread"), "{err}");
}

fn two_integrators() -> System {
    let mut s = System::new();
    s.add_component("a", MockFactory::new(Integrator { x0: 0.0 }).shared())
        .unwrap();
    s.add_component("b", MockFactory::new(Integrator { x0: 0.0 }).shared())
        .unwrap();
    s.add_component("n", MockFactory::new(IntDouble).shared()).unwrap();
    s
}

fn resolve_err(s: &System) -> String {
    s.resolve().unwrap_err().to_string()
}

#[test]
fn validation_errors_name_both_ends() {
    let mut s = two_integrators();
    s.connect("a.x", "b.nope").unwrap();
    let e = resolve_err(&s);
    assert!(e.contains("a.x -> b.nope") && e.contains("no variable 'nope'"), "{e}");

    let mut s = two_integrators();
    s.connect("zz.x", "b.u").unwrap();
    let e = resolve_err(&s);
    assert!(e.contains("zz.x -> b.u") && e.contains("no component 'zz'"), "{e}");

    let mut s = two_integrators();
    s.connect("a.x", "n.u").unwrap();
    let e = resolve_err(&s);
    assert!(
        e.contains("a.x -> n.u") && e.contains("Real") && e.contains("Integer"),
        "{e}"
    );

    let mut s = two_integrators();
    s.connect("a.u", "b.u").unwrap();
    let e = resolve_err(&s);
    assert!(e.contains("a.u -> b.u") && e.contains("source a.u is input"), "{e}");

    let mut s = two_integrators();
    s.connect("a.x", "b.x").unwrap();
    let e = resolve_err(&s);
    assert!(e.contains("destination b.x is output"), "{e}");

    let mut s = two_integrators();
    s.connect("a.x", "b.u").unwrap();
    s.connect("b.x", "b.u").unwrap();
    let e = s.resolve().unwrap_err();
    assert_eq!(
        e,
        SystemError::InputConnectedTwice {
            input: "b.u".into(),
            first: "a.x".into(),
            second: "b.x".into()
        }
    );
    assert_eq!(e.to_string(), "input b.u is connected twice: from a.x and from b.x");

    let mut s = two_integrators();
    s.add_component("c", MockFactory::new(Counter).shared()).unwrap();
    s.connect_with("c.n", "n.u", LinearTransformation::new(2.0, 0.0))
        .unwrap();
    assert!(resolve_err(&s).contains("needs Real"));

    let mut s = two_integrators();
    s.connect_with("a.x", "b.u", LinearTransformation::new(f64::NAN, 0.0))
        .unwrap();
    assert!(resolve_err(&s).contains("finite"));

    let mut s = two_integrators();
    assert!(s.connect("ax", "b.u").is_err());
    assert!(s.add_component("a", MockFactory::new(Counter).shared()).is_err());
    assert!(s.add_component("", MockFactory::new(Counter).shared()).is_err());
    // SSP allows dots in component names; connect_endpoints addresses them without parsing
    assert!(s.add_component("x.y", MockFactory::new(Counter).shared()).is_ok());
    assert!(s.set_step_multiple("a", 0).is_err());

    let mut s = two_integrators();
    s.set_start_value("a", "x0", Value::Integer(1)).unwrap();
    assert!(resolve_err(&s).contains("a.x0 is Real"));
    assert!(System::new().resolve().is_err());
}

#[test]
fn structured_variable_names_split_at_the_first_dot() {
    let e = tern_master::system::Endpoint::parse("quad.body.p[1]").unwrap();
    assert_eq!(e.component, "quad");
    assert_eq!(e.variable, "body.p[1]");
}

#[test]
fn integer_and_boolean_connections_pass_through_feedthrough() {
    for scheme in [GS, jacobi(2)] {
        let mut s = System::new();
        s.add_component("d", MockFactory::new(IntDouble).shared()).unwrap();
        s.add_component("c", MockFactory::new(Counter).shared()).unwrap();
        s.connect("c.n", "d.u").unwrap();
        let (obs, _) = run(&s, config(1.0, 0.1, scheme).with_record(RecordFilter::patterns(&["*"])));
        let n = obs.series("c.n");
        let y = obs.series("d.y");
        let odd = obs.series("c.odd");
        for k in 0..=10 {
            assert_eq!(n[k], k as f64);
            assert_eq!(y[k], 2.0 * k as f64, "{scheme:?}");
            assert_eq!(odd[k], (k % 2) as f64);
        }
    }
}

#[test]
fn linear_transformations_apply_factor_then_offset() {
    let mut s = System::new();
    s.add_component("src", MockFactory::new(Ramp { a: 2.0, b: 0.0 }).shared())
        .unwrap();
    s.add_component("g", MockFactory::new(Gain { k: 1.0, b: 0.0 }).shared())
        .unwrap();
    s.connect_with("src.y", "g.u", LinearTransformation::new(3.0, 1.0))
        .unwrap();
    let (obs, _) = run(&s, config(0.3, 0.1, GS));
    assert!(obs.series("g.y").iter().all(|&y| y == 7.0));
}
