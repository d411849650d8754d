//! Ground and ceiling effect ratios against hand-evaluated formulas.

use plant_physics::ground_effect::*;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-14 * b.abs()
}

#[test]
fn cheeseman_bennett_values() {
    let r = 0.1;
    // z = R: (1/4)^2 = 1/16 -> 16/15. z = 2R: 1/64 -> 64/63 (seed 004: "1.016").
    // z = R/2 (validity limit): 1/4 -> 4/3.
    for (z, want) in [
        (0.1, 16.0 / 15.0),
        (0.2, 64.0 / 63.0),
        (0.05, 4.0 / 3.0),
        (0.4, 256.0 / 255.0),
    ] {
        let e = cheeseman_bennett(z, r, DEFAULT_MAX_RATIO);
        assert!(close(e.ratio, want) && !e.clamped, "{z}: {e:?}");
    }
    assert!((cheeseman_bennett(0.2, 0.1, 2.0).ratio - 1.016).abs() < 5e-4);
    // Far away -> 1.
    let far = cheeseman_bennett(1e4, r, DEFAULT_MAX_RATIO);
    assert!((far.ratio - 1.0 - 6.25e-12).abs() < 1e-15 && !far.clamped, "{far:?}");
    assert_eq!(cheeseman_bennett(f64::INFINITY, r, 2.0).ratio, 1.0);
}

#[test]
fn cheeseman_bennett_clamps_near_the_singularity() {
    let r = 0.1;
    // Ratio 2 is reached at z = R/(2 sqrt 2) = 0.0353553...
    let z2 = r / (2.0 * 2f64.sqrt());
    let above = cheeseman_bennett(z2 * (1.0 + 1e-9), r, 2.0);
    assert!(!above.clamped && above.ratio < 2.0 && above.ratio > 1.999_999);
    let below = cheeseman_bennett(z2 * (1.0 - 1e-9), r, 2.0);
    assert!(below.clamped && below.ratio == 2.0);
    // At and below the singular height z = R/4 and at z <= 0: the cap.
    for z in [0.025, 0.02, 1e-9, 0.0, -1.0] {
        let e = cheeseman_bennett(z, r, 2.0);
        assert!(e.clamped && e.ratio == 2.0, "{z}: {e:?}");
    }
    // A different cap; caps below 1 act as 1 (no effect at all).
    let e = cheeseman_bennett(0.03, r, 1.5);
    assert!(e.clamped && e.ratio == 1.5);
    let e = cheeseman_bennett(0.5, r, 0.5);
    assert!(e.clamped && e.ratio == 1.0);
    // NaN height stays visible.
    let e = cheeseman_bennett(f64::NAN, r, 2.0);
    assert!(e.ratio.is_nan() && !e.clamped);
    // Monotone and continuous down to the cap.
    let mut last = 1.0;
    let mut z = 1.0;
    while z > 0.001 {
        let e = cheeseman_bennett(z, r, 2.0);
        assert!(e.ratio >= last && e.ratio <= 2.0);
        assert!(e.ratio - last < 0.01, "jump at {z}");
        last = e.ratio;
        z *= 0.999;
    }
    assert_eq!(last, 2.0);
}

