//! Initialization-time checks of the gains against the hypotheses of the seed 001 (first
//! talk) theorems.
//!
//! 1. **Refused** (`fmi2Error`): `m > 0`, `J` symmetric positive definite, `alpha > 0`,
//!    `zeta, lambda in R+` (position theorem), `L` symmetric positive definite and
//!    `p in (1, 2)` (angular-velocity theorem), `f_eps > 0`, `f_min <= f_max`.
//! 2. **Warned**: `zeta^2 = 4 lambda` (the position theorem assumes `zeta^2 != 4 lambda`, and
//!    claims non-repeating roots of eq. (3), which also needs `alpha` not to be a root of
//!    `s^2 - zeta s + lambda`, i.e. `-alpha` not a root of `s^2 + zeta s + lambda`). With
//!    positive gains the polynomial of eq. (3) is Hurwitz either way, so the loop still
//!    converges exponentially; only the theorem's statement no longer applies. Also warned:
//!    an initial thrust state `f(0) < f_eps` (`Omega^d` divides by `f`).
//! 3. **Information**: the roots of eq. (3) and the finite-time bound on the settling time
//!    of `e_Omega`, `T <= V_rot(0)^(1-1/p) / ((1-1/p) c^(1/p))`, `c = 2 lambda_min(L) /
//!    lambda_max(J)` (from `V_rot' = -(e^T L e)^(1/p)`, first talk, eq. 4).

use nalgebra::Complex;

pub use multirotor::signals::gains::{Level, positive, spd_bounds};

/// The exponent of a finite-time term, in the open interval (1, 2).
pub fn exponent(p: f64, name: &str) -> Result<f64, String> {
    multirotor::signals::gains::exponent(p, name, "seed 001, first talk: finite-time angular-velocity theorem")
}

/// The three roots of eq. (3): `-alpha` and the roots of `s^2 + zeta s + lambda`.
pub fn roots(alpha: f64, zeta: f64, lambda: f64) -> [Complex<f64>; 3] {
    let disc = zeta * zeta - 4.0 * lambda;
    let (a, b) = if disc >= 0.0 {
        let s = disc.sqrt();
        (
            Complex::new(-0.5 * (zeta + s), 0.0),
            Complex::new(-0.5 * (zeta - s), 0.0),
        )
    } else {
        let s = (-disc).sqrt();
        (Complex::new(-0.5 * zeta, 0.5 * s), Complex::new(-0.5 * zeta, -0.5 * s))
    };
    [Complex::new(-alpha, 0.0), a, b]
}

/// Items 2 and 3 of the module docs.
pub fn findings(alpha: f64, zeta: f64, lambda: f64, f0: f64, f_eps: f64, settle: Settling) -> Vec<(Level, String)> {
    let mut out = Vec::new();
    let r = roots(alpha, zeta, lambda);
    let scale = r.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let repeated = (zeta * zeta - 4.0 * lambda).abs() <= 1e-9 * zeta * zeta
        || (alpha * alpha - zeta * alpha + lambda).abs() <= 1e-9 * scale * scale;
    if repeated {
        out.push((
            Level::Warning,
            format!(
                "gains alpha = {alpha}, zeta = {zeta}, lambda = {lambda} give repeated roots of eq. (3) ({:.4}, {:.4}, \
                 {:.4}): the position theorem of seed 001 (first talk) assumes zeta^2 != 4 lambda and non-repeating \
                 roots; the loop is still exponentially stable (all roots in the left half-plane)",
                r[0], r[1], r[2]
            ),
        ));
    }
    if f0 < f_eps || f0.is_nan() {
        out.push((
            Level::Warning,
            format!("initial thrust state f(0) = {f0} N < f_eps = {f_eps} N: Omega^d = e3 x R^T W / f is evaluated with f_eps"),
        ));
    }
    out.push((
        Level::Info,
        format!(
            "roots of eq. (3): {:.4}, {:.4}, {:.4} 1/s; finite-time bound on the settling time of e_Omega: {:.4} s \
             (V_rot(0) = {:.4e} J, c = 2 lambda_min(L)/lambda_max(J) = {:.4})",
            r[0],
            r[1],
            r[2],
            settle.bound(settle.v0),
            settle.v0,
            settle.c
        ),
    ));
    out
}

/// The finite-time settling-time bound of the angular-velocity loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settling {
    /// `2 lambda_min(L) / lambda_max(J)`.
    pub c: f64,
    /// Exponent `p`.
    pub p: f64,
    /// `V_rot` at the evaluation instant.
    pub v0: f64,
}

impl Settling {
    /// `c` from `L`, `J` bounds.
    pub fn new(l_min: f64, j_max: f64, p: f64, v0: f64) -> Self {
        Settling {
            c: 2.0 * l_min / j_max,
            p,
            v0,
        }
    }

    /// `T(V) = V^(1-1/p) / ((1 - 1/p) c^(1/p))`: no solution of `V' <= -(c V)^(1/p)` from `V`
    /// is non-zero after `T` \[s\].
    pub fn bound(&self, v: f64) -> f64 {
        let b = 1.0 - 1.0 / self.p;
        v.max(0.0).powf(b) / (b * self.c.powf(1.0 / self.p))
    }
}
