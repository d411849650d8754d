"""System tests of the AUV fleet in consensus formation (seed 003 sec. 4.2) over the master's
communication links (master/README.md "Communication links", "The fleet generator").

Links end to end (two path FMUs): a delayed, sampled link delivers src.varpi(t_s) for the latest
send instant t_s = 0.2 j with t_s + 0.5 <= t, exactly; fmpy's read_ssd reads the linked file.

Determinism: a 6-vehicle fleet with delay, sampling, loss and switching gives byte-identical CSVs
with 1 and 2 Jacobi threads.

auv-fleet-consensus (5 vehicles, ring, leader -> vehicle 1, sign law) and auv-fleet-switching (the same ring,
one pair of ring edges down per 10 s window, the leader link always on), run by tern's default Gauss-Seidel,
are compared row by row with tests/reference/fleet_consensus.py, which re-writes the fleet from seed 003
sec. 4.2, the consensus FMU's documented equations (backstepping path following, adaptation of b_hat, w3_hat
with their projections, the sampled sign law with the neighbours extrapolated by h, the path-speed and r_d'
filters), the generator's scenarios and the master's link and Gauss-Seidel semantics (numpy + scipy, no
project code; the auv3 plant of tests/reference/leader_follower.py at DOP853 rtol 1e-11, tau held over each
step, the controllers stepped in tern's order leader, auv1, ctrl1, ..., auv5, ctrl5 from their plants at the
end of the step; linked inputs hold the value of the communication point, plain wires are refreshed, so in
auv-fleet-consensus, whose nbr_varpi_dot connections are plain wires, ctrl2 reads ctrl1's new rate next to its
old varpi: modelled, and test_the_gauss_seidel_wiring_is_seen shows it matters).

Stated tolerances (whole 120 s, every communication point, every vehicle): varpi and varpi' 1e-12 (measured:
bit-identical, the consensus does not depend on the plants and the reference does the FMU's additions in its
order), positions 5e-5 m, headings 2e-4 rad, e and |e| 1e-4 m, north speed 5e-5 m/s, tau_u 3e-4 N, tau_r 5e-3
N m, b_hat 1e-4 N. Measured (consensus / switching): 5.0e-6 / 8.3e-7 m, 2.0e-5 / 4.8e-6 rad, e 7.4e-6 / 1.4e-6
m, |e| 4.9e-6 / 6.9e-7 m, north speed 4.5e-6 / 8.5e-7 m/s, tau_u 2.9e-5 / 5.5e-6 N, tau_r 4.6e-4 / 8.1e-5 N m,
b_hat 9.2e-6 / 2.3e-6 N. All of it is the plants' RK4 at h_max = 10 ms (0.1 s steps, the early turns at
|r_d| = r_max): with h_max = 2.5 ms the positions come 270x closer (test_the_residual_is_the_plants_integrator).
The tolerances leave about 10x margin; a consensus gain alpha misread by 10 % moves varpi by 0.59 and a path
gain k_e misread by 10 % moves the vehicles by 14 cm (test_a_misread_gain_is_caught).

Headline figures, computed from both runs and asserted equal (disagreement and path rates exactly, the formation
error and speeds to 1e-4): consensus: disagreement max|varpi_i - varpi_j| after 20 s 0.558 (the sampled sign
term chatters, beta h = 0.1 per step; band < 0.7), formation error after 60 s 0.339 m (< 0.6), mean path rate
and northward speed over 60..120 s within 0.0075 of the leader's 0.5 m/s (band 0.02); switching: disagreement
1.201 (< 1.5), formation error 0.561 m, mean path rate within 0.013 (band 0.03).

Delayed law (law 1, seed 003 "communication with time delay"), with the leader as vertex 0,
w_0 = v t, A_n = D^-1 A (row-normalised weights of the vehicles, leader included in D):
    w_i' = (1/d_i) sum_j a_ij [ w_j'(t - tau) - gamma (w_i - w_j(t - tau)) ].
In the errors x = w - w_0 1 (w_0(t - tau) = w_0 - v tau):
    x' - A_n x'(t - tau) = -gamma (x - A_n x(t - tau)) - gamma v tau 1,
characteristic equation det((s + gamma)(I - A_n e^{-s tau})) = 0: roots s = -gamma and
e^{s tau} = lambda_k(A_n), Re s = ln|lambda_k| / tau. So the linear theory: convergence for every
tau iff rho(A_n) < 1 (the leader reaches every vehicle), at the rate ln(rho)/tau (slower with the
delay), to the lag x* = -v tau (I - A_n)^{-1} 1 (each vehicle trails its delayed neighbours by
v tau). Here rho(A_n) = 0.934. The controller samples the law (the rate applied over
[t + h, t + 2h] uses what arrived at t), so the loop delay is tau + h, h = 0.1 s. Asserted: the
fleet's lag behind the leader over 100..120 s matches x* with tau + h within 0.1 for tau = 0.3,
0.5, 1.0 (x* for tau = 1: -6.05 .. -9.35; the slowest mode decays like exp(ln(rho) t / (tau + h)),
a time constant of 16 s for tau = 1). Where it is lost: without the leader edge (a0 = 0, rho = 1,
the root s = 0) the fleet does not follow the leader: its lag grows without bound (> 15 after
120 s) in the simulation as the theory says.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from master_support import REPO_ROOT, read_csv, require_dist_fmu, run_tern

sys.path.insert(0, str(REPO_ROOT / "tests" / "reference"))
import fleet_consensus as fleet  # noqa: E402

SCENARIOS = REPO_ROOT / "scenarios"
N = 5
V_LEADER = 0.5
STEP = 0.1


def ring_matrix(n: int = N) -> np.ndarray:
    a = np.zeros((n, n))
    for i in range(n):
        a[i, (i + 1) % n] = a[(i + 1) % n, i] = 1.0
    d = a.sum(1)
    d[0] += 1.0  # the leader edge a_10 = 1
    return a / d[:, None]


def run_scenario(name: str, tmp: Path, *extra: str) -> object:
    for fmu in ("auv3", "consensus", "path"):
        require_dist_fmu(fmu)
    out = tmp / f"{name}.csv"
    run_tern(["run", SCENARIOS / f"{name}.ssd", "--algorithm", "jacobi", "--step", "0.1", "--quiet",
              "--record", "ctrl*", "--record", "leader.varpi", "--record", "auv*.v_world[1]", "-o", out, *extra],
             timeout=120)
    return read_csv(out)


def varpis(r) -> np.ndarray:
    return np.stack([r[f"ctrl{i}.varpi"] for i in range(1, N + 1)], axis=1)


def window(r, t0: float, t1: float = 1e9) -> np.ndarray:
    return (r.time >= t0 - 1e-9) & (r.time <= t1 + 1e-9)


def test_delayed_sampled_link_between_two_path_fmus(tmp_path):
    path = require_dist_fmu("path")
    ssd = tmp_path / "link.ssd"
    ssd.write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" name="link" version="1.0">
  <ssd:System name="link">
    <ssd:Elements>
      <ssd:Component name="src" type="application/x-fmu-sharedlibrary" source="{path}"/>
      <ssd:Component name="dst" type="application/x-fmu-sharedlibrary" source="{path}"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="src" startConnector="varpi" endElement="dst" endConnector="U_p">
        <ssd:Annotations><ssc:Annotation type="org.tern.link">
          <tern:Link xmlns:tern="urn:tern:link:1" delay="0.5" period="0.2"/>
        </ssc:Annotation></ssd:Annotations>
      </ssd:Connection>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="5"/>
</ssd:SystemStructureDescription>
""")
    out = tmp_path / "link.csv"
    for algorithm in ("gauss-seidel", "jacobi"):
        run_tern(["run", ssd, "--step", "0.1", "--algorithm", algorithm, "--quiet", "--record", "*varpi",
                  "--record", "dst.U_p", "-o", out])
        r = read_csv(out)
        src, u = r["src.varpi"], r["dst.U_p"]
        for k, t in enumerate(r.time):
            ticks = round(t * 10)
            sent = (ticks - 5) // 2 * 2  # latest send instant (in steps) delivered by now
            expect = src[0] if ticks < 5 else src[sent]
            assert u[k] == expect, f"{algorithm}: t = {t}: U_p = {u[k]}, expected src.varpi({sent / 10}) = {expect}"
    # Other tools ignore the annotation: fmpy reads the file as plain SSP (and validates it
    # against the SSP 1.0 schema).
    import zipfile

    from fmpy.ssp.ssd import read_ssd
    ssp = tmp_path / "link.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.write(ssd, "SystemStructure.ssd")
    system = read_ssd(str(ssp), validate=True).system
    assert [c.name for c in system.elements] == ["src", "dst"]
    assert len(system.connections) == 1


