"""Golden-image tests in pytest (registered by the wheel's ``pytest11`` entry point).

A test asks for the ``splinefig_golden`` fixture and checks a figure (or PNG bytes)
against ``tests/golden/NAME.png``::

    def test_decay(splinefig_golden):
        fig = splinefig.Figure(size="8cmx6cm", dpi=150, axes=True).curve(points)
        splinefig_golden.check(fig, "decay")

- A missing golden fails (as pytest-mpl does): ``pytest --splinefig-update`` writes it,
  and rewrites the goldens of every failing check.
- ``--splinefig-report DIR`` writes, at the end of the session, ``DIR/index.html`` (the
  page ``splinefig diff --html`` makes: expected, actual and diff of every failure) and
  ``DIR/junit.xml``, from ``DIR/expected`` and ``DIR/actual``.
- The golden folder is ``tests/golden`` under pytest's rootdir; the ini option
  ``splinefig_golden_dir`` or ``--splinefig-golden-dir`` moves it.

Bytes equal to the golden's pass at once; otherwise the pixels are compared with
pixelmatch's metric (``threshold``, 0 by default: exact) and at most ``max_diff_pixels``
may differ.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, Union

import pytest

from . import _splinefig as _native
from . import diff

_FAILURES = pytest.StashKey[list]()


def pytest_addoption(parser: Any) -> None:
    group = parser.getgroup("splinefig", "splinefig golden images")
    group.addoption(
        "--splinefig-update",
        action="store_true",
        default=False,
        help="write the drawn images as the goldens (new ones and those that differ)",
    )
    group.addoption(
        "--splinefig-report",
        metavar="DIR",
        default=None,
        help="write an HTML page and JUnit XML of the failed golden checks into DIR",
    )
    group.addoption(
        "--splinefig-golden-dir",
        metavar="DIR",
        default=None,
        help="the golden folder (default: the ini option splinefig_golden_dir, tests/golden)",
    )
    parser.addini(
        "splinefig_golden_dir",
        "golden folder, relative to the rootdir (default tests/golden)",
        default="tests/golden",
    )


def pytest_configure(config: Any) -> None:
    config.stash[_FAILURES] = []
    config.addinivalue_line("markers", "splinefig: a test that checks splinefig golden images")


def _golden_dir(config: Any) -> Path:
    given = config.getoption("--splinefig-golden-dir")
    if given:
        return Path(given).resolve()
    return Path(config.rootpath) / config.getini("splinefig_golden_dir")


class GoldenChecker:
    """What the ``splinefig_golden`` fixture gives a test."""

    def __init__(self, config: Any) -> None:
        self._config = config
        self.golden_dir = _golden_dir(config)
        self.update = bool(config.getoption("--splinefig-update"))
        report = config.getoption("--splinefig-report")
        self.report_dir = Path(report).resolve() if report else None

    def path(self, name: str) -> Path:
        """The golden file of ``name`` (``NAME.png`` under the golden folder)."""
        if not name or name.startswith(("/", "\\")) or ".." in Path(name).parts:
            raise ValueError(f"golden name {name!r} must be a relative path inside the folder")
        return self.golden_dir / f"{name}.png"

    def check(
        self,
        figure_or_png: Union[bytes, Any],
        name: str,
        threshold: float = 0.0,
        max_diff_pixels: int = 0,
    ) -> None:
        """Checks a :class:`splinefig.Figure` (drawn as PNG) or PNG bytes against the
        golden ``name``; fails the test when it is missing or differs."""
        png = figure_or_png.to_png() if hasattr(figure_or_png, "to_png") else bytes(figure_or_png)
        golden = self.path(name)
        if self.update:
            golden.parent.mkdir(parents=True, exist_ok=True)
            if not golden.exists() or golden.read_bytes() != png:
                _native.write_atomic(str(golden), png)
            return
        if not golden.exists():
            self._record(name, None, png)
            pytest.fail(
                f"golden {name}: {golden} is missing; run pytest --splinefig-update to write it",
                pytrace=False,
            )
        expected = golden.read_bytes()
        if expected == png:
            return
        with tempfile.TemporaryDirectory() as tmp:
            actual_path = Path(tmp) / "actual.png"
            actual_path.write_bytes(png)
            r = diff(str(golden), str(actual_path), threshold=threshold, include_aa=True)
        if r.diff_pixels <= max_diff_pixels and not r.size_mismatch:
            return
        self._record(name, golden, png)
        sizes = (
            f"; size {r.expected_size[0]}x{r.expected_size[1]} -> "
            f"{r.actual_size[0]}x{r.actual_size[1]}"
            if r.size_mismatch
            else ""
        )
        where = f"; see {self.report_dir / 'index.html'}" if self.report_dir else ""
        pytest.fail(
            f"golden {name}: {r.diff_pixels} of {r.total_pixels} pixels differ from {golden} "
            f"(threshold {threshold}, {max_diff_pixels} allowed){sizes}{where}; "
            f"pytest --splinefig-update accepts the change",
            pytrace=False,
        )

    def _record(self, name: str, golden: Any, png: bytes) -> None:
        self._config.stash[_FAILURES].append(name)
        if self.report_dir is None:
            return
        actual = self.report_dir / "actual" / f"{name}.png"
        actual.parent.mkdir(parents=True, exist_ok=True)
        _native.write_atomic(str(actual), png)
        (self.report_dir / "expected").mkdir(parents=True, exist_ok=True)
        if golden is not None:
            expected = self.report_dir / "expected" / f"{name}.png"
            expected.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(golden, expected)


@pytest.fixture
def splinefig_golden(request: Any) -> GoldenChecker:
    """Checks figures against golden PNGs (see the module documentation)."""
    return GoldenChecker(request.config)


def pytest_sessionfinish(session: Any, exitstatus: Any) -> None:
    config = session.config
    report = config.getoption("--splinefig-report")
    failures = config.stash.get(_FAILURES, [])
    if not report or not failures:
        return
    out = Path(report).resolve()
    (out / "expected").mkdir(parents=True, exist_ok=True)
    summary = _native.suite_report(
        str(out / "expected"), str(out / "actual"), str(out), "splinefig golden failures"
    )
    tr = config.pluginmanager.get_plugin("terminalreporter")
    if tr is not None:
        tr.write_line(f"splinefig goldens: {summary}; report: {out / 'index.html'}")


def pytest_report_header(config: Any) -> str:
    return f"splinefig {_native.__version__}: goldens in {os.fspath(_golden_dir(config))}"
