"""The depth_heading autopilot on the 6-DOF REMUS 100, re-written from the FMUs' documentation alone
(numpy + scipy, no project code, no FMU).

The law is not from a seed: the depth_heading FMU documents it as a successive-loop autopilot in the
style of Fossen (Handbook of Marine Craft Hydrodynamics and Motion Control, 2021) and remus100.py, and
that documentation (fmu-controller/depth_heading, doc.rs, "Equations", "Set-points") is what is
transcribed here:

    depth:   e_z = z - z_ref,  theta_c = sat(kp_z e_z + ki_z I_z, +-theta_max)
    pitch:   e_theta = theta_c - theta,  delta_s = sat(kp_theta e_theta + ki_theta I_theta - kd_theta q, +-delta_max)
    heading: e_psi = wrap(psi_ref - psi),  delta_r = sat(kp_psi e_psi + ki_psi I_psi - kd_psi r, +-delta_max)
    speed:   e_u = u_d - u,  n = sat(n_ff + kp_u e_u + ki_u I_u, [0, n_max])
    n_ff:    positive root of (1 - t) rho D^4 (kt_0 n^2 + (kt_max - kt_0)/J_max ((1 - w) u_d/D) n) = d_x(u_d) u_d

with conditional integration (an integrator frozen while its output is beyond a limit and its error
pushes further), integral zones |e_z| < z_band, |e_psi| < psi_band, and explicit Euler over each
communication step with the errors at its start.

The plant is the auv6 FMU's documented model (fmu-plant/auv6, doc.rs: seed 003 section 2 / Fossen eq.
10.1 with the REMUS 100 data listed there): a reference that reuses the plant equations as documented,
not an independent derivation of the REMUS 100 (its coefficients are data, not theory):

    p' = R(q) nu1,  q' = 1/2 q (x) [0, nu2]
    M nu' = tau - C_RB(nu) nu - C_A(nu) nu - D(nu) nu - g(q)            (no current in this scenario)
    torpedo actuation: shaft and fin lags with amplitude and rate limits, propeller thrust and roll
    moment, rudder and stern-plane lift and induced drag.

Every number is computed here from the documented data (mass of the spheroid, Huygens-Steiner, the
damping rules), not read from the FMU. The actuator lags are solved in closed form over each
communication step (the commands are held): the rate-limited ramp, then the exponential; the vehicle
is integrated by scipy's DOP853 (rtol 1e-10, atol 1e-12), restarted at every communication point and
at the instant a fin leaves its rate limit (the fin angle's derivative has a corner there).

Sampled loop (master/README.md, "One step"): at t_k the autopilot's commands are computed from the
plant's outputs at t_k and its integrators I_k; the plant integrates [t_k, t_k + h] with them held. The
integrators advance by h times the integrator rates that the law computes when the controller steps;
``integrator_inputs`` says from which plant outputs: "start" (t_k) or "end" (t_k + h, as a Gauss-Seidel
master that steps the plant first hands the controller the plant's new outputs).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import ode


def cross3(a, b) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def skew(a) -> np.ndarray:
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


# ---------------------------------------------------------------------------------------------
# the plant: auv6 documentation, "Default data: REMUS 100"


class Remus:
    rho, L, D, g = 1026.0, 1.6, 0.19, 9.81
    z_g = 0.02
    added = (0.83891, 29.43764, 29.43764, 0.0336, 3.42621, 3.42621)
    CD0, Cd_cross = 0.05596, 1.1
    # propeller (D = 0.14 m, K_T, K_Q linear in J, thrust deduction t, wake w)
    D_prop, kt_0, kt_max, kq_0, kq_max, J_max, t_prop, wake = 0.14, 0.4566, 0.1798, 0.0700, 0.0312, 0.6632, 0.1, 0.056
    # fins: one fin's area, lift slopes, position
    A_fin, CL_r, CL_s, x_fin = 0.00665, 0.5, 0.7, -0.8
    # actuators
    T_n, n_max = 1.0, 1525.0 * math.pi / 30.0
    T_delta, delta_max, delta_rate = 0.1, math.radians(15.0), math.radians(60.0)

    def __init__(self):
        a, b = self.L / 2, self.D / 2
        m = 4.0 / 3.0 * math.pi * self.rho * a * b * b
        self.m = m
        self.W = self.B = m * self.g
        self.r_g = np.array([0.0, 0.0, self.z_g])
        I_g = np.diag([0.4 * m * b * b, 0.2 * m * (a * a + b * b), 0.2 * m * (a * a + b * b)])
        S = skew(self.r_g)
        self.I_o = I_g - m * S @ S  # Huygens-Steiner
        M_rb = np.zeros((6, 6))
        M_rb[:3, :3] = m * np.eye(3)
        M_rb[:3, 3:] = -m * S
        M_rb[3:, :3] = m * S
        M_rb[3:, 3:] = self.I_o
        self.M_A = np.diag(self.added)
        self.M = M_rb + self.M_A
        self.M_inv = np.linalg.inv(self.M)
        self.M_inv_list, self.I_o_list = self.M_inv.tolist(), self.I_o.tolist()
        Mii = np.diag(self.M)
        w_roll = math.sqrt(self.W * self.z_g / Mii[3])
        w_pitch = math.sqrt(self.W * self.z_g / Mii[4])
        self.d_lin = np.array([Mii[0] / 20, Mii[1] / 20, Mii[2] / 20, 2 * 0.3 * w_roll * Mii[3],
                               2 * 0.8 * w_pitch * Mii[4], Mii[5] / 5])
        cross = 0.5 * self.rho * self.Cd_cross * self.D
        self.d_quad = np.array([0.5 * self.rho * 0.7 * self.L * self.D * self.CD0, cross * self.L, cross * self.L, 0.0,
                                cross * self.L**4 / 32, cross * self.L**4 / 32])
        self.decay = np.array([3.0, 3.0, 0.0, 0.0, 0.0, 3.0])
        self.d_lin, self.d_quad, self.decay = self.d_lin.tolist(), self.d_quad.tolist(), self.decay.tolist()
        self.r_g = tuple(self.r_g.tolist())

    def surge_drag(self, u: float) -> float:
        """d_x(u) u in straight, level flight."""
        return (self.d_lin[0] * math.exp(-self.decay[0] * abs(u)) + self.d_quad[0] * abs(u)) * u

    def propeller(self, n: float, u: float) -> tuple[float, float]:
        """(thrust T, torque Q) at shaft speed n [rad/s] and surge speed u through the water."""
        nr = n / (2 * math.pi)
        d = self.D_prop
        if nr > 0:
            jn = (1 - self.wake) * u / d  # J n
            T = self.rho * d**4 * (self.kt_0 * nr * nr + (self.kt_max - self.kt_0) / self.J_max * jn * nr)
            Q = self.rho * d**5 * (self.kq_0 * nr * nr + (self.kq_max - self.kq_0) / self.J_max * jn * nr)
        else:
            T = self.rho * d**4 * self.kt_0 * nr * abs(nr)
            Q = self.rho * d**5 * self.kq_0 * nr * abs(nr)
        return T, Q

    def actuation(self, n, delta_r, delta_s, nu) -> np.ndarray:
        u, v, w = nu[0], nu[1], nu[2]
        T, Q = self.propeller(n, u)
        kr = 0.5 * self.rho * (u * u + v * v) * 2 * self.A_fin * self.CL_r
        ks = 0.5 * self.rho * (u * u + w * w) * 2 * self.A_fin * self.CL_s
        X = (1 - self.t_prop) * T - (kr * delta_r**2 + ks * delta_s**2)
        Y, Z = -kr * delta_r, ks * delta_s
        # the fins' moment [x_fin, 0, 0] x [X_fin, Y, Z] = [0, -x_fin Z, x_fin Y]; the propeller's roll moment Q
        return (X, Y, Z, Q, -self.x_fin * Z, self.x_fin * Y)

    def nu_dot(self, nu, R, tau) -> list[float]:
        """M^-1 (tau - C_RB(nu) nu - C_A(nu) nu - D(nu) nu - g(q)), in plain floats (numpy's per-call cost
        on 3- and 6-vectors would dominate)."""
        u, v, w, p, q, r = nu
        m = self.m
        xg, yg, zg = self.r_g
        A = self.added
        # C_RB(nu) = [[m S(w), -m S(w) S(r_g)], [m S(r_g) S(w), -S(I_o w)]] applied to nu
        wv = cross3((p, q, r), (u, v, w))
        wrw = cross3((p, q, r), cross3((xg, yg, zg), (p, q, r)))
        rwv = cross3((xg, yg, zg), wv)
        Io = self.I_o_list
        Iw = tuple(Io[i][0] * p + Io[i][1] * q + Io[i][2] * r for i in range(3))
        Iww = cross3(Iw, (p, q, r))
        c_rb = [m * wv[i] - m * wrw[i] for i in range(3)] + [m * rwv[i] - Iww[i] for i in range(3)]
        # C_A(nu) = [[0, -S(a1)], [-S(a1), -S(a2)]], a = M_A nu, without the Munk entries
        a1 = (A[0] * u, A[1] * v, A[2] * w)
        a2 = (A[3] * p, A[4] * q, A[5] * r)

        def mskew(a):  # -S(a)
            return [[0.0, a[2], -a[1]], [-a[2], 0.0, a[0]], [a[1], -a[0], 0.0]]
        s1, s2 = mskew(a1), mskew(a2)
        C = [[0.0] * 6 for _ in range(6)]
        for i in range(3):
            for j in range(3):
                C[i][3 + j] = s1[i][j]
                C[3 + i][j] = s1[i][j]
                C[3 + i][3 + j] = s2[i][j]
        for i, j in ((4, 0), (4, 3), (5, 0), (5, 1)):  # the Munk entries and their partners (munk_moment false)
            C[i][j] = C[j][i] = 0.0
        c_a = [sum(C[i][j] * nu[j] for j in range(6)) for i in range(6)]
        U = math.sqrt(u * u + v * v + w * w)
        damp = [(self.d_lin[i] * math.exp(-self.decay[i] * U) + self.d_quad[i] * abs(nu[i])) * nu[i] for i in range(6)]
        # g = -[f_g + f_b; r_g x f_g + r_b x f_b], f_g = R^T [0, 0, W], f_b = -R^T [0, 0, B], r_b = 0
        k = (R[2][0], R[2][1], R[2][2])
        f_g = tuple(self.W * x for x in k)
        f_b = tuple(-self.B * x for x in k)
        mg = cross3((xg, yg, zg), f_g)
        g = [-(f_g[i] + f_b[i]) for i in range(3)] + [-mg[i] for i in range(3)]
        rhs = [tau[i] - c_rb[i] - c_a[i] - damp[i] - g[i] for i in range(6)]
        Mi = self.M_inv_list
        return [sum(Mi[i][j] * rhs[j] for j in range(6)) for i in range(6)]


def rotation(q) -> list[list[float]]:
    """world_from_body of the (normalised) quaternion, scalar first."""
    n = math.sqrt(q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    w, x, y, z = (c / n for c in q)
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def euler_zyx(R) -> tuple[float, float, float]:
    return (math.atan2(R[2][1], R[2][2]), -math.asin(max(-1.0, min(1.0, R[2][0]))), math.atan2(R[1][0], R[0][0]))


def lag(x0: float, c: float, T: float, rate: float, h: float):
    """Closed-form solution over [0, h] of x' = clamp((c - x)/T, +-rate) (c already clamped): the
    function x(s) and the corner time (None when the rate limit is not active at the start)."""
    gap = c - x0
    if abs(gap) <= rate * T:
        return (lambda s: c - gap * math.exp(-s / T)), None
    sgn = math.copysign(1.0, gap)
    t1 = (abs(gap) - rate * T) / rate

    def x(s):
        if s <= t1:
            return x0 + sgn * rate * s
        return c - sgn * rate * T * math.exp(-(s - t1) / T)
    return x, (t1 if t1 < h else None)


# ---------------------------------------------------------------------------------------------
# the autopilot: depth_heading documentation


@dataclass(frozen=True)
class Gains:
    u_d: float = 1.5
    kp_z: float = 0.2
    ki_z: float = 0.015
    z_band: float = 1.0
    psi_band: float = math.radians(10.0)
    theta_max: float = math.radians(15.0)
    kp_theta: float = 4.0
    ki_theta: float = 1.0
    kd_theta: float = 2.4
    kp_psi: float = 0.6
    ki_psi: float = 0.02
    kd_psi: float = 1.5
    kp_u: float = 30.0
    ki_u: float = 3.0
    delta_max: float = math.radians(15.0)
    n_max: float = 1525.0 * math.pi / 30.0


SCHEDULE = ((0.0, 10.0, 0.0), (80.0, 10.0, 90.0), (160.0, 5.0, 90.0))  # t [s], depth [m], heading [deg]


def setpoint(t: float, schedule=SCHEDULE) -> tuple[float, float]:
    depth, heading = 0.0, 0.0
    for te, d, hd in schedule:
        if te <= t:
            depth, heading = d, math.radians(hd)
    return depth, heading


def feed_forward(plant: Remus, u: float, n_max: float) -> float:
    """The shaft speed [rad/s] whose propeller force balances the surge drag at u."""
    d = plant.D_prop
    a = plant.kt_0
    b = (plant.kt_max - plant.kt_0) / plant.J_max * (1 - plant.wake) * u / d
    c = -plant.surge_drag(u) / ((1 - plant.t_prop) * plant.rho * d**4)
    return min(2 * math.pi * (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a), n_max)


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def autopilot(k: Gains, z_ref, psi_ref, meas, I, n_ff):
    """(theta_c, delta_s, delta_r, n) and the integrator rates."""
    z, theta, psi, u, q, r = meas

    def limited(v, lo, hi, e):
        return min(max(v, lo), hi), (0.0 if (v > hi and e > 0) or (v < lo and e < 0) else e)

    e_z = z - z_ref
    theta_c, di_z = limited(k.kp_z * e_z + k.ki_z * I[0], -k.theta_max, k.theta_max, e_z)
    e_t = theta_c - theta
    delta_s, di_t = limited(k.kp_theta * e_t + k.ki_theta * I[1] - k.kd_theta * q, -k.delta_max, k.delta_max, e_t)
    e_p = wrap(psi_ref - psi)
    delta_r, di_p = limited(k.kp_psi * e_p + k.ki_psi * I[2] - k.kd_psi * r, -k.delta_max, k.delta_max, e_p)
    e_u = k.u_d - u
    n, di_u = limited(n_ff + k.kp_u * e_u + k.ki_u * I[3], 0.0, k.n_max, e_u)
    if abs(e_z) >= k.z_band:
        di_z = 0.0
    if abs(e_p) >= k.psi_band:
        di_p = 0.0
    return (theta_c, delta_s, delta_r, n), np.array([di_z, di_t, di_p, di_u])


# ---------------------------------------------------------------------------------------------
# the closed loop


def advance(plant: Remus, solver, x, act, commands, h: float, t: float):
    """One communication step of the plant with its actuators: the shaft and the two fins follow
    their commands (clipped to their limits) through the closed-form lags of `lag`, and the
    vehicle is integrated by `solver` (DOP853 with right-hand side rhs(s, y, fn)) piece by piece
    between the corners of the fins' rate limit. Returns the new state and actuator positions."""
    fn, corners = [], []
    limits = ((plant.T_n, math.inf, plant.n_max), (plant.T_delta, plant.delta_rate, plant.delta_max),
              (plant.T_delta, plant.delta_rate, plant.delta_max))
    for x0, c, (T, rate, lim) in zip(act, commands, limits):
        f, corner = lag(x0, min(max(c, -lim), lim), T, rate, h)
        fn.append(f)
        if corner is not None and corner > 0.0:
            corners.append(corner)
    s0 = 0.0
    for s1 in sorted(corners) + [h]:
        solver.set_initial_value(x, s0).set_f_params(fn)
        x = solver.integrate(s1)
        if not solver.successful():
            raise RuntimeError(f"integration failed at t = {t + s0}")
        s0 = s1
    x[3:7] /= np.linalg.norm(x[3:7])
    return x, [f(h) for f in fn]


