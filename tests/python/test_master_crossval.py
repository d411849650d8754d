"""Cross-validation of the co-simulation master `tern` against fmpy 0.3.32, on real FMUs.

`tern` (target/release/tern) runs as a subprocess on dist/fmu/*.fmu and the systems of
tests/systems; fmpy runs the same FMUs in this process. All runs use the step
H = 1/512 s (exact in binary and a whole number of nanoseconds), so both tools land on the
same time grid bit for bit and differences come from conventions only.

Conventions, as read in fmpy's source (fmpy/simulation.py, fmpy/ssp/simulation.py) and
tern's (master/README.md, master/src/app/input_table.rs):

simulate_fmu with an input table (Co-Simulation)
    Both evaluate the table at the START of each step (tern defaults to Jacobi for a single
    FMU with --input for this), interpolate linearly and are right-continuous at a repeated
    time; both record the first row after initialization with the input of t0 applied.
    Difference: fmpy records a row right after fmi2DoStep, BEFORE applying the input of the
    new time; tern records it after the exchange, i.e. after setting the input of the new
    time. Outputs with direct feedthrough (ModelStructure dependencies on an input, e.g. the
    multirotor's a[i] on f) therefore show A(x(t_k), u(t_{k-1})) in fmpy (left limit) and
    A(x(t_k), u(t_k)) in tern; every other output is identical. Two more differences, at
    table events: a step AT t0 is taken by tern from the first step on, by fmpy only from the
    second (it holds the first row for t <= t0); a step BETWEEN communication points becomes
    an extra communication point (and row) in fmpy when the FMU can vary its step, while tern
    keeps its grid. The tables below put their steps on the grid, after t0.

simulate_ssp (fmpy.ssp)
    Jacobi; every connector value starts at 0.0 (the outputs after initialization are never
    read, so the first step of every FMU sees 0 on all its connected inputs); outputs are
    read once, right after each fmi2DoStep, then copied along the connections; a row holds
    the values after the step and after the copy but is LABELLED with the step's start time;
    no row at the start time, none at the stop time (rows t_0 .. t_{N-1}); SSD
    ParameterBindings are not applied by simulate_ssp itself (they are passed as its
    parameter_set, names "<component>.<variable>"); LinearTransformations are ignored.
    tern (--algorithm jacobi): inputs get the outputs after initialization; after each step
    the exchange goes along the dependency graph, re-reading outputs with feedthrough after
    their inputs were set; rows are labelled with the time they belong to, t_0 .. t_N.
    Hence, for the systems below (every connected output is 0 after initialization, no
    connection leaves an output with feedthrough from a connected input):
      fmpy row k (labelled t_k) == tern row k+1 (t_{k+1}) for inputs and for outputs without
      direct feedthrough, and
      fmpy row k == tern row k for an output with feedthrough from a connected input and
      no state (linear's y = k u + c): fmpy evaluated it with the input held over step k.
    With feedthrough inside a loop (lin2.y -> lin1.u) fmpy adds a one-step delay that tern
    does not have, so such a wiring cannot agree and is not compared.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.simulation import Input
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

from master_support import (
    H,
    SYSTEMS,
    assert_close,
    pack_system,
    read_csv,
    require_dist_fmu,
    require_tern,
    run_tern,
    table_array,
    write_table,
)


@pytest.fixture(scope="module")
def linear_fmu() -> Path:
    return require_dist_fmu("linear")


@pytest.fixture(scope="module")
def multirotor() -> Path:
    return require_dist_fmu("multirotor")


# ---------------------------------------------------------------------------------------
# A single FMU under an input table
# ---------------------------------------------------------------------------------------

# Steps (repeated times) on the grid (0.5 = 256 H, 1.0 = 512 H), ramp corners off the grid
# (0.3, 1.37), three inputs changing at different times.
TABLE_NAMES = ["f", "tau[1]", "f_ext[2]"]
TABLE_ROWS = [
    (0.0, 42.0, 0.0, 0.0),
    (0.3, 42.0, 0.002, 0.0),
    (0.5, 44.0, 0.002, 0.5),
    (0.5, 38.0, -0.001, 0.5),
    (1.0, 38.0, -0.001, 0.5),
    (1.0, 46.0, 0.0, -1.0),
    (1.37, 40.0, 0.001, -1.0),
    (2.0, 42.58, 0.001, 0.0),
]


def feedthrough_outputs(md) -> set[str]:
    """Outputs that depend directly on some input (no dependencies attribute = all inputs)."""
    return {u.variable.name for u in md.outputs if u.dependencies is None or len(u.dependencies) > 0}


def replay(fmu: Path, md, inputs: list[str], values: np.ndarray, outputs: list[str], n_steps: int, unzipdir: Path):
    """Drives the FMU by hand with the inputs tern recorded (row k = inputs at t_k) and
    returns the outputs read (a) right after each step before the new inputs are set (fmpy's
    rows) and (b) after setting them (tern's rows)."""
    vr = {v.name: v.valueReference for v in md.modelVariables}
    vin, vout = [vr[n] for n in inputs], [vr[n] for n in outputs]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu), unzipdir=str(unzipdir)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="replay")
    slave.instantiate()
    try:
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.setReal(vin, list(values[0]))
        slave.exitInitializationMode()
        before, after = [slave.getReal(vout)], [slave.getReal(vout)]
        for k in range(n_steps):
            slave.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            before.append(slave.getReal(vout))
            slave.setReal(vin, list(values[k + 1]))
            after.append(slave.getReal(vout))
        slave.terminate()
    finally:
        slave.freeInstance()
    return np.array(before), np.array(after)


