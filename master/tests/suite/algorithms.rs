//! Fixed-step algorithms against mock slaves: convergence, ordering, Jacobi threads,
//! feedthrough chains, extrapolation, multi-rate, stop time.

use crate::common::*;
use tern_master::algorithm::{Extrapolation, Simulation, SimulationConfig};
use tern_master::mock::{Gain, Integrator, MassSpringDamper, MockFactory, Ramp, Trace};
use tern_master::observer::RecordFilter;
use tern_master::system::System;
use tern_master::time::Ticks;

fn oscillator_error(step: f64, scheme: tern_master::algorithm::Scheme) -> (f64, Vec<f64>) {
    let (obs, _) = run(&oscillator(), config(1.0, step, scheme));
    let x = obs.series("a.x");
    let err = (obs.last("a.x") - 1.0f64.cos()).abs() + (obs.last("b.x") + 1.0f64.sin()).abs();
    (err, x)
}

#[test]
fn gauss_seidel_and_jacobi_converge_to_the_analytic_solution_with_order_one() {
    for scheme in [GS, jacobi(1)] {
        let errors: Vec<f64> = [0.01, 0.005, 0.0025]
            .iter()
            .map(|&h| oscillator_error(h, scheme).0)
            .collect();
        assert!(errors[0] < 0.02, "{scheme:?}: {errors:?}");
        for w in errors.windows(2) {
            let ratio = w[0] / w[1];
            assert!(
                (1.7..2.3).contains(&ratio),
                "{scheme:?}: halving the step should halve the error: {errors:?}"
            );
        }
    }
}

#[test]
fn gauss_seidel_and_jacobi_approach_each_other() {
    let mut gaps = Vec::new();
    for h in [0.01, 0.005, 0.0025] {
        let (_, gs) = oscillator_error(h, GS);
        let (_, jc) = oscillator_error(h, jacobi(2));
        assert_eq!(gs.len(), jc.len());
        let gap = gs.iter().zip(&jc).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        gaps.push(gap);
    }
    assert!(gaps[0] > 0.0, "the schemes differ at a finite step");
    assert!(gaps[1] < 0.6 * gaps[0] && gaps[2] < 0.6 * gaps[1], "{gaps:?}");
}

/// `m x'' + d x' + c x = F`, `F = -kp x` from a controller with direct feedthrough.
fn msd_system(controller_first: bool) -> System {
    let mut s = System::new();
    let msd = MockFactory::new(MassSpringDamper {
        m: 1.0,
        c: 1.0,
        d: 0.4,
        x0: 1.0,
        v0: 0.0,
    })
    .shared();
    let ctrl = MockFactory::new(Gain { k: -3.0, b: 0.0 }).shared();
    if controller_first {
        s.add_component("ctrl", ctrl).unwrap();
        s.add_component("msd", msd).unwrap();
    } else {
        s.add_component("msd", msd).unwrap();
        s.add_component("ctrl", ctrl).unwrap();
    }
    s.connect("msd.x", "ctrl.u").unwrap();
    s.connect("ctrl.y", "msd.F").unwrap();
    s
}

fn msd_analytic(t: f64) -> f64 {
    // x'' + 0.4 x' + 4 x = 0, x(0) = 1, x'(0) = 0.
    let w = (4.0f64 - 0.04).sqrt();
    (-0.2 * t).exp() * ((w * t).cos() + 0.2 / w * (w * t).sin())
}

#[test]
fn mass_spring_damper_with_feedback_converges_with_order_one() {
    for scheme in [GS, jacobi(2)] {
        let errors: Vec<f64> = [0.02, 0.01, 0.005]
            .iter()
            .map(|&h| {
                let (obs, _) = run(&msd_system(true), config(2.0, h, scheme));
                obs.times
                    .iter()
                    .zip(obs.series("msd.x"))
                    .map(|(t, x)| (x - msd_analytic(t.as_secs_f64())).abs())
                    .fold(0.0, f64::max)
            })
            .collect();
        assert!(errors[0] < 0.05, "{scheme:?} {errors:?}");
        for w in errors.windows(2) {
            let ratio = w[0] / w[1];
            assert!((1.6..2.4).contains(&ratio), "{scheme:?} {errors:?}");
        }
    }
}

