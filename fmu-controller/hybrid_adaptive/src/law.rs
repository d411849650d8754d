//! The control law of seed 002 (Basso, Schmidt-Didlaukies, Pettersen), eq. (14)-(33), in the
//! project's NED/FRD convention (which is the paper's: `m v' = m g e3 - f R e3 + b`, thrust
//! along `-b3`, `I w' = mu - w x I w + theta`).
//!
//! The virtual control `alpha_q` (eq. 21-23, with `tau_2` of eq. 25 inside `beta_2`) is one
//! function [`core`] generic over the [`Scalar`] type. Its internal first derivatives
//! (`dw/du`, `dw/dnu_d`, `J = d theta/d x`, the time derivative of `zeta'`) are directional
//! derivatives taken by evaluating the same generic functions on duals; the outer
//! quantities `W` (eq. 27) and `gamma_q` (eq. 33) are directional derivatives of `alpha_q`
//! itself, so `core::<Dual<f64>>` nests to exact second derivatives. See the documentation
//! fragment for why this equals the paper's term-by-term expressions.

use crate::ad::{Dual, Scalar, V3, eps, seed, v};

/// Parameters of the law (paper's experiment by default, see [`Params::paper`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// Mass [kg].
    pub m: f64,
    /// Gravity [m/s2].
    pub g: f64,
    /// Inertia matrix, body frame, row-major [kg m2].
    pub inertia: [[f64; 3]; 3],
    /// k1 > 0 (eq. 14).
    pub k1: f64,
    /// K diagonal (eq. 14 law).
    pub k: [f64; 3],
    /// Xi diagonal (eq. 14).
    pub xi: [f64; 3],
    /// Lambda diagonal (eq. 14).
    pub lambda: [f64; 3],
    /// K2 diagonal (eq. 32).
    pub k2m: [f64; 3],
    /// kz > 0 (eq. 23).
    pub kz: f64,
    /// k2 > 0 (eq. 23).
    pub k2: f64,
    /// Gamma diagonal (adaptation gain of b-hat).
    pub gamma: [f64; 3],
    /// Gamma2 diagonal (adaptation gain of theta-hat).
    pub gamma2: [f64; 3],
    /// Lower and upper bounds of b (the box P, eq. 2).
    pub b_lo: [f64; 3],
    /// Upper bound of b.
    pub b_hi: [f64; 3],
    /// Lower bound of theta (the box Theta, eq. 3).
    pub th_lo: [f64; 3],
    /// Upper bound of theta.
    pub th_hi: [f64; 3],
    /// Hysteresis half-width delta in (0, 1) (eq. 28-29).
    pub delta: f64,
}

impl Params {
    /// Section IV of seed 002; delta = 0.2 (not stated in the paper).
    pub fn paper() -> Self {
        Params {
            m: 1.4,
            g: 9.81,
            inertia: [[0.029, 0.0, 0.0], [0.0, 0.029, 0.0], [0.0, 0.0, 0.052]],
            k1: 2.2,
            k: [2.9, 2.9, 3.3],
            xi: [2.9, 2.9, 3.3],
            lambda: [1.0; 3],
            k2m: [0.08, 0.08, 0.05],
            kz: 3.1,
            k2: 1.0,
            gamma: [0.25, 0.25, 0.52],
            gamma2: [0.05; 3],
            b_lo: [-1.0, -1.0, -0.3],
            b_hi: [1.0, 1.0, 3.0],
            th_lo: [-0.3, -0.12, -0.3],
            th_hi: [0.2, 0.2, 0.2],
            delta: 0.2,
        }
    }

    /// Eq. (36) with c of eq. (10): `k1 + K33 + m k1 / Lambda33 + m Xi33 / Lambda33 < c`,
    /// `c = m (g - sup a_d3) + b_lo3`. Returns (left side, c).
    pub fn gain_condition(&self, sup_a_d3: f64) -> (f64, f64) {
        let lhs = self.k1 + self.k[2] + self.m * self.k1 / self.lambda[2] + self.m * self.xi[2] / self.lambda[2];
        let c = self.m * (self.g - sup_a_d3) + self.b_lo[2];
        (lhs, c)
    }
}

