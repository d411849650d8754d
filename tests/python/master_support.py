"""Helpers of the tests of the `tern` command (tests/python/test_master_*.py).

The tests run the release binary ``target/release/tern`` as a user would, through
``subprocess``, on the FMUs of ``dist/fmu`` and the fixtures of ``tests/systems``. They never
build anything: a missing binary or FMU is a test FAILURE naming the command that makes it.
"""

from __future__ import annotations

import csv
import os
import shutil
import subprocess
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
TERN = REPO_ROOT / "target" / "release" / "tern"
DIST_DIR = REPO_ROOT / "dist" / "fmu"
SYSTEMS = REPO_ROOT / "tests" / "systems"
BUILD_HINT = "build tern and the FMUs first: scripts/build-fmus"

# A communication step that is exact in binary AND a whole number of nanoseconds
# (1/512 s = 1 953 125 ns): k * H, t + H and fmpy's accumulated `time += H` are all exact,
# so time columns can be compared for equality.
H = 1.0 / 512


def require_tern() -> Path:
    if not TERN.is_file() or not os.access(TERN, os.X_OK):
        pytest.fail(f"{TERN} does not exist or is not executable: {BUILD_HINT}", pytrace=False)
    return TERN


def require_dist_fmu(name: str) -> Path:
    path = DIST_DIR / f"{name}.fmu"
    if not path.is_file():
        found = ", ".join(sorted(p.name for p in DIST_DIR.glob("*.fmu"))) if DIST_DIR.is_dir() else "nothing"
        pytest.fail(f"{path} does not exist (dist/fmu holds {found}): {BUILD_HINT}", pytrace=False)
    return path


def check_no_panic(proc: subprocess.CompletedProcess, what: str) -> None:
    """tern must never panic: exit code 101 or a panic message in stderr is a bug."""
    assert "panicked at" not in proc.stderr, f"{what}: tern panicked:\n{proc.stderr}"
    assert proc.returncode != 101, f"{what}: exit code 101 (a Rust panic):\n{proc.stderr}"


def run_tern(args: list[str | Path], cwd: Path | None = None, ok: bool = True, env: dict[str, str] | None = None,
             timeout: float = 60) -> subprocess.CompletedProcess:
    """Runs ``tern ARGS``; with ``ok`` the run must succeed, else it must fail with exit 1 or 2.
    Never a panic either way."""
    cmd = [str(require_tern())] + [str(a) for a in args]
    full_env = None if env is None else {**os.environ, **env}
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=full_env, stdin=subprocess.DEVNULL)
    what = " ".join(cmd[1:])
    check_no_panic(proc, what)
    if ok:
        assert proc.returncode == 0, f"tern {what} failed (exit {proc.returncode}):\n{proc.stderr}"
    else:
        assert proc.returncode in (1, 2), f"tern {what}: expected exit code 1 or 2, got {proc.returncode}:\n{proc.stdout}\n{proc.stderr}"
    return proc


@dataclass
class Result:
    """A tern result CSV: column names and a float matrix, one row per result row."""

    names: list[str]
    data: np.ndarray

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self.names.index(name)]
        except ValueError:
            raise KeyError(f"no column {name!r} in the result (columns: {', '.join(self.names)})") from None

    @property
    def time(self) -> np.ndarray:
        return self["time"]

    def __len__(self) -> int:
        return self.data.shape[0]


def read_csv(path: Path) -> Result:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    assert rows, f"{path} is empty (not even a header)"
    names, body = rows[0], rows[1:]
    data = np.array([[float(x) for x in r] for r in body], dtype=np.float64).reshape(len(body), len(names))
    return Result(names, data)


def assert_close(actual: np.ndarray, expected: np.ndarray, what: str, tol: float = 1e-12) -> None:
    """|actual - expected| <= tol * (1 + |expected|) at every row (relative + absolute)."""
    actual, expected = np.asarray(actual, dtype=float), np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, f"{what}: {actual.shape} rows against {expected.shape}"
    err = np.abs(actual - expected) / (1.0 + np.abs(expected))
    if err.size and not np.all(err <= tol):
        k = int(np.nanargmax(np.where(np.isnan(err), np.inf, err)))
        raise AssertionError(
            f"{what}: {int(np.sum(~(err <= tol)))} of {err.size} rows differ by more than {tol:g} (rel+abs); "
            f"worst at row {k}: {actual[k]!r} against {expected[k]!r}"
        )


def write_table(path: Path, names: list[str], rows: list[tuple[float, ...]]) -> Path:
    """An input table for ``tern run X.fmu --input``: header ``time,<names>``, one line per row,
    numbers written with repr (round-trip exact)."""
    with open(path, "w") as f:
        f.write(",".join(["time", *names]) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    return path


def table_array(names: list[str], rows: list[tuple[float, ...]]) -> np.ndarray:
    """The same table as fmpy's structured input array."""
    return np.array([tuple(map(float, r)) for r in rows], dtype=[("time", np.float64)] + [(n, np.float64) for n in names])


def pack_system(ssd: Path, dest: Path, fmus: dict[str, Path], extra: tuple[Path, ...] = ()) -> tuple[Path, Path]:
    """Lays out a system as SSP expects it: ``dest/<ssd name>`` beside ``dest/resources/<fmu>``
    (the sources the fixtures name), plus ``extra`` files (e.g. an .ssv) beside the .ssd, and
    the same content zipped as ``dest/<stem>.ssp`` with the .ssd as ``SystemStructure.ssd``
    (fmpy.ssp reads only archives).

    Returns ``(the .ssd in dest, the .ssp)``.
    """
    dest.mkdir(parents=True, exist_ok=True)
    (dest / "resources").mkdir(exist_ok=True)
    for name, src in fmus.items():
        shutil.copyfile(src, dest / "resources" / name)
    shutil.copyfile(ssd, dest / ssd.name)
    for e in extra:
        shutil.copyfile(e, dest / e.name)
    ssp = dest / f"{ssd.stem}.ssp"
    with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(ssd, "SystemStructure.ssd")
        for e in extra:
            z.write(e, e.name)
        for name, src in fmus.items():
            z.write(src, f"resources/{name}")
    return dest / ssd.name, ssp