#[test]
fn ordering_picks_the_component_without_feedthrough_first() {
    let sim = Simulation::new(&msd_system(true), config(1.0, 0.1, GS)).unwrap();
    assert_eq!(sim.component_order(), ["msd", "ctrl"]);
    assert!(sim.algebraic_loops().is_empty());

    // The calls follow the order.
    let trace = Trace::default();
    let mut s = System::new();
    s.add_component(
        "ctrl",
        MockFactory::new(Gain { k: -3.0, b: 0.0 }).traced(&trace).shared(),
    )
    .unwrap();
    s.add_component(
        "plant",
        MockFactory::new(Integrator { x0: 1.0 }).traced(&trace).shared(),
    )
    .unwrap();
    s.connect("plant.x", "ctrl.u").unwrap();
    s.connect("ctrl.y", "plant.u").unwrap();
    run(&s, config(0.2, 0.1, GS));
    let calls = trace.lock().unwrap().clone();
    assert_eq!(
        calls,
        [
            "plant.do_step(0)",
            "ctrl.do_step(0)",
            "plant.do_step(0.1)",
            "ctrl.do_step(0.1)"
        ]
    );
}

#[test]
fn declaration_order_does_not_change_gauss_seidel_results() {
    let (a, _) = run(&msd_system(true), config(1.0, 0.01, GS));
    let (b, _) = run(&msd_system(false), config(1.0, 0.01, GS));
    assert_eq!(a.series("msd.x"), b.series("msd.x"));
}

#[test]
fn jacobi_is_bit_identical_for_any_thread_count() {
    for e in [Extrapolation::Constant, Extrapolation::Linear] {
        let reference = bits(&run(&wide_system(), config_all(1.0, 0.01, jacobi(1), e)).0);
        assert_eq!(reference.len(), 101);
        for threads in [2, 3, 4, 64] {
            let other = bits(&run(&wide_system(), config_all(1.0, 0.01, jacobi(threads), e)).0);
            assert!(reference == other, "{threads} threads differ from 1 thread ({e:?})");
        }
    }
}

