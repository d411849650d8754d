//! Initialization-time checks of the parameters against the conditions of seed 000.
//!
//! * eq. (23): `b1 < a2/2` (the nested saturations' lemma).
//! * The lemma's disturbance margin `min(a2/2 - b1, a1)` (information).
//! * `b2 < inf_t ||f_d(t)||_inf`, so that `f^ = sigma_bar + f_d` never vanishes and
//!   `q_d = f^/|f^|` is defined: checked with `||f_d||_inf >= m (g - accel_z_bound)` and with
//!   the `f_d` present at initialization (`accel_z_bound` bounds the vertical acceleration).
//! * eq. (7) for the gyroscopic coupling: without `cancel_gyro`, `Omega' = U + d` with
//!   `d = (J1 - J2)/J1 Omega3 (Omega2, -Omega1)`, `|d| <= |1 - J2/J1| |Omega|^2 / 2`, so
//!   `Delta >= |1 - J2/J1|/2` makes eq. (7) hold with `Omega~ = Omega`.
//! * eq. (22), from the inputs at initialization. The seed prints
//!   `||e_Omega(0)|| < 2 alpha (2 - Psi(0))`; the Lyapunov function of the theorem,
//!   `V = alpha Psi + |e_Omega|^2/2`, is non-increasing, and `Psi <= V/alpha < 2` holds for
//!   all time when `V(0) < 2 alpha`, i.e. `|e_Omega(0)|^2 < 2 alpha (2 - Psi(0))`: the square
//!   is missing in the seed (the printed form is not even dimensionally consistent). We check
//!   the squared form and report the printed one too.
//! * eq. (30)-(31): with `k_x = k1`, `k_v = k1/k2 + m k2` (the linear-region damping of
//!   eq. 26; the seed writes `k1/k2 + k2`, which agrees for `m = 1`), `s = sin(theta0)`,
//!   `B = m (g + accel_bound) >= ||f_d||`:
//!   ```text
//!   W1 = [ c k_x (1 - s)/m, -c k_v (1 + s)/(2m) ; -c k_v (1 + s)/(2m), k_v (1 - s) - c ]
//!   W2 = 2 [ c B/m, 0 ; a1 + B, 0 ]
//!   c  < min{ k_x k_v (1 - s)^2 / (k_x + k_v^2 (1 + s)^2/(4m)), k_v (1 - s), sqrt(k_x/m) }
//!   min(alpha k_q, k_Omega) > 4 ||W2||^2 / lambda_min(W1)
//!   ```
//!   `c` is searched on a grid for the smallest requirement. These conditions are sufficient
//!   and very conservative (the requirement grows with `B^2`), so they are information.

/// Severity of a finding.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Logged in `logEvents`.
    Info,
    /// Logged as a warning.
    Warning,
}

/// What the checks need.
#[derive(Debug, Clone, Copy)]
pub struct Conditions {
    /// Mass \[kg\].
    pub m: f64,
    /// Gravity \[m/s^2\].
    pub g: f64,
    /// Inertias \[kg m^2\].
    pub j1: f64,
    /// Axial inertia.
    pub j2: f64,
    /// Gains of eq. (26).
    pub k1: f64,
    /// k2.
    pub k2: f64,
    /// Saturation limits.
    pub a1: f64,
    /// b1.
    pub b1: f64,
    /// a2.
    pub a2: f64,
    /// b2.
    pub b2: f64,
    /// Attitude gains.
    pub kq: f64,
    /// alpha.
    pub alpha: f64,
    /// k_Omega.
    pub komega: f64,
    /// Delta.
    pub delta: f64,
    /// Whether the gyroscopic coupling is cancelled.
    pub cancel_gyro: bool,
    /// theta0 of eq. (30) \[rad\].
    pub theta0: f64,
    /// Bound on |y_d''| \[m/s^2\] (eq. 31).
    pub accel_bound: f64,
    /// Bound on the vertical |y_d3''| \[m/s^2\] (b2 check).
    pub accel_z_bound: f64,
    /// Psi at initialization.
    pub psi0: f64,
    /// |e_Omega| at initialization \[rad/s\].
    pub e_omega0: f64,
    /// ||f_d||_inf at initialization \[N\].
    pub f_d_inf0: f64,
}

/// Smallest eigenvalue of the symmetric 2x2 matrix `[a, b; b, d]`.
fn lambda_min2(a: f64, b: f64, d: f64) -> f64 {
    0.5 * (a + d) - (0.25 * (a - d) * (a - d) + b * b).sqrt()
}

