"""Seed 003 sec. 3.3's 3-D path following of a helix by the REMUS 100 with the RBF neural-network adaptive
controller, re-written from the seed and the FMUs' documentation alone (numpy + scipy, no project code,
no FMU).

The plant is tests/reference/remus_depth_heading.py's transcription of the auv6 documentation (REMUS 100
data recomputed from the documented rules, closed-form actuator lags, DOP853), extended here with the
documented constant ocean current (fmu-plant/auv6, doc.rs, "Conventions", "Equations"):

    nu_r = nu - [R^T v_c; 0],   M nu' = tau - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g(q) + M_A nu_c',
    nu_c' = [-nu2 x R^T v_c; 0],  the propeller and fins see nu_r, p' = R nu1 (nu over ground).

The path is the path FMU's documented helix (fmu-controller/path, doc.rs): p(w) = c + [R cos th, R sin th,
climb phi], phi = w/sqrt(R^2 + climb^2), th = phase0 + phi (clockwise), w the arc length, so varpi' = U_p and
the FMU's RK4 over a step with U_p held is exact: varpi_{k+1} = varpi_k + h U_p,k. t, n, b, kappa, torsion
from p', p'', p''' by the documented Serret-Frenet formulas.

The law (seed 003 sec. 3.3; fmu-controller/nn_path3d, doc.rs) as documented:

* Serret-Frenet errors l_n = n.(p - p_d), l_b = b.(p - p_d), s_1 = t.(p - p_d); v = R nu1, a = R (nu1' + nu2 x nu1);
  psi_e = atan2(n.v, t.v), theta_e = -asin(b.v / V_t) (the first column of the seed's R_W^SF); their rates
  from the Frenet-Serret formulas;
* path parameter: the seed's varpi' = V_t cos(theta_e) cos(psi_e)/(1 - kappa l_n) with the FMU's documented
  virtual-target term: U_p = (t.v + k_s s_1)/max(1 - kappa l_n, 0.2) (departure: k_s = 0.5; the seed has k_s = 0);
* outer loop: the seed linearises f_1 and gives no law or gains; the FMU's line of sight is followed:
  psi_e_d = -atan(l_n/Delta), theta_e_d = atan(l_b/Delta), Delta = 8 m, with the documented first and second
  derivatives (rates of kappa, tau, U_p neglected);
* inner loop per channel (pitch: stern planes; yaw: rudder; y = sigma [theta_e, psi_e], sigma = sign(b.e3)):
  e = [y_r - y, y_r' - y'], u = (-f_hat + y_r'' + K_c^T e - u_r)/g_hat, u_r = -B^T P e/eta (seed 003),
  f_hat = w_f^T phi(e), g_hat = w_g^T phi(e), phi normalised Gaussians on a 5 x 5 grid over [-0.5, 0.5]^2,
  widths one spacing; w_f' = -mu1 phi B^T P e (seed), w_g' = -mu2 phi B^T P e u (departure, documented: the
  seed omits the factor u, which the Lyapunov derivation needs; u the applied channel control after fin
  saturation); explicit Euler per step, then the box projection w_f in [-2, 2], w_g in [0.2, 4];
  P from A^T P + P A = -diag(q1, q2), A = [[0, 1], [-k1, -k2]]; k1, k2 = 1, 1.8, q = 1, 1, eta = 4,
  mu1, mu2 = 3, 0.5, w_f(0) = 0, w_g(0) = g0 = -x_fin rho A CL U^2/M_jj at 1.5 m/s;
* fin mixing with roll: [delta_s, delta_r] = [[c, s], [-s, c]] [u_1, u_2], clamped to +-15 deg, the applied
  channel controls by the inverse rotation;
* speed: n_cmd = clamp(n_ff(U_d) + 80 e_U + 20 int e_U, 0, n_max), e_U = U_d - |nu1|, anti-windup as documented.

Sampled loop (master/README.md "One step", Gauss-Seidel; the order of master/src/graph.rs is path, auv,
ctrl: the controller feeds through from both, nothing feeds through from it): at t_k the controller's
commands and U_p are computed from the plant and path outputs at t_k and its weights W_k; the path advances
with U_p,k, the plant integrates [t_k, t_k + h] with the commands held; then the weights and the speed
integral advance by Euler from the outputs at t_k + h with W_k.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import ode

import remus_depth_heading as rdh
from remus_depth_heading import Remus, cross3, euler_zyx, rotation


def nu_dot_current(plant: Remus, nu, R, tau, v_c) -> list[float]:
    """M^-1 (tau - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r - g + M_A nu_c') for a constant NED current."""
    u, v, w, p, q, r = nu
    vc_b = [R[0][i] * v_c[0] + R[1][i] * v_c[1] + R[2][i] * v_c[2] for i in range(3)]  # R^T v_c
    nu_r = [u - vc_b[0], v - vc_b[1], w - vc_b[2], p, q, r]
    nuc_dot = [-x for x in cross3((p, q, r), vc_b)] + [0.0, 0.0, 0.0]
    m = plant.m
    rg = plant.r_g
    A = plant.added
    wv = cross3((p, q, r), (u, v, w))
    wrw = cross3((p, q, r), cross3(rg, (p, q, r)))
    rwv = cross3(rg, wv)
    Io = plant.I_o_list
    Iw = tuple(Io[i][0] * p + Io[i][1] * q + Io[i][2] * r for i in range(3))
    Iww = cross3(Iw, (p, q, r))
    c_rb = [m * wv[i] - m * wrw[i] for i in range(3)] + [m * rwv[i] - Iww[i] for i in range(3)]
    ur, vr, wr = nu_r[:3]
    a1 = (A[0] * ur, A[1] * vr, A[2] * wr)
    a2 = (A[3] * p, A[4] * q, A[5] * r)

    def mskew(a):
        return [[0.0, a[2], -a[1]], [-a[2], 0.0, a[0]], [a[1], -a[0], 0.0]]
    s1, s2 = mskew(a1), mskew(a2)
    C = [[0.0] * 6 for _ in range(6)]
    for i in range(3):
        for j in range(3):
            C[i][3 + j] = s1[i][j]
            C[3 + i][j] = s1[i][j]
            C[3 + i][3 + j] = s2[i][j]
    for i, j in ((4, 0), (4, 3), (5, 0), (5, 1)):  # Munk entries and partners removed (munk_moment false)
        C[i][j] = C[j][i] = 0.0
    c_a = [sum(C[i][j] * nu_r[j] for j in range(6)) for i in range(6)]
    Ur = math.sqrt(ur * ur + vr * vr + wr * wr)
    damp = [(plant.d_lin[i] * math.exp(-plant.decay[i] * Ur) + plant.d_quad[i] * abs(nu_r[i])) * nu_r[i]
            for i in range(6)]
    k = (R[2][0], R[2][1], R[2][2])
    f_g = tuple(plant.W * x for x in k)
    f_b = tuple(-plant.B * x for x in k)
    mg = cross3(rg, f_g)
    g = [-(f_g[i] + f_b[i]) for i in range(3)] + [-mg[i] for i in range(3)]
    rhs = [tau[i] - c_rb[i] - c_a[i] - damp[i] - g[i] + A[i] * nuc_dot[i] for i in range(6)]
    Mi = plant.M_inv_list
    return [sum(Mi[i][j] * rhs[j] for j in range(6)) for i in range(6)], nu_r


# ---------------------------------------------------------------------------------------------
# the helix (path FMU documentation)


@dataclass(frozen=True)
class Helix:
    centre: tuple = (0.0, 25.0, 20.0)
    radius: float = 25.0
    climb: float = 4.0 / (2.0 * math.pi)
    phase0: float = -math.pi / 2
    sigma: float = 1.0  # clockwise

    def frame(self, w: float):
        R, c, s = self.radius, self.climb, self.sigma
        S = math.sqrt(R * R + c * c)
        th = self.phase0 + s * w / S
        ct, st = math.cos(th), math.sin(th)
        p = np.array(self.centre) + np.array([R * ct, R * st, c * w / S])
        d1 = np.array([-R * st * s / S, R * ct * s / S, c / S])
        d2 = np.array([-R * ct / S**2, -R * st / S**2, 0.0])
        d3 = np.array([R * st * s / S**3, -R * ct * s / S**3, 0.0])
        cr = np.cross(d1, d2)
        sp = np.linalg.norm(d1)
        t = d1 / sp
        b = cr / np.linalg.norm(cr)
        n = np.cross(b, t)
        kappa = np.linalg.norm(cr) / sp**3
        torsion = cr @ d3 / (cr @ cr)
        return p, t, n, b, kappa, torsion


# ---------------------------------------------------------------------------------------------
# the controller (nn_path3d documentation)


@dataclass(frozen=True)
class Gains:
    Delta: float = 8.0
    k_s: float = 0.5
    min_den: float = 0.2
    k1: tuple = (1.0, 1.0)
    k2: tuple = (1.8, 1.8)
    q1: float = 1.0
    q2: float = 1.0
    eta: tuple = (4.0, 4.0)
    mu1: tuple = (3.0, 3.0)
    mu2: tuple = (0.5, 0.5)
    f_max: tuple = (2.0, 2.0)
    g_min: tuple = (0.2, 0.2)
    g_max: tuple = (4.0, 4.0)
    nodes: int = 5
    span: tuple = (0.5, 0.5)
    width: float = 1.0
    delta_max: float = math.radians(15.0)
    U_d: float = 1.5
    kp_U: float = 80.0
    ki_U: float = 20.0
    n_max: float = 1525.0 * math.pi / 30.0


def nominal_g(plant: Remus, u: float) -> tuple[float, float]:
    k = -plant.x_fin * plant.rho * plant.A_fin * u * u
    return k * plant.CL_s / plant.M[4, 4], k * plant.CL_r / plant.M[5, 5]


class Rbf:
    def __init__(self, k: Gains):
        g = [np.zeros(1) if k.nodes == 1 else sp * np.linspace(-1.0, 1.0, k.nodes) for sp in k.span]
        self.c = np.array([(a, b) for a in g[0] for b in g[1]])
        spacing = [2 * sp / (k.nodes - 1) if k.nodes > 1 else sp for sp in k.span]
        self.sig = np.array([k.width * s for s in spacing])

    def __call__(self, z):
        x = (np.asarray(z) - self.c) / self.sig
        ex = -0.5 * np.sum(x * x, axis=1)
        ex = np.exp(ex - ex.max())
        return ex / ex.sum()


def los(x, delta):
    d2 = delta * delta + x[0] * x[0]
    return [math.atan(x[0] / delta), delta * x[1] / d2, delta * x[2] / d2 - 2 * delta * x[0] * x[1] ** 2 / d2**2]


def kinematics(k: Gains, p, R, nu, nu_dot, frame):
    p_d, t, n, b, kappa, tau = frame
    nu1, nu2 = np.array(nu[:3]), np.array(nu[3:])
    Rm = np.array(R)
    v = Rm @ nu1
    a = Rm @ (np.array(nu_dot[:3]) + np.cross(nu2, nu1))
    d = np.asarray(p) - p_d
    l_n, l_b, s_1 = n @ d, b @ d, t @ d
    vt, vn, vb = t @ v, n @ v, b @ v
    V = float(np.linalg.norm(v))
    u_p = (vt + k.k_s * s_1) / max(1.0 - kappa * l_n, k.min_den)
    dvt = kappa * u_p * vn + t @ a
    dvn = u_p * (-kappa * vt + tau * vb) + n @ a
    dvb = -tau * u_p * vn + b @ a
    psi_e = math.atan2(vn, vt)
    psi_e_dot = (vt * dvn - vn * dvt) / (vt * vt + vn * vn)
    sb = vb / V
    sb_dot = (dvb * V - vb * (v @ a) / V) / (V * V)
    theta_e, theta_e_dot = -math.asin(sb), -sb_dot / math.sqrt(1 - sb * sb)
    l_n_dot = vn + (tau * l_b - kappa * s_1) * u_p
    l_b_dot = vb - tau * l_n * u_p
    s_1_dot = vt - u_p * (1 - kappa * l_n)
    l_n_dd = dvn + (tau * l_b_dot - kappa * s_1_dot) * u_p
    l_b_dd = dvb - tau * l_n_dot * u_p
    psi_ref = [-x for x in los([l_n, l_n_dot, l_n_dd], k.Delta)]
    theta_ref = los([l_b, l_b_dot, l_b_dd], k.Delta)
    sigma = -1.0 if b[2] < 0 else 1.0
    return dict(l_n=l_n, l_b=l_b, s_1=s_1, u_p=u_p, sigma=sigma, theta=(theta_e, theta_e_dot), psi=(psi_e, psi_e_dot),
                theta_ref=theta_ref, psi_ref=psi_ref)


def control(k: Gains, rbf: Rbf, P, W, kin, phi_roll, U, xi, n_ff):
    sg = kin["sigma"]
    ys = ([sg * x for x in kin["theta"]], [sg * x for x in kin["psi"]])
    yrs = ([sg * x for x in kin["theta_ref"]], [sg * x for x in kin["psi_ref"]])
    ch = []
    for i in range(2):
        y, yr = ys[i], yrs[i]
        e = (yr[0] - y[0], yr[1] - y[1])
        bpe = P[i][0][1] * e[0] + P[i][1][1] * e[1]
        phi = rbf(e)
        f_hat = float(W["f"][i] @ phi)
        g_hat = max(float(W["g"][i] @ phi), k.g_min[i])
        u = (-f_hat + yr[2] + k.k1[i] * e[0] + k.k2[i] * e[1] + bpe / k.eta[i]) / g_hat
        ch.append(dict(e=e, bpe=bpe, phi=phi, f_hat=f_hat, g_hat=g_hat, u=u))
    s, c = math.sin(phi_roll), math.cos(phi_roll)
    ds = c * ch[0]["u"] + s * ch[1]["u"]
    dr = -s * ch[0]["u"] + c * ch[1]["u"]
    ds, dr = (min(max(x, -k.delta_max), k.delta_max) for x in (ds, dr))
    u_app = (c * ds - s * dr, s * ds + c * dr)
    e_u = k.U_d - U
    raw = n_ff + k.kp_U * e_u + k.ki_U * xi
    n_cmd = min(max(raw, 0.0), k.n_max)
    integrate = not ((raw >= k.n_max and e_u > 0) or (raw <= 0 and e_u < 0))
    return dict(ch=ch, delta_s=ds, delta_r=dr, u_app=u_app, e_u=e_u, n_cmd=n_cmd, integrate=integrate)


def lyapunov(k1, k2, q1, q2):
    p12 = q1 / (2 * k1)
    p22 = (p12 + 0.5 * q2) / k2
    return [[k1 * p22 + k2 * p12, p12], [p12, p22]]


# ---------------------------------------------------------------------------------------------
# the closed loop


def simulate(t_end: float = 200.0, h: float = 0.05, k: Gains = Gains(), current: float = 0.3,
             tau_d=(0.0,) * 6, path: Helix = Helix(), rtol: float = 1e-10, atol: float = 1e-12) -> dict[str, np.ndarray]:
    plant = Remus()
    v_c = (current, 0.0, 0.0)
    n_ff = rdh.feed_forward(plant, k.U_d, k.n_max)
    rbf = Rbf(k)
    P = [lyapunov(k.k1[i], k.k2[i], k.q1, k.q2) for i in range(2)]
    g0 = nominal_g(plant, 1.5)
    W = {"f": [np.zeros(len(rbf.c)) for _ in range(2)], "g": [np.full(len(rbf.c), g0[i]) for i in range(2)]}
    xi = 0.0
    varpi = 0.0
    # the scenario: 4 m left of and 3 m above the start of the helix, level, heading north, u = 1.5 m/s
    # over ground, shaft at 93.85 rad/s (scripts/scenarios/auv_path3d.py), fins at 0
    x = np.concatenate(([0.0, -4.0, 17.0], [1.0, 0.0, 0.0, 0.0], [1.5, 0, 0, 0, 0, 0]))
    act = [93.85, 0.0, 0.0]  # n, delta_r, delta_s

    def forces(y, fn_vals):
        R = rotation(y[3:7])
        nu = y[7:13]
        n, dr, ds = fn_vals
        vc_b = [R[0][i] * v_c[0] + R[1][i] * v_c[1] + R[2][i] * v_c[2] for i in range(3)]
        nu_r = [nu[0] - vc_b[0], nu[1] - vc_b[1], nu[2] - vc_b[2]] + list(nu[3:])
        tau = plant.actuation(n, dr, ds, nu_r)
        tau = [tau[i] + tau_d[i] for i in range(6)]
        nd, _ = nu_dot_current(plant, nu, R, tau, v_c)
        return R, nu, nd

    def rhs(s, y, fn):
        y = y.tolist()
        R, nu, nd = forces(y, [f(s) for f in fn])
        p, q, r = nu[3:6]
        qw, qx, qy, qz = y[3:7]
        q_dot = [0.5 * (-qx * p - qy * q - qz * r), 0.5 * (qw * p + qy * r - qz * q),
                 0.5 * (qw * q - qx * r + qz * p), 0.5 * (qw * r + qx * q - qy * p)]
        p_dot = [R[i][0] * nu[0] + R[i][1] * nu[1] + R[i][2] * nu[2] for i in range(3)]
        return np.array(p_dot + q_dot + nd)

    def evaluate(x, act, varpi, W, xi):
        R, nu, nd = forces(x.tolist(), act)
        eul = euler_zyx(R)
        frame = path.frame(varpi)
        kin = kinematics(k, x[:3], R, nu, nd, frame)
        U = math.sqrt(nu[0] ** 2 + nu[1] ** 2 + nu[2] ** 2)
        out = control(k, rbf, P, W, kin, eul[0], U, xi, n_ff)
        return kin, out, eul, frame, U

    solver = ode(rhs).set_integrator("dop853", rtol=rtol, atol=atol, nsteps=100000)
    N = int(round(t_end / h))
    keys = ("t", "p", "euler", "nu", "n", "delta_r", "delta_s", "n_cmd", "delta_r_cmd", "delta_s_cmd", "l_n", "l_b",
            "s_1", "U_p", "varpi", "e_U", "f_hat", "g_hat", "w_f_norm", "w_g_norm")
    out = {key: [] for key in keys}
    for i in range(N + 1):
        kin, c, eul, frame, U = evaluate(x, act, varpi, W, xi)
        for key, val in (("t", i * h), ("p", x[:3].copy()), ("euler", np.array(eul)), ("nu", x[7:13].copy()),
                         ("n", act[0]), ("delta_r", act[1]), ("delta_s", act[2]), ("n_cmd", c["n_cmd"]),
                         ("delta_r_cmd", c["delta_r"]), ("delta_s_cmd", c["delta_s"]), ("l_n", kin["l_n"]),
                         ("l_b", kin["l_b"]), ("s_1", kin["s_1"]), ("U_p", kin["u_p"]), ("varpi", varpi),
                         ("e_U", c["e_u"]), ("f_hat", [ch["f_hat"] for ch in c["ch"]]),
                         ("g_hat", [ch["g_hat"] for ch in c["ch"]]),
                         ("w_f_norm", [float(np.linalg.norm(w)) for w in W["f"]]),
                         ("w_g_norm", [float(np.linalg.norm(w)) for w in W["g"]])):
            out[key].append(val)
        if i == N:
            break
        varpi = varpi + h * kin["u_p"]
        x, act = rdh.advance(plant, solver, x, act, (c["n_cmd"], c["delta_r"], c["delta_s"]), h, i * h)
        # the controller steps with the outputs of t_k + h and its weights of t_k
        _, c1, _, _, _ = evaluate(x, act, varpi, W, xi)
        newW = {"f": [], "g": []}
        for j in range(2):
            ch = c1["ch"][j]
            wf = W["f"][j] - h * k.mu1[j] * ch["phi"] * ch["bpe"]
            wg = W["g"][j] - h * k.mu2[j] * ch["phi"] * ch["bpe"] * c1["u_app"][j]
            newW["f"].append(np.clip(wf, -k.f_max[j], k.f_max[j]))
            newW["g"].append(np.clip(wg, k.g_min[j], k.g_max[j]))
        if c1["integrate"]:
            xi = xi + h * c1["e_u"]
        W = newW
    return {key: np.array(v) for key, v in out.items()}


def misread(**kw) -> Gains:
    return replace(Gains(), **kw)


if __name__ == "__main__":
    import sys
    import time

    t0 = time.time()
    s = simulate(float(sys.argv[1]) if len(sys.argv) > 1 else 200.0)
    late = s["t"] >= 100.0
    print(f"{len(s['t'])} rows in {time.time() - t0:.1f} s; |l_n|, |l_b| after 100 s:",
          np.abs(s["l_n"][late]).max(), np.abs(s["l_b"][late]).max())
