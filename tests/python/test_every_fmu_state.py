"""Lifecycle, FMU state and misuse of EVERY packed FMU through fmpy's FMU2Slave.

`test_state.py` goes deep on the multirotor; this file asks the same questions of each FMU in
dist/fmu (parametrized by ``fmu_path``), with its default parameters and its inputs driven by a
smooth signal around their start values, so that a model whose `save`/`load` forgets part of
its state, or whose `reset` keeps something, fails here:

- get/set FMU state: stepping on from a saved state and replaying from it give the same bits;
- serialize/deserialize: the state continues in a fresh instance with the same bits;
- reset: after fmi2Reset and a new initialization the run repeats bit for bit;
- misuse: doStep before initialization, an unknown value reference and (for a model with a Real
  input) a NaN input are answered with fmi2Error, and the instance can still be freed.

Every output of every row is compared by its bit pattern (float.hex), never with a tolerance.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Error

from conftest import release

STEPS = 12  # communication steps of each leg
SAVE_AT = 6  # where the state is saved


class Model:
    """An extracted FMU, its description and the variables this test drives and reads."""

    def __init__(self, fmu: Path, tmp: Path) -> None:
        self.md = read_model_description(str(fmu))
        self.dir = extract(str(fmu), unzipdir=str(tmp))
        self.id = self.md.coSimulation.modelIdentifier
        step = self.md.defaultExperiment.stepSize if self.md.defaultExperiment else None
        self.h = float(step) if step else 1e-3
        reals = [v for v in self.md.modelVariables if v.type == "Real"]
        self.inputs = [v for v in reals if v.causality == "input"]
        self.outputs = [v.valueReference for v in reals if v.causality == "output"]
        self.unused_vr = 1 + max(v.valueReference for v in reals)

    def slave(self, name: str, initialize: bool = True) -> FMU2Slave:
        s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=self.id, instanceName=name)
        s.instantiate()
        if initialize:
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
            s.exitInitializationMode()
        return s

    def input_values(self, k: int) -> list[float]:
        """Each input at step k: its start value plus a small smooth wave (1 % of the value, at
        least 1e-3), different per input, so every path of the model sees changing inputs
        without leaving the region its defaults describe."""
        out = []
        for i, v in enumerate(self.inputs):
            x0 = float(v.start) if v.start is not None else 0.0
            out.append(x0 + max(1e-2 * abs(x0), 1e-3) * math.sin(0.7 * k + 0.9 * i))
        return out

    def run(self, s: FMU2Slave, k0: int, k1: int) -> list[tuple[str, ...]]:
        rows = []
        in_vrs = [v.valueReference for v in self.inputs]
        for k in range(k0, k1):
            if in_vrs:
                s.setReal(in_vrs, self.input_values(k))
            s.doStep(k * self.h, self.h)
            rows.append(tuple(float(x).hex() for x in s.getReal(self.outputs)))
        return rows


@pytest.fixture
def model(fmu_path: Path, tmp_path: Path):
    m = Model(fmu_path, tmp_path)
    created: list[FMU2Slave] = []

    def make(name: str, initialize: bool = True) -> FMU2Slave:
        s = m.slave(name, initialize)
        created.append(s)
        return s

    m.make = make
    yield m
    for s in reversed(created):
        release(s)


def test_state_replays_and_serialized_state_continues_elsewhere(model) -> None:
    a = model.make("a")
    model.run(a, 0, SAVE_AT)
    state = a.getFMUstate()
    data = a.serializeFMUstate(state)
    first = model.run(a, SAVE_AT, STEPS)
    a.setFMUstate(state)
    assert model.run(a, SAVE_AT, STEPS) == first, f"{model.id}: replay from the saved state differs"
    a.freeFMUstate(state)

    b = model.make("b", initialize=False)
    restored = b.deSerializeFMUstate(data)
    b.setFMUstate(restored)
    b.freeFMUstate(restored)
    assert model.run(b, SAVE_AT, STEPS) == first, f"{model.id}: the deserialized state continues differently"


def test_reset_repeats_the_run(model) -> None:
    s = model.make("s")
    first = model.run(s, 0, STEPS)
    s.reset()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    assert model.run(s, 0, STEPS) == first, f"{model.id}: the run after fmi2Reset differs"


def refused(call, *args) -> None:
    with pytest.raises(FMICallException) as e:
        call(*args)
    assert e.value.status == fmi2Error, f"{e.value.function} returned {e.value.status}, not fmi2Error"


def test_misuse_is_refused_with_fmi2error(model) -> None:
    s = model.make("early", initialize=False)
    refused(s.doStep, 0.0, model.h)
    release(s)

    s = model.make("s")
    refused(s.getReal, [model.unused_vr])
    if model.inputs:
        refused(s.setReal, [model.inputs[0].valueReference], [math.nan])
    release(s)
    assert s.tern_released