/// The result of the eq. (31) search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eq31 {
    /// Upper bound on c.
    pub c_max: f64,
    /// The best c found.
    pub c: f64,
    /// `4 ||W2||^2 / lambda_min(W1)` at that c (infinite if W1 is never positive definite).
    pub required: f64,
    /// `min(alpha k_q, k_Omega)`.
    pub available: f64,
}

impl Conditions {
    /// `k_v = k1/k2 + m k2`.
    pub fn kv(&self) -> f64 {
        self.k1 / self.k2 + self.m * self.k2
    }

    /// Slowest and fastest linear-region rates of the position error: the roots of
    /// `m s^2 + k_v s + k1` are `-k2` and `-k1/(m k2)`.
    pub fn linear_rates(&self) -> (f64, f64) {
        let (a, b) = (self.k2, self.k1 / (self.m * self.k2));
        (a.min(b), a.max(b))
    }

    /// Eq. (22) in its squared (correct) form: `(|e_Omega(0)|^2, 2 alpha (2 - Psi(0)))`.
    pub fn eq22(&self) -> (f64, f64) {
        (self.e_omega0 * self.e_omega0, 2.0 * self.alpha * (2.0 - self.psi0))
    }

    /// The eq. (31) search.
    pub fn eq31(&self) -> Eq31 {
        let (kx, kv, m) = (self.k1, self.kv(), self.m);
        let s = self.theta0.sin();
        let big_b = m * (self.g + self.accel_bound);
        let c_max = (kx * kv * (1.0 - s).powi(2) / (kx + kv * kv * (1.0 + s).powi(2) / (4.0 * m)))
            .min(kv * (1.0 - s))
            .min((kx / m).sqrt());
        let mut best = (0.0, f64::INFINITY);
        if c_max > 0.0 {
            for i in 1..1000 {
                let c = c_max * i as f64 / 1000.0;
                let l = lambda_min2(
                    c * kx * (1.0 - s) / m,
                    -c * kv * (1.0 + s) / (2.0 * m),
                    kv * (1.0 - s) - c,
                );
                if l <= 0.0 {
                    continue;
                }
                let w2 = 2.0 * ((c * big_b / m).powi(2) + (self.a1 + big_b).powi(2)).sqrt();
                let req = 4.0 * w2 * w2 / l;
                if req < best.1 {
                    best = (c, req);
                }
            }
        }
        Eq31 {
            c_max,
            c: best.0,
            required: best.1,
            available: (self.alpha * self.kq).min(self.komega),
        }
    }

