//! The control law, FFI-free: Serret-Frenet kinematics and line-of-sight outer loop, the RBF
//! neural-network adaptive inner loop (seed 003 sec. 3.3, "RBF neural network adaptive control
//! design for the inner-loop"), the Lyapunov equation of its error dynamics, and the surge-speed
//! feed-forward from the REMUS 100 thrust-drag balance.
//!
//! Frames: NED world (e3 down), FRD body, ZYX Euler angles; SF = Serret-Frenet frame
//! `{t, n, b}` of the path at the path parameter `varpi`; W = velocity frame (x along the velocity
//! over ground). All angles rad, lengths m.

use nalgebra::{Matrix3, Vector3};

/// Largest number of RBF nodes per axis of the 2-D grid.
pub const MAX_PER_AXIS: usize = 7;
/// Largest number of RBF nodes of one network.
pub const MAX_NODES: usize = MAX_PER_AXIS * MAX_PER_AXIS;

/// Solution `P = [[p11, p12], [p12, p22]]` of the Lyapunov equation `A^T P + P A = -Q` of the
/// error dynamics `e' = A e`, `A = [[0, 1], [-k1, -k2]]` (companion form of
/// `e'' + k2 e' + k1 e = 0`, `K_c = [k1, k2]`), `Q = diag(q1, q2)`. Elementwise:
/// `(1,1): -2 k1 p12 = -q1`, `(1,2): p11 - k2 p12 - k1 p22 = 0`, `(2,2): 2 (p12 - k2 p22) = -q2`,
/// so `p12 = q1/(2 k1)`, `p22 = (p12 + q2/2)/k2`, `p11 = k1 p22 + k2 p12`. Positive definite for
/// `k1, k2, q1, q2 > 0` (A Hurwitz, Q > 0). Errors if a gain is not positive.
pub fn lyapunov2(k1: f64, k2: f64, q1: f64, q2: f64) -> Result<[[f64; 2]; 2], String> {
    for (name, v) in [("k1", k1), ("k2", k2), ("q1", q1), ("q2", q2)] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(format!(
                "{name} = {v} must be positive (A Hurwitz, Q positive definite)"
            ));
        }
    }
    let p12 = q1 / (2.0 * k1);
    let p22 = (p12 + 0.5 * q2) / k2;
    let p11 = k1 * p22 + k2 * p12;
    Ok([[p11, p12], [p12, p22]])
}

/// A normalized Gaussian radial-basis-function network on a 2-D input `z`: nodes on the grid
/// `c_jk = (c_j, c_k)`, `c_j = span_d (-1 + 2 j/(N-1))` (the single node 0 if N = 1), widths
/// `sigma_d = width (grid spacing)`, and
/// `phi_i(z) = exp(-sum_d (z_d - c_id)^2 / (2 sigma_d^2)) / sum_l exp(...)`, so `phi_i >= 0`,
/// `sum_i phi_i = 1`: `w^T phi` is a convex combination of the weights (used by the projection).
#[derive(Debug, Clone, PartialEq)]
pub struct Rbf {
    /// Nodes per axis (1..=[`MAX_PER_AXIS`]).
    pub per_axis: usize,
    /// Half-span of the grid along each input \[input units\].
    pub span: [f64; 2],
    /// Gaussian width per input \[input units\].
    pub sigma: [f64; 2],
}

impl Rbf {
    /// Checks and builds the grid.
    pub fn new(per_axis: i32, span: [f64; 2], width: f64) -> Result<Rbf, String> {
        if !(1..=MAX_PER_AXIS as i32).contains(&per_axis) {
            return Err(format!("rbf_nodes = {per_axis} must be 1..={MAX_PER_AXIS}"));
        }
        if !(width > 0.0 && width.is_finite()) {
            return Err(format!("rbf_width = {width} must be positive"));
        }
        let per_axis = per_axis as usize;
        let mut sigma = [0.0; 2];
        for d in 0..2 {
            if !(span[d] > 0.0 && span[d].is_finite()) {
                return Err(format!("rbf_span[{}] = {} must be positive", d + 1, span[d]));
            }
            let spacing = if per_axis > 1 {
                2.0 * span[d] / (per_axis - 1) as f64
            } else {
                span[d]
            };
            sigma[d] = width * spacing;
        }
        Ok(Rbf { per_axis, span, sigma })
    }

    /// Number of nodes.
    pub fn nodes(&self) -> usize {
        self.per_axis * self.per_axis
    }

