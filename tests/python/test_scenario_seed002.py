"""System tests of seed 002 (Basso, Schmidt-Didlaukies, Pettersen): the `hybrid_adaptive` controller
on the `multirotor` plant, run by tern on scenarios/multirotor-hybrid-*.ssp (scripts/scenarios/seed002.py),
against tests/reference/hybrid_adaptive.py, a re-simulation written from the paper's equations alone
(numpy + scipy; the law derived from eq. (14)-(33), its derivatives W, gamma_q by complex-step
differentiation; no project code, no FMU). The reference's docstring lists the seed's typos it corrects.

What is compared, and the tolerances (all derived, none fitted to the run):

1. Every communication step of the whole run (20 000 / 20 000 / 90 000 steps), recomputed by the
   reference from the recorded values at the step's start (``step_defects``): the plant (eq. 1) over
   the 1 ms step with the recorded (f, mu) held, the controller's RK4 step with the recorded inputs, and
   the law's outputs (f, mu, Psi, eta, V) from the recorded state. Bounds: plant state 1e-10 per step
   (the FMU integrates with a 4th-order RKMK method at h = 1 ms, local error ~ h^5 |x^(5)|; measured
   up to 9e-12 during the upside-down recovery, the reference's RK4 x4 itself within 1e-13 of DOP853
   at rtol 1e-12), controller states 1e-13 (O(1) values through one RK4 step: a few hundred roundings;
   measured 2e-16), outputs 1e-11 (f, mu contain the exact second derivatives of alpha_q, values up to
   ~1e2; measured 1e-14), logic variable exactly.
2. The closed loop re-simulated by the reference over the first CL_STOP = 1 s of all three scenarios
   (the transient: the jump, the half-turn recovery; 1 s is what the pure-numpy law affords at ~25 ms a
   step), against tern's rows: position, attitude, thrust, torque, b^, theta^, q, jumps, eta, V.
   Bound 1e-6: the per-step defect bound of (1) (1e-10) times 1000 steps, times the closed loop's growth
   of a perturbation over 1 s (below 10). Measured: 2.8e-9 (angular velocity, thrust, torque, b^) for the
   half-turn start, the most sensitive case; 1e-11 and below for the other two.
3. A misread parameter is caught: k1 read 10 % high makes the step-by-step check of (1) differ by
   0.07 N in f and 1e-3 N.m in mu at the first steps, 10^9 times the bound.
4. The paper's claims, on the tern run (which (1) shows to be the paper's sampled closed loop at every
   step) and on the reference's window: V (Theorem 1, evaluated by the reference from the recorded state,
   never from the FMU's own V output alone) non-increasing along flows (every step, no tolerance); a jump
   lowers V by 4 kz |Psi| >= 4 kz delta (V(x, -q) - V(x, q) = 4 kz q Psi); at most one jump; the
   global start is the half turn eta = 0 and converges without unwinding; the estimates stay in the
   boxes P, Theta (eq. 2-3). The headline figures (convergence instants, final errors, estimate errors)
   are printed from both and bounded through V, since every term of V is non-negative:
   |b~_i| <= sqrt(2 Gamma_i V), |theta~_i| <= sqrt(2 Gamma2_i V), ln cosh|p~| <= V/k1,
   1 - q eta <= V/(2 kz).

The global scenario starts upside down, where R R_d^T is exactly a half turn for every heading error
(eta(0) = 0): the lift's sign, hence the direction of the recovery, is decided by round-off (tern's
eta(0) = 5e-19). Both lifts are solutions of the paper's system; the reference lifts with the same rule
(closest to (1, 0, 0, 0)) and the test checks that both picked the same sign.
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern  # noqa: E402

sys.path.insert(0, str(REPO_ROOT / "tests" / "reference"))
import hybrid_adaptive as ha  # noqa: E402

SCENARIOS = REPO_ROOT / "scenarios"
B = np.array([0.3, -0.2, 1.7])
THETA = np.array([0.05, 0.0, -0.02])
NAMES = ("adaptive", "global", "jump")
CL_STOP = 1.0
STEP_TOL = {"x": 1e-10, "zeta": 1e-13, "bh": 1e-13, "thh": 1e-13, "f": 1e-11, "mu": 1e-11, "q": 0.0}
CL_TOL = 1e-6


def vec(r, base):
    return np.array([r[f"{base}[{k}]"] for k in (1, 2, 3)])


class Run:
    """A tern run as arrays: plant state x (18, n) as the controller received it, outputs, states."""

    def __init__(self, r):
        self.r = r
        self.t = r.time
        rm = np.array([r[f"ctrl.R[{i},{j}]"] for i in (1, 2, 3) for j in (1, 2, 3)])
        self.x = np.concatenate([vec(r, "ctrl.p"), vec(r, "ctrl.v"), rm, vec(r, "ctrl.omega")])
        self.f, self.mu = r["ctrl.f"], vec(r, "ctrl.tau")
        self.bh, self.thh, self.zeta = vec(r, "ctrl.b_hat"), vec(r, "ctrl.theta_hat"), vec(r, "ctrl.zeta")
        self.q, self.jumps, self.eta = r["ctrl.q_logic"], r["ctrl.jumps"], r["ctrl.eta"]

    def state(self, p):
        """The recorded controller state, z relifted with the recorded sign of eta."""
        z = np.zeros((4, self.t.size))
        z[0] = np.where(self.eta < 0.0, -1.0, 1.0)
        st = ha.State(self.zeta, self.bh, self.thh, z, self.q.copy())
        st.z = ha.evaluate(p, st, ha.inputs_at(self.t, self.x), False)["z"]
        return st


def tern(name, tmp):
    for fmu in ("hybrid_adaptive", "multirotor", "reference"):
        require_dist_fmu(fmu)
    ssp = SCENARIOS / f"multirotor-hybrid-{name}.ssp"
    assert ssp.is_file(), f"{ssp} is missing: run python3 scripts/make-scenarios.py and scripts/build-fmus"
    out = tmp / f"{name}.csv"
    run_tern(["run", ssp, "-q", "-o", out, "--record", "ctrl.*"], timeout=180)
    return Run(read_csv(out))


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("seed002")
    return {n: tern(n, tmp) for n in NAMES}


@pytest.fixture(scope="module")
def lyap(runs):
    """The reference's V and Psi at every recorded row (from the recorded state and inputs)."""
    p = ha.scenario_params()
    out = {}
    for n, run in runs.items():
        st = run.state(p)
        vs, ps = [], []
        for a in range(0, run.t.size, 5000):
            s = slice(a, a + 5000)
            e = ha.evaluate(p, ha._take(st, s), ha.inputs_at(run.t[s], run.x[:, s]), True, B[:, None], THETA[:, None])
            vs.append(e["V"])
            ps.append(e["Psi"])
        out[n] = (np.concatenate(vs), np.concatenate(ps))
    return out


