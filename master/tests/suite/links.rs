//! Communication links in the exchange: delay, sampling, loss, switching and status, for every
//! algorithm and thread count; delayed links break algebraic loops; the delayed feedback
//! x' = -x(t - tau) against its stability bound tau < pi/2.

use crate::common::*;
use tern_master::algorithm::{RunError, Simulation};
use tern_master::link::LinkSpec;
use tern_master::mock::{Gain, Integrator, MockFactory, Pair, Ramp};
use tern_master::observer::RecordFilter;
use tern_master::system::System;

fn ramp_to_pair(spec: LinkSpec) -> System {
    let mut s = System::new();
    s.add_component("src", MockFactory::new(Ramp { a: 5.0, b: 1.0 }).shared())
        .unwrap();
    s.add_component("rx", MockFactory::new(Pair).shared()).unwrap();
    s.connect_linked("src.y", "rx.u", spec).unwrap();
    s
}

fn all(stop: f64, step: f64, scheme: tern_master::algorithm::Scheme) -> tern_master::SimulationConfig {
    config(stop, step, scheme).with_record(RecordFilter::patterns(&["*"]))
}

#[test]
fn delay_is_exact_for_every_algorithm_and_thread_count() {
    let s = ramp_to_pair(LinkSpec {
        delay: 0.3,
        ..Default::default()
    });
    let (reference, _) = run(&s, all(3.0, 0.1, GS));
    let y = reference.series("rx.y");
    for (k, &v) in y.iter().enumerate() {
        let t = k as f64 * 0.1;
        let expect = if k < 3 { 5.0 } else { 5.0 + (t - 0.3) };
        assert!((v - expect).abs() < 1e-12, "t = {t}: {v} vs {expect}");
    }
    for threads in [1, 2, 3] {
        let (obs, _) = run(&s, all(3.0, 0.1, jacobi(threads)));
        assert_eq!(bits(&obs), bits(&reference), "Jacobi {threads} threads");
    }
}

#[test]
fn loss_sampling_switching_and_status_are_identical_for_any_thread_count() {
    let spec = LinkSpec {
        delay: 0.2,
        period: Some(0.3),
        loss: 0.3,
        seed: 11,
        status: Some("v".into()),
        switches: vec![(2.0, false), (4.0, true)],
        origin: String::new(),
    };
    let mut s = ramp_to_pair(spec.clone());
    // A second, independent link to check that links do not share their loss process.
    s.add_component("rx2", MockFactory::new(Pair).shared()).unwrap();
    s.connect_linked("src.y", "rx2.u", spec).unwrap();
    let (one, _) = run(&s, all(10.0, 0.1, jacobi(1)));
    for threads in [2, 3, 4] {
        let (obs, _) = run(&s, all(10.0, 0.1, jacobi(threads)));
        assert_eq!(bits(&obs), bits(&one), "{threads} threads");
    }
    let (gs, _) = run(&s, all(10.0, 0.1, GS));
    assert_eq!(bits(&gs), bits(&one), "Gauss-Seidel: links deliver in the exchange");

    let y = one.series("rx.y");
    let z = one.series("rx.z");
    let mut changes = 0;
    for k in 0..y.len() {
        let t = k as f64 * 0.1;
        let on = !(20..40).contains(&k);
        assert_eq!(z[k], if on { 1.0 } else { 0.0 }, "status at t = {t}");
        // Every delivered value is a sample y(0.3 j) = 5 + 0.3 j sent 0.2 s or more earlier.
        let j = (y[k] - 5.0) / 0.3;
        assert!((j - j.round()).abs() < 1e-9, "t = {t}: {} is not a sample", y[k]);
        assert!(y[k] - 5.0 <= t - 0.2 + 1e-9 || k < 2, "t = {t}: {}", y[k]);
        if k > 0 && y[k] != y[k - 1] {
            changes += 1;
            assert!(on, "no delivery while off (t = {t})");
            // Deliveries happen at 0.3 j + 0.2.
            let m = ((t - 0.2) / 0.3 * 1e6).round() / 1e6;
            assert_eq!(m, m.round(), "delivery at t = {t}");
        }
        if !on {
            assert_eq!(y[k], y[19], "hold while off");
        }
    }
    assert!(changes > 10, "{changes}");
    assert_ne!(one.series("rx2.y"), y, "two links, two loss processes");
}

