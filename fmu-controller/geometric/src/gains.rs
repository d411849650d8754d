//! Initialization-time checks of the gains against the stability conditions of Lee, Leok,
//! McClamroch 2010 (attitude proposition and position-tracking theorem).
//!
//! 1. **Positivity** (error): `m > 0`, `J` symmetric positive definite, `kx, kv, kR, kOmega > 0`.
//! 2. **Attitude region of attraction** (warning): the attitude-tracking proposition needs
//!    `Psi(0) < 2` and `|e_Omega(0)|^2 < 2 kR (2 - Psi(0)) / lambda_max(J)`. We use
//!    `lambda_max(J)`: the sublevel-set argument bounds `1/2 e_Omega . J e_Omega` from above
//!    by `1/2 lambda_max(J) |e_Omega|^2`, so this form is the one that is sufficient.
//! 3. **Position-tracking region** (warning): the theorem needs a `psi1 < 1` with
//!    `Psi(0) < psi1` and `|e_Omega(0)|^2 < 2 kR (psi1 - Psi(0)) / lambda_max(J)`, i.e.
//!    `psi1_min = Psi(0) + lambda_max(J) |e_Omega(0)|^2 / (2 kR) < 1`. A flip such as
//!    Lee et al.'s Case II (178.2 degrees) starts outside it: only almost-global attitude
//!    convergence is claimed there.
//! 4. **Gain coupling** (informational): with `alpha = sqrt(psi1 (2 - psi1))`, the theorem asks
//!    for constants `c1, c2` with
//!    ```text
//!    c1 < min{ kv (1 - alpha), 4 m kx kv (1 - alpha) / (kv^2 (1 + alpha)^2 + 4 m kx (1 - alpha)), sqrt(kx m) }
//!    c2 < min{ kOmega, 4 kOmega kR lmin^2 / (kOmega^2 lmax + 4 kR lmin^2), sqrt(kR lmin) }
//!    lambda_min(W2) > 4 |W12|^2 / lambda_min(W1)
//!    W1  = [ c1 kx (1 - alpha)/m, -c1 kv (1 + alpha)/(2m) ; -c1 kv (1 + alpha)/(2m), kv (1 - alpha) - c1 ]
//!    W12 = [ c1 B/m, 0 ; B + kx e_xmax, 0 ]
//!    W2  = [ c2 kR/lmax, -c2 kOmega/(2 lmin) ; -c2 kOmega/(2 lmin), kOmega - c2 ]
//!    ```
//!    (`lmin`, `lmax` eigenvalues of `J`, `B >= |-m g e3 + m a_d|` over the trajectory,
//!    `e_xmax >= |e_x(0)|`). We search `psi1`, `c1`, `c2` on grids and report the best
//!    margin. These conditions are sufficient, not necessary, and very conservative: the
//!    coupling bound grows with `B^2`, so for a vehicle of several kilograms they are rarely
//!    met; hence information, not a warning.

use nalgebra::{Matrix3, SymmetricEigen};

/// Severity of a finding: the one of the multirotor-controller toolkit.
pub use multirotor::signals::gains::Level;

/// Eigenvalues `(min, max)` of a symmetric positive definite inertia, or why not.
pub fn inertia_bounds(j: &Matrix3<f64>) -> Result<(f64, f64), String> {
    if j.iter().any(|x| !x.is_finite()) {
        return Err("J has non-finite entries".into());
    }
    let asym = (j - j.transpose()).amax();
    if asym > 1e-12 * j.amax().max(1e-300) {
        return Err(format!("J is not symmetric (largest |J - J^T| entry {asym:.3e})"));
    }
    let e = SymmetricEigen::new(*j).eigenvalues;
    let (lo, hi) = (e.min(), e.max());
    if lo.is_nan() || lo <= 0.0 {
        return Err(format!(
            "J is not positive definite (smallest eigenvalue {lo:.3e} kg.m2)"
        ));
    }
    Ok((lo, hi))
}

/// Smallest eigenvalue of the symmetric 2x2 matrix `[a, b; b, d]`.
fn lambda_min2(a: f64, b: f64, d: f64) -> f64 {
    0.5 * (a + d) - (0.25 * (a - d) * (a - d) + b * b).sqrt()
}

/// Inputs of the theorem's conditions.
#[derive(Debug, Clone, Copy)]
pub struct Conditions {
    /// Mass \[kg\].
    pub m: f64,
    /// Gains.
    pub kx: f64,
    /// Gains.
    pub kv: f64,
    /// Gains.
    pub kr: f64,
    /// Gains.
    pub komega: f64,
    /// Eigenvalue bounds of J \[kg m^2\].
    pub lmin: f64,
    /// Eigenvalue bounds of J \[kg m^2\].
    pub lmax: f64,
    /// Initial attitude error function.
    pub psi0: f64,
    /// Initial `|e_Omega|` \[rad/s\].
    pub e_omega0: f64,
    /// Initial `|e_x|` \[m\].
    pub e_x0: f64,
    /// Bound `B` on `|-m g e3 + m a_d|` \[N\].
    pub b: f64,
}

