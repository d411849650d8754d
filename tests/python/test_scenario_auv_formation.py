"""System tests of the leader-follower formation of seed 003 sec. 4.1 (leader_follower controller on auv3
plants; scenarios written by scripts/scenarios/auv_formation.py).

auv-leader-follower: leader on a steady turn, series chain lead -> f1 -> f2 and parallel pair lead -> f3,
lead -> f4, follower plants 25 % heavier and draggier than nominal, constant bounded disturbances tau_d.
Asserted (numbers measured at a 50 ms step, in the test names' order):

* rho -> delta and alpha -> 0 for every follower, series and parallel: over the last 50 s
  |[rho - delta, alpha]| <= 0.05 (the stated error set; measured 0.008 .. 0.012);
* with the NN compensation off (auv-leader-follower-no-nn, Gamma = 0) the error set is at least 3 times larger
  (measured 0.51 .. 0.72: the surge loop then needs a steady z1 = -(d11 u - w1) / k6 to produce the drag force) and W_hat stays 0;
* the k5 condition is checked at initialization (k5 = 9 > d22/m11 - U_r_max/delta = 8.2: refused).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

SCENARIOS = REPO_ROOT / "scenarios"
STEP = 0.05
FOLLOWERS = ["c1", "c2", "c3", "c4"]
DELTA = 1.0


def run(tmp: Path, name: str, params: dict[str, float] | None = None, ok: bool = True):
    ssd = SCENARIOS / f"{name}.ssd"
    if not ssd.is_file():
        pytest.fail(f"{ssd} does not exist: run python3 scripts/make-scenarios.py", pytrace=False)
    for fmu in ("leader_follower", "auv3"):
        require_dist_fmu(fmu)
    out = tmp / f"{name}.csv"
    args = ["run", ssd, "--step", STEP, "-o", out, "--record", "c*.rho*", "--record", "c*.alpha",
            "--record", "c*.W_hat_norm"]
    for k, v in (params or {}).items():
        args += ["--param", f"{k}={v}"]
    proc = run_tern(args, ok=ok)
    return (read_csv(out) if ok else None), proc


def error_set(res, t_from: float = 100.0) -> np.ndarray:
    late = res.time >= t_from
    return np.array([np.max(np.hypot(res[f"{c}.rho_bar"][late], res[f"{c}.alpha"][late])) for c in FOLLOWERS])


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("auv_formation")
    return run(tmp, "auv-leader-follower")[0], run(tmp, "auv-leader-follower-no-nn")[0]


def test_rho_to_delta_alpha_to_zero(runs):
    nn, _ = runs
    err = error_set(nn)
    print("error set with NN:", err)
    assert np.all(err <= 0.05), err
    late = nn.time >= 100.0
    for c in FOLLOWERS:
        assert np.all(np.abs(nn[f"{c}.rho"][late] - DELTA) <= 0.05)


def test_nn_off_error_set_is_larger(runs):
    nn, off = runs
    e_nn, e_off = error_set(nn), error_set(off)
    print("error set with NN:", e_nn, "without:", e_off)
    assert np.all(e_off >= 3.0 * e_nn), (e_nn, e_off)
    for c in FOLLOWERS:
        assert np.all(off[f"{c}.W_hat_norm"] == 0.0)
        assert nn[f"{c}.W_hat_norm"][-1] > 0.0


def test_k5_condition_checked(tmp_path):
    _, proc = run(tmp_path, "auv-leader-follower", {"c1.k5": 9.0}, ok=False)
    assert proc.returncode != 0
    assert "k5" in (proc.stdout + proc.stderr)
