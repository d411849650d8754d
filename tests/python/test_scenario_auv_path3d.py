"""System tests of 3-D path following with the RBF neural-network adaptive controller (seed 003 sec. 3.3),
run by `tern` on scenarios/auv-path-helix-3d*.ssd (scripts/scenarios/auv_path3d.py).

REMUS 100 (auv6, torpedo actuation, defaults) + path FMU (helix, radius 25 m, 4 m descent per turn,
clockwise seen from above, from (0, 0, 20) heading north) + nn_path3d, 200 s at a 0.05 s step. The vehicle
starts 4 m left of and 3 m above the path (l_n = -4 m, l_b = -3 m).

Every run is compared row by row with tests/reference/remus_helix.py, which re-writes the law from seed 003
sec. 3.3 and the nn_path3d documentation (the FMU's departures followed and stated there: the line-of-sight
outer loop the seed leaves open, the virtual-target term k_s s_1 in the path-parameter law, the factor u in
the g-weight law that the seed omits), the helix from the path FMU's documentation and the plant from
tests/reference/remus_depth_heading.py's transcription of the auv6 documentation, extended with the
documented constant current (numpy + scipy, no project code; DOP853 at rtol 1e-10, actuator lags in closed
form, commands held over each step, weights advanced from the outputs the Gauss-Seidel step hands the
controller).

Stated tolerances (whole run, every communication point; the current, still and adaptation-off runs):
position, l_n, l_b, s_1, varpi, U_p 1e-8 (m, m/s), Euler angles 1e-8 rad, body velocities 6e-8, fins and fin
commands 4e-8 rad, shaft and its command 1e-7 rad/s, f_hat, g_hat 2e-9. Measured (worst of the three): 8.3e-10
m, 1.0e-9 rad, 6.0e-9, l_n 8.0e-10, fins 3.7e-9 rad, shaft command 7.4e-9 rad/s, f_hat 1.5e-10. The largest
differences arise in the first seconds, when the fins saturate and run at their rate limit; they are
presumably the plant's RK4 at h_max = 5 ms through the rate-limit corners (as in the depth-heading scenario),
which no test here attributes. The tolerances leave about 10x margin and are 7 orders of magnitude below the
12 cm that a look-ahead Delta misread by 10 % makes within 40 s (test_a_misread_gain_is_caught).

Headline figures, computed from both runs and asserted equal to 1e-7: |l_n|, |l_b| after 100 s are 0.0353,
0.1086 m in the 0.3 m/s current, 0.19, 2.69 mm in still water, and 0.239, 0.684 m with the adaptation off
(mu1 = mu2 = 0) under unknown disturbance moments tau_d = (0, 0, 0, 0, 0.3, 0.3) N.m.

Asserted from the model and the law (measured in brackets):
* the controller's l_n, l_b, s_1 equal n . (p - p_d), b . (p - p_d), t . (p - p_d) recomputed from the plant and
  path outputs; the along-track error stays below 0.01 m after 100 s; the path FMU advances at U_p;
* speed over ground to U_d = 1.5 m/s: |U_d - U| < 0.1 m/s after 100 s with current [0.055 m/s], < 1e-3
  without;
* fin commands and fin angles within the 15 deg limit at every row (they saturate in the first seconds);
* NN weights bounded: |w_f| <= f_max sqrt(25), g_hat in [g_min, g_max], and the weight norms change by
  less than 2 % over the last 50 s (they have converged, no drift);
* closed form of what the yaw network learns: on the steady helix without current the drift of the yaw
  channel is the hull's yaw damping, f = -(d_lin,6 exp(-3 U) r + d_quad,6 |r| r)/M_66 with the REMUS data,
  and f_hat[2] equals it within 15 % [-0.0107 1/s2 against -0.0106];
* the adaptation matters: with the disturbance moments the adaptive controller still holds |l_n|, |l_b| < 0.01
  m after 100 s [0.0002 m, 0.0007 m], while with the adaptation off the errors stay above 0.15 m (l_n) and
  0.5 m (l_b); and the learned yaw drift moves by the disturbance, the change of f_hat[2] is N_d/M_66 within
  20 % [0.045 against 0.040 1/s2; the rest is the roll-coupled pitch moment].
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

sys.path.insert(0, str(REPO_ROOT / "tests" / "reference"))
import remus_helix as ref  # noqa: E402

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
TOL = {"p": 1e-8, "euler": 1e-8, "nu": 6e-8, "l_n": 1e-8, "l_b": 1e-8, "s_1": 1e-8, "U_p": 1e-8, "varpi": 1e-8,
       "delta_s": 4e-8, "delta_r": 4e-8, "delta_s_cmd": 4e-8, "delta_r_cmd": 4e-8, "n": 1e-7, "n_cmd": 1e-7,
       "f_hat": 2e-9, "g_hat": 2e-9}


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


@pytest.fixture(scope="module")
def ref_current(current):
    s = ref.simulate(float(current.time[-1]), STEP, current=0.3)
    assert np.allclose(s["t"], current.time, rtol=0, atol=1e-9)
    return s


@pytest.fixture(scope="module")
def ref_still(still):
    return ref.simulate(float(still.time[-1]), STEP, current=0.0)


@pytest.fixture(scope="module")
def ref_frozen(frozen):
    return ref.simulate(float(frozen.time[-1]), STEP, current=0.0, tau_d=(0, 0, 0, 0, 0.3, 0.3),
                        k=ref.misread(mu1=(0.0, 0.0), mu2=(0.0, 0.0)))


def cols(res, name, n, k=3):
    return np.column_stack([res[f"{name}[{i}]"][:n] for i in range(1, k + 1)])


def deviations(res, s) -> dict[str, float]:
    n = len(s["t"])
    pairs = {"p": (cols(res, "auv.p", n), s["p"]), "euler": (cols(res, "auv.euler", n), s["euler"]),
             "nu": (cols(res, "auv.nu", n, 6), s["nu"]), "f_hat": (cols(res, "ctrl.f_hat", n, 2), s["f_hat"]),
             "g_hat": (cols(res, "ctrl.g_hat", n, 2), s["g_hat"])}
    for a, b in (("ctrl.l_n", "l_n"), ("ctrl.l_b", "l_b"), ("ctrl.s_1", "s_1"), ("ctrl.U_p", "U_p"),
                 ("path.varpi", "varpi"), ("auv.delta_s", "delta_s"), ("auv.delta_r", "delta_r"),
                 ("ctrl.delta_s_cmd", "delta_s_cmd"), ("ctrl.delta_r_cmd", "delta_r_cmd"), ("auv.n", "n"),
                 ("ctrl.n_cmd", "n_cmd")):
        pairs[b] = (res[a][:n], s[b])
    return {k: float(np.abs(x - y).max()) for k, (x, y) in pairs.items()}


def check(d, what):
    print(f"\n{what}: max |tern - reference|: " + ", ".join(f"{k} {v:.1e}" for k, v in d.items()))
    for k, tol in TOL.items():
        assert d[k] <= tol, f"{what}: {k} differs from the reference by {d[k]:.3e} (> {tol:.0e})"


def test_the_run_in_current_equals_the_reference(current, ref_current):
    check(deviations(current, ref_current), "current")


def test_the_run_in_still_water_equals_the_reference(still, ref_still):
    check(deviations(still, ref_still), "still")


def test_the_run_without_adaptation_equals_the_reference(frozen, ref_frozen):
    check(deviations(frozen, ref_frozen), "adaptation off, disturbed")


def test_a_misread_gain_is_caught(current):
    """The comparison can fail: the reference with the look-ahead Delta 10 % off (8.8 m) is centimetres away
    within 40 s."""
    s = ref.simulate(40.0, STEP, current=0.3, k=ref.misread(Delta=8.8))
    d = deviations(current, s)
    print(f"\ntern (Delta = 8 m) against the reference with Delta = 8.8 m: max |dp| over 40 s = {d['p'] * 100:.2f} cm")
    assert d["p"] > 1e4 * TOL["p"]


def late_max(t, x):
    return float(np.abs(x[t >= T_SETTLE - 1e-9]).max())


def test_headline_figures_equal_the_reference(current, still, frozen, ref_current, ref_still, ref_frozen):
    """|l_n|, |l_b| after 100 s from both runs: 0.035, 0.11 m in the current, 2.7 mm in still water, 0.24, 0.68 m
    with the adaptation off under the disturbance moments (README)."""
    got = {}
    for what, res, s in (("current", current, ref_current), ("still", still, ref_still),
                         ("frozen", frozen, ref_frozen)):
        tern = (late_max(res.time, res["ctrl.l_n"]), late_max(res.time, res["ctrl.l_b"]))
        other = (late_max(s["t"], s["l_n"]), late_max(s["t"], s["l_b"]))
        print(f"\n{what}: |l_n|, |l_b| after 100 s: tern {tern}, reference {other}")
        assert tern == pytest.approx(other, abs=1e-7), what
        got[what] = other
    # the README's figures, rounded
    assert got["current"] == pytest.approx((0.0353, 0.1086), abs=5e-5)
    assert max(got["still"]) == pytest.approx(0.00269, abs=5e-6)
    assert got["frozen"] == pytest.approx((0.24, 0.68), abs=0.005)
    # the along-track error stays below 1 cm (the path-parameter law keeps p_d at the projection)
    assert late_max(ref_current["t"], ref_current["s_1"]) < 0.01


@pytest.mark.parametrize("case", ["current", "still"])
def test_errors_are_the_serret_frenet_projections(case, request):
    r = request.getfixturevalue(case)
    d = vec(r, "auv.p") - vec(r, "path.p_d")
    assert np.max(np.abs(np.sum(d * vec(r, "path.n"), axis=1) - r["ctrl.l_n"])) < 1e-9
    assert np.max(np.abs(np.sum(d * vec(r, "path.b"), axis=1) - r["ctrl.l_b"])) < 1e-9
    assert np.max(np.abs(np.sum(d * vec(r, "path.t"), axis=1) - r["ctrl.s_1"])) < 1e-9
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