@pytest.fixture(scope="module")
def closed_loop():
    """The reference's closed loop over the first CL_STOP seconds of the three scenarios (one batch)."""
    cases = {"adaptive": ha.adaptive_case(), "global": ha.global_case(), "jump": ha.jump_case()}
    sim = ha.simulate(list(cases.values()), CL_STOP, audit_every=100)
    return {n: {k: (v if k in ("t", "solver_gap") else v[..., j]) for k, v in sim.items()} for j, n in enumerate(cases)}


@pytest.mark.parametrize("name", NAMES)
def test_every_step_is_the_papers_law(runs, name):
    run = runs[name]
    p = ha.scenario_params()
    d = ha.step_defects(p, ha.Plant(), run.t, run.x, run.f, run.mu, run.state(p))
    worst = {k: float(np.max(d[k])) for k in STEP_TOL}
    print(f"{name}: {run.t.size - 1} steps, largest defects {worst}, plant RK4 x4 vs DOP853 {d['solver_gap']:.1e}")
    assert d["solver_gap"] < 1e-13
    for k, bound in STEP_TOL.items():
        assert worst[k] <= bound, f"{k}: a step differs from the paper's law by {worst[k]:.3e} (> {bound:.0e})"


def test_a_misread_parameter_is_caught(runs):
    run = runs["jump"]
    n = 2001  # the first 2 s
    sl = slice(0, n)
    p = ha.scenario_params(k1=2.2 * 1.1)
    st = ha._take(runs["jump"].state(ha.scenario_params()), sl)
    d = ha.step_defects(p, ha.Plant(), run.t[sl], run.x[:, sl], run.f[sl], run.mu[:, sl], st)
    print(f"k1 10 % high: f {d['f'].max():.2e} N, mu {d['mu'].max():.2e} N.m, zeta {d['zeta'].max():.2e} m/s")
    assert d["f"].max() > 1e6 * STEP_TOL["f"]
    assert d["mu"].max() > 1e6 * STEP_TOL["mu"]
    assert d["zeta"].max() > 1e6 * STEP_TOL["zeta"]