/// The arguments of `alpha_q`: the error state and the reference signals it depends on.
#[derive(Debug, Clone, Copy)]
pub struct X<T> {
    /// p - p_d.
    pub pt: V3<T>,
    /// v - v_d.
    pub vt: V3<T>,
    /// zeta (eq. 14).
    pub zeta: V3<T>,
    /// Lifted error quaternion z = (eta, epsilon), R(z) = R R_d^T.
    pub z: [T; 4],
    /// b-hat.
    pub bh: V3<T>,
    /// p_d''.
    pub a_d: V3<T>,
    /// p_d'''.
    pub j_d: V3<T>,
    /// psi_d (nu_d = (cos psi_d, sin psi_d), eq. 39).
    pub psi: T,
    /// psi_d'.
    pub psi_dot: T,
}

impl X<f64> {
    /// All zeros (a direction).
    pub fn zero() -> Self {
        X {
            pt: [0.0; 3],
            vt: [0.0; 3],
            zeta: [0.0; 3],
            z: [0.0; 4],
            bh: [0.0; 3],
            a_d: [0.0; 3],
            j_d: [0.0; 3],
            psi: 0.0,
            psi_dot: 0.0,
        }
    }

    /// `self + eps d` on duals.
    pub fn dir(&self, d: &X<f64>) -> X<Dual<f64>> {
        X {
            pt: seed(&self.pt, &d.pt),
            vt: seed(&self.vt, &d.vt),
            zeta: seed(&self.zeta, &d.zeta),
            z: std::array::from_fn(|i| Dual::new(self.z[i], d.z[i])),
            bh: seed(&self.bh, &d.bh),
            a_d: seed(&self.a_d, &d.a_d),
            j_d: seed(&self.j_d, &d.j_d),
            psi: Dual::new(self.psi, d.psi),
            psi_dot: Dual::new(self.psi_dot, d.psi_dot),
        }
    }
}

/// Eq. (15): `theta(x) = tanh|x| / |x| x`, with the even series `1 - s^2/3 + 2 s^4/15` of
/// `tanh s / s` for `|x| < 1e-4` (error below 1e-22, smooth to second order through 0; the
/// paper uses `theta(x) = x` below 1e-6).
pub fn sat<T: Scalar>(x: &V3<T>) -> V3<T> {
    let n2 = v::dot(x, x);
    let phi = if n2.re() < 1e-8 {
        T::cst(1.0) - n2.sc(1.0 / 3.0) + (n2 * n2).sc(2.0 / 15.0)
    } else {
        let s = n2.sqrt();
        s.tanh() / s
    };
    v::scale(phi, x)
}

/// Eq. (14): `zeta' = -Lambda^-1 (k1 theta(p~) + Xi theta(zeta))`.
pub fn zeta_dot<T: Scalar>(p: &Params, pt: &V3<T>, zeta: &V3<T>) -> V3<T> {
    let a = sat(pt);
    let b = sat(zeta);
    std::array::from_fn(|i| -(a[i].sc(p.k1) + b[i].sc(p.xi[i])).sc(1.0 / p.lambda[i]))
}

/// Eq. (16)-(17): `w = (rho, r)` from the desired force `u` and heading `nu_d`.
pub fn w_of<T: Scalar>(u: &V3<T>, nu: &[T; 2]) -> (V3<T>, V3<T>) {
    let n = v::dot(u, u).sqrt();
    let rho: V3<T> = std::array::from_fn(|i| u[i] / n);
    let c = rho[0] * nu[0] + rho[1] * nu[1];
    let den = (rho[2] * rho[2] + c * c).sqrt();
    let sgn = if rho[2].re() < 0.0 { -1.0 } else { 1.0 };
    let k = T::cst(sgn) / den;
    let r = [k * rho[2] * nu[0], k * rho[2] * nu[1], -(k * c)];
    (rho, r)
}

