"""System tests of the 2-D Serret-Frenet path following of seed 003 sec. 3.2 (sf_path controller, path
FMU, auv3 plant; scenarios written by scripts/scenarios/auv_path.py).

Controller defaults: u_d = 0.5 m/s, k_tau = 1, k_n = 0.5, k_u = 1, k_R = 3, k_Psi = 2 (Psi_e modes -1, -2).
Asserted:

* auv-path-line and auv-path-circle (no current): with plant and law matched exactly, u_e and Psi_e follow
  their closed-loop error dynamics u_e' = -k_u u_e and Psi_e'' + k_R Psi_e' + k_Psi Psi_e = 0 from their
  initial values (u_e(0), Psi_e(0), Omega_e(0) = Psi_e'(0)): at a 5 ms step within 1e-3 m/s and 3e-3 rad
  (measured 4.4e-4 / 1.2e-3 on the line, 2.7e-4 / 6.6e-4 on the circle); the residual is the zero-order hold
  of X and N over a step and halves with the step (ratio 1.8..2.2);
* tau_e, n_e -> 0: |tau_e|, |n_e| < 1e-4 m at the end (line 60 s: 7e-6 m; circle 120 s: 1e-12 m), and
  u -> u_d (|u_e| < 1e-9 m/s at the end);
* the path FMU moves at the commanded speed: varpi' speed = U_p, and on the circle p_d stays on the circle;
* auv-path-circle-current (0.3 m/s current north, no current compensation, controller reading the
  water-relative velocity): the whole 400 s trajectory agrees with the independent re-simulation
  tests/reference/sf_path_current.py (plant, path and law from their documentation, law held over each 5 ms
  step): positions and heading within 1e-8 m / rad, n_e, tau_e within 1e-8 m, u_e within 1e-9 m/s (measured
  9e-11 m, 8e-11 m, 2e-11 m, 1e-11 m/s); n_max = max |n_e| and tau_max = max |tau_e| after 50 s agree to
  1e-8 m (1.892 m and 0.312 m in both); u_r -> u_d; a 10 % misread k_n moves the vehicle by 0.41 m and is
  caught. The quasi-static offset tan(asin(0.3/0.5))/k_n = 1.5 m is not asserted: n_e oscillates about
  it over the lap (the current's direction relative to the path turns), and no tolerance for the peak is derived;
* the gain condition k_tau > U_d k_n is checked at initialization (k_tau = 0.2: refused naming k_tau and k_n);
* --plot draws the path and the vehicle.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

SCENARIOS = REPO_ROOT / "scenarios"
STEP = 0.005
K_U, K_R, K_PSI = 1.0, 3.0, 2.0
U_D, K_N, RADIUS = 0.5, 0.5, 15.0
RECORD = ["ctrl.*", "path.varpi*", "path.speed", "path.p_d[*]", "auv.p[*]", "auv.euler[3]", "auv.nu*"]


def run(tmp: Path, name: str, step: float = STEP, params: dict[str, float] | None = None, ok: bool = True,
        extra: list[str] | None = None):
    ssd = SCENARIOS / f"{name}.ssd"
    if not ssd.is_file():
        pytest.fail(f"{ssd} does not exist: run python3 scripts/make-scenarios.py", pytrace=False)
    for fmu in ("path", "sf_path", "auv3"):
        require_dist_fmu(fmu)
    out = tmp / f"{name}-{step}.csv"
    args = ["run", ssd, "--step", step, "-o", out]
    for r in RECORD:
        args += ["--record", r]
    for k, v in (params or {}).items():
        args += ["--param", f"{k}={v}"]
    proc = run_tern(args + (extra or []), ok=ok)
    return (read_csv(out) if ok else None), proc


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("auv_path")
    return {
        "line": run(tmp, "auv-path-line")[0],
        "line-fine": run(tmp, "auv-path-line", step=STEP / 2)[0],
        "circle": run(tmp, "auv-path-circle")[0],
        "current": run(tmp, "auv-path-circle-current")[0],
    }


def psi_closed(p0: float, w0: float, t: np.ndarray) -> np.ndarray:
    """Psi_e of Psi_e'' + k_R Psi_e' + k_Psi Psi_e = 0 (roots -1, -2) from Psi_e(0), Psi_e'(0)."""
    d = math.sqrt(K_R**2 - 4 * K_PSI)
    l1, l2 = (-K_R + d) / 2, (-K_R - d) / 2
    c2 = (w0 - l1 * p0) / (l2 - l1)
    return (p0 - c2) * np.exp(l1 * t) + c2 * np.exp(l2 * t)


def closed_form_errors(res) -> tuple[float, float]:
    t, ue, pe, we = res.time, res["ctrl.u_e"], res["ctrl.Psi_e"], res["ctrl.Omega_e"]
    assert abs(ue[0]) > 0.1 and abs(pe[0]) > 0.3, "the run must start with surge and heading errors"
    return (float(np.max(np.abs(ue - ue[0] * np.exp(-K_U * t)))),
            float(np.max(np.abs(pe - psi_closed(pe[0], we[0], t)))))


@pytest.mark.parametrize("name", ["line", "circle"])
def test_errors_follow_the_closed_loop_prediction(runs, name):
    eu, ep = closed_form_errors(runs[name])
    assert eu < 1e-3, f"{name}: u_e differs from u_e(0) exp(-k_u t) by {eu:.2e} m/s"
    assert ep < 3e-3, f"{name}: Psi_e differs from the closed form by {ep:.2e} rad"


def test_closed_form_residual_is_the_sample_and_hold(runs):
    eu, ep = closed_form_errors(runs["line"])
    eu2, ep2 = closed_form_errors(runs["line-fine"])
    assert 1.8 < eu / eu2 < 2.2 and 1.8 < ep / ep2 < 2.2, f"not first order in the step: {eu / eu2}, {ep / ep2}"


@pytest.mark.parametrize("name", ["line", "circle"])
def test_errors_converge_without_current(runs, name):
    res = runs[name]
    for v in ("ctrl.tau_e", "ctrl.n_e"):
        assert abs(res[v][-1]) < 1e-4, f"{name}: {v} = {res[v][-1]:.2e} m at the end"
    assert abs(res["auv.nu[1]"][-1] - U_D) < 1e-9, f"{name}: u = {res['auv.nu[1]'][-1]} m/s, u_d = {U_D}"
    # the initial cross-track error is large (line 5 m, circle 3 m)
    assert abs(res["ctrl.n_e"][0]) > 2.9


def test_path_moves_at_the_commanded_speed(runs):
    res = runs["circle"]
    assert np.allclose(res["path.varpi_dot"] * res["path.speed"], res["ctrl.U_p"], atol=1e-12)
    r = np.hypot(res["path.p_d[1]"], res["path.p_d[2]"])
    assert np.max(np.abs(r - RADIUS)) < 1e-9
    # tau_e -> 0, so U_p = U_d + k_tau tau_e -> U_d = sqrt(u_d^2 + v^2) (the steady turn keeps a sway speed)
    assert abs(res["ctrl.U_p"][-1] - res["ctrl.U_d"][-1]) < 1e-4


@pytest.fixture(scope="module")
def reference():
    sys.path.insert(0, str(REPO_ROOT / "tests" / "reference"))
    import sf_path_current

    return sf_path_current


def current_deviation(res, s) -> dict[str, float]:
    """Largest deviations of tern's auv-path-circle-current run from the re-simulation s."""
    assert len(s["t"]) == len(res.time) and np.max(np.abs(s["t"] - res.time)) < 1e-9
    dev = lambda a, b: float(np.max(np.abs(a - b)))
    return {
        "p": max(dev(s["x"], res["auv.p[1]"]), dev(s["y"], res["auv.p[2]"])),
        "psi": float(np.max(np.abs(np.angle(np.exp(1j * (s["psi"] - res["auv.euler[3]"])))))),
        "u_e": dev(s["u_e"], res["ctrl.u_e"]),
        "n_e": dev(s["n_e"], res["ctrl.n_e"]),
        "tau_e": dev(s["tau_e"], res["ctrl.tau_e"]),
    }