def test_multirotor_input_table_matches_fmpy_simulate_fmu(multirotor, tmp_path) -> None:
    """tern run multirotor.fmu --input vs fmpy.simulate_fmu(input=...): same time rows; every
    output without feedthrough equal at every row; outputs with feedthrough (a[i],
    f_specific[i], f_applied, tau_applied[i]) equal where the input did not change between
    rows, and otherwise each tool's row is checked against a hand-driven replay of its own
    convention (see the module docstring)."""
    stop = 2.0
    n = round(stop / H)
    table = write_table(tmp_path / "inputs.csv", TABLE_NAMES, TABLE_ROWS)
    out = tmp_path / "tern.csv"
    run_tern(["run", multirotor, "--input", table, "--stop-time", stop, "--step", H, "-o", out, "-q"])
    tern = read_csv(out)

    md = read_model_description(str(multirotor))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    ref = simulate_fmu(str(multirotor), fmi_type="CoSimulation", stop_time=stop, output_interval=H,
                       input=table_array(TABLE_NAMES, TABLE_ROWS), output=outputs)

    assert len(tern) == n + 1 and len(ref) == n + 1, f"rows: tern {len(tern)}, fmpy {len(ref)}, expected {n + 1}"
    assert np.array_equal(tern.time, ref["time"]), "time rows differ"
    np.testing.assert_array_equal(tern.time, np.arange(n + 1) * H)

    # The table as tern applied it, against fmpy's own interpolation (after the event).
    t_tab = np.array([r[0] for r in TABLE_ROWS])
    values = np.array([r[1:] for r in TABLE_ROWS]).T
    expected_in = np.array([Input.interpolate(t, t_tab, values, after_event=True)[0] for t in tern.time])
    u = np.column_stack([tern[f"input.{c}"] for c in TABLE_NAMES])
    assert_close(u, expected_in, "input table values at the start of each step")

    common = [c for c in outputs if f"multirotor.{c}" in tern.names]
    assert len(common) == len(outputs), f"tern did not record {set(outputs) - set(common)}"
    direct = feedthrough_outputs(md)
    assert {"a[3]", "f_applied"} <= direct, "the multirotor's a and f_applied depend directly on f"
    unchanged = np.r_[True, np.all(u[1:] == u[:-1], axis=1)]  # inputs at t_k equal those at t_{k-1}
    assert 100 < unchanged.sum() < n, "the table must both hold and change the inputs"

    before, after = replay(multirotor, md, TABLE_NAMES, u, common, n, tmp_path / "unzip")
    differing = 0
    for j, c in enumerate(common):
        mine, theirs = tern[f"multirotor.{c}"], ref[c]
        if c in direct:
            assert_close(mine[unchanged], theirs[unchanged], f"{c} where the input did not change")
            assert_close(mine, after[:, j], f"{c}: tern row = outputs after setting the inputs of t_k")
            assert_close(theirs, before[:, j], f"{c}: fmpy row = outputs right after the step")
            differing += int(np.any(mine != theirs))
        else:
            assert_close(mine, theirs, f"{c} (no direct feedthrough)")
    assert differing > 0, "no feedthrough output differed: the table must move f, tau and f_ext"
    # The motion is not trivial: the thrust steps move the vehicle and tau[1] rolls it.
    assert np.ptp(tern["multirotor.v[3]"]) > 0.5 and np.ptp(tern["multirotor.euler[1]"]) > 1e-3