@pytest.mark.parametrize("name", NAMES)
def test_closed_loop_reference_reproduces_the_run(runs, closed_loop, name):
    run, ref = runs[name], closed_loop[name]
    n = ref["t"].size
    assert np.allclose(run.t[:n], ref["t"], rtol=0, atol=1e-12)
    assert ref["solver_gap"] < 1e-11  # DOP853 at rtol 1e-12 on rates up to ~10 rad/s
    gaps = {
        "p": np.abs(ref["x"][:, 0:3] - run.x[0:3, :n].T).max(),
        "R": np.abs(ref["x"][:, 6:15] - run.x[6:15, :n].T).max(),
        "w": np.abs(ref["x"][:, 15:18] - run.x[15:18, :n].T).max(),
        "f": np.abs(ref["f"] - run.f[:n]).max(),
        "mu": np.abs(ref["mu"] - run.mu[:, :n].T).max(),
        "bh": np.abs(ref["bh"] - run.bh[:, :n].T).max(),
        "thh": np.abs(ref["thh"] - run.thh[:, :n].T).max(),
        "eta": np.abs(ref["eta"] - run.eta[:n]).max(),
        "V": np.abs(ref["V"] - run.r["ctrl.V"][:n]).max(),
    }
    listed = ", ".join(f"{k} {v:.1e}" for k, v in gaps.items())
    print(f"{name}: closed loop over {CL_STOP} s, largest differences {listed}")
    for k, g in gaps.items():
        assert g < CL_TOL, f"{k} differs from the reference's closed loop by {g:.3e} (> {CL_TOL:.0e})"
    assert np.array_equal(ref["q"], run.q[:n]) and np.array_equal(ref["jumps"], run.jumps[:n])


def v_bounds(v, p):
    """What V bounds (every term of V is non-negative)."""
    return {"b": np.sqrt(2.0 * np.array(p.Gam) * v), "theta": np.sqrt(2.0 * np.array(p.Gam2) * v),
            "p": np.arccosh(np.exp(v / p.k1)), "one_minus_q_eta": v / (2.0 * p.kz)}


def assert_v_non_increasing_on_flows(v, jumps):
    flow = np.diff(jumps) == 0
    dv = np.diff(v)[flow]
    print(f"  V: {v[0]:.4f} -> {v[-1]:.3e}, largest step change along flows {dv.max():.2e}")
    assert dv.max() <= 0.0, "V increased along a flow (Theorem 1: V' <= 0 on C)"


def assert_estimates_in_boxes(run):
    p = ha.scenario_params()
    for k in range(3):
        assert p.b_lo[k] <= run.bh[k].min() and run.bh[k].max() <= p.b_hi[k]
        assert p.th_lo[k] <= run.thh[k].min() and run.thh[k].max() <= p.th_hi[k]


