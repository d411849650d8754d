//! Initialization-time checks of the gains against the hypotheses of the seed 001 (second
//! talk) theorems.
//!
//! 1. **Refused** (`fmi2Error`): `m > 0`, `J` symmetric positive definite; translational
//!    theorem (eq. 5-6): `k > 0`, `P` symmetric positive definite, `p_tr in (1, 2)`;
//!    attitude theorem (eq. 9-10): `kappa > 0`, `k_p > 0`, `K = diag(K_1, K_2, K_3)` with
//!    `K_i > 0`, `L` symmetric positive definite, `p_att in (1, 2)`; regularisations
//!    `eps >= 0`; `f_min <= f_max`; `heading` 0 or 1.
//! 2. **Warned**: `K_i` not pairwise distinct (then `<K, I - Q>` is not a Morse function:
//!    its critical set is not the four isolated points the almost-global claim rests on);
//!    `eps = 0` (the paper's exact law: `z'`, `z_K'` are unbounded at zero error and the
//!    sampled loop chatters); an initial attitude error at a critical point of `<K, I - Q>`
//!    other than `Q = I` (`s_K = 0`, an unstable equilibrium of the attitude loop).
//! 3. **Information**: the initial Lyapunov values `V_tr` (eq. 11), `V_rot` (eq. 12).

use nalgebra::Vector3;

pub use multirotor::signals::gains::{Level, exponent, positive, spd_bounds};

/// A regularisation, `>= 0`.
pub fn regularisation(x: f64, name: &str) -> Result<f64, String> {
    if x >= 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(format!("parameter {name} = {x} must be >= 0"))
    }
}

/// Items 2 and 3 of the module docs, from the parameters and the initial outputs.
pub fn findings(
    kk: &Vector3<f64>,
    eps: [(f64, &str); 3],
    phi0: f64,
    s_k0: f64,
    v_tr0: f64,
    v_rot0: f64,
) -> Vec<(Level, String)> {
    let mut out = Vec::new();
    let scale = kk.max();
    let distinct = (0..3).all(|i| (0..i).all(|j| (kk[i] - kk[j]).abs() > 1e-9 * scale));
    if !distinct {
        out.push((
            Level::Warning,
            format!(
                "K = diag({}, {}, {}) has repeated entries: <K, I - Q> is then not a Morse function and the almost-global \
                 finite-time attitude theorem of seed 001 (second talk, eq. 9-12) does not apply as stated",
                kk[0], kk[1], kk[2]
            ),
        ));
    }
    for (e, name) in eps {
        if e == 0.0 {
            out.push((
                Level::Warning,
                format!(
                    "{name} = 0: the exact finite-time law has unbounded derivative terms at zero error; a sampled loop \
                     chatters there"
                ),
            ));
        }
    }
    if s_k0 < 1e-9 * scale && phi0 > 1e-6 * scale {
        out.push((
            Level::Warning,
            format!(
                "the initial attitude error is a critical point of <K, I - Q> other than Q = I (<K, I - Q> = {phi0:.4}, \
                 |s_K| = {s_k0:.2e}): an unstable equilibrium of the attitude loop"
            ),
        ));
    }
    out.push((
        Level::Info,
        format!("initial Lyapunov values: V_tr = {v_tr0:.4e} (eq. 11), V_rot = {v_rot0:.4e} (eq. 12, with 1/2)"),
    ));
    out
}
