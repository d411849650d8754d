//! Unit tests of the law and closed loops of leader and followers (auv3 plants,
//! `fmu_export::local::Local`, values copied directly between stores).

use super::*;
use auv3::Auv3;
use fmu_export::local::Local;

#[test]
fn k5_condition_is_checked_at_init() {
    // d22/m11 - U/delta = 12.99/1.412 - 1/1 = 8.2
    assert!(law::k5_condition(8.0, 12.99, 1.412, 1.0, 1.0).is_ok());
    assert!(law::k5_condition(8.3, 12.99, 1.412, 1.0, 1.0).is_err());
    let e = Local::<LeaderFollower>::new(|s| s.real[vr::K5 as usize] = 9.0).unwrap_err();
    assert!(e.to_string().contains("k5"), "{e}");
    let e = Local::<LeaderFollower>::new(|s| s.real[vr::DELTA as usize] = 0.1).unwrap_err();
    assert!(e.to_string().contains("k5"), "{e}");
}

#[test]
fn reference_point_and_velocity() {
    // Leader heading east, 2 m offset straight behind: eta_r 2 m west of the leader.
    let m = law::State {
        p: [1.0, 5.0],
        psi: std::f64::consts::FRAC_PI_2,
        nu: [0.5, 0.0],
        r: 0.1,
    };
    let rf = law::reference(&m, 2.0, std::f64::consts::PI);
    assert!(
        (rf.p[0] - 1.0).abs() < 1e-12 && (rf.p[1] - 3.0).abs() < 1e-12,
        "{:?}",
        rf.p
    );
    // v_r = [u - d_y r, v + d_x r] = [0.5, -0.2]: speed, course relative to the leader's heading.
    assert!((rf.speed - 0.5f64.hypot(0.2)).abs() < 1e-12);
    assert!((rf.course - (m.psi + (-0.2f64).atan2(0.5))).abs() < 1e-12);
}

#[test]
fn kinematic_errors_and_virtual_controls() {
    // Follower at the origin heading north, reference 2 m north-east-ish moving north.
    let f = law::State {
        p: [0.0, 0.0],
        psi: 0.0,
        nu: [0.4, 0.1],
        r: 0.0,
    };
    let rf = law::Reference {
        p: [2.0, 1.0],
        speed: 0.5,
        course: 0.2,
    };
    let k = law::kinematic(&f, &rf, 1.0, 1.0, 0.5, 0.05);
    let rho = 5f64.sqrt();
    let los = 0.5f64.atan();
    assert!((k.rho - rho).abs() < 1e-12 && (k.alpha - los).abs() < 1e-12 && (k.chi - (los - 0.2)).abs() < 1e-12);
    // With u = alpha_u and r = alpha_r the seed's error dynamics give rho_bar' = -k5 rho_bar + O(alpha)
    // and alpha' = -k4 alpha exactly.
    let alpha_dot = |u: f64, r: f64| {
        k.alpha.sin() / k.rho * u - k.alpha.cos() / k.rho * f.nu[1] - r - rf.speed * k.chi.sin() / k.rho
    };
    assert!((alpha_dot(0.4, k.alpha_r) + 1.0 * k.alpha).abs() < 1e-12);
    // alpha = 0 case: rho_bar' = -k5 rho_bar exactly (the seed's sign -k5 would give +k5).
    let f0 = law::State { psi: los, ..f };
    let k0 = law::kinematic(&f0, &rf, 1.0, 1.0, 0.5, 0.05);
    let rd = -k0.alpha_u * k0.alpha.cos() - f.nu[1] * k0.alpha.sin() + rf.speed * k0.chi.cos();
    assert!(k0.alpha.abs() < 1e-12 && (rd + 0.5 * (k0.rho - 1.0)).abs() < 1e-12);
}

#[test]
fn rbf_grid() {
    let n = law::Rbf::grid(3, &[1.0, 2.0], 0.5).unwrap();
    assert_eq!(n.len(), 10);
    let mut s = Vec::new();
    n.eval(&[1.0, -2.0], &mut s);
    assert_eq!(s[0], 1.0);
    // Exactly one centre sits at the normalised input (1, -1): value 1.
    assert_eq!(s.iter().skip(1).filter(|x| (**x - 1.0).abs() < 1e-15).count(), 1);
    assert!(law::Rbf::grid(0, &[1.0], 1.0).is_err());
}

/// Leader and followers; `leader_of[i]` is the index of follower i's leader (0 = the leader,
/// k = follower k - 1's plant).
struct Formation {
    leader: Local<Auv3>,
    plants: Vec<Local<Auv3>>,
    ctrls: Vec<Local<LeaderFollower>>,
    leader_of: Vec<usize>,
    time: f64,
}

const SCALE: f64 = 1.25;