#[test]
fn threaded_jacobi_can_run_twice_and_matches_itself() {
    let sim = Simulation::new(&wide_system(), config(0.5, 0.01, jacobi(3))).unwrap();
    let mut a = tern_master::observer::MemoryObserver::new();
    let mut b = tern_master::observer::MemoryObserver::new();
    sim.run(&mut [&mut a]).unwrap();
    sim.run(&mut [&mut b]).unwrap();
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn feedthrough_chains_are_consistent_at_every_row() {
    // ramp -> g1 -> g2 -> g3: after the exchange every output equals the chain applied to the
    // ramp's value at that very time, for both schemes and across threads.
    let mut s = System::new();
    s.add_component("src", MockFactory::new(Ramp { a: 1.0, b: 2.0 }).shared())
        .unwrap();
    // Declared in reverse to make sure the order comes from the graph.
    for (name, k) in [("g3", 3.0), ("g2", -2.0), ("g1", 0.5)] {
        s.add_component(name, MockFactory::new(Gain { k, b: 1.0 }).shared())
            .unwrap();
    }
    s.connect("src.y", "g1.u").unwrap();
    s.connect("g1.y", "g2.u").unwrap();
    s.connect("g2.y", "g3.u").unwrap();
    for scheme in [GS, jacobi(1), jacobi(2), jacobi(4)] {
        let sim = Simulation::new(&s, config(1.0, 0.1, scheme)).unwrap();
        // src before g1 before g2 (each feeds an input that a connected output passes on);
        // g3's output feeds nothing, so g3 is free (declaration order puts it early).
        let order = sim.component_order();
        let pos = |n: &str| order.iter().position(|c| *c == n).unwrap();
        assert!(pos("src") < pos("g1") && pos("g1") < pos("g2"), "{order:?}");
        let mut obs = tern_master::observer::MemoryObserver::new();
        sim.run(&mut [&mut obs]).unwrap();
        for (i, t) in obs.times.iter().enumerate() {
            let y0 = 1.0 + 2.0 * t.as_secs_f64();
            let y1 = 0.5 * y0 + 1.0;
            let y2 = -2.0 * y1 + 1.0;
            let y3 = 3.0 * y2 + 1.0;
            let row = &obs.rows[i];
            // The ramp evaluates its own float time t + h: equal to 1e-12, not bitwise.
            assert!((row[obs.column("src.y").unwrap()] - y0).abs() < 1e-12, "{scheme:?}");
            assert!(
                (row[obs.column("g3.y").unwrap()] - y3).abs() < 1e-11,
                "{scheme:?} at {t}"
            );
        }
    }
}

/// `slow` ramp `y = t` (step multiple 4) integrated by a fast integrator.
fn ramp_into_integrator(multiple: u32, interpolating: bool) -> System {
    let mut s = System::new();
    let int = MockFactory::new(Integrator { x0: 0.0 });
    let int = if interpolating {
        int
    } else {
        int.without_interpolation()
    };
    s.add_component("int", int.shared()).unwrap();
    s.add_component("slow", MockFactory::new(Ramp { a: 0.0, b: 1.0 }).shared())
        .unwrap();
    s.set_step_multiple("slow", multiple).unwrap();
    s.connect("slow.y", "int.u").unwrap();
    s
}

#[test]
fn multi_rate_holds_or_extrapolates_the_slow_component() {
    let h = 0.01;
    let n = 100;
    for scheme in [jacobi(1), jacobi(2)] {
        // Order 0: the integrator sees the ramp's last communication point, every 4 steps.
        let (obs, summary) = run(
            &ramp_into_integrator(4, false),
            config(1.0, h, scheme).with_extrapolation(Extrapolation::Constant),
        );
        let expected: f64 = (0..n).map(|k| h * ((k / 4 * 4) as f64 * h)).sum();
        assert!((obs.last("int.x") - expected).abs() < 1e-12, "{scheme:?}");
        let steps: Vec<u64> = summary.components.iter().map(|c| c.steps).collect();
        assert_eq!(steps, [100, 25]);
        // The slow component's output is sampled and held between its points.
        let y = obs.series("slow.y");
        assert_eq!(y[1], 0.0);
        assert_eq!(y[3], 0.0);
        assert_eq!(y[4], 0.04);
        assert_eq!(y[5], 0.04);

        // Order 1: exact for a ramp once two points are known (from t = 0.04 on).
        let (obs, _) = run(
            &ramp_into_integrator(4, false),
            config(1.0, h, scheme).with_extrapolation(Extrapolation::Linear),
        );
        let expected: f64 = (0..n).map(|k| if k < 4 { 0.0 } else { h * (k as f64 * h) }).sum();
        assert!(
            (obs.last("int.x") - expected).abs() < 1e-12,
            "{scheme:?}: {} vs {expected}",
            obs.last("int.x")
        );
    }
}

#[test]
fn linear_extrapolation_passes_input_derivatives_to_interpolating_slaves() {
    let h = 0.01;
    // Order 0: left Riemann sum of u = t.
    let (obs, _) = run(
        &ramp_into_integrator(1, true),
        config(1.0, h, jacobi(1)).with_extrapolation(Extrapolation::Constant),
    );
    assert!((obs.last("int.x") - (0.5 - h / 2.0)).abs() < 1e-12);
    // Order 1: exact, except for the first step where no slope is known yet.
    let (obs, _) = run(
        &ramp_into_integrator(1, true),
        config(1.0, h, jacobi(1)).with_extrapolation(Extrapolation::Linear),
    );
    assert!(
        (obs.last("int.x") - (0.5 - h * h / 2.0)).abs() < 1e-12,
        "{}",
        obs.last("int.x")
    );
}

#[test]
fn gauss_seidel_multi_rate_ends_at_stop_with_a_partial_slow_step() {
    // 10 base steps, slow multiple 3: slow steps at 0, 3, 6, 9 (the last one shortened to 1).
    let trace = Trace::default();
    let mut s = System::new();
    s.add_component("int", MockFactory::new(Integrator { x0: 0.0 }).shared())
        .unwrap();
    s.add_component(
        "slow",
        MockFactory::new(Ramp { a: 1.0, b: 0.0 }).traced(&trace).shared(),
    )
    .unwrap();
    s.set_step_multiple("slow", 3).unwrap();
    s.connect("slow.y", "int.u").unwrap();
    let (obs, summary) = run(&s, config(1.0, 0.1, GS));
    assert_eq!(obs.times.last(), Some(&Ticks(1_000_000_000)));
    assert_eq!(obs.times.len(), 11);
    assert_eq!(
        trace.lock().unwrap().clone(),
        [
            "slow.do_step(0)",
            "slow.do_step(0.3)",
            "slow.do_step(0.6)",
            "slow.do_step(0.9)"
        ]
    );
    assert_eq!(summary.components[1].steps, 4);
    assert!((obs.last("int.x") - 1.0).abs() < 1e-12);
}

#[test]
fn stop_time_not_a_multiple_of_the_step_shortens_the_last_step() {
    let mut s = System::new();
    s.add_component("one", MockFactory::new(Ramp { a: 1.0, b: 0.0 }).shared())
        .unwrap();
    s.add_component("int", MockFactory::new(Integrator { x0: 0.0 }).shared())
        .unwrap();
    s.connect("one.y", "int.u").unwrap();
    let (obs, summary) = run(&s, config(1.0, 0.3, GS));
    let times: Vec<f64> = obs.times.iter().map(|t| t.as_secs_f64()).collect();
    assert_eq!(times, [0.0, 0.3, 0.6, 0.9, 1.0]);
    assert_eq!(summary.end, Ticks(1_000_000_000));
    assert_eq!(summary.steps, 4);
    assert_eq!(summary.step_range.0, Ticks(100_000_000));
    assert!((obs.last("int.x") - 1.0).abs() < 1e-15);
}

#[test]
fn a_hundred_thousand_steps_of_a_tenth_end_exactly_at_stop() {
    let mut s = System::new();
    s.add_component("int", MockFactory::new(Integrator { x0: 0.0 }).shared())
        .unwrap();
    let mut c = config(10_000.0, 0.1, GS);
    c.output_interval = Some(Ticks::from_secs_f64("output", 1000.0).unwrap());
    let (obs, summary) = run(&s, c);
    assert_eq!(summary.steps, 100_000);
    assert_eq!(obs.times.len(), 11);
    assert_eq!(obs.times.last().unwrap().as_secs_f64(), 10_000.0);
}

#[test]
fn output_interval_selects_rows_and_must_be_a_multiple_of_the_step() {
    let mut c = config(1.0, 0.01, GS);
    c.output_interval = Some(Ticks::from_secs_f64("output", 0.05).unwrap());
    let (obs, summary) = run(&oscillator(), c);
    assert_eq!(obs.times.len(), 21);
    assert_eq!(summary.rows, 21);
    assert_eq!(obs.times[1].as_secs_f64(), 0.05);
    // The values are those of the full run at the same times.
    let (all, _) = run(&oscillator(), config(1.0, 0.01, GS));
    assert_eq!(obs.series("a.x")[4], all.series("a.x")[20]);

    let mut c = config(1.0, 0.01, GS);
    c.output_interval = Some(Ticks::from_secs_f64("output", 0.015).unwrap());
    let err = Simulation::new(&oscillator(), c).unwrap_err();
    assert!(err.to_string().contains("multiple"), "{err}");
}

#[test]
fn record_filter_selects_columns_in_component_order() {
    let sim = Simulation::new(
        &msd_system(true),
        config(1.0, 0.1, GS).with_record(RecordFilter::patterns(&["msd.*", "*.y"])),
    )
    .unwrap();
    let names: Vec<&str> = sim.columns().iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "ctrl.y", "msd.F", "msd.x", "msd.v", "msd.m", "msd.c", "msd.d", "msd.x0", "msd.v0"
        ]
    );
    let sim = Simulation::new(&msd_system(true), config(1.0, 0.1, GS)).unwrap();
    let names: Vec<&str> = sim.columns().iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["ctrl.y", "msd.x", "msd.v"]);
    assert_eq!(sim.columns()[1].unit.as_deref(), Some("m"));
}

