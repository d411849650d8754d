//! Unit tests of the law and closed loops of several controllers with auv3 plants
//! (`fmu_export::local::Local`, neighbours' values copied directly between stores).

use super::*;
use auv3::Auv3;
use fmu_export::local::Local;
use nalgebra::{DMatrix, DVector};

/// A fleet on a path with a virtual leader moving at `v_l` (path units per second).
struct Fleet {
    ctrl: Vec<Local<Consensus>>,
    plant: Vec<Local<Auv3>>,
    /// `adj[i]` = (slot, neighbour index) pairs.
    adj: Vec<Vec<(usize, usize)>>,
    leader: (f64, f64),
    time: f64,
    /// Communication delay in steps: neighbours see each other's (and the leader's) values of
    /// `delay` steps ago.
    delay: usize,
    /// Past (w, w') of every vehicle and the leader (last), newest last.
    history: std::collections::VecDeque<Vec<(f64, f64)>>,
    /// Link status of (vehicle, slot) at a time (switching topology); None: always up.
    links: Option<fn(f64, usize, usize) -> bool>,
}

struct Setup<'a> {
    /// Adjacency (symmetric among followers), a_ij = 1.
    edges: &'a [(usize, usize)],
    /// Followers linked to the leader (a_i0 = 1).
    leader_edges: &'a [usize],
    varpi0: &'a [f64],
    /// Initial positions and headings.
    start: &'a [(f64, f64, f64)],
    offsets: &'a [[f64; 2]],
    law: i32,
    /// World-frame current force applied to every plant.
    b: [f64; 2],
    w3: f64,
    /// Path: 0 line along north, 1 circle radius 15 m.
    shape: i32,
    extra: &'a dyn Fn(&mut Store),
}

impl Fleet {
    fn new(st: &Setup<'_>, v_l: f64) -> Fleet {
        let n = st.varpi0.len();
        let mut adj = vec![Vec::new(); n];
        for &(i, j) in st.edges {
            let si = adj[i].len();
            adj[i].push((si, j));
            let sj = adj[j].len();
            adj[j].push((sj, i));
        }
        let mut ctrl = Vec::new();
        let mut plant = Vec::new();
        for (i, a) in adj.iter().enumerate() {
            let (x0, y0, psi0) = st.start[i];
            let p = Local::<Auv3>::new(|s| {
                s.real[auv3::vr::X0 as usize] = x0;
                s.real[auv3::vr::Y0 as usize] = y0;
                s.real[auv3::vr::PSI0 as usize] = psi0;
                s.real[auv3::vr::U0 as usize] = 0.5;
                s.real[auv3::vr::B_N as usize] = st.b[0];
                s.real[auv3::vr::B_E as usize] = st.b[1];
                s.real[auv3::vr::TAU_D_N as usize] = st.w3;
            })
            .unwrap();
            let c = Local::<Consensus>::new(|s| {
                s.integer[vr::PATH_SHAPE as usize] = st.shape;
                s.integer[vr::LAW as usize] = st.law;
                s.real[vr::VARPI0 as usize] = st.varpi0[i];
                s.real[vr::L as usize] = st.offsets[i][0];
                s.real[vr::L as usize + 1] = st.offsets[i][1];
                for &(slot, _) in a {
                    s.real[vr::A as usize + slot] = 1.0;
                }
                if st.leader_edges.contains(&i) {
                    s.real[vr::A0 as usize] = 1.0;
                }
                (st.extra)(s);
            })
            .unwrap();
            ctrl.push(c);
            plant.push(p);
        }
        let mut f = Fleet {
            ctrl,
            plant,
            adj,
            leader: (0.0, v_l),
            time: 0.0,
            delay: 0,
            history: std::collections::VecDeque::new(),
            links: None,
        };
        f.exchange();
        f
    }

