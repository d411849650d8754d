//! Reference trajectories through the model interface: analytic derivatives against finite
//! differences (here only), waypoints, optimality of the minimum-snap solution, the smoothed
//! seed-002 switch.

use super::*;
use fmu_export::{Instance, Logger, Table, describe};
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// A reference model with its configuration.
#[derive(Debug)]
struct Configured {
    m: Reference,
    cfg: Trajectory,
}

impl Configured {
    fn outputs(&mut self, s: &mut Store, t: f64) {
        self.m.outputs(&self.cfg, s, t);
    }
}

/// A reference model configured by `set`, initialized.
fn model(set: impl FnOnce(&mut Store)) -> Result<(Configured, Store, Logger), ModelError> {
    let table = Table::new(Reference::variables()).unwrap();
    let mut s = table.start_store();
    set(&mut s);
    let mut m = Reference::new(&s);
    let mut log = Logger::new(None, false);
    let mut ctx = Ctx {
        logger: &mut log,
        resources: None,
    };
    let cfg = Reference::configure(&s, &mut ctx)?;
    m.initialize(&cfg, &mut s, &mut ctx)?;
    Ok((Configured { m, cfg }, s, log))
}

/// All Real outputs at time `t`, as (name, vr) pairs in the order of `OUTPUT_CHAINS`.
fn outputs_at(m: &mut Configured, s: &mut Store, t: f64) -> Vec<f64> {
    m.outputs(s, t);
    s.real.clone()
}

/// (value, its time derivative) pairs of output value references: each chain element
/// differentiated must give the next.
fn chains() -> Vec<(u32, u32)> {
    use vr::*;
    let mut c = Vec::new();
    for i in 0..3 {
        c.push((P_D + i, V_D + i));
        c.push((V_D + i, A_D + i));
        c.push((A_D + i, J_D + i));
        c.push((J_D + i, S_D + i));
        c.push((B1D + i, B1D_DOT + i));
        c.push((B1D_DOT + i, B1D_DDOT + i));
    }
    c.push((PSI_D, PSI_D_DOT));
    c.push((PSI_D_DOT, PSI_D_DDOT));
    c
}

/// 8th-order central difference weights for the first derivative (offsets 1..=4).
const FD8: [f64; 4] = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];

/// Checks every chain at time `t` with step `h`; returns the worst relative error.
fn check_derivatives(m: &mut Configured, s: &mut Store, t: f64, h: f64) -> f64 {
    let at = outputs_at(m, s, t);
    let plus: Vec<Vec<f64>> = (1..=4).map(|k| outputs_at(m, s, t + k as f64 * h)).collect();
    let minus: Vec<Vec<f64>> = (1..=4).map(|k| outputs_at(m, s, t - k as f64 * h)).collect();
    let mut worst: f64 = 0.0;
    for (x, dx) in chains() {
        let (x, dx) = (x as usize, dx as usize);
        let fd: f64 = (0..4).map(|k| FD8[k] * (plus[k][x] - minus[k][x])).sum::<f64>() / h;
        let err = (fd - at[dx]).abs() / at[dx].abs().max(1.0);
        assert!(
            err < 1e-6,
            "t = {t}: d/dt of output vr {x} by finite differences {fd} vs analytic {} (vr {dx})",
            at[dx]
        );
        worst = worst.max(err);
    }
    worst
}

/// Times in `[a, b]` at least `gap` away from every point of `avoid`.
fn samples(a: f64, b: f64, n: usize, avoid: &[f64], gap: f64) -> Vec<f64> {
    (0..n)
        .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
        .filter(|t| avoid.iter().all(|p| (t - p).abs() > gap))
        .collect()
}

const H: f64 = 1e-3;

#[test]
fn analytic_derivatives_match_finite_differences_for_every_trajectory() {
    let waypoints = "0, 0,0,0, 0; 1.5, 1,0.5,-1, 0.5; 4, 2,2,-1.5, 2; 4.7, 1.5,3,-1, 2.5; 8, 0,0,-1, 7";
    let cases: Vec<(i32, Vec<f64>)> = vec![
        (0, samples(0.0, 5.0, 11, &[], 0.0)),
        (1, samples(0.0, 10.0, 101, &[], 0.0)),
        (2, samples(0.0, 10.0, 101, &[], 0.0)),
        // the blend's snap has a kink at 30 and 32: keep the stencil off them
        (3, samples(25.0, 45.0, 201, &[30.0, 32.0], 5.0 * H)),
        // the snap steps to zero at the first and last waypoint
        (4, samples(-1.0, 9.0, 201, &[0.0, 8.0], 5.0 * H)),
    ];
    for (traj, times) in cases {
        let (mut m, mut s, _) = model(|s| {
            s.integer[vr::TRAJECTORY as usize] = traj;
            s.set_vec3(vr::P_SET, [1.0, -2.0, -3.0]);
            s.real[vr::PSI_SET as usize] = 0.7;
            s.string[vr::WAYPOINTS as usize] = waypoints.into();
        })
        .unwrap();
        let mut worst: f64 = 0.0;
        for &t in &times {
            worst = worst.max(check_derivatives(&mut m, &mut s, t, H));
        }
        println!(
            "trajectory {traj}: worst relative derivative error {worst:.2e} over {} times",
            times.len()
        );
    }
}

