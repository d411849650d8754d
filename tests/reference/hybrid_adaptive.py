"""Independent re-simulation of seed 002 (Basso, Schmidt-Didlaukies, Pettersen): the tuning-function
adaptive hybrid law on the multirotor, written from the paper's equations alone (numpy + scipy, no
project code, no FMU).

Paper (/work/shared/seeds/002_*.txt), NED with e3 down, thrust f > 0 along -b3:

* plant, eq. (1): p' = v, R' = R hat(w), m v' = -R e3 f + m g e3 + b, I w' = -w x I w + mu + theta
  (b in the world frame, theta in the body frame: constant, unknown to the law);
* translational law, eq. (14)-(15), (32): xi = v~ - zeta, Lambda zeta' = -k1 th(p~) - Xi th(zeta),
  th(x) = tanh|x| / |x| x, u = b^ + m g e3 - m (zeta' + p_d'') + k1 th(p~) + K th(xi), f = |u|;
* desired rotation, eq. (16)-(18): rho = u/|u|, r = sgn(rho3) (rho3 nu_d, -rho_1 nu_1 - rho_2 nu_2) / N,
  R_d = (r, rho x r, rho), omega_d = A(w) w';
* error quaternion z of R R_d^T (path lifting: the lift closest to the previous one), eq. (19);
* beta_i (eq. 21), h and alpha_q (eq. 22-23), tuning functions tau_1..tau_3 (eq. 24-26), W (eq. 27),
  Psi and o (eq. 30-31), the law mu (eq. 32) with gamma_q (eq. 33); projection (eq. 7, componentwise
  saturation as in the experiment); flow/jump sets (eq. 28-29) with q+ = -q.

How the law is evaluated here (derived, not transcribed term by term). Let L = A(w) dw/du, the 3x3 map
u' -> omega_d, in closed form from (16)-(18): with P = I - rho rho^T, s = rho x r,
rows -s^T/|u|, r^T/|u| and (sgn rho3 / N) (P a)^T/|u|, a = (-s3 nu_1, -s3 nu_2, s1 nu_1 + s2 nu_2); the
heading rate adds omega_nu = (0, 0, sgn rho3/N (rho3 (s1 nu_1' + s2 nu_2') - s3 (rho1 nu_1' + rho2 nu_2'))).
Then (du/dxi = K J(xi), J = d th/dx):

    u'_rest = -m (zeta'' + p_d''') + k1 J(p~) v~ + K J(xi) xi'_known,
    xi'_known = g e3 - p_d'' - zeta' + (b^ - R(z) u)/m
    tau_2 = xi - (kz q/m) J(xi) K L^T R_d^T eps,   beta_2 = L (Gamma tau_2 + u'_rest) + omega_nu
    h = -k2 kz eps + (2/kz) ((eta I + eps x) u) x xi,   alpha_q = beta_2 + q R_d^T h

The Lyapunov function of Theorem 1 then needs alpha_q' split into its known part gamma_q and its part in
b~ = b - b^. b~ enters v~' (as b~/m) and z' = T(z) R_d (w - omega_d) (omega_d has L K J(xi) b~/m), so
W^T = [d alpha_q/d(b~_k)], k = 1..3, is the derivative of alpha_q along (v~' = e_k/m,
z' = -T(z) R_d L K J(xi) e_k/m), and gamma_q the derivative along the known vector field (p~' = v~,
v~' with b^ for b, zeta', z' = T(z) R_d (w - omega_d,known), b^' as integrated, the reference's
derivatives). These directional derivatives are taken by complex-step differentiation
(f'(x) d = Im f(x + i h d)/h with h = 1e-30: exact to rounding, no subtraction) of alpha_q written as a
closed-form function of (p~, v~, zeta, z, b^, p_d'', p_d''', psi_d, psi_d'). Completing the square in
V' gives exactly the paper's (25)-(27), (32) and

    b^' = Proj(Gamma tau_3),  tau_3 = tau_2 - W I (w - alpha_q),   theta^' = Proj(Gamma2 (w - alpha_q)),
    mu = -theta^ + w x I w - K2 (w - alpha_q) - q kz R_d^T eps + I gamma_q - q kz I W^T Gamma L^T R_d^T eps

Corrections to the seed's text found in the derivation (each needed for V' <= 0):
* eq. (19): the scalar row of T(z) is -eps^T/2 (R(z) = I + 2 eta eps x + 2 eps x^2 gives eta' = -eps^T R_d w~/2);
* eq. (20): b-dot and b-tilde lost their accents: A (dw/du b^' + (1/m) dw/du du/dxi b~);
* eq. (21): the heading term is A dw/dnu_d nu_d' (nu_d printed);
* eq. (34): p~' = v~ (R(z) v~ printed: v~ is a world-frame error);
* with (23) as printed, V' <= -xi^T K th(xi) - zeta^T Xi th(zeta) - k2 kz^2 |eps|^2 - (w - alpha)^T K2 (w - alpha)
  (k2 kz printed) and V(x, -q) - V(x, q) = 4 kz q Psi (2 kz printed): positive factors, no change to the law;
* eq. (33) writes z' with beta_3 (b^' = Gamma tau_3); when the projection is active that is not the known
  part of alpha_q'. gamma_q here uses the b^' actually integrated (equal to (33) whenever the projection is
  inactive).

Conventions of the scenario (the co-simulation, not the paper): communication step 1 ms, tern's
Gauss-Seidel order (reference and plant before the controller), so the controller steps over
[t_k, t_k+1] with the plant state and reference of t_k+1 held, by one classical RK4 step of
(zeta, b^, theta^) (z relifted against the memory of t_k at every stage, the projection (7) at every
stage), then clamps b^, theta^ to the boxes, relifts z and applies the jump rule (q Psi <= -delta),
and outputs (f, mu) from the new state and the same inputs; the plant holds (f, mu) over the next step.
At t = 0 the jump rule is applied once before the first output. delta = 0.2 (the paper gives no value).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.integrate import solve_ivp

G = 9.81
HC = 1e-30  # complex step

# seed 002, Sec. IV
M, INERTIA = 1.4, (0.029, 0.029, 0.052)
B_LO, B_HI = (-1.0, -1.0, -0.3), (1.0, 1.0, 3.0)
TH_LO, TH_HI = (-0.3, -0.12, -0.3), (0.2, 0.2, 0.2)


@dataclass
class Params:
    m: float = M
    g: float = G
    inertia: tuple = INERTIA  # diagonal
    k1: float = 2.2
    K: tuple = (2.9, 2.9, 3.3)
    Xi: tuple = (2.9, 2.9, 3.3)
    Lam: tuple = (1.0, 1.0, 1.0)
    K2: tuple = (0.08, 0.08, 0.05)
    kz: float = 3.1
    k2: float = 1.0
    Gam: tuple = (0.25, 0.25, 0.52)
    Gam2: tuple = (0.05, 0.05, 0.05)
    b_lo: tuple = B_LO
    b_hi: tuple = B_HI
    th_lo: tuple = TH_LO
    th_hi: tuple = TH_HI
    delta: float = 0.2

    def col(self, name):
        return np.array(getattr(self, name), dtype=float)[:, None]

    def gain_condition(self, sup_a3):
        """eq. (36) left side and c of eq. (10)."""
        lhs = self.k1 + self.K[2] + self.m * self.k1 / self.Lam[2] + self.m * self.Xi[2] / self.Lam[2]
        return lhs, self.m * (self.g - sup_a3) + self.b_lo[2]


def scenario_params(gamma_scale=20.0, gamma2_scale=40.0, **over) -> Params:
    p = Params()
    p = replace(p, Gam=tuple(gamma_scale * x for x in p.Gam), Gam2=tuple(gamma2_scale * x for x in p.Gam2))
    return replace(p, **over)


# ------------------------------------------------------------------ small vector algebra on (3, N) arrays

def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def mat_t(cols, x):
    """(c1 c2 c3)^T x for a matrix given by its columns."""
    return np.array([dot(cols[0], x), dot(cols[1], x), dot(cols[2], x)])


def mat(cols, x):
    return cols[0] * x[0] + cols[1] * x[1] + cols[2] * x[2]


def _g(s2):
    """tanh(s)/s and (g'(s)/s) as functions of s^2 (series below s = 1e-2: no cancellation)."""
    small = s2.real < 1e-4
    s2s = np.where(small, 1.0, s2)
    s = np.sqrt(s2s)
    th = np.tanh(s)
    g = th / s
    gp = (s * (1.0 - th * th) - th) / (s2s * s)
    gs = 1.0 - s2 / 3.0 + 2.0 * s2 * s2 / 15.0 - 17.0 * s2**3 / 315.0
    gps = -2.0 / 3.0 + 8.0 * s2 / 15.0 - 34.0 * s2 * s2 / 105.0 + 496.0 * s2**3 / 2835.0
    return np.where(small, gs, g), np.where(small, gps, gp)


class Sat:
    """th(x) = tanh|x|/|x| x (eq. 15) and J(x) v = d th/dx v = g v + (g'/s) (x . v) x (eq. 21's J)."""

    def __init__(self, x):
        self.x = x
        self.g, self.gp = _g(dot(x, x))
        self.val = self.g * x

    def jac(self, v):
        return self.g * v + self.gp * dot(self.x, v) * self.x


def quat_mul_vec_rot(z, u):
    """R(z) u = u + 2 eta eps x u + 2 eps x (eps x u)."""
    eta, eps = z[0], z[1:]
    c = cross(eps, u)
    return u + 2.0 * eta * c + 2.0 * cross(eps, c)


def t_of_z(z, x):
    """T(z) x = 1/2 (-eps . x, eta x + eps x x) (eq. 19 with the sign of the scalar row corrected)."""
    eta, eps = z[0], z[1:]
    return 0.5 * np.concatenate([-dot(eps, x)[None], eta * x + cross(eps, x)])


def quat_of(rm):
    """Unit quaternion (eta, eps) of rotation matrices rm (3, 3, N) (largest-pivot extraction)."""
    n = rm.shape[2]
    out = np.empty((4, n))
    tr = rm[0, 0] + rm[1, 1] + rm[2, 2]
    piv = np.argmax(np.stack([tr, rm[0, 0], rm[1, 1], rm[2, 2]]), axis=0)
    for k in range(4):
        sel = piv == k
        if not sel.any():
            continue
        r = rm[:, :, sel]
        if k == 0:
            e = 0.5 * np.sqrt(1.0 + r[0, 0] + r[1, 1] + r[2, 2])
            q = [e, (r[2, 1] - r[1, 2]) / (4 * e), (r[0, 2] - r[2, 0]) / (4 * e), (r[1, 0] - r[0, 1]) / (4 * e)]
        else:
            i = k - 1
            j, l = (i + 1) % 3, (i + 2) % 3
            e = 0.5 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[l, l])
            q = [None] * 4
            q[0] = (r[l, j] - r[j, l]) / (4 * e)
            q[1 + i] = e
            q[1 + j] = (r[j, i] + r[i, j]) / (4 * e)
            q[1 + l] = (r[l, i] + r[i, l]) / (4 * e)
        out[:, sel] = np.array(q)
    return out