/// Eq. (18): `A(w) w'`.
pub fn a_apply<T: Scalar>(rho: &V3<T>, r: &V3<T>, rho_dot: &V3<T>, r_dot: &V3<T>) -> V3<T> {
    [
        v::dot(r, &v::cross(rho, rho_dot)),
        v::dot(r, rho_dot),
        -v::dot(r, &v::cross(rho, r_dot)),
    ]
}

/// `R(z) a = a + 2 eta eps x a + 2 eps x (eps x a)`.
pub fn rot_z<T: Scalar>(z: &[T; 4], a: &V3<T>) -> V3<T> {
    let e = [z[1], z[2], z[3]];
    let ea = v::cross(&e, a);
    let eea = v::cross(&e, &ea);
    std::array::from_fn(|i| a[i] + (z[0] * ea[i]).sc(2.0) + eea[i].sc(2.0))
}

/// Eq. (19) with the sign of the scalar row corrected (see the documentation):
/// `z' = T(z) x = 1/2 (-eps^T x, (eta I + eps x) x)`.
pub fn t_z(z: &[f64; 4], x: &V3<f64>) -> [f64; 4] {
    let e = [z[1], z[2], z[3]];
    let c = v::cross(&e, x);
    [
        -0.5 * v::dot(&e, x),
        0.5 * (z[0] * x[0] + c[0]),
        0.5 * (z[0] * x[1] + c[1]),
        0.5 * (z[0] * x[2] + c[2]),
    ]
}

/// The desired force `u` of eq. (32) (and `zeta'`, `xi`).
pub fn force<T: Scalar>(p: &Params, x: &X<T>) -> (V3<T>, V3<T>, V3<T>) {
    let zd = zeta_dot(p, &x.pt, &x.zeta);
    let xi = v::sub(&x.vt, &x.zeta);
    let sp = sat(&x.pt);
    let sx = sat(&xi);
    let u = std::array::from_fn(|i| {
        let grav = if i == 2 { p.m * p.g } else { 0.0 };
        x.bh[i] + T::cst(grav) - (zd[i] + x.a_d[i]).sc(p.m) + sp[i].sc(p.k1) + sx[i].sc(p.k[i])
    });
    (u, zd, xi)
}

/// Heading `nu_d` and its derivative `S nu_d psi_d'`.
fn heading<T: Scalar>(x: &X<T>) -> ([T; 2], [T; 2]) {
    let (c, s) = (x.psi.cos(), x.psi.sin());
    ([c, s], [-(s * x.psi_dot), c * x.psi_dot])
}

/// The desired rotation of eq. (16) (row-major) for `u`, `psi_d`.
pub fn desired_rotation(u: &V3<f64>, psi: f64) -> [[f64; 3]; 3] {
    let (rho, r) = w_of(u, &[psi.cos(), psi.sin()]);
    v::from_cols(&[r, v::cross(&rho, &r), rho])
}

/// Everything built on the way to `alpha_q`.
#[derive(Debug, Clone)]
pub struct Core<T> {
    /// alpha_q (eq. 22).
    pub alpha: V3<T>,
    /// beta_2 (eq. 21 with tau_2).
    pub beta2: V3<T>,
    /// A(w) dw/du, by columns.
    pub m_cols: [V3<T>; 3],
    /// du/dxi = K J(xi), by columns.
    pub uxi_cols: [V3<T>; 3],
    /// R_d, row-major.
    pub rd: [V3<T>; 3],
    /// The known part N of u' (eq. 21 bracket without Gamma tau).
    pub n: V3<T>,
    /// A(w) dw/dnu_d nu_d'.
    pub bnu: V3<T>,
    /// tau_2 (eq. 25).
    pub tau2: V3<T>,
    /// xi = tau_1 (eq. 24).
    pub xi: V3<T>,
    /// h (eq. 23).
    pub h: V3<T>,
    /// o(x) (eq. 31).
    pub o: V3<T>,
    /// u.
    pub u: V3<T>,
    /// zeta'.
    pub zd: V3<T>,
    /// v~' with b replaced by b-hat.
    pub vtd_hat: V3<T>,
}

