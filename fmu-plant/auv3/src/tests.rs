//! Physics of the 3-DOF plant through the model interface (no FFI).

use super::*;

type Sim = fmu_export::local::Local<Auv3>;

fn run(sim: &mut Sim, seconds: f64) {
    for _ in 0..(seconds / 0.05).round() as usize {
        sim.step(0.05).unwrap();
    }
}

/// Records `n` samples of (x, y, v_north, v_east) over `seconds`.
fn track(sim: &mut Sim, seconds: f64, n: usize) -> Vec<[f64; 4]> {
    let k = ((seconds / 0.05) / n as f64).round() as usize;
    (0..n)
        .map(|_| {
            for _ in 0..k {
                sim.step(0.05).unwrap();
            }
            [
                sim.real(vr::X),
                sim.real(vr::Y),
                sim.real(vr::V_NORTH),
                sim.real(vr::V_EAST),
            ]
        })
        .collect()
}

/// In a steady turn with rate r the centre is p + (-v_east, v_north)/r and the radius U/|r|.
fn check_circle(points: &[[f64; 4]], r: f64, u_total: f64, tol: f64) {
    let c0 = [points[0][0] - points[0][3] / r, points[0][1] + points[0][2] / r];
    for p in points {
        let c = [p[0] - p[3] / r, p[1] + p[2] / r];
        assert!(
            (c[0] - c0[0]).abs() < tol && (c[1] - c0[1]).abs() < tol,
            "centre moved: {c:?} vs {c0:?}"
        );
        let rad = (p[0] - c0[0]).hypot(p[1] - c0[1]);
        assert!(
            (rad - u_total / r.abs()).abs() < tol,
            "radius {rad} vs U/|r| = {}",
            u_total / r.abs()
        );
    }
}

#[test]
fn formation_set_turning_circle_matches_the_steady_state_balance() {
    // steady: u = X / (d11 + m11 m22 r^2 / d22), v = -m11 u r / d22,
    //         N = d33 r + (m11 - m22) m11 u^2 r / d22
    let (m11, m22, d11, d22, d33) = (1.412, 1.982, 3.436, 12.99, 0.864);
    let (x, n) = (3.436, 0.3);
    let u_of = |r: f64| x / (d11 + m11 * m22 * r * r / d22);
    let f = |r: f64| {
        let u = u_of(r);
        d33 * r + (m11 - m22) * m11 * u * u * r / d22 - n
    };
    let (mut lo, mut hi) = (0.0, 5.0);
    assert!(f(lo) < 0.0 && f(hi) > 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 { lo = mid } else { hi = mid }
    }
    let r = 0.5 * (lo + hi);
    let u = u_of(r);
    let v = -m11 * u * r / d22;
    let mut sim = Sim::new(|s| {
        s.real[vr::TAU_X as usize] = x;
        s.real[vr::TAU_N as usize] = n;
    })
    .unwrap();
    run(&mut sim, 60.0);
    for (vr, e) in [(vr::U, u), (vr::V, v), (vr::R, r)] {
        assert!((sim.real(vr) - e).abs() < 1e-9, "{} vs {e}", sim.real(vr));
    }
    assert!(r > 0.0, "N > 0 turns to starboard");
    // one full revolution traces the circle of radius U/r about a fixed centre
    let pts = track(&mut sim, 2.0 * std::f64::consts::PI / r, 50);
    check_circle(&pts, r, u.hypot(v), 1e-6);
    // sideslip: the velocity points inside the turn of the bow, v < 0 for r > 0
    assert!(v < 0.0);
}

#[test]
fn cybership_ii_turning_circle_is_steady_and_consistent() {
    let mut sim = Sim::new(|s| {
        s.integer[vr::DATA_SET as usize] = 1;
        s.real[vr::TAU_X as usize] = 2.0;
        s.real[vr::TAU_N as usize] = 0.5;
    })
    .unwrap();
    run(&mut sim, 120.0);
    let (u, v, r) = (sim.real(vr::U), sim.real(vr::V), sim.real(vr::R));
    assert!(sim.real(vr::U_DOT).abs() < 1e-9 && sim.real(vr::V_DOT).abs() < 1e-9 && sim.real(vr::R_DOT).abs() < 1e-9);
    assert!(u > 0.0 && r > 0.0, "u = {u}, r = {r}");
    // the steady state solves the CyberShip II balance tau = C(nu) nu + D(nu) nu
    let ship = Ship3::cybership2();
    let nu = Vector3::new(u, v, r);
    let bal = ship.coriolis(&nu) * nu + ship.damping_matrix(&nu) * nu;
    assert!((bal - Vector3::new(2.0, 0.0, 0.5)).amax() < 1e-8, "{bal}");
    let pts = track(&mut sim, 2.0 * std::f64::consts::PI / r, 40);
    check_circle(&pts, r, u.hypot(v), 1e-6);
    // mirrored moment, mirrored turn
    let mut m = Sim::new(|s| {
        s.integer[vr::DATA_SET as usize] = 1;
        s.real[vr::TAU_X as usize] = 2.0;
        s.real[vr::TAU_N as usize] = -0.5;
    })
    .unwrap();
    run(&mut m, 120.0);
    assert!((m.real(vr::R) + r).abs() < 1e-9 && (m.real(vr::V) + v).abs() < 1e-9 && (m.real(vr::U) - u).abs() < 1e-9);
}