    /// Centre of node `i` (row-major over the two axes).
    pub fn centre(&self, i: usize) -> [f64; 2] {
        let c = |j: usize, d: usize| {
            if self.per_axis == 1 {
                0.0
            } else {
                self.span[d] * (-1.0 + 2.0 * j as f64 / (self.per_axis - 1) as f64)
            }
        };
        [c(i / self.per_axis, 0), c(i % self.per_axis, 1)]
    }

    /// The normalized activations (entries beyond [`Rbf::nodes`] are 0).
    pub fn phi(&self, z: [f64; 2]) -> [f64; MAX_NODES] {
        let mut out = [0.0; MAX_NODES];
        let n = self.nodes();
        // subtract the largest exponent: no underflow to 0/0 far from every node
        let mut ex = [0.0; MAX_NODES];
        let mut top = f64::NEG_INFINITY;
        for (i, e) in ex.iter_mut().enumerate().take(n) {
            let c = self.centre(i);
            let mut s = 0.0;
            for d in 0..2 {
                let x = (z[d] - c[d]) / self.sigma[d];
                s += x * x;
            }
            *e = -0.5 * s;
            top = top.max(*e);
        }
        let mut sum = 0.0;
        for i in 0..n {
            out[i] = (ex[i] - top).exp();
            sum += out[i];
        }
        for o in out.iter_mut().take(n) {
            *o /= sum;
        }
        out
    }
}

/// Dot product of the first `n` entries.
pub fn dot(a: &[f64], b: &[f64], n: usize) -> f64 {
    a[..n].iter().zip(&b[..n]).map(|(x, y)| x * y).sum()
}

/// The measured vehicle state (plant outputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    /// Position of CO, NED \[m\].
    pub p: Vector3<f64>,
    /// ZYX Euler angles `[phi, theta, psi]` \[rad\].
    pub euler: Vector3<f64>,
    /// Body velocity over ground `[u, v, w]` \[m/s\].
    pub nu1: Vector3<f64>,
    /// Body angular velocity `[p, q, r]` \[rad/s\].
    pub nu2: Vector3<f64>,
    /// Body acceleration `d[u, v, w]/dt` \[m/s^2\].
    pub nu1_dot: Vector3<f64>,
}

impl Vehicle {
    /// `world_from_body`.
    pub fn rotation(&self) -> Matrix3<f64> {
        plant_physics::so3::rotation_from_euler_zyx(self.euler[0], self.euler[1], self.euler[2])
    }

    /// Velocity and acceleration over ground in NED: `v = R nu1`, `a = R (nu1' + nu2 x nu1)`.
    pub fn world_motion(&self) -> (Vector3<f64>, Vector3<f64>) {
        let r = self.rotation();
        (r * self.nu1, r * (self.nu1_dot + self.nu2.cross(&self.nu1)))
    }
}

/// The path at the current path parameter (path FMU outputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// `p_d(varpi)` \[m\].
    pub p_d: Vector3<f64>,
    /// Unit tangent.
    pub t: Vector3<f64>,
    /// Unit principal normal.
    pub n: Vector3<f64>,
    /// Unit binormal `t x n`.
    pub b: Vector3<f64>,
    /// Curvature \[1/m\].
    pub kappa: f64,
    /// Torsion \[1/m\].
    pub torsion: f64,
}

/// Outer-loop gains.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Guidance {
    /// Line-of-sight look-ahead distance Delta \[m\] (> 0).
    pub delta: f64,
    /// Along-track gain k_s of the virtual target \[1/s\] (>= 0).
    pub k_s: f64,
    /// Lower bound of `1 - kappa l_n` in the path-parameter law (> 0).
    pub min_denominator: f64,
}

/// Path-following errors, their rates, the path speed and the line-of-sight references.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematics {
    /// Cross-track error along n \[m\].
    pub l_n: f64,
    /// Cross-track error along b \[m\].
    pub l_b: f64,
    /// Along-track error `t . (p - p_d)` \[m\] (0 for the exact projection).
    pub s_1: f64,
    /// Speed over ground V_t \[m/s\].
    pub v_t: f64,
    /// Elevation error of the velocity frame relative to SF, `-asin(b . v / V_t)` \[rad\].
    pub theta_e: f64,
    /// Azimuth error of the velocity frame relative to SF, `atan2(n . v, t . v)` \[rad\].
    pub psi_e: f64,
    /// `theta_e'` \[rad/s\].
    pub theta_e_dot: f64,
    /// `psi_e'` \[rad/s\].
    pub psi_e_dot: f64,
    /// Path speed `U_p = varpi'` (arc length per second) \[m/s\].
    pub u_p: f64,
    /// Line-of-sight references `[theta_e_d, psi_e_d]` and their first and second derivatives.
    pub theta_ref: [f64; 3],
    /// See [`Kinematics::theta_ref`].
    pub psi_ref: [f64; 3],
    /// Orientation sign `sigma = sign(b . e3)`: +1 when the binormal points down (the normal to
    /// the right of the tangent), -1 otherwise. `sigma theta_e` rises with the stern planes,
    /// `sigma psi_e` with the rudder.
    pub sigma: f64,
}

