//! Smooth linear saturation functions (seed 000, definition before eq. 23) and the smooth
//! clip `H` of the thrust law (eq. 28), with their first and second derivatives.
//!
//! ## Construction
//!
//! The building block is a C^3 hinge of width `w > 0`:
//!
//! ```text
//! h_w(s) = 0                      s <= -w/2
//!        = w P((s + w/2)/w)       |s| < w/2,     P(x) = x^6 - 3 x^5 + 5/2 x^4
//!        = s                      s >= w/2
//! ```
//!
//! `P' = S`, the quintic smooth step `S(x) = 10 x^3 - 15 x^4 + 6 x^5`, which rises from 0 to 1
//! with vanishing first and second derivatives at both ends; `P(1) = 1/2`, so the pieces join
//! with equal value, slope and curvature (and equal third derivative: `h_w` is C^3). The
//! smooth clip of `s` to `[lo, hi]` (with `hi - lo >= w`) is
//!
//! ```text
//! clip(s) = lo + h_w(s - lo)      s <  (lo + hi)/2
//!         = hi - h_w(hi - s)      s >= (lo + hi)/2
//! ```
//!
//! equal to `s` on `[lo + w/2, hi - w/2]`, to `lo` below `lo - w/2`, to `hi` above
//! `hi + w/2`, and non-decreasing. A smooth linear saturation with limits `(a, b)`,
//! `0 < a < b`, is the clip to `[-b, b]` with `w = 2 (b - a)`:
//!
//! 1. `s sigma(s) > 0` for `s != 0` (odd, strictly increasing up to `2b - a`, then `+-b`);
//! 2. `sigma(s) = s` for `|s| <= a`;
//! 3. `|sigma(s)| <= b` for every `s`.
//!
//! The seed asks for "smooth"; C^3 is what the controller needs (the commanded direction's
//! second derivative uses `sigma''`), and a polynomial keeps every derivative exact and cheap.

/// `[value, first derivative, second derivative]`.
pub type Jet2 = [f64; 3];

/// The C^3 hinge `h_w(s)` of width `w > 0` with its first two derivatives.
pub fn hinge(s: f64, w: f64) -> Jet2 {
    if s <= -0.5 * w {
        [0.0, 0.0, 0.0]
    } else if s >= 0.5 * w {
        [s, 1.0, 0.0]
    } else {
        let x = (s + 0.5 * w) / w;
        let x2 = x * x;
        let p = x2 * x2 * (x2 - 3.0 * x + 2.5);
        let sp = x2 * x * (10.0 - 15.0 * x + 6.0 * x2);
        let spp = 30.0 * x2 * (1.0 - x) * (1.0 - x) / w;
        [w * p, sp, spp]
    }
}

/// A smooth clip of `s` to `[lo, hi]` with transitions of width `w`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmoothClip {
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
    /// Width of each transition (0 gives a hard clip).
    pub w: f64,
}

impl SmoothClip {
    /// Checks `lo < hi` and `0 <= w <= hi - lo`.
    pub fn new(lo: f64, hi: f64, w: f64) -> Result<Self, String> {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(format!("clip bounds [{lo}, {hi}] must be finite with lo < hi"));
        }
        if !(w >= 0.0 && w <= hi - lo) {
            return Err(format!("transition width {w} must be in [0, hi - lo = {}]", hi - lo));
        }
        Ok(Self { lo, hi, w })
    }

    /// The value with its first two derivatives.
    pub fn eval(&self, s: f64) -> Jet2 {
        let (a, b) = self.linear_range();
        if s >= a && s <= b {
            // exactly the identity (no rounding through lo + (s - lo))
            return [s, 1.0, 0.0];
        }
        if self.w == 0.0 {
            return if s < self.lo {
                [self.lo, 0.0, 0.0]
            } else if s > self.hi {
                [self.hi, 0.0, 0.0]
            } else {
                [s, 1.0, 0.0]
            };
        }
        if s < 0.5 * (self.lo + self.hi) {
            let [h, dh, ddh] = hinge(s - self.lo, self.w);
            [self.lo + h, dh, ddh]
        } else {
            let [h, dh, ddh] = hinge(self.hi - s, self.w);
            [self.hi - h, dh, -ddh]
        }
    }

    /// The interval on which the clip is the identity.
    pub fn linear_range(&self) -> (f64, f64) {
        (self.lo + 0.5 * self.w, self.hi - 0.5 * self.w)
    }
}