    /// Copies plant outputs, neighbour and leader values into the controllers, then the forces
    /// into the plants (all at the current time).
    fn exchange(&mut self) {
        let n = self.ctrl.len();
        let mut now: Vec<(f64, f64)> = self
            .ctrl
            .iter()
            .map(|c| (c.real(vr::VARPI), c.real(vr::VARPI_DOT)))
            .collect();
        now.push(self.leader);
        self.history.push_back(now);
        while self.history.len() > self.delay + 1 {
            self.history.pop_front();
        }
        // Before `delay` steps have passed the links hold the oldest value (the initial one).
        let data = self.history.front().unwrap().clone();
        for i in 0..n {
            let p = &self.plant[i];
            let c = &mut self.ctrl[i];
            p.copy_to(auv3::vr::X, c, vr::X, 6);
            for &(slot, j) in &self.adj[i] {
                c.store.real[vr::NBR_VARPI as usize + slot] = data[j].0;
                c.store.real[vr::NBR_VARPI_DOT as usize + slot] = data[j].1;
                let up = self.links.is_none_or(|f| f(self.time, i, slot));
                c.store.real[vr::NBR_OK as usize + slot] = if up { 1.0 } else { 0.0 };
            }
            c.store.real[vr::LEADER_VARPI as usize] = data[n].0;
            c.store.real[vr::LEADER_VARPI_DOT as usize] = data[n].1;
            c.refresh();
            let (tx, tn) = (c.real(vr::TAU_X), c.real(vr::TAU_N));
            let p = &mut self.plant[i];
            p.store.real[auv3::vr::TAU_X as usize] = tx;
            p.store.real[auv3::vr::TAU_N as usize] = tn;
            p.refresh();
        }
    }

    /// One step; false if a model failed (diverged).
    fn step(&mut self, h: f64) -> bool {
        for (c, p) in self.ctrl.iter_mut().zip(self.plant.iter_mut()) {
            if c.step(h).is_err() || p.step(h).is_err() {
                return false;
            }
        }
        self.leader.0 += h * self.leader.1;
        self.time += h;
        self.exchange();
        true
    }

    fn varpi(&self) -> Vec<f64> {
        self.ctrl.iter().map(|c| c.real(vr::VARPI)).collect()
    }
}

/// `L + diag(a_i0)` of an undirected graph with unit weights.
fn m_graph(n: usize, edges: &[(usize, usize)], leader_edges: &[usize]) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(n, n);
    for &(i, j) in edges {
        m[(i, i)] += 1.0;
        m[(j, j)] += 1.0;
        m[(i, j)] -= 1.0;
        m[(j, i)] -= 1.0;
    }
    for &i in leader_edges {
        m[(i, i)] += 1.0;
    }
    m
}

fn nothing(_: &mut Store) {}

const START: [(f64, f64, f64); 5] = [
    (1.0, -1.0, 0.3),
    (-4.0, -2.0, 0.0),
    (-1.0, 4.0, -0.2),
    (-5.0, -7.0, 0.5),
    (-8.0, 5.0, 0.0),
];
const OFFSETS: [[f64; 2]; 5] = [[0.0, 0.0], [-3.0, -3.0], [-3.0, 3.0], [-6.0, -6.0], [-6.0, 6.0]];

