"""System tests of the leader-follower formation of seed 003 sec. 4.1 (leader_follower controller on auv3
plants; scenarios written by scripts/scenarios/auv_formation.py).

auv-leader-follower: leader on a steady turn, series chain lead -> f1 -> f2 and parallel pair lead -> f3,
lead -> f4, follower plants 25 % heavier and draggier than nominal, constant bounded disturbances tau_d,
RBF-NN compensation on (Gamma = 5); auv-leader-follower-no-nn: the same with Gamma = 0. 150 s at 50 ms.

Both runs are compared row by row with tests/reference/leader_follower.py, which re-writes the law from seed
003 sec. 4.1 and the leader_follower FMU's documentation (the k5 sign and the rho_bar cos(alpha) cross term
where the FMU departs from the seed, the network the seed leaves open) and the auv3 plant from the seed's
equations (numpy + scipy, no project code: DOP853 at rtol 1e-11, tau held over each step, W_hat and the
dirty-derivative filters advanced from the plant outputs the Gauss-Seidel step hands the controllers).

Stated tolerances (whole run, every communication point, every vehicle): positions 3e-8 m, headings 3e-8
rad, body velocities 2e-7 (m/s, rad/s), rho and alpha 3e-8, tau 3e-7 (N, N m), |W_hat| 5e-8. Measured (NN on;
NN off is 2x closer): 2.9e-9 m, 2.2e-9 rad, 1.6e-8, rho 1.9e-9, alpha 2.4e-9, tau 2.8e-8, |W_hat| 5.0e-9.
All of it is the plants' RK4 at h_max = 10 ms: with h_max = 2.5 ms the velocities come 250x closer (the 4th
power of 4; test_the_residual_is_the_plants_integrator). The tolerances leave 10x margin and are 6 orders of
magnitude below the 11 cm that a distance gain k5 misread by 10 % makes (test_a_misread_gain_is_caught).

Headline figures, computed from both runs and asserted equal to 1e-7: the error set max |(rho - delta, alpha)|
over the last 50 s per follower, 0.0095, 0.0110, 0.0084, 0.0119 with the network and 0.576, 0.665, 0.511, 0.720
without (README: <= 0.012; 0.51-0.72). Asserted from the model: the leader's steady turn equals the closed-form
equilibrium of its (nominal) equations under tau = [1.72, 0, 0.02] (u, v, r = 0.50056 m/s, -1.28 mm/s,
0.023572 rad/s, radius 21.2 m); with Gamma = 0 W_hat stays 0; the k5 condition is refused at initialization.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import fsolve

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

sys.path.insert(0, str(REPO_ROOT / "tests" / "reference"))
import leader_follower as ref  # noqa: E402

SCENARIOS = REPO_ROOT / "scenarios"
STEP = 0.05
FOLLOWERS = ["c1", "c2", "c3", "c4"]
VEHICLES = list(ref.NAMES)
TOL = {"p": 3e-8, "psi": 3e-8, "nu": 2e-7, "rho": 3e-8, "alpha": 3e-8, "tau": 3e-7, "W_norm": 5e-8}


def run(tmp: Path, name: str, params: dict[str, float] | None = None, ok: bool = True):
    ssd = SCENARIOS / f"{name}.ssd"
    if not ssd.is_file():
        pytest.fail(f"{ssd} does not exist: run python3 scripts/make-scenarios.py", pytrace=False)
    for fmu in ("leader_follower", "auv3"):
        require_dist_fmu(fmu)
    out = tmp / f"{name}.csv"
    args = ["run", ssd, "--step", STEP, "-o", out]
    for k, v in (params or {}).items():
        args += ["--param", f"{k}={v}"]
    proc = run_tern(args, ok=ok)
    return (read_csv(out) if ok else None), proc


def deviations(res, s) -> dict[str, float]:
    n = len(s["t"])
    d = {key: 0.0 for key in TOL}

    def worst(key, x):
        d[key] = max(d[key], float(np.max(np.abs(x))))
    for i, v in enumerate(VEHICLES):
        x = s["x"][:n, i]
        worst("p", np.column_stack([res[f"{v}.p[1]"][:n], res[f"{v}.p[2]"][:n]]) - x[:, :2])
        worst("psi", (res[f"{v}.euler[3]"][:n] - x[:, 2] + math.pi) % (2 * math.pi) - math.pi)
        worst("nu", np.column_stack([res[f"{v}.nu[{j}]"][:n] for j in (1, 2, 6)]) - x[:, 3:])
    for i, c in enumerate(FOLLOWERS):
        worst("rho", res[f"{c}.rho"][:n] - s["rho"][:n, i])
        worst("alpha", res[f"{c}.alpha"][:n] - s["alpha"][:n, i])
        worst("tau", np.column_stack([res[f"{c}.tau[1]"][:n], res[f"{c}.tau[6]"][:n]]) - s["tau"][:n, i])
        worst("W_norm", res[f"{c}.W_hat_norm"][:n] - s["W_norm"][:n, i])
    return d


def error_set(t, rho_bar, alpha, t_from: float = 100.0) -> np.ndarray:
    late = t >= t_from - 1e-9
    return np.max(np.hypot(rho_bar[late], alpha[late]), axis=0)


def tern_error_set(res) -> np.ndarray:
    return error_set(res.time, np.column_stack([res[f"{c}.rho_bar"] for c in FOLLOWERS]),
                     np.column_stack([res[f"{c}.alpha"] for c in FOLLOWERS]))


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("auv_formation")
    return run(tmp, "auv-leader-follower")[0], run(tmp, "auv-leader-follower-no-nn")[0]


@pytest.fixture(scope="module")
def references(runs):
    nn, off = runs
    s_nn = ref.simulate(float(nn.time[-1]), STEP)
    s_off = ref.simulate(float(off.time[-1]), STEP, k=ref.misread(gamma=0.0))
    assert np.allclose(s_nn["t"], nn.time, rtol=0, atol=1e-9)
    return s_nn, s_off


def check(d, what):
    print(f"\n{what}: max |tern - reference| over 150 s: " + ", ".join(f"{k} {v:.1e}" for k, v in d.items()))
    for k, tol in TOL.items():
        assert d[k] <= tol, f"{what}: {k} differs from the reference by {d[k]:.3e} (> {tol:.0e})"


def test_the_run_equals_the_reference(runs, references):
    check(deviations(runs[0], references[0]), "NN on")


def test_the_run_without_the_network_equals_the_reference(runs, references):
    check(deviations(runs[1], references[1]), "NN off")


def test_the_residual_is_the_plants_integrator(runs, references, tmp_path):
    """The difference is the plants' RK4 (h_max = 10 ms, the reference integrates at rtol 1e-11): with a 4x
    shorter internal step the velocities come more than 50x closer (measured 250x)."""
    fine, _ = run(tmp_path, "auv-leader-follower", {f"{v}.h_max": 0.0025 for v in VEHICLES})
    coarse, refined = deviations(runs[0], references[0]), deviations(fine, references[0])
    print(f"\n|nu - nu_ref|: h_max 10 ms {coarse['nu']:.2e}, 2.5 ms {refined['nu']:.2e}; tau {coarse['tau']:.2e}, "
          f"{refined['tau']:.2e}")
    assert refined["nu"] < coarse["nu"] / 50 and refined["tau"] < coarse["tau"] / 50


def test_a_misread_gain_is_caught(runs):
    """The comparison can fail: the reference with k5 10 % off (0.55 1/s) is centimetres away."""
    s = ref.simulate(float(runs[0].time[-1]), STEP, k=ref.misread(k5=0.55))
    d = deviations(runs[0], s)
    print(f"\ntern (k5 = 0.5) against the reference with k5 = 0.55: max |dp| = {d['p'] * 100:.2f} cm")
    assert d["p"] > 1e5 * TOL["p"]


def test_headline_figures_equal_the_reference(runs, references):
    """max |(rho - delta, alpha)| over the last 50 s, per follower, from both runs: <= 0.012 with the network,
    0.51 .. 0.72 without (the surge loop then needs a steady z1 to produce the drag force)."""
    out = {}
    for (res, s), what in zip(zip(runs, references), ("NN on", "NN off")):
        tern = tern_error_set(res)
        other = error_set(s["t"], s["rho_bar"], s["alpha"])
        print(f"\nerror set {what}: tern {np.round(tern, 5)}, reference {np.round(other, 5)}")
        assert tern == pytest.approx(other, abs=1e-7), what
        out[what] = other
    assert np.all(out["NN on"] <= 0.012), out["NN on"]
    assert np.all((out["NN off"] >= 0.51) & (out["NN off"] <= 0.721)), out["NN off"]
    assert np.all(out["NN off"] >= 3.0 * out["NN on"])
    late = runs[0].time >= 100.0
    for c in FOLLOWERS:
        assert np.all(np.abs(runs[0][f"{c}.rho"][late] - 1.0) <= 0.012)


def test_leader_turns_at_the_closed_form_equilibrium(runs):
    """The leader (nominal data, tau1 = 1.72 N, tau2 = 0.02 N m held, no disturbance) settles on the
    equilibrium u' = v' = r' = 0 of seed 003 sec. 4.1's equations, solved here."""
    m11, m22, m33, d11, d22, d33 = ref.NOMINAL

    def f(x):
        u, v, r = x
        return [m22 * v * r - d11 * u + 1.72, -m11 * u * r - d22 * v, (m11 - m22) * u * v - d33 * r + 0.02]
    eq = fsolve(f, [0.5, 0.0, 0.02], xtol=1e-14)
    print(f"\nleader equilibrium u, v, r = {eq}, radius {eq[0] / eq[2]:.2f} m")
    for res in runs:
        late = res.time >= 20.0
        for j, k in ((1, 0), (2, 1), (6, 2)):
            assert np.all(np.abs(res[f"lead.nu[{j}]"][late] - eq[k]) <= 1e-9)


def test_nn_off_keeps_the_weights_at_zero(runs):
    nn, off = runs
    for c in FOLLOWERS:
        assert np.all(off[f"{c}.W_hat_norm"] == 0.0)
        assert nn[f"{c}.W_hat_norm"][-1] > 0.0


def test_k5_condition_checked(tmp_path):
    """k5 = 9 > d22/m11 - U_r_max/delta = 12.99/1.412 - 1 = 8.2: refused."""
    _, proc = run(tmp_path, "auv-leader-follower", {"c1.k5": 9.0}, ok=False)
    assert proc.returncode != 0
    assert "k5" in (proc.stdout + proc.stderr)