#[test]
fn unforced_energy_decays_for_both_data_sets() {
    for set in [0, 1] {
        let mut sim = Sim::new(|s| {
            s.integer[vr::DATA_SET as usize] = set;
            s.real[vr::U0 as usize] = 1.5;
            s.real[vr::V0 as usize] = -0.4;
            s.real[vr::R0 as usize] = 0.8;
        })
        .unwrap();
        let e0 = sim.real(vr::ENERGY);
        let mut prev = e0;
        for _ in 0..2000 {
            sim.step(0.05).unwrap();
            let e = sim.real(vr::ENERGY);
            assert!(e <= prev + 1e-14, "set {set}: {prev} -> {e}");
            prev = e;
        }
        assert!(prev < 1e-3 * e0, "set {set}: {e0} -> {prev}");
    }
}

#[test]
fn disturbances_act_like_forces_in_their_frames() {
    let traj = |set: &dyn Fn(&mut Store)| {
        let mut sim = Sim::new(|s| {
            s.real[vr::PSI0 as usize] = std::f64::consts::FRAC_PI_2; // heading east
            s.real[vr::TAU_N as usize] = 0.05;
            set(s);
        })
        .unwrap();
        run(&mut sim, 10.0);
        [vr::X, vr::Y, vr::PSI, vr::U, vr::V, vr::R].map(|v| sim.real(v))
    };
    // a body-frame disturbance acts exactly like the same control force, while turning too
    let a = traj(&|s| s.real[vr::TAU_X as usize] = 1.0);
    let b = traj(&|s| s.real[vr::TAU_D_X as usize] = 1.0);
    assert_eq!(a, b);
    // a world-frame force east on a vehicle heading east (no yaw moment, so the heading stays
    // east) acts like a forward body-frame force
    let c = {
        let mut sim = Sim::new(|s| {
            s.real[vr::PSI0 as usize] = std::f64::consts::FRAC_PI_2;
            s.real[vr::B_E as usize] = 1.0;
        })
        .unwrap();
        run(&mut sim, 10.0);
        [vr::X, vr::Y, vr::PSI, vr::U, vr::V, vr::R].map(|v| sim.real(v))
    };
    let d = {
        let mut sim = Sim::new(|s| {
            s.real[vr::PSI0 as usize] = std::f64::consts::FRAC_PI_2;
            s.real[vr::TAU_X as usize] = 1.0;
        })
        .unwrap();
        run(&mut sim, 10.0);
        [vr::X, vr::Y, vr::PSI, vr::U, vr::V, vr::R].map(|v| sim.real(v))
    };
    for k in 0..6 {
        assert!((c[k] - d[k]).abs() < 1e-12, "{k}: {} vs {}", c[k], d[k]);
    }
    // x over ground: heading east, moving east
    assert!(c[1] > 1.0 && c[0].abs() < 1e-9);
}

#[test]
fn seed_equations_of_the_diagonal_set() {
    let (u, v, r, x, n) = (0.7, -0.2, 0.3, 1.0, -0.1);
    let sim = Sim::new(|s| {
        s.real[vr::U0 as usize] = u;
        s.real[vr::V0 as usize] = v;
        s.real[vr::R0 as usize] = r;
        s.real[vr::TAU_X as usize] = x;
        s.real[vr::TAU_N as usize] = n;
    })
    .unwrap();
    let (m11, m22, m33, d11, d22, d33) = (1.412, 1.982, 0.354, 3.436, 12.99, 0.864);
    let e = [
        m22 / m11 * v * r - d11 / m11 * u + x / m11,
        -m11 / m22 * u * r - d22 / m22 * v,
        (m11 - m22) / m33 * u * v - d33 / m33 * r + n / m33,
    ];
    let got = [sim.real(vr::U_DOT), sim.real(vr::V_DOT), sim.real(vr::R_DOT)];
    for k in 0..3 {
        assert!((got[k] - e[k]).abs() < 1e-14, "{k}");
    }
    assert!(
        Sim::new(|s| s.integer[vr::DATA_SET as usize] = 2)
            .unwrap_err()
            .to_string()
            .contains("data_set = 2")
    );
}

