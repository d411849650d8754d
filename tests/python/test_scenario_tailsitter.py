"""System tests of the tail-sitter scenarios (seed 000: geometric tracking control of an
axis-symmetric thrust-vectored rigid body), run by `tern` on scenarios/tailsitter-*.ssd.

tailsitter-inverted-recovery
    The thrust axis q = -R e3 starts 172 degrees from the commanded axis q_d(0) (Psi(0) =
    2 (1 - cos 86 deg) = 1.8605) with a spin of 3 rad/s about the symmetry axis and the hover
    target 1.5 m north, 1 m west and 0.5 m above. Asserted: Psi stays below 2 and goes to 0;
    Omega3 decays at least as fast as exp(-k3 t / J2) (eq. 29); the position error converges
    exponentially, its rate fitted on the last 4 s within 5 % of min(k2, k1/(m k2)) = 2 1/s, the
    slower root of the linear-region error dynamics of eq. (26); the thrust magnitude (command and
    applied) stays within f_max at all times; the 45 degree vectoring limit is reached only while the
    body is still turned more than about 120 degrees away (Psi > 1.5), never afterwards.

tailsitter-aggressive
    A figure-eight of 4 m x 2 m at up to 4.5 m/s and 10.2 m/s2 (about 46 degrees of tilt), two loops
    from hover to hover, compared row by row with the independent re-simulation
    tests/reference/tailsitter.py (seed 000's law and the plant's documented eq. (1), numpy + scipy,
    DOP853 at rtol 1e-10, the stateless controller's output held over each 1 ms communication step as
    tern's Gauss-Seidel step does, plant first).

    Stated tolerances (whole run, every communication point): |p - p_ref| <= 1e-10 m, R entries within
    1e-10, Omega within 1e-9 rad/s, the commanded thrust vector within 1e-9 N, tau within 1e-12 N m, Psi
    and the tracking errors |y - y_d|, |p - x_d| within 1e-10 (m). Measured: p 1.1e-12 m, R 6.0e-13,
    Omega 2.7e-12 rad/s, f 8.9e-12 N, Psi 3.8e-15, errors 1.1e-12 m. What remains is the plant's
    integrator (RKMK4 at h_max = 1 ms against DOP853): the tolerances leave about 100x margin for libm
    differences and are 5 orders of magnitude below the 17 um a gain misread by 10 % makes
    (test_aggressive_misread_gain_is_caught). A bound on the tracking error would not see that misread:
    it moves the peak error by 5 % (0.263 to 0.251 mm).

    Headline figures, computed from both runs: the peak Huygens-point error |y - y_d| (0.263 mm) and
    centre-of-mass error |p - x_d| (0.266 mm; x_d the centre of mass that goes with y_d by flatness).
    What follows from the model: the start is on the reference with zero errors (q = q_d, e_Omega = 0)
    and the feedforward is exact, so in continuous time the error stays 0; all of it is the hold of the
    command over the step, first order in h: at h = 0.5 ms tern and the reference both halve it (ratio
    0.500 +- 0.02, measured 0.5003), and they agree there too. No thrust or vectoring saturation
    (f_max = 36.8 N, 45 deg; peak 22.0 N) and Omega3 = 0 (eq. 29 with Omega3(0) = 0).

Defaults of the FMUs (m = 1.5 kg, J1 = 0.02, J2 = 0.01 kg m2, r = 0.1 m, k1 = 9 N/m, k2 = 3 1/s,
k3 = 0.05 N m s, f_max = 36.8 N, delta_max = 45 degrees) are restated here; the scenarios keep them.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

sys.path.insert(0, str(REPO_ROOT / "tests" / "reference"))
import tailsitter as ref  # noqa: E402

SCENARIOS = REPO_ROOT / "scenarios"
MASS, J1, J2, R_ARM = 1.5, 0.02, 0.01, 0.1
K1, K2, K3 = 9.0, 3.0, 0.05
F_MAX, DELTA_MAX = 36.8, math.radians(45.0)
T_MIN, T_MAX = 2.0, 30.0
L_HUYGENS = J1 / (R_ARM * MASS)
STEP = 1e-3


def run_scenario(name: str, tmp: Path, step: float = STEP, stop: float | None = None):
    for fmu in ("tailsitter", "tailsitter_geometric", "reference", "figure_eight"):
        require_dist_fmu(fmu)
    ssd = SCENARIOS / f"{name}.ssd"
    if not ssd.is_file():
        pytest.fail(f"{ssd} does not exist: run python3 scripts/make-scenarios.py", pytrace=False)
    out = tmp / f"{name}-{step:g}.csv"
    extra = [] if stop is None else ["--stop-time", stop]
    run_tern(["run", ssd, "--step", step, *extra, "-o", out], timeout=120)
    return read_csv(out)


def vec(res, name: str) -> np.ndarray:
    return np.stack([res[f"{name}[{i}]"] for i in (1, 2, 3)], axis=1)


def norm(a: np.ndarray) -> np.ndarray:
    return np.linalg.norm(a, axis=1)


@pytest.fixture(scope="module")
def recovery(tmp_path_factory):
    return run_scenario("tailsitter-inverted-recovery", tmp_path_factory.mktemp("tailsitter"))


@pytest.fixture(scope="module")
def aggressive(tmp_path_factory):
    return run_scenario("tailsitter-aggressive", tmp_path_factory.mktemp("tailsitter"))


@pytest.fixture(scope="module")
def aggressive_ref(aggressive):
    s = ref.simulate(float(aggressive.time[-1]), STEP)
    assert np.allclose(s["t"], aggressive.time, rtol=0, atol=1e-9)
    return s


# ---------------------------------------------------------------------------------------------
# inverted recovery


def test_recovery_starts_near_the_antipode_inside_eq_22(recovery):
    psi0 = recovery["ctrl.psi"][0]
    assert psi0 == pytest.approx(2.0 * (1.0 - math.cos(math.radians(86.0))), abs=1e-9)
    # eq. (22) in its squared form: |e_Omega(0)|^2 < 2 alpha (2 - Psi(0)), alpha = 50
    e_omega0 = math.hypot(recovery["ctrl.e_omega[1]"][0], recovery["ctrl.e_omega[2]"][0])
    assert e_omega0 ** 2 < 2.0 * 50.0 * (2.0 - psi0)
    # the Huygens point output is p + l q with the thrust axis q = -R e3
    y = vec(recovery, "plant.p") + L_HUYGENS * vec(recovery, "plant.axis")
    assert np.max(norm(y - vec(recovery, "plant.y"))) < 1e-12


def test_recovery_psi_stays_below_2_and_converges(recovery):
    t, psi = recovery.time, recovery["ctrl.psi"]
    print(f"\nPsi: max {psi.max():.6f}, {psi[np.searchsorted(t, 1.0)]:.3e} at 1 s, {psi[-1]:.3e} at {t[-1]:.0f} s")
    assert psi.max() < 2.0
    assert np.all(psi[t >= 2.0] < 1e-5)
    assert psi[-1] < 1e-12
    assert not np.any(recovery["ctrl.antipodal"])


def test_recovery_axial_spin_decays_at_least_at_k3_over_j2(recovery):
    # eq. (29): J2 Omega3' = -(k3 + k4 (|U|^2 + Delta)) Omega3, so |Omega3| <= |Omega3(0)| exp(-k3 t/J2)
    t, w3 = recovery.time, recovery["plant.omega[3]"]
    assert w3[0] == 3.0
    bound = 3.0 * np.exp(-K3 / J2 * t)
    assert np.all(np.abs(w3) <= bound * (1.0 + 1e-6) + 1e-15)
    assert np.all(np.diff(np.abs(w3)) <= 0.0)
    assert abs(w3[-1]) < 1e-20


def test_recovery_position_error_converges_exponentially(recovery):
    t, e = recovery.time, recovery["ctrl.e_p_norm"]
    window = t >= 8.0
    slope, intercept = np.polyfit(t[window], np.log(e[window]), 1)
    fit = np.exp(intercept + slope * t[window])
    r2 = 1.0 - np.sum((np.log(e[window]) - np.log(fit)) ** 2) / np.sum((np.log(e[window]) - np.log(e[window]).mean()) ** 2)
    expect = min(K2, K1 / (MASS * K2))
    print(f"\nposition error: max {e.max():.3f} m, {e[-1]:.3e} m at {t[-1]:.0f} s; fitted rate {-slope:.4f} 1/s "
          f"on [8, 12] s (R^2 = {r2:.6f}) vs min(k2, k1/(m k2)) = {expect} 1/s")
    assert -slope == pytest.approx(expect, rel=0.05)
    assert r2 > 0.999
    assert e[-1] < 1e-4
    # the Huygens-point error converges alike
    assert recovery["ctrl.e_y_norm"][-1] < 1e-4


def test_recovery_thrust_within_its_bound_at_all_times(recovery):
    f_cmd = norm(vec(recovery, "ctrl.f"))
    f_app = recovery["plant.f_norm"]
    print(f"\nthrust: commanded max {f_cmd.max():.2f} N, applied max {f_app.max():.2f} N, f_max {F_MAX} N; "
          f"T in [{recovery['ctrl.T'].min():.2f}, {recovery['ctrl.T'].max():.2f}] N")
    assert f_cmd.max() <= F_MAX
    assert f_app.max() <= F_MAX
    assert not np.any(recovery["plant.sat_thrust"])
    assert recovery["ctrl.T"].min() >= T_MIN and recovery["ctrl.T"].max() <= T_MAX
    # the vane limit: only at the start, while the thrust axis is still turned far away
    clipped = recovery["plant.sat_angle"] > 0
    t = recovery.time
    if np.any(clipped):
        print(f"vectoring angle clipped at 45 deg until t = {t[clipped].max():.3f} s, while Psi > {recovery['ctrl.psi'][clipped].min():.3f}")
        assert t[clipped].max() < 0.15
        assert recovery["ctrl.psi"][clipped].min() > 1.5
    assert np.all(recovery["plant.delta_applied"] <= DELTA_MAX + 1e-12)


# ---------------------------------------------------------------------------------------------
# aggressive figure-eight


AGG_TOL = {"p": 1e-10, "R": 1e-10, "omega": 1e-9, "f": 1e-9, "tau": 1e-12, "psi": 1e-10, "e_y": 1e-10,
           "e_p": 1e-10}


def deviations(res, s) -> dict[str, float]:
    """Largest |tern - reference| over the rows both have."""
    n = len(s["t"])
    R = np.stack([np.column_stack([res[f"plant.R[{i},{j}]"][:n] for j in (1, 2, 3)]) for i in (1, 2, 3)], axis=1)
    pairs = {"p": (vec(res, "plant.p")[:n], s["p"]), "R": (R, s["R"]), "omega": (vec(res, "plant.omega")[:n], s["omega"]),
             "f": (vec(res, "ctrl.f")[:n], s["f"]), "tau": (res["ctrl.tau"][:n], s["tau"]),
             "psi": (res["ctrl.psi"][:n], s["psi"]), "e_y": (res["ctrl.e_y_norm"][:n], s["e_y"]),
             "e_p": (res["ctrl.e_p_norm"][:n], s["e_p"])}
    return {k: float(np.abs(a - b).max()) for k, (a, b) in pairs.items()}


def check_against_reference(what, res, s):
    d = deviations(res, s)
    print(f"\n{what}: max |tern - reference| over {s['t'][-1]:.3f} s: " + ", ".join(f"{k} {v:.1e}" for k, v in d.items()))
    for k, tol in AGG_TOL.items():
        assert d[k] <= tol, f"{what}: {k} differs from the reference by {d[k]:.3e} (> {tol:.0e})"


def test_aggressive_reference_is_aggressive(aggressive, aggressive_ref):
    speed = norm(vec(aggressive, "ref.v_d"))
    acc = norm(vec(aggressive, "ref.a_d"))
    tilt = np.degrees(np.arccos(np.clip(-aggressive["plant.axis[3]"], -1.0, 1.0)))
    rates = np.hypot(aggressive["plant.omega[1]"], aggressive["plant.omega[2]"])
    print(f"\nfigure-eight: max speed {speed.max():.2f} m/s, max acceleration {acc.max():.2f} m/s2, "
          f"max tilt {tilt.max():.1f} deg, max |Omega_12| {rates.max():.2f} rad/s")
    # the figure_eight FMU's documented trajectory: peak speed w sqrt(a^2 + 4 b^2) = 1.6 sqrt(8) = 4.53 m/s
    # at the crossing, cross acceleration 4 b w^2 = 10.24 m/s2 at the tips (with a w^2 along)
    assert speed.max() == pytest.approx(1.6 * math.sqrt(8.0), rel=1e-6)
    assert acc.max() > 4.0 * 1.6**2
    assert tilt.max() > 40.0
    assert aggressive.time[-1] == pytest.approx(4.0 * math.pi / 1.6 + 2.5 + 1.5, abs=1e-3)  # 1.5 s of hover after
    pd = np.array([ref.Eight().derivatives(t)[1] for t in aggressive.time[::250]])
    assert np.abs(pd - vec(aggressive, "ref.v_d")[::250]).max() < 1e-12


def test_aggressive_equals_the_reference(aggressive, aggressive_ref):
    check_against_reference("tailsitter-aggressive", aggressive, aggressive_ref)


def test_aggressive_headline_errors_equal_the_reference(aggressive, aggressive_ref):
    e_y, e_p = aggressive["ctrl.e_y_norm"], aggressive["ctrl.e_p_norm"]
    s = aggressive_ref
    off = norm(vec(aggressive, "plant.p") - vec(aggressive, "ref.p_d"))
    print(f"\ntracking (tern, reference): max |y - y_d| {e_y.max() * 1e3:.4f}, {s['e_y'].max() * 1e3:.4f} mm; "
          f"max |p - x_d| {e_p.max() * 1e3:.4f}, {s['e_p'].max() * 1e3:.4f} mm (the centre of mass is up to "
          f"{off.max() * 1e3:.1f} mm from p_d, by the flatness map); max Psi {aggressive['ctrl.psi'].max():.2e}, "
          f"{s['psi'].max():.2e}")
    assert e_y.max() == pytest.approx(s["e_y"].max(), rel=1e-6)
    assert e_p.max() == pytest.approx(s["e_p"].max(), rel=1e-6)
    # the start is on the reference: zero errors, q = q_d
    assert e_y[0] == 0.0 and s["e_y"][0] == 0.0 and aggressive["ctrl.psi"][0] == 0.0


def test_aggressive_error_is_the_hold_of_the_command(aggressive, aggressive_ref, tmp_path):
    """Zero initial errors and exact feedforward: the continuous closed loop tracks exactly, so the
    error is the sample-and-hold's, first order in h. At h/2 (first 4 s, which hold the peak) tern and
    the reference halve it, and they agree at that step too."""
    half = run_scenario("tailsitter-aggressive", tmp_path, step=STEP / 2, stop=4.0)
    s_half = ref.simulate(4.0, STEP / 2)
    check_against_reference("tailsitter-aggressive at h = 0.5 ms", half, s_half)
    n = np.searchsorted(aggressive.time, 4.0 + 1e-9)
    ratio = (half["ctrl.e_y_norm"].max() / aggressive["ctrl.e_y_norm"][:n].max(),
             s_half["e_y"].max() / aggressive_ref["e_y"][:n].max())
    print(f"peak |y - y_d| at 0.5 ms over 1 ms (tern, reference): {ratio[0]:.4f}, {ratio[1]:.4f}")
    assert aggressive["ctrl.e_y_norm"][:n].max() == pytest.approx(aggressive["ctrl.e_y_norm"].max(), rel=1e-12)
    for r in ratio:
        assert r == pytest.approx(0.5, abs=0.02)


def test_aggressive_misread_gain_is_caught(aggressive):
    """The comparison can fail: the reference with k1 10 % off (9.9 N/m) is micrometres away from the
    scenario within 4 s, 5 orders of magnitude above the tolerance; its peak error moves by only 5 %."""
    s = ref.simulate(4.0, STEP, P=ref.misread(k1=1.1 * K1))
    d = deviations(aggressive, s)
    n = len(s["t"])
    print(f"\ntern (k1 = 9) against the reference with k1 = 9.9: max |dp| over 4 s = {d['p'] * 1e6:.2f} um; "
          f"peak |y - y_d| {aggressive['ctrl.e_y_norm'][:n].max() * 1e3:.4f} vs {s['e_y'].max() * 1e3:.4f} mm")
    assert d["p"] > 1e4 * AGG_TOL["p"]
    assert d["p"] > 1e-5


def test_aggressive_flight_stays_within_the_thrust_limits(aggressive, aggressive_ref):
    f = aggressive["plant.f_norm"]
    delta = aggressive["plant.delta_cmd"]
    print(f"\nthrust up to {f.max():.2f} N (f_max {F_MAX}), vectoring up to {np.degrees(delta.max()):.2f} deg (limit 45)")
    assert not np.any(aggressive["plant.sat_thrust"]) and not np.any(aggressive["plant.sat_angle"])
    assert f.max() < F_MAX and delta.max() < DELTA_MAX
    # the reference's projection onto the admissible set changed nothing either
    assert np.array_equal(aggressive_ref["f"], aggressive_ref["f_applied"])
    # eq. (29) with Omega3(0) = 0: tau = 0 and Omega3 = 0 throughout
    # (up to rounding: the gyroscopic term J1 (Omega1 Omega2 - Omega2 Omega1) vanishes only to the last bit)
    assert np.max(np.abs(aggressive["plant.omega[3]"])) < 1e-15 and np.max(np.abs(aggressive["ctrl.tau"])) < 1e-15