#[test]
fn initializes_with_defaults() {
    // With the defaults the vehicle is at rest at the origin (nu = 0, r = 0, psi = 0), nothing
    // is estimated yet (b_hat = 0, w3_hat = 0) and the path parameter does not move (v_r = 0):
    // h2 = 0, and with delta = (delta1, 0) the law of seed 003 sec. 4.2 reduces to
    // mu = (k_e e1 / m11 - delta1, k_e e2 / m22), tau_u = -e1/m11 - k_mu mu1 (gamma1 = m22 delta2 = 0),
    // r_d = 0 when e2 = 0, and tau_r = -gamma^T M mu = m11 delta1 m22 mu2 = 0.
    let c = Local::<Consensus>::new(|_| {}).unwrap();
    let (m11, k_e, k_mu) = (c.real(vr::M11), c.real(vr::K_E), c.real(vr::K_MU));
    let (delta1, delta2) = (c.real(vr::DELTA), c.real(vr::DELTA + 1));
    assert_eq!(delta2, 0.0, "the closed form below assumes delta2 = 0");
    let (e1, e2) = (c.real(vr::E), c.real(vr::E + 1));
    // The default circle starts 15 m north of the vehicle (radius 15 m about the origin).
    assert!(
        (e1.hypot(e2) - c.real(vr::PATH_RADIUS)).abs() < 1e-12,
        "e = ({e1}, {e2})"
    );
    assert_eq!(e2, 0.0);
    let mu1 = k_e * e1 / m11 - delta1;
    assert!(
        (c.real(vr::MU) - mu1).abs() < 1e-12 * mu1.abs(),
        "mu1 {}",
        c.real(vr::MU)
    );
    assert_eq!(c.real(vr::MU + 1), 0.0);
    let tau_u = -e1 / m11 - k_mu * mu1;
    assert!(
        (c.real(vr::TAU_X) - tau_u).abs() < 1e-12 * tau_u.abs(),
        "tau_u {} vs {tau_u}",
        c.real(vr::TAU_X)
    );
    assert_eq!(c.real(vr::R_D), 0.0);
    assert_eq!(c.real(vr::TAU_N), 0.0);
    assert_eq!(c.real(vr::FORMATION_ERROR), e1.abs());
}

#[test]
fn beta_must_exceed_leader_speed_bound() {
    let e = Local::<Consensus>::new(|s| {
        s.real[vr::BETA as usize] = 0.4;
        s.real[vr::V_L_MAX as usize] = 0.5;
    })
    .unwrap_err();
    assert!(e.to_string().contains("beta > v_l_max"), "{e}");
    // The delayed law has no sign term: no condition.
    assert!(
        Local::<Consensus>::new(|s| {
            s.real[vr::BETA as usize] = 0.4;
            s.integer[vr::LAW as usize] = 1;
        })
        .is_ok()
    );
}

#[test]
fn sign_and_boundary_layer() {
    assert_eq!(law::sign(-2.0, 0.0), -1.0);
    assert_eq!(law::sign(0.0, 0.0), 0.0);
    assert_eq!(law::sign(3.0, 0.0), 1.0);
    assert!((law::sign(0.05, 0.1) - 0.5).abs() < 1e-15);
    assert_eq!(law::sign(-0.5, 0.1), -1.0);
    let nb = [
        law::Neighbour {
            a: 2.0,
            w: 1.0,
            w_dot: 0.0,
        },
        law::Neighbour {
            a: 0.0,
            w: 9.0,
            w_dot: 0.0,
        },
    ];
    let (rate, s) = law::sign_consensus(0.0, &nb, 0.5, 1.5, 0.0);
    assert_eq!(s, -2.0);
    assert!((rate - (0.5 * 2.0 + 1.5)).abs() < 1e-15);
}

#[test]
fn estimates_are_projected_onto_their_bounds() {
    // inside the disc the update is the seed's, outside it is scaled back to the boundary
    let b = nalgebra::Vector2::new(0.3, -0.4);
    assert_eq!(law::project_disc(b, 1.0), b);
    let p = law::project_disc(nalgebra::Vector2::new(30.0, -40.0), 5.0);
    assert!((p.norm() - 5.0).abs() < 1e-12 && (p.x / p.y + 0.75).abs() < 1e-12);
    // a controller whose path point runs away (huge path error) keeps |b_hat| <= b_max
    let mut c = Local::<Consensus>::new(|s| {
        s.real[vr::B_MAX as usize] = 0.5;
        s.real[vr::X as usize] = -500.0;
    })
    .unwrap();
    for _ in 0..2000 {
        c.step(0.1).unwrap();
        let bh = nalgebra::Vector2::new(c.real(vr::B_HAT), c.real(vr::B_HAT + 1));
        assert!(bh.norm() <= 0.5 + 1e-12, "|b_hat| = {}", bh.norm());
    }
    let bh = nalgebra::Vector2::new(c.real(vr::B_HAT), c.real(vr::B_HAT + 1));
    assert!(
        bh.norm() > 0.49,
        "the bound is reached in this run: |b_hat| = {}",
        bh.norm()
    );
}

