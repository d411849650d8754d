"""System tests of 3-D path following with the RBF neural-network adaptive controller (seed 003 sec. 3.3),
run by `tern` on scenarios/auv-path-helix-3d*.ssd (scripts/scenarios/auv_path3d.py).

REMUS 100 (auv6, torpedo actuation, defaults) + path FMU (helix, radius 25 m, 4 m descent per turn,
clockwise seen from above, from (0, 0, 20) heading north) + nn_path3d, 200 s at a 0.05 s step. The vehicle
starts 4 m left of and 3 m above the path (l_n = -4 m, l_b = -3 m).

Asserted (measured values in brackets, stated bounds with margin):
* with the 0.3 m/s current flowing north (v_c[1]): |l_n|, |l_b| < 0.2 m after 100 s [0.035 m, 0.108 m];
  without current < 0.01 m [0.0002 m, 0.0027 m]; the controller's l_n, l_b equal n . (p - p_d), b . (p - p_d)
  recomputed here from the plant and path outputs; the along-track error s_1 stays below 0.01 m after 100 s
  (the path-parameter law keeps p_d at the projection of the vehicle);
* speed over ground to U_d = 1.5 m/s: |U_d - U| < 0.1 m/s after 100 s with current [0.055 m/s], < 1e-3
  without;
* fin commands and fin angles within the 15 deg limit at every row (they saturate in the first seconds);
* NN weights bounded: |w_f| <= f_max sqrt(25), g_hat in [g_min, g_max], and the weight norms change by
  less than 2 % over the last 50 s (they have converged, no drift);
* closed form of what the yaw network learns: on the steady helix without current the drift of the yaw
  channel is the hull's yaw damping, f = -(d_lin,6 exp(-3 U) r + d_quad,6 |r| r)/M_66 with the REMUS data,
  and f_hat[2] equals it within 15 % [-0.0107 1/s2 against -0.0106];
* the adaptation matters: with unknown constant disturbance moments tau_d = (0, 0, 0, 0, 0.3, 0.3) N.m on
  the plant (model mismatch), the adaptive controller still holds |l_n|, |l_b| < 0.01 m after 100 s
  [0.0002 m, 0.0007 m], while with the adaptation off (mu1 = mu2 = 0) the errors stay above 0.15 m
  (l_n) and 0.5 m (l_b) [0.239 m, 0.684 m]; and the learned yaw drift moves by the disturbance, the change
  of f_hat[2] is N_d/M_66 within 20 % [0.045 against 0.040 1/s2; the rest is the roll-coupled pitch moment].
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

SCENARIOS = REPO_ROOT / "scenarios"
STEP = 0.05
T_SETTLE = 100.0
U_D = 1.5
DELTA_MAX = math.radians(15.0)
NODES = 25
F_MAX, G_MIN, G_MAX = 2.0, 0.2, 4.0

# REMUS 100 (REFERENCE.md; the auv6 yaw data)
RHO, L, DIAM = 1026.0, 1.6, 0.19
MASS = 4.0 / 3.0 * math.pi * RHO * (L / 2) * (DIAM / 2) ** 2
I_ZZ = 0.2 * MASS * ((L / 2) ** 2 + (DIAM / 2) ** 2)
M66 = I_ZZ + 3.42621
D_QUAD6 = 0.5 * RHO * 1.1 * DIAM * L**4 / 32.0  # crossflow strip integral, Cd = 1.1 (auv6 assumption)
D_LIN6 = M66 / 5.0

DISTURBANCE = {"auv.tau_d[5]": 0.3, "auv.tau_d[6]": 0.3}
NO_ADAPTATION = {f"ctrl.{m}[{i}]": 0.0 for m in ("mu1", "mu2") for i in (1, 2)}


def run(name: str, tmp: Path, params: dict[str, float] | None = None, tag: str = ""):
    for fmu in ("auv6", "path", "nn_path3d"):
        require_dist_fmu(fmu)
    ssd = SCENARIOS / f"{name}.ssd"
    if not ssd.is_file():
        pytest.fail(f"{ssd} does not exist: run python3 scripts/make-scenarios.py", pytrace=False)
    out = tmp / f"{name}{tag}.csv"
    args = ["run", ssd, "--step", STEP, "-o", out]
    for k, v in (params or {}).items():
        args += ["--param", f"{k}={v}"]
    run_tern(args)
    return read_csv(out)


@pytest.fixture(scope="module")
def current(tmp_path_factory):
    return run("auv-path-helix-3d", tmp_path_factory.mktemp("path3d"))


@pytest.fixture(scope="module")
def still(tmp_path_factory):
    return run("auv-path-helix-3d-still", tmp_path_factory.mktemp("path3d"))


@pytest.fixture(scope="module")
def disturbed(tmp_path_factory):
    return run("auv-path-helix-3d-still", tmp_path_factory.mktemp("path3d"), DISTURBANCE, "-dist")


@pytest.fixture(scope="module")
def frozen(tmp_path_factory):
    return run("auv-path-helix-3d-still", tmp_path_factory.mktemp("path3d"), {**DISTURBANCE, **NO_ADAPTATION},
               "-frozen")


def settled(r, name):
    return np.abs(r[name][r.time >= T_SETTLE]).max()


def vec(r, name):
    return np.stack([r[f"{name}[{i}]"] for i in (1, 2, 3)], axis=1)


def test_starts_off_the_path(current):
    assert current["ctrl.l_n"][0] == pytest.approx(-4.0, abs=0.01)
    assert current["ctrl.l_b"][0] == pytest.approx(-3.0, abs=0.01)


def test_cross_track_errors_converge_in_current(current):
    assert settled(current, "ctrl.l_n") < 0.2
    assert settled(current, "ctrl.l_b") < 0.2


def test_cross_track_errors_converge_without_current(still):
    assert settled(still, "ctrl.l_n") < 0.01
    assert settled(still, "ctrl.l_b") < 0.01


@pytest.mark.parametrize("case", ["current", "still"])
def test_errors_are_the_serret_frenet_projections(case, request):
    r = request.getfixturevalue(case)
    d = vec(r, "auv.p") - vec(r, "path.p_d")
    assert np.max(np.abs(np.sum(d * vec(r, "path.n"), axis=1) - r["ctrl.l_n"])) < 1e-9
    assert np.max(np.abs(np.sum(d * vec(r, "path.b"), axis=1) - r["ctrl.l_b"])) < 1e-9
    assert np.max(np.abs(np.sum(d * vec(r, "path.t"), axis=1) - r["ctrl.s_1"])) < 1e-9
    assert settled(r, "ctrl.s_1") < 0.01
    # the path FMU advances at the controller's path speed
    assert np.max(np.abs(r["path.varpi_dot"] * r["path.speed"] - r["ctrl.U_p"])) < 1e-9


def test_speed_converges(current, still):
    assert settled(current, "ctrl.e_U") < 0.1
    assert settled(still, "ctrl.e_U") < 1e-3
    assert np.max(np.abs(current["auv.U"] - U_D - (-current["ctrl.e_U"]))) < 1e-12


@pytest.mark.parametrize("case", ["current", "still", "disturbed", "frozen"])
def test_fins_within_limits(case, request):
    r = request.getfixturevalue(case)
    for name in ("ctrl.delta_r_cmd", "ctrl.delta_s_cmd", "auv.delta_r", "auv.delta_s"):
        assert np.max(np.abs(r[name])) <= DELTA_MAX + 1e-12, name
    assert np.max(r["ctrl.n_cmd"]) <= 1525.0 * math.pi / 30.0 + 1e-9
    assert np.min(r["ctrl.n_cmd"]) >= 0.0


@pytest.mark.parametrize("case", ["current", "still", "disturbed"])
def test_weights_stay_bounded_and_settle(case, request):
    r = request.getfixturevalue(case)
    for i in (1, 2):
        wf, wg = r[f"ctrl.w_f_norm[{i}]"], r[f"ctrl.w_g_norm[{i}]"]
        assert np.all(np.isfinite(wf)) and np.all(np.isfinite(wg))
        assert np.max(wf) <= F_MAX * math.sqrt(NODES) + 1e-9
        assert np.max(wg) <= G_MAX * math.sqrt(NODES) + 1e-9
        g = r[f"ctrl.g_hat[{i}]"]
        assert np.min(g) >= G_MIN - 1e-12 and np.max(g) <= G_MAX + 1e-12
        late = r.time >= r.time[-1] - 50.0
        for w in (wf, wg):
            assert np.ptp(w[late]) <= 0.02 * max(np.max(w[late]), 1e-3)


def test_yaw_network_learns_the_yaw_damping(still):
    r_rate = still["auv.nu[6]"][-1]
    u = still["auv.U"][-1]
    f = -(D_LIN6 * math.exp(-3.0 * u) * r_rate + D_QUAD6 * abs(r_rate) * r_rate) / M66
    assert r_rate > 0.05  # turning to starboard on the clockwise helix
    assert still["ctrl.f_hat[2]"][-1] == pytest.approx(f, rel=0.15)


def test_adaptation_rejects_the_unknown_disturbance(disturbed, frozen):
    assert settled(disturbed, "ctrl.l_n") < 0.01
    assert settled(disturbed, "ctrl.l_b") < 0.01
    # adaptation off: the same mismatch leaves a standing error
    assert np.abs(frozen["ctrl.l_n"][frozen.time >= T_SETTLE]).min() > 0.15
    assert np.abs(frozen["ctrl.l_b"][frozen.time >= T_SETTLE]).min() > 0.5
    assert np.all(frozen["ctrl.w_f_norm[1]"] == 0.0)


def test_learned_yaw_drift_moves_by_the_disturbance(disturbed, still):
    change = disturbed["ctrl.f_hat[2]"][-1] - still["ctrl.f_hat[2]"][-1]
    assert change == pytest.approx(0.3 / M66, rel=0.2)