# measured 9e-11 m (p), 1e-11 m/s (u_e), 8e-11 m (n_e), 2e-11 m (tau_e): the RK4 of the plant FMU vs the
# reference's, both far below their step error; the tolerances leave two decades
CURRENT_TOL = {"p": 1e-8, "psi": 1e-8, "u_e": 1e-9, "n_e": 1e-8, "tau_e": 1e-8}


def test_bounded_error_with_current(runs, reference):
    res = runs["current"]
    t = res.time
    assert t[-1] >= 399.0, "two laps"
    s = reference.simulate()
    dev = current_deviation(res, s)
    for key, tol in CURRENT_TOL.items():
        assert dev[key] < tol, f"{key}: tern deviates from tests/reference/sf_path_current.py by {dev[key]:.2e}"
    late = t >= 50.0
    n_max = float(np.max(np.abs(res["ctrl.n_e"][late])))
    tau_max = float(np.max(np.abs(res["ctrl.tau_e"][late])))
    n_ref = float(np.max(np.abs(s["n_e"][late])))
    tau_ref = float(np.max(np.abs(s["tau_e"][late])))
    assert abs(n_max - n_ref) < 1e-8 and abs(tau_max - tau_ref) < 1e-8, (n_max, n_ref, tau_max, tau_ref)
    # the error does not vanish (no current compensation): n_max 1.892 m, tau_max 0.312 m in both
    assert n_ref > 1.0
    # ... and the water-relative surge speed converges to u_d (the surge loop is exact on u_r)
    assert np.max(np.abs(res["auv.nu_r[1]"][late] - U_D)) < 1e-6