def lift(r, rd_cols, z_prev):
    """The quaternion of R R_d^T closest to z_prev (path lifting of the paper's [22])."""
    rd = np.stack(rd_cols, axis=1)  # (3, 3, N), columns r, s, rho
    rt = np.einsum("ijn,kjn->ikn", r, rd)
    z = quat_of(rt)
    sgn = np.where((z * z_prev).sum(0) < 0.0, -1.0, 1.0)
    return z * sgn


# ------------------------------------------------------------------ the law

def part_a(P, pt, vt, zeta, bh, a_d, j_d, psi, psid):
    """Everything that does not depend on z: u, R_d, L (closed form); u'_rest needs z (part_b)."""
    k1, m = P["k1"], P["m"]
    Sp, Sz = Sat(pt), Sat(zeta)
    sp, sz = Sp.val, Sz.val
    zd = -(k1 * sp + P["Xi"] * sz) / P["Lam"]
    xi = vt - zeta
    Sx = Sat(xi)
    sx = Sx.val
    mge3 = np.zeros_like(pt)
    mge3[2] = m * P["g"]
    u = bh + mge3 - m * (zd + a_d) + k1 * sp + P["K"] * sx
    f = np.sqrt(dot(u, u))
    rho = u / f
    nu = np.array([np.cos(psi), np.sin(psi)])
    nud = np.array([-np.sin(psi), np.cos(psi)]) * psid
    c = rho[0] * nu[0] + rho[1] * nu[1]
    nn = np.sqrt(rho[2] * rho[2] + c * c)
    sg = np.sign(rho[2].real)
    r = (sg / nn) * np.array([rho[2] * nu[0], rho[2] * nu[1], -c])
    s = cross(rho, r)
    # L = A(w) dw/du by rows (see the module docstring)
    a = np.array([-s[2] * nu[0], -s[2] * nu[1], s[0] * nu[0] + s[1] * nu[1]])
    pa = a - rho * dot(rho, a)
    rows = (-s / f, r / f, (sg / nn) * pa / f)
    om_nu3 = (sg / nn) * (rho[2] * (s[0] * nud[0] + s[1] * nud[1]) - s[2] * (rho[0] * nud[0] + rho[1] * nud[1]))
    jp_vt = Sp.jac(vt)
    zdd = -(k1 * jp_vt + P["Xi"] * Sz.jac(zd)) / P["Lam"]
    return dict(zd=zd, xi=xi, u=u, f=f, rho=rho, r=r, s=s, rows=rows, om_nu3=om_nu3, zdd=zdd, j_d=j_d, a_d=a_d,
                jp_vt=jp_vt, Sx=Sx, bh=bh)


