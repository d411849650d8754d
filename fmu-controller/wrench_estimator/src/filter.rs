//! The estimator's linear part: the cascade of seed 004's r-th order momentum estimator, its
//! gains from a pole pattern, the Hurwitz check, and the exact discretisation.
//!
//! Seed 004 writes the r-th order estimator as
//!
//! ```text
//! gamma_1 = K_1 ( q - int (w_hat + beta) dt ),   gamma_i = K_i int (gamma_{i-1} - w_hat) dt,  w_hat = gamma_r
//! ```
//!
//! with `q` the generalised momentum and `beta` its rate without the external wrench
//! (`q' = beta + w_e`). Differentiating, each channel is the linear system
//!
//! ```text
//! gamma_1' = K_1 (w_e - gamma_r),   gamma_i' = K_i (gamma_{i-1} - gamma_r)  (i = 2..r),  w_hat = gamma_r
//! ```
//!
//! whose transfer function is `G(s) = c_0 / (s^r + c_{r-1} s^{r-1} + ... + c_0)` with
//! `c_j = prod_{i=j+1}^{r} K_i` (seed 004; r = 1: `K_1/(s + K_1)`, "k_o = c_o"; r = 2:
//! `K_2 = 2 zeta omega_n`, `K_1 K_2 = omega_n^2`). Conversely `K_r = c_{r-1}`,
//! `K_j = c_{j-1}/c_j`. Unity DC gain: a constant wrench is estimated without bias.
//!
//! The unknown input `w_e` enters only through `q' - beta`, whose integral over a step is known
//! from the momentum samples: `int w_e dt = q(t + h) - q(t) - int beta dt`. Taking `w_e`
//! constant over the step (the wrench held, as a constant disturbance is), the exact
//! discretisation is `gamma(t + h) = Phi gamma(t) + Gamma e_bar`, `[[Phi, Gamma], [0, 1]] =
//! exp([[A, B], [0, 0]] h)`, `e_bar = (q(t + h) - q(t))/h - beta_bar`, so a constant wrench is
//! estimated along the continuous step response exactly at the samples.

use nalgebra::{Complex, DMatrix, SMatrix, SVector};

/// Largest estimator order.
pub const MAX_ORDER: usize = 6;

/// How the gains are chosen (Integer parameter `poles`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Poles {
    /// 0: every pole at `-bandwidth`, `(s + w)^r` (critically damped, no overshoot).
    Repeated,
    /// 1: Butterworth of order r with cutoff `bandwidth` (for r = 2: zeta = 1/sqrt 2).
    Butterworth,
    /// 2: the seed's gains `K_1..K_r` given explicitly.
    Explicit,
}

/// The gains `K_1..K_r` of the polynomial `s^r + c_{r-1} s^{r-1} + ... + c_0` given by its
/// coefficients `c = [c_0, ..., c_{r-1}]`.
pub fn gains_from_coefficients(c: &[f64]) -> Vec<f64> {
    let r = c.len();
    (1..=r)
        .map(|j| if j == r { c[r - 1] } else { c[j - 1] / c[j] })
        .collect()
}

/// The coefficients `c_j = prod_{i=j+1}^{r} K_i`, `j = 0..r-1`, of the gains `k = [K_1..K_r]`.
pub fn coefficients_from_gains(k: &[f64]) -> Vec<f64> {
    let r = k.len();
    (0..r).map(|j| k[j..].iter().product()).collect()
}

/// The monic polynomial with roots `roots` (real coefficients assumed), `[c_0..c_{r-1}]`.
fn from_roots(roots: &[Complex<f64>]) -> Vec<f64> {
    // coefficients in ascending powers, leading 1
    let mut p = vec![Complex::new(1.0, 0.0)];
    for &z in roots {
        let mut q = vec![Complex::new(0.0, 0.0); p.len() + 1];
        for (k, &a) in p.iter().enumerate() {
            q[k + 1] += a;
            q[k] -= a * z;
        }
        p = q;
    }
    p[..roots.len()].iter().map(|z| z.re).collect()
}

