use super::*;
use fmu_export::local::Local;

fn lag(tau: f64, cmd: [f64; CHANNELS]) -> Local<Lag> {
    let mut m = Local::<Lag>::new(|s| s.real[vr::TAU as usize] = tau).unwrap();
    m.store.set(var::U, cmd);
    m.refresh();
    m
}

/// The step response from rest is u (1 - exp(-t/tau)) at every communication point,
/// whatever the step: the integration is exact.
#[test]
fn step_response_is_the_closed_form_for_any_step() {
    let tau = 0.03;
    let cmd: [f64; CHANNELS] = std::array::from_fn(|i| 400.0 + 50.0 * i as f64);
    for h in [1e-3, 7e-3, 0.05] {
        let mut m = lag(tau, cmd);
        for k in 1..=40 {
            m.step(h).unwrap();
            let t = k as f64 * h;
            let w = m.store.get(var::Y);
            for i in 0..CHANNELS {
                let want = cmd[i] * (1.0 - (-t / tau).exp());
                assert!(
                    (w[i] - want).abs() <= 1e-12 * cmd[i],
                    "h {h} t {t} channel {i}: {} vs {want}",
                    w[i]
                );
            }
        }
    }
}

/// y_dot is the right-hand side (u - y)/tau, it reacts to u at once (feedthrough)
/// and y does not (a state); a held input is an equilibrium.
#[test]
fn rate_feedthrough_and_equilibrium() {
    let mut m = lag(0.02, [500.0; CHANNELS]);
    m.step(0.01).unwrap();
    let (w, wd) = (m.store.get(var::Y), m.store.get(var::Y_DOT));
    for i in 0..CHANNELS {
        assert!((wd[i] - (500.0 - w[i]) / 0.02).abs() < 1e-9);
    }
    m.check_feedthrough(&[]);
    let mut eq = Local::<Lag>::new(|s| {
        s.real[vr::TAU as usize] = 0.02;
        s.set(var::Y0, [321.0; CHANNELS]);
        s.set(var::U, [321.0; CHANNELS]);
    })
    .unwrap();
    eq.step(1.0).unwrap();
    assert_eq!(eq.store.get(var::Y), [321.0; CHANNELS]);
    assert_eq!(eq.store.get(var::Y_DOT), [0.0; CHANNELS]);
}

#[test]
fn a_non_positive_time_constant_is_refused() {
    for bad in [0.0, -0.01, f64::NAN] {
        let e = Local::<Lag>::new(|s| s.real[vr::TAU as usize] = bad).unwrap_err();
        assert!(e.to_string().contains("tau"), "{e}");
    }
}

#[test]
fn state_round_trips() {
    let mut m = lag(0.02, [600.0; CHANNELS]);
    m.step(0.013).unwrap();
    let mut w = StateWriter::new();
    m.model.save(&mut w);
    let bytes = w.into_bytes();
    let mut other = Lag::new(&m.store);
    other.load(&mut StateReader::new(&bytes)).unwrap();
    assert_eq!(other.y, m.model.y);
}