def L_apply(A, x):
    rows = A["rows"]
    return np.array([dot(rows[0], x), dot(rows[1], x), dot(rows[2], x)])


def L_t_apply(A, y):
    rows = A["rows"]
    return rows[0] * y[0] + rows[1] * y[1] + rows[2] * y[2]


def part_b(P, A, z, q):
    """alpha_q and what it is built from, given z (eq. 21-25, 30-31)."""
    m, kz = P["m"], P["kz"]
    eta, eps = z[0], z[1:]
    xi, u = A["xi"], A["u"]
    rd = (A["r"], A["s"], A["rho"])
    rdt_eps = mat_t(rd, eps)
    ge3 = np.zeros_like(xi)
    ge3[2] = P["g"]
    xid = ge3 - A["a_d"] - A["zd"] + (A["bh"] - quat_mul_vec_rot(z, u)) / m
    jx = A["Sx"].jac
    urest = -m * (A["zdd"] + A["j_d"]) + P["k1"] * A["jp_vt"] + P["K"] * jx(xid)
    lt = L_t_apply(A, rdt_eps)
    tau2 = xi - (kz * q / m) * jx(P["K"] * lt)
    om_nu = np.zeros_like(xi)
    om_nu[2] = A["om_nu3"]
    beta2 = L_apply(A, P["Gam"] * tau2 + urest) + om_nu
    y = eta * u + cross(eps, u)
    h = -P["k2"] * kz * eps + (2.0 / kz) * cross(y, xi)
    rdt_h = mat_t(rd, h)
    alpha = beta2 + q * rdt_h
    c0 = beta2 - L_apply(A, P["Gam"] * (tau2 - xi))
    o = rdt_h - (kz / m) * L_apply(A, P["Gam"] * jx(P["K"] * lt))
    return dict(alpha=alpha, tau2=tau2, beta2=beta2, h=h, c0=c0, o=o, rdt_eps=rdt_eps, lt=lt, urest=urest,
                xid=xid)


