//! The equations of seed 003 sec. 4.2, pure functions (no FMI).
//!
//! Horizontal plane, NED: `eta = [x, y]` (north, east), `psi` heading from north towards east,
//! `nu = [u, v]` body surge/sway, `R(psi) = [[c, -s], [s, c]]` maps body to world,
//! `S = [[0, -1], [1, 0]]`, so `R' = R S r`. Plant (seed 003 sec. 4.2):
//!
//! ```text
//! M nu' + S M nu r + D nu = [tau_u, 0]^T + R^T(psi) b
//! m33 r' + (m22 - m11) u v + d33 r = tau_r + w3
//! ```
//!
//! Path following (derivation in the documentation fragment): `e = R^T (eta - eta_d)`,
//! `z1 = nu - v_r R^T eta_d^w + k_e M^-1 e`, `mu = z1 - delta` (constant design vector
//! `delta`), `M mu' = [tau_u, 0]^T + gamma r - S M mu r + h2 + R^T b`, with
//! `gamma = -S M delta + v_r (M S - S M) R^T eta_d^w`,
//! `h2 = -D nu - v_r^2 M R^T eta_d^ww + k_e (nu - v_r R^T eta_d^w)` (for `v_r' = 0`, `w' = v_r`).
//! `[tau_u, r_d]` solve `[[1, gamma1], [0, gamma2]] [tau_u, r_d]^T = -M^-1 e - h2 - R^T b_hat - k_mu mu`;
//! `tau_r = (m22 - m11) u v + d33 r - w3_hat + m33 r_d' - k_z2 z2 - gamma^T M mu`, `z2 = r - r_d`;
//! `b_hat' = Lambda^-1 R M mu`, `w3_hat' = z2 / sigma`.

use nalgebra::{Matrix2, Vector2};
use path::Path;

/// `S = [[0, -1], [1, 0]]`.
pub fn s_mat() -> Matrix2<f64> {
    Matrix2::new(0.0, -1.0, 1.0, 0.0)
}

/// `R(psi)`, body to world in the horizontal plane.
pub fn rot(psi: f64) -> Matrix2<f64> {
    let (s, c) = psi.sin_cos();
    Matrix2::new(c, -s, s, c)
}

/// Model parameters the controller believes (diagonal, seed 003 sec. 4.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plant {
    /// `m11, m22, m33` [kg, kg, kg m2].
    pub m: [f64; 3],
    /// `d11, d22, d33` [N s/m, N s/m, N m s/rad].
    pub d: [f64; 3],
}

/// Path-following gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// `k_e` > 0 [N s/m = kg/s].
    pub k_e: f64,
    /// `k_mu` > 0 [1/s].
    pub k_mu: f64,
    /// `k_z2` > 0 [N m s/rad].
    pub k_z2: f64,
    /// `Lambda` > 0 (b_hat' = Lambda^-1 R M mu) [kg/s].
    pub lambda: f64,
    /// `sigma` > 0 (w3_hat' = z2 / sigma) [N m s... see doc].
    pub sigma: f64,
    /// The constant design vector `delta` [m/s] (z1 = mu + delta).
    pub delta: [f64; 2],
    /// Smallest `|gamma2|` used in the division (regularisation) [kg m/s].
    pub gamma2_min: f64,
    /// Saturation of the desired yaw rate [rad/s].
    pub r_max: f64,
}

/// The measured vehicle state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    /// Position north, east [m].
    pub eta: Vector2<f64>,
    /// Heading [rad].
    pub psi: f64,
    /// Surge, sway [m/s].
    pub nu: Vector2<f64>,
    /// Yaw rate [rad/s].
    pub r: f64,
}

/// The formation reference `eta_id(w) = eta_d(w) + R(psi_d(w)) l` and its first two
/// w-derivatives (horizontal plane).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// `eta_id` [m].
    pub eta: Vector2<f64>,
    /// `d eta_id / dw`.
    pub eta_w: Vector2<f64>,
    /// `d2 eta_id / dw2`.
    pub eta_ww: Vector2<f64>,
    /// Path tangent azimuth `psi_d(w)` [rad].
    pub psi_d: f64,
}