def test_input_events_at_t0_or_off_the_grid_are_where_the_tools_differ(linear_fmu, tmp_path) -> None:
    """The two places where the tools' table semantics part (the linear FMU, x' = u, step 0.25):

    - a step AT the start time (rows 0,0 and 0,10): tern is right-continuous there too and
      steps with u = 10 from t = 0; fmpy holds the first row for t <= t0 (searchsorted gives
      index 0) and takes the jump only from the second step;
    - a step BETWEEN communication points (0.3): tern samples the table on its grid only,
      so the jump acts from the next point (0.5); fmpy, for an FMU that can vary its step,
      makes 0.3 an extra communication point (and an extra result row).
    Put steps of an input table on the grid, after t0, and both tools agree."""
    def both(rows):
        table = write_table(tmp_path / "in.csv", ["u"], rows)
        run_tern(["run", linear_fmu, "--input", table, "--step", 0.25, "--stop-time", 1, "-o", tmp_path / "o.csv", "-q"])
        tern = read_csv(tmp_path / "o.csv")
        ref = simulate_fmu(str(linear_fmu), fmi_type="CoSimulation", stop_time=1.0, output_interval=0.25,
                           input=table_array(["u"], rows))
        return tern, ref

    tern, ref = both([(0.0, 0.0), (0.0, 10.0), (1.0, 10.0)])
    assert list(tern["linear.x"]) == [0, 2.5, 5, 7.5, 10]
    assert list(ref["x"]) == [0, 0, 2.5, 5, 7.5]

    tern, ref = both([(0.0, 1.0), (0.3, 1.0), (0.3, 10.0), (1.0, 10.0)])
    assert list(tern.time) == [0, 0.25, 0.5, 0.75, 1]
    assert list(tern["linear.x"]) == [0, 0.25, 0.5, 3, 5.5]
    assert list(ref["time"]) == [0, 0.25, 0.3, 0.5, 0.75, 1]
    np.testing.assert_allclose(ref["x"], [0, 0.25, 0.3, 2.3, 4.8, 7.3], rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------------------
# Systems: tern --algorithm jacobi against fmpy.ssp.simulate_ssp
# ---------------------------------------------------------------------------------------


def fmpy_ssp(ssp: Path, stop: float):
    """fmpy.ssp on the archive, with the SSD's (single) parameter set passed explicitly."""
    ssd = read_ssd(str(ssp))
    sets = [s for b in ssd.system.parameterBindings for s in b.parameterValues]
    assert len(sets) <= 1, "the fixtures bind one parameter set at system level"
    return simulate_ssp(str(ssp), stop_time=stop, step_size=H, parameter_set=sets[0] if sets else None)


def compare_with_ssp(tern, ref, shifted: list[str], same: list[str]) -> None:
    """The convention map of the module docstring, for every connector fmpy recorded."""
    n = len(ref)
    assert set(ref.dtype.names) == {"time", *shifted, *same}, f"fmpy recorded {ref.dtype.names}"
    assert len(tern) == n + 1, f"tern has {len(tern)} rows, fmpy {n}: tern must add the row at t0"
    assert np.array_equal(ref["time"], tern.time[:-1]), "fmpy labels row k with the start time t_k"
    for c in shifted:
        assert_close(tern[c][1:], ref[c], f"{c}: tern row k+1 against fmpy row k")
    for c in same:
        assert_close(tern[c][:-1], ref[c], f"{c} (feedthrough, no state): tern row k against fmpy row k")


def test_two_linear_chain_matches_fmpy_ssp(linear_fmu, tmp_path) -> None:
    """two-linear.ssd (lin1.u = 1 held by a parameter, lin1.x -> lin2.u), standard SSP 1.0 with
    a referenced .ssv: tern --algorithm jacobi on the .ssp equals fmpy.ssp after the shift
    (module docstring), and both equal the closed form x1 = t, x2 = H^2 n (n-1) / 2,
    y2 = 3 t + 0.5, y1 = 2 * 1 - 0.25."""
    ssd, ssp = pack_system(SYSTEMS / "two-linear.ssd", tmp_path / "sys", {"linear.fmu": linear_fmu},
                           extra=(SYSTEMS / "two-linear.ssv",))
    stop = 1.0
    out = tmp_path / "tern.csv"
    run_tern(["run", ssp, "--algorithm", "jacobi", "--step", H, "--stop-time", stop, "-o", out, "-q",
              "--record", "lin1.x", "--record", "lin1.y", "--record", "lin2.*"])
    tern = read_csv(out)
    compare_with_ssp(tern, fmpy_ssp(ssp, stop), shifted=["lin1.x", "lin2.u", "lin2.x"], same=["lin1.y", "lin2.y"])

    k = np.arange(len(tern))
    assert_close(tern["lin1.x"], k * H, "lin1.x = t")
    assert_close(tern["lin2.x"], H * H * k * (k - 1) / 2, "lin2.x = rectangle rule of t")
    assert_close(tern["lin2.y"], 3 * k * H + 0.5, "lin2.y = 3 x1 + 0.5 after the exchange")
    assert_close(tern["lin1.y"], np.full(len(tern), 1.75), "lin1.y = 2 u1 - 0.25")
    # The unpacked .ssd (with its .ssv beside it) gives the same result as the archive.
    out2 = tmp_path / "tern-ssd.csv"
    run_tern(["run", ssd, "--algorithm", "jacobi", "--step", H, "--stop-time", stop, "-o", out2, "-q",
              "--record", "lin1.x", "--record", "lin1.y", "--record", "lin2.*"])
    assert out2.read_text() == out.read_text()


def test_multirotor_with_linear_controller_matches_fmpy_ssp(linear_fmu, multirotor, tmp_path) -> None:
    """linear-multirotor.ssd: quad.v[3] -> ctl.u, ctl.x -> quad.f (thrust = descent, a 1 N/m
    spring) with an inline parameter set: tern --algorithm jacobi equals fmpy.ssp after the
    shift on every connector, and the motion follows m z'' = m g - z to O(H)."""
    _, ssp = pack_system(SYSTEMS / "linear-multirotor.ssd", tmp_path / "sys",
                         {"linear.fmu": linear_fmu, "multirotor.fmu": multirotor})
    stop = 2.0
    out = tmp_path / "tern.csv"
    cols = ["quad.f", "quad.p[3]", "quad.v[3]", "ctl.u", "ctl.x", "ctl.y"]
    run_tern(["run", ssp, "--algorithm", "jacobi", "--step", H, "--stop-time", stop, "-o", out, "-q",
              *[a for c in cols for a in ("--record", c)]])
    tern = read_csv(out)
    assert tern.names == ["time", *cols] or sorted(tern.names) == sorted(["time", *cols])
    compare_with_ssp(tern, fmpy_ssp(ssp, stop), shifted=["quad.f", "quad.p[3]", "quad.v[3]", "ctl.u", "ctl.x"],
                     same=["ctl.y"])

    m, g = 1.5, 9.81
    w = 1 / math.sqrt(m)
    z = m * g * (1 - np.cos(w * tern.time))
    assert np.max(np.abs(tern["quad.p[3]"] - z)) < 0.05, "m z'' = m g - z (spring of 1 N/m) to O(H)"
    assert tern["quad.f"][-1] > 10, "the thrust follows the descent"


# ---------------------------------------------------------------------------------------
# Gauss-Seidel against Jacobi, algebraic loops
# ---------------------------------------------------------------------------------------


def run_decay(decay_ssd: Path, algorithm: str, h: float, tmp_path: Path):
    out = tmp_path / f"decay-{algorithm}-{round(1 / h)}.csv"
    run_tern(["run", decay_ssd, "--algorithm", algorithm, "--step", h, "--stop-time", 1, "-o", out, "-q"])
    return read_csv(out)


def test_gauss_seidel_and_jacobi_converge_to_each_other(linear_fmu, tmp_path) -> None:
    """decay.ssd: x1' = -x1 (lin2.y = -x1 -> lin1.u), x2' = x1. Both schemes give x1 by the
    explicit Euler rule (lin1 steps first in Gauss-Seidel, from the exchanged input, as in
    Jacobi); for x2 Gauss-Seidel hands lin2 the end-of-step x1, Jacobi the start-of-step x1.
    Errors against exp(-t) and 1 - exp(-t), and the GS-Jacobi difference, are first order:
    halving h halves them."""
    ssd, _ = pack_system(SYSTEMS / "decay.ssd", tmp_path / "sys", {"linear.fmu": linear_fmu})
    steps = [1 / 64, 1 / 128, 1 / 256]
    err: dict[str, list[float]] = {"x1": [], "x2 gs": [], "x2 jacobi": [], "gs - jacobi": []}
    for h in steps:
        gs, jac = run_decay(ssd, "gauss-seidel", h, tmp_path), run_decay(ssd, "jacobi", h, tmp_path)
        t = gs.time
        assert np.array_equal(t, jac.time) and t[-1] == 1.0
        np.testing.assert_array_equal(gs["lin1.x"], jac["lin1.x"], "x1 is explicit Euler in both schemes")
        assert_close(gs["lin1.x"], (1 - h) ** np.round(t / h), "x1 = (1 - h)^n", tol=1e-13)
        err["x1"].append(np.max(np.abs(gs["lin1.x"] - np.exp(-t))))
        err["x2 gs"].append(np.max(np.abs(gs["lin2.x"] - (1 - np.exp(-t)))))
        err["x2 jacobi"].append(np.max(np.abs(jac["lin2.x"] - (1 - np.exp(-t)))))
        err["gs - jacobi"].append(np.max(np.abs(gs["lin2.x"] - jac["lin2.x"])))
    for name, e in err.items():
        assert all(0 < x < steps[i] for i, x in enumerate(e)), f"{name}: errors {e} must be positive and below h"
        for i in range(len(e) - 1):
            ratio = e[i] / e[i + 1]
            assert 1.8 < ratio < 2.2, f"{name}: halving h from {steps[i]} divided the error by {ratio:.3f}, not ~2 ({e})"


@pytest.mark.parametrize("algorithm", ["gauss-seidel", "jacobi"])
def test_algebraic_loop_is_solved_to_the_loop_tolerance(linear_fmu, tmp_path, algorithm) -> None:
    """algebraic-loop.ssd: lin1.y -> lin2.u, lin2.y -> lin1.u through the feedthrough of two
    real FMUs. Fixed point y1 = (k1 c2 + c1)/(1 - k1 k2) = 10/7, y2 = k2 y1 + c2 = 6/7; tern
    announces the loop and meets its tolerance (1e-10 + 1e-8 |y|) at every row."""
    ssd, _ = pack_system(SYSTEMS / "algebraic-loop.ssd", tmp_path / "sys", {"linear.fmu": linear_fmu})
    out = tmp_path / "loop.csv"
    proc = run_tern(["run", ssd, "--algorithm", algorithm, "--step", 0.01, "-o", out,
                     "--record", "lin*.u", "--record", "lin*.y"])
    assert "algebraic loop, solved by iteration: lin1.y -> lin2.u -> lin2.y -> lin1.u -> lin1.y" in proc.stderr
    r = read_csv(out)
    assert len(r) == 11 and r.time[-1] == 0.1
    k1, c1, k2, c2 = 0.5, 1.0, -0.8, 2.0
    y1 = (k1 * c2 + c1) / (1 - k1 * k2)
    y2 = k2 * y1 + c2
    tol = lambda y: 1e-10 + 1e-8 * abs(y)  # noqa: E731
    assert np.all(np.abs(r["lin1.y"] - y1) <= tol(y1)), f"lin1.y {r['lin1.y']} against {y1}"
    assert np.all(np.abs(r["lin2.y"] - y2) <= tol(y2)), f"lin2.y {r['lin2.y']} against {y2}"
    # The connections hold (u1 = y2, u2 = y1) and each FMU's equation too.
    assert np.all(np.abs(r["lin1.u"] - r["lin2.y"]) <= tol(y2))
    assert np.all(np.abs(r["lin2.u"] - r["lin1.y"]) <= tol(y1))
    assert_close(r["lin1.y"], k1 * r["lin1.u"] + c1, "y1 = k1 u1 + c1", tol=1e-15)


def test_diverging_algebraic_loop_fails_naming_the_loop(linear_fmu, tmp_path) -> None:
    """k1 k2 = 2: the fixed-point iteration diverges; tern says so, naming the loop and its
    worst variable, and exits with 1."""
    ssd, _ = pack_system(SYSTEMS / "algebraic-loop.ssd", tmp_path / "sys", {"linear.fmu": linear_fmu})
    proc = run_tern(["run", ssd, "--step", 0.01, "-o", tmp_path / "loop.csv", "--param", "lin1.k=2", "--param", "lin2.k=1"],
                    ok=False)
    assert proc.returncode == 1
    assert "algebraic loop lin1.y -> lin2.u -> lin2.y -> lin1.u -> lin1.y did not converge" in proc.stderr, proc.stderr
    assert "lin1.y still changed by" in proc.stderr or "lin2.y still changed by" in proc.stderr, proc.stderr


# ---------------------------------------------------------------------------------------
# A third-party FMU: pythonfmu
# ---------------------------------------------------------------------------------------


def libpython() -> str:
    """The shared libpython of this interpreter (pythonfmu FMUs need it, see below)."""
    if not sysconfig.get_config_var("Py_ENABLE_SHARED"):
        pytest.fail(f"{sys.executable} is built without a shared libpython (Py_ENABLE_SHARED is not set): "
                    "pythonfmu FMUs cannot run outside it; use a Python built with --enable-shared", pytrace=False)
    path = Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("INSTSONAME")
    if not path.is_file():
        pytest.fail(f"shared libpython {path} not found", pytrace=False)
    return str(path)


@pytest.fixture(scope="session")
def altitude_pd(tmp_path_factory) -> Path:
    """AltitudePD.fmu built by pythonfmu from tests/systems/altitude_pd.py."""
    try:
        import pythonfmu  # noqa: F401
    except ImportError:
        pytest.fail(f"pythonfmu is not installed in {sys.executable}: pip install -r tests/requirements.txt", pytrace=False)
    dest = tmp_path_factory.mktemp("pythonfmu")
    proc = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(SYSTEMS / "altitude_pd.py"), "-d", str(dest)],
                          capture_output=True, text=True, timeout=120)
    fmu = dest / "AltitudePD.fmu"
    assert proc.returncode == 0 and fmu.is_file(), f"pythonfmu build failed:\n{proc.stdout}\n{proc.stderr}"
    return fmu


