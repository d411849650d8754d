//! Parameter checks the multirotor controllers share (the finite-time laws of seed 001 first
//! and second talk check their matrices, gains and exponents alike), and the severity of what
//! a controller's initialization-time checks find, logged with [`log`]. What is particular to
//! a law (its theorems' conditions and messages) stays in the controller's own `gains`.

use fmu_export::Ctx;
use nalgebra::{Matrix3, SymmetricEigen};

/// Severity of a finding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Logged in `logEvents`.
    Info,
    /// Logged as a warning (the call returns `fmi2Warning`).
    Warning,
}

/// Logs findings: warnings as warnings, the rest as information.
pub fn log(ctx: &mut Ctx<'_>, findings: impl IntoIterator<Item = (Level, String)>) {
    for (level, msg) in findings {
        match level {
            Level::Warning => ctx.warn(&msg),
            Level::Info => ctx.info(&msg),
        }
    }
}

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

/// The exponent of a finite-time law, in the open interval (1, 2), or the error naming it and
/// the theorem.
pub fn exponent(p: f64, name: &str, why: &str) -> Result<f64, String> {
    if p > 1.0 && p < 2.0 {
        Ok(p)
    } else {
        Err(format!(
            "exponent {name} = {p} must lie in the open interval (1, 2) ({why})"
        ))
    }
}