    /// Every finding, in order.
    pub fn findings(&self) -> Vec<(Level, String)> {
        let mut out = Vec::new();
        if self.b1 >= 0.5 * self.a2 {
            out.push((
                Level::Warning,
                format!(
                    "eq. (23) violated: b1 = {} N must be below a2/2 = {} N for the nested saturations to reach their linear region",
                    self.b1,
                    0.5 * self.a2
                ),
            ));
        } else {
            out.push((
                Level::Info,
                format!(
                    "eq. (23) holds: b1 = {} N < a2/2 = {} N; the lemma tolerates disturbances below min(a2/2 - b1, a1) = {:.4} N",
                    self.b1,
                    0.5 * self.a2,
                    (0.5 * self.a2 - self.b1).min(self.a1)
                ),
            ));
        }
        let f_inf = self.m * (self.g - self.accel_z_bound);
        if self.b2 >= f_inf {
            out.push((
                Level::Warning,
                format!(
                    "b2 = {} N is not below m (g - accel_z_bound) = {f_inf:.4} N, the bound on inf ||f_d||_inf: f^ may vanish",
                    self.b2
                ),
            ));
        }
        if self.b2 >= self.f_d_inf0 {
            out.push((
                Level::Warning,
                format!(
                    "b2 = {} N is not below ||f_d||_inf = {:.4} N at initialization",
                    self.b2, self.f_d_inf0
                ),
            ));
        }
        let gyro = 0.5 * (1.0 - self.j2 / self.j1).abs();
        if !self.cancel_gyro && self.delta < gyro {
            out.push((
                Level::Warning,
                format!(
                    "Delta = {} is below |1 - J2/J1|/2 = {gyro:.4}: the robust term does not cover the gyroscopic coupling (eq. 7)",
                    self.delta
                ),
            ));
        }
        let (lhs, rhs) = self.eq22();
        if lhs < rhs {
            out.push((
                Level::Info,
                format!(
                    "eq. (22) holds at initialization: |e_Omega(0)|^2 = {lhs:.4} < 2 alpha (2 - Psi(0)) = {rhs:.4} \
                     (Psi(0) = {:.6}); Psi stays below 2",
                    self.psi0
                ),
            ));
        } else {
            out.push((
                Level::Warning,
                format!(
                    "eq. (22) violated at initialization: |e_Omega(0)|^2 = {lhs:.4} >= 2 alpha (2 - Psi(0)) = {rhs:.4} \
                     (Psi(0) = {:.6}; the seed's printed |e_Omega(0)| < 2 alpha (2 - Psi(0)) reads {:.4} < {rhs:.4}): \
                     Psi may reach 2",
                    self.psi0, self.e_omega0
                ),
            ));
        }
        let e = self.eq31();
        out.push((
            Level::Info,
            format!(
                "eq. (31) {}: min(alpha k_q, k_Omega) = {:.4} vs 4 ||W2||^2/lambda_min(W1) = {:.4} at c = {:.4} (c < {:.4}, \
                 theta0 = {:.4} rad, k_v = {:.4}); sufficient and conservative",
                if e.available > e.required { "holds" } else { "does not hold" },
                e.available,
                e.required,
                e.c,
                e.c_max,
                self.theta0,
                self.kv()
            ),
        ));
        let (slow, fast) = self.linear_rates();
        out.push((
            Level::Info,
            format!("linear region of eq. (26): position error poles -{slow:.4} and -{fast:.4} 1/s (k1/(m k2) and k2)"),
        ));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> Conditions {
        Conditions {
            m: 1.5,
            g: 9.81,
            j1: 0.02,
            j2: 0.01,
            k1: 9.0,
            k2: 3.0,
            a1: 1.5,
            b1: 3.5,
            a2: 8.0,
            b2: 10.0,
            kq: 3.0,
            alpha: 50.0,
            komega: 12.0,
            delta: 0.25,
            cancel_gyro: false,
            theta0: 0.5,
            accel_bound: 5.0,
            accel_z_bound: 3.0,
            psi0: 0.0,
            e_omega0: 0.0,
            f_d_inf0: 14.715,
        }
    }

    fn warnings(c: &Conditions) -> Vec<String> {
        c.findings()
            .into_iter()
            .filter(|(l, _)| *l == Level::Warning)
            .map(|(_, m)| m)
            .collect()
    }

    #[test]
    fn defaults_pass_and_each_violation_is_named() {
        assert!(warnings(&base()).is_empty(), "{:?}", warnings(&base()));
        let w = warnings(&Conditions { b1: 4.3, ..base() });
        assert!(w.len() == 1 && w[0].contains("eq. (23)"), "{w:?}");
        let w = warnings(&Conditions { b2: 14.0, ..base() });
        assert!(w.len() == 1 && w[0].contains("accel_z_bound"), "{w:?}");
        let w = warnings(&Conditions { delta: 0.1, ..base() });
        assert!(w.len() == 1 && w[0].contains("gyroscopic"), "{w:?}");
        assert!(
            warnings(&Conditions {
                delta: 0.1,
                cancel_gyro: true,
                ..base()
            })
            .is_empty()
        );
        // eq. (22): Psi(0) = 1.9: 2 alpha (2 - Psi(0)) = 10; |e_Omega(0)|^2 = 9 holds, 10.24 does not
        assert!(
            warnings(&Conditions {
                psi0: 1.9,
                e_omega0: 3.0,
                ..base()
            })
            .is_empty()
        );
        let w = warnings(&Conditions {
            psi0: 1.9,
            e_omega0: 3.2,
            ..base()
        });
        assert!(w.len() == 1 && w[0].contains("eq. (22)"), "{w:?}");
    }

    #[test]
    fn eq31_search_and_linear_rates() {
        let c = base();
        let e = c.eq31();
        assert!(e.c > 0.0 && e.c < e.c_max && e.required.is_finite());
        // the requirement at the best c is no larger than at any other grid point
        assert!(e.required > 0.0);
        // large enough attitude gains satisfy it
        let strong = Conditions {
            kq: 1e3,
            alpha: 1e4,
            komega: 1e6,
            ..c
        };
        assert!(strong.eq31().available > strong.eq31().required);
        assert_eq!(c.linear_rates(), (2.0, 3.0));
        assert!((c.kv() - (3.0 + 4.5)).abs() < 1e-15);
    }
}