def with_libpython() -> dict[str, str]:
    """pythonfmu 0.7.0's linux64 binary calls the Python C API (and reads data symbols such
    as _Py_NoneStruct) but has no DT_NEEDED entry for libpython: it loads only into a process
    that already holds libpython, as fmpy's Python does (the FMU says needsExecutionTool).
    tern gets the interpreter through LD_PRELOAD."""
    return {"LD_PRELOAD": libpython()}


PD_NAMES = ["z", "w"]
PD_ROWS = [(0.0, 0.0, 0.0), (0.25, 0.5, 1.0), (0.5, 0.5, 1.0), (0.5, -1.0, 0.0), (1.0, 0.2, -0.5)]


def test_pythonfmu_without_libpython_is_refused_cleanly(altitude_pd, tmp_path) -> None:
    """Without the interpreter the library cannot be loaded: tern says which FMU and exits 1."""
    env = {"LD_PRELOAD": ""}
    table = write_table(tmp_path / "in.csv", PD_NAMES, PD_ROWS)
    proc = run_tern(["run", altitude_pd, "--input", table, "--stop-time", 1, "--step", H, "-o", tmp_path / "o.csv"],
                    ok=False, env=env)
    assert proc.returncode == 1 and str(altitude_pd) in proc.stderr and "AltitudePD.so" in proc.stderr, proc.stderr