#[test]
fn multirotor_values() {
    let p = MultirotorGroundParams {
        rotor_radius: 0.12,
        d: 0.3,
        b: 0.2,
        k_b: 2.0,
    };
    // z = 0.15: (R/4z)^2 = (0.12/0.6)^2 = 0.04; R^2 z = 0.00216;
    // d^2 + 4z^2 = 0.18, 2d^2 + 4z^2 = 0.27, b^2 + 4z^2 = 0.13.
    let want = 1.0
        / (1.0
            - 0.04
            - 0.00216 / 0.18f64.powf(1.5)
            - 0.5 * 0.00216 / 0.27f64.powf(1.5)
            - 2.0 * 0.00216 * 2.0 / 0.13f64.powf(1.5));
    let e = multirotor_ground_effect(0.15, &p, DEFAULT_MAX_RATIO);
    assert!((e.ratio - want).abs() < 1e-14 && !e.clamped, "{e:?} vs {want}");
    assert!((e.ratio - 1.351_923_940_406_573).abs() < 1e-12);
    // The adjacent-rotor term alone at z = 0.15 is 0.02 sqrt(2).
    assert!((0.00216 / 0.18f64.powf(1.5) - 0.02 * 2f64.sqrt()).abs() < 1e-16);
    // z = 0.3: R^2 z = 0.00432; d^2 + 4z^2 = 0.45, 2d^2 + 4z^2 = 0.54, b^2 + 4z^2 = 0.4:
    // 1/(1 - 0.01 - 0.00432/0.45^1.5 - 0.00216/0.54^1.5 - 0.01728/0.4^1.5).
    let want =
        1.0 / (1.0 - 0.01 - 0.00432 / 0.45f64.powf(1.5) - 0.00216 / 0.54f64.powf(1.5) - 0.01728 / 0.4f64.powf(1.5));
    let e = multirotor_ground_effect(0.3, &p, DEFAULT_MAX_RATIO);
    assert!((e.ratio - want).abs() < 1e-14, "{e:?} vs {want}");
    // K_b = 0 is seed 004's form: 1/(1 - (R/4z)^2 - z R^2/sqrt((d^2+4z^2)^3) - z R^2/(2 sqrt((2d^2+4z^2)^3))).
    let p0 = MultirotorGroundParams { k_b: 0.0, ..p };
    let z: f64 = 0.15;
    let seed = 1.0
        / (1.0
            - (0.12 / (4.0 * z)).powi(2)
            - z * 0.0144 / (0.09 + 4.0 * z * z).powi(3).sqrt()
            - z * 0.0144 / (2.0 * (0.18 + 4.0 * z * z).powi(3).sqrt()));
    assert!((multirotor_ground_effect(z, &p0, 2.0).ratio - seed).abs() < 1e-14);
    // Always at least the single-rotor value; -> 1 far away; clamped low down.
    for z in [0.05, 0.1, 0.2, 0.5, 1.0] {
        assert!(multirotor_ground_effect(z, &p, 10.0).ratio > cheeseman_bennett(z, 0.12, 10.0).ratio);
    }
    assert!((multirotor_ground_effect(1e4, &p, 2.0).ratio - 1.0).abs() < 1e-9);
    assert_eq!(multirotor_ground_effect(f64::INFINITY, &p, 2.0).ratio, 1.0);
    let low = multirotor_ground_effect(0.06, &p, 2.0);
    assert!(low.clamped && low.ratio == 2.0, "{low:?}");
    assert!(multirotor_ground_effect(0.0, &p, 2.0).clamped);
}

#[test]
fn ceiling_values_and_clamping() {
    // R = 0.1, k1 = 2, k2 = 0.05, z = 0.1: (0.1/0.15)^2 / 2 = 2/9 -> 9/7.
    let e = ceiling_effect(0.1, 0.1, 2.0, 0.05, DEFAULT_MAX_RATIO);
    assert!(close(e.ratio, 9.0 / 7.0) && !e.clamped, "{e:?}");
    // z = 0.15: (0.1/0.2)^2/2 = 1/8 -> 8/7.
    let e = ceiling_effect(0.15, 0.1, 2.0, 0.05, DEFAULT_MAX_RATIO);
    assert!(close(e.ratio, 8.0 / 7.0), "{e:?}");
    // Far -> 1; singular where (R/(z + k2))^2 = k1: z = R/sqrt(k1) - k2 = 0.0207.
    assert!((ceiling_effect(1e4, 0.1, 2.0, 0.05, 2.0).ratio - 1.0).abs() < 1e-10);
    for z in [0.03, 0.0207, 0.01] {
        let e = ceiling_effect(z, 0.1, 2.0, 0.05, 2.0);
        assert!(e.clamped && e.ratio == 2.0, "{z}: {e:?}");
    }
    // Negative offset making z + k2 <= 0: clamped, not NaN.
    let e = ceiling_effect(0.01, 0.1, 2.0, -0.02, 2.0);
    assert!(e.clamped && e.ratio == 2.0);
}
