//! The figure-eight trajectory with exact derivatives up to the fourth (snap).
//!
//! Position (NED, about `center`): a Gerono lemniscate in the horizontal plane with an
//! optional vertical component,
//!
//! ```text
//! p(t) = center + (a sin(phi), b sin(2 phi), c sin(phi))
//! ```
//!
//! The phase `phi` starts at 0 (at `center`, at rest), its rate rises from 0 to `w` over
//! `t_ramp`, holds, and falls back to 0 over `t_ramp`, ending at `phi = 2 pi loops` (back at
//! `center`, at rest):
//!
//! ```text
//! phi' = w S((t - t_start)/t_ramp)        ramp up
//! phi' = w                                 cruise, for 2 pi loops / w - t_ramp
//! phi' = w S((t_end - t)/t_ramp)          ramp down
//! S(x) = 35 x^4 - 84 x^5 + 70 x^6 - 20 x^7 (the septic smooth step: S', S'', S''' vanish at 0 and 1)
//! ```
//!
//! so `phi` is C^4 and the position is C^4: velocity, acceleration, jerk and snap are
//! continuous everywhere, also at the start and the end (where they are 0). Derivatives of
//! `g(phi)` by Faa di Bruno:
//! `g' = g1 phi1`, `g'' = g2 phi1^2 + g1 phi2`, `g''' = g3 phi1^3 + 3 g2 phi1 phi2 + g1 phi3`,
//! `g'''' = g4 phi1^4 + 6 g3 phi1^2 phi2 + 3 g2 phi2^2 + 4 g2 phi1 phi3 + g1 phi4`.
//! At full rate the lemniscate's peak speed is `w sqrt(a^2 + 4 b^2)` (at the crossing), its
//! peak acceleration `4 b w^2` across (at the tips of the loops, with `a w^2` along).

use nalgebra::Vector3;

/// A value and its derivatives 0..=4.
pub type Jet = [f64; 5];

/// Parameters of the figure-eight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eight {
    /// Centre (the crossing point), NED \[m\].
    pub center: Vector3<f64>,
    /// North amplitude \[m\].
    pub a: f64,
    /// East amplitude \[m\].
    pub b: f64,
    /// Down amplitude \[m\].
    pub c: f64,
    /// Full phase rate \[rad/s\].
    pub w: f64,
    /// Number of loops.
    pub loops: u32,
    /// Duration of each ramp \[s\].
    pub t_ramp: f64,
    /// Start time \[s\].
    pub t_start: f64,
}

/// The septic smooth step and its first three derivatives, and its integral from 0.
fn smooth(x: f64) -> ([f64; 4], f64) {
    let (x2, x3) = (x * x, x * x * x);
    let x4 = x2 * x2;
    let s = x4 * (35.0 - 84.0 * x + 70.0 * x2 - 20.0 * x3);
    let s1 = 140.0 * x3 * (1.0 - x).powi(3);
    let s2 = 420.0 * x2 - 1680.0 * x3 + 2100.0 * x4 - 840.0 * x4 * x;
    let s3 = 840.0 * x - 5040.0 * x2 + 8400.0 * x3 - 4200.0 * x4;
    let q = x4 * x * (7.0 - 14.0 * x + 10.0 * x2 - 2.5 * x3);
    ([s, s1, s2, s3], q)
}

impl Eight {
    /// Checks the parameters: positive `w` and `t_ramp`, at least one loop, and a ramp short
    /// enough for the loops (`t_ramp <= 2 pi loops / w`).
    pub fn new(mut self) -> Result<Self, String> {
        if !(self.w > 0.0 && self.w.is_finite()) {
            return Err(format!("parameter w = {} rad/s must be positive", self.w));
        }
        if !(self.t_ramp > 0.0 && self.t_ramp.is_finite()) {
            return Err(format!("parameter t_ramp = {} s must be positive", self.t_ramp));
        }
        if self.loops == 0 {
            return Err("parameter loops must be at least 1".into());
        }
        if self.cruise() < 0.0 {
            return Err(format!(
                "parameter t_ramp = {} s is longer than the {} loops take at full rate (2 pi loops / w = {} s)",
                self.t_ramp,
                self.loops,
                self.total_phase() / self.w
            ));
        }
        for (n, v) in [("a", self.a), ("b", self.b), ("c", self.c), ("t_start", self.t_start)] {
            if !v.is_finite() {
                return Err(format!("parameter {n} = {v} must be finite"));
            }
        }
        self.center = self.center.map(|x| if x.is_finite() { x } else { 0.0 });
        Ok(self)
    }

    /// The phase at the end, `2 pi loops` \[rad\].
    pub fn total_phase(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.loops as f64
    }

    /// Duration at full rate \[s\].
    pub fn cruise(&self) -> f64 {
        self.total_phase() / self.w - self.t_ramp
    }

    /// Time at which the figure ends (at rest at the centre) \[s\].
    pub fn t_end(&self) -> f64 {
        self.t_start + 2.0 * self.t_ramp + self.cruise()
    }

    /// The phase and its derivatives 1..=4 at time `t`.
    pub fn phase(&self, t: f64) -> Jet {
        let (w, tr) = (self.w, self.t_ramp);
        let t1 = self.t_start + tr;
        let t2 = t1 + self.cruise();
        if t <= self.t_start {
            [0.0; 5]
        } else if t < t1 {
            let ([s, s1, s2, s3], q) = smooth((t - self.t_start) / tr);
            [
                w * tr * q,
                w * s,
                w * s1 / tr,
                w * s2 / (tr * tr),
                w * s3 / (tr * tr * tr),
            ]
        } else if t <= t2 {
            [w * (0.5 * tr + (t - t1)), w, 0.0, 0.0, 0.0]
        } else if t < t2 + tr {
            let ([s, s1, s2, s3], q) = smooth((t2 + tr - t) / tr);
            [
                self.total_phase() - w * tr * q,
                w * s,
                -w * s1 / tr,
                w * s2 / (tr * tr),
                -w * s3 / (tr * tr * tr),
            ]
        } else {
            [self.total_phase(), 0.0, 0.0, 0.0, 0.0]
        }
    }