#[test]
fn lee_helix_and_heading_are_the_papers() {
    let (mut m, mut s, _) = model(|_| {}).unwrap();
    for &t in &[0.0, 0.3, 1.0, 2.7] {
        m.outputs(&mut s, t);
        let p = s.vec3(vr::P_D);
        assert_eq!(p, [0.4 * t, 0.4 * (PI * t).sin(), 0.6 * (PI * t).cos()]);
        let b = s.vec3(vr::B1D);
        assert!((b[0] - (PI * t).cos()).abs() < 1e-15 && (b[1] - (PI * t).sin()).abs() < 1e-15 && b[2] == 0.0);
        assert_eq!(s.real[vr::PSI_D_DOT as usize], PI);
    }
}

#[test]
fn seed001_helix_values() {
    let (mut m, mut s, _) = model(|s| {
        s.integer[vr::TRAJECTORY as usize] = 2;
        s.real[vr::PSI_SET as usize] = 0.25;
    })
    .unwrap();
    m.outputs(&mut s, 2.0);
    assert_eq!(s.vec3(vr::P_D), [0.8, 0.4 * 2f64.cos(), 0.6 * 2f64.sin()]);
    assert_eq!(s.vec3(vr::V_D), [0.4, -0.4 * 2f64.sin(), 0.6 * 2f64.cos()]);
    assert_eq!(s.real[vr::PSI_D as usize], 0.25);
    assert_eq!(s.vec3(vr::B1D_DOT), [0.0, 0.0, 0.0]);
}

/// Outputs left and right of `t` (at `t -+ eps`).
fn limits(m: &mut Configured, s: &mut Store, t: f64, eps: f64) -> (Vec<f64>, Vec<f64>) {
    (outputs_at(m, s, t - eps), outputs_at(m, s, t + eps))
}

#[test]
fn seed002_switch_is_smooth_to_snap_and_exact_outside_the_blend() {
    use vr::*;
    let (mut m, mut s, _) = model(|s| s.integer[TRAJECTORY as usize] = 3).unwrap();
    let all: Vec<u32> = (P_D..=PSI_D_DDOT).collect();
    for t in [30.0, 32.0] {
        let (l, r) = limits(&mut m, &mut s, t, 1e-9);
        for &k in &all {
            let d = (l[k as usize] - r[k as usize]).abs();
            assert!(d < 1e-6, "output vr {k} jumps by {d} at t = {t}");
        }
    }
    // before: the paper's hover; after the blend: the paper's circle, exactly
    m.outputs(&mut s, 29.0);
    assert_eq!(s.vec3(P_D), [0.0, 0.0, -0.75]);
    assert_eq!(s.vec3(S_D), [0.0, 0.0, 0.0]);
    assert_eq!(s.real[PSI_D as usize], PI / 2.0);
    let t = 40.0;
    let x = 0.5 * (t - 30.0);
    m.outputs(&mut s, t);
    let p = s.vec3(P_D);
    let expect = [x.sin(), 1.0 - x.cos(), -0.8 + 0.5 * (x.cos() - 1.0)];
    for i in 0..3 {
        assert!((p[i] - expect[i]).abs() < 1e-15, "{p:?} vs {expect:?}");
    }
    let psi = PI / 2.0 - 25.0 * PI / 180.0 * (0.3 * (t - 30.0)).sin();
    assert!((s.real[PSI_D as usize] - psi).abs() < 1e-15);
    // the unsmoothed paper trajectory jumps; the same check catches it
    let (mut raw, mut s2, log) = model(|s| {
        s.integer[TRAJECTORY as usize] = 3;
        s.real[BLEND_TIME as usize] = 0.0;
    })
    .unwrap();
    assert!(log.recent.iter().any(|m| m.contains("blend_time = 0")));
    let (l, r) = limits(&mut raw, &mut s2, 30.0, 1e-9);
    assert!((l[P_D as usize + 2] - r[P_D as usize + 2]).abs() > 0.049);
    assert!((l[V_D as usize] - r[V_D as usize]).abs() > 0.49);
}