/// The coefficients `[c_0..c_{r-1}]` of the pole pattern with bandwidth `w` \[rad/s\].
pub fn pattern(poles: Poles, r: usize, w: f64) -> Vec<f64> {
    let roots: Vec<Complex<f64>> = match poles {
        Poles::Repeated | Poles::Explicit => vec![Complex::new(-w, 0.0); r],
        Poles::Butterworth => (1..=r)
            .map(|k| {
                let a = std::f64::consts::PI * (2 * k + r - 1) as f64 / (2 * r) as f64;
                Complex::new(w * a.cos(), w * a.sin())
            })
            .collect(),
    };
    from_roots(&roots)
}

/// Whether `s^r + c_{r-1} s^{r-1} + ... + c_0` (`c = [c_0..c_{r-1}]`) has every root in the
/// open left half-plane (Routh: every entry of the first column positive).
pub fn hurwitz(c: &[f64]) -> bool {
    let r = c.len();
    // descending coefficients a_0 = 1, a_1 = c_{r-1}, ..., a_r = c_0
    let a: Vec<f64> = std::iter::once(1.0).chain(c.iter().rev().copied()).collect();
    let mut rows: Vec<Vec<f64>> = vec![
        a.iter().step_by(2).copied().collect(),
        a.iter().skip(1).step_by(2).copied().collect(),
    ];
    for _ in 2..=r {
        let (p, q) = (&rows[rows.len() - 2], &rows[rows.len() - 1]);
        if q[0].is_nan() || q[0] <= 0.0 {
            return false;
        }
        let next: Vec<f64> = (0..p.len().saturating_sub(1))
            .map(|k| {
                let pk = p.get(k + 1).copied().unwrap_or(0.0);
                let qk = q.get(k + 1).copied().unwrap_or(0.0);
                (q[0] * pk - p[0] * qk) / q[0]
            })
            .collect();
        rows.push(if next.is_empty() { vec![0.0] } else { next });
    }
    rows.iter().all(|row| row[0] > 0.0)
}

/// One channel group's cascade (the same gains on three channels), discretised.
#[derive(Debug, Clone, PartialEq)]
pub struct Cascade {
    /// The seed's `K_1..K_r` \[1/s\].
    pub k: Vec<f64>,
}

/// `(Phi, Gamma)` of a [`Cascade`] for one step length, padded to [`MAX_ORDER`].
pub type Zoh = (SMatrix<f64, MAX_ORDER, MAX_ORDER>, SVector<f64, MAX_ORDER>);

/// The state of three channels: `gamma_1..gamma_r` of each (zero beyond r).
pub type Gammas = [SVector<f64, MAX_ORDER>; 3];

impl Cascade {
    /// The cascade of the gains `k` (1 to [`MAX_ORDER`] positive values, checked by the caller).
    pub fn new(k: Vec<f64>) -> Self {
        Cascade { k }
    }

    /// The order r.
    pub fn order(&self) -> usize {
        self.k.len()
    }

    /// `A` and `B` of the module docs (r x r and r).
    pub fn continuous(&self) -> (DMatrix<f64>, Vec<f64>) {
        let r = self.order();
        let mut a = DMatrix::zeros(r, r);
        for i in 0..r {
            if i > 0 {
                a[(i, i - 1)] += self.k[i];
            }
            a[(i, r - 1)] -= self.k[i];
        }
        let mut b = vec![0.0; r];
        b[0] = self.k[0];
        (a, b)
    }

    /// `(Phi, Gamma)` for steps of `h`, padded to [`MAX_ORDER`] (a matrix exponential: the
    /// model caches it per step length).
    pub fn zoh(&self, h: f64) -> Zoh {
        let r = self.order();
        let (a, b) = self.continuous();
        let mut aug = DMatrix::zeros(r + 1, r + 1);
        for i in 0..r {
            for j in 0..r {
                aug[(i, j)] = a[(i, j)] * h;
            }
            aug[(i, r)] = b[i] * h;
        }
        let e = aug.exp();
        let mut phi = SMatrix::<f64, MAX_ORDER, MAX_ORDER>::zeros();
        let mut gamma = SVector::<f64, MAX_ORDER>::zeros();
        for i in 0..r {
            for j in 0..r {
                phi[(i, j)] = e[(i, j)];
            }
            gamma[i] = e[(i, r)];
        }
        (phi, gamma)
    }