/// `atan(x/delta)` and its first two time derivatives for `x, x', x''`.
fn los(x: [f64; 3], delta: f64) -> [f64; 3] {
    let d2 = delta * delta + x[0] * x[0];
    [
        (x[0] / delta).atan(),
        delta * x[1] / d2,
        delta * x[2] / d2 - 2.0 * delta * x[0] * x[1] * x[1] / (d2 * d2),
    ]
}

/// Serret-Frenet kinematics of seed 003 sec. 3.3 ("The kinematics model") and the outer loop.
///
/// With `d = p - p_d`, `l_n = n . d`, `l_b = b . d`, `s_1 = t . d` and the Frenet-Serret formulas
/// `t' = kappa n w'`, `n' = (-kappa t + tau b) w'`, `b' = -tau n w'` (w = arc length):
/// ```text
/// s_1' = t . v - w' (1 - kappa l_n)
/// l_n' = n . v + (tau l_b - kappa s_1) w' = V_t cos(theta_e) sin(psi_e) + tau l_b w'   (seed 003 at s_1 = 0)
/// l_b' = b . v - tau l_n w' = -V_t sin(theta_e) - tau l_n w'                 (seed 003)
/// ```
/// Path-parameter law (seed 003, plus a virtual-target correction that drives the sampled
/// projection error `s_1` to zero): `w' = U_p = (V_t cos(theta_e) cos(psi_e) + k_s s_1)/(1 - kappa l_n)`,
/// giving `s_1' = -k_s s_1`.
///
/// Line of sight: `psi_e_d = -atan(l_n/Delta)`, `theta_e_d = atan(l_b/Delta)`. With
/// `V = (l_n^2 + l_b^2)/2` the torsion terms cancel (`tau w' (l_n l_b - l_b l_n) = 0`), so at
/// `theta_e = theta_e_d`, `psi_e = psi_e_d`:
/// `V' = -V_t cos(theta_e) l_n^2/sqrt(Delta^2 + l_n^2) - V_t l_b^2/sqrt(Delta^2 + l_b^2) < 0`.
/// The references' derivatives use these exact `l_n'`, `l_b'` and
/// `l_n'' = d(n . v)/dt + (tau l_b' - kappa s_1') w'`, `l_b'' = d(b . v)/dt - tau l_n' w'`
/// (the rates of `kappa`, `tau` and `w'` neglected).
pub fn kinematics(veh: &Vehicle, path: &PathPoint, g: &Guidance) -> Kinematics {
    let (v, a) = veh.world_motion();
    let d = veh.p - path.p_d;
    let (l_n, l_b, s_1) = (path.n.dot(&d), path.b.dot(&d), path.t.dot(&d));
    let (vt, vn, vb) = (path.t.dot(&v), path.n.dot(&v), path.b.dot(&v));
    let v_t = v.norm();
    let den = (1.0 - path.kappa * l_n).max(g.min_denominator);
    let u_p = (vt + g.k_s * s_1) / den;
    let (kappa, tau) = (path.kappa, path.torsion);
    // d/dt of the SF components of v
    let dvt = kappa * u_p * vn + path.t.dot(&a);
    let dvn = u_p * (-kappa * vt + tau * vb) + path.n.dot(&a);
    let dvb = -tau * u_p * vn + path.b.dot(&a);
    let h2 = vt * vt + vn * vn;
    let psi_e = vn.atan2(vt);
    let psi_e_dot = if h2 > 1e-12 { (vt * dvn - vn * dvt) / h2 } else { 0.0 };
    let (theta_e, theta_e_dot) = if v_t > 1e-9 {
        let sb = (vb / v_t).clamp(-1.0, 1.0);
        let v_t_dot = v.dot(&a) / v_t;
        let sb_dot = (dvb * v_t - vb * v_t_dot) / (v_t * v_t);
        let c = (1.0 - sb * sb).sqrt().max(1e-9);
        (-sb.asin(), -sb_dot / c)
    } else {
        (0.0, 0.0)
    };
    let l_n_dot = vn + (tau * l_b - kappa * s_1) * u_p;
    let l_b_dot = vb - tau * l_n * u_p;
    let s_1_dot = vt - u_p * (1.0 - kappa * l_n);
    let l_n_ddot = dvn + (tau * l_b_dot - kappa * s_1_dot) * u_p;
    let l_b_ddot = dvb - tau * l_n_dot * u_p;
    let pr = los([l_n, l_n_dot, l_n_ddot], g.delta);
    let psi_ref = [-pr[0], -pr[1], -pr[2]];
    let theta_ref = los([l_b, l_b_dot, l_b_ddot], g.delta);
    let sigma = if path.b.z < 0.0 { -1.0 } else { 1.0 };
    Kinematics {
        l_n,
        l_b,
        s_1,
        v_t,
        theta_e,
        psi_e,
        theta_e_dot,
        psi_e_dot,
        u_p,
        theta_ref,
        psi_ref,
        sigma,
    }
}