    /// Position and its derivatives 1..=4 at time `t` (`[p, v, a, jerk, snap]`).
    pub fn eval(&self, t: f64) -> [Vector3<f64>; 5] {
        let ph = self.phase(t);
        let sin_k = |amp: f64, k: f64| -> Jet {
            let (s, c) = (k * ph[0]).sin_cos();
            let g = [
                amp * s,
                amp * k * c,
                -amp * k * k * s,
                -amp * k * k * k * c,
                amp * k * k * k * k * s,
            ];
            let (p1, p2, p3, p4) = (ph[1], ph[2], ph[3], ph[4]);
            [
                g[0],
                g[1] * p1,
                g[2] * p1 * p1 + g[1] * p2,
                g[3] * p1 * p1 * p1 + 3.0 * g[2] * p1 * p2 + g[1] * p3,
                g[4] * p1.powi(4) + 6.0 * g[3] * p1 * p1 * p2 + 3.0 * g[2] * p2 * p2 + 4.0 * g[2] * p1 * p3 + g[1] * p4,
            ]
        };
        let (x, y, z) = (sin_k(self.a, 1.0), sin_k(self.b, 2.0), sin_k(self.c, 1.0));
        std::array::from_fn(|k| {
            let v = Vector3::new(x[k], y[k], z[k]);
            if k == 0 { v + self.center } else { v }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eight() -> Eight {
        Eight {
            center: Vector3::new(1.0, -2.0, -3.0),
            a: 2.0,
            b: 1.0,
            c: 0.3,
            w: 1.6,
            loops: 2,
            t_ramp: 2.5,
            t_start: 0.5,
        }
        .new()
        .unwrap()
    }

    #[test]
    fn derivatives_are_exact() {
        // 8th-order central differences of each derivative against the next one
        let e = eight();
        let h = 1e-3;
        let c8 = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];
        // (stencils straddling a joint of the phase ramps are skipped: the derivative of order
        // 5 jumps there, and the joints are tested by the next test)
        let t1 = e.t_start + e.t_ramp;
        let joints = [e.t_start, t1, t1 + e.cruise(), e.t_end()];
        let mut t = 0.0;
        while t < e.t_end() + 1.0 {
            if joints.iter().any(|j| (t - j).abs() < 5.0 * h) {
                t += 0.0731;
                continue;
            }
            let here = e.eval(t);
            for k in 0..4 {
                let mut fd = Vector3::zeros();
                for (i, c) in c8.iter().enumerate() {
                    let o = (i + 1) as f64 * h;
                    fd += (e.eval(t + o)[k] - e.eval(t - o)[k]) * *c;
                }
                fd /= h;
                let err = (fd - here[k + 1]).norm();
                assert!(
                    err < 1e-6 * (1.0 + here[k + 1].norm()),
                    "t {t}, order {}: {fd:?} vs {:?}",
                    k + 1,
                    here[k + 1]
                );
            }
            t += 0.0731;
        }
    }

    #[test]
    fn starts_and_ends_at_rest_at_the_centre_and_is_c4_at_the_joints() {
        let e = eight();
        for t in [0.0, e.t_start, e.t_end(), e.t_end() + 3.0] {
            let d = e.eval(t);
            assert!((d[0] - e.center).norm() < 1e-12, "t {t}: {:?}", d[0]);
            assert!(d[1..].iter().all(|v| v.norm() < 1e-9), "t {t}: {d:?}");
        }
        // no jump in any derivative up to snap at the four joints
        let t1 = e.t_start + e.t_ramp;
        let t2 = t1 + e.cruise();
        for tj in [e.t_start, t1, t2, t2 + e.t_ramp] {
            let (l, r) = (e.eval(tj - 1e-9), e.eval(tj + 1e-9));
            for k in 0..5 {
                assert!(
                    (l[k] - r[k]).norm() < 1e-6,
                    "t {tj}, order {k}: {:?} vs {:?}",
                    l[k],
                    r[k]
                );
            }
        }
        assert!((e.phase(e.t_end())[0] - 4.0 * std::f64::consts::PI).abs() < 1e-12);
    }

    #[test]
    fn cruise_speed_and_acceleration_match_the_lemniscate() {
        let e = Eight { c: 0.0, ..eight() };
        let t1 = e.t_start + e.t_ramp;
        // the crossing at phi = 2 pi k: speed w sqrt(a^2 + 4 b^2)
        let phi0 = e.phase(t1)[0];
        let t_cross = t1 + (2.0 * std::f64::consts::PI - phi0) / e.w;
        let v = e.eval(t_cross)[1].norm();
        assert!((v - e.w * (e.a * e.a + 4.0 * e.b * e.b).sqrt()).abs() < 1e-9, "{v}");
        // at phi = pi/4 + 2 pi: sin(2 phi) = 1, the east acceleration is -4 b w^2
        let t_tip = t_cross + std::f64::consts::FRAC_PI_4 / e.w;
        let acc = e.eval(t_tip)[2];
        assert!((acc.y + 4.0 * e.b * e.w * e.w).abs() < 1e-9, "{acc:?}");
        assert!(
            Eight {
                t_ramp: 100.0,
                ..eight()
            }
            .new()
            .is_err()
        );
        assert!(Eight { w: 0.0, ..eight() }.new().is_err());
    }
}
