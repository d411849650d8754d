"""System tests of the seed 001 scenarios (scripts/scenarios/seed001.py): the helix test of the first talk
(b_d = [0.4 t, 0.4 cos t, 0.6 sin t], b(0) = [0, 0.35, 0], Omega(0) = [0, 0, 1], m = 4.34 kg,
J = diag(0.0820, 0.0845, 0.1377)) run by ``tern`` at 1 kHz (Gauss-Seidel) with

* ``exponential_ft`` (first talk): exponential position tracking with thrust dynamic extension and
  finite-time angular-velocity tracking;
* ``finite_time`` (second talk): finite-time guidance (eq. 5-6), attitude from the thrust direction
  (eq. 7-8) and finite-time attitude tracking on TSO(3) (eq. 9-10).

The assertions here are the seed's own statements (initial state, the finite-time theorem's settling bound,
the flatness thrust, Gauss-Seidel = Jacobi, refused gains). The trajectories themselves (position, attitude,
thrust, torque at every step) and the convergence instants are compared with independent re-simulations of
the two talks' laws in tests/python/test_reference_seed001.py (tests/reference/); the bounds this file used to
carry (measured with the implementation itself) were replaced by that comparison (issue #12).
A missing tern binary or FMU fails the test with the command that builds it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from master_support import REPO_ROOT, Result, read_csv, require_dist_fmu, run_tern

SCENARIOS = REPO_ROOT / "scenarios"
BUILD = "scripts/build-fmus"


def scenario(name: str) -> Path:
    path = SCENARIOS / f"{name}.ssd"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run python3 scripts/make-scenarios.py", pytrace=False)
    return path


def run(name: str, controller: str, tmp_path: Path, record: list[str], params: list[str] = (),
        extra: list[str] = ()) -> Result:
    for fmu in ("multirotor", "reference", controller):
        require_dist_fmu(fmu)
    out = tmp_path / f"{name}.csv"
    args = ["run", scenario(name), "--step", "0.001", "-o", out]
    for r in record:
        args += ["--record", r]
    for p in params:
        args += ["--param", p]
    run_tern(args + list(extra), timeout=120)
    return read_csv(out)


def first_below(t: np.ndarray, x: np.ndarray, level: float) -> float:
    idx = np.flatnonzero(x < level)
    assert idx.size, f"never below {level:g} (minimum {x.min():.3e})"
    return float(t[idx[0]])


@pytest.fixture(scope="module")
def exponential(tmp_path_factory: pytest.TempPathFactory) -> Result:
    return run(
        "multirotor-exponential-helix",
        "exponential_ft",
        tmp_path_factory.mktemp("exp"),
        ["ctrl.e_b_norm", "ctrl.e_Omega_norm", "ctrl.V_rot", "ctrl.T_settle", "ctrl.f", "ctrl.f_dot", "quad.omega[*]",
         "quad.p[*]", "ref.p_d[*]"],
    )


@pytest.fixture(scope="module")
def finite(tmp_path_factory: pytest.TempPathFactory) -> Result:
    return run(
        "multirotor-finite-time-helix",
        "finite_time",
        tmp_path_factory.mktemp("ft"),
        ["ctrl.e_b_norm", "ctrl.att_err", "ctrl.V_rot", "ctrl.V_tr", "ctrl.e_Omega_norm", "ctrl.tau[*]", "ctrl.f",
         "quad.p[*]", "ref.p_d[*]"],
    )


def test_exponential_initial_state_is_the_seed_setup(exponential: Result) -> None:
    r = exponential
    assert r.time[0] == 0.0 and abs(r.time[-1] - 10.0) < 1e-9 and len(r) == 10001
    # b(0) - b_d(0) = [0, 0.35, 0] - [0, 0.4, 0]; Omega(0) = [0, 0, 1]; f(0) = m g (R(0) = I, a_d(0) has no
    # vertical component)
    assert abs(r["ctrl.e_b_norm"][0] - 0.05) < 1e-12
    assert np.allclose([r["quad.omega[1]"][0], r["quad.omega[2]"][0], r["quad.omega[3]"][0]], [0, 0, 1], atol=0)
    assert abs(r["ctrl.f"][0] - 4.34 * 9.81) < 1e-9


def test_exponential_angular_velocity_error_settles_within_the_finite_time_bound(exponential: Result) -> None:
    r = exponential
    t, e = r.time, r["ctrl.e_Omega_norm"]
    bound = r["ctrl.T_settle"][0]  # V_rot(0)^(1-1/p) / ((1-1/p) c^(1/p)), c = 2 lambda_min(L)/lambda_max(J)
    settle = first_below(t, e, 1e-3)
    # the theorem's bound (V_rot(0), L, J, p of the scenario; the reference recomputes it from the seed)
    assert 0.1 < bound < 1.0, bound
    assert settle <= bound, f"|e_Omega| < 1e-3 rad/s first at {settle:.3f} s, bound {bound:.3f} s"
    # "yaw rate stabilized to zero": Omega^d has no third component, so once e_Omega vanishes omega_3 does;
    # below the 1e-3 rad/s settling level from the bound on
    assert np.abs(r["quad.omega[3]"][t >= bound]).max() < 1e-3


def test_exponential_position_error_converges(exponential: Result) -> None:
    r = exponential
    t, eb = r.time, r["ctrl.e_b_norm"]
    # the vehicle starts at rest while the reference moves at 0.72 m/s: the error first grows, then decays
    # with the roots -2, -2 +- i of eq. (3): the envelope falls by exp(-2 x 3) = 2.5e-3 from 2 s to 5 s (within
    # a factor 2.5 either way for the polynomial factor and the phase of the oscillation; measured 2.8e-3)
    assert eb[(t > 0.5) & (t < 1.5)].max() > 0.2
    env = lambda a, b: eb[(t >= a) & (t < b)].max()  # noqa: E731
    assert np.exp(-6.0) / 2.5 < env(4.5, 5.5) / env(1.5, 2.5) < 2.5 * np.exp(-6.0)
    # the controller's error is the plant's position against the reference's
    p = np.stack([r[f"quad.p[{i}]"] for i in (1, 2, 3)], axis=1)
    pd = np.stack([r[f"ref.p_d[{i}]"] for i in (1, 2, 3)], axis=1)
    assert np.max(np.abs(np.linalg.norm(p - pd, axis=1) - eb)) < 1e-12


def test_finite_time_attitude_error_vanishes_in_finite_time(finite: Result) -> None:
    r = finite
    t, vrot = r.time, r["ctrl.V_rot"]
    # finite-time signature of eq. (12)'s V_rot: every further two decades take less time than the previous
    # two (an exponential decay would take equal times); measured durations 0.17, 0.07, 0.03, 0.02 s
    crossings = [first_below(t, vrot, lv) for lv in (1e-2, 1e-4, 1e-6, 1e-8, 1e-10)]
    durations = np.diff(crossings)
    assert np.all(np.diff(durations) <= 2e-3), durations


def test_finite_time_position_error_vanishes(finite: Result) -> None:
    r = finite
    # V_tr of eq. (11) is 1/2 (k |b~|^2 + |v~ + k z|^2): the diagnostic and the position error agree
    eb, vtr = r["ctrl.e_b_norm"], r["ctrl.V_tr"]
    assert np.all(vtr >= 0.5 * eb ** 2 - 1e-15)
    p = np.stack([r[f"quad.p[{i}]"] for i in (1, 2, 3)], axis=1)
    pd = np.stack([r[f"ref.p_d[{i}]"] for i in (1, 2, 3)], axis=1)
    assert np.max(np.abs(np.linalg.norm(p - pd, axis=1) - eb)) < 1e-12


def test_finite_time_thrust_is_the_flatness_thrust(finite: Result) -> None:
    r = finite
    t = r.time
    # on track the thrust is m |g e3 - a_d| of the helix, in [4.34 (9.81 - 0.6), 4.34 (9.81 + 0.6)] N
    f = r["ctrl.f"][t >= 3.0]
    assert f.min() > 4.34 * (9.81 - 0.6) - 0.1 and f.max() < 4.34 * (9.81 + 0.6) + 0.1


def test_gain_conditions_are_refused_by_tern(tmp_path: Path) -> None:
    # an exponent outside (1, 2) makes the controller refuse to initialize (fmi2Error): tern fails, naming it
    for fmu in ("multirotor", "reference", "exponential_ft", "finite_time"):
        require_dist_fmu(fmu)
    for name, param in (("multirotor-exponential-helix", "ctrl.lambda=0"),
                        ("multirotor-finite-time-helix", "ctrl.P[2,2]=-1")):
        proc = run_tern(["run", scenario(name), "--stop-time", "0.01", "-o", tmp_path / "x.csv", "--param", param],
                        ok=False)
        text = proc.stdout + proc.stderr
        assert "ctrl" in text and ("lambda" in text or "positive definite" in text), text


def test_gauss_seidel_pairs_plant_and_reference_at_the_same_instant(finite: Result, tmp_path: Path) -> None:
    # The scenario declares the plant before the controller so that the default Gauss-Seidel run
    # equals a Jacobi run (every component steps from the same exchanged values): the controller
    # never pairs the reference at t + h with the plant at t (see scripts/scenarios/seed001.py).
    jac = run("multirotor-finite-time-helix", "finite_time", tmp_path, ["ctrl.e_b_norm", "ctrl.att_err"],
              extra=["--algorithm", "jacobi"])
    for name in ("ctrl.e_b_norm", "ctrl.att_err"):
        assert np.array_equal(jac[name], finite[name]), name