def test_current_misread_gain_is_caught(runs, reference):
    """A 10 % misread k_n (0.55) moves the trajectory by 0.41 m and n_e by 0.14 m, 1e7 x the tolerance."""
    dev = current_deviation(runs["current"], reference.simulate(k=reference.misread(k_n=0.55)))
    assert dev["p"] > 100 * CURRENT_TOL["p"] and dev["n_e"] > 100 * CURRENT_TOL["n_e"], dev


def test_gain_condition_is_refused(tmp_path):
    _, proc = run(tmp_path, "auv-path-line", params={"ctrl.k_tau": 0.2}, ok=False)
    text = proc.stderr + proc.stdout
    assert "k_tau" in text and "k_n" in text, text


def test_plot_of_path_and_vehicle(tmp_path):
    png = tmp_path / "circle.png"
    run(tmp_path, "auv-path-circle", extra=["--plot", str(png), "--plot-var", "path.p_d[1],auv.p[1]",
                                           "--plot-var", "path.p_d[2],auv.p[2]",
                                           "--plot-var", "ctrl.tau_e,ctrl.n_e"])
    # Three panels (one per --plot-var) of 260 pixels below the title: 1100 x 840. Each series has
    # its colour (plotters' Palette99, taken in the order of the recorded columns: path, ctrl,
    # auv) and its stroke lies in its own panel. The path's strokes are mostly under the
    # vehicle's, drawn after them (the vehicle follows the path), so fewer of their pixels show.
    from PIL import Image

    img = Image.open(png).convert("RGB")
    assert img.size == (1100, 3 * 260 + 60)
    pixels = np.asarray(img)
    series = [  # colour, panel, least visible stroke pixels
        ((230, 25, 75), 0, 50),  # path.p_d[1]
        ((60, 180, 75), 1, 50),  # path.p_d[2]
        ((255, 225, 25), 2, 300),  # ctrl.tau_e
        ((0, 130, 200), 2, 300),  # ctrl.n_e
        ((245, 130, 48), 0, 300),  # auv.p[1]
        ((145, 30, 180), 1, 300),  # auv.p[2]
    ]
    for k, (rgb, want, least) in enumerate(series):
        rows, cols = np.nonzero(np.all(pixels == rgb, axis=2))
        stroke = rows[cols < 950]  # the legend boxes sit at the right edge
        assert stroke.size > least, f"series {k} is not drawn ({stroke.size} pixels)"
        panel = int(np.median(stroke) * 3 // img.size[1])
        assert panel == want, f"series {k} is drawn in panel {panel}, not {want}"