def test_pythonfmu_alone_with_input_matches_fmpy(altitude_pd, tmp_path) -> None:
    """The pythonfmu FMU under an input table: tern and fmpy.simulate_fmu agree on every row.
    (Its output f is computed in do_step, so it ignores inputs set after the step: although it
    declares feedthrough, both conventions give the same rows.)"""
    table = write_table(tmp_path / "in.csv", PD_NAMES, PD_ROWS)
    out = tmp_path / "tern.csv"
    run_tern(["run", altitude_pd, "--input", table, "--stop-time", 1, "--step", H, "-o", out, "-q"], env=with_libpython())
    tern = read_csv(out)
    ref = simulate_fmu(str(altitude_pd), fmi_type="CoSimulation", stop_time=1.0, output_interval=H,
                       input=table_array(PD_NAMES, PD_ROWS))
    assert np.array_equal(tern.time, ref["time"])
    assert_close(tern["AltitudePD.f"], ref["f"], "AltitudePD.f")
    # f = m g + kp (z - z_ref) + kd w of the previous step's inputs.
    z, w = tern["input.z"], tern["input.w"]
    assert_close(tern["AltitudePD.f"][1:], 4.34 * 9.81 + 20 * (z[:-1] + 1) + 9 * w[:-1], "the PD law")