/// Gains and limits of one inner-loop channel (pitch: stern planes, yaw: rudder).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChannelGains {
    /// `K_c = [k1, k2]`.
    pub k: [f64; 2],
    /// `P` of [`lyapunov2`].
    pub p: [[f64; 2]; 2],
    /// Robust-term gain `eta` (> 0): `u_r = -B^T P e / eta`.
    pub eta: f64,
    /// Adaptation rates `mu1` (f) and `mu2` (g), >= 0.
    pub mu: [f64; 2],
    /// Projection box of the f weights `[-f_max, f_max]`.
    pub f_max: f64,
    /// Projection box of the g weights `[g_min, g_max]`, `0 < g_min < g_max`.
    pub g_box: [f64; 2],
}

/// One channel's computed control and the quantities its adaptation needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChannelOut {
    /// Tracking error `e = [y_r - y, y_r' - y']`.
    pub e: [f64; 2],
    /// `B^T P e = p12 e1 + p22 e2`.
    pub bpe: f64,
    /// NN estimates `f_hat`, `g_hat`.
    pub f_hat: f64,
    /// See [`ChannelOut::f_hat`].
    pub g_hat: f64,
    /// The (unsaturated) control `u`.
    pub u: f64,
    /// RBF activations at this instant.
    pub phi: [f64; MAX_NODES],
}

/// The RBF-NN adaptive law of seed 003 sec. 3.3 for `y'' = f(x) + g(x) u` with reference `y_r`:
/// `u = (1/g_hat) (-f_hat + y_r'' + K_c^T e - u_r)`, `u_r = -B^T P e/eta`,
/// `f_hat = w_f^T phi(z)`, `g_hat = w_g^T phi(z)`, `z = e` (the network input).
/// `y = [y, y']`, `y_r = [y_r, y_r', y_r'']`.
pub fn channel(gains: &ChannelGains, rbf: &Rbf, w_f: &[f64], w_g: &[f64], y: [f64; 2], y_r: [f64; 3]) -> ChannelOut {
    let e = [y_r[0] - y[0], y_r[1] - y[1]];
    let bpe = gains.p[0][1] * e[0] + gains.p[1][1] * e[1];
    let phi = rbf.phi(e);
    let n = rbf.nodes();
    let f_hat = dot(w_f, &phi, n);
    // the projection keeps every weight >= g_min > 0; the max is a guard for hand-set states
    let g_hat = dot(w_g, &phi, n).max(gains.g_box[0]);
    let u_r = -bpe / gains.eta;
    let u = (-f_hat + y_r[2] + gains.k[0] * e[0] + gains.k[1] * e[1] - u_r) / g_hat;
    ChannelOut {
        e,
        bpe,
        f_hat,
        g_hat,
        u,
        phi,
    }
}

