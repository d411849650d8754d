//! Algebraic loops, initialization fixed point, failing slaves, CSV on disk.

use crate::common::*;
use tern_master::algorithm::{RunError, Simulation};
use tern_master::mock::{Gain, Integrator, MockFactory, MockModel, Vars};
use tern_master::observer::{MemoryObserver, Observer};
use tern_master::results::CsvWriter;
use tern_master::slave::{
    Call, Causality, Dependencies, FailureStatus, SlaveDescription, VariableDescription, VariableType,
};
use tern_master::system::System;
use tern_master::time::Ticks;

/// `g1.y = k1 g1.u + 1`, `g2.y = k2 g2.u`, `g1.y -> g2.u`, `g2.y -> g1.u`.
fn gain_loop(k1: f64, k2: f64) -> System {
    let mut s = System::new();
    s.add_component("g1", MockFactory::new(Gain { k: k1, b: 1.0 }).shared())
        .unwrap();
    s.add_component("g2", MockFactory::new(Gain { k: k2, b: 0.0 }).shared())
        .unwrap();
    s.connect("g1.y", "g2.u").unwrap();
    s.connect("g2.y", "g1.u").unwrap();
    s
}

#[test]
fn algebraic_loop_is_detected_and_named() {
    let sim = Simulation::new(&gain_loop(0.5, 0.5), config(1.0, 0.1, GS)).unwrap();
    let loops = sim.algebraic_loops();
    assert_eq!(loops.len(), 1);
    assert_eq!(loops[0].description, "g1.y -> g2.u -> g2.y -> g1.u -> g1.y");
    assert_eq!(loops[0].variables, ["g1.y", "g2.u", "g2.y", "g1.u"]);
}

#[test]
fn algebraic_loop_with_a_known_fixed_point_is_solved_to_tolerance() {
    // y1 = 0.5 y2 + 1, y2 = 0.5 y1  =>  y1 = 4/3, y2 = 2/3.
    for scheme in [GS, jacobi(1), jacobi(2)] {
        let (obs, summary) = run(&gain_loop(0.5, 0.5), config(1.0, 0.1, scheme));
        assert_eq!(summary.loops.len(), 1);
        assert!(summary.max_loop_iterations > 1);
        for row in 0..obs.rows.len() {
            let y1 = obs.series("g1.y")[row];
            let y2 = obs.series("g2.y")[row];
            assert!((y1 - 4.0 / 3.0).abs() < 1e-8, "{scheme:?}: y1 = {y1}");
            assert!((y2 - 2.0 / 3.0).abs() < 1e-8, "{scheme:?}: y2 = {y2}");
        }
    }
}

#[test]
fn tighter_tolerance_gives_a_more_accurate_loop_solution() {
    let mut c = config(0.1, 0.1, GS);
    c.loop_solver.abs_tol = 1e-3;
    c.loop_solver.rel_tol = 0.0;
    let (loose, _) = run(&gain_loop(0.5, 0.5), c.clone());
    c.loop_solver.abs_tol = 1e-14;
    let (tight, _) = run(&gain_loop(0.5, 0.5), c);
    let e_loose = (loose.last("g1.y") - 4.0 / 3.0).abs();
    let e_tight = (tight.last("g1.y") - 4.0 / 3.0).abs();
    assert!(e_loose < 1e-2 && e_loose > 1e-6, "{e_loose}");
    assert!(e_tight < 1e-13, "{e_tight}");
}

#[test]
fn non_converging_loop_fails_naming_the_loop_and_the_residual() {
    for scheme in [GS, jacobi(2)] {
        let (err, obs) = run_err(&gain_loop(2.0, 2.0), config(1.0, 0.1, scheme));
        match &err {
            RunError::LoopNotConverged {
                description,
                time,
                iterations,
                change,
                ..
            } => {
                assert_eq!(description, "g1.y -> g2.u -> g2.y -> g1.u -> g1.y");
                assert_eq!(*time, Ticks(0));
                assert_eq!(*iterations, 100);
                assert!(*change > 1.0);
            }
            other => panic!("unexpected error {other}"),
        }
        let message = err.to_string();
        assert!(message.contains("g1.y -> g2.u"), "{message}");
        assert!(message.contains("did not converge"), "{message}");
        assert!(obs.rows.is_empty(), "no row before the failing initialization");
        assert!(matches!(obs.finished, Some(Some(_))));
    }
}

