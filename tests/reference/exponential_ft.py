"""Seed 001, first talk (Warier, Sanyal, Sukumar, Prabhakaran), re-written from the slides alone.

Position tracking theorem (thrust rate f' as a dynamic extension, desired angular velocity Omega^d) and
the finite-time angular-velocity theorem, NED, m v' = m g e3 - f R e3 (seed 001, "Dynamics model"):

    b~ = b - b_d,  v~ = v - v_d,  a~ = v~' = g e3 - (f/m) R e3 - v_d'                          (eq. 2)
    f'           = -alpha f + m R^T (zeta (a~ + alpha v~) + lambda (v~ + alpha b~)) . e3
                   - m R^T (v_d'' + alpha v_d') . e3 + (alpha m g R^T e3) . e3
    [Om1, Om2, 0] = (1/f) e3 x (m R^T (zeta (a~ + alpha v~) + lambda (v~ + alpha b~)))
                   - (1/f) e3 x (m R^T (v_d'' + alpha v_d') + alpha m g R^T e3)  =  Omega^d
    tau          = -(J Omega) x Omega + J Omega^d' - L e / (e^T L e)^(1 - 1/p),   e = Omega - Omega^d

The slides print "v_d'' - alpha v_d'" in the Omega^d line and "+" in the f' line (seeds/README.md: derive
it): differentiating eq. (2), m (a~ + alpha v~)' = -m (v_d'' + alpha v_d') + alpha m g e3
- (f' + alpha f) R e3 - f R (Omega x e3), so the closed loop (3) needs "+" in both; this module uses
``W = m (zeta (a~ + alpha v~) + lambda (v~ + alpha b~)) - m (v_d'' + alpha v_d') + alpha m g e3`` and
w = R^T W: f' = -alpha f + w3, Omega^d = e3 x w / f. ``sign_slip=True`` flies the printed "-" in the Omega^d
line instead (the tests show the reference then leaves the FMU's trajectory).

Omega^d' (the theorem's d/dt Omega^d) by the chain rule along the model, with the measured Omega:
a~' = -(f' R e3 + f R (Omega x e3))/m - v_d''; W' = m (zeta (a~' + alpha a~) + lambda (a~ + alpha v~))
- m (v_d''' + alpha v_d''); w' = -Omega x w + R^T W'; Omega^d' = (e3 x w' - f' Omega^d) / f.

Gains: the slides print none (their figures are missing). The values (alpha, zeta, lambda, L, p) are the
FMU's documented defaults ("project's choice" in docs/paper-parameters.md), passed by the caller.

Discretisation of the dynamic extension, as the FMU documents it (fmu-controller/exponential_ft doc.rs):
f' = c(s) - r f with r = alpha + zeta and c extended to first order over the step, c(s) = c0 + c1 s,
c1 = f'' + r f' (f'' = -alpha f' + (R e3)' . W + R e3 . W'), solved exactly:
f(t + h) = f + f' E/r + c1 (h - E/r)/r, E = 1 - exp(-r h). f(0) = m (g e3 - a_d(0)) . R(0) e3.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from common import E3, G, J_SEED, M_SEED


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


@dataclass
class Gains:
    alpha: float = 2.0
    zeta: float = 4.0
    lam: float = 5.0
    L: tuple[float, float, float] = (1.0, 1.0, 1.0)  # diagonal
    p: float = 1.25
    m: float = M_SEED
    g: float = G
    J: tuple[float, float, float] = J_SEED


class ExponentialFT:
    def __init__(self, gains: Gains | None = None, sign_slip: bool = False) -> None:
        self.k = gains or Gains()
        self.J = np.diag(self.k.J)
        self.L = np.diag(self.k.L)
        self.slip = sign_slip
        self.f = None
        self.f_dot = 0.0
        self.c1 = 0.0

    def outputs(self, t: float, x: np.ndarray, ref: dict[str, np.ndarray]):
        k = self.k
        m, al, ze, la = k.m, k.alpha, k.zeta, k.lam
        b, v, r, om = x[0:3], x[3:6], x[6:15].reshape(3, 3), x[15:18]
        re3 = r[:, 2]
        if self.f is None:
            self.f = m * float(np.dot(k.g * E3 - ref["a"], re3))
        f = self.f
        bt, vt = b - ref["p"], v - ref["v"]
        at = k.g * E3 - (f / m) * re3 - ref["a"]
        big_w = m * (ze * (at + al * vt) + la * (vt + al * bt)) - m * (ref["j"] + al * ref["a"]) + al * m * k.g * E3
        w = r.T @ big_w
        f_dot = -al * f + w[2]
        # the printed "v_d'' - alpha v_d'" of the Omega^d line adds 2 m alpha R^T v_d' to w there
        slip = r.T @ (2.0 * m * al * ref["a"]) if self.slip else np.zeros(3)
        om_d = cross(E3, w + slip) / f
        # derivatives along the model
        re3_dot = r @ cross(om, E3)
        at_dot = -(f_dot * re3 + f * re3_dot) / m - ref["j"]
        big_w_dot = m * (ze * (at_dot + al * at) + la * (at + al * vt)) - m * (ref["s"] + al * ref["j"])
        w_dot = -cross(om, w) + r.T @ big_w_dot
        if self.slip:
            w_dot = w_dot - cross(om, slip) + r.T @ (2.0 * m * al * ref["j"])
        om_d_dot = (cross(E3, w_dot) - f_dot * om_d) / f
        e = om - om_d
        q = float(e @ self.L @ e)
        ft = self.L @ e / q ** (1.0 - 1.0 / k.p) if q > 0.0 else np.zeros(3)
        tau = -cross(self.J @ om, om) + self.J @ om_d_dot - ft
        f_ddot = -al * f_dot + float(re3_dot @ big_w) + float(re3 @ big_w_dot)
        self.f_dot = f_dot
        self.c1 = f_ddot + (al + ze) * f_dot
        v_rot = 0.5 * float(e @ self.J @ e)
        return f, tau, {"e_b_norm": float(np.linalg.norm(bt)), "e_Omega_norm": float(np.linalg.norm(e)),
                        "V_rot": v_rot}

    def advance(self, h: float) -> None:
        r = self.k.alpha + self.k.zeta
        big_e = -math.expm1(-r * h)
        self.f = self.f + self.f_dot * big_e / r + self.c1 * (h - big_e / r) / r
