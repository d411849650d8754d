"""System test of the depth_heading autopilot on the 6-DOF REMUS 100 (auv6, torpedo actuation).

auv-remus-depth-heading (scenarios/auv-remus-depth-heading.ssd): all auv6 defaults (propeller roll moment
on: the hull heels about 3.5 deg), start at u = 1.5 m/s with the shaft at the trim speed of the thrust-drag
balance, u_d = 1.5 m/s, schedule "0,10,0; 80,10,90; 160,5,90" (dive from 0 to 10 m, turn 90 deg at 80 s,
climb to 5 m at 160 s), 260 s at a 0.02 s step.

The autopilot is not from a seed: tern's run is compared row by row with tests/reference/
remus_depth_heading.py, which re-writes the law from the depth_heading FMU's documentation and the plant
from the auv6 FMU's documented equations and REMUS 100 data (numpy + scipy, no project code: the
coefficients are recomputed from the documented rules; actuator lags in closed form, DOP853 at rtol 1e-10
for the vehicle, commands held over each step, the integrators advanced from the plant outputs the
Gauss-Seidel step hands the controller, i.e. those of the step's end).

Stated tolerances (whole run, every communication point): position 2e-6 m, Euler angles 2e-6 rad, body
velocities 2e-6 (m/s, rad/s), fin angles and fin commands 3e-5 rad, shaft speed and its command 1e-5 rad/s.
Measured: 2.0e-7 m, 1.4e-7 rad, 2.5e-7, fins 2.8e-6 rad (commands 4.5e-7), shaft 5.9e-7 (command 1.2e-6)
rad/s. Until the first manoeuvre the two agree to 1e-10; the rest is the plant's RK4 at h_max = 5 ms
stepping through the corners of the fins' rate limit (60 deg/s, reached at the dive, the turn and the
climb), which the reference solves in closed form: with h_max = 1.25 ms tern is 8x closer
(test_the_residual_is_the_plants_integrator). The tolerances leave 10x margin and are 4 orders of
magnitude below the 5 cm that a depth gain misread by 10 % makes (test_a_misread_gain_is_caught).

Headline figures, computed from both runs and asserted equal (to one step for times): the depth settles
within 0.1 m of 10 m 55 s after the order and holds it through the turn (peak disturbance 0.16 m); the
heading is within 1 deg of 90 deg 11.9 s after the turn command; the depth is within 0.1 m of 5 m 36 s
after the climb command; the surge error over the last 10 s of each leg (2.0, 1.1, 0.4 mm/s). Asserted
from the model: the fins never go beyond their 15 deg limit, commanded or actual (and do reach it: the
commands saturate in the manoeuvres); the shaft command stays in [0, 1525 rpm]; the speed feed-forward is
the closed-form thrust-drag balance n_ff(1.5 m/s) = 93.855 rad/s.
"""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

sys.path.insert(0, str(REPO_ROOT / "tests" / "reference"))
import remus_depth_heading as ref  # noqa: E402

SSD = REPO_ROOT / "scenarios" / "auv-remus-depth-heading.ssd"
STEP = 0.02
DELTA_MAX = math.radians(15.0)
N_MAX = 1525.0 * math.pi / 30.0
TOL = {"p": 2e-6, "euler": 2e-6, "nu": 2e-6, "delta_s": 3e-5, "delta_r": 3e-5, "delta_s_cmd": 3e-5,
       "delta_r_cmd": 3e-5, "n": 1e-5, "n_cmd": 1e-5}


def run_scenario(tmp, *extra):
    if not SSD.is_file():
        pytest.fail(f"{SSD} does not exist: run python3 scripts/make-scenarios.py", pytrace=False)
    for fmu in ("depth_heading", "auv6"):
        require_dist_fmu(fmu)
    out = tmp / "out.csv"
    run_tern(["run", SSD, "--step", STEP, *extra, "-o", out])
    return read_csv(out)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return run_scenario(tmp_path_factory.mktemp("depth_heading"))


@pytest.fixture(scope="module")
def reference(run):
    s = ref.simulate(float(run.time[-1]), STEP)
    assert np.allclose(s["t"], run.time, rtol=0, atol=1e-9)
    return s


def cols(res, name, n, k=3):
    return np.column_stack([res[f"{name}[{i}]"][:n] for i in range(1, k + 1)])


def deviations(res, s) -> dict[str, float]:
    n = len(s["t"])
    pairs = {"p": (cols(res, "auv.p", n), s["p"]), "euler": (cols(res, "auv.euler", n), s["euler"]),
             "nu": (cols(res, "auv.nu", n, 6), s["nu"])}
    for a, b in (("auv.delta_s", "delta_s"), ("auv.delta_r", "delta_r"), ("ctrl.delta_s_cmd", "delta_s_cmd"),
                 ("ctrl.delta_r_cmd", "delta_r_cmd"), ("auv.n", "n"), ("ctrl.n_cmd", "n_cmd")):
        pairs[b] = (res[a][:n], s[b])
    return {k: float(np.abs(x - y).max()) for k, (x, y) in pairs.items()}


def window(t, t0, t1):
    return (t >= t0 - 1e-9) & (t <= t1 + 1e-9)


