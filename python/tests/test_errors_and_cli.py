"""Errors are splinefig exceptions, never panics; the wheel's `splinefig` command."""

import subprocess
import sys
from pathlib import Path

import pytest

import splinefig
from conftest import cli

ROOT = Path(__file__).resolve().parents[2]


def test_error_hierarchy():
    for cls in (splinefig.ReadError, splinefig.FitError, splinefig.LimitError, splinefig.OptionError, splinefig.OutputError):
        assert issubclass(cls, splinefig.Error) and issubclass(cls, Exception)


def test_limits_are_errors_not_crashes():
    big = splinefig.Figure(size="200000x200000").curve([[0, 0], [1, 1]])
    with pytest.raises(splinefig.Error):
        big.to_png()


def test_output_error_leaves_nothing(tmp_path):
    with pytest.raises(splinefig.OutputError):
        splinefig.Figure().curve([[0, 0], [1, 1]]).save(tmp_path / "no" / "such" / "dir.png")
    assert list(tmp_path.iterdir()) == []


def test_the_wheel_brings_the_command(tmp_path):
    exe = Path(sys.executable).parent / "splinefig"
    assert exe.exists(), "the wheel installs the splinefig command"
    v = subprocess.run([str(exe), "--version"], capture_output=True, text=True)
    assert v.returncode == 0 and v.stdout.startswith("splinefig ")
    out = tmp_path / "seed.png"
    r = subprocess.run([str(exe), "render", str(ROOT / "examples" / "seed.csv"), "-o", str(out)], capture_output=True)
    assert r.returncode == 0 and out.read_bytes().startswith(b"\x89PNG")
    bad = subprocess.run([str(exe), "render", str(tmp_path / "none.csv"), "-o", str(out)], capture_output=True, text=True)
    assert bad.returncode == 2 and "none.csv" in bad.stderr
    same = subprocess.run([cli(), "render", str(ROOT / "examples" / "seed.csv"), "-o", str(tmp_path / "b.png")])
    assert same.returncode == 0 and (tmp_path / "b.png").read_bytes() == out.read_bytes()


def test_python_m_cli():
    r = subprocess.run([sys.executable, "-m", "splinefig._cli", "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "render" in r.stdout