#[test]
fn delayed_law_has_the_corrected_sign() {
    // One neighbour, the leader: w_i' = w_0' - gamma (w_i - w_0), so the error decays at rate
    // gamma and the follower moves WITH the leader (the printed sign would give w_i' = -w_0').
    let nb = [law::Neighbour {
        a: 1.0,
        w: 10.0,
        w_dot: 0.5,
    }];
    let (rate, _) = law::delayed_consensus(10.0, &nb, 0.7).unwrap();
    assert!((rate - 0.5).abs() < 1e-15);
    let (rate, _) = law::delayed_consensus(12.0, &nb, 0.7).unwrap();
    assert!((rate - (0.5 - 0.7 * 2.0)).abs() < 1e-15);
    // Normalisation by sum a: two neighbours weighted 1 and 3.
    let nb = [
        law::Neighbour {
            a: 1.0,
            w: 0.0,
            w_dot: 1.0,
        },
        law::Neighbour {
            a: 3.0,
            w: 4.0,
            w_dot: 0.0,
        },
    ];
    let (rate, s) = law::delayed_consensus(2.0, &nb, 1.0).unwrap();
    assert!((s - (2.0 - 6.0)).abs() < 1e-15);
    assert!((rate - (1.0 + 4.0) / 4.0).abs() < 1e-15);
    assert!(
        law::delayed_consensus(
            0.0,
            &[law::Neighbour {
                a: 0.0,
                w: 1.0,
                w_dot: 1.0
            }],
            1.0
        )
        .is_none()
    );
}

#[test]
fn finite_time_bound_closed_form() {
    // Followers linked only to the leader: M = I, t = |x0| / (beta - v) for both forms.
    let m = DMatrix::<f64>::identity(2, 2);
    let x0 = DVector::from_vec(vec![3.0, 4.0]);
    let (a, b) = law::finite_time_bounds(&m, &x0, 1.5, 0.5).unwrap();
    assert!((a - 5.0).abs() < 1e-12 && (b - 5.0).abs() < 1e-12);
    let m = m_graph(3, &[(0, 1), (1, 2)], &[0]);
    let x0 = DVector::from_vec(vec![1.0, -2.0, 2.0]);
    let (seed, tight) = law::finite_time_bounds(&m, &x0, 1.0, 0.5).unwrap();
    assert!(tight <= seed && tight > 0.0);
    // No leader edge: L is singular, no bound.
    let x2 = DVector::from_vec(vec![1.0, -2.0]);
    assert!(law::finite_time_bounds(&m_graph(2, &[(0, 1)], &[]), &x2, 1.0, 0.5).is_none());
}

#[test]
fn reference_derivatives_match_finite_differences() {
    let path = path::Path::new(path::Shape::Circle {
        center: nalgebra::Vector3::new(1.0, -2.0, 0.0),
        radius: 15.0,
        phase0: 0.3,
        clockwise: false,
    })
    .unwrap();
    let l = [-3.0, 2.0];
    let (w, h) = (4.0, 1e-4);
    let r = law::reference(&path, w, l);
    let rp = law::reference(&path, w + h, l);
    let rm = law::reference(&path, w - h, l);
    let d1 = (rp.eta - rm.eta) / (2.0 * h);
    let d2 = (rp.eta_w - rm.eta_w) / (2.0 * h);
    assert!((d1 - r.eta_w).norm() < 1e-7, "{d1} {}", r.eta_w);
    assert!((d2 - r.eta_ww).norm() < 1e-7, "{d2} {}", r.eta_ww);
    // Offset to the right of the tangent of a counter-clockwise circle: outside, radius 15 + 2.
    let c = nalgebra::Vector2::new(1.0, -2.0);
    let right = law::reference(&path, w, [0.0, 2.0]);
    assert!(((right.eta - c).norm() - 17.0).abs() < 1e-9);
}