/// `M^T a` for M given by columns.
fn cols_t<T: Scalar>(c: &[V3<T>; 3], a: &V3<T>) -> V3<T> {
    std::array::from_fn(|k| v::dot(&c[k], a))
}

/// `M a` for M given by columns.
fn cols<T: Scalar>(c: &[V3<T>; 3], a: &V3<T>) -> V3<T> {
    std::array::from_fn(|i| c[0][i] * a[0] + c[1][i] * a[1] + c[2][i] * a[2])
}

/// Unit vector.
fn e<T: Scalar>(k: usize) -> V3<T> {
    let mut a = [0.0; 3];
    a[k] = 1.0;
    v::c(a)
}

/// `alpha_q` and its ingredients (eq. 16-25, 31) for the logic value `q`.
pub fn core<T: Scalar>(p: &Params, q: f64, x: &X<T>) -> Core<T> {
    let (u, zd, xi) = force(p, x);
    let (nu, nu_dot) = heading(x);
    let (rho, r) = w_of(&u, &nu);
    let rd = v::from_cols(&[r, v::cross(&rho, &r), rho]);
    let a_of = |du: &V3<T>, dnu: &[T; 2]| {
        let ud = seed(&u, du);
        let nd = [Dual::new(nu[0], dnu[0]), Dual::new(nu[1], dnu[1])];
        let (rh, rr) = w_of(&ud, &nd);
        a_apply(&rho, &r, &eps(&rh), &eps(&rr))
    };
    let zero2 = [T::cst(0.0); 2];
    let m_cols: [V3<T>; 3] = std::array::from_fn(|k| a_of(&e(k), &zero2));
    let bnu = a_of(&v::zero(), &nu_dot);
    let jxi = |d: &V3<T>| eps(&sat(&seed(&xi, d)));
    let uxi_cols: [V3<T>; 3] = std::array::from_fn(|k| v::diag(&p.k, &jxi(&e(k))));
    let jp_v = eps(&sat(&seed(&x.pt, &x.vt)));
    let zdd = eps(&zeta_dot(p, &seed(&x.pt, &x.vt), &seed(&x.zeta, &zd)));
    let rzu = rot_z(&x.z, &u);
    let vtd_hat: V3<T> = std::array::from_fn(|i| {
        let grav = if i == 2 { p.g } else { 0.0 };
        T::cst(grav) - x.a_d[i] + (x.bh[i] - rzu[i]).sc(1.0 / p.m)
    });
    let xid_hat = v::sub(&vtd_hat, &zd);
    let kjx = v::diag(&p.k, &jxi(&xid_hat));
    let n: V3<T> = std::array::from_fn(|i| -(zdd[i] + x.j_d[i]).sc(p.m) + jp_v[i].sc(p.k1) + kjx[i]);
    let epsv = [x.z[1], x.z[2], x.z[3]];
    let ed = v::mat_t(&rd, &epsv); // R_d^T eps
    // (du/dxi)^T (dw/du)^T A^T R_d^T eps = uxi^T M^T ed
    let mt_ed = cols_t(&m_cols, &ed);
    let g_term = cols_t(&uxi_cols, &mt_ed);
    let tau2: V3<T> = std::array::from_fn(|i| xi[i] - g_term[i].sc(p.kz * q / p.m));
    let gt2n: V3<T> = std::array::from_fn(|i| tau2[i].sc(p.gamma[i]) + n[i]);
    let beta2 = v::add(&cols(&m_cols, &gt2n), &bnu);
    let cvec = v::add(&v::scale(x.z[0], &u), &v::cross(&epsv, &u));
    let cx = v::cross(&cvec, &xi);
    let h: V3<T> = std::array::from_fn(|i| -epsv[i].sc(p.k2 * p.kz) + cx[i].sc(2.0 / p.kz));
    let rdt_h = v::mat_t(&rd, &h);
    let alpha = std::array::from_fn(|i| beta2[i] + rdt_h[i].sc(q));
    let gg: V3<T> = std::array::from_fn(|i| g_term[i].sc(p.gamma[i]));
    let mgg = cols(&m_cols, &gg);
    let o = std::array::from_fn(|i| rdt_h[i] - mgg[i].sc(p.kz / p.m));
    Core {
        alpha,
        beta2,
        m_cols,
        uxi_cols,
        rd,
        n,
        bnu,
        tau2,
        xi,
        h,
        o,
        u,
        zd,
        vtd_hat,
    }
}