#[test]
fn smooth_step_is_c4_and_symmetric() {
    use trajectory::smooth_step;
    for &x in &[0.1, 0.25, 0.5, 0.8] {
        let a = smooth_step(x);
        let b = smooth_step(1.0 - x);
        assert!((a[0] + b[0] - 1.0).abs() < 1e-12, "{} {}", a[0], b[0]);
        assert!((a[1] - b[1]).abs() < 1e-12);
    }
    // derivatives 1..4 vanish at both ends: sigma^(k)(x) = O(x^(5-k)) near 0
    let e = 1e-4;
    let lo = smooth_step(e);
    let hi = smooth_step(1.0 - e);
    for k in 1..5 {
        let bound = 200.0 * 126.0 * e.powi(5 - k as i32) * (5..=9).map(|n| n as f64).product::<f64>();
        assert!(
            lo[k].abs() < bound && hi[k].abs() < bound,
            "k = {k}: {} {}",
            lo[k],
            hi[k]
        );
    }
    assert_eq!(smooth_step(0.0), [0.0; 5]);
    assert_eq!(smooth_step(1.0), [1.0, 0.0, 0.0, 0.0, 0.0]);
    assert!((smooth_step(0.5)[0] - 0.5).abs() < 1e-15);
}

const WAYPOINTS: &str = "0, 0,0,0, 0; 1, 1,0,-1, 0.5; 3, 2,2,-1.5, 2; 3.5, 1.5,3,-1, 2.5; 6, 0,0,-1, 7;";

#[test]
fn waypoints_are_passed_exactly_with_zero_end_derivatives() {
    let wps = minsnap::parse_waypoints(WAYPOINTS).unwrap();
    assert_eq!(wps.len(), 5);
    let ms = MinSnap::new(&wps).unwrap();
    for (i, w) in wps.iter().enumerate() {
        let (y, before) = (ms.eval(w.t), ms.eval(w.t - 1e-12));
        for (c, ((jet, left), x)) in y.iter().zip(&before).zip(w.x).enumerate() {
            if i + 1 < wps.len() {
                assert_eq!(jet[0], x, "t = {}: channel {c}", w.t);
            }
            assert!((jet[0] - x).abs() < 1e-12, "t = {}: channel {c} {} vs {x}", w.t, jet[0]);
            // approached from the left too (end of the previous segment)
            assert!(
                (left[0] - x).abs() < 1e-10,
                "t = {}- : channel {c} {} vs {x}",
                w.t,
                left[0]
            );
        }
    }
    for t in [0.0, 6.0] {
        for (c, jet) in ms.eval(t).iter().enumerate() {
            for (d, v) in jet.iter().enumerate().take(4).skip(1) {
                assert!(v.abs() < 1e-11, "t = {t}: channel {c} derivative {d} = {v}");
            }
        }
    }
    // held outside [t0, tN]
    assert_eq!(ms.eval(-1.0)[0], [0.0; 5]);
    assert_eq!(ms.eval(7.0)[3], [7.0, 0.0, 0.0, 0.0, 0.0]);
    // and through the model, the defaults
    let (mut m, mut s, _) = model(|s| s.integer[vr::TRAJECTORY as usize] = 4).unwrap();
    m.outputs(&mut s, 6.0);
    let p = s.vec3(vr::P_D);
    assert!((p[0] - 2.0).abs() < 1e-12 && (p[1] - 2.0).abs() < 1e-12 && (p[2] + 1.5).abs() < 1e-12);
}

/// `k!/(k-n)!`.
fn ff(k: usize, n: usize) -> f64 {
    if n > k {
        0.0
    } else {
        ((k - n + 1)..=k).map(|x| x as f64).product()
    }
}

