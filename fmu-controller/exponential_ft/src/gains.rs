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

use nalgebra::{Complex, Matrix3, SymmetricEigen};

/// Eigenvalues `(min, max)` of a symmetric positive definite matrix, or why not.
pub fn spd_bounds(a: &Matrix3<f64>, name: &str) -> Result<(f64, f64), String> {
    if a.iter().any(|x| !x.is_finite()) {
        return Err(format!("{name} has non-finite entries"));
    }
    let asym = (a - a.transpose()).amax();
    if asym > 1e-12 * a.amax().max(1e-300) {
        return Err(format!(
            "{name} is not symmetric (largest |{name} - {name}^T| entry {asym:.3e})"
        ));
    }
    let e = SymmetricEigen::new(*a).eigenvalues;
    let (lo, hi) = (e.min(), e.max());
    if lo.is_nan() || lo <= 0.0 {
        return Err(format!(
            "{name} is not positive definite (smallest eigenvalue {lo:.3e})"
        ));
    }
    Ok((lo, hi))
}

/// A positive finite gain, or the error naming it and the theorem.
pub fn positive(x: f64, name: &str, why: &str) -> Result<f64, String> {
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(format!("gain {name} = {x} must be positive ({why})"))
    }
}

/// The exponent of a finite-time term, in the open interval (1, 2).
pub fn exponent(p: f64, name: &str) -> Result<f64, String> {
    if p > 1.0 && p < 2.0 {
        Ok(p)
    } else {
        Err(format!(
            "exponent {name} = {p} must lie in the open interval (1, 2) (seed 001, first talk: finite-time \
             angular-velocity theorem)"
        ))
    }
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

/// Severity of a finding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Logged in `logEvents`.
    Info,
    /// Logged as a warning (the call returns `fmi2Warning`).
    Warning,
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