def _params(p: Params, n):
    return {"m": p.m, "g": p.g, "k1": p.k1, "kz": p.kz, "k2": p.k2,
            **{k: np.repeat(p.col(k), n, axis=1) if n else p.col(k) for k in ("K", "Xi", "Lam", "Gam")}}


def proj(sigma, s, lo, hi):
    """eq. (7), componentwise; a state outside the box (an RK stage) counts as on its bound."""
    out_hi = (s >= hi) & (sigma > 0.0)
    out_lo = (s <= lo) & (sigma < 0.0)
    return np.where(out_hi | out_lo, 0.0, sigma)


@dataclass
class Inputs:
    """Controller inputs for N samples: plant state and reference (arrays (3, N), (3, 3, N), (N,))."""
    p: np.ndarray
    v: np.ndarray
    R: np.ndarray
    w: np.ndarray
    p_d: np.ndarray
    v_d: np.ndarray
    a_d: np.ndarray
    j_d: np.ndarray
    s_d: np.ndarray
    psi: np.ndarray
    psid: np.ndarray
    psidd: np.ndarray


@dataclass
class State:
    zeta: np.ndarray
    bh: np.ndarray
    thh: np.ndarray
    z: np.ndarray  # memory of the lifted quaternion (4, N)
    q: np.ndarray
    jumps: np.ndarray = None

    def copy(self):
        return State(self.zeta.copy(), self.bh.copy(), self.thh.copy(), self.z.copy(), self.q.copy(),
                     None if self.jumps is None else self.jumps.copy())