def test_fleet_results_are_bit_identical_for_one_and_two_threads(tmp_path):
    for fmu in ("auv3", "consensus", "path"):
        require_dist_fmu(fmu)
    ssd = tmp_path / "fleet6.ssd"
    subprocess.run([sys.executable, REPO_ROOT / "scripts" / "fleet", "--vehicles", "6", "--topology", "ring", "--delay",
                    "0.2", "--period", "0.2", "--loss", "0.2", "--switch-every", "2", "--stop-time", "10", "-o", ssd,
                    "--fmu-dir", REPO_ROOT / "dist" / "fmu"], check=True, capture_output=True)
    csvs = []
    for threads in (1, 2):
        out = tmp_path / f"t{threads}.csv"
        run_tern(["run", ssd, "--algorithm", "jacobi", "--threads", str(threads), "--step", "0.1", "--quiet",
                  "--record", "*", "-o", out])
        csvs.append(out.read_bytes())
    assert csvs[0] == csvs[1], "1 and 2 threads must give byte-identical results"
    r = read_csv(tmp_path / "t1.csv")
    ok = r["ctrl1.nbr_ok[1]"]
    assert set(np.unique(ok)) == {0.0, 1.0}, "the switching schedule takes links down"


TOL = {"varpi": 1e-12, "rate": 1e-12, "p": 5e-5, "psi": 2e-4, "e": 1e-4, "fe": 1e-4, "north": 5e-5, "tau_u": 3e-4,
       "tau_r": 5e-3, "b_hat": 1e-4}