def test_adaptive_converges_as_the_paper_claims(runs, lyap, closed_loop):
    run, (v, _) = runs["adaptive"], lyap["adaptive"]
    p = ha.scenario_params()
    t = run.t
    assert t[-1] == 90.0
    # the reference's V equals the FMU's diagnostic V (same formula, same state) at every row
    assert np.abs(v - run.r["ctrl.V"]).max() < 1e-12
    assert_v_non_increasing_on_flows(v, run.jumps)
    assert np.all(run.q == 1.0) and run.jumps[-1] == 0.0
    assert_estimates_in_boxes(run)
    # headline figures, from the run, bounded through V
    ep = np.linalg.norm(run.x[0:3] - ha.reference(t)[0][0], axis=0)
    bt, tt = np.abs(run.bh[:, -1] - B), np.abs(run.thh[:, -1] - THETA)
    vb = v_bounds(v[-1], p)
    print(f"  |p - p_d|: 0 s {ep[0]:.3f} m, max from 60 s {ep[t >= 60].max():.2e} m (V bound {vb['p']:.2e}); "
          f"|b~(90)| {bt} <= {vb['b']}; |theta~(90)| {tt} <= {vb['theta']}")
    assert ep[0] == pytest.approx(0.75, abs=1e-15)
    assert np.all(bt <= vb["b"]) and np.all(tt <= vb["theta"])
    assert np.all(ep <= np.arccosh(np.exp(v / p.k1)) + 1e-15)
    # V decays: V(90 s) below V(30 s) below V(0) (convergence to the set A, Theorem 1)
    v30, v60 = v[np.searchsorted(t, 30.0)], v[np.searchsorted(t, 60.0)]
    print(f"  V(0) {v[0]:.3f}, V(30) {v30:.2e}, V(60) {v60:.2e}, V(90) {v[-1]:.2e}")
    assert v[-1] < v60 < v30 < v[0]
    ref = closed_loop["adaptive"]
    assert ref["V"][-1] == pytest.approx(v[ref["t"].size - 1], abs=CL_TOL)


def test_global_recovery_from_upside_down_without_unwinding(runs, lyap, closed_loop):
    run, (v, _) = runs["global"], lyap["global"]
    p = ha.scenario_params()
    t, eta, q = run.t, run.eta, run.q
    ref = closed_loop["global"]
    print(f"eta(0): tern {eta[0]:.2e}, reference {ref['eta'][0]:.2e}; jumps {run.jumps[-1]:.0f}")
    assert abs(eta[0]) < 1e-12, "upside down: R R_d^T is a half turn"
    assert np.sign(eta[0]) == np.sign(ref["eta"][0]), "tern and the reference lifted the half turn differently"
    epsi = run.r["ctrl.e_psi"]
    assert abs(abs(math.degrees(epsi[0])) - 179.0) < 1e-9
    assert run.jumps[-1] <= 1 and np.count_nonzero(np.diff(q)) <= 1
    assert_v_non_increasing_on_flows(v, run.jumps)
    assert_estimates_in_boxes(run)
    # convergence: q eta -> 1; first instant at 0.99, from both (within the reference's window)
    qe = q * eta
    t99 = t[np.argmax(qe >= 0.99)]
    t99_ref = ref["t"][np.argmax(ref["q"] * ref["eta"] >= 0.99)] if (ref["q"] * ref["eta"]).max() >= 0.99 else None
    print(f"  q eta >= 0.99 from {t99:.3f} s (reference {t99_ref}); q eta(20) = {qe[-1]:.8f}")
    if t99_ref is not None:
        assert t99 == pytest.approx(t99_ref, abs=1.5e-3)
    # 1 - q eta <= V / (2 kz) (V's attitude term); no unwinding: the heading error is removed the short way
    assert np.all(1.0 - qe <= v / (2.0 * p.kz) + 1e-12)
    un = np.unwrap(epsi)
    print(f"  unwrapped heading error {un[0]:.4f} -> {un[-1]:.2e} rad, e_p(20) {run.r['ctrl.e_p_norm'][-1]:.2e} m "
          f"(V bound {v_bounds(v[-1], p)['p']:.2e})")
    assert abs(un[-1]) < math.pi / 2, "the heading went round the long way (unwinding)"
    assert run.r["ctrl.e_p_norm"][-1] <= v_bounds(v[-1], p)["p"]


