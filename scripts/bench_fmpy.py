#!/usr/bin/env python3
"""Times fmpy's FMU2Slave driving the multirotor FMU, the way the criterion bench
`cargo bench -p multirotor --features bench --bench do_step` drives the C API directly:

- doStep only: a hovering vehicle (f = m g), fmi2DoStep(t, 1 ms) per step;
- set + doStep + get: setReal of f and tau, doStep, getReal of 18 outputs
  (p, v, euler, omega, a, f_specific), with the same small alternating torques.

Prints ns per step (best of several repetitions, the least disturbed by other load),
or one JSON object with --json (used by scripts/bench).

usage: bench_fmpy.py [--fmu PATH] [--steps N] [--repeat R] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO_ROOT = Path(__file__).resolve().parents[1]
H = 1e-3
OUTPUTS = [f"{v}[{i}]" for v in ("p", "v", "euler", "omega", "a", "f_specific") for i in (1, 2, 3)]


class Slave:
    """One initialized, hovering FMU2Slave and its step count (t = k H, contiguous)."""

    def __init__(self, unzipdir: str, md) -> None:
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
        self.hover = start["m"] * start["g"]
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="bench",
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.setReal([self.vr["f"]], [self.hover])
        self.fmu.exitInitializationMode()
        self.k = 0

    def free(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


def bench_do_step(slave: Slave, steps: int) -> float:
    fmu = slave.fmu
    k = slave.k
    t0 = time.perf_counter_ns()
    for i in range(k, k + steps):
        fmu.doStep(i * H, H)
    elapsed = time.perf_counter_ns() - t0
    slave.k = k + steps
    return elapsed / steps


def bench_set_step_get(slave: Slave, steps: int) -> float:
    fmu = slave.fmu
    vr = slave.vr
    in_vrs = [vr["f"], vr["tau[1]"], vr["tau[2]"], vr["tau[3]"]]
    out_vrs = [vr[n] for n in OUTPUTS]
    k = slave.k
    t0 = time.perf_counter_ns()
    for i in range(k, k + steps):
        s = 1e-4 if i % 2 == 0 else -1e-4
        fmu.setReal(in_vrs, [slave.hover, s, -s, 0.5 * s])
        fmu.doStep(i * H, H)
        fmu.getReal(out_vrs)
    elapsed = time.perf_counter_ns() - t0
    slave.k = k + steps
    return elapsed / steps


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", type=Path, default=REPO_ROOT / "dist" / "fmu" / "multirotor.fmu")
    ap.add_argument("--steps", type=int, default=20000, help="steps per repetition")
    ap.add_argument("--repeat", type=int, default=5, help="repetitions; the best is reported")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    args = ap.parse_args()
    if not args.fmu.is_file():
        print(f"bench_fmpy: {args.fmu} does not exist: run scripts/build-fmus", file=sys.stderr)
        return 2

    md = read_model_description(str(args.fmu))
    with tempfile.TemporaryDirectory(prefix="bench_fmpy_") as tmp:
        unzipdir = extract(str(args.fmu), unzipdir=tmp)
        results = {}
        for name, bench in (("do_step", bench_do_step), ("set_step_get", bench_set_step_get)):
            slave = Slave(unzipdir, md)
            bench(slave, min(args.steps, 2000))  # warm-up
            results[name] = min(bench(slave, args.steps) for _ in range(args.repeat))
            slave.free()

    if args.json:
        print(json.dumps({"fmu": str(args.fmu), "steps": args.steps, "repeat": args.repeat, "ns_per_step": results}))
    else:
        print(f"fmpy {sys.modules['fmpy'].__version__} FMU2Slave, {args.fmu.name}, {args.steps} steps x {args.repeat}:")
        for name, ns in results.items():
            print(f"  {name:<14} {ns:10.0f} ns/step")
    return 0


if __name__ == "__main__":
    sys.exit(main())