def run_gs(tmp: Path, name: str, *extra: str):
    for fmu in ("auv3", "consensus", "path"):
        require_dist_fmu(fmu)
    out = tmp / f"{name}-gs.csv"
    run_tern(["run", SCENARIOS / f"{name}.ssp", "--step", "0.1", "--quiet", "--record", "*", "-o", out, *extra],
             timeout=120)
    return read_csv(out)


def deviations(r, s) -> dict[str, float]:
    assert np.allclose(r.time, s["t"], rtol=0, atol=1e-9)
    d = {k: 0.0 for k in TOL}

    def worst(key, x):
        d[key] = max(d[key], float(np.max(np.abs(x))))
    for i in range(1, N + 1):
        k = i - 1
        worst("varpi", r[f"ctrl{i}.varpi"] - s["varpi"][:, k])
        worst("rate", r[f"ctrl{i}.varpi_dot"] - s["rate"][:, k])
        worst("p", np.hypot(r[f"auv{i}.p[1]"] - s["x"][:, k, 0], r[f"auv{i}.p[2]"] - s["x"][:, k, 1]))
        worst("psi", (r[f"auv{i}.euler[3]"] - s["x"][:, k, 2] + np.pi) % (2 * np.pi) - np.pi)
        worst("e", np.column_stack([r[f"ctrl{i}.e[1]"], r[f"ctrl{i}.e[2]"]]) - s["e"][:, k])
        worst("fe", r[f"ctrl{i}.formation_error"] - s["fe"][:, k])
        worst("north", r[f"auv{i}.v_world[1]"] - s["v_world"][:, k, 0])
        worst("tau_u", r[f"ctrl{i}.tau[1]"] - s["tau"][:, k, 0])
        worst("tau_r", r[f"ctrl{i}.tau[6]"] - s["tau"][:, k, 1])
        worst("b_hat", np.column_stack([r[f"ctrl{i}.b_hat[1]"], r[f"ctrl{i}.b_hat[2]"]]) - s["b_hat"][:, k])
    return d


