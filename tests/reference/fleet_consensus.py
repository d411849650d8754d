"""Seed 003 sec. 4.2's consensus formation of five underactuated AUVs on a ring, re-written from the seed,
the consensus FMU's documented equations and the scenario generator alone (numpy + scipy, no project code, no
FMU; the auv3 plant is the one of tests/reference/leader_follower.py, imported).

Sources: fmu-controller/consensus/src/law.rs (top doc comment) and doc.rs (the FMU's documentation),
scripts/scenarios/fleet.py (the scenarios), master/README.md ("One step", "Communication links").

* plant (seed 003 sec. 4.2, = sec. 4.1's equations with diagonal M, D): M nu' + S M nu r + D nu =
  [tau_u, 0] + R^T b, m33 r' + (m22 - m11) u v + d33 r = tau_r + w3; the nominal data set, b = 0, w3 = 0,
  no current (the scenarios set none): leader_follower.plant_rhs with force [tau_u, 0, tau_r];
* formation reference (line due north through the origin): eta_id(w) = [w, 0] + l, eta_id^w = [1, 0],
  eta_id^ww = 0, psi_d = 0; l = [0, 4 (i - 3)] (line abreast, 4 m apart);
* backstepping: e = R^T (eta - eta_id), z1 = nu - v_r R^T eta^w + k_e M^-1 e, mu = z1 - delta,
  gamma = -S M delta + v_r (M S - S M) R^T eta^w, h2 = -D nu - v_r^2 M R^T eta^ww + k_e (nu - v_r R^T eta^w),
  [[1, gamma1], [0, gamma2]] [tau_u, r_d] = -M^-1 e - h2 - R^T b_hat - k_mu mu (|gamma2| >= gamma2_min,
  |r_d| <= r_max), z2 = r - r_d, tau_r = (m22 - m11) u v + d33 r - w3_hat + m33 r_d' - k_z2 z2 - gamma^T M mu;
  r_d' the dirty derivative (r_d - zeta) / t_filter, zeta advanced exactly over a step
  (zeta += (r_d - zeta)(1 - e^{-h/t_filter})), zeta(0) = r_d(0);
* adaptation (explicit Euler over the step, then the projections |b_hat| <= b_max, |w3_hat| <= w3_max):
  b_hat' = Lambda^-1 R M mu, w3_hat' = z2 / sigma;
* path-speed filter: v_r += (w_i' - v_r)(1 - e^{-h/t_speed}), v_r(0) = 0;
* sign consensus (law 0), sampled: w_i(t + h) = w_i + h w_i'; the rate held over the next step is
  -alpha s - beta sgn(s), s = sum_j a_ij ok_ij (w_i - (w_j + h w_j')) + a0 ok_0 (w_i - (w_0 + h w_0')),
  w_j, w_j' the values received (in slot order, the leader last); sign_eps = 0 (the discontinuous law); at
  initialization the rate from w(0) without extrapolation;
* defaults (consensus.fmu): k_e = 2, k_mu = 2, k_z2 = 1, Lambda = 1, sigma = 1, delta = 0, t_filter = 0.2,
  t_speed = 1, gamma2_min = 0.02, r_max = 0.6, b_max = 5, w3_max = 2, alpha = 1; the scenario: beta = 1,
  a_ij = 1 on the ring (slots as scripts/fleet orders the edges, see SLOTS), a0 = 1 for vehicle 1 only; starts: p0 = [-(2 + 2 ((i - 1) mod 3)), 4 (i - 3) - 1], heading 0, at
  rest; w_i(0) = -((i - 1) mod 4); the virtual leader is the path FMU at U_p = 0.5 (RK4 of the constant rate in
  substeps of h_max = 10 ms, reproduced as it adds).

Sampled loop, Gauss-Seidel in tern's order (`tern validate`: leader, auv1, ctrl1, ..., auv5, ctrl5;
master/README.md): at t_k every controller's tau_k comes from x_k and the plants at t_k; the plants integrate
[t_k, t_k + h] with tau_k held (DOP853, rtol 1e-11, atol 1e-12); then ctrl1 .. ctrl5 step in order, each from
its plant at t_k + h (already stepped) and its own state x_k. Linked inputs (every varpi, and in the switching
scenario also every varpi_dot, whose links carry the switch schedule) hold the value of the communication
point t_k; plain wires are refreshed before the receiver's step: in auv-fleet-consensus the neighbour rates
nbr_varpi_dot are plain wires, so a controller that steps after its neighbour j reads j's NEW rate
(w_j'(t_k + h)) next to the OLD w_j(t_k) (ctrl2 from ctrl1, ctrl5 from ctrl1 and ctrl4, ...). `algorithm =
"jacobi"` is the alternative the former tests used: every controller steps from the exchange at t_k (the plants
at t_k too).

Switching (auv-fleet-switching, scripts/fleet --switch-every 10): the undirected ring pairs in order of
appearance (1-2, 2-3, 3-4, 4-5, 1-5); in window k = floor(t / 10) >= 1 pair (k - 1) mod 5 is down (both
directions, value and rate links), status ok = 0 at the communication points of the window; the leader link is
always on. A link that is off delivers nothing: the receiver holds the last delivered value.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
import sys

import numpy as np
from scipy.integrate import ode

sys.path.insert(0, str(Path(__file__).resolve().parent))
from leader_follower import NOMINAL, plant_rhs  # noqa: E402

N = 5
H = 0.1
T_END = 120.0
V_LEADER = 0.5
H_MAX = 0.01
# scripts/fleet's ring: edges i -> i + 1, i + 1 -> i for i = 1..5 (5 + 1 = 1); the undirected pairs in order of
# appearance; the slots of a receiver in edge order (`tern validate` lists them: ctrl1 <- ctrl2, ctrl5; ctrl2 <-
# ctrl1, ctrl3; ...; ctrl5 <- ctrl4, ctrl1).
PAIRS = [(1, 2), (2, 3), (3, 4), (4, 5), (1, 5)]
SLOTS = {i: ([2, N] if i == 1 else [i - 1, i % N + 1]) for i in range(1, N + 1)}


@dataclass(frozen=True)
class Gains:
    k_e: float = 2.0
    k_mu: float = 2.0
    k_z2: float = 1.0
    lam: float = 1.0
    sigma: float = 1.0
    delta: tuple = (0.0, 0.0)
    t_filter: float = 0.2
    t_speed: float = 1.0
    gamma2_min: float = 0.02
    r_max: float = 0.6
    b_max: float = 5.0
    w3_max: float = 2.0
    alpha: float = 1.0
    beta: float = 1.0
    # the controller's model (the nominal auv3 set)
    m: tuple = NOMINAL[:3]
    d: tuple = NOMINAL[3:]


def misread(**kw) -> Gains:
    return replace(Gains(), **kw)


def sgn(s: float) -> float:
    return 1.0 if s > 0.0 else (-1.0 if s < 0.0 else 0.0)


def rot(psi):
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s], [s, c]])


S_MAT = np.array([[0.0, -1.0], [1.0, 0.0]])


def tracking(g: Gains, x, l, varpi, v_r, b_hat):
    """e, mu, gamma, tau_u, r_d for plant state x = [x, y, psi, u, v, r] on the northward line."""
    M = np.diag(g.m[:2])
    Minv = np.diag([1.0 / g.m[0], 1.0 / g.m[1]])
    D = np.diag(g.d[:2])
    rt = rot(x[2]).T
    nu = np.array([x[3], x[4]])
    eta_id = np.array([varpi + l[0], l[1]])
    eta_w = np.array([1.0, 0.0])
    eta_ww = np.zeros(2)
    e = rt @ (np.array([x[0], x[1]]) - eta_id)
    w = rt @ eta_w
    delta = np.array(g.delta)
    mu = nu - w * v_r + Minv @ e * g.k_e - delta
    gamma = -(S_MAT @ M @ delta) + (M @ S_MAT - S_MAT @ M) @ w * v_r
    h2 = -(D @ nu) - M @ (rt @ eta_ww) * v_r**2 + (nu - w * v_r) * g.k_e
    rhs = -(Minv @ e) - h2 - rt @ b_hat - mu * g.k_mu
    g2 = gamma[1] if abs(gamma[1]) >= g.gamma2_min else math.copysign(g.gamma2_min, gamma[1] if gamma[1] != 0 else 1.0)
    r_d = min(max(rhs[1] / g2, -g.r_max), g.r_max)
    tau_u = rhs[0] - gamma[0] * r_d
    return e, mu, gamma, tau_u, r_d


def control(g: Gains, x, l, c):
    """(tau_u, tau_r, e, mu, z2, r_d) of controller state c at plant state x."""
    e, mu, gamma, tau_u, r_d = tracking(g, x, l, c["varpi"], c["v_r"], c["b_hat"])
    u, v, r = x[3], x[4], x[5]
    z2 = r - r_d
    r_d_dot = (r_d - c["zeta"]) / g.t_filter
    mmu = np.array([g.m[0] * mu[0], g.m[1] * mu[1]])
    tau_r = (g.m[1] - g.m[0]) * u * v + g.d[2] * r - c["w3_hat"] + g.m[2] * r_d_dot - g.k_z2 * z2 - gamma @ mmu
    return tau_u, tau_r, e, mu, z2, r_d


def consensus(g: Gains, w_i, nbrs, h):
    """Sign law: nbrs = [(a, w_j, w_j')], slots first, the leader last."""
    s = 0.0
    for a, w, wd in nbrs:
        s += a * (w_i - (w + h * wd))
    return -g.alpha * s - g.beta * sgn(s)


def leader_step(w: float, h: float = H) -> float:
    n = max(1, math.ceil(h / H_MAX - 1e-9))
    hs = h / n
    for _ in range(n):
        w = w + hs / 6.0 * (V_LEADER + 2.0 * V_LEADER + 2.0 * V_LEADER + V_LEADER)
    return w


def pair_down(pair: tuple, t: float, every: float | None) -> bool:
    if every is None:
        return False
    k = int(round(t / H)) // int(round(every / H))
    return k >= 1 and (k - 1) % len(PAIRS) == PAIRS.index(tuple(sorted(pair)))


def simulate(t_end: float = T_END, g: Gains = Gains(), switch_every: float | None = None,
             linked_rates: bool | None = None, algorithm: str = "gauss-seidel",
             rtol: float = 1e-11, atol: float = 1e-12) -> dict[str, np.ndarray]:
    """The closed loop; per vehicle its plant state, varpi, varpi', e, |e|, b_hat, w3_hat, tau.

    linked_rates: whether the varpi_dot connections are links (held at the communication point in
    Gauss-Seidel); default: only with a switch schedule, as scripts/fleet writes them."""
    if linked_rates is None:
        linked_rates = switch_every is not None
    ls = [(0.0, 4.0 * (i - 3)) for i in range(1, N + 1)]
    X = np.zeros((N, 6))
    for i in range(1, N + 1):
        X[i - 1, :3] = (-(2.0 + 2.0 * ((i - 1) % 3)), 4.0 * (i - 3) - 1.0, 0.0)
    w0 = 0.0
    ctl = [dict(varpi=-float((i - 1) % 4), rate=0.0, v_r=0.0, b_hat=np.zeros(2), w3_hat=0.0, zeta=0.0)
           for i in range(1, N + 1)]
    # Delivered values (hold when a link is off): recv[i][k] = (w, w') of slot k.
    held = {i: [[0.0, 0.0], [0.0, 0.0]] for i in range(1, N + 1)}

    def ok(i, j, t):
        return 0.0 if pair_down((i, j), t, switch_every) else 1.0

    def receive(t):
        for i in range(1, N + 1):
            for k, j in enumerate(SLOTS[i]):
                if ok(i, j, t):
                    held[i][k] = [ctl[j - 1]["varpi"], ctl[j - 1]["rate"]]
    receive(0.0)
    for i in range(1, N + 1):
        c = ctl[i - 1]
        nb = [(ok(i, j, 0.0), held[i][k][0], held[i][k][1]) for k, j in enumerate(SLOTS[i])]
        if i == 1:
            nb.append((1.0, w0, V_LEADER))
        c["rate"] = consensus(g, c["varpi"], nb, 0.0)
    receive(0.0)
    for i in range(1, N + 1):
        ctl[i - 1]["zeta"] = control(g, X[i - 1], ls[i - 1], ctl[i - 1])[5]

    def rhs(_, y, forces):
        y = y.reshape(-1, 6)
        return np.array([plant_rhs(y[i], NOMINAL, forces[i]) for i in range(len(y))]).ravel()

    solver = ode(rhs).set_integrator("dop853", rtol=rtol, atol=atol, nsteps=100000)
    steps = int(round(t_end / H))
    keys = ("x", "varpi", "rate", "e", "fe", "b_hat", "w3_hat", "tau", "v_world", "ok12")
    out = {k: [] for k in ("t",) + keys}
    a_u = 1.0 - math.exp(-H / g.t_filter)
    a_v = 1.0 - math.exp(-H / g.t_speed)
    for step in range(steps + 1):
        t = step * H
        evs = [control(g, X[i], ls[i], ctl[i]) for i in range(N)]
        out["t"].append(t)
        out["x"].append(X.copy())
        out["varpi"].append([c["varpi"] for c in ctl])
        out["rate"].append([c["rate"] for c in ctl])
        out["e"].append([ev[2] for ev in evs])
        out["fe"].append([float(np.linalg.norm(ev[2])) for ev in evs])
        out["b_hat"].append([c["b_hat"].copy() for c in ctl])
        out["w3_hat"].append([c["w3_hat"] for c in ctl])
        out["tau"].append([(ev[0], ev[1]) for ev in evs])
        out["v_world"].append([rot(x[2]) @ x[3:5] for x in X])
        out["ok12"].append(ok(1, 2, t))
        if step == steps:
            break
        forces = [(ev[0], 0.0, ev[1]) for ev in evs]
        solver.set_initial_value(X.ravel(), 0.0).set_f_params(forces)
        y = solver.integrate(H)
        if not solver.successful():
            raise RuntimeError(f"integration failed at t = {t}")
        X_new = y.reshape(-1, 6)
        w0_new = leader_step(w0)
        old = [dict(c) for c in ctl]
        for i in range(1, N + 1):
            c = ctl[i - 1]
            xi = X_new[i - 1] if algorithm == "gauss-seidel" else X[i - 1]
            ev = control(g, xi, ls[i - 1], old[i - 1])
            mu, z2, r_d = ev[3], ev[4], ev[5]
            mmu = np.array([g.m[0] * mu[0], g.m[1] * mu[1]])
            b_dot = rot(xi[2]) @ mmu / g.lam
            nb = []
            for k, j in enumerate(SLOTS[i]):
                w_j, wd_j = held[i][k]
                if algorithm == "gauss-seidel" and not linked_rates and j < i:
                    wd_j = ctl[j - 1]["rate"]  # a plain wire: j has stepped, its new rate
                nb.append((ok(i, j, t), w_j, wd_j))
            if i == 1:
                nb.append((1.0, w0, V_LEADER))
            varpi = old[i - 1]["varpi"] + H * old[i - 1]["rate"]
            b = old[i - 1]["b_hat"] + b_dot * H
            nb_ = float(np.linalg.norm(b))
            c.update(varpi=varpi, rate=consensus(g, varpi, nb, H),
                     v_r=old[i - 1]["v_r"] + (old[i - 1]["rate"] - old[i - 1]["v_r"]) * a_v,
                     b_hat=b * (g.b_max / nb_) if nb_ > g.b_max else b,
                     w3_hat=min(max(old[i - 1]["w3_hat"] + z2 / g.sigma * H, -g.w3_max), g.w3_max),
                     zeta=old[i - 1]["zeta"] + (r_d - old[i - 1]["zeta"]) * a_u)
        X, w0 = X_new, w0_new
        receive(t + H)
    res = {k: np.array(v) for k, v in out.items()}
    w, lead = 0.0, []
    for _ in range(steps + 1):
        lead.append(w)
        w = leader_step(w)
    res["leader"] = np.array(lead)
    return res


def bands(t, varpi, fe, rate, north):
    """Disagreement max (max_i - min_i varpi) after 20 s, max formation error after 60 s, per vehicle the mean
    path rate and mean northward speed over 60..120 s."""
    late, steady, fe_win = t >= 20.0 - 1e-9, (t >= 60.0 - 1e-9) & (t <= 120.0 + 1e-9), t >= 60.0 - 1e-9
    spread = varpi.max(1) - varpi.min(1)
    return dict(disagreement=float(spread[late].max()), formation_error=float(fe[fe_win].max()),
                rate=rate[steady].mean(0), north=north[steady].mean(0))


def reference_bands(s):
    return bands(s["t"], s["varpi"], s["fe"], s["rate"], s["v_world"][:, :, 0])


if __name__ == "__main__":
    import time

    t0 = time.time()
    s = simulate(float(sys.argv[1]) if len(sys.argv) > 1 else T_END)
    print(f"{len(s['t'])} rows in {time.time() - t0:.1f} s;", reference_bands(s))
