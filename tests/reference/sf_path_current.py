"""Seed 003 sec. 3.2's 2-D Serret-Frenet path following in a current (scenario auv-path-circle-current),
re-written from the FMUs' documentation alone (numpy + scipy, no project code, no FMU).

* plant (fmu-plant/auv3 doc.rs, data set 0: m11, m22, m33 = 1.412, 1.982, 0.354; d11, d22, d33 = 3.436,
  12.99, 0.864), current v_c world-frame constant, Fossen's relative-velocity model on the state
  (x, y, psi, u_r, v_r, r):
      m11 u_r' = m22 v_r r - d11 u_r + X,  m22 v_r' = -m11 u_r r - d22 v_r,
      m33 r' = (m11 - m22) u_r v_r - d33 r + N,   [x', y'] = R(psi) [u_r, v_r] + v_c,  psi' = r;
* path (fmu-controller/path doc.rs): clockwise circle p_d = R [cos th, sin th], th = varpi / R, speed 1,
  psi_p = th + pi/2, kappa_h = 1/R, dkappa_h = 0; varpi' = U_p with U_p held over a step (exact: varpi += U_p h);
* law (fmu-controller/sf_path law.rs / doc.rs, transcribed from the documented formulas):
  [tau_e, n_e] = R(psi_p)^T (p - p_d), beta_d = atan(v/u_d), U_d = sqrt(u_d^2 + v^2), U_p = U_d + k_tau tau_e,
  Psi_d = -atan(k_n n_e), X = m11(-k_u u_e) - m22 v r + d11 u, and N from
  (1 + b) r' = -k_R Omega_e - k_Psi Psi_e + r_p' - a + Psi_d'' (beta_d'' = a + b r', |1 + b| floored at 0.05),
  every derivative analytic; the law reads the water-relative velocity (u_r, v_r) and r, as the scenario wires it.

Sampled loop: the controller has no state, so at t_k the law is evaluated on plant and path at t_k and X, N,
U_p are held over [t_k, t_k + h] (h = 5 ms); the plant is integrated by classical RK4 with 4 substeps per step
(local error ~1e-14; halving the substeps changes the trajectory by < 1e-9 m).

Scenario (scripts/scenarios/auv_path.py): R = 15 m, varpi0 = 0, vehicle at (18, 0), psi0 = 1.8 rad,
u_r0 = 0.3 m/s, v_c = (0.3, 0) m/s, 400 s; u_d = 0.5, k_tau = 1, k_n = 0.5, k_u = 1, k_R = 3, k_Psi = 2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

M = (1.412, 1.982, 0.354)
D = (3.436, 12.99, 0.864)
DEN_MIN = 0.05


@dataclass(frozen=True)
class Gains:
    u_d: float = 0.5
    k_tau: float = 1.0
    k_n: float = 0.5
    k_u: float = 1.0
    k_r: float = 3.0
    k_psi: float = 2.0


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def law(k: Gains, p, psi, nu, p_d, psi_p, kap, dkap):
    m11, m22, m33 = M
    d11, d22, d33 = D
    u, v, r = nu
    ud = k.u_d
    sp, cp = math.sin(psi_p), math.cos(psi_p)
    ex, ey = p[0] - p_d[0], p[1] - p_d[1]
    tau_e, n_e = cp * ex + sp * ey, -sp * ex + cp * ey
    psi_e = wrap(psi - psi_p)
    se, ce = math.sin(psi_e), math.cos(psi_e)
    U = math.hypot(ud, v)
    U2 = U * U
    beta = math.atan2(v, ud)
    Psi = wrap(psi_e + beta)
    Up = U + k.k_tau * tau_e
    rp = kap * Up
    ue = u - ud
    X = m11 * (-k.k_u * ue) - m22 * v * r + d11 * u
    udot = (m22 * v * r - d11 * u + X) / m11
    vdot = (-m11 * u * r - d22 * v) / m22
    te_dot = -Up + rp * n_e + u * ce - v * se
    ne_dot = -rp * tau_e + u * se + v * ce
    pe_dot = r - rp
    Up_dot = v * vdot / U + k.k_tau * te_dot
    rp_dot = dkap * Up * Up + kap * Up_dot
    beta_dot = ud * vdot / U2
    g = 1.0 + (k.k_n * n_e) ** 2
    Psi_d = -math.atan(k.k_n * n_e)
    Psi_d_dot = -k.k_n * ne_dot / g
    ne_ddot = -rp_dot * tau_e - rp * te_dot + udot * se + vdot * ce + (u * ce - v * se) * pe_dot
    Psi_d_ddot = -k.k_n * ne_ddot / g + 2 * k.k_n**3 * n_e * ne_dot**2 / g**2
    Psi_err = wrap(Psi - Psi_d)
    Om = r - rp + beta_dot - Psi_d_dot
    a = ud * (-m11 * udot * r - d22 * vdot) / (m22 * U2) - 2 * ud * v * vdot**2 / U2**2
    b = -ud * m11 * u / (m22 * U2)
    den = 1 + b
    if abs(den) < DEN_MIN:
        den = math.copysign(DEN_MIN, den)
    rdot = (-k.k_r * Om - k.k_psi * Psi_err + rp_dot - a + Psi_d_ddot) / den
    N = m33 * rdot - (m11 - m22) * u * v + d33 * r
    return X, N, Up, tau_e, n_e, ue, Psi_err


def rhs(s, X, N, vc):
    x, y, psi, u, v, r = s
    m11, m22, m33 = M
    d11, d22, d33 = D
    c, sn = math.cos(psi), math.sin(psi)
    return (u * c - v * sn + vc[0], u * sn + v * c + vc[1], r,
            (m22 * v * r - d11 * u + X) / m11, (-m11 * u * r - d22 * v) / m22,
            ((m11 - m22) * u * v - d33 * r + N) / m33)


def simulate(t_end=400.0, h=0.005, k: Gains = Gains(), radius=15.0, vc=(0.3, 0.0), sub=4,
             x0=(18.0, 0.0, 1.8, 0.3, 0.0, 0.0)):
    s = list(x0)
    w = 0.0
    n = int(round(t_end / h))
    hs = h / sub
    out = np.empty((n + 1, 13))
    for i in range(n + 1):
        th = w / radius
        p_d = (radius * math.cos(th), radius * math.sin(th))
        X, N, Up, te, ne, ue, pe = law(k, s[:2], s[2], (s[3], s[4], s[5]), p_d, th + math.pi / 2, 1 / radius, 0.0)
        out[i] = (i * h, *s, w, te, ne, ue, pe, Up)
        if i == n:
            break
        for _ in range(sub):
            k1 = rhs(s, X, N, vc)
            k2 = rhs([a + hs / 2 * b for a, b in zip(s, k1)], X, N, vc)
            k3 = rhs([a + hs / 2 * b for a, b in zip(s, k2)], X, N, vc)
            k4 = rhs([a + hs * b for a, b in zip(s, k3)], X, N, vc)
            s = [a + hs / 6 * (b1 + 2 * b2 + 2 * b3 + b4) for a, b1, b2, b3, b4 in zip(s, k1, k2, k3, k4)]
        w += Up * h
    names = ("t", "x", "y", "psi", "u_r", "v_r", "r", "varpi", "tau_e", "n_e", "u_e", "Psi_e", "U_p")
    return {nm: out[:, j] for j, nm in enumerate(names)}


def misread(**kw) -> Gains:
    return replace(Gains(), **kw)


if __name__ == "__main__":
    import time

    t0 = time.time()
    s = simulate()
    late = s["t"] >= 50
    print(f"{time.time() - t0:.1f} s; n_max {np.max(np.abs(s['n_e'][late])):.4f} tau_max {np.max(np.abs(s['tau_e'][late])):.4f}")