/// `eta_id(w)` for the offset `l = [along, right]` in the path frame. The tangent azimuth and its
/// w-derivatives come from the horizontal components of `p', p'', p'''`:
/// `psi' = (x' y'' - y' x'') / (x'^2 + y'^2)`, `psi''` its derivative.
pub fn reference(path: &Path, w: f64, l: [f64; 2]) -> Reference {
    let [p, d1, d2, d3] = path.derivatives(w);
    let (x1, y1, x2, y2, x3, y3) = (d1.x, d1.y, d2.x, d2.y, d3.x, d3.y);
    let den = (x1 * x1 + y1 * y1).max(1e-12);
    let num = x1 * y2 - y1 * x2;
    let dnum = x1 * y3 - y1 * x3;
    let dden = 2.0 * (x1 * x2 + y1 * y2);
    let psi_d = y1.atan2(x1);
    let psi_w = num / den;
    let psi_ww = (dnum * den - num * dden) / (den * den);
    let r = rot(psi_d);
    let s = s_mat();
    let l = Vector2::new(l[0], l[1]);
    let rl = r * l;
    let rsl = r * s * l;
    Reference {
        eta: Vector2::new(p.x, p.y) + rl,
        eta_w: Vector2::new(x1, y1) + rsl * psi_w,
        eta_ww: Vector2::new(x2, y2) - rl * (psi_w * psi_w) + rsl * psi_ww,
        psi_d,
    }
}

/// The path-following quantities at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tracking {
    /// `e = R^T (eta - eta_id)` [m].
    pub e: Vector2<f64>,
    /// `mu = z1 - delta` [m/s].
    pub mu: Vector2<f64>,
    /// `gamma` (coefficient of r in M mu').
    pub gamma: Vector2<f64>,
    /// Surge force [N].
    pub tau_u: f64,
    /// Desired yaw rate [rad/s].
    pub r_d: f64,
}

/// The surge force and the desired yaw rate (backstepping steps 1 and 2), for the path speed
/// `v_r = w'` (held over the step) and the current estimate `b_hat` (world frame).
pub fn tracking(p: &Plant, g: &Gains, x: &Vehicle, rf: &Reference, v_r: f64, b_hat: &Vector2<f64>) -> Tracking {
    let m = Matrix2::new(p.m[0], 0.0, 0.0, p.m[1]);
    let m_inv = Matrix2::new(1.0 / p.m[0], 0.0, 0.0, 1.0 / p.m[1]);
    let d = Matrix2::new(p.d[0], 0.0, 0.0, p.d[1]);
    let s = s_mat();
    let rt = rot(x.psi).transpose();
    let e = rt * (x.eta - rf.eta);
    let w = rt * rf.eta_w;
    let delta = Vector2::new(g.delta[0], g.delta[1]);
    let z1 = x.nu - w * v_r + m_inv * e * g.k_e;
    let mu = z1 - delta;
    let gamma = -(s * m * delta) + (m * s - s * m) * w * v_r;
    let h2 = -(d * x.nu) - m * (rt * rf.eta_ww) * (v_r * v_r) + (x.nu - w * v_r) * g.k_e;
    let rhs = -(m_inv * e) - h2 - rt * b_hat - mu * g.k_mu;
    let g2 = if gamma.y.abs() >= g.gamma2_min {
        gamma.y
    } else if gamma.y < 0.0 {
        -g.gamma2_min
    } else {
        g.gamma2_min
    };
    let r_d = (rhs.y / g2).clamp(-g.r_max, g.r_max);
    let tau_u = rhs.x - gamma.x * r_d;
    Tracking {
        e,
        mu,
        gamma,
        tau_u,
        r_d,
    }
}

/// The yaw moment (backstepping step 3) and `z2 = r - r_d`.
pub fn yaw_moment(p: &Plant, g: &Gains, x: &Vehicle, t: &Tracking, r_d_dot: f64, w3_hat: f64) -> (f64, f64) {
    let m = Matrix2::new(p.m[0], 0.0, 0.0, p.m[1]);
    let z2 = x.r - t.r_d;
    let tau_r = (p.m[1] - p.m[0]) * x.nu.x * x.nu.y + p.d[2] * x.r - w3_hat + p.m[2] * r_d_dot
        - g.k_z2 * z2
        - t.gamma.dot(&(m * t.mu));
    (tau_r, z2)
}