    /// The estimate of each channel, `gamma_r`.
    pub fn output(&self, g: &Gammas) -> [f64; 3] {
        let r = self.order();
        [g[0][r - 1], g[1][r - 1], g[2][r - 1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gains_and_coefficients_are_inverse_and_match_the_seed() {
        // r = 1: K/(s + K); r = 2: K2 = 2 zeta wn, K1 K2 = wn^2
        assert_eq!(coefficients_from_gains(&[7.0]), vec![7.0]);
        let (wn, zeta) = (8.0, 0.6);
        let c = coefficients_from_gains(&[wn / (2.0 * zeta), 2.0 * zeta * wn]);
        assert!((c[0] - wn * wn).abs() < 1e-12 && (c[1] - 2.0 * zeta * wn).abs() < 1e-12);
        let k = [2.0, 3.0, 5.0, 7.0];
        let back = gains_from_coefficients(&coefficients_from_gains(&k));
        assert!(k.iter().zip(&back).all(|(a, b)| (a - b).abs() < 1e-12));
        // the cascade's A, B realise c_0 / poly: characteristic polynomial of A
        let cas = Cascade::new(k.to_vec());
        let (a, _) = cas.continuous();
        let ev = a.clone().complex_eigenvalues();
        let c = coefficients_from_gains(&k);
        for z in ev.iter() {
            let mut v = Complex::new(1.0, 0.0);
            for ci in c.iter().rev() {
                v = v * z + ci;
            }
            assert!(v.norm() < 1e-8, "{z}: {v}");
        }
    }

    #[test]
    fn patterns() {
        // (s + 2)^3 = s^3 + 6 s^2 + 12 s + 8
        let c = pattern(Poles::Repeated, 3, 2.0);
        assert!((c[0] - 8.0).abs() < 1e-12 && (c[1] - 12.0).abs() < 1e-12 && (c[2] - 6.0).abs() < 1e-12);
        // Butterworth 2: s^2 + sqrt2 w s + w^2; 3: s^3 + 2 s^2 + 2 s + 1 (w = 1)
        let b2 = pattern(Poles::Butterworth, 2, 3.0);
        assert!((b2[0] - 9.0).abs() < 1e-12 && (b2[1] - 3.0 * 2f64.sqrt()).abs() < 1e-12);
        let b3 = pattern(Poles::Butterworth, 3, 1.0);
        assert!(
            b3.iter().zip([1.0, 2.0, 2.0]).all(|(a, b)| (a - b).abs() < 1e-12),
            "{b3:?}"
        );
    }

    #[test]
    fn routh_hurwitz() {
        for r in 1..=MAX_ORDER {
            assert!(hurwitz(&pattern(Poles::Repeated, r, 3.0)), "repeated {r}");
            assert!(hurwitz(&pattern(Poles::Butterworth, r, 3.0)), "butterworth {r}");
        }
        // s^3 + s^2 + s + 5: c2 c1 = 1 < c0 = 5
        assert!(!hurwitz(&[5.0, 1.0, 1.0]));
        assert!(hurwitz(&[0.9, 1.0, 1.0]));
        // a root at +1: (s - 1)(s + 2) = s^2 + s - 2
        assert!(!hurwitz(&[-2.0, 1.0]));
        // positive coefficients but unstable at order 5: (s^2 - 0.1 s + 4)(s + 3)^3 has all
        // coefficients positive
        let c = from_roots(&[
            Complex::new(0.05, (4.0f64 - 0.0025).sqrt()),
            Complex::new(0.05, -(4.0f64 - 0.0025).sqrt()),
            Complex::new(-3.0, 0.0),
            Complex::new(-3.0, 0.0),
            Complex::new(-3.0, 0.0),
        ]);
        assert!(c.iter().all(|&x| x > 0.0), "{c:?}");
        assert!(!hurwitz(&c));
    }
}