#[test]
fn minimum_snap_solution_is_the_qp_optimum() {
    // Independent check: solve the QP "min sum of integral snap^2 s.t. waypoints, zero
    // vel/acc/jerk at the ends, continuity up to snap" by its KKT system and compare.
    let wps = minsnap::parse_waypoints(WAYPOINTS).unwrap();
    let ms = MinSnap::new(&wps).unwrap();
    let n = wps.len() - 1;
    let dur: Vec<f64> = wps.windows(2).map(|w| w[1].t - w[0].t).collect();
    let nv = 8 * n;
    // cost: segment i contributes T_i^-7 * c^T H c in normalised time
    let mut q = DMatrix::<f64>::zeros(nv, nv);
    for i in 0..n {
        for k in 4..8 {
            for l in 4..8 {
                q[(8 * i + k, 8 * i + l)] = ff(k, 4) * ff(l, 4) / (k + l - 7) as f64 / dur[i].powi(7);
            }
        }
    }
    // constraint rows: sparse (column, value) entries and the right-hand side per channel
    type Row = (Vec<(usize, f64)>, [f64; 4]);
    let mut rows: Vec<Row> = Vec::new();
    for i in 0..n {
        rows.push((vec![(8 * i, 1.0)], wps[i].x));
        rows.push(((0..8).map(|k| (8 * i + k, 1.0)).collect(), wps[i + 1].x));
    }
    for d in 1..=3 {
        rows.push((vec![(d, ff(d, d) / dur[0].powi(d as i32))], [0.0; 4]));
        rows.push((
            (d..8)
                .map(|k| (8 * (n - 1) + k, ff(k, d) / dur[n - 1].powi(d as i32)))
                .collect(),
            [0.0; 4],
        ));
    }
    for j in 1..n {
        for d in 1..=4 {
            let mut r: Vec<(usize, f64)> = (d..8)
                .map(|k| (8 * (j - 1) + k, ff(k, d) / dur[j - 1].powi(d as i32)))
                .collect();
            r.push((8 * j + d, -ff(d, d) / dur[j].powi(d as i32)));
            rows.push((r, [0.0; 4]));
        }
    }
    let nc = rows.len();
    assert_eq!(nc, 6 * n + 2);
    let mut kkt = DMatrix::<f64>::zeros(nv + nc, nv + nc);
    let mut rhs = DMatrix::<f64>::zeros(nv + nc, 4);
    kkt.view_mut((0, 0), (nv, nv)).copy_from(&(q * 2.0));
    for (r, (entries, b)) in rows.iter().enumerate() {
        for &(col, v) in entries {
            kkt[(nv + r, col)] = v;
            kkt[(col, nv + r)] = v;
        }
        for c in 0..4 {
            rhs[(nv + r, c)] = b[c];
        }
    }
    let sol = kkt.lu().solve(&rhs).expect("KKT system solvable");
    let mut worst: f64 = 0.0;
    for i in 0..n {
        for c in 0..4 {
            let coef = ms.coefficients(i, c);
            for k in 0..8 {
                let d = (coef[k] - sol[(8 * i + k, c)]).abs() / sol[(8 * i + k, c)].abs().max(1.0);
                worst = worst.max(d);
            }
        }
    }
    println!("minimum snap vs KKT solution of the QP: worst relative coefficient difference {worst:.2e}");
    assert!(worst < 1e-8, "{worst}");
    // and the optimum has continuous 5th and 6th derivatives (natural conditions)
    for w in &wps[1..n] {
        let (l, r) = (ms.eval(w.t - 1e-9), ms.eval(w.t + 1e-9));
        for c in 0..4 {
            assert!((l[c][4] - r[c][4]).abs() < 1e-5, "snap continuous at {}", w.t);
        }
    }
}

#[test]
fn bad_parameters_are_refused_with_their_name() {
    let e = model(|s| s.integer[vr::TRAJECTORY as usize] = 7).unwrap_err();
    assert!(e.to_string().contains("trajectory = 7"), "{e}");
    for (text, what) in [
        ("0,0,0,0,0", "at least 2"),
        ("0,0,0,0,0; 1,1,1,1", "expected 5"),
        ("0,0,0,0,0; 0,1,1,1,0", "increase strictly"),
        ("0,0,0,0,0; 1,x,1,1,0", "field 2"),
        ("0,0,0,0,0; 1,inf,1,1,0", "not finite"),
    ] {
        let e = model(|s| {
            s.integer[vr::TRAJECTORY as usize] = 4;
            s.string[vr::WAYPOINTS as usize] = text.into();
        })
        .unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("waypoints") && msg.contains(what), "{text}: {msg}");
    }
    let e = model(|s| {
        s.integer[vr::TRAJECTORY as usize] = 3;
        s.real[vr::BLEND_TIME as usize] = -1.0;
    })
    .unwrap_err();
    assert!(e.to_string().contains("blend_time"), "{e}");
}

#[test]
fn serialized_state_restores_a_minimum_snap_instance() {
    let guid = describe::describe::<Reference>().unwrap().guid;
    let mut inst = Instance::<Reference>::new("ref", &guid, None, Logger::new(None, false)).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization().unwrap();
    inst.set_integer(&[vr::TRAJECTORY], &[4]).unwrap();
    inst.set_string(&[vr::WAYPOINTS], &[WAYPOINTS]).unwrap();
    inst.exit_initialization().unwrap();
    inst.do_step(0.0, 1.25).unwrap();
    let bytes = inst.serialize(&inst.snapshot());
    let vrs: Vec<u32> = (vr::P_D..=vr::PSI_D_DDOT).collect();
    let mut before = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut before).unwrap();
    inst.do_step(1.25, 1.0).unwrap();
    let core = inst.deserialize(&bytes).unwrap();
    inst.restore(&core);
    let mut after = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut after).unwrap();
    assert_eq!(before, after);
    inst.do_step(1.25, 1.0).unwrap();
    inst.get_real(&vrs, &mut after).unwrap();
    let direct = MinSnap::new(&minsnap::parse_waypoints(WAYPOINTS).unwrap())
        .unwrap()
        .eval(2.25);
    assert!((after[0] - direct[0][0]).abs() < 1e-15);
}