def tern_bands(r):
    st = lambda key: np.column_stack([r[key.format(i)] for i in range(1, N + 1)])  # noqa: E731
    return fleet.bands(r.time, varpis(r), st("ctrl{}.formation_error"), st("ctrl{}.varpi_dot"), st("auv{}.v_world[1]"))


@pytest.fixture(scope="module")
def fleet_runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("fleet_gs")
    return {"consensus": run_gs(tmp, "auv-fleet-consensus"), "switching": run_gs(tmp, "auv-fleet-switching")}


@pytest.fixture(scope="module")
def fleet_refs(fleet_runs):
    return {"consensus": fleet.simulate(float(fleet_runs["consensus"].time[-1])),
            "switching": fleet.simulate(float(fleet_runs["switching"].time[-1]), switch_every=10.0)}


def check(d, what):
    print(f"\n{what}: max |tern - reference| over 120 s: " + ", ".join(f"{k} {v:.1e}" for k, v in d.items()))
    for k, tol in TOL.items():
        assert d[k] <= tol, f"{what}: {k} differs from the reference by {d[k]:.3e} (> {tol:.0e})"


@pytest.mark.parametrize("name", ["consensus", "switching"])
def test_the_fleet_equals_the_reference(fleet_runs, fleet_refs, name):
    check(deviations(fleet_runs[name], fleet_refs[name]), f"auv-fleet-{name}")


def test_the_residual_is_the_plants_integrator(fleet_refs, tmp_path):
    """With a 4x shorter plant step the positions come more than 50x closer (measured 270x)."""
    coarse = deviations(run_gs(tmp_path, "auv-fleet-consensus"), fleet_refs["consensus"])
    fine = deviations(run_gs(tmp_path, "auv-fleet-consensus",
                             *[a for i in range(1, N + 1) for a in ("--param", f"auv{i}.h_max=0.0025")]),
                      fleet_refs["consensus"])
    print(f"\n|p - p_ref|: h_max 10 ms {coarse['p']:.2e}, 2.5 ms {fine['p']:.2e}")
    assert fine["p"] < coarse["p"] / 50 and fine["tau_r"] < coarse["tau_r"] / 50
    assert fine["varpi"] == 0.0


def test_a_misread_gain_is_caught(fleet_runs):
    """The comparison can fail: alpha 10 % off moves the path parameters (0.59), k_e 10 % off the vehicles
    (14 cm), far beyond the tolerances."""
    r = fleet_runs["consensus"]
    d_alpha = deviations(r, fleet.simulate(float(r.time[-1]), fleet.misread(alpha=1.1)))
    d_ke = deviations(r, fleet.simulate(float(r.time[-1]), fleet.misread(k_e=2.2)))
    print(f"\nalpha = 1.1: max |dvarpi| = {d_alpha['varpi']:.3f}; k_e = 2.2: max |dp| = {d_ke['p'] * 100:.1f} cm")
    assert d_alpha["varpi"] > 0.1 and d_alpha["p"] > 1000 * TOL["p"]
    assert d_ke["p"] > 1000 * TOL["p"]