/// One explicit-Euler step of the weight laws with projection onto the boxes:
/// `w_f' = -mu1 phi B^T P e`, `w_g' = -mu2 phi B^T P e u` (`u` the applied channel control), then
/// `w_f,i <- clamp(w_f,i, -f_max, f_max)`, `w_g,i <- clamp(w_g,i, g_min, g_max)`.
///
/// The factor `u` in the g law follows from the Lyapunov function
/// `V = e^T P e/2 + |w_f - w_f*|^2/(2 mu1) + |w_g - w_g*|^2/(2 mu2)`: the g-estimation error enters
/// the error dynamics as `(g_hat - g) u`. The seed prints the g law without it (a transcription slip).
/// Box projection is the Euclidean projection onto a convex set containing the ideal weights,
/// so it never increases `V`; with normalized activations it keeps `g_hat` in `[g_min, g_max]`
/// and `|f_hat| <= f_max` for every input.
pub fn adapt(
    gains: &ChannelGains,
    rbf: &Rbf,
    out: &ChannelOut,
    u_applied: f64,
    dt: f64,
    w_f: &mut [f64],
    w_g: &mut [f64],
) {
    for i in 0..rbf.nodes() {
        let wf = w_f[i] - dt * gains.mu[0] * out.phi[i] * out.bpe;
        let wg = w_g[i] - dt * gains.mu[1] * out.phi[i] * out.bpe * u_applied;
        w_f[i] = wf.clamp(-gains.f_max, gains.f_max);
        w_g[i] = wg.clamp(gains.g_box[0], gains.g_box[1]);
    }
}

/// Fin mixing with the roll angle `phi`: the channel controls act on `theta''` and `psi'' cos(theta)`,
/// which the body rates reach through `theta' = q cos(phi) - r sin(phi)`,
/// `psi' cos(theta) = q sin(phi) + r cos(phi)`; so `[delta_s, delta_r] = R(phi)^T [u_theta, u_psi]`
/// with `R(phi) = [[c, -s], [s, c]]` decouples the channels for equal fin effectiveness.
pub fn mix(phi: f64, u_theta: f64, u_psi: f64) -> (f64, f64) {
    let (s, c) = phi.sin_cos();
    (c * u_theta + s * u_psi, -s * u_theta + c * u_psi)
}

/// Inverse of [`mix`]: the channel controls of given fin angles.
pub fn unmix(phi: f64, delta_s: f64, delta_r: f64) -> (f64, f64) {
    let (s, c) = phi.sin_cos();
    (c * delta_s - s * delta_r, s * delta_s + c * delta_r)
}

/// Surge model of the feed-forward: REMUS 100 propeller `T = rho D^4 K_T(J) n|n|` with
/// `K_T = kt_0 + (kt_max - kt_0) J/J_max`, `J = (1 - w) u/(n D)` (n in rev/s), thrust deduction,
/// and the surge drag `d_lin exp(-d_decay u) u + d_quad u^2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Surge {
    /// Water density \[kg/m^3\].
    pub rho: f64,
    /// Propeller diameter \[m\].
    pub diameter: f64,
    /// `K_T(0)`.
    pub kt_0: f64,
    /// `K_T(J_max)`.
    pub kt_max: f64,
    /// `J_max`.
    pub j_max: f64,
    /// Thrust deduction t.
    pub thrust_deduction: f64,
    /// Wake fraction w.
    pub wake: f64,
    /// Linear surge damping \[N s/m\].
    pub d_lin: f64,
    /// Its speed decay \[s/m\].
    pub d_decay: f64,
    /// Quadratic surge damping \[N s^2/m^2\].
    pub d_quad: f64,
}

impl Surge {
    /// Surge drag at speed `u` \[N\].
    pub fn drag(&self, u: f64) -> f64 {
        self.d_lin * (-self.d_decay * u).exp() * u + self.d_quad * u * u
    }

    /// Shaft speed \[rad/s\] whose thrust balances the drag at the steady speed `u >= 0`:
    /// `(1 - t) rho D^4 (kt_0 n^2 + (kt_max - kt_0)/J_max (V_a/D) n) = drag(u)`, the positive root of
    /// a quadratic in n (rev/s).
    pub fn shaft_speed(&self, u: f64) -> f64 {
        let u = u.max(0.0);
        let d4 = self.diameter.powi(4);
        let a = self.rho * d4 * self.kt_0;
        let b = self.rho * d4 * (self.kt_max - self.kt_0) / self.j_max * (1.0 - self.wake) * u / self.diameter;
        let c = self.drag(u) / (1.0 - self.thrust_deduction);
        let n_rps = (-b + (b * b + 4.0 * a * c).sqrt()) / (2.0 * a);
        n_rps * 2.0 * std::f64::consts::PI
    }

    /// Thrust surge force `(1 - t) T(n, u)` for `n >= 0` \[N\] (for tests).
    pub fn thrust_force(&self, n: f64, u: f64) -> f64 {
        let n = n / (2.0 * std::f64::consts::PI);
        let d4 = self.diameter.powi(4);
        let jn = (1.0 - self.wake) * u / self.diameter;
        (1.0 - self.thrust_deduction)
            * self.rho
            * d4
            * (self.kt_0 * n * n + (self.kt_max - self.kt_0) / self.j_max * jn * n)
    }
}