/// The best margin `lambda_min(W2) - 4 |W12|^2 / lambda_min(W1)` found, with its `psi1`,
/// `c1`, `c2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coupling {
    /// Margin (> 0: the conditions hold).
    pub margin: f64,
    /// The attitude bound used.
    pub psi1: f64,
    /// The Lyapunov cross-term constants used.
    pub c1: f64,
    /// The Lyapunov cross-term constants used.
    pub c2: f64,
}

impl Conditions {
    /// `psi1_min` of item 3 of the module docs.
    pub fn psi1_min(&self) -> f64 {
        self.psi0 + self.lmax * self.e_omega0 * self.e_omega0 / (2.0 * self.kr)
    }

    /// Grid search of item 4; `None` if no admissible `psi1 < 1` exists.
    pub fn coupling(&self) -> Option<Coupling> {
        let lo = self.psi1_min();
        if lo.is_nan() || lo >= 1.0 {
            return None;
        }
        let (m, kx, kv, kr, ko, lmin, lmax, b) = (
            self.m,
            self.kx,
            self.kv,
            self.kr,
            self.komega,
            self.lmin,
            self.lmax,
            self.b,
        );
        let c2max = ko
            .min(4.0 * ko * kr * lmin * lmin / (ko * ko * lmax + 4.0 * kr * lmin * lmin))
            .min((kr * lmin).sqrt());
        let mut best: Option<Coupling> = None;
        const N: usize = 48;
        for ip in 1..=N {
            let psi1 = lo + (1.0 - lo) * ip as f64 / (N + 1) as f64;
            let alpha = (psi1 * (2.0 - psi1)).sqrt();
            let c1max = (kv * (1.0 - alpha))
                .min(
                    4.0 * m * kx * kv * (1.0 - alpha)
                        / (kv * kv * (1.0 + alpha).powi(2) + 4.0 * m * kx * (1.0 - alpha)),
                )
                .min((kx * m).sqrt());
            for i1 in 1..=N {
                let c1 = c1max * i1 as f64 / (N + 1) as f64;
                let l1 = lambda_min2(
                    c1 * kx * (1.0 - alpha) / m,
                    -c1 * kv * (1.0 + alpha) / (2.0 * m),
                    kv * (1.0 - alpha) - c1,
                );
                if l1.is_nan() || l1 <= 0.0 {
                    continue;
                }
                let w12 = (c1 * b / m).powi(2) + (b + kx * self.e_x0).powi(2);
                for i2 in 1..=N {
                    let c2 = c2max * i2 as f64 / (N + 1) as f64;
                    let l2 = lambda_min2(c2 * kr / lmax, -c2 * ko / (2.0 * lmin), ko - c2);
                    let margin = l2 - 4.0 * w12 / l1;
                    if best.is_none_or(|bst| margin > bst.margin) {
                        best = Some(Coupling { margin, psi1, c1, c2 });
                    }
                }
            }
        }
        best
    }

    /// Findings of items 2 to 4 of the module docs (item 1 is checked by the caller).
    pub fn findings(&self) -> Vec<(Level, String)> {
        let mut out = Vec::new();
        let bound = 2.0 * self.kr * (2.0 - self.psi0) / self.lmax;
        let inside = self.psi0 < 2.0 && self.e_omega0 * self.e_omega0 < bound;
        if !inside {
            out.push((
                Level::Warning,
                format!(
                    "initial attitude error Psi = {:.6}, |e_Omega| = {:.4} rad/s is outside the region of attraction of \
                     Lee et al. 2010 (attitude proposition: Psi < 2 and |e_Omega|^2 < 2 kR (2 - Psi)/lambda_max(J) = \
                     {bound:.4} rad2/s2); convergence is not guaranteed",
                    self.psi0, self.e_omega0
                ),
            ));
        }
        let lo = self.psi1_min();
        if lo.is_nan() || lo >= 1.0 {
            out.push((
                Level::Warning,
                format!(
                    "initial attitude error Psi + lambda_max(J) |e_Omega|^2/(2 kR) = {lo:.6} >= 1: outside the region of \
                     the position-tracking theorem of Lee et al. 2010 (it needs Psi(0) < psi1 < 1); only the attitude \
                     result applies until Psi drops below 1 (as in the paper's flip-recovery Case II)"
                ),
            ));
            return out;
        }
        match self.coupling() {
            Some(c) if c.margin > 0.0 => out.push((
                Level::Info,
                format!(
                    "gain conditions of the position-tracking theorem of Lee et al. 2010 hold for B = {:.4} N, \
                     e_xmax = {:.4} m with psi1 = {:.4}, c1 = {:.4}, c2 = {:.4} (margin {:.3e})",
                    self.b, self.e_x0, c.psi1, c.c1, c.c2, c.margin
                ),
            )),
            Some(c) => out.push((
                Level::Info,
                format!(
                    "the sufficient gain conditions of the position-tracking theorem of Lee et al. 2010 (lambda_min(W2) > \
                     4 |W12|^2 / lambda_min(W1)) are not met for B = {:.4} N, e_xmax = {:.4} m: best margin {:.3e} at \
                     psi1 = {:.4}, c1 = {:.4}, c2 = {:.4}; they are conservative, closed-loop behaviour may still be \
                     fine",
                    self.b, self.e_x0, c.margin, c.psi1, c.c1, c.c2
                ),
            )),
            None => {}
        }
        out
    }
}