#[test]
fn a_delayed_link_breaks_an_algebraic_loop() {
    let build = |delay: f64| {
        let mut s = System::new();
        s.add_component("a", MockFactory::new(Gain { k: 0.5, b: 1.0 }).shared())
            .unwrap();
        s.add_component("b", MockFactory::new(Gain { k: 0.5, b: 0.0 }).shared())
            .unwrap();
        s.connect_linked(
            "a.y",
            "b.u",
            LinkSpec {
                delay,
                ..Default::default()
            },
        )
        .unwrap();
        s.connect("b.y", "a.u").unwrap();
        s
    };
    let sim = Simulation::new(&build(0.0), all(1.0, 0.1, GS)).unwrap();
    assert_eq!(sim.algebraic_loops().len(), 1, "no delay: still a loop");
    let sim = Simulation::new(&build(0.1), all(1.0, 0.1, GS)).unwrap();
    assert!(sim.algebraic_loops().is_empty());
    // y_a(t) = 1 + 0.25 y_a(t - 0.1): the fixed point 4/3 is approached geometrically.
    let (obs, _) = run(&build(0.1), all(3.0, 0.1, jacobi(2)));
    assert!((obs.last("a.y") - 4.0 / 3.0).abs() < 1e-12, "{}", obs.last("a.y"));
}

/// x' = -k x(t - tau) is asymptotically stable iff k tau < pi/2 (the root s = i w, w = k,
/// crosses at k tau = pi/2). With k = 1, tau = 1.4 decays, tau = 1.8 grows.
#[test]
fn delayed_feedback_loses_stability_beyond_pi_over_two() {
    let peak_ratio = |tau: f64| {
        let mut s = System::new();
        s.add_component("int", MockFactory::new(Integrator { x0: 1.0 }).shared())
            .unwrap();
        s.add_component("neg", MockFactory::new(Gain { k: -1.0, b: 0.0 }).shared())
            .unwrap();
        s.connect_linked(
            "int.x",
            "neg.u",
            LinkSpec {
                delay: tau,
                ..Default::default()
            },
        )
        .unwrap();
        s.connect("neg.y", "int.u").unwrap();
        let (obs, _) = run(&s, all(80.0, 0.01, jacobi(1)));
        let x = obs.series("int.x");
        let early = x[1000..3000].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let late = x[6000..8000].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        late / early
    };
    let stable = peak_ratio(1.4);
    let unstable = peak_ratio(1.8);
    assert!(stable < 0.5, "tau = 1.4 < pi/2 decays: {stable}");
    assert!(unstable > 2.0, "tau = 1.8 > pi/2 grows: {unstable}");
}

#[test]
fn unusable_links_are_errors_naming_the_connection() {
    let s = ramp_to_pair(LinkSpec {
        delay: 0.25,
        origin: "fleet.ssd:7".into(),
        ..Default::default()
    });
    let e = Simulation::new(&s, all(1.0, 0.1, GS)).unwrap_err().to_string();
    assert!(
        e.contains("fleet.ssd:7: connection src.y -> rx.u: link: delay = 0.25 s is not a whole number"),
        "{e}"
    );
    let s = ramp_to_pair(LinkSpec {
        status: Some("y".into()),
        ..Default::default()
    });
    let e = Simulation::new(&s, all(1.0, 0.1, GS)).unwrap_err().to_string();
    assert!(e.contains("status target rx.y must be a Real input"), "{e}");
    let mut s = ramp_to_pair(LinkSpec {
        status: Some("v".into()),
        ..Default::default()
    });
    s.connect("src.y", "rx.v").unwrap();
    let e = Simulation::new(&s, all(1.0, 0.1, GS)).unwrap_err().to_string();
    assert!(e.contains("connected twice") || e.contains("already fed"), "{e}");
    let vs = tern_master::algorithm::VariableStep {
        initial: tern_master::Ticks(100_000_000),
        min: tern_master::Ticks(1_000_000),
        max: tern_master::Ticks(100_000_000),
        abs_tol: 1e-6,
        rel_tol: 1e-6,
    };
    let cfg = tern_master::SimulationConfig::variable_step(0.0, 1.0, vs).unwrap();
    let e = Simulation::new(&ramp_to_pair(LinkSpec::default()), cfg).unwrap_err();
    assert!(matches!(e, RunError::Config(_)), "{e}");
    assert!(e.to_string().contains("links need a fixed step"), "{e}");
}