/// A smooth linear saturation function with limits `(a, b)` (seed 000, definition before
/// eq. 23).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Saturation {
    /// Linear limit: `sigma(s) = s` for `|s| <= a`.
    pub a: f64,
    /// Bound: `|sigma(s)| <= b`.
    pub b: f64,
    clip: SmoothClip,
}

impl Saturation {
    /// Checks `0 < a < b` (the seed allows `a = b`, which is not smooth).
    pub fn new(a: f64, b: f64) -> Result<Self, String> {
        if !(a > 0.0 && a < b && b.is_finite()) {
            return Err(format!(
                "saturation limits (a, b) = ({a}, {b}) must satisfy 0 < a < b (a = b is not smooth)"
            ));
        }
        Ok(Self {
            a,
            b,
            clip: SmoothClip::new(-b, b, 2.0 * (b - a))?,
        })
    }

    /// `[sigma(s), sigma'(s), sigma''(s)]`.
    pub fn eval(&self, s: f64) -> Jet2 {
        self.clip.eval(s)
    }

    /// `sigma(s)`.
    pub fn value(&self, s: f64) -> f64 {
        self.eval(s)[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic PRNG (SplitMix64), uniform in [0, 1).
    fn rng(seed: &mut u64) -> f64 {
        *seed = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = *seed;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn the_three_defining_properties_hold() {
        let mut seed = 1u64;
        for (a, b) in [(1.0, 1.5), (0.2, 7.0), (3.0, 3.01), (2.9, 3.5)] {
            let sig = Saturation::new(a, b).unwrap();
            for k in 0..20_000 {
                // dense near the transitions and far out, plus random
                let s = match k % 4 {
                    0 => (rng(&mut seed) - 0.5) * 2.0 * (2.0 * b - a) * 1.2,
                    1 => (rng(&mut seed) - 0.5) * 1e3,
                    2 => (rng(&mut seed) - 0.5) * 2.0 * a,
                    _ => (rng(&mut seed) - 0.5) * 1e-6,
                };
                let v = sig.value(s);
                if s != 0.0 {
                    assert!(s * v > 0.0, "(a, b) = ({a}, {b}): s sigma(s) = {} at s = {s}", s * v);
                }
                if s.abs() <= a {
                    assert_eq!(v, s, "(a, b) = ({a}, {b}): sigma({s}) = {v}");
                }
                assert!(v.abs() <= b, "(a, b) = ({a}, {b}): |sigma({s})| = {} > b", v.abs());
            }
            assert_eq!(sig.value(0.0), 0.0);
            assert_eq!(sig.value(2.0 * b - a), b);
            assert_eq!(sig.value(-1e9), -b);
        }
        assert!(Saturation::new(1.0, 1.0).is_err() && Saturation::new(0.0, 1.0).is_err());
    }

    #[test]
    fn derivatives_match_finite_differences_and_are_continuous() {
        let sig = Saturation::new(1.0, 2.0).unwrap();
        let clip = SmoothClip::new(3.0, 30.0, 4.0).unwrap();
        let h = 1e-5;
        for f in [
            |s: f64, x: &Saturation, _: &SmoothClip| x.eval(s),
            |s: f64, _: &Saturation, c: &SmoothClip| c.eval(s),
        ] {
            let mut s = -40.0;
            while s < 40.0 {
                let [_, d, dd] = f(s, &sig, &clip);
                let [p, dp, _] = f(s + h, &sig, &clip);
                let [m, dm, _] = f(s - h, &sig, &clip);
                assert!(
                    (d - (p - m) / (2.0 * h)).abs() < 1e-8,
                    "s {s}: {d} vs {}",
                    (p - m) / (2.0 * h)
                );
                assert!(
                    (dd - (dp - dm) / (2.0 * h)).abs() < 1e-6,
                    "s {s}: {dd} vs {}",
                    (dp - dm) / (2.0 * h)
                );
                s += 0.0137;
            }
        }
        // C^3 at the joints: the second derivative is continuous (it vanishes at both ends of
        // a transition) and so is the third (30 x^2 (1 - x)^2 has zero slope there)
        for s in [-3.0, -1.0, 1.0, 3.0] {
            let [_, _, l] = sig.eval(s - 1e-12);
            let [_, _, r] = sig.eval(s + 1e-12);
            assert!(l.abs() < 1e-9 && r.abs() < 1e-9, "s {s}: {l} {r}");
        }
        assert_eq!(clip.linear_range(), (5.0, 28.0));
        assert_eq!(clip.eval(10.0), [10.0, 1.0, 0.0]);
        assert_eq!(clip.eval(-5.0)[0], 3.0);
        assert_eq!(clip.eval(50.0)[0], 30.0);
    }
}