/// Adaptation rates: `(b_hat', w3_hat')` = `(Lambda^-1 R M mu, z2 / sigma)`.
pub fn adaptation(p: &Plant, g: &Gains, psi: f64, mu: &Vector2<f64>, z2: f64) -> (Vector2<f64>, f64) {
    let mmu = Vector2::new(p.m[0] * mu.x, p.m[1] * mu.y);
    (rot(psi) * mmu / g.lambda, z2 / g.sigma)
}

/// Projection of an estimate onto the disc `|b| <= b_max` (after the update step): the
/// discrete form of the projection operator of robust adaptive control, which leaves the
/// seed's update law untouched inside the disc and keeps the estimate bounded outside it.
pub fn project_disc(b: Vector2<f64>, b_max: f64) -> Vector2<f64> {
    let n = b.norm();
    if n > b_max { b * (b_max / n) } else { b }
}

/// `sgn(s)`, or the boundary layer `sat(s / eps)` when `eps > 0`.
pub fn sign(s: f64, eps: f64) -> f64 {
    if eps > 0.0 {
        (s / eps).clamp(-1.0, 1.0)
    } else if s > 0.0 {
        1.0
    } else if s < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// One neighbour's data as used by the law: weight (0 = no edge or link down), path parameter,
/// path parameter rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Neighbour {
    /// Edge weight `a_ij` (already multiplied by the link status).
    pub a: f64,
    /// `w_j`.
    pub w: f64,
    /// `w_j'`.
    pub w_dot: f64,
}

/// Law 0 (fixed/switching topology, seed 003 sec. 4.2):
/// `w_i' = -alpha s - beta sgn(s)`, `s = sum_j a_ij (w_i - w_j)` (j = 0 the virtual leader).
/// Returns `(w_i', s)`.
pub fn sign_consensus(w_i: f64, nbrs: &[Neighbour], alpha: f64, beta: f64, eps: f64) -> (f64, f64) {
    let s: f64 = nbrs.iter().map(|n| n.a * (w_i - n.w)).sum();
    (-alpha * s - beta * sign(s, eps), s)
}

/// Law 1 (communication delay, seed 003 sec. 4.2, sign corrected, see the documentation):
/// `w_i' = (1 / sum a_ij) sum a_ij { w_j'(t - tau) - gamma [w_i - w_j(t - tau)] }`, the delayed
/// values being those in `nbrs`. `None` when no edge is up (the caller holds its last rate).
/// Returns `(w_i', s)` with `s = sum a_ij (w_i - w_j)`.
pub fn delayed_consensus(w_i: f64, nbrs: &[Neighbour], gamma: f64) -> Option<(f64, f64)> {
    let sum_a: f64 = nbrs.iter().map(|n| n.a).sum();
    if sum_a <= 0.0 {
        return None;
    }
    let s: f64 = nbrs.iter().map(|n| n.a * (w_i - n.w)).sum();
    let v: f64 = nbrs.iter().map(|n| n.a * n.w_dot).sum();
    Some(((v - gamma * s) / sum_a, s))
}

/// The finite-time bounds of the sign law for the matrix `Mg = L + diag(a_i0)` (followers only)
/// and the initial disagreement `x0 = w(0) - w_0(0) 1`, with `beta > v_l`:
/// `(t_seed, t_tight)` where `t_seed = lmax |x0| / ((beta - v_l) lmin)` (seed 003 sec. 4.2, with
/// `lambda_max(M)` inside the root as printed) and `t_tight = sqrt(x0^T Mg x0) sqrt(lmax) /
/// ((beta - v_l) lmin)` (Cao and Ren's form, `<= t_seed`). `None` if `Mg` is not positive definite.
pub fn finite_time_bounds(
    mg: &nalgebra::DMatrix<f64>,
    x0: &nalgebra::DVector<f64>,
    beta: f64,
    v_l: f64,
) -> Option<(f64, f64)> {
    let eig = nalgebra::SymmetricEigen::new(mg.clone()).eigenvalues;
    let lmin = eig.min();
    let lmax = eig.max();
    if lmin <= 0.0 || beta <= v_l {
        return None;
    }
    let k = (beta - v_l) * lmin;
    let t_seed = lmax * x0.norm() / k;
    let t_tight = x0.dot(&(mg * x0)).sqrt() * lmax.sqrt() / k;
    Some((t_seed, t_tight))
}