def evaluate(p: Params, st: State, y: Inputs, need_mu: bool, b_true=None, th_true=None):
    """The law at N samples. Returns a dict: f, mu, zeta', b^', theta^', Psi, z (lifted), alpha, V ..."""
    n = y.p.shape[1]
    pt, vt = y.p - y.p_d, y.v - y.v_d
    P1 = _params(p, n)
    A0 = part_a(P1, pt, vt, st.zeta, st.bh, y.a_d, y.j_d, y.psi, y.psid)
    z = lift(y.R, (A0["r"], A0["s"], A0["rho"]), st.z)
    B0 = part_b(P1, A0, z, st.q)
    w = y.w
    inertia = p.col("inertia")
    wbar = w - B0["alpha"]
    # directions: 3 b~ directions (W^T), and for mu the known field (gamma_0) and 3 b^' directions
    nd = 7 if need_mu else 3
    tile = lambda x: np.tile(x, (1, nd)) if x.ndim == 2 else np.tile(x, nd)  # noqa: E731
    cb = np.zeros((3, n * nd))
    cbh = np.zeros((3, n * nd))
    cg = np.zeros(n * nd)
    for k in range(3):
        cb[k, k * n:(k + 1) * n] = 1.0
        if need_mu:
            cbh[k, (4 + k) * n:(5 + k) * n] = 1.0
    if need_mu:
        cg[3 * n:4 * n] = 1.0
    ge3 = np.zeros((3, n))
    ge3[2] = p.g
    vtd = ge3 - y.a_d + (st.bh - quat_mul_vec_rot(z, A0["u"])) / p.m  # v~' with b^ for b
    i = 1j * HC
    Pn = _params(p, n * nd)
    A = part_a(Pn, tile(pt) + i * (tile(vt) * cg), tile(vt) + i * (cb / p.m + tile(vtd) * cg),
               tile(st.zeta) + i * (tile(A0["zd"]) * cg), tile(st.bh) + i * cbh,
               tile(y.a_d) + i * (tile(y.j_d) * cg), tile(y.j_d) + i * (tile(y.s_d) * cg),
               tile(y.psi) + i * (tile(y.psid) * cg), tile(y.psid) + i * (tile(y.psidd) * cg))
    # z' seeds from the real point: T(z) R_d (-(1/m) L K J(xi) cb + cg (w - L u'_rest - omega_nu) - L cbh)
    om_nu = np.zeros((3, n))
    om_nu[2] = A0["om_nu3"]
    wk = tile(w - L_apply(A0, B0["urest"]) - om_nu) * cg
    At = {"rows": tuple(tile(x) for x in A0["rows"])}
    sx0 = A0["Sx"]
    kj = Pn["K"] * (tile(sx0.g) * cb + tile(sx0.gp) * dot(tile(A0["xi"]), cb) * tile(A0["xi"])) / p.m
    dw = -L_apply(At, kj) + wk - L_apply(At, cbh)
    zt = tile(z)
    rdt = tuple(tile(x) for x in (A0["r"], A0["s"], A0["rho"]))
    zdot = t_of_z(zt, mat(rdt, dw))
    B = part_b(Pn, A, zt + i * zdot, tile(st.q))
    der = B["alpha"].imag / HC
    wt_cols = [der[:, k * n:(k + 1) * n] for k in range(3)]  # W^T e_k
    iw = inertia * wbar
    tau3 = B0["tau2"] - np.array([dot(c, iw) for c in wt_cols])  # tau_2 - W I wbar
    gam = p.col("Gam")
    bh_dot = proj(gam * tau3, st.bh, p.col("b_lo"), p.col("b_hi"))
    thh_dot = proj(p.col("Gam2") * wbar, st.thh, p.col("th_lo"), p.col("th_hi"))
    psi_j = z[0] + dot(w - B0["c0"], inertia * B0["o"]) / (2.0 * p.kz)
    out = dict(zd=A0["zd"], bh_dot=bh_dot, thh_dot=thh_dot, Psi=psi_j, z=z, alpha=B0["alpha"], f=A0["f"],
               tau3=tau3, wbar=wbar)
    if need_mu:
        gamma = der[:, 3 * n:4 * n] + sum(der[:, (4 + k) * n:(5 + k) * n] * bh_dot[k] for k in range(3))
        lt_eps = L_t_apply(A0, B0["rdt_eps"])
        wt_g = mat(wt_cols, gam * lt_eps)  # W^T Gamma L^T R_d^T eps
        q, kz = st.q, p.kz
        mu = (-st.thh + cross(w, inertia * w) - p.col("K2") * wbar - q * kz * B0["rdt_eps"] + inertia * gamma
              - q * kz * inertia * wt_g)
        out.update(mu=mu, gamma=gamma)
        if b_true is not None:
            bt, tt = b_true - st.bh, th_true - st.thh
            pn = np.sqrt(dot(pt, pt))
            v = (p.k1 * np.log(np.cosh(pn)) + 0.5 * p.m * dot(A0["xi"], A0["xi"])
                 + 0.5 * dot(st.zeta, p.col("Lam") * st.zeta) + 0.5 * dot(bt, bt / gam)
                 + 0.5 * dot(tt, tt / p.col("Gam2")) + 2.0 * kz * (1.0 - q * z[0]) + 0.5 * dot(wbar, iw))
            out["V"] = v
    return out


