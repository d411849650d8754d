"""Seed 003 sec. 4.1's leader-follower formation of underactuated AUVs, re-written from the seed and the
FMUs' documentation alone (numpy + scipy, no project code, no FMU).

Seed 003 (/work/shared/seeds/003_*.txt, sec. 4.1 "Leader-follower formation"):

* plant:  M nu' + C(nu) nu + D nu = tau + w, nu = [u, v, r], tau = [tau1, 0, tau2], diagonal M and D:
          m11 u' = m22 v r - d11 u + tau1 + w1,  m22 v' = -m11 u r - d22 v + w2,
          m33 r' = (m11 - m22) u v - d33 r + tau2 + w3;   x' = u cos psi - v sin psi, y' = u sin psi + v cos psi
* reference: eta_r = eta_m + R(psi_m) l, l = [d cos theta, d sin theta], v_r = [u_m - d_y r_m, v_m + d_x r_m],
          U_r = |v_r|, course psi_w = psi_m + atan2(v_r2, v_r1) (eta_r' = R(psi_m) v_r);
* line of sight: rho = |p_r - p_f|, alpha = atan2(y_r - y_f, x_r - x_f) - psi_f, chi = alpha + psi_f - psi_w
          (the seed's x_f - x_r = -rho cos(psi_f + alpha));
* kinematic control: alpha_r = sin(alpha) u/rho - cos(alpha) v/rho - U_r sin(chi)/rho + k4 alpha,
          alpha_u = k5 (rho - delta) + U_r cos chi;
* adaptive control: z1 = u - alpha_u, z2 = r - alpha_r,
          tau = -diag(k6, k7) z + cross terms + W_hat^T S(Z),  W_hat_i' = -Gamma_i (S(Z) z_i + sigma_i W_hat_i).

Where the FMU's documentation (fmu-controller/leader_follower, doc.rs) departs from the seed, the FMU is
followed and the departure is stated:

* the sign of k5: the seed prints u_f = -k5 (rho - delta) + U cos chi, which with the seed's own rho' gives
  rho_bar' = +k5 rho_bar at alpha = 0 (unstable); its cascaded form rho_bar' = -k5 rho_bar + g alpha needs +k5;
* the cross terms: the seed's adaptive law carries [-sin(alpha)/rho, alpha]^T (its V2' has
  + z1 sin(alpha) alpha / rho); the FMU uses [rho_bar cos(alpha) - alpha sin(alpha)/rho, alpha], the rho_bar
  cos(alpha) term coming from u = z1 + alpha_u in rho' (checked here: with it, V2' has no z1 rho_bar cross
  term). Transcribed as documented;
* what the seed leaves open: the network. S(Z) = [1, exp(-|Z/range - c_j|^2 / width^2)] with the centres c_j
  on the regular grid {-1, 0, 1}^5 (nn_levels = 3), width 1, Z = [u, v, r, alpha_u', alpha_r'] normalised by
  nn_range = [1, 0.5, 0.5, 0.5, 0.5]; alpha_u', alpha_r' are dirty derivatives (alpha - zeta)/T_f with
  zeta' = (alpha - zeta)/T_f, T_f = 0.2 s, discretised exactly over a step (zeta += (alpha - zeta)(1 - e^-h/T_f)),
  zeta(0) = alpha(0); rho is bounded below by rho_min = 0.05 m in the divisions; W_hat(0) = 0; W_hat is
  integrated by explicit Euler over each step.

Sampled loop (master/README.md "One step", Gauss-Seidel; master/src/graph.rs: the order follows the
feed-through edges, plant -> controller, so every plant, the leaders included, steps before the controllers
that read it): at t_k every controller's tau_k is computed from the plants at t_k, W_k and zeta_k; every plant
integrates [t_k, t_k + h] with its tau_k held (scipy's DOP853, rtol 1e-11, atol 1e-12, all five vehicles as
one system, restarted at each communication point); then every controller advances W and zeta from its
inputs at t_k + h (the plants' new outputs) with W_k, zeta_k: W_{k+1} = W_k - h Gamma (S z + sigma W_k),
zeta_{k+1} = zeta_k + (alpha(t_{k+1}) - zeta_k) a.

The scenario (scripts/scenarios/auv_formation.py): the leader, nominal data (m11, m22, m33 = 1.412, 1.982,
0.354; d11, d22, d33 = 3.436, 12.99, 0.864), starts at the origin heading north at 0.5 m/s with tau1 = 1.72 N,
tau2 = 0.02 N m held; followers f1 (of lead, theta = pi), f2 (of f1, theta = pi), f3 (of lead, 3 pi/4), f4 (of
lead, -3 pi/4), data 1.25 x nominal, disturbances w = [0.15 (-1)^k, 0.1, 0.02 (-1)^k]; d = 3 m, delta = 1 m,
k4, k5, k6, k7 = 1, 0.5, 5, 2, Gamma = 5 (0: NN off), sigma = 0.01.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.integrate import ode

NOMINAL = (1.412, 1.982, 0.354, 3.436, 12.99, 0.864)  # m11, m22, m33, d11, d22, d33
MISMATCH = 1.25
NAMES = ("lead", "f1", "f2", "f3", "f4")


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


@dataclass(frozen=True)
class Gains:
    d: float = 3.0
    delta: float = 1.0
    k4: float = 1.0
    k5: float = 0.5
    k6: float = 5.0
    k7: float = 2.0
    gamma: float = 5.0
    sigma: float = 0.01
    width: float = 1.0
    t_filter: float = 0.2
    rho_min: float = 0.05
    levels: int = 3
    nn_range: tuple = (1.0, 0.5, 0.5, 0.5, 0.5)


@dataclass(frozen=True)
class Scenario:
    # follower: (its leader, theta, start north, east, heading); all start at u = 0.5 m/s
    followers: tuple = (("f1", "lead", math.pi, -5.0, 1.0, 0.2), ("f2", "f1", math.pi, -10.0, -1.0, -0.1),
                        ("f3", "lead", 0.75 * math.pi, -3.0, 4.0, 0.0), ("f4", "lead", -0.75 * math.pi, -4.0, -4.0, 0.3))
    lead_tau: tuple = (1.72, 0.02)
    u0: float = 0.5


def plant_rhs(x, data, force):
    """x = [x, y, psi, u, v, r]; data = (m11, m22, m33, d11, d22, d33); force = [X, Y, N] (control + w)."""
    _, _, psi, u, v, r = x
    m11, m22, m33, d11, d22, d33 = data
    c, s = math.cos(psi), math.sin(psi)
    return [u * c - v * s, u * s + v * c, r,
            (m22 * v * r - d11 * u + force[0]) / m11,
            (-m11 * u * r - d22 * v + force[1]) / m22,
            ((m11 - m22) * u * v - d33 * r + force[2]) / m33]


class Network:
    """S(Z): a constant node and Gaussian nodes on the grid {c}^5 of the normalised input."""

    def __init__(self, k: Gains):
        g = [0.0] if k.levels == 1 else list(np.linspace(-1.0, 1.0, k.levels))
        self.c = np.array(list(itertools.product(g, repeat=5)))
        self.range = np.array(k.nn_range)
        self.w2 = k.width**2

    def __len__(self):
        return len(self.c) + 1

    def __call__(self, z):
        e = np.asarray(z) / self.range - self.c
        return np.concatenate(([1.0], np.exp(-np.einsum("ij,ij->i", e, e) / self.w2)))


def kinematics(k: Gains, theta: float, f, m):
    """rho, alpha, chi, alpha_u, alpha_r of follower state f = [x, y, psi, u, v, r] behind leader state m."""
    dx, dy = k.d * math.cos(theta), k.d * math.sin(theta)
    c, s = math.cos(m[2]), math.sin(m[2])
    pr = (m[0] + c * dx - s * dy, m[1] + s * dx + c * dy)
    vr = (m[3] - dy * m[5], m[4] + dx * m[5])
    U = math.hypot(*vr)
    course = m[2] + math.atan2(vr[1], vr[0])
    ex, ey = pr[0] - f[0], pr[1] - f[1]
    rho = math.hypot(ex, ey)
    los = math.atan2(ey, ex)
    alpha = wrap(los - f[2])
    chi = wrap(los - course)
    rd = max(rho, k.rho_min)
    alpha_u = k.k5 * (rho - k.delta) + U * math.cos(chi)
    alpha_r = math.sin(alpha) * f[3] / rd - math.cos(alpha) * f[4] / rd - U * math.sin(chi) / rd + k.k4 * alpha
    return rho, alpha, chi, alpha_u, alpha_r


@dataclass
class Controller:
    k: Gains
    theta: float
    net: Network
    W: np.ndarray = field(default=None)
    zeta: np.ndarray = field(default=None)

    def evaluate(self, f, m):
        k = self.k
        rho, alpha, chi, a_u, a_r = kinematics(k, self.theta, f, m)
        z = np.array([f[3] - a_u, f[5] - a_r])
        da = (np.array([a_u, a_r]) - self.zeta) / k.t_filter
        S = self.net([f[3], f[4], f[5], da[0], da[1]])
        cross = ((rho - k.delta) * math.cos(alpha) - alpha * math.sin(alpha) / max(rho, k.rho_min), alpha)
        tau = np.array([-k.k6 * z[0] + cross[0] + self.W[0] @ S, -k.k7 * z[1] + cross[1] + self.W[1] @ S])
        return dict(rho=rho, alpha=alpha, chi=chi, alpha_u=a_u, alpha_r=a_r, z=z, S=S, tau=tau)

    def advance(self, f, m, h):
        k = self.k
        ev = self.evaluate(f, m)
        self.W = self.W - h * k.gamma * (np.outer(ev["z"], ev["S"]) + k.sigma * self.W)
        a = 1.0 - math.exp(-h / k.t_filter)
        self.zeta = self.zeta + (np.array([ev["alpha_u"], ev["alpha_r"]]) - self.zeta) * a


def simulate(t_end: float = 150.0, h: float = 0.05, k: Gains = Gains(), sc: Scenario = Scenario(),
             rtol: float = 1e-11, atol: float = 1e-12) -> dict[str, np.ndarray]:
    """The closed loop; per vehicle its state [x, y, psi, u, v, r] and per follower rho, alpha, tau, |W|."""
    nominal = NOMINAL
    heavy = tuple(v * MISMATCH for v in NOMINAL)
    data = [nominal] + [heavy] * len(sc.followers)
    dist = [(0.0, 0.0, 0.0)] + [(0.15 * (-1) ** i, 0.1, 0.02 * (-1) ** i) for i in range(len(sc.followers))]
    idx = {n: i for i, n in enumerate(NAMES)}
    X = np.zeros((len(NAMES), 6))
    X[0, 3] = sc.u0
    for i, (_, _, _, x0, y0, psi0) in enumerate(sc.followers, start=1):
        X[i] = (x0, y0, psi0, sc.u0, 0.0, 0.0)
    net = Network(k)
    ctrls = []
    for (_, lead, theta, *_) in sc.followers:
        c = Controller(k, theta, net, W=np.zeros((2, len(net))), zeta=np.zeros(2))
        ctrls.append((c, idx[lead]))
    for i, (c, lead) in enumerate(ctrls, start=1):  # the filters start at the virtual controls
        _, _, _, a_u, a_r = kinematics(k, c.theta, X[i], X[lead])
        c.zeta = np.array([a_u, a_r])

    def rhs(_, y, forces):
        y = y.reshape(-1, 6)
        return np.array([plant_rhs(y[i], data[i], forces[i]) for i in range(len(y))]).ravel()

    solver = ode(rhs).set_integrator("dop853", rtol=rtol, atol=atol, nsteps=100000)
    N = int(round(t_end / h))
    out = {"t": [], "x": [], "rho": [], "alpha": [], "rho_bar": [], "tau": [], "z": [], "W_norm": [], "alpha_u": [],
           "alpha_r": [], "chi": []}
    for step in range(N + 1):
        evs = [c.evaluate(X[i], X[lead]) for i, (c, lead) in enumerate(ctrls, start=1)]
        out["t"].append(step * h)
        out["x"].append(X.copy())
        for key in ("rho", "alpha", "alpha_u", "alpha_r", "chi"):
            out[key].append([e[key] for e in evs])
        out["rho_bar"].append([e["rho"] - k.delta for e in evs])
        out["tau"].append([e["tau"] for e in evs])
        out["z"].append([e["z"] for e in evs])
        out["W_norm"].append([float(np.linalg.norm(c.W)) for c, _ in ctrls])
        if step == N:
            break
        forces = [(sc.lead_tau[0], 0.0, sc.lead_tau[1])]
        forces += [(e["tau"][0] + w[0], w[1], e["tau"][1] + w[2]) for e, w in zip(evs, dist[1:])]
        solver.set_initial_value(X.ravel(), 0.0).set_f_params(forces)
        y = solver.integrate(h)
        if not solver.successful():
            raise RuntimeError(f"integration failed at t = {step * h}")
        X = y.reshape(-1, 6)
        for i, (c, lead) in enumerate(ctrls, start=1):
            c.advance(X[i], X[lead], h)
    return {key: np.array(v) for key, v in out.items()}


def misread(**kw) -> Gains:
    return replace(Gains(), **kw)


if __name__ == "__main__":
    import sys
    import time

    t0 = time.time()
    s = simulate(float(sys.argv[1]) if len(sys.argv) > 1 else 150.0)
    late = s["t"] >= 100.0
    print(f"{len(s['t'])} rows in {time.time() - t0:.1f} s; error set",
          np.max(np.hypot(s["rho_bar"][late], s["alpha"][late]), axis=0))