def settle_time(t, y, target, band, t_order, t_until):
    """Time after t_order from which |y - target| < band up to t_until (NaN if never)."""
    inside = np.abs(y - target) < band
    w = window(t, t_order, t_until)
    tw, iw = t[w], inside[w]
    if not iw[-1]:
        return math.nan
    out = np.nonzero(~iw)[0]
    return (tw[out[-1] + 1] if out.size else tw[0]) - t_order


def figures(t, z, psi_deg, u):
    return {
        "depth 10 m settle [s]": settle_time(t, z, 10.0, 0.1, 0.0, 80.0),
        "turn: peak depth disturbance [m]": float(np.max(np.abs(z[window(t, 80.0, 160.0)] - 10.0))),
        "heading 90 deg settle [s]": settle_time(t, psi_deg, 90.0, 1.0, 80.0, 260.0),
        "depth 5 m settle [s]": settle_time(t, z, 5.0, 0.1, 160.0, 260.0),
        "surge error legs [m/s]": tuple(float(np.max(np.abs(u[window(t, a, b)] - 1.5)))
                                        for a, b in ((70.0, 80.0), (150.0, 160.0), (250.0, 260.0))),
    }


def test_the_run_equals_the_reference(run, reference):
    d = deviations(run, reference)
    print("\nmax |tern - reference| over 260 s: " + ", ".join(f"{k} {v:.1e}" for k, v in d.items()))
    for k, tol in TOL.items():
        assert d[k] <= tol, f"{k} differs from the reference by {d[k]:.3e} (> {tol:.0e})"


def test_the_residual_is_the_plants_integrator(run, reference, tmp_path):
    """The difference is tern's plant integrator (RK4 through the fins' rate-limit corners): with a 4x
    shorter internal step it falls several times (measured 8x)."""
    fine = run_scenario(tmp_path, "--param", "auv.h_max=0.00125")
    coarse, refined = deviations(run, reference), deviations(fine, reference)
    print(f"\n|p - p_ref|: h_max 5 ms {coarse['p']:.2e} m, 1.25 ms {refined['p']:.2e} m; fins {coarse['delta_s']:.2e}, "
          f"{refined['delta_s']:.2e} rad")
    assert refined["p"] < coarse["p"] / 4 and refined["delta_s"] < coarse["delta_s"] / 4


def test_a_misread_gain_is_caught(run):
    """The comparison can fail: the reference with kp_z 10 % off (0.22 rad/m) is centimetres away within
    the 60 s of the dive."""
    s = ref.simulate(60.0, STEP, k=ref.misread(kp_z=0.22))
    d = deviations(run, s)
    print(f"\ntern (kp_z = 0.2) against the reference with kp_z = 0.22: max |dp| over 60 s = {d['p'] * 100:.2f} cm")
    assert d["p"] > 1e4 * TOL["p"]


def test_headline_figures_equal_the_reference(run, reference):
    t = run.time
    tern = figures(t, run["auv.p[3]"], np.degrees(run["auv.euler[3]"]), run["auv.nu[1]"])
    s = reference
    other = figures(s["t"], s["p"][:, 2], np.degrees(s["euler"][:, 2]), s["nu"][:, 0])
    for k in tern:
        print(f"{k}: tern {tern[k]}, reference {other[k]}")
    for k in ("depth 10 m settle [s]", "heading 90 deg settle [s]", "depth 5 m settle [s]"):
        assert tern[k] == pytest.approx(other[k], abs=STEP + 1e-9), k
        assert math.isfinite(other[k]), k
    assert tern["turn: peak depth disturbance [m]"] == pytest.approx(other["turn: peak depth disturbance [m]"], abs=1e-5)
    assert tern["surge error legs [m/s]"] == pytest.approx(other["surge error legs [m/s]"], abs=1e-5)
    # the set-points follow the schedule from each entry's time on
    assert np.all(np.abs(np.degrees(run["ctrl.heading_ref"][window(t, 80.0, 260.0)]) - 90.0) < 1e-9)
    assert np.array_equal(run["ctrl.depth_ref"], s["depth_ref"])


def test_fins_and_shaft_stay_within_their_limits(run):
    for name in ("ctrl.delta_s_cmd", "ctrl.delta_r_cmd", "auv.delta_s", "auv.delta_r"):
        worst = np.max(np.abs(run[name]))
        assert worst <= DELTA_MAX + 1e-9, f"{name} reached {math.degrees(worst)} deg"
        assert worst > DELTA_MAX - 1e-6, f"{name} never saturates ({math.degrees(worst)} deg): a weak test"
    n = run["ctrl.n_cmd"]
    assert np.all((n >= 0.0) & (n <= N_MAX))


def test_speed_feed_forward_is_the_thrust_drag_balance(run):
    """n_ff solves (1 - t) rho D^4 (kt_0 n^2 + (kt_max - kt_0)/J_max (0.944 u/D) n) = d_x(u) u at 1.5 m/s
    (computed by the reference from the documented REMUS 100 data)."""
    n_ff = ref.feed_forward(ref.Remus(), 1.5, N_MAX)
    print(f"\nn_ff(1.5 m/s): tern {run['ctrl.n_ff'][0]:.6f}, reference {n_ff:.6f} rad/s")
    assert run["ctrl.n_ff"][0] == pytest.approx(n_ff, abs=1e-9)
    assert n_ff == pytest.approx(93.855, abs=1e-3)