impl Formation {
    fn new(leader_of: &[usize], thetas: &[f64], gamma: f64, starts: &[(f64, f64, f64)]) -> Formation {
        let leader = Local::<Auv3>::new(|s| {
            s.real[auv3::vr::U0 as usize] = 0.5;
            s.real[auv3::vr::TAU_X as usize] = 1.72;
        })
        .unwrap();
        let mut plants = Vec::new();
        let mut ctrls = Vec::new();
        for (k, &(x, y, psi)) in starts.iter().enumerate() {
            plants.push(
                Local::<Auv3>::new(|s| {
                    // Model mismatch: the follower plants are 25 % heavier and draggier than nominal.
                    for v in auv3::vr::M11..=auv3::vr::D33 {
                        s.real[v as usize] *= SCALE;
                    }
                    s.real[auv3::vr::X0 as usize] = x;
                    s.real[auv3::vr::Y0 as usize] = y;
                    s.real[auv3::vr::PSI0 as usize] = psi;
                    s.real[auv3::vr::U0 as usize] = 0.5;
                })
                .unwrap(),
            );
            ctrls.push(
                Local::<LeaderFollower>::new(|s| {
                    s.real[vr::THETA as usize] = thetas[k];
                    s.real[vr::GAMMA as usize] = gamma;
                    s.real[vr::GAMMA as usize + 1] = gamma;
                })
                .unwrap(),
            );
        }
        let mut f = Formation {
            leader,
            plants,
            ctrls,
            leader_of: leader_of.to_vec(),
            time: 0.0,
        };
        f.exchange();
        f
    }

    fn exchange(&mut self) {
        for i in 0..self.ctrls.len() {
            let src = match self.leader_of[i] {
                0 => &self.leader,
                k => &self.plants[k - 1],
            };
            src.copy_to(auv3::vr::X, &mut self.ctrls[i], vr::LEADER_X, 6);
            self.plants[i].copy_to(auv3::vr::X, &mut self.ctrls[i], vr::X, 6);
            self.ctrls[i].refresh();
            let c = &self.ctrls[i];
            let p = &mut self.plants[i];
            p.store.real[auv3::vr::TAU_X as usize] = c.real(vr::TAU_X);
            p.store.real[auv3::vr::TAU_N as usize] = c.real(vr::TAU_N);
        }
    }

    fn step(&mut self, h: f64) {
        let t = self.time;
        // Leader: constant thrust, yaw-moment schedule (straight, turn to starboard, straight).
        self.leader.store.real[auv3::vr::TAU_N as usize] = if (30.0..60.0).contains(&t) { 0.03 } else { 0.0 };
        // Bounded disturbances on the followers.
        for (k, p) in self.plants.iter_mut().enumerate() {
            let ph = k as f64;
            p.store.real[auv3::vr::TAU_D_X as usize] = 0.2 * (0.3 * t + ph).sin();
            p.store.real[auv3::vr::TAU_D_Y as usize] = 0.1 * (0.2 * t).cos();
            p.store.real[auv3::vr::TAU_D_N as usize] = 0.02 * (0.25 * t + ph).sin();
        }
        self.leader.step(h).unwrap();
        for (c, p) in self.ctrls.iter_mut().zip(self.plants.iter_mut()) {
            c.step(h).unwrap();
            p.step(h).unwrap();
        }
        self.time += h;
        self.exchange();
    }
}

/// Max over followers and over t >= t_from of |[rho_bar, alpha]|.
fn run(leader_of: &[usize], thetas: &[f64], gamma: f64, starts: &[(f64, f64, f64)]) -> (Vec<f64>, f64) {
    let mut f = Formation::new(leader_of, thetas, gamma, starts);
    let mut worst = vec![0.0_f64; leader_of.len()];
    while f.time < 120.0 {
        f.step(0.05);
        if f.time >= 80.0 {
            for (w, c) in worst.iter_mut().zip(&f.ctrls) {
                *w = w.max(c.real(vr::RHO_BAR).hypot(c.real(vr::ALPHA)));
            }
        }
    }
    let wn = f.ctrls.iter().map(|c| c.real(vr::W_HAT_NORM)).fold(0.0, f64::max);
    (worst, wn)
}

#[test]
fn series_and_parallel_converge_and_nn_shrinks_the_error_set() {
    let pi = std::f64::consts::PI;
    // L -> F1 -> F2 (series) and L -> F3, L -> F4 (parallel, port and starboard quarters).
    let leader_of = [0, 1, 0, 0];
    let thetas = [pi, pi, 0.75 * pi, -0.75 * pi];
    let starts = [
        (-5.0, 1.0, 0.2),
        (-10.0, -1.0, -0.1),
        (-3.0, 4.0, 0.0),
        (-4.0, -4.0, 0.3),
    ];
    let (nn, wn) = run(&leader_of, &thetas, 5.0, &starts);
    let (off, w0) = run(&leader_of, &thetas, 0.0, &starts);
    println!("with NN: |[rho_bar, alpha]| <= {nn:.4?} (|W_hat| {wn:.3}); Gamma = 0: {off:.4?} (|W_hat| {w0})");
    assert_eq!(w0, 0.0);
    // The seed's radius sqrt(2C/mu) with C >= sigma/2 |W*|^2 (|W*| ~ |W_hat| at the end, the
    // approximation error left out) and mu <= sigma / lambda_max(Gamma^-1) = sigma Gamma.
    let (sigma, gamma) = (0.01, 5.0);
    let radius = (2.0 * (sigma / 2.0 * wn * wn) / (sigma * gamma)).sqrt();
    println!("seed bound sqrt(2C/mu) >= {radius:.3}");
    assert!(nn.iter().all(|a| *a < radius));
    for (a, b) in nn.iter().zip(&off) {
        assert!(*a < 0.15, "error set with NN {a}");
        assert!(*b > 2.0 * a, "NN off {b} vs on {a}");
    }
}
