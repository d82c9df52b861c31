"""Shared fixtures for the Python cross-checks: where the repository, the FMUs and the shared
data are. FMUs are built by scripts/build; a missing FMU fails the test that needs it."""
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
SHARED = ROOT.parent / "shared"


def expected_fmus():
    """The FMUs the workspace packs, as listed by the packager itself."""
    xtask = ROOT / "target" / "release" / "xtask"
    if xtask.exists():
        out = subprocess.run([str(xtask), "list"], check=True, capture_output=True, text=True).stdout
    else:
        out = subprocess.run(
            ["cargo", "run", "-q", "--release", "-p", "xtask", "--", "list"],
            cwd=ROOT, check=True, capture_output=True, text=True,
        ).stdout
    return [line.split()[0] for line in out.splitlines() if line.strip()]


def fmu_path(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} does not exist: run scripts/build first")
    return path


@pytest.fixture
def fmu():
    return fmu_path
