"""The Python README (python/README.md) runs as written: each ```python block in a scratch
folder (the pytest plugin's block as a test file, with pytester)."""

import re
import runpy
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "python" / "README.md"


def blocks():
    text = README.read_text()
    return re.findall(r"```python\n(.*?)```\n", text, re.S)


def test_the_section_has_its_four_blocks():
    assert len(blocks()) == 4


def test_the_smoothing_block_runs(tmp_path, monkeypatch, capsys):
    script = tmp_path / "noisy.py"
    script.write_text(blocks()[3])
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(script), run_name="__main__")
    assert (tmp_path / "noisy.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    out = capsys.readouterr().out
    assert "df = " in out and "largest residual" in out


def test_the_matplotlib_block_runs(tmp_path, monkeypatch):
    script = tmp_path / "example.py"
    script.write_text(blocks()[1])
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(script), run_name="__main__")
    assert (tmp_path / "damped_mpl.png").is_file()


def test_the_example_draws_the_readme_picture(tmp_path, monkeypatch):
    script = tmp_path / "example.py"
    script.write_text(blocks()[0])
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(script), run_name="__main__")
    picture = ROOT / "examples" / "python_damped.png"
    assert (tmp_path / "damped.png").read_bytes() == picture.read_bytes()


def test_the_plugin_block(pytester):
    pytester.makepyfile(test_readme_plugin=blocks()[2])
    pytester.runpytest().assert_outcomes(failed=1)  # no golden yet
    pytester.runpytest("--splinefig-update").assert_outcomes(failed=1)  # written, and said
    assert (pytester.path / "tests" / "golden" / "damped.png").is_file()
    pytester.runpytest().assert_outcomes(passed=1)

