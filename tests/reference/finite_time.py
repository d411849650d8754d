"""Seed 001, second talk (Prabhakaran, Sanyal, Warier), re-written from the slides alone.

Translational law (eq. 4-6), NED, m v' = m g e3 - f R e3:

    b~ = b - b_d, v~ = v - v_d, v~' = g e3 - v_d' - u, m u = f r3                               (eq. 4)
    z = b~ / (b~^T b~)^(1 - 1/p)                                                                (eq. 5)
    u = g e3 - v_d' + k z' + k b~ + k P (v~ + k z) / [(v~ + k z)^T P (v~ + k z)]^(1 - 1/p)        (eq. 6)

desired attitude (eq. 7-8): r3d = u/|u|, s_d = [a2 + a3, a3 - a1, -a1 - a2] for r3d = [a1, a2, a3],
r2d = r3d x s_d / |r3d x s_d|, R_d = [r2d x r3d, r2d, r3d]; attitude law on TSO(3) (eq. 9-10):

    Q = R_d^T R,  omega = Omega - Q^T Omega_d,  Psi = omega + kappa z_K,  H(x) = I - 2 (1-1/p) x x^T / x^T x
    tau = J (Q^T Omega_d' - kappa H(s_K) w / (s_K^T s_K)^(1-1/p)) + (Q^T Omega_d) x J (Q^T Omega_d - kappa z_K)
          + kappa J (z_K x Q^T Omega_d) + kappa J (omega + Q^T Omega_d) x z_K - k_p s_K
          - L Psi / (Psi^T L Psi)^(1-1/p)                                                       (eq. 9)

The slides use s_K(Q), z_K(Q) and w(Q, omega) without defining them (the text extraction lost that slide).
They are derived here from the Lyapunov function (12), V = k_p <K, I - Q> + ...: s_K is the vector with
d/dt <K, I - Q> = omega . s_K, i.e. s_K = sum_i K_i (Q^T e_i) x e_i (the FMU documents the same reading),
w = d/dt s_K = sum_i K_i ((Q^T e_i) x omega) x e_i (from Q' = Q hat(omega)), z_K = s_K/(s_K^T s_K)^(1-1/p)
(then H(s_K) w / (s_K^T s_K)^(1-1/p) is exactly z_K'). "kappa J (omega + Q^T Omega_d) x z_K" is read with
the usual precedence, (J Omega) x z_K. The thrust magnitude is not printed either (m u = f r3 holds only on
the thrust axis): f = m u . R e3.

Regularisation, a project choice the FMU documents (fmu-controller/finite_time doc.rs), reproduced
because the scenario flies it: the norms b~^T b~, sigma^T P sigma and s_K^T s_K carry + eps^2
(eps_b = eps_sigma = eps_s = 1e-3 by default; ``eps=0`` is the seed's law).

Omega_d and Omega_d' (the theorem's derivatives of R_d) are exact: u is evaluated on truncated Taylor
series in the time offset s (jets: coefficient k is the k-th derivative / k!), with b~(s), v~(s) from
the model (v~' = g e3 - v_d' - (f/m) R e3, v~'' = -v_d'' - (f' R e3 + f R (Omega x e3))/m, f the commanded
thrust and f' its rate, Omega measured) and v_d'(s) from the reference's jerk and snap; then
Omega_d = (R_d^T R_d')^vee, Omega_d' = (R_d^T R_d'')^vee, the vee of the skew part (R_d'^T R_d' is
symmetric). The controller has no state: nothing is discretised.

Gains: none is printed (the figures are missing); the FMU's documented defaults are passed by the caller.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from common import E3, G, J_SEED, M_SEED


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product on the last axis (works for jets of vectors, coefficient axis first)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = a1 * b2 - a2 * b1
    out[..., 1] = a2 * b0 - a0 * b2
    out[..., 2] = a0 * b1 - a1 * b0
    return out


def vee_skew(a: np.ndarray) -> np.ndarray:
    """vee of the skew-symmetric part: R_d^T R_d'' = hat(Omega_d') - R_d'^T R_d' with R_d'^T R_d'
    symmetric, so only the skew part carries Omega_d'."""
    return 0.5 * np.array([a[2, 1] - a[1, 2], a[0, 2] - a[2, 0], a[1, 0] - a[0, 1]])


# --- truncated Taylor series ("jets") on plain floats: a scalar jet is a list of n coefficients, a vector
# jet a list of n 3-tuples; coefficient k is the k-th derivative / k! (numpy's per-call cost on 3-vectors
# would dominate the run)

def _c(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _d(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _s(c, a):
    return (c * a[0], c * a[1], c * a[2])


def _add(*vs):
    x = y = z = 0.0
    for v in vs:
        x += v[0]
        y += v[1]
        z += v[2]
    return (x, y, z)


def jdot(a, b):
    out = []
    for k in range(len(a)):
        acc = 0.0
        for i in range(k + 1):
            x, y = a[i], b[k - i]
            acc += x[0] * y[0] + x[1] * y[1] + x[2] * y[2]
        out.append(acc)
    return out


def jcross(a, b):
    return [_add(*(_c(a[i], b[k - i]) for i in range(k + 1))) for k in range(len(a))]


def jscal(s, v):
    """Scalar jet s times vector jet v."""
    return [_add(*(_s(s[i], v[k - i]) for i in range(k + 1))) for k in range(len(v))]


def jmul(a, b):
    return [sum(a[i] * b[k - i] for i in range(k + 1)) for k in range(len(a))]


def jpow(a, e: float):
    """a^e for a scalar jet with a[0] > 0: b_k = sum_{j=1..k} ((e + 1) j - k) a_j b_{k-j} / (k a_0)."""
    b = [a[0] ** e]
    for k in range(1, len(a)):
        b.append(sum(((e + 1.0) * j - k) * a[j] * b[k - j] for j in range(1, k + 1)) / (k * a[0]))
    return b


def vlin(*terms):
    """sum of c_i * jet_i (vector jets of equal length)."""
    n = len(terms[0][1])
    return [_add(*(_s(c, j[k]) for c, j in terms)) for k in range(n)]


_EYE = np.eye(3)


@dataclass
class Gains:
    k: float = 1.0
    P: tuple[float, float, float] = (1.5, 1.5, 1.5)  # diagonal
    p_tr: float = 1.25
    kappa: float = 2.0
    k_p: float = 2.0
    K: tuple[float, float, float] = (0.9, 1.0, 1.1)
    L: tuple[float, float, float] = (0.5, 0.5, 0.5)  # diagonal
    p_att: float = 1.25
    eps_b: float = 1e-3
    eps_sigma: float = 1e-3
    eps_s: float = 1e-3
    m: float = M_SEED
    g: float = G
    J: tuple[float, float, float] = J_SEED


class FiniteTime:
    def __init__(self, gains: Gains | None = None) -> None:
        self.k = gains or Gains()
        self.J = np.diag(self.k.J)
        self.P = np.array(self.k.P)
        self.L = np.diag(self.k.L)

    def _u(self, bt, vt, ad):
        """u of eq. (6) as a jet, from jets of b~, v~ and v_d' (z' by its closed form in b~, v~)."""
        k = self.k
        q = 1.0 - 1.0 / k.p_tr
        nb = jdot(bt, bt)
        nb[0] += k.eps_b ** 2
        inv = jpow(nb, -q)  # (b~^T b~ + eps^2)^-(1-1/p)
        z = jscal(inv, bt)
        # z' = inv (v~ - 2 (1-1/p) b~ (b~ . v~) / (b~^T b~ + eps^2))
        z_dot = jscal(inv, vlin((1.0, vt), (-2.0 * q, jscal(jmul(jdot(bt, vt), jpow(nb, -1.0)), bt))))
        sigma = vlin((1.0, vt), (k.k, z))
        p1, p2, p3 = self.P
        p_sigma = [(p1 * c[0], p2 * c[1], p3 * c[2]) for c in sigma]
        ns = jdot(sigma, p_sigma)
        ns[0] += k.eps_sigma ** 2
        g = [(0.0, 0.0, k.g)] + [(0.0, 0.0, 0.0)] * (len(bt) - 1)
        return vlin((1.0, g), (-1.0, ad), (k.k, z_dot), (k.k, bt), (k.k, jscal(jpow(ns, -q), p_sigma)))

    def outputs(self, t: float, x: np.ndarray, ref: dict[str, np.ndarray]):
        k = self.k
        m = k.m
        b, v, r, om = x[0:3], x[3:6], x[6:15].reshape(3, 3), x[15:18]
        re3 = r[:, 2]
        re3_dot = r @ cross(om, E3)
        bt0, vt0 = b - ref["p"], v - ref["v"]
        a_d, j_d, s_d = (tuple(ref[key]) for key in ("a", "j", "s"))
        b0, v0 = tuple(bt0), tuple(vt0)
        # order 0: u, the thrust, the model's v~'
        u0 = np.array(self._u([b0], [v0], [a_d])[0])
        f = m * float(u0 @ re3)
        vt1 = tuple(k.g * E3 - ref["a"] - (f / m) * re3)
        # order 1: u', the thrust rate, the model's v~''
        u1 = np.array(self._u([b0, v0], [v0, vt1], [a_d, j_d])[1])
        f_dot = m * float(u1 @ re3 + u0 @ re3_dot)
        vt2 = tuple(-ref["j"] - (f_dot * re3 + f * re3_dot) / m)
        # order 2
        u = self._u([b0, v0, _s(0.5, vt1)], [v0, vt1, _s(0.5, vt2)], [a_d, j_d, _s(0.5, s_d)])
        # eq. (7)-(8)
        r3d = jscal(jpow(jdot(u, u), -0.5), u)
        one = [(1.0, -1.0, 1.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)]
        s_d_jet = jcross(r3d, one)
        c = jcross(r3d, s_d_jet)
        r2d = jscal(jpow(jdot(c, c), -0.5), c)
        r1d = jcross(r2d, r3d)
        rd = np.array([r1d, r2d, r3d]).transpose(1, 2, 0)  # (coefficient, row, column)
        rd0, rd1, rd2 = rd[0], rd[1], 2.0 * rd[2]
        om_d = vee_skew(rd0.T @ rd1)
        om_d_dot = vee_skew(rd0.T @ rd2)
        # eq. (9)-(10)
        qm = rd0.T @ r
        qt_od = qm.T @ om_d
        omega = om - qt_od
        s_k = np.zeros(3)
        w = np.zeros(3)
        for i in range(3):
            qe = qm[i]  # Q^T e_i is row i of Q
            ei = _EYE[i]
            s_k += k.K[i] * cross(qe, ei)
            w += k.K[i] * cross(cross(qe, omega), ei)
        qa = 1.0 - 1.0 / k.p_att
        n_s = float(s_k @ s_k) + k.eps_s ** 2
        z_k = s_k / n_s ** qa
        h = np.eye(3) - 2.0 * qa * np.outer(s_k, s_k) / n_s
        z_k_dot = h @ w / n_s ** qa
        psi = omega + k.kappa * z_k
        npsi = float(psi @ self.L @ psi)
        ft = self.L @ psi / npsi ** qa if npsi > 0.0 else np.zeros(3)
        tau = (self.J @ (qm.T @ om_d_dot - k.kappa * z_k_dot) + cross(qt_od, self.J @ (qt_od - k.kappa * z_k))
               + k.kappa * self.J @ cross(z_k, qt_od) + k.kappa * cross(self.J @ om, z_k) - k.k_p * s_k - ft)
        att = float(np.arccos(np.clip(0.5 * (np.trace(qm) - 1.0), -1.0, 1.0)))
        return f, tau, {"e_b_norm": float(np.linalg.norm(bt0)), "att_err": att}

    def advance(self, h: float) -> None:
        del h  # stateless