def test_pythonfmu_controls_multirotor_like_fmpy_ssp(altitude_pd, multirotor, tmp_path) -> None:
    """pd-multirotor.ssd: the Tern multirotor under the pythonfmu PD controller. tern
    --algorithm jacobi equals fmpy.ssp after the one-row shift on every connector (the PD
    output is computed in do_step, so it behaves like a state), and the vehicle climbs to
    z_ref = -1 m."""
    _, ssp = pack_system(SYSTEMS / "pd-multirotor.ssd", tmp_path / "sys",
                         {"multirotor.fmu": multirotor, "AltitudePD.fmu": altitude_pd})
    stop = 3.0
    out = tmp_path / "tern.csv"
    cols = ["quad.f", "quad.p[3]", "quad.v[3]", "pd.z", "pd.w", "pd.f"]
    run_tern(["run", ssp, "--algorithm", "jacobi", "--step", H, "--stop-time", stop, "-o", out, "-q",
              *[a for c in cols for a in ("--record", c)]], env=with_libpython())
    tern = read_csv(out)
    compare_with_ssp(tern, fmpy_ssp(ssp, stop), shifted=cols, same=[])
    assert abs(tern["quad.p[3]"][-1] + 1) < 0.1 and abs(tern["quad.v[3]"][-1]) < 0.3, "climbs to z = -1 m"
    assert tern["quad.p[3]"].min() < -0.9


@pytest.fixture
def vendor_linear(linear_fmu, tmp_path) -> Path:
    """dist/fmu/linear.fmu with tests/systems/linear-vendor-modelDescription.xml as its model
    description (GUID taken from the real one), written with CRLF line ends and a UTF-8 BOM."""
    with zipfile.ZipFile(linear_fmu) as src:
        real = src.read("modelDescription.xml").decode()
        guid = re.search(r'guid="([^"]+)"', real).group(1)
        xml = (SYSTEMS / "linear-vendor-modelDescription.xml").read_text()
        xml = re.sub(r'guid="[^"]+"', f'guid="{guid}"', xml, count=1).replace("\n", "\r\n")
        fmu = tmp_path / "vendor" / "linear.fmu"
        fmu.parent.mkdir()
        with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
            z.writestr("modelDescription.xml", b"\xef\xbb\xbf" + xml.encode())
            for name in src.namelist():
                if name != "modelDescription.xml":
                    z.writestr(name, src.read(name))
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(fmu)) == [], "the rewritten model description must be valid FMI 2.0"
    return fmu


def test_tool_written_model_description_runs_like_the_original(vendor_linear, linear_fmu, tmp_path) -> None:
    """tern reads a model description as other tools write it (see the fixture's comment):
    info shows the unit of a declaredType, the run equals the original FMU's bit for bit, and
    the feedthrough declared by its ModelStructure still makes an algebraic loop."""
    info = run_tern(["info", vendor_linear]).stdout
    assert "Generation tool   SomeTool 2024.1 (build 4711)" in info and "Description       y = k*u + c & x' = u (<linear>)" in info
    assert re.search(r"^k +parameter +tunable +Real +1 +1 ", info, re.M), info
    table = write_table(tmp_path / "in.csv", ["u"], [(0.0, 1.0), (0.5, 1.0), (0.5, -2.0), (1.0, 3.0)])
    run_tern(["run", vendor_linear, "--input", table, "-o", tmp_path / "v.csv", "-q"])
    run_tern(["run", linear_fmu, "--input", table, "-o", tmp_path / "o.csv", "-q"])
    assert (tmp_path / "v.csv").read_text() == (tmp_path / "o.csv").read_text()
    assert "valid" in run_tern(["validate", vendor_linear]).stdout

    ssd, _ = pack_system(SYSTEMS / "algebraic-loop.ssd", tmp_path / "sys", {"linear.fmu": vendor_linear})
    proc = run_tern(["run", ssd, "--step", 0.01, "-o", tmp_path / "loop.csv"])
    assert "algebraic loop, solved by iteration: lin1.y -> lin2.u -> lin2.y -> lin1.u -> lin1.y" in proc.stderr
    assert abs(read_csv(tmp_path / "loop.csv")["lin1.y"][-1] - 10 / 7) < 1e-8


# ---------------------------------------------------------------------------------------
# Errors through the command line
# ---------------------------------------------------------------------------------------


@pytest.fixture
def bad_systems(linear_fmu, tmp_path) -> Path:
    """tests/systems/bad/*.ssd with ../resources/linear.fmu beside them."""
    root = tmp_path / "systems"
    (root / "bad").mkdir(parents=True)
    (root / "resources").mkdir()
    (root / "resources" / "linear.fmu").write_bytes(linear_fmu.read_bytes())
    for f in (SYSTEMS / "bad").glob("*.ssd"):
        (root / "bad" / f.name).write_bytes(f.read_bytes())
    return root


@pytest.mark.parametrize("command", ["run", "validate"])
def test_malformed_system_names_file_and_line(bad_systems, command) -> None:
    proc = run_tern([command, "bad/malformed.ssd", *(["-o", "x.csv"] if command == "run" else [])], cwd=bad_systems, ok=False)
    assert "bad/malformed.ssd:13:" in proc.stderr and "not well-formed" in proc.stderr, proc.stderr


@pytest.mark.parametrize("command", ["run", "validate"])
def test_missing_fmu_names_the_file(bad_systems, command) -> None:
    proc = run_tern([command, "bad/missing-fmu.ssd", *(["-o", "x.csv"] if command == "run" else [])], cwd=bad_systems, ok=False)
    assert "bad/missing-fmu.ssd:8:" in proc.stderr and "no-such-unit.fmu" in proc.stderr, proc.stderr


