"""System tests of the 3-D straight-line tracking controller of seed 003 sec. 3.1 (line_tracking on auv5).

auv-line-3d (scenarios/auv-line-3d.ssd): the 5-DOF REMUS (u_c = 1.5 m/s) from y = 5 m, z = 3 m, heading
30 deg off the north axis, k_theta = k_psi = 0.02 1/m (bound 0.0211), k_M1 = 1, k_M2 = 2. Asserted:

* the pitch error follows the closed-form solution of theta_e'' + k_M2 theta_e' + k_M1 theta_e = 0
  (critically damped: theta_e = exp(-t) (theta_e0 + (q_e0 + theta_e0) t)) from its initial values
  (theta_e0 = -0.0599 rad), to 2.5e-4 rad at a 5 ms step [1.75e-4 rad], and q_e likewise [1.07e-4 rad/s] (the straight-line error against the closed-loop prediction); the
  residual is the zero-order hold of M over the step: it halves with the step (ratio 1.8..2.2) [2.01];
* y and z go to 0 exponentially: an AR(2) fit of z(t) and y(t) sampled every 5 s on [100 s, 400 s] gives
  the modes exp((-sigma +- i omega) t); sigma and omega agree within 2 % with the eigenvalues of the
  linearized nominal subsystem Sigma_V1 / Sigma_H1 [[-u_c k, 1], [-m11/m33 u_c^2 k^2, m11/m33 u_c k - d33/m33]]
  (-0.0321 +- 0.0217 i 1/s with the REMUS data; fitted -0.0321 +- 0.0217 i for both), and sigma is above the proof's guaranteed rate c/2 of |z|
  (V_z' <= -c V_z; output c_z, 1.5e-5 1/s: the proof's bound is valid and very conservative);
  |y|, |z| < 1e-3 m after 300 s;
* V_z = lambda_z/2 z^2 + 1/2 w^2 ends below 1e-6 of its initial value;
* a violated gain condition (k_theta = 0.03 > d33/(3 m11 u_c)) is refused by the FMU at initialization
  with a message naming k_theta and the bound.

auv-line-3d-current: the same in a constant 0.3 m/s current flowing north, along the line, that the
controller does not know. Asserted: the vehicle makes good u_c + 0.3 = 1.8 m/s along the line (to 1e-6);
the steady error is 0 (the current along the line does not push the vehicle off it): |y| < 1e-4 m,
|z| < 0.03 m at 400 s and both still decaying [y 8e-7 m, z 0.022 m at 400 s]. The decay is slower: the
controller reads the heave over ground w = w_r + 0.3 sin(theta) and so mis-compensates the Munk moment
by (m11 - m33) u_c 0.3 theta, which the pitch loop's k_M1 turns into theta = theta_d / f,
f = 1 + (m33 - m11) u_c v_c / (m55 k_M1) = 2.72: the vertical modes are those of the nominal subsystem
with k_theta / f, -0.0131 and -0.0421 1/s; the AR(2) fit on [150 s, 400 s] gives -0.0129 and -0.0425
(asserted within 3 %).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

SCENARIOS = REPO_ROOT / "scenarios"
STEP = 0.005
K_THETA = 0.02
U_C = 1.5
# REMUS 100 diagonal (REFERENCE.md): mass of the spheroid, added mass, T_heave = T_sway = 20 s
RHO, L, DIAM = 1026.0, 1.6, 0.19
MASS = 4.0 / 3.0 * math.pi * RHO * (L / 2) * (DIAM / 2) ** 2
M11, M33 = MASS + 0.83891, MASS + 29.43764
D33 = M33 / 20.0
# pitch inertia about CO: spheroid 1/5 m (a^2 + b^2), CG 0.02 m below CO, added mass M_q'
M55 = 0.2 * MASS * ((L / 2) ** 2 + (DIAM / 2) ** 2) + MASS * 0.02**2 + 3.42621
K_M1 = 1.0
V_C = 0.3


def run(tmp: Path, name: str, params: dict[str, float] | None = None, ok: bool = True, step: float = STEP,
        stop: float | None = None):
    ssd = SCENARIOS / f"{name}.ssd"
    if not ssd.is_file():
        pytest.fail(f"{ssd} does not exist: run python3 scripts/make-scenarios.py", pytrace=False)
    for fmu in ("line_tracking", "auv5"):
        require_dist_fmu(fmu)
    out = tmp / f"{name}.csv"
    args = ["run", ssd, "--step", step, "-o", out] + ([] if stop is None else ["--stop-time", stop])
    for k, v in (params or {}).items():
        args += ["--param", f"{k}={v}"]
    proc = run_tern(args, ok=ok)
    return (read_csv(out) if ok else None), proc


@pytest.fixture(scope="module")
def line(tmp_path_factory):
    return run(tmp_path_factory.mktemp("line"), "auv-line-3d")[0]


def nominal_modes(k: float) -> np.ndarray:
    a = np.array([[-U_C * k, 1.0], [-(M11 / M33) * U_C**2 * k**2, (M11 / M33) * U_C * k - D33 / M33]])
    return np.linalg.eigvals(a)


def ar2_modes(t: np.ndarray, x: np.ndarray, t0: float, t1: float, dt: float) -> np.ndarray:
    """Continuous-time modes of x sampled every dt on [t0, t1] from x[k+2] = a x[k+1] + b x[k]."""
    grid = np.arange(t0, t1 + 1e-9, dt)
    s = np.interp(grid, t, x)
    a, b = np.linalg.lstsq(np.column_stack([s[1:-1], s[:-2]]), s[2:], rcond=None)[0]
    return np.log(np.roots([1.0, -a, -b]).astype(complex)) / dt


def closed_form_error(res) -> tuple[float, float]:
    t = res.time
    e, de = res["ctrl.theta_e"], res["ctrl.q_e"]
    e0, de0 = e[0], de[0]
    assert abs(e0) > 0.05, "the run must start with a pitch error (theta_d(0) = arctan(0.06))"
    win = t <= 20.0
    tt = t[win]
    pred = np.exp(-tt) * (e0 + (de0 + e0) * tt)
    dpred = np.exp(-tt) * (de0 - (de0 + e0) * tt)
    return np.max(np.abs(e[win] - pred)), np.max(np.abs(de[win] - dpred))


def test_pitch_error_is_the_closed_form_of_the_second_order_error_dynamics(line, tmp_path):
    err, derr = closed_form_error(line)
    assert err < 2.5e-4 and derr < 2.5e-4, f"theta_e off the closed form by {err} rad, q_e by {derr} rad/s"
    # the residual is the zero-order hold of M: first order in the step
    coarse = run(tmp_path, "auv-line-3d", step=2 * STEP, stop=20.0)[0]
    err2, derr2 = closed_form_error(coarse)
    assert 1.8 < err2 / err < 2.2 and 1.8 < derr2 / derr < 2.2, (err, err2, derr, derr2)


@pytest.mark.parametrize("column", ["ctrl.z_e", "ctrl.y_e"])
def test_offsets_decay_at_the_rate_of_the_linearized_cascade(line, column):
    t, x = line.time, line[column]
    assert abs(x[0]) > 2.9
    fit = ar2_modes(t, x, 100.0, 400.0, 5.0)
    pred = nominal_modes(K_THETA)
    sigma, omega = -fit.real.max(), abs(fit.imag).max()
    sigma_p, omega_p = -pred.real.max(), abs(pred.imag).max()
    assert abs(sigma - sigma_p) < 0.02 * sigma_p, f"{column}: fitted rate {sigma} against {sigma_p} 1/s"
    assert abs(omega - omega_p) < 0.02 * omega_p, f"{column}: fitted frequency {omega} against {omega_p} rad/s"
    c_z = line["ctrl.c_z"][0]
    assert 0.0 < c_z / 2.0 < sigma, f"proof's guaranteed |z| rate c/2 = {c_z / 2} against the fitted {sigma}"
    late = t >= 300.0
    assert np.max(np.abs(x[late])) < 1e-3, f"{column} still {np.max(np.abs(x[late]))} m after 300 s"


def test_the_lyapunov_function_of_the_proof_vanishes(line):
    v = line["ctrl.V_z"]
    assert v[-1] < 1e-6 * v[0], (v[0], v[-1])
    assert np.max(np.abs(line["ctrl.psi_e"][line.time >= 20.0])) < 1e-3


def test_a_violated_gain_condition_is_refused(tmp_path):
    _, proc = run(tmp_path, "auv-line-3d", {"ctrl.k_theta": 0.03}, ok=False)
    msg = proc.stderr
    assert "gain condition violated: k_theta = 0.03" in msg and "d33 / (3 m11 u_c) = 0.0210822" in msg, msg


@pytest.fixture(scope="module")
def current(tmp_path_factory):
    return run(tmp_path_factory.mktemp("current"), "auv-line-3d-current", step=0.02)[0]


def test_a_current_along_the_line_leaves_no_steady_error(current):
    t = current.time
    late = t >= 300.0
    speed = np.polyfit(t[late], current["ctrl.x_e"][late], 1)[0]
    assert abs(speed - (U_C + V_C)) < 1e-6, f"speed made good {speed} m/s"
    y, z = current["ctrl.y_e"], current["ctrl.z_e"]
    assert abs(y[-1]) < 1e-4 and 0.0 < abs(z[-1]) < 0.03, (y[-1], z[-1])
    assert abs(z[-1]) < 0.5 * abs(z[np.argmin(np.abs(t - 340.0))])


def test_the_current_slows_the_vertical_modes_as_the_biased_munk_compensation_predicts(current):
    f = 1.0 + (M33 - M11) * U_C * V_C / (M55 * K_M1)
    assert 2.6 < f < 2.8, f
    pred = np.sort(nominal_modes(K_THETA / f).real)
    fit = ar2_modes(current.time, current["ctrl.z_e"], 150.0, 400.0, 5.0)
    assert np.all(np.abs(fit.imag) < 1e-9), f"the slowed z modes are real: {fit}"
    fit = np.sort(fit.real)
    assert np.all(np.abs(fit - pred) < 0.03 * np.abs(pred)), f"fitted {fit} against {pred} 1/s"
