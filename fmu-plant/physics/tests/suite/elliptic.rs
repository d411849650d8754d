//! Jacobi elliptic functions and K(m) against independent quadrature and identities.

use std::f64::consts::{FRAC_PI_2, PI};

use crate::common::Rng;
use plant_physics::elliptic::{ellip_k, sn_cn_dn};

/// Incomplete elliptic integral F(phi|m) by composite Simpson (independent of the AGM code).
fn f_incomplete(phi: f64, m: f64, n: usize) -> f64 {
    let f = |t: f64| 1.0 / (1.0 - m * t.sin().powi(2)).sqrt();
    let h = phi / n as f64;
    let mut s = f(0.0) + f(phi);
    for i in 1..n {
        s += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

/// K(m) by the trapezoidal rule, spectrally accurate for this smooth periodic integrand.
fn k_trapezoid(m: f64, n: usize) -> f64 {
    let h = FRAC_PI_2 / n as f64;
    let f = |t: f64| 1.0 / (1.0 - m * t.sin().powi(2)).sqrt();
    let mut s = 0.5 * (f(0.0) + f(FRAC_PI_2));
    for i in 1..n {
        s += f(i as f64 * h);
    }
    s * h
}

#[test]
fn complete_integral_k() {
    assert_eq!(ellip_k(0.0), FRAC_PI_2);
    // K(1/2) = Gamma(1/4)^2 / (4 sqrt(pi)).
    let gamma_quarter = 3.625_609_908_221_908_f64;
    let k_half = gamma_quarter * gamma_quarter / (4.0 * PI.sqrt());
    assert!((ellip_k(0.5) - k_half).abs() < 2e-15, "{} vs {k_half}", ellip_k(0.5));
    for m in [1e-6, 0.1, 0.3, 0.7, 0.9, 0.99, 0.999, 0.985_685] {
        let q = k_trapezoid(m, 4000);
        assert!((ellip_k(m) - q).abs() < 4e-15 * q, "m {m}: {} vs {q}", ellip_k(m));
    }
    // Logarithmic singularity: K ~ ln(4/k') as m -> 1.
    // (1 - m for the m actually represented; the next term is (ln(4/k') - 1) m'/4 ~ 4e-14.)
    let m = 1.0 - 1e-14;
    let mc = 1.0 - m;
    assert!((ellip_k(m) - (4.0 / mc.sqrt()).ln()).abs() < 1e-13, "{}", ellip_k(m));
    assert_eq!(ellip_k(1.0), f64::INFINITY);
    assert!(ellip_k(1.5).is_nan());
    // Negative parameters are allowed for K.
    assert!((ellip_k(-1.0) - k_trapezoid(-1.0, 200)).abs() < 1e-14);
}

#[test]
fn sn_inverts_the_incomplete_integral() {
    for m in [0.0, 0.2, 0.5, 0.8, 0.95, 0.985_685] {
        for phi in [0.1, 0.7, 1.2, 1.5, 2.5, 4.0, 7.0] {
            let u = f_incomplete(phi, m, 20_000);
            let (sn, cn, dn) = sn_cn_dn(u, m);
            let tol = 2e-13;
            assert!(
                (sn - phi.sin()).abs() < tol,
                "m {m} phi {phi}: sn {sn} vs {}",
                phi.sin()
            );
            assert!((cn - phi.cos()).abs() < tol, "m {m} phi {phi}: cn {cn}");
            let dn_ref = (1.0 - m * phi.sin().powi(2)).sqrt();
            assert!((dn - dn_ref).abs() < tol, "m {m} phi {phi}: dn {dn} vs {dn_ref}");
        }
    }
}

#[test]
fn special_values_at_quarter_and_half_periods() {
    for m in [0.1, 0.5, 0.9, 0.99, 0.985_685, 1.0 - 1e-10] {
        let k = ellip_k(m);
        let kc = (1.0 - m).sqrt();
        let (s, c, d) = sn_cn_dn(k, m);
        assert!((s - 1.0).abs() < 1e-15 && c.abs() < 1e-14 * k, "m {m}: {s} {c}");
        assert!((d - kc).abs() < 1e-14 * (1.0 / kc).min(1e3), "m {m}: dn(K) {d} vs {kc}");
        // sn(K/2) = 1/sqrt(1 + k'), cn(K/2) = sqrt(k'/(1 + k')), dn(K/2) = sqrt(k').
        let (s, c, d) = sn_cn_dn(0.5 * k, m);
        assert!((s - 1.0 / (1.0 + kc).sqrt()).abs() < 1e-15 * k);
        assert!((c - (kc / (1.0 + kc)).sqrt()).abs() < 1e-14 * k);
        assert!((d - kc.sqrt()).abs() < 1e-14 * k / kc.sqrt());
        // Periodicity: sn and cn have period 4K, dn 2K; sn(u + 2K) = -sn(u).
        let u = 0.37;
        let (s0, c0, d0) = sn_cn_dn(u, m);
        let (s4, c4, _) = sn_cn_dn(u + 4.0 * k, m);
        let (s2, _, d2) = sn_cn_dn(u + 2.0 * k, m);
        assert!((s4 - s0).abs() < 1e-13 * k && (c4 - c0).abs() < 1e-13 * k);
        assert!((s2 + s0).abs() < 1e-13 * k && (d2 - d0).abs() < 1e-13 * k);
    }
}

#[test]
fn identities_derivatives_and_limits() {
    let mut rng = Rng::new(31);
    for _ in 0..2000 {
        let m = rng.unit();
        let u = rng.uniform(-30.0, 30.0);
        let (s, c, d) = sn_cn_dn(u, m);
        assert!((s * s + c * c - 1.0).abs() < 1e-14);
        assert!((d * d + m * s * s - 1.0).abs() < 1e-14);
        assert!(d > 0.0);
        // d sn/du = cn dn, d cn/du = -sn dn, d dn/du = -m sn cn (4th-order central difference).
        let h = 1e-3;
        let fd =
            |g: &dyn Fn(f64) -> f64| (8.0 * (g(u + h) - g(u - h)) - (g(u + 2.0 * h) - g(u - 2.0 * h))) / (12.0 * h);
        let dsn = fd(&|x| sn_cn_dn(x, m).0);
        let dcn = fd(&|x| sn_cn_dn(x, m).1);
        let ddn = fd(&|x| sn_cn_dn(x, m).2);
        assert!((dsn - c * d).abs() < 1e-9, "m {m} u {u}");
        assert!((dcn + s * d).abs() < 1e-9);
        assert!((ddn + m * s * c).abs() < 1e-9);
        // Odd/even.
        let (sm, cm, dm) = sn_cn_dn(-u, m);
        assert!((sm + s).abs() < 1e-15 && (cm - c).abs() < 1e-15 && (dm - d).abs() < 1e-15);
    }
    let (s, c, d) = sn_cn_dn(0.8, 0.0);
    assert_eq!((s, c, d), (0.8f64.sin(), 0.8f64.cos(), 1.0));
    let (s, c, d) = sn_cn_dn(0.8, 1.0);
    assert!((s - 0.8f64.tanh()).abs() < 1e-16 && (c - 1.0 / 0.8f64.cosh()).abs() < 1e-16 && c == d);
    // Continuity at the m -> 0 and m -> 1 ends.
    let (s, _, _) = sn_cn_dn(0.8, 1e-12);
    assert!((s - 0.8f64.sin()).abs() < 1e-12);
    let (s, c, _) = sn_cn_dn(0.8, 1.0 - 1e-13);
    assert!((s - 0.8f64.tanh()).abs() < 1e-12 && (c - 1.0 / 0.8f64.cosh()).abs() < 1e-12);
    assert!(sn_cn_dn(1.0, 1.1).0.is_nan() && sn_cn_dn(1.0, -0.1).1.is_nan());
    assert!(sn_cn_dn(f64::NAN, 0.5).2.is_nan());
}