def test_the_gauss_seidel_wiring_is_seen(fleet_runs):
    """Modelling the plain nbr_varpi_dot wires of auv-fleet-consensus as links (held at the communication point,
    as in the switching scenario and in Jacobi) is caught: varpi differs by about 1."""
    r = fleet_runs["consensus"]
    d = deviations(r, fleet.simulate(float(r.time[-1]), linked_rates=True))
    print(f"\nrates as links: max |dvarpi| = {d['varpi']:.3f}")
    assert d["varpi"] > 0.1


def test_consensus_formation_fixed_topology(fleet_runs, fleet_refs):
    r, s = fleet_runs["consensus"], fleet_refs["consensus"]
    assert (varpis(r).max(1) - varpis(r).min(1))[0] == 3.0
    tern, other = tern_bands(r), fleet.reference_bands(s)
    print(f"\nconsensus bands: tern {tern}\n  reference {other}")
    assert tern["disagreement"] == other["disagreement"]
    assert np.array_equal(tern["rate"], other["rate"])
    assert abs(tern["formation_error"] - other["formation_error"]) <= TOL["fe"]
    assert np.abs(tern["north"] - other["north"]).max() <= TOL["north"]
    assert other["disagreement"] < 0.7, other
    assert other["formation_error"] < 0.6, other
    assert np.abs(other["rate"] - V_LEADER).max() < 0.02, other
    assert np.abs(other["north"] - V_LEADER).max() < 0.02, other


def test_consensus_formation_switching_topology(fleet_runs, fleet_refs):
    r, s = fleet_runs["switching"], fleet_refs["switching"]
    # Window k = t // 10 >= 1 takes pair (k - 1) mod 5 down; pair 0 is 1 -- 2 (ctrl1.nbr_ok[1]).
    ok = r["ctrl1.nbr_ok[1]"]
    for k, t in enumerate(r.time):
        window_index = int(round(t * 10)) // 100
        down = window_index >= 1 and (window_index - 1) % 5 == 0
        assert ok[k] == (0.0 if down else 1.0), f"t = {t}"
    assert np.array_equal(ok, s["ok12"])
    assert (r["ctrl1.leader_ok"] == 1.0).all()
    tern, other = tern_bands(r), fleet.reference_bands(s)
    print(f"\nswitching bands: tern {tern}\n  reference {other}")
    assert tern["disagreement"] == other["disagreement"]
    assert np.array_equal(tern["rate"], other["rate"])
    assert abs(tern["formation_error"] - other["formation_error"]) <= TOL["fe"]
    assert np.abs(tern["north"] - other["north"]).max() <= TOL["north"]
    assert other["disagreement"] < 1.5, other
    assert np.abs(other["rate"] - V_LEADER).max() < 0.03, other


def test_delayed_law_against_the_linear_theory(tmp_path):
    a = ring_matrix()
    rho = max(abs(np.linalg.eigvals(a)))
    assert abs(rho - 0.9336) < 1e-3
    for tau, name in ((0.3, "auv-fleet-delay-0.3"), (0.5, "auv-fleet-delay-0.5"), (1.0, "auv-fleet-delay-1.0")):
        # The controller samples its law: the rate applied over [t + h, t + 2h] uses what was
        # received at t, so the loop delay is tau + h (h = 0.1 s).
        lag = -V_LEADER * (tau + STEP) * np.linalg.solve(np.eye(N) - a, np.ones(N))
        r = run_scenario(name, tmp_path)
        gap = varpis(r) - r["leader.varpi"][:, None]
        err = np.abs(gap[window(r, 100.0, 120.0)] - lag).max()
        assert err < 0.1, f"tau = {tau}: lag {np.round(gap[-1], 3)} vs theory {np.round(lag, 3)} (max deviation {err:.3f})"
    # Without the leader edge rho(A_n) = 1: the fleet does not follow the leader.
    r = run_scenario("auv-fleet-delay-0.5", tmp_path, "--param", "ctrl1.a0=0")
    gap = np.abs(varpis(r) - r["leader.varpi"][:, None])
    assert gap[-1].min() > 15.0, f"lag without a leader link: {np.round(gap[-1], 2)}"