/// Runs the fleet; returns the time series of max_i |w_i - w_0| and the final fleet.
fn run(st: &Setup<'_>, v_l: f64, h: f64, t_end: f64, each: impl FnMut(&Fleet)) -> (Vec<(f64, f64)>, Fleet) {
    run_with(Fleet::new(st, v_l), h, t_end, each)
}

fn run_with(mut f: Fleet, h: f64, t_end: f64, mut each: impl FnMut(&Fleet)) -> (Vec<(f64, f64)>, Fleet) {
    let mut dis = Vec::new();
    while f.time < t_end - 1e-9 {
        if !f.step(h) {
            dis.push((f.time, f64::INFINITY));
            break;
        }
        let d = f.varpi().iter().map(|x| (x - f.leader.0).abs()).fold(0.0, f64::max);
        dis.push((f.time, d));
        each(&f);
    }
    (dis, f)
}

/// Ring of 5 followers, every follower also linked to the virtual leader (M = L + I).
const RING: [(usize, usize); 5] = [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0)];
const ALL: [usize; 5] = [0, 1, 2, 3, 4];
const VARPI0: [f64; 5] = [2.0, -3.0, 5.0, 0.0, -6.0];

#[test]
fn fixed_topology_finite_time_consensus_speed_path_following_and_current() {
    let (b, w3, v_l, beta, h) = ([0.3, -0.2], 0.05, 0.5, 1.0, 0.05);
    let st = Setup {
        edges: &RING,
        leader_edges: &ALL,
        varpi0: &VARPI0,
        start: &START,
        offsets: &OFFSETS,
        law: 0,
        b,
        w3,
        shape: 0,
        extra: &nothing,
    };
    let m = m_graph(5, &RING, &ALL);
    let x0 = DVector::from_row_slice(&VARPI0);
    let (t_seed, t_tight) = law::finite_time_bounds(&m, &x0, beta, v_l).unwrap();
    let t_end = 150.0;
    let (mut speed, mut rate, mut n_avg, mut fe_max) = (0.0, 0.0, 0.0, 0.0_f64);
    let (dis, f) = run(&st, v_l, h, t_end, |f| {
        if f.time > t_end - 30.0 {
            for (c, p) in f.ctrl.iter().zip(&f.plant) {
                speed += p.real(auv3::vr::U).hypot(p.real(auv3::vr::V));
                rate += c.real(vr::VARPI_DOT);
                n_avg += 1.0;
                fe_max = fe_max.max(c.real(vr::FORMATION_ERROR));
            }
        }
    });
    // Sampled sign law: consensus up to the chattering band, of order beta h.
    let band = 4.0 * beta * h;
    let reached = dis
        .iter()
        .find(|(_, d)| *d <= band)
        .map(|(t, _)| *t)
        .expect("no consensus");
    let after = dis
        .iter()
        .filter(|(t, _)| *t >= t_tight)
        .map(|(_, d)| *d)
        .fold(0.0, f64::max);
    let (speed, rate) = (speed / n_avg, rate / n_avg);
    println!(
        "t_seed {t_seed:.2} s, t_tight {t_tight:.2} s, band {band}, reached at {reached:.2} s, max after t_bar {after:.4}; \
         mean speed {speed:.4} m/s, mean rate {rate:.4}, max formation error (last 30 s) {fe_max:.4} m"
    );
    assert!(
        reached <= t_tight && t_tight <= t_seed,
        "consensus at {reached} s, bound {t_tight} s"
    );
    assert!(after <= band, "disagreement {after} after t_bar");
    assert!((rate - v_l).abs() < 0.01 * v_l, "fleet path rate {rate}, leader {v_l}");
    assert!((speed - v_l).abs() < 0.03 * v_l, "fleet speed {speed}, leader {v_l}");
    assert!(fe_max < 0.15, "formation error {fe_max} m");
    for c in &f.ctrl {
        let bh = [c.real(vr::B_HAT), c.real(vr::B_HAT + 1)];
        let w3h = c.real(vr::W3_HAT);
        println!("b_hat {bh:.4?} (b {b:?}), w3_hat {w3h:.4} (w3 {w3})");
        assert!((bh[0] - b[0]).hypot(bh[1] - b[1]) < 0.03, "b_hat {bh:?}, b {b:?}");
        assert!((w3h - w3).abs() < 0.01, "w3_hat {w3h}, w3 {w3}");
    }
}