def _add(st: State, d, h):
    return State(st.zeta + h * d[0], st.bh + h * d[1], st.thh + h * d[2], st.z, st.q, st.jumps)


def settle(p: Params, st: State, y: Inputs):
    """Relift z at the state and apply the jump rule (eq. 28-29)."""
    e = evaluate(p, st, y, False)
    st.z = e["z"]
    jump = st.q * e["Psi"] <= -p.delta
    st.q = np.where(jump, -st.q, st.q)
    st.jumps = st.jumps + jump
    return st


def controller_step(p: Params, st: State, y: Inputs, h: float) -> State:
    """One RK4 step of (zeta, b^, theta^) with the inputs y held, the boxes, relifting, the jump rule."""
    def d(s):
        e = evaluate(p, s, y, False)
        return e["zd"], e["bh_dot"], e["thh_dot"]

    k1 = d(st)
    k2 = d(_add(st, k1, 0.5 * h))
    k3 = d(_add(st, k2, 0.5 * h))
    k4 = d(_add(st, k3, h))
    inc = [(a + 2.0 * (b + c) + e) / 6.0 for a, b, c, e in zip(k1, k2, k3, k4)]
    n = _add(st, inc, h)
    n.bh = np.clip(n.bh, p.col("b_lo"), p.col("b_hi"))
    n.thh = np.clip(n.thh, p.col("th_lo"), p.col("th_hi"))
    return settle(p, n, y)


# ------------------------------------------------------------------ reference trajectory (eq. 38-40)

T_SWITCH, BLEND = 30.0, 2.0
HOVER = np.array([0.0, 0.0, -0.75])


def _sigma(x):
    """Degree-9 smooth step and its derivatives 0..4 (the scenario's C^4 blend of the paper's switch)."""
    c = np.polynomial.Polynomial([0, 0, 0, 0, 0, 126, -420, 540, -315, 70])
    return [c.deriv(k)(x) if k else c(x) for k in range(5)]


def reference(t: np.ndarray):
    """p_d and derivatives 0..4 ((5, 3, N)), psi_d and derivatives 0..2 ((3, N)) of trajectory 3."""
    t = np.atleast_1d(np.asarray(t, float))
    n = t.size
    s = t - T_SWITCH
    w, wp = 0.5, 0.3
    circ = np.zeros((5, 3, n))
    psib = np.zeros((3, n))
    for k in range(5):
        sk, ck = w**k * np.sin(w * s + k * math.pi / 2), w**k * np.cos(w * s + k * math.pi / 2)
        circ[k, 0] = sk
        circ[k, 1] = (1.0 if k == 0 else 0.0) - ck
        circ[k, 2] = (-0.8 - 0.5 if k == 0 else 0.0) + 0.5 * ck
    amp = 25.0 * math.pi / 180.0
    for k in range(3):
        psib[k] = (math.pi / 2 if k == 0 else 0.0) - amp * wp**k * np.sin(wp * s + k * math.pi / 2)
    pd = np.zeros((5, 3, n))
    pd[0] = HOVER[:, None]
    psi = np.zeros((3, n))
    psi[0] = math.pi / 2
    after = s >= BLEND
    pd[:, :, after] = circ[:, :, after]
    psi[:, after] = psib[:, after]
    mid = (s > 0.0) & ~after
    if mid.any():
        x = s[mid] / BLEND
        sg = _sigma(x)
        d = circ[:, :, mid].copy()
        d[0] -= HOVER[:, None]
        dp = psib[:, mid].copy()
        dp[0] -= math.pi / 2
        for k in range(5):
            acc = np.zeros((3, mid.sum()))
            for j in range(k + 1):
                acc += math.comb(k, j) * sg[j] / BLEND**j * d[k - j]
            pd[k][:, mid] = acc + (HOVER[:, None] if k == 0 else 0.0)
        for k in range(3):
            acc = np.zeros(mid.sum())
            for j in range(k + 1):
                acc += math.comb(k, j) * sg[j] / BLEND**j * dp[k - j]
            psi[k][mid] = acc + (math.pi / 2 if k == 0 else 0.0)
    return pd, psi


def inputs_at(t, x):
    """Controller inputs from plant states x (18, N) (p, v, R row-major, w) at times t (N,)."""
    pd, psi = reference(t)
    n = x.shape[1]
    return Inputs(x[0:3], x[3:6], x[6:15].reshape(3, 3, n), x[15:18], pd[0], pd[1], pd[2], pd[3], pd[4],
                  psi[0], psi[1], psi[2])


# ------------------------------------------------------------------ plant (eq. 1)