#[test]
fn relaxation_makes_an_oscillating_loop_converge() {
    // y1 = 2 y2 + 1, y2 = -2 y1: plain iteration diverges (eigenvalues +-2i); with w = 0.2 the
    // iteration matrix has spectral radius sqrt(0.8). Fixed point y1 = 0.2, y2 = -0.4.
    let mut c = config(0.2, 0.1, GS);
    assert!(
        Simulation::new(&gain_loop(2.0, -2.0), c.clone())
            .unwrap()
            .run(&mut [])
            .is_err()
    );
    c.loop_solver.relaxation = 0.2;
    c.loop_solver.max_iterations = 500;
    let (obs, _) = run(&gain_loop(2.0, -2.0), c);
    assert!((obs.last("g1.y") - 0.2).abs() < 1e-8);
    assert!((obs.last("g2.y") + 0.4).abs() < 1e-8);
}

#[test]
fn a_loop_between_dynamic_components_is_solved_at_every_step() {
    // Integrator with feedback through a loop: int.x -> g1 -> (g1 <-> g2 loop) ... -> int.u.
    // g1.y = 0.5 (g2.y + int.x)?  Use a sum-free form: g1.u fed by g2, int fed by g1.
    let mut s = gain_loop(0.5, 0.5);
    s.add_component("int", MockFactory::new(Integrator { x0: 0.0 }).shared())
        .unwrap();
    s.connect("g1.y", "int.u").unwrap();
    let (obs, _) = run(&s, config(1.0, 0.1, GS));
    assert!((obs.last("int.x") - 4.0 / 3.0).abs() < 1e-7);
}

/// An output that changes every time it is read: the initialization can never settle.
struct Restless;

impl MockModel for Restless {
    fn description(&self) -> SlaveDescription {
        SlaveDescription {
            model_name: "Restless".into(),
            variables: vec![VariableDescription::new("y", VariableType::Real, 0, Causality::Output)],
            can_save_state: true,
            can_interpolate_inputs: false,
            output_dependencies: vec![(0, Dependencies::Only(vec![]))],
        }
    }
    fn start(&self) -> Vars {
        Vars {
            r: vec![0.0],
            ..Vars::default()
        }
    }
    fn outputs(&self, v: &mut Vars, _t: f64) {
        v.r[0] += 1.0;
    }
    fn step(&self, _v: &mut Vars, _t: f64, _h: f64) {}
}

#[test]
fn initialization_that_never_settles_is_an_error() {
    let mut s = System::new();
    s.add_component("r", MockFactory::new(Restless).shared()).unwrap();
    s.add_component("g", MockFactory::new(Gain { k: 1.0, b: 0.0 }).shared())
        .unwrap();
    s.connect("r.y", "g.u").unwrap();
    let (err, _) = run_err(&s, config(1.0, 0.1, GS));
    match &err {
        RunError::InitializationNotConverged { variable, .. } => assert_eq!(variable, "r.y"),
        other => panic!("unexpected {other}"),
    }
}

