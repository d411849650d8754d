"""Seed 000's tail-sitter law on the figure-eight, re-written from the seed and the FMUs' documentation
alone (numpy + scipy, no project code, no FMU).

Seed 000 (/work/shared/seeds/000_*.txt, "Geometric tracking control of axis-symmetric, thrust-vectored
rigid bodies on SE(3)"), in the NED / FRD reading the plant documents (fmu-plant/tailsitter, doc.rs:
thrust axis q = -R e3, thrust point +r b3, e3 down):

* plant, eq. (1):  m x'' = m g e3 + R f,  R' = R hat(Omega),
                   J Omega' = J Omega x Omega + r (-f2, f1, 0) + tau e3,  J = diag(J1, J1, J2);
  the command f is projected onto {|f| <= f_max, angle(f, -e3) <= delta_max} (plant documentation,
  "Thrust limits"; never active on this figure-eight, asserted by the test);
* Huygens centre of oscillation, eq. (3): y = x + l q, l = J1/(r m); y'' from eq. (4):
  m y'' = m g e3 + T q + alpha_y Omega3 R (Omega1, Omega2, 0), T = -f3 - (J1/r)|Omega_12|^2, alpha_y = -J2/r
  (here computed from the plant's equations, not copied: see ``flat_acceleration``);
* eq. (24)-(28): f^ = sigma_bar(e_x, e_v) + f_d with eq. (26) per component (the seed's e_x4 read e_x3),
  f_d = m y_d'' - m g e3 (eq. 25 in NED), q_d = f^/|f^|, T = H(<f^, q>);
* eq. (8)-(21): Psi = 2 - sqrt 2 sqrt(1 + q_d.q), e_q = q x (q x q_d)/(sqrt 2 sqrt(1 + q_d.q)),
  T(q, q_d) v = (q_d x v) x q, w = T(q, q_d) q_d' - k_q e_q (eq. 18, the poster's "T.q_d" read as the
  transport of q_d'), Omega_d = (<r2, w>, -<r1, w>), e_Omega = Omega_12 - Omega_d,
  U_Delta = e_Omega/|e_Omega| or e_Omega/tol, U = -alpha (<e_q, r2>, -<e_q, r1>) - k_Omega e_Omega
  + Omega_d' - U_Delta (|Omega~| + |Omega~|^2) Delta;
* eq. (29): tau = -(k3 + k4 (|U|^2 + Delta)) Omega3 (the seed's second "k2" there is a gain of its own);
* the map to the thrust vector that makes J1 Omega_12' = J1 U in eq. (1): f1 = (J1/r) U2, f2 = -(J1/r) U1,
  and f3 = -(T + (J1/r)|Omega_12|^2) from the definition of T.

What the seed leaves open is taken from the controller's documentation (fmu-controller/
tailsitter-geometric, doc.rs), the specification the FMU claims to implement: the smooth linear
saturations (a C^3 polynomial hinge, written here from that description), H (the same smooth clip to
[T_min, T_max]), Omega~ = Omega, and the derivatives q_d', q_d'', Omega_d' analytic along the model
(y''' = (T' q + T q')/m; the derivative of the Omega3 coupling term is left out as documented, which is
exact here: Omega3 stays 0). Here every derivative is propagated by second-order jets (value, first,
second time derivative) through generic jet arithmetic, not by the closed forms of the documentation.

The reference is the seed's "y_d corresponding to x_d" with the FMU's reference_point = 1: y_d = p_d - l e3
(exact in hover). The figure-eight is the figure_eight FMU's documented trajectory (a Gerono lemniscate with
a septic smooth step on the phase rate), its derivatives by truncated Taylor series.

Sampled loop (master/README.md, "One step"): the scenario declares the plant first, so at t_k the
controller (stateless) sees the plant's state at t_k and the reference at t_k; its output (f_k, tau_k) is
held over [t_k, t_k + h] while scipy's DOP853 (rtol 1e-10, atol 1e-12, restarted at every communication
point, where the held input jumps) integrates the plant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.polynomial import Polynomial
from numpy.polynomial.polynomial import polyval
from scipy.integrate import ode

E3 = np.array([0.0, 0.0, 1.0])


# ---------------------------------------------------------------------------------------------
# parameters: the FMUs' documented defaults (the seed gives no numbers)


@dataclass(frozen=True)
class Params:
    m: float = 1.5
    g: float = 9.81
    J1: float = 0.02
    J2: float = 0.01
    r: float = 0.1
    k1: float = 9.0
    k2: float = 3.0
    a1: float = 1.5
    b1: float = 3.5
    a2: float = 8.0
    b2: float = 10.0
    T_min: float = 2.0
    T_max: float = 30.0
    w_H: float = 4.0
    kq: float = 3.0
    alpha: float = 50.0
    kOmega: float = 12.0
    Delta: float = 0.25
    tol: float = 0.1
    k3: float = 0.05
    k4: float = 1e-6
    f_max: float = 36.8
    delta_max: float = math.radians(45.0)

    @property
    def l(self) -> float:
        return self.J1 / (self.r * self.m)


# ---------------------------------------------------------------------------------------------
# smooth clip / saturation, as the controller documents them


def hinge(s: float, w: float) -> tuple[float, float, float]:
    """h_w(s) = 0 below -w/2, s above w/2, w P((s + w/2)/w) between, P(x) = x^6 - 3x^5 + 5x^4/2."""
    if s <= -0.5 * w:
        return 0.0, 0.0, 0.0
    if s >= 0.5 * w:
        return s, 1.0, 0.0
    x = (s + 0.5 * w) / w
    P = x**4 * (x * x - 3.0 * x + 2.5)
    dP = x**3 * (6.0 * x * x - 15.0 * x + 10.0)  # P' = the quintic smooth step
    ddP = 30.0 * x * x * (x * x - 2.0 * x + 1.0)
    return w * P, dP, ddP / w


def smooth_clip(s: float, lo: float, hi: float, w: float) -> tuple[float, float, float]:
    """Clip to [lo, hi]: lo + h_w(s - lo) below the midpoint, hi - h_w(hi - s) above."""
    if s < 0.5 * (lo + hi):
        h, d, dd = hinge(s - lo, w)
        return lo + h, d, dd
    h, d, dd = hinge(hi - s, w)
    return hi - h, d, -dd


def saturation(s: float, a: float, b: float) -> tuple[float, float, float]:
    """Smooth linear saturation with limits (a, b): the clip to [-b, b] with transitions 2 (b - a)."""
    return smooth_clip(s, -b, b, 2.0 * (b - a))


def cross(a, b) -> np.ndarray:
    """a x b for 3-vectors (np.cross costs 40 us a call)."""
    a0, a1, a2 = a
    b0, b1, b2 = b
    return np.array((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0))


# ---------------------------------------------------------------------------------------------
# second-order jets: (value, d/dt, d2/dt2), vectors as numpy arrays


def j_apply(fun, s):
    """A scalar function with its derivatives (f, f', f'') applied to a scalar jet."""
    f, d, dd = fun(s[0])
    if len(s) == 1:
        return (f,)
    if len(s) == 2:
        return (f, d * s[1])
    return (f, d * s[1], dd * s[1] ** 2 + d * s[2])


def j_dot(a, b):
    return tuple(sum(math.comb(k, i) * float(a[i] @ b[k - i]) for i in range(k + 1)) for k in range(len(a)))


def j_cross(a, b):
    return tuple(sum(math.comb(k, i) * cross(a[i], b[k - i]) for i in range(k + 1)) for k in range(len(a)))


def j_scale(s, u):
    """scalar jet times vector jet."""
    return tuple(sum(math.comb(k, i) * s[i] * u[k - i] for i in range(k + 1)) for k in range(len(u)))


def j_pow(s, p):
    """s^p for a scalar jet."""
    v = s[0] ** p
    out = [v, p * s[0] ** (p - 1) * s[1]]
    if len(s) > 2:
        out.append(p * (p - 1) * s[0] ** (p - 2) * s[1] ** 2 + p * s[0] ** (p - 1) * s[2])
    return tuple(out[: len(s)])


def j_unit(u):
    return j_scale(j_pow(j_dot(u, u), -0.5), u)


# ---------------------------------------------------------------------------------------------
# the figure-eight (figure_eight FMU documentation): p_d = center + (a sin phi, b sin 2 phi, c sin phi)


@dataclass(frozen=True)
class Eight:
    center: tuple[float, float, float] = (0.0, 0.0, -2.0)
    a: float = 2.0
    b: float = 1.0
    c: float = 0.0
    w: float = 1.6
    loops: int = 2
    t_ramp: float = 2.5
    t_start: float = 0.0

    @property
    def total(self) -> float:
        return 2.0 * math.pi * self.loops

    @property
    def t_end(self) -> float:
        return self.t_start + self.total / self.w + self.t_ramp

    def phase(self, t: float) -> list[float]:
        """phi and its derivatives 1..4 at t (phi is piecewise polynomial: the ramps are
        w t_ramp Q(x), Q the integral of the septic smooth step S(x) = 35x^4 - 84x^5 + 70x^6 - 20x^7)."""
        w, tr = self.w, self.t_ramp
        t1 = self.t_start + tr
        t2 = self.t_end - tr
        if t <= self.t_start:
            return [0.0] * 5
        if t1 <= t <= t2:
            return [w * (0.5 * tr + (t - t1)), w, 0.0, 0.0, 0.0]  # Q(1) = 1/2
        if t >= self.t_end:
            return [self.total, 0.0, 0.0, 0.0, 0.0]
        up = t < t1
        x = (t - self.t_start) / tr if up else (self.t_end - t) / tr
        ds = 1.0 / tr if up else -1.0 / tr
        jet = [w * tr * polyval(x, c) * ds**k for k, c in enumerate(_Q_DERIVS)]
        if not up:
            jet = [self.total - jet[0]] + [-d for d in jet[1:]]
        return jet

    def derivatives(self, t: float) -> list[np.ndarray]:
        """p_d and its derivatives 1..4 at t: Taylor series of sin(k phi(t + s)) to order 4."""
        ph = self.phase(t)
        # normalised Taylor coefficients of phi(t + s) - phi(t): phi^(n)/n!
        dphi = np.array([0.0] + [ph[n] / math.factorial(n) for n in range(1, 5)])

        def mul(a, b):
            return np.convolve(a, b)[:5]

        def taylor_sin(k):
            d = k * dphi
            d2 = mul(d, d)
            d3 = mul(d2, d)
            d4 = mul(d3, d)
            one = np.array([1.0, 0.0, 0.0, 0.0, 0.0])
            cos_d, sin_d = one - d2 / 2.0 + d4 / 24.0, d - d3 / 6.0  # d has no constant term: exact to s^4
            series = math.sin(k * ph[0]) * cos_d + math.cos(k * ph[0]) * sin_d
            return [series[n] * math.factorial(n) for n in range(5)]

        sx, sy = taylor_sin(1.0), taylor_sin(2.0)
        rows = [np.array([self.a * sx[n], self.b * sy[n], self.c * sx[n]]) for n in range(5)]
        rows[0] = rows[0] + np.array(self.center)
        return rows


_S = Polynomial([0, 0, 0, 0, 35.0, -84.0, 70.0, -20.0])
_Q_DERIVS = [_S.integ().deriv(k).coef for k in range(5)]


# ---------------------------------------------------------------------------------------------
# the law


def flat_acceleration(P: Params, R, Om, T):
    """y'' from the plant's equations (1) with f = (0, 0, -(T + (J1/r)|Omega_12|^2)): x'' + l q''.
    The lateral thrust f1, f2 does not enter (the Huygens point's defining property, eq. 3-4), so the
    command's lateral part, not known yet when y'' is needed, is set to zero."""
    f = np.array([0.0, 0.0, -(T + P.J1 / P.r * (Om[0] ** 2 + Om[1] ** 2))])
    x_acc = P.g * E3 + R @ f / P.m
    J = np.array([P.J1, P.J1, P.J2])
    Om_dot = (cross(J * Om, Om) + P.r * np.array([-f[1], f[0], 0.0])) / J  # tau e3 does not move q
    # q = -R e3: q' = -R (Om x e3), q'' = -R (Om x (Om x e3) + Om' x e3)
    q_acc = -R @ (cross(Om, cross(Om, E3)) + cross(Om_dot, E3))
    return x_acc + P.l * q_acc


def control(P: Params, p, v, R, Om, yd):
    """(f, tau, diagnostics) at one instant; yd = [y_d, y_d', y_d'', y_d''', y_d'''']."""
    m, g, l = P.m, P.g, P.l
    r1, r2, q = R[:, 0], R[:, 1], -R[:, 2]
    q_dot = -R @ cross(Om, E3)
    y, y_dot = p + l * q, v + l * q_dot
    e_x, e_v = y - yd[0], y_dot - yd[1]
    f_d = (m * yd[2] - m * g * E3, m * yd[3], m * yd[4])

    def f_hat(e_x, e_v):
        """f^ as a jet from the jets of e_x and e_v (eq. 24-26)."""
        comps = []
        for i in range(3):
            ex, ev = tuple(u[i] for u in e_x), tuple(u[i] for u in e_v)
            s = tuple(P.k2 * m * b + P.k1 * a for a, b in zip(ex, ev))
            sig1 = j_apply(lambda x: saturation(x, P.a1, P.b1), s)
            z = tuple(P.k1 / P.k2 * b + c for b, c in zip(ev, sig1))
            comps.append(tuple(-u for u in j_apply(lambda x: saturation(x, P.a2, P.b2), z)))
        return tuple(np.array([c[k] for c in comps]) + f_d[k] for k in range(len(e_x)))

    H = lambda x: smooth_clip(x, P.T_min, P.T_max, P.w_H)  # noqa: E731
    # value: f^, T, then y'' -> f^' -> T' -> y''' -> f^''
    fh0 = f_hat((e_x,), (e_v,))[0]
    T = H(fh0 @ q)[0]
    e_a = flat_acceleration(P, R, Om, T) - yd[2]
    fh1 = f_hat((e_x, e_v), (e_v, e_a))
    T1 = j_apply(H, j_dot((fh1[0], fh1[1]), (q, q_dot)))[1]
    e_j = (T1 * q + T * q_dot) / m - yd[3]
    fh = f_hat((e_x, e_v, e_a), (e_v, e_a, e_j))
    qd = j_unit(fh)

    # reduced attitude, first-order jets (q, r1, r2 move with R' = R hat(Omega))
    qj = (q, q_dot)
    r1j, r2j = (r1, R @ cross(Om, [1.0, 0.0, 0.0])), (r2, R @ cross(Om, [0.0, 1.0, 0.0]))
    qd1 = qd[:2]
    c = j_dot(qj, qd1)
    psi = 2.0 - math.sqrt(2.0) * math.sqrt(1.0 + c[0])
    e_q = j_scale(j_pow(tuple(2.0 * (1.0 + c[0]) if k == 0 else 2.0 * c[k] for k in range(2)), -0.5),
                  j_cross(qj, j_cross(qj, qd1)))
    transported = j_cross(j_cross(qd1, qd[1:]), qj)  # T(q, q_d) q_d' = (q_d x q_d') x q
    w = tuple(a - P.kq * b for a, b in zip(transported, e_q))
    om_d = (j_dot(r2j, w), tuple(-x for x in j_dot(r1j, w)))
    e_om = np.array([Om[0] - om_d[0][0], Om[1] - om_d[1][0]])
    n = np.linalg.norm(e_om)
    u_delta = e_om / n if n > P.tol else e_om / P.tol
    wn = np.linalg.norm(Om)
    grad = np.array([e_q[0] @ r2, -(e_q[0] @ r1)])
    U = -P.alpha * grad - P.kOmega * e_om + np.array([om_d[0][1], om_d[1][1]]) - u_delta * (wn + wn * wn) * P.Delta
    tau = -(P.k3 + P.k4 * (U @ U + P.Delta)) * Om[2]
    f = np.array([P.J1 / P.r * U[1], -P.J1 / P.r * U[0], -(T + P.J1 / P.r * (Om[0] ** 2 + Om[1] ** 2))])
    x_d = yd[0] - l * f_d[0] / np.linalg.norm(f_d[0])
    return f, tau, {"psi": psi, "T": T, "e_y": float(np.linalg.norm(e_x)), "e_p": float(np.linalg.norm(p - x_d)),
                    "q_d": qd[0]}


# ---------------------------------------------------------------------------------------------
# the plant's thrust limits and equations


def limited(P: Params, f):
    """Euclidean projection onto the cone of half angle delta_max about -e3 cut by the ball f_max."""
    n = np.linalg.norm(f)
    delta = math.atan2(math.hypot(f[0], f[1]), -f[2])
    out = f.copy()
    if n > 0.0 and delta > P.delta_max:
        ex = delta - P.delta_max
        if ex >= math.pi / 2:
            out = np.zeros(3)
        else:
            lat = math.hypot(f[0], f[1])
            L = n * math.cos(ex)
            out = L * np.array([math.sin(P.delta_max) * f[0] / lat, math.sin(P.delta_max) * f[1] / lat,
                                -math.cos(P.delta_max)])
    if np.linalg.norm(out) > P.f_max:
        out *= P.f_max / np.linalg.norm(out)
    return out


def plant_rhs(_t, x, P: Params, f, tau):
    """Eq. (1) with the applied thrust f and the axial torque tau held (plain floats: numpy's per-call
    cost on 3-vectors would dominate)."""
    _, _, _, v0, v1, v2, r00, r01, r02, r10, r11, r12, r20, r21, r22, w0, w1, w2 = x.tolist()
    f0, f1, f2 = f
    a = 1.0 / P.m
    J1, J2 = P.J1, P.J2
    return np.array((
        v0, v1, v2,
        a * (r00 * f0 + r01 * f1 + r02 * f2),
        a * (r10 * f0 + r11 * f1 + r12 * f2),
        P.g + a * (r20 * f0 + r21 * f1 + r22 * f2),
        # R hat(W): row i = (r_i1 w2 - r_i2 w1, r_i2 w0 - r_i0 w2, r_i0 w1 - r_i1 w0)
        r01 * w2 - r02 * w1, r02 * w0 - r00 * w2, r00 * w1 - r01 * w0,
        r11 * w2 - r12 * w1, r12 * w0 - r10 * w2, r10 * w1 - r11 * w0,
        r21 * w2 - r22 * w1, r22 * w0 - r20 * w2, r20 * w1 - r21 * w0,
        # J Omega' = J Omega x Omega + r (-f2, f1, 0) + tau e3, J = diag(J1, J1, J2)
        ((J1 * w1 * w2 - J2 * w2 * w1) - P.r * f1) / J1,
        ((J2 * w2 * w0 - J1 * w0 * w2) + P.r * f0) / J1,
        ((J1 * w0 * w1 - J1 * w1 * w0) + tau) / J2))


def aggressive_initial_state(eight: Eight = Eight()) -> np.ndarray:
    """The scenario: at rest, level (R = I), at the figure's centre (plant p0 = center)."""
    return np.concatenate((eight.center, np.zeros(3), np.eye(3).ravel(), np.zeros(3)))


def simulate(t_end: float, h: float = 1e-3, P: Params = Params(), eight: Eight = Eight(), x0=None,
             rtol: float = 1e-10, atol: float = 1e-12) -> dict[str, np.ndarray]:
    """The sampled loop at communication step h; one row per communication point t_k = k h."""
    n = int(round(t_end / h))
    x = aggressive_initial_state(eight) if x0 is None else np.array(x0, float)
    solver = ode(plant_rhs).set_integrator("dop853", rtol=rtol, atol=atol, nsteps=100000)
    keys = ("t", "p", "v", "R", "omega", "f", "f_applied", "tau", "psi", "T", "e_y", "e_p")
    out = {k: [] for k in keys}
    for k in range(n + 1):
        t = k * h
        R = x[6:15].reshape(3, 3)
        pd = eight.derivatives(t)
        yd = [pd[0] - P.l * E3] + pd[1:]
        f, tau, d = control(P, x[0:3], x[3:6], R, x[15:18], yd)
        fa = limited(P, f)
        for key, val in (("t", t), ("p", x[0:3].copy()), ("v", x[3:6].copy()), ("R", R.copy()),
                         ("omega", x[15:18].copy()), ("f", f), ("f_applied", fa), ("tau", tau),
                         ("psi", d["psi"]), ("T", d["T"]), ("e_y", d["e_y"]), ("e_p", d["e_p"])):
            out[key].append(val)
        if k == n:
            break
        solver.set_initial_value(x, t).set_f_params(P, fa, tau)
        x = solver.integrate(t + h)
        if not solver.successful():
            raise RuntimeError(f"integration failed at t = {t}")
    return {k: np.array(v) for k, v in out.items()}


def misread(**kw) -> Params:
    """The defaults with some parameters changed (for the misread-parameter checks)."""
    return replace(Params(), **kw)


if __name__ == "__main__":
    import time

    t0 = time.time()
    s = simulate(Eight().t_end + 1.5)
    print(f"{len(s['t'])} rows in {time.time() - t0:.1f} s; max e_y {s['e_y'].max() * 1e3:.4f} mm, "
          f"max e_p {s['e_p'].max() * 1e3:.4f} mm, max |f| {np.linalg.norm(s['f'], axis=1).max():.3f} N")