@pytest.mark.parametrize("command", ["run", "validate"])
def test_unknown_connection_variable_names_file_line_and_both_ends(bad_systems, command) -> None:
    proc = run_tern([command, "bad/unknown-variable.ssd", *(["-o", "x.csv"] if command == "run" else [])], cwd=bad_systems,
                    ok=False)
    assert "bad/unknown-variable.ssd:19:" in proc.stderr, proc.stderr
    assert "lin1.y" in proc.stderr and "lin2.speed" in proc.stderr, proc.stderr


@pytest.mark.parametrize(
    ("param", "needle"),
    [("lin1.k=abc", "lin1.k"), ("lin1.k=nan", "lin1.k"), ("lin1.nope=1", "nope"), ("lin9.k=1", "lin9.k"), ("lin1.k", "lin1.k")],
)
def test_bad_param_names_the_variable(linear_fmu, tmp_path, param, needle) -> None:
    ssd, _ = pack_system(SYSTEMS / "decay.ssd", tmp_path / "sys", {"linear.fmu": linear_fmu})
    proc = run_tern(["run", ssd, "--param", param, "-o", tmp_path / "x.csv"], ok=False)
    assert proc.returncode == 1 and "--param" in proc.stderr and needle in proc.stderr, proc.stderr


def test_param_out_of_the_fmus_range_names_the_variable(multirotor, tmp_path) -> None:
    """A value the FMU refuses: the error carries the FMU's message naming the variable."""
    proc = run_tern(["run", multirotor, "--param", "multirotor.m=-1", "--stop-time", 0.01, "-o", tmp_path / "x.csv"], ok=False)
    assert proc.returncode == 1 and "component 'multirotor': fmi2SetReal" in proc.stderr and "'m' = -1" in proc.stderr, proc.stderr


def test_fmu_failing_mid_run_names_component_call_time_status_and_keeps_rows(multirotor, tmp_path) -> None:
    """m = 0.01 kg and f = 1e308 N from t = 0.5 s: the acceleration overflows as soon as the
    thrust is set at t = 0.5 s, and the FMU answers the read of its outputs with fmi2Discard.
    tern names component, call, time and status, exits with 1, and the CSV holds every
    complete row before 0.5 s (256 rows; the row at 0.5 s never had valid outputs)."""
    table = write_table(tmp_path / "huge.csv", ["f"], [(0.0, 0.0), (0.5, 0.0), (0.5, 1e308), (1.0, 1e308)])
    out = tmp_path / "out.csv"
    proc = run_tern(["run", multirotor, "--input", table, "--stop-time", 1, "--step", H, "--param", "multirotor.m=0.01",
                     "-o", out], ok=False)
    assert proc.returncode == 1
    # The huge thrust reaches a[3] through direct feedthrough as soon as it is set at
    # t = 0.5: the FMU refuses to hand out -inf (fmi2Discard on the get), before any step.
    assert "component 'multirotor': fmi2GetReal at t = 0.5 s returned Discard" in proc.stderr, proc.stderr
    assert "output 'a[3]' is -inf" in proc.stderr, proc.stderr
    assert f"results up to the failure are in {out}" in proc.stderr
    r = read_csv(out)
    assert len(r) == 256 and r.time[-1] == 0.5 - H, f"{len(r)} rows, last at {r.time[-1] if len(r) else None}"
    np.testing.assert_array_equal(r.time, np.arange(256) * H)
    assert np.all(np.isfinite(r["multirotor.p[3]"]))


def write_bytes(path: Path, data: bytes) -> Path:
    path.write_bytes(data)
    return path


