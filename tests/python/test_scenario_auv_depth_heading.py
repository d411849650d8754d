"""System test of the depth_heading autopilot on the 6-DOF REMUS 100 (auv6, torpedo actuation).

auv-remus-depth-heading (scenarios/auv-remus-depth-heading.ssd): all auv6 defaults (propeller roll moment
on: the hull heels about 3.5 deg), start at u = 1.5 m/s with the shaft at the trim speed of the thrust-drag
balance, u_d = 1.5 m/s, schedule "0,10,0; 80,10,90; 160,5,90" (dive from 0 to 10 m, turn 90 deg at 80 s,
climb to 5 m at 160 s), 260 s at a 0.02 s step. Asserted (measured values in brackets):

* depth within 0.1 m of 10 m from 60 s until the turn [settles at 55 s]; the turn disturbs it by less than
  0.2 m [0.16 m] and it is back within 0.1 m 15 s after the turn command [10.8 s];
* heading within 1 deg of 90 deg from 14 s after the turn command on [11.9 s; overshoot 0.68 deg];
* depth within 0.1 m of 5 m from 40 s after the climb command on [36.4 s; undershoot 0.25 m];
* no fin ever beyond 15 deg, commanded or actual (the commands do saturate in the manoeuvres), the shaft
  command in [0, 1525 rpm];
* |pitch| <= 15.5 deg (the depth loop's pitch command is limited to 15 deg) [15.0 deg];
* surge speed within 0.005 m/s of 1.5 m/s over the last 10 s of each leg and within 0.001 m/s at the end
  [0.0020, 0.0011, 0.0004 m/s]; the initial shaft command is the feed-forward n_ff(1.5 m/s) = 93.855 rad/s.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

SSD = REPO_ROOT / "scenarios" / "auv-remus-depth-heading.ssd"
STEP = 0.02
DELTA_MAX = math.radians(15.0)
N_MAX = 1525.0 * math.pi / 30.0


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    if not SSD.is_file():
        pytest.fail(f"{SSD} does not exist: run python3 scripts/make-scenarios.py", pytrace=False)
    for fmu in ("depth_heading", "auv6"):
        require_dist_fmu(fmu)
    out = tmp_path_factory.mktemp("depth_heading") / "out.csv"
    run_tern(["run", SSD, "--step", STEP, "-o", out])
    return read_csv(out)


def window(res, t0, t1):
    return (res.time >= t0 - 1e-9) & (res.time <= t1 + 1e-9)


def test_depth_settles_after_the_dive_and_holds_through_the_turn(run):
    z = run["auv.p[3]"]
    assert np.max(np.abs(z[window(run, 60.0, 80.0)] - 10.0)) < 0.1
    assert np.max(np.abs(z[window(run, 80.0, 160.0)] - 10.0)) < 0.2
    assert np.max(np.abs(z[window(run, 95.0, 160.0)] - 10.0)) < 0.1


def test_heading_settles_after_the_turn(run):
    psi = np.degrees(run["auv.euler[3]"])
    assert np.max(np.abs(psi[window(run, 0.0, 80.0)])) < 1.0
    err = np.abs(psi[window(run, 94.0, 260.0)] - 90.0)
    assert np.max(err) < 1.0, f"heading off by {np.max(err)} deg after 94 s"
    assert np.all(np.abs(np.degrees(run["ctrl.heading_ref"][window(run, 80.0, 260.0)]) - 90.0) < 1e-9)


def test_depth_settles_after_the_climb(run):
    z = run["auv.p[3]"]
    err = np.abs(z[window(run, 200.0, 260.0)] - 5.0)
    assert np.max(err) < 0.1, f"depth off by {np.max(err)} m after 200 s"


def test_fins_and_shaft_stay_within_their_limits_and_pitch_is_bounded(run):
    for name in ("ctrl.delta_s_cmd", "ctrl.delta_r_cmd", "auv.delta_s", "auv.delta_r"):
        worst = np.max(np.abs(run[name]))
        assert worst <= DELTA_MAX + 1e-9, f"{name} reached {math.degrees(worst)} deg"
        assert worst > DELTA_MAX - 1e-6, f"{name} never saturates ({math.degrees(worst)} deg): a weak test"
    n = run["ctrl.n_cmd"]
    assert np.all((n >= 0.0) & (n <= N_MAX))
    assert np.max(np.abs(np.degrees(run["auv.euler[2]"]))) <= 15.5


def test_surge_speed_settles_to_the_set_point(run):
    u = run["auv.nu[1]"]
    for t0, t1 in ((70.0, 80.0), (150.0, 160.0), (250.0, 260.0)):
        dev = np.max(np.abs(u[window(run, t0, t1)] - 1.5))
        assert dev < 0.005, f"surge off by {dev} m/s in [{t0}, {t1}] s"
    assert abs(u[-1] - 1.5) < 1e-3
    assert abs(run["ctrl.n_ff"][0] - 93.855) < 1e-3