#[test]
fn the_first_row_is_after_initialization_and_the_last_at_stop() {
    let (obs, _) = run(&msd_system(true), config(0.5, 0.1, GS));
    assert_eq!(obs.times.first(), Some(&Ticks(0)));
    // After the initial exchange, the controller output is consistent with x0 = 1.
    assert_eq!(obs.rows[0][obs.column("ctrl.y").unwrap()], -3.0);
    assert_eq!(obs.times.last(), Some(&Ticks(500_000_000)));
    assert_eq!(obs.finished, Some(None));
}

#[test]
fn start_values_are_applied_before_initialization() {
    let mut s = System::new();
    s.add_component("int", MockFactory::new(Integrator { x0: 0.0 }).shared())
        .unwrap();
    s.add_component("g", MockFactory::new(Gain { k: 1.0, b: 0.0 }).shared())
        .unwrap();
    s.connect("int.x", "g.u").unwrap();
    s.set_start_value("int", "x0", tern_master::slave::Value::Real(5.0))
        .unwrap();
    s.set_start_value("g", "k", tern_master::slave::Value::Real(-2.0))
        .unwrap();
    let (obs, _) = run(&s, config(0.1, 0.1, GS));
    assert_eq!(obs.rows[0], [5.0, -10.0]);
}

#[test]
fn simulation_config_rejects_bad_settings() {
    let s = oscillator();
    let bad = |f: &dyn Fn(&mut SimulationConfig)| {
        let mut c = config(1.0, 0.1, GS);
        f(&mut c);
        Simulation::new(&s, c).unwrap_err().to_string()
    };
    assert!(bad(&|c| c.scheme = jacobi(0)).contains("thread"));
    assert!(bad(&|c| c.loop_solver.max_iterations = 0).contains("max_iterations"));
    assert!(bad(&|c| c.loop_solver.relaxation = 0.0).contains("relaxation"));
    assert!(bad(&|c| c.loop_solver.abs_tol = f64::NAN).contains("abs_tol"));
    assert!(bad(&|c| c.stop = Ticks(0)).contains("stop time"));
    assert!(SimulationConfig::fixed_step(0.0, 1.0, 1.0 / 3.0).is_err());
    assert!(SimulationConfig::fixed_step(0.0, 1.0, -0.1).is_err());
}