#[test]
fn delayed_law_converges_exactly_with_current_estimate() {
    // Law 1 without link delay: no sign term, no chattering; the rates converge to the leader's,
    // the vehicles onto their formation points, the estimates onto the disturbances.
    let (b, w3) = ([0.3, -0.2], 0.05);
    let st = Setup {
        edges: &RING,
        leader_edges: &[0, 2],
        varpi0: &VARPI0,
        start: &START,
        offsets: &OFFSETS,
        law: 1,
        b,
        w3,
        shape: 0,
        extra: &nothing,
    };
    let (_, f) = run(&st, 0.5, 0.1, 120.0, |_| {});
    // The sampled law lags the leader by v_l h M_g^-1 deg (see the delayed-law test below).
    let m = m_graph(5, &RING, &[0, 2]);
    let deg = DVector::from_iterator(5, (0..5).map(|i| m[(i, i)]));
    let lag = m.lu().solve(&deg).unwrap() * (0.5 * 0.1);
    for (i, c) in f.ctrl.iter().enumerate() {
        let d = f.leader.0 - c.real(vr::VARPI);
        assert!((d - lag[i]).abs() < 1e-6, "vehicle {i}: lag {d}, theory {}", lag[i]);
        assert!((c.real(vr::VARPI_DOT) - 0.5).abs() < 1e-6);
    }
}

fn delayed_fleet(tau: f64, gamma: f64, h: f64, t_end: f64) -> (Vec<(f64, f64)>, Fleet) {
    let extra = move |s: &mut Store| s.real[vr::ALPHA as usize] = gamma;
    let st = Setup {
        edges: &RING,
        leader_edges: &[0],
        varpi0: &VARPI0,
        start: &START,
        offsets: &OFFSETS,
        law: 1,
        b: [0.2, 0.1],
        w3: 0.0,
        shape: 0,
        extra: &extra,
    };
    let mut f = Fleet::new(&st, 0.5);
    f.delay = (tau / h).round() as usize;
    run_with(f, h, t_end, |_| {})
}

#[test]
fn delayed_law_converges_to_the_delayed_leader_for_every_delay() {
    // Ring of 5, only vehicle 1 hears the leader. Continuous theory: the characteristic equation
    // factors into s = -gamma and e^{s tau} = lambda(A) (A = D^-1 adjacency, |lambda| < 1 with a
    // spanning tree), so the law is stable for every delay; the sampled law keeps the factorisation
    // (both delayed values lag by tau + h) and adds the condition gamma h < 2. At steady state every
    // rate is v_l and the lags c = w_0 - w_i solve M_g c = v_l (tau + h) deg (deg: degrees incl. the
    // leader edge): consensus on the delayed leader, not on w_0 itself.
    let (h, v_l) = (0.1, 0.5);
    let m = m_graph(5, &RING, &[0]);
    let deg = DVector::from_iterator(5, (0..5).map(|i| m[(i, i)]));
    let unit_lag = m.clone().lu().solve(&deg).unwrap();
    for tau in [0.3, 0.5, 1.0] {
        let (dis, f) = delayed_fleet(tau, 1.0, h, 200.0);
        assert!(dis.last().unwrap().1.is_finite(), "tau {tau}: diverged");
        for (i, c) in f.ctrl.iter().enumerate() {
            let lag = f.leader.0 - c.real(vr::VARPI);
            let want = v_l * (tau + h) * unit_lag[i];
            assert!(
                (lag - want).abs() < 1e-3 * (1.0 + want),
                "tau {tau}, vehicle {i}: lag {lag}, theory {want}"
            );
            assert!(
                (c.real(vr::VARPI_DOT) - v_l).abs() < 1e-4,
                "tau {tau}: rate {}",
                c.real(vr::VARPI_DOT)
            );
            assert!(c.real(vr::FORMATION_ERROR) < 1e-3);
        }
    }
    // gamma h = 1.5 < 2 converges (to the same lags: they do not depend on gamma), gamma h = 2.5 > 2
    // is lost (the sampled mode z = 1 - gamma h leaves the unit circle).
    let (dis, f) = delayed_fleet(0.3, 15.0, h, 100.0);
    let fine = dis.last().unwrap().1;
    let want = v_l * 0.4 * unit_lag.max();
    let (dis, _) = delayed_fleet(0.3, 25.0, h, 60.0);
    let lost = dis.last().unwrap().1;
    println!("gamma h = 1.5: final max lag {fine:.4} (theory {want:.4}); gamma h = 2.5: {lost:.3e}");
    assert!(
        (fine - want).abs() < 1e-3 * (1.0 + want),
        "gamma h 1.5: {fine}, theory {want}"
    );
    assert!(lost.is_nan() || lost >= 1e3, "gamma h 2.5: {lost}");
    assert!((f.ctrl[0].real(vr::VARPI_DOT) - v_l).abs() < 1e-4);
}