#[test]
fn unforced_vehicle_drifts_exactly_with_the_current() {
    let (vn, ve, psi0) = (0.3, -0.2, 0.4);
    let mut sim = Sim::new(|s| {
        s.real[vr::PSI0 as usize] = psi0;
        s.real[vr::X0 as usize] = 1.0;
        s.real[vr::V_C_N as usize] = vn;
        s.real[vr::V_C_E as usize] = ve;
    })
    .unwrap();
    run(&mut sim, 20.0);
    let (s, c) = psi0.sin_cos();
    let want = [
        (vr::X, 1.0 + vn * 20.0),
        (vr::Y, ve * 20.0),
        (vr::PSI, psi0),
        (vr::U, c * vn + s * ve),
        (vr::V, -s * vn + c * ve),
        (vr::R, 0.0),
        (vr::V_NORTH, vn),
        (vr::V_EAST, ve),
        (vr::U_R, 0.0),
        (vr::V_R, 0.0),
        (vr::ENERGY, 0.0),
        (vr::U_DOT, 0.0),
        (vr::V_DOT, 0.0),
    ];
    for (v, e) in want {
        assert!((sim.real(v) - e).abs() < 1e-12, "vr {v}: {} vs {e}", sim.real(v));
    }
}

#[test]
fn current_only_adds_its_drift_to_the_relative_motion() {
    // relative dynamics do not see a constant current: p_c(t) = p_0(t) + v_c t, nu_r equal,
    // nu = nu_r + R^T v_c, v_world = R nu_r + v_c, nu_dot = nu_r_dot + r [c2, -c1]
    let (vn, ve) = (-0.25, 0.15);
    let sim = |cur: bool| {
        let mut sim = Sim::new(|s| {
            s.real[vr::TAU_X as usize] = 2.0;
            s.real[vr::TAU_N as usize] = 0.08;
            s.real[vr::U0 as usize] = 0.5;
            if cur {
                s.real[vr::V_C_N as usize] = vn;
                s.real[vr::V_C_E as usize] = ve;
            }
        })
        .unwrap();
        run(&mut sim, 15.0);
        sim
    };
    let (a, b) = (sim(false), sim(true));
    assert!((b.real(vr::X) - a.real(vr::X) - vn * 15.0).abs() < 1e-9);
    assert!((b.real(vr::Y) - a.real(vr::Y) - ve * 15.0).abs() < 1e-9);
    for v in [vr::PSI, vr::R, vr::U_R, vr::V_R, vr::R_DOT, vr::ENERGY] {
        assert!((b.real(v) - a.real(v)).abs() < 1e-12, "vr {v}");
    }
    let psi = b.real(vr::PSI);
    let (s, c) = psi.sin_cos();
    let cb = [c * vn + s * ve, -s * vn + c * ve];
    assert!((b.real(vr::U) - a.real(vr::U) - cb[0]).abs() < 1e-12);
    assert!((b.real(vr::V) - a.real(vr::V) - cb[1]).abs() < 1e-12);
    assert!((b.real(vr::V_NORTH) - a.real(vr::V_NORTH) - vn).abs() < 1e-12);
    assert!((b.real(vr::V_EAST) - a.real(vr::V_EAST) - ve).abs() < 1e-12);
    let r = b.real(vr::R);
    assert!((b.real(vr::U_DOT) - a.real(vr::U_DOT) - r * cb[1]).abs() < 1e-12);
    assert!((b.real(vr::V_DOT) - a.real(vr::V_DOT) + r * cb[0]).abs() < 1e-12);
    // without current nu_r = nu
    assert_eq!(a.real(vr::U_R), a.real(vr::U));
    assert_eq!(a.real(vr::V_R), a.real(vr::V));
}

#[test]
fn feedthrough_declarations_match_with_current() {
    let mut sim = Sim::new(|s| {
        s.real[vr::PSI0 as usize] = 0.7;
        s.real[vr::U0 as usize] = 0.4;
        s.real[vr::R0 as usize] = 0.1;
        s.real[vr::V_C_N as usize] = 0.2;
        s.real[vr::V_C_E as usize] = -0.1;
        s.real[vr::TAU_X as usize] = 1.0;
    })
    .unwrap();
    sim.step(0.5).unwrap();
    // nu_dot declares every input (each one moves some component)
    sim.check_feedthrough(&["nu_dot"]);
}
