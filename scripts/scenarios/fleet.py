"""AUV fleets in consensus formation (seed 003 sec. 4.2), written by `tern fleet` (master/README.md,
"The fleet generator"): per vehicle an auv3 plant and a consensus controller, neighbour links
carrying varpi and varpi_dot with their status, a virtual leader (path FMU, constant speed) linked
to vehicle 1. Line path due north, leader speed 0.5 m/s, line-abreast formation 4 m apart.

auv-fleet-consensus: 5 vehicles, fixed ring topology, sign consensus law (law 0).
auv-fleet-switching: 5 vehicles, ring whose edges are split in two groups switched off in
    alternate 10 s windows (time-varying topology; the leader link to vehicle 1 always on).
auv-fleet-delay-0.3 / -0.5 / -1.0: 5 vehicles, ring, every link delayed by tau (the seed's three
    delays), the delayed law (law 1). Linear theory and the assertions: tests/python/
    test_scenario_auv_fleet.py (steady lag -v (tau + h) (I - A_n)^-1 1, rho(A_n) = 0.934).
"""
import subprocess

from ssd import OUT, ROOT

TERN = ROOT / "target" / "release" / "tern"
STOP = 120.0

SCENARIOS = {
    "auv-fleet-consensus": [],
    "auv-fleet-switching": ["--switch-every", "10"],
    "auv-fleet-delay-0.3": ["--delay", "0.3", "--law", "delayed"],
    "auv-fleet-delay-0.5": ["--delay", "0.5", "--law", "delayed"],
    "auv-fleet-delay-1.0": ["--delay", "1.0", "--law", "delayed"],
}


def build():
    if not TERN.exists():
        raise SystemExit(f"fleet.py: {TERN} is missing: cargo build --release -p tern-master")
    for name, extra in SCENARIOS.items():
        out = OUT / f"{name}.ssd"
        cmd = [str(TERN), "fleet", "--vehicles", "5", "--topology", "ring", "--stop-time", str(STOP),
               "-o", str(out), "--fmu-dir", str(ROOT / "dist" / "fmu")] + extra
        subprocess.run(cmd, check=True, capture_output=True)
        # The same relative sources as every other scenario (fmu-pack --scenarios relies on them).
        assert 'source="../dist/fmu/' in out.read_text(), name


if __name__ == "__main__":
    build()