#[test]
fn switching_topology_sign_law_converges() {
    // Ring edges switch on and off in two alternating halves every 5 s (slot 0 / slot 1 of each
    // vehicle), every follower keeps its leader edge (the seed's lemma needs one follower linked to
    // the leader all the time; here all are, so M_g(t) stays positive definite).
    fn links(t: f64, i: usize, slot: usize) -> bool {
        ((t / 5.0).floor() as usize + i + slot).is_multiple_of(2)
    }
    let st = Setup {
        edges: &RING,
        leader_edges: &ALL,
        varpi0: &VARPI0,
        start: &START,
        offsets: &OFFSETS,
        law: 0,
        b: [0.0, 0.0],
        w3: 0.0,
        shape: 0,
        extra: &nothing,
    };
    let (h, beta) = (0.05, 1.0);
    let mut f = Fleet::new(&st, 0.5);
    f.links = Some(links);
    let (dis, f) = run_with(f, h, 100.0, |_| {});
    let after = dis
        .iter()
        .filter(|(t, _)| *t >= 30.0)
        .map(|(_, d)| *d)
        .fold(0.0, f64::max);
    assert!(after <= 4.0 * beta * h, "disagreement {after} under switching");
    let downs = f
        .ctrl
        .iter()
        .map(|c| c.real(vr::NBR_OK) + c.real(vr::NBR_OK + 1))
        .sum::<f64>();
    assert!(downs < 10.0, "links really switch");
}

#[test]
fn circle_formation_keeps_offsets() {
    // Counter-clockwise circle of radius 15 m, 3 vehicles abreast (offsets to the right/left).
    let st = Setup {
        edges: &[(0, 1), (1, 2)],
        leader_edges: &[0, 1, 2],
        varpi0: &[0.0, 1.0, -1.0],
        start: &[(15.0, 0.0, 1.5), (15.0, 3.0, 1.5), (15.0, -3.0, 1.5)],
        offsets: &[[0.0, 0.0], [0.0, -2.0], [0.0, 2.0]],
        law: 1,
        b: [0.2, 0.1],
        w3: 0.0,
        shape: 1,
        extra: &|s: &mut Store| s.boolean[vr::PATH_CLOCKWISE as usize] = false,
    };
    let (_, f) = run(&st, 0.3, 0.1, 200.0, |_| {});
    for (c, p) in f.ctrl.iter().zip(&f.plant) {
        let fe = c.real(vr::FORMATION_ERROR);
        let radius = p.real(auv3::vr::X).hypot(p.real(auv3::vr::Y));
        assert!(fe < 0.05, "formation error {fe}");
        assert!(
            [13.0, 15.0, 17.0].iter().any(|r| (radius - r).abs() < 0.1),
            "radius {radius}"
        );
    }
}