def test_no_bad_input_makes_tern_panic(linear_fmu, multirotor, tmp_path) -> None:
    """A sweep of broken files and arguments: every one is an error (exit 1 or 2, clap's usage
    errors are 2), never a panic."""
    import zipfile

    empty = write_bytes(tmp_path / "empty.ssd", b"")
    text_fmu = write_bytes(tmp_path / "text.fmu", b"not a zip archive\n")
    no_md = tmp_path / "no-md.fmu"
    with zipfile.ZipFile(no_md, "w") as z:
        z.writestr("binaries/linux64/x.so", b"\x7fELF")
    broken_md = tmp_path / "broken-md.fmu"
    with zipfile.ZipFile(broken_md, "w") as z:
        z.writestr("modelDescription.xml", "<fmiModelDescription fmiVersion='2.0' modelName='x'><CoSimulation")
    no_binary = tmp_path / "no-binary.fmu"
    with zipfile.ZipFile(linear_fmu) as src, zipfile.ZipFile(no_binary, "w") as z:
        z.writestr("modelDescription.xml", src.read("modelDescription.xml"))
    ssd_bad_root = write_bytes(tmp_path / "root.ssd", b"<?xml version='1.0'?><html><body/></html>")
    binary_ssd = write_bytes(tmp_path / "bin.ssd", bytes(range(256)) * 4)
    table_text = write_bytes(tmp_path / "t1.csv", b"time,f\n0,1\n1,x\n")
    table_order = write_bytes(tmp_path / "t2.csv", b"time,f\n1,1\n0,1\n")
    table_col = write_bytes(tmp_path / "t3.csv", b"time,p[1]\n0,1\n")
    table_empty = write_bytes(tmp_path / "t4.csv", b"")
    table_header = write_bytes(tmp_path / "t5.csv", b"time\n0\n1\n")
    table_ragged = write_bytes(tmp_path / "t6.csv", b"time,f\n0,1,2\n")
    out = tmp_path / "o.csv"
    cases: list[list] = [
        [],
        ["run"],
        ["frobnicate"],
        ["run", tmp_path / "nothing.ssd"],
        ["run", tmp_path / "nothing.fmu"],
        ["run", empty, "-o", out],
        ["run", text_fmu, "-o", out],
        ["run", no_md, "-o", out],
        ["run", broken_md, "-o", out],
        ["run", no_binary, "-o", out],
        ["run", ssd_bad_root, "-o", out],
        ["run", binary_ssd, "-o", out],
        ["run", table_text, "-o", out],
        ["info", text_fmu],
        ["info", empty],
        ["info", no_md],
        ["validate", broken_md],
        ["validate", empty],
        ["validate", text_fmu],
        ["run", multirotor, "--step", "0", "-o", out],
        ["run", multirotor, "--step=-0.1", "-o", out],
        ["run", multirotor, "--step", "nan", "-o", out],
        ["run", multirotor, "--step", str(1 / 3), "--stop-time", "1", "-o", out],
        ["run", multirotor, "--step", "1e300", "-o", out],
        ["run", multirotor, "--stop-time=-1", "-o", out],
        ["run", multirotor, "--stop-time", "inf", "-o", out],
        ["run", multirotor, "--start-time", "2", "--stop-time", "1", "-o", out],
        ["run", multirotor, "--stop-time", "1e12", "--step", "1e-9", "-o", out, "--output-interval", "0"],
        ["run", multirotor, "--output-interval=-1", "-o", out],
        ["run", multirotor, "--stop-time", "0.1", "--output-interval", "0.0015", "-o", out],
        ["run", multirotor, "--stop-time", "0.01", "--extrapolation", "7", "-o", out],
        ["run", multirotor, "--algorithm", "jacobi", "--threads=-1", "--stop-time", "0.01", "-o", out],
        ["run", multirotor, "--algorithm", "magic", "-o", out],
        ["run", multirotor, "--algorithm", "variable", "--tolerance=-1", "--stop-time", "0.01", "-o", out],
        ["run", multirotor, "--param", "multirotor.m=-1", "--stop-time", "0.01", "-o", out],
        ["run", multirotor, "--param", "multirotor.actuation=2.5", "--stop-time", "0.01", "-o", out],
        ["run", multirotor, "--param", "=", "-o", out],
        ["run", multirotor, "--param", "multirotor.R0[1,1]=2", "--stop-time", "0.01", "-o", out],
        ["run", multirotor, "--input", table_text, "-o", out],
        ["run", multirotor, "--input", table_order, "-o", out],
        ["run", multirotor, "--input", table_col, "-o", out],
        ["run", multirotor, "--input", table_empty, "-o", out],
        ["run", multirotor, "--input", table_header, "--stop-time", "0.01", "-o", out],
        ["run", multirotor, "--input", table_ragged, "-o", out],
        ["run", multirotor, "--input", tmp_path / "none.csv", "-o", out],
        ["run", multirotor, "--stop-time", "0.01", "-o", tmp_path / "empty.ssd" / "x.csv"],
        ["run", multirotor, "--stop-time", "0.01", "-o", tmp_path],
    ]
    failures = []
    for args in cases:
        cmd = [str(a) for a in args]
        proc = subprocess.run([str(require_tern()), *cmd], capture_output=True, text=True, timeout=30, cwd=tmp_path,
                              stdin=subprocess.DEVNULL)
        if "panicked at" in proc.stderr or proc.returncode not in (1, 2):
            failures.append(f"tern {' '.join(cmd)}: exit {proc.returncode}\n{proc.stderr.strip()[:600]}")
    assert not failures, "\n\n".join(failures)


def test_info_and_validate_accept_a_third_party_fmu(altitude_pd) -> None:
    """`tern info` and `tern validate` on the pythonfmu FMU (no units, no dependencies,
    needsExecutionTool)."""
    info = run_tern(["info", altitude_pd], env=with_libpython())
    assert "Generation tool   PythonFMU" in info.stdout, info.stdout
    assert re.search(r"^z +input +continuous +Real", info.stdout, re.M), info.stdout
    val = run_tern(["validate", altitude_pd], env=with_libpython())
    assert "valid" in val.stdout, val.stdout


@pytest.mark.parametrize("name", ["two-linear.ssd", "decay.ssd", "algebraic-loop.ssd", "linear-multirotor.ssd",
                                  "pd-multirotor.ssd", "bad/missing-fmu.ssd", "bad/unknown-variable.ssd"])
def test_fixtures_are_standard_ssp(name) -> None:
    """The fixtures are SSP 1.0 as the standard writes it (fmpy's schema), except
    bad/malformed.ssd which is not even XML."""
    from lxml import etree

    import fmpy.ssp

    schema = etree.XMLSchema(file=os.path.join(os.path.dirname(fmpy.ssp.__file__), "schema", "SystemStructureDescription.xsd"))
    doc = etree.parse(str(SYSTEMS / name))
    assert schema.validate(doc), f"{name}: {schema.error_log}"
    assert b"Annotation" not in (SYSTEMS / name).read_bytes()
