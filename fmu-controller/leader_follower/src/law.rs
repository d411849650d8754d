//! The equations of seed 003 sec. 4.1, pure functions (no FMI).
//!
//! NED horizontal plane: positions `[x, y]` (north, east), headings from north towards east,
//! body surge/sway `[u, v]`, yaw rate `r`. Plant (seed 003 sec. 4.1, tau = [tau1, 0, tau2]):
//!
//! ```text
//! m11 u' = m22 v r - d11 u + tau1 + w1
//! m22 v' = -m11 u r - d22 v + w2
//! m33 r' = (m11 - m22) u v - d33 r + tau2 + w3
//! ```

/// One horizontal-plane state (position, heading, body velocities).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// North, east [m].
    pub p: [f64; 2],
    /// Heading [rad].
    pub psi: f64,
    /// Surge, sway [m/s].
    pub nu: [f64; 2],
    /// Yaw rate [rad/s].
    pub r: f64,
}

/// Wraps an angle to `[-pi, pi)`.
pub fn wrap(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
}

/// The virtual reference `eta_r = eta_m + R(psi_m) l` with `l = [d cos theta, d sin theta]`
/// and its velocity `v_r = [u_m - d_y r_m, v_m + d_x r_m]` (leader body frame, seed 003 sec. 4.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// `eta_r` (north, east) [m].
    pub p: [f64; 2],
    /// Speed `U_r = |v_r|` [m/s].
    pub speed: f64,
    /// Course `psi_w = psi_m + atan2(v_r2, v_r1)` [rad].
    pub course: f64,
}

/// The reference point of the follower.
pub fn reference(leader: &State, d: f64, theta: f64) -> Reference {
    let (dx, dy) = (d * theta.cos(), d * theta.sin());
    let (s, c) = leader.psi.sin_cos();
    let p = [leader.p[0] + c * dx - s * dy, leader.p[1] + s * dx + c * dy];
    let vr = [leader.nu[0] - dy * leader.r, leader.nu[1] + dx * leader.r];
    Reference {
        p,
        speed: vr[0].hypot(vr[1]),
        course: leader.psi + vr[1].atan2(vr[0]),
    }
}

/// Line-of-sight variables and the kinematic (virtual) controls of seed 003 sec. 4.1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematic {
    /// Distance follower - reference [m].
    pub rho: f64,
    /// Line-of-sight angle relative to the follower's heading [rad].
    pub alpha: f64,
    /// Angle between the line of sight and the reference's course [rad].
    pub chi: f64,
    /// Desired surge `alpha_u` [m/s].
    pub alpha_u: f64,
    /// Desired yaw rate `alpha_r` [rad/s].
    pub alpha_r: f64,
}

/// `rho`, `alpha`, `chi` and the virtual controls
/// `alpha_u = k5 (rho - delta) + U_r cos chi` (sign derived: the seed's `-k5` makes
/// `rho_bar' = +k5 rho_bar`), `alpha_r = sin(alpha) u/rho - cos(alpha) v/rho - U_r sin(chi)/rho + k4 alpha`.
/// `rho` is bounded below by `rho_min` in the divisions.
pub fn kinematic(f: &State, rf: &Reference, delta: f64, k4: f64, k5: f64, rho_min: f64) -> Kinematic {
    let (dx, dy) = (rf.p[0] - f.p[0], rf.p[1] - f.p[1]);
    let rho = dx.hypot(dy);
    let los = dy.atan2(dx);
    let alpha = wrap(los - f.psi);
    let chi = wrap(los - rf.course);
    let rd = rho.max(rho_min);
    let (sa, ca) = alpha.sin_cos();
    let alpha_u = k5 * (rho - delta) + rf.speed * chi.cos();
    let alpha_r = sa * f.nu[0] / rd - ca * f.nu[1] / rd - rf.speed * chi.sin() / rd + k4 * alpha;
    Kinematic {
        rho,
        alpha,
        chi,
        alpha_u,
        alpha_r,
    }
}

/// The cross terms of the dynamic control that cancel the coupling of `z` into the kinematic
/// errors: `rho_bar' = -k5 rho_bar + g alpha - cos(alpha) z1`, `alpha' = -k4 alpha + sin(alpha)/rho z1 - z2`,
/// so `tau1 += rho_bar cos(alpha) - alpha sin(alpha)/rho`, `tau2 += alpha`.
pub fn cross_terms(k: &Kinematic, delta: f64, rho_min: f64) -> [f64; 2] {
    let rho_bar = k.rho - delta;
    [
        rho_bar * k.alpha.cos() - k.alpha * k.alpha.sin() / k.rho.max(rho_min),
        k.alpha,
    ]
}

/// The k5 condition of seed 003 sec. 4.1: `0 < k5 < d22/m11 - U_max/delta`.
pub fn k5_condition(k5: f64, d22: f64, m11: f64, u_max: f64, delta: f64) -> Result<(), String> {
    let bound = d22 / m11 - u_max / delta;
    if k5 > 0.0 && k5 < bound {
        Ok(())
    } else {
        Err(format!(
            "k5 = {k5} violates 0 < k5 < d22/m11 - U_max/delta = {d22}/{m11} - {u_max}/{delta} = {bound} (seed 003 sec. 4.1)"
        ))
    }
}

/// A Gaussian RBF network `S(Z)`: a constant node plus `levels^dim` centres on a regular grid
/// over the normalised input `Z_k / range_k` in `[-1, 1]`, `S_j = exp(-|Z/range - c_j|^2 / width^2)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Rbf {
    centres: Vec<Vec<f64>>,
    range: Vec<f64>,
    width: f64,
}

impl Rbf {
    /// The grid network.
    pub fn grid(levels: usize, range: &[f64], width: f64) -> Result<Rbf, String> {
        if levels == 0 || levels > 7 {
            return Err(format!("nn_levels = {levels} must be in 1..=7"));
        }
        let positive = |x: f64| x > 0.0 && x.is_finite();
        if !positive(width) || !range.iter().all(|r| positive(*r)) {
            return Err("nn_width and nn_range[k] must be positive".into());
        }
        let dim = range.len();
        let grid: Vec<f64> = (0..levels)
            .map(|k| {
                if levels == 1 {
                    0.0
                } else {
                    -1.0 + 2.0 * k as f64 / (levels - 1) as f64
                }
            })
            .collect();
        let n = levels.pow(dim as u32);
        let centres = (0..n)
            .map(|mut idx| {
                (0..dim)
                    .map(|_| {
                        let c = grid[idx % levels];
                        idx /= levels;
                        c
                    })
                    .collect()
            })
            .collect();
        Ok(Rbf {
            centres,
            range: range.to_vec(),
            width,
        })
    }

    /// Number of nodes (including the constant one).
    pub fn len(&self) -> usize {
        self.centres.len() + 1
    }

    /// Always false (the constant node).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// `S(Z)`.
    pub fn eval(&self, z: &[f64], out: &mut Vec<f64>) {
        out.clear();
        out.push(1.0);
        let w2 = self.width * self.width;
        for c in &self.centres {
            let d2: f64 = c
                .iter()
                .zip(z)
                .zip(&self.range)
                .map(|((c, z), r)| {
                    let e = z / r - c;
                    e * e
                })
                .sum();
            out.push((-d2 / w2).exp());
        }
    }
}
