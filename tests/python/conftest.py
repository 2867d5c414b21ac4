"""Shared paths for the Python tests: the FMUs that `cargo xtask fmus` built."""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("GOS_TARGET_DIR", ROOT / "target"))
FMU_DIR = pathlib.Path(os.environ.get("GOS_FMU_DIR", TARGET / "fmu"))
TEST_FMU_DIR = TARGET / "fmu-test"
SSP_DIR = TARGET / "ssp"
MASTER = pathlib.Path(os.environ.get("GOS_MASTER", TARGET / "release" / "master"))


def shipped_fmus():
    fmus = sorted(FMU_DIR.glob("*.fmu"))
    if not fmus:
        raise RuntimeError(f"no FMUs in {FMU_DIR}: run `cargo xtask fmus` first (cargo xtask test does it)")
    return fmus


@pytest.fixture(scope="session")
def master_exe():
    if not MASTER.exists():
        raise RuntimeError(f"{MASTER} is missing: run `cargo xtask fmus` first")
    return MASTER