/// Componentwise projection (eq. 7): the maximal solution of (6) used in the experiment.
pub fn proj(sigma: &V3<f64>, s: &V3<f64>, lo: &V3<f64>, hi: &V3<f64>) -> V3<f64> {
    std::array::from_fn(|i| {
        if (s[i] >= hi[i] && sigma[i] > 0.0) || (s[i] <= lo[i] && sigma[i] < 0.0) {
            0.0
        } else {
            sigma[i]
        }
    })
}

/// Measured and reference signals beyond [`X`].
#[derive(Debug, Clone, Copy)]
pub struct Extra {
    /// Body angular velocity omega.
    pub omega: V3<f64>,
    /// theta-hat.
    pub thh: V3<f64>,
    /// p_d''''.
    pub s_d: V3<f64>,
    /// psi_d''.
    pub psi_ddot: f64,
}

/// The law's outputs and diagnostics.
#[derive(Debug, Clone)]
pub struct Out {
    /// Thrust f = |u|.
    pub f: f64,
    /// Torque mu (eq. 32).
    pub mu: V3<f64>,
    /// b-hat' (projection of Gamma tau_3).
    pub bh_dot: V3<f64>,
    /// theta-hat' (projection of Gamma2 (omega - alpha_q)).
    pub thh_dot: V3<f64>,
    /// Psi (eq. 30).
    pub psi_jump: f64,
    /// alpha_q.
    pub alpha: V3<f64>,
    /// tau_1, tau_2, tau_3.
    pub tau: [V3<f64>; 3],
    /// gamma_q (eq. 33): the known part of alpha_q'.
    pub gamma: V3<f64>,
    /// W^T (eq. 27): the coefficient of b~ in alpha_q', by columns.
    pub w_t: [V3<f64>; 3],
    /// R_d.
    pub rd: [[f64; 3]; 3],
    /// The core.
    pub core: Core<f64>,
}