@dataclass
class Plant:
    m: float = M
    inertia: tuple = INERTIA
    b: tuple = (0.3, -0.2, 1.7)
    theta: tuple = (0.05, 0.0, -0.02)
    g: float = G

    def rhs(self, x, f, mu):
        """x (18, N), f (N,), mu (3, N)."""
        v, r, w = x[3:6], x[6:15], x[15:18]
        j = np.array(self.inertia)[:, None]
        out = np.empty_like(x)
        out[0:3] = v
        b = np.array(self.b)[:, None]
        out[3:6] = (-f * r[[2, 5, 8]] + b) / self.m
        out[5] += self.g
        for i in (0, 3, 6):
            r0, r1, r2 = r[i], r[i + 1], r[i + 2]
            out[6 + i] = r1 * w[2] - r2 * w[1]
            out[7 + i] = r2 * w[0] - r0 * w[2]
            out[8 + i] = r0 * w[1] - r1 * w[0]
        jw = j * w
        out[15:18] = (-cross(w, jw) + mu + np.array(self.theta)[:, None]) / j
        return out

    def step(self, x, h, f, mu, substeps=4):
        """Classical RK4 with substeps, vectorized over N (audited against DOP853: ``step_tight``)."""
        dt = h / substeps
        for _ in range(substeps):
            k1 = self.rhs(x, f, mu)
            k2 = self.rhs(x + 0.5 * dt * k1, f, mu)
            k3 = self.rhs(x + 0.5 * dt * k2, f, mu)
            k4 = self.rhs(x + dt * k3, f, mu)
            x = x + dt / 6.0 * (k1 + 2.0 * (k2 + k3) + k4)
        return x

    def step_tight(self, x, h, f, mu):
        """One step of one sample by scipy's DOP853 at rtol 1e-12."""
        fun = lambda _t, y: self.rhs(y[:, None], np.array([f]), mu[:, None])[:, 0]  # noqa: E731
        sol = solve_ivp(fun, (0.0, h), x, method="DOP853", rtol=1e-12, atol=1e-14)
        assert sol.success, sol.message
        return sol.y[:, -1]


def rotation_zx(yaw_deg, roll_deg):
    y, r = math.radians(yaw_deg), math.radians(roll_deg)
    rz = np.array([[math.cos(y), -math.sin(y), 0.0], [math.sin(y), math.cos(y), 0.0], [0.0, 0.0, 1.0]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, math.cos(r), -math.sin(r)], [0.0, math.sin(r), math.cos(r)]])
    return rz @ rx


@dataclass
class Case:
    """One scenario: initial plant state and logic variable, law parameters, plant."""
    p0: tuple = (0.0, 0.0, 0.0)
    R0: np.ndarray = field(default_factory=lambda: np.eye(3))
    q0: int = 1
    params: Params = field(default_factory=scenario_params)
    plant: Plant = field(default_factory=Plant)
    z0_sign: float = 1.0  # the lift at a half turn (eta(0) = 0) is ambiguous: which of +-z to start from


def adaptive_case(**over):
    return Case(params=scenario_params(**over))


def global_case(z0_sign=1.0, **over):
    return Case(p0=(0.0, 0.0, -0.75), R0=rotation_zx(90.0 + 179.0, 180.0), params=scenario_params(**over),
                z0_sign=z0_sign)


def jump_case(**over):
    return Case(p0=(0.0, 0.0, -0.75), R0=rotation_zx(90.0 + 120.0, 0.0), q0=-1, params=scenario_params(**over))