def test_hysteresis_jump_fires_once_and_lowers_v(runs, lyap, closed_loop):
    run, (v, psi) = runs["jump"], lyap["jump"]
    p = ha.scenario_params()
    ref = closed_loop["jump"]
    # the initial state before the jump rule: q = -1 at the recorded state and inputs of t = 0
    st = ha._take(run.state(p), slice(0, 1))
    st.q = np.array([-1.0])
    y0 = ha.inputs_at(run.t[:1], run.x[:, :1])
    before = ha.evaluate(p, st, y0, True, B[:, None], THETA[:, None])
    print(f"eta(0) = {run.eta[0]:.6f}, Psi(0) = {before['Psi'][0]:.6f}, V before the jump {before['V'][0]:.4f}, "
          f"after {v[0]:.4f} (tern {run.r['ctrl.V'][0]:.4f})")
    assert abs(run.eta[0] - 0.5) < 1e-12  # 120 deg heading error
    assert -1.0 * before["Psi"][0] <= -p.delta  # in D: the jump must fire
    assert run.jumps[0] == 1 and run.jumps[-1] == 1 and np.all(run.q == 1.0)
    assert ref["jumps"][0] == 1 and np.all(ref["q"] == 1.0)
    drop = before["V"][0] - v[0]
    assert drop == pytest.approx(4.0 * p.kz * before["Psi"][0], rel=1e-12)  # V(x,-q) - V(x,q) = 4 kz q Psi
    assert drop >= 4.0 * p.kz * p.delta
    assert_v_non_increasing_on_flows(v, run.jumps)
    assert np.all(psi * run.q > -p.delta)  # never again in D
    qe = run.q * run.eta
    vb = v_bounds(v[-1], p)
    print(f"  q eta(20) = {qe[-1]:.8f} (>= 1 - {vb['one_minus_q_eta']:.1e}), "
          f"e_p(20) {run.r['ctrl.e_p_norm'][-1]:.2e} m")
    assert 1.0 - qe[-1] <= vb["one_minus_q_eta"] + 1e-12
    assert run.r["ctrl.e_p_norm"][-1] <= vb["p"]


def _instance(tmp_path, params=None):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    path = require_dist_fmu("hybrid_adaptive")
    md = read_model_description(path)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path, unzipdir=tmp_path / "ha"),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="ha")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for name, value in (params or {}).items():
        fmu.setReal([vrs[name]], [value])
    return fmu, vrs


def test_fmu_state_rollback_reproduces_the_controller_states(tmp_path):
    fmu, vrs = _instance(tmp_path)
    fmu.exitInitializationMode()
    inputs = {"p[1]": 0.3, "p[2]": -0.2, "p[3]": -0.4, "v[1]": 0.1, "omega[1]": 0.2, "omega[3]": -0.1,
              "psi_d": 0.5}
    for name, value in inputs.items():
        fmu.setReal([vrs[name]], [value])
    outs = [vrs[n] for n in ("f", "tau[1]", "tau[2]", "tau[3]", "b_hat[1]", "b_hat[3]", "theta_hat[1]",
                             "zeta[1]", "V")]
    h = 1e-2
    for k in range(20):
        fmu.doStep(k * h, h)
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    for k in range(20, 40):
        fmu.doStep(k * h, h)
    first = fmu.getReal(outs)
    fmu.setFMUstate(state)
    for k in range(20, 40):
        fmu.doStep(k * h, h)
    assert fmu.getReal(outs) == first
    restored = fmu.deSerializeFMUstate(blob)
    fmu.setFMUstate(restored)
    for k in range(20, 40):
        fmu.doStep(k * h, h)
    assert fmu.getReal(outs) == first
    assert fmu.getReal([vrs["b_hat[1]"]])[0] != 0.0
    fmu.freeFMUstate(state)
    fmu.freeFMUstate(restored)
    fmu.terminate()
    fmu.freeInstance()


def test_gain_condition_36_violation_is_an_initialization_error(tmp_path):
    from fmpy.fmi1 import FMICallException

    lhs, c = ha.Params().gain_condition(0.1667)
    assert lhs < c  # the scenario's gains satisfy eq. (36) (13.2 < 13.2007)
    assert ha.Params(K=(2.9, 2.9, 3.4)).gain_condition(0.1667)[0] > c
    fmu, _ = _instance(tmp_path, {"K[3]": 3.4})
    try:
        fmu.exitInitializationMode()
    except FMICallException:
        pass
    else:
        raise AssertionError("K33 = 3.4 violates eq. (36) but initialization succeeded")
    fmu.freeInstance()