/// The whole law at `x` (with the lifted `z` in it) for logic `q`. With `need_mu = false`
/// only the adaptation rates (what the integrator needs) are computed.
pub fn law(p: &Params, q: f64, x: &X<f64>, ex: &Extra, need_mu: bool) -> Out {
    let c = core(p, q, x);
    let i_m = &p.inertia;
    // the b~ coefficient of alpha_q': v~' has b~/m, z' has -(1/m) T(z) R_d M u_xi b~
    let w_t: [V3<f64>; 3] = std::array::from_fn(|k| {
        let mut d = X::zero();
        d.vt[k] = 1.0 / p.m;
        let ux = c.uxi_cols[k];
        let mu = cols(&c.m_cols, &ux);
        let rm = v::mat(&c.rd, &mu);
        let tz = t_z(&x.z, &rm);
        d.z = tz.map(|a| -a / p.m);
        eps(&core(p, q, &x.dir(&d)).alpha)
    });
    let s = v::sub(&ex.omega, &c.alpha);
    let is = v::mat(i_m, &s);
    let tau1 = c.xi;
    let tau3 = v::sub(&c.tau2, &cols_t(&w_t, &is));
    let bh_dot = proj(&v::diag(&p.gamma, &tau3), &x.bh, &p.b_lo, &p.b_hi);
    let thh_dot = proj(&v::diag(&p.gamma2, &s), &ex.thh, &p.th_lo, &p.th_hi);
    let ed = v::mat_t(&c.rd, &[x.z[1], x.z[2], x.z[3]]);
    // Psi (eq. 30)
    let t21 = v::diag(&p.gamma, &v::sub(&c.tau2, &tau1));
    let wv = v::add(&v::sub(&ex.omega, &c.beta2), &cols(&c.m_cols, &t21));
    let psi_jump = x.z[0] + v::dot(&wv, &v::mat(i_m, &c.o)) / (2.0 * p.kz);
    let mut gamma = [0.0; 3];
    let mut mu = [0.0; 3];
    if need_mu {
        // omega_d = M (bh' + N) + A dw/dnu nu' + (1/m) M u_xi b~: its known part
        let bn = v::add(&bh_dot, &c.n);
        let om_d_known = v::add(&cols(&c.m_cols, &bn), &c.bnu);
        let rw = v::mat(&c.rd, &v::sub(&ex.omega, &om_d_known));
        let d = X {
            pt: x.vt,
            vt: c.vtd_hat,
            zeta: c.zd,
            z: t_z(&x.z, &rw),
            bh: bh_dot,
            a_d: x.j_d,
            j_d: ex.s_d,
            psi: x.psi_dot,
            psi_dot: ex.psi_ddot,
        };
        gamma = eps(&core(p, q, &x.dir(&d)).alpha);
        let iw = v::mat(i_m, &ex.omega);
        let wxiw = v::cross(&ex.omega, &iw);
        let ig = v::mat(i_m, &gamma);
        // I W^T Gamma M^T R_d^T eps
        let mt_ed = cols_t(&c.m_cols, &ed);
        let cross = v::mat(i_m, &cols(&w_t, &v::diag(&p.gamma, &mt_ed)));
        mu = std::array::from_fn(|i| {
            wxiw[i] - ex.thh[i] + ig[i] - p.k2m[i] * s[i] - q * p.kz * ed[i] - q * p.kz * cross[i]
        });
    }
    let u = c.u;
    Out {
        f: v::dot(&u, &u).sqrt(),
        mu,
        bh_dot,
        thh_dot,
        psi_jump,
        alpha: c.alpha,
        tau: [tau1, c.tau2, tau3],
        gamma,
        w_t,
        rd: c.rd,
        core: c,
    }
}

/// The Lyapunov function of the proof of Theorem 1 with the true `b`, `theta`.
pub fn lyapunov(p: &Params, q: f64, x: &X<f64>, ex: &Extra, alpha: &V3<f64>, b: &V3<f64>, th: &V3<f64>) -> f64 {
    let np = v::dot(&x.pt, &x.pt).sqrt();
    // ln cosh s = s + ln(1 + exp(-2s)) - ln 2, stable for large s
    let lnc = np + (-2.0 * np).exp().ln_1p() - std::f64::consts::LN_2;
    let xi = v::sub(&x.vt, &x.zeta);
    let bt = v::sub(b, &x.bh);
    let tt = v::sub(th, &ex.thh);
    let s = v::sub(&ex.omega, alpha);
    let quad = |a: &V3<f64>, d: &dyn Fn(usize) -> f64| (0..3).map(|i| a[i] * a[i] * d(i)).sum::<f64>();
    p.k1 * lnc
        + 0.5 * p.m * v::dot(&xi, &xi)
        + 0.5 * quad(&x.zeta, &|i| p.lambda[i])
        + 0.5 * quad(&bt, &|i| 1.0 / p.gamma[i])
        + 0.5 * quad(&tt, &|i| 1.0 / p.gamma2[i])
        + 2.0 * p.kz * (1.0 - q * x.z[0])
        + 0.5 * v::dot(&s, &v::mat(&p.inertia, &s))
}

/// Lifts `R R_d^T` to the quaternion closest to `z_prev` (path lifting of [22]).
pub fn lift_quat(r: &[[f64; 3]; 3], rd: &[[f64; 3]; 3], z_prev: &[f64; 4]) -> [f64; 4] {
    let rr = nalgebra::Matrix3::from_fn(|i, j| r[i][j]);
    let rdm = nalgebra::Matrix3::from_fn(|i, j| rd[i][j]);
    let z = plant_physics::so3::quat_from_rotation(&(rr * rdm.transpose()));
    let d: f64 = (0..4).map(|i| z[i] * z_prev[i]).sum();
    if d < 0.0 { z.map(|a| -a) } else { z }
}
