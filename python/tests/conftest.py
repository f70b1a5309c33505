"""Shared helpers of the Python package's tests (run with `python -m pytest python/tests`)."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytest_plugins = ["pytester"]

ROOT = Path(__file__).resolve().parents[2]


def cli() -> str:
    """The splinefig command to compare with: SPLINEFIG_BIN (CI points it at the Rust
    build's target/release/splinefig), else the wheel's own command."""
    given = os.environ.get("SPLINEFIG_BIN")
    if given:
        return given
    here = Path(sys.executable).parent / "splinefig"
    found = str(here) if here.exists() else shutil.which("splinefig")
    if not found:
        pytest.fail("no splinefig command: install the wheel (it brings one) or set SPLINEFIG_BIN")
    return found


def run_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    p = subprocess.run([cli(), *args], capture_output=True)
    if check and p.returncode != 0:
        raise AssertionError(f"splinefig {' '.join(args)} exited {p.returncode}: {p.stderr.decode()}")
    return p