def simulate(t_end: float = 260.0, h: float = 0.02, k: Gains = Gains(), integrator_inputs: str = "end",
             rtol: float = 1e-10, atol: float = 1e-12) -> dict[str, np.ndarray]:
    plant = Remus()
    n_ff = feed_forward(plant, k.u_d, k.n_max)
    # the scenario: at the surface, level, heading north, u = 1.5 m/s, shaft at the trim speed of 1.5 m/s
    # (scripts/scenarios/auv_line.py: the same thrust-drag balance), fins at 0
    x = np.concatenate(([0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [1.5, 0, 0, 0, 0, 0]))
    act = [min(feed_forward(plant, 1.5, plant.n_max), plant.n_max), 0.0, 0.0]  # n, delta_r, delta_s
    I = np.zeros(4)

    def measure(x):
        R = rotation(x[3:7].tolist())
        phi, theta, psi = euler_zyx(R)
        return (x[2], theta, psi, x[7], x[11], x[12]), (phi, theta, psi)

    def rhs(s, y, fn):
        y = y.tolist()
        R = rotation(y[3:7])
        nu = y[7:13]
        n, dr, ds = (f(s) for f in fn)
        p, q, r = nu[3:6]
        qw, qx, qy, qz = y[3:7]
        q_dot = [0.5 * (-qx * p - qy * q - qz * r), 0.5 * (qw * p + qy * r - qz * q),
                 0.5 * (qw * q - qx * r + qz * p), 0.5 * (qw * r + qx * q - qy * p)]
        p_dot = [R[i][0] * nu[0] + R[i][1] * nu[1] + R[i][2] * nu[2] for i in range(3)]
        return np.array(p_dot + q_dot + plant.nu_dot(nu, R, plant.actuation(n, dr, ds, nu)))

    solver = ode(rhs).set_integrator("dop853", rtol=rtol, atol=atol, nsteps=100000)
    N = int(round(t_end / h))
    keys = ("t", "p", "euler", "nu", "n", "delta_r", "delta_s", "n_cmd", "delta_r_cmd", "delta_s_cmd", "theta_c",
            "depth_ref", "heading_ref")
    out = {key: [] for key in keys}
    for i in range(N + 1):
        t = i * h
        meas, eul = measure(x)
        z_ref, psi_ref = setpoint(t)
        (theta_c, ds_c, dr_c, n_c), di = autopilot(k, z_ref, psi_ref, meas, I, n_ff)
        for key, val in (("t", t), ("p", x[:3].copy()), ("euler", np.array(eul)), ("nu", x[7:13].copy()),
                         ("n", act[0]), ("delta_r", act[1]), ("delta_s", act[2]), ("n_cmd", n_c), ("delta_r_cmd", dr_c),
                         ("delta_s_cmd", ds_c), ("theta_c", theta_c), ("depth_ref", z_ref), ("heading_ref", psi_ref)):
            out[key].append(val)
        if i == N:
            break
        x, act = advance(plant, solver, x, act, (n_c, dr_c, ds_c), h, t)
        if integrator_inputs == "end":
            meas_end, _ = measure(x)
            _, di = autopilot(k, z_ref, psi_ref, meas_end, I, n_ff)  # the set-point of t_k (the step's time)
        I = I + h * di
    return {key: np.array(v) for key, v in out.items()}


def misread(**kw) -> Gains:
    return replace(Gains(), **kw)


if __name__ == "__main__":
    import sys
    import time

    t0 = time.time()
    s = simulate(float(sys.argv[1]) if len(sys.argv) > 1 else 260.0)
    print(f"{len(s['t'])} rows in {time.time() - t0:.1f} s; n_cmd(0) {s['n_cmd'][0]:.4f}")