def simulate(cases: list[Case], stop: float, h: float = 1e-3, audit_every: int = 500, every: int = 1):
    """The sampled closed loop of several cases at once (one sample per case). Rows every ``every``
    steps: t, x (18), f, mu, b^, theta^, zeta, q, jumps, eta, Psi, V. ``solver_gap``: the largest
    difference of the plant's RK4 step against DOP853 at rtol 1e-12 on every ``audit_every``-th step."""
    ns = len(cases)
    assert all(c.params == cases[0].params for c in cases) and all(c.plant == cases[0].plant for c in cases), \
        "one parameter set per batch"
    p, plant = cases[0].params, cases[0].plant
    x = np.zeros((18, ns))
    for k, c in enumerate(cases):
        x[0:3, k] = c.p0
        x[6:15, k] = np.asarray(c.R0).reshape(9)
    st = State(np.zeros((3, ns)), np.zeros((3, ns)), np.zeros((3, ns)),
               np.array([[c.z0_sign, 0, 0, 0] for c in cases], float).T, np.array([float(c.q0) for c in cases]),
               np.zeros(ns))
    bt, tt = np.array(plant.b)[:, None], np.array(plant.theta)[:, None]
    nsteps = int(round(stop / h))
    y = inputs_at(np.zeros(ns), x)
    st = settle(p, st, y)
    rows = {k: [] for k in ("t", "x", "f", "mu", "bh", "thh", "zeta", "q", "jumps", "eta", "Psi", "V")}
    gap = 0.0
    for k in range(nsteps + 1):
        t = k * h
        e = evaluate(p, st, y, True, bt, tt)
        f, mu = e["f"], e["mu"]
        if k % every == 0:
            for key, val in (("t", t), ("x", x), ("f", f), ("mu", mu), ("bh", st.bh), ("thh", st.thh),
                             ("zeta", st.zeta), ("q", st.q), ("jumps", st.jumps), ("eta", e["z"][0]),
                             ("Psi", e["Psi"]), ("V", e["V"])):
                rows[key].append(np.array(val, copy=True))
        if k == nsteps:
            break
        xn = plant.step(x, h, f, mu)
        if audit_every and k % audit_every == 0:
            for j in range(ns):
                gap = max(gap, float(np.abs(xn[:, j] - plant.step_tight(x[:, j], h, f[j], mu[:, j])).max()))
        x = xn
        y = inputs_at(np.full(ns, t + h), x)
        st = controller_step(p, st, y, h)
    out = {k: np.array(v) for k, v in rows.items()}
    out["solver_gap"] = gap
    return out


# ------------------------------------------------------------------ every step of a recorded run

def _take(obj, sl):
    kw = {k: getattr(obj, k)[..., sl] for k in obj.__dataclass_fields__ if getattr(obj, k) is not None}
    return type(obj)(**kw)


def step_defects(p: Params, plant: Plant, t, x, f, mu, st: State, chunk: int = 4000, audit_every: int = 2000):
    """Recomputes every communication step of a recorded co-simulation from the recorded values at its
    start: the plant over [t_k, t_k+1] with the recorded (f_k, mu_k) held (eq. 1), the controller's step
    with the recorded inputs of t_k+1 (``controller_step``), and the law's outputs at t_k+1 from the
    recorded state. Arrays: t (n,), x (18, n), f (n,), mu (3, n); st holds the recorded zeta, b^, theta^,
    q and z (the lift with the recorded sign of eta). Returns the per-step differences (reference minus
    recorded) and the DOP853 audit of the plant's RK4."""
    n = t.size
    out = {k: np.empty(n - 1) for k in ("x", "p", "R", "w", "zeta", "bh", "thh", "q", "f", "mu", "Psi", "eta")}
    gap = 0.0
    for a in range(0, n - 1, chunk):
        b = min(a + chunk, n - 1)
        s0, s1 = slice(a, b), slice(a + 1, b + 1)
        xn = plant.step(x[:, s0], t[a + 1] - t[a], f[s0], mu[:, s0])
        d = xn - x[:, s1]
        out["x"][s0] = np.abs(d).max(0)
        out["p"][s0] = np.sqrt((d[0:3] ** 2).sum(0))
        out["R"][s0] = np.abs(d[6:15]).max(0)
        out["w"][s0] = np.sqrt((d[15:18] ** 2).sum(0))
        y1 = inputs_at(t[s1], x[:, s1])
        sa, sb = _take(st, s0), _take(st, s1)
        sa.jumps = np.zeros(b - a)
        nx = controller_step(p, sa, y1, t[a + 1] - t[a])
        out["zeta"][s0] = np.abs(nx.zeta - sb.zeta).max(0)
        out["bh"][s0] = np.abs(nx.bh - sb.bh).max(0)
        out["thh"][s0] = np.abs(nx.thh - sb.thh).max(0)
        out["q"][s0] = np.abs(nx.q - sb.q)
        e = evaluate(p, sb, y1, True)
        out["f"][s0] = np.abs(e["f"] - f[s1])
        out["mu"][s0] = np.abs(e["mu"] - mu[:, s1]).max(0)
        out["Psi"][s0] = e["Psi"]
        out["eta"][s0] = e["z"][0]
        for k in range(a, b, audit_every):
            ref = plant.step_tight(x[:, k], t[k + 1] - t[k], f[k], mu[:, k])
            gap = max(gap, float(np.abs(plant.step(x[:, k:k + 1], t[k + 1] - t[k], f[k:k + 1], mu[:, k:k + 1])[:, 0]
                                        - ref).max()))
    out["solver_gap"] = gap
    return out