fn temp_path(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("tern-master-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// An integrator that fails at t = 0.5, fed by a gain.
fn failing_system(status: FailureStatus) -> System {
    let mut s = System::new();
    s.add_component(
        "plant",
        MockFactory::new(Integrator { x0: 1.0 }).fail_at(0.5, status).shared(),
    )
    .unwrap();
    s.add_component("ctrl", MockFactory::new(Gain { k: -1.0, b: 0.0 }).shared())
        .unwrap();
    s.connect("plant.x", "ctrl.u").unwrap();
    s.connect("ctrl.y", "plant.u").unwrap();
    s
}

#[test]
fn failing_slave_stops_the_run_and_the_csv_keeps_every_row_before() {
    for (i, scheme) in [GS, jacobi(1), jacobi(2)].into_iter().enumerate() {
        for status in [FailureStatus::Discard, FailureStatus::Error, FailureStatus::Fatal] {
            let path = temp_path(&format!("fail-{i}-{status}.csv"));
            let sim = Simulation::new(&failing_system(status), config(1.0, 0.1, scheme)).unwrap();
            let mut csv = CsvWriter::create(&path).unwrap();
            let mut mem = MemoryObserver::new();
            let err = sim.run(&mut [&mut csv, &mut mem]).unwrap_err();
            let RunError::Slave(e) = &err else {
                panic!("unexpected {err}")
            };
            assert_eq!(e.component, "plant");
            assert_eq!(e.call, Call::DoStep);
            assert_eq!(e.time, Ticks(500_000_000));
            assert_eq!(e.status, status);
            assert!(e.log.iter().any(|l| l.contains("refused")), "{:?}", e.log);
            let message = err.to_string();
            for part in ["'plant'", "fmi2DoStep", "t = 0.5 s", &status.to_string()] {
                assert!(message.contains(part), "{part} not in {message}");
            }
            // Rows at 0, 0.1, ..., 0.5 are on disk although the writer buffers a megabyte and
            // 0.2 s: it is flushed when the run fails.
            drop(csv);
            let text = std::fs::read_to_string(&path).unwrap();
            let lines: Vec<&str> = text.lines().collect();
            assert_eq!(lines[0], "time,plant.x,ctrl.y");
            let times: Vec<f64> = lines[1..]
                .iter()
                .map(|l| l.split(',').next().unwrap().parse().unwrap())
                .collect();
            assert_eq!(times, [0.0, 0.1, 0.2, 0.3, 0.4, 0.5], "{scheme:?}");
            assert_eq!(mem.rows.len(), 6);
            assert_eq!(mem.finished.as_ref().unwrap().as_deref(), Some(message.as_str()));
        }
    }
}

#[test]
fn csv_rows_round_trip_to_the_observed_values() {
    let path = temp_path("roundtrip.csv");
    let sim = Simulation::new(&oscillator(), config(1.0, 0.01, GS)).unwrap();
    let mut csv = CsvWriter::create(&path).unwrap();
    let mut mem = MemoryObserver::new();
    sim.run(&mut [&mut csv, &mut mem]).unwrap();
    drop(csv);
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time,a.x,b.x"));
    let mut n = 0;
    for (line, (t, row)) in lines.zip(mem.times.iter().zip(&mem.rows)) {
        let fields: Vec<f64> = line.split(',').map(|f| f.parse().unwrap()).collect();
        assert_eq!(fields[0], t.as_secs_f64());
        for (a, b) in fields[1..].iter().zip(row) {
            assert_eq!(a.to_bits(), b.to_bits());
        }
        n += 1;
    }
    assert_eq!(n, 101);
}

/// A model whose step panics.
struct Panicky;

impl MockModel for Panicky {
    fn description(&self) -> SlaveDescription {
        Integrator { x0: 0.0 }.description()
    }
    fn start(&self) -> Vars {
        Integrator { x0: 0.0 }.start()
    }
    fn outputs(&self, _v: &mut Vars, _t: f64) {}
    fn step(&self, _v: &mut Vars, t: f64, _h: f64) {
        if t >= 0.25 {
            panic!("index out of bounds in the model");
        }
    }
}

#[test]
fn a_panicking_slave_is_a_fatal_error_naming_it_not_a_crash_or_hang() {
    for scheme in [GS, jacobi(2)] {
        let mut s = System::new();
        s.add_component("p", MockFactory::new(Panicky).shared()).unwrap();
        s.add_component("g", MockFactory::new(Gain { k: 1.0, b: 0.0 }).shared())
            .unwrap();
        s.connect("p.x", "g.u").unwrap();
        let (err, obs) = run_err(&s, config(1.0, 0.05, scheme));
        let RunError::Slave(e) = &err else {
            panic!("unexpected {err}")
        };
        assert_eq!(e.component, "p");
        assert_eq!(e.status, FailureStatus::Fatal);
        assert!(e.message.contains("index out of bounds"), "{}", e.message);
        assert_eq!(e.time, Ticks(250_000_000));
        assert_eq!(obs.rows.len(), 6);
    }
}

#[test]
fn a_factory_that_cannot_instantiate_names_the_component() {
    let factory = tern_master::slave::FnFactory::shared(Integrator { x0: 0.0 }.description(), |name: &str| {
        Err(tern_master::slave::SlaveFailure::error(format!(
            "cannot load the binary for {name}"
        )))
    });
    for scheme in [GS, jacobi(2)] {
        let mut s = System::new();
        s.add_component("ok", MockFactory::new(Integrator { x0: 0.0 }).shared())
            .unwrap();
        s.add_component("broken", factory.clone()).unwrap();
        let (err, _) = run_err(&s, config(1.0, 0.1, scheme));
        let RunError::Slave(e) = &err else {
            panic!("unexpected {err}")
        };
        assert_eq!(e.component, "broken");
        assert_eq!(e.call, Call::Instantiate);
        assert!(err.to_string().contains("cannot load the binary for broken"));
    }
}

/// Observer that fails on the third row.
struct FailingObserver(usize);

impl Observer for FailingObserver {
    fn start(&mut self, _: &[tern_master::observer::Column]) -> Result<(), tern_master::observer::ObserverError> {
        Ok(())
    }
    fn row(&mut self, _: Ticks, _: &[f64]) -> Result<(), tern_master::observer::ObserverError> {
        self.0 += 1;
        if self.0 == 3 {
            return Err(tern_master::observer::ObserverError {
                observer: "test".into(),
                message: "disk full".into(),
            });
        }
        Ok(())
    }
    fn finish(&mut self, _: Option<&str>) -> Result<(), tern_master::observer::ObserverError> {
        Ok(())
    }
}

#[test]
fn an_observer_failure_stops_the_run_and_releases_the_workers() {
    for scheme in [GS, jacobi(2)] {
        let sim = Simulation::new(&oscillator(), config(1.0, 0.1, scheme)).unwrap();
        let err = sim.run(&mut [&mut FailingObserver(0)]).unwrap_err();
        assert!(err.to_string().contains("disk full"), "{err}");
    }
}

#[test]
fn a_component_feeding_itself_through_feedthrough_is_a_loop() {
    // y = 0.5 u + 1 with y -> u: fixed point y = 2.
    let mut s = System::new();
    s.add_component("g", MockFactory::new(Gain { k: 0.5, b: 1.0 }).shared())
        .unwrap();
    s.connect("g.y", "g.u").unwrap();
    let sim = Simulation::new(&s, config(0.2, 0.1, GS)).unwrap();
    assert_eq!(sim.algebraic_loops()[0].description, "g.y -> g.u -> g.y");
    let (obs, _) = run(&s, config(0.2, 0.1, GS));
    assert!((obs.last("g.y") - 2.0).abs() < 1e-8);
}

/// A gain whose k jumps from 0.25 to `k_late` at t = 0.5 s (outputs are computed at the time
/// of the last step's end).
struct SteppedGain {
    k_late: f64,
}

impl MockModel for SteppedGain {
    fn description(&self) -> SlaveDescription {
        Gain { k: 0.5, b: 1.0 }.description()
    }
    fn start(&self) -> Vars {
        Gain { k: 0.5, b: 1.0 }.start()
    }
    fn outputs(&self, v: &mut Vars, t: f64) {
        let k = if t >= 0.5 - 1e-9 { self.k_late } else { 0.25 };
        v.r[1] = k * v.r[0] + v.r[3];
    }
    fn step(&self, _v: &mut Vars, _t: f64, _h: f64) {}
}

/// The rows of a CSV file after its header, as text.
fn csv_rows(path: &std::path::Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.ends_with('\n'), "no half row at the end");
    text.lines().skip(1).map(str::to_string).collect()
}

/// The times of a CSV file's rows.
fn csv_times(path: &std::path::Path) -> Vec<f64> {
    csv_rows(path)
        .iter()
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect()
}

#[test]
fn a_loop_that_stops_converging_mid_run_leaves_every_row_before_in_the_csv() {
    let mut s = System::new();
    s.add_component("g1", MockFactory::new(SteppedGain { k_late: 2.0 }).shared())
        .unwrap();
    s.add_component("g2", MockFactory::new(Gain { k: 2.0, b: 0.0 }).shared())
        .unwrap();
    s.connect("g1.y", "g2.u").unwrap();
    s.connect("g2.y", "g1.u").unwrap();
    for (i, scheme) in [GS, jacobi(2)].into_iter().enumerate() {
        let path = temp_path(&format!("loop-mid-run-{i}.csv"));
        let sim = Simulation::new(&s, config(1.0, 0.1, scheme)).unwrap();
        let mut csv = CsvWriter::create(&path).unwrap();
        let err = sim.run(&mut [&mut csv]).unwrap_err();
        assert!(
            matches!(
                err,
                RunError::LoopNotConverged {
                    time: Ticks(500_000_000),
                    ..
                }
            ),
            "{err}"
        );
        // k1 k2 = 0.5 until 0.5 s (a contraction: the loop converges), then 4.
        assert_eq!(csv_times(&path), [0.0, 0.1, 0.2, 0.3, 0.4]);
    }
}

/// Panics in its `row` at t = 0.35 s: a bug in the master's own code path.
struct PanickyObserver;

impl Observer for PanickyObserver {
    fn start(&mut self, _: &[tern_master::observer::Column]) -> Result<(), tern_master::observer::ObserverError> {
        Ok(())
    }
    fn row(&mut self, t: Ticks, _: &[f64]) -> Result<(), tern_master::observer::ObserverError> {
        assert!(t < Ticks(350_000_000), "observer bug at t = {}", t.as_secs_f64());
        Ok(())
    }
    fn finish(&mut self, _: Option<&str>) -> Result<(), tern_master::observer::ObserverError> {
        Ok(())
    }
}

#[test]
fn a_panic_in_the_master_is_an_error_and_the_csv_keeps_every_row_before() {
    for (i, scheme) in [GS, jacobi(1), jacobi(2)].into_iter().enumerate() {
        let path = temp_path(&format!("master-panic-{i}.csv"));
        let sim = Simulation::new(&oscillator(), config(1.0, 0.1, scheme)).unwrap();
        let mut csv = CsvWriter::create(&path).unwrap();
        let mut mem = MemoryObserver::new();
        let err = sim.run(&mut [&mut csv, &mut mem, &mut PanickyObserver]).unwrap_err();
        let RunError::Panicked(message) = &err else {
            panic!("unexpected {err}")
        };
        assert!(message.contains("observer bug at t = 0.4"), "{message}");
        // The CSV (and the memory observer) saw the row at 0.4 before the panicking observer.
        assert_eq!(csv_times(&path), [0.0, 0.1, 0.2, 0.3, 0.4], "{scheme:?}");
        assert_eq!(mem.rows.len(), 5);
        assert!(matches!(&mem.finished, Some(Some(m)) if m.contains("panic in the master")));
    }
}

/// Sets the interrupt flag when it sees the row at `at`.
struct Interrupter {
    flag: std::sync::Arc<std::sync::atomic::AtomicBool>,
    at: Ticks,
}

impl Observer for Interrupter {
    fn start(&mut self, _: &[tern_master::observer::Column]) -> Result<(), tern_master::observer::ObserverError> {
        Ok(())
    }
    fn row(&mut self, t: Ticks, _: &[f64]) -> Result<(), tern_master::observer::ObserverError> {
        if t == self.at {
            self.flag.store(true, std::sync::atomic::Ordering::Relaxed);
        }
        Ok(())
    }
    fn finish(&mut self, _: Option<&str>) -> Result<(), tern_master::observer::ObserverError> {
        Ok(())
    }
}

#[test]
fn an_interrupt_ends_the_run_at_the_next_point_with_every_row_in_the_csv() {
    for (i, scheme) in [GS, jacobi(2)].into_iter().enumerate() {
        let path = temp_path(&format!("interrupt-{i}.csv"));
        let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let sim = Simulation::new(&oscillator(), config(1.0, 0.1, scheme))
            .unwrap()
            .with_interrupt(flag.clone());
        let mut csv = CsvWriter::create(&path).unwrap();
        let mut stop = Interrupter {
            flag,
            at: Ticks(300_000_000),
        };
        let err = sim.run(&mut [&mut csv, &mut stop]).unwrap_err();
        assert!(
            matches!(
                err,
                RunError::Interrupted {
                    time: Ticks(300_000_000)
                }
            ),
            "{err}"
        );
        assert_eq!(err.to_string(), "interrupted at t = 0.3 s");
        assert_eq!(csv_times(&path), [0.0, 0.1, 0.2, 0.3]);
    }
}
