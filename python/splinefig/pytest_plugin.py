"""Golden-image tests in pytest (registered by the wheel's ``pytest11`` entry point).

A test asks for the ``splinefig_golden`` fixture and checks a figure (or PNG bytes)
against ``tests/golden/NAME.png``, NAME being the test's name unless given::

    def test_decay(splinefig_golden):
        fig = splinefig.Figure(size="8cmx6cm", dpi=150, axes=True).curve(points)
        splinefig_golden.check(fig)  # tests/golden/test_decay.png; check(fig, "decay") names it

- A missing golden fails (as pytest-mpl does). ``pytest --splinefig-update`` writes the
  goldens of the checks that are missing or differ, and those checks still fail (as
  Rust's ``UPDATE_GOLDEN=1``): nothing lands unreviewed; run again without it.
- Every failed check saves ``expected.png``, ``actual.png`` and ``diff.png`` in
  ``.splinefig/golden-failures/NAME/`` under the rootdir (``--splinefig-failure-dir`` or
  the ini option ``splinefig_failure_dir`` moves it), and its message names the folder.
- ``--splinefig-report DIR`` writes, at the end of the session, ``DIR/index.html`` (the
  page ``splinefig diff --report`` makes: expected, actual and diff of every failure, with
  the same pixel counts as the messages and the command that accepts them into the
  golden folder) and ``DIR/junit.xml``, from ``DIR/expected`` and ``DIR/actual``.
- The golden folder is ``tests/golden`` under pytest's rootdir; the ini option
  ``splinefig_golden_dir`` or ``--splinefig-golden-dir`` moves it.

Bytes equal to the golden's pass at once; otherwise the pixels are compared with
pixelmatch's metric (``threshold``, 0 by default: exact; anti-aliased pixels counted) and
at most ``max_diff_pixels`` may differ."""

from __future__ import annotations

import os
import re
import shlex
import shutil
import tempfile
from pathlib import Path
from typing import Any, Optional, Union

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
        help="write the drawn images as the goldens (new ones and those that differ); "
        "those checks still fail, so that no golden lands unreviewed",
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
    group.addoption(
        "--splinefig-failure-dir",
        metavar="DIR",
        default=None,
        help="where each failed check saves expected.png, actual.png and diff.png, in "
        "DIR/NAME/ (default: the ini option splinefig_failure_dir, .splinefig/golden-failures)",
    )
    parser.addini(
        "splinefig_failure_dir",
        "folder of the failed checks' images, relative to the rootdir "
        "(default .splinefig/golden-failures)",
        default=".splinefig/golden-failures",
    )
    parser.addini(
        "splinefig_golden_dir",
        "golden folder, relative to the rootdir (default tests/golden)",
        default="tests/golden",
    )


def pytest_configure(config: Any) -> None:
    config.stash[_FAILURES] = []
    config.addinivalue_line("markers", "splinefig: a test that checks splinefig golden images")


def _failure_dir(config: Any) -> Path:
    given = config.getoption("--splinefig-failure-dir")
    if given:
        return Path(given).resolve()
    return Path(config.rootpath) / config.getini("splinefig_failure_dir")


def _golden_dir(config: Any) -> Path:
    given = config.getoption("--splinefig-golden-dir")
    if given:
        return Path(given).resolve()
    return Path(config.rootpath) / config.getini("splinefig_golden_dir")


_NOT_IN_NAME = re.compile(r"[^A-Za-z0-9_.-]+")


class GoldenChecker:
    """What the ``splinefig_golden`` fixture gives a test."""

    def __init__(self, config: Any, test_name: str = "golden") -> None:
        self._config = config
        self.golden_dir = _golden_dir(config)
        self.failure_dir = _failure_dir(config)
        self.update = bool(config.getoption("--splinefig-update"))
        report = config.getoption("--splinefig-report")
        self.report_dir = Path(report).resolve() if report else None
        self._test_name = _NOT_IN_NAME.sub("_", test_name).strip("_") or "golden"
        self._unnamed = 0
        self.written: list = []

    def path(self, name: str) -> Path:
        """The golden file of ``name`` (``NAME.png`` under the golden folder)."""
        if not name or name.startswith(("/", "\\")) or ".." in Path(name).parts:
            raise ValueError(f"golden name {name!r} must be a relative path inside the folder")
        return self.golden_dir / f"{name}.png"

    def _default_name(self) -> str:
        """The test's name (``test_decay``, ``test_grid_a-1`` for ``test_grid[a-1]``), with
        ``_2``, ``_3``... for its second and later unnamed checks (as pytest-mpl names
        its baselines)."""
        self._unnamed += 1
        return self._test_name if self._unnamed == 1 else f"{self._test_name}_{self._unnamed}"

    def check(
        self,
        figure_or_png: Union[bytes, Any],
        name: Optional[str] = None,
        threshold: float = 0.0,
        max_diff_pixels: int = 0,
    ) -> None:
        """Checks a :class:`splinefig.Figure` (drawn as PNG) or PNG bytes against the
        golden ``name`` (by default the test's name); fails the test when it is missing or
        differs, and under ``--splinefig-update`` when it writes the golden."""
        png = figure_or_png.to_png() if hasattr(figure_or_png, "to_png") else bytes(figure_or_png)
        name = self._default_name() if name is None else name
        golden = self.path(name)
        failed = self.failure_dir / name
        r = None
        if golden.exists():
            if golden.read_bytes() == png:
                shutil.rmtree(failed, ignore_errors=True)
                return
            with tempfile.TemporaryDirectory() as tmp:
                actual_path = Path(tmp) / "actual.png"
                actual_path.write_bytes(png)
                r = diff(str(golden), str(actual_path), threshold=threshold, include_aa=True)
            if r.diff_pixels <= max_diff_pixels and not r.size_mismatch:
                shutil.rmtree(failed, ignore_errors=True)
                return
        if self.update:
            # As Rust's UPDATE_GOLDEN=1: the golden is written and the run still fails, so
            # that no golden lands unreviewed.
            golden.parent.mkdir(parents=True, exist_ok=True)
            _native.write_atomic(str(golden), png)
            shutil.rmtree(failed, ignore_errors=True)
            why = "missing" if r is None else f"{r.diff_pixels} pixels changed"
            # The test goes on (its other checks write theirs too) and fails at its end.
            self.written.append(f"golden {name}: wrote {golden} ({why}; --splinefig-update)")
            return
        self._record(name, golden if r is not None else None, png, threshold, failed)
        where = f"; the report is {self.report_dir / 'index.html'}" if self.report_dir else ""
        if r is None:
            pytest.fail(
                f"golden {name}: {golden} is missing; the drawn image is {failed / 'actual.png'}"
                f"{where}; pytest --splinefig-update writes it",
                pytrace=False,
            )
        sizes = (
            f"; size {r.expected_size[0]}x{r.expected_size[1]} -> "
            f"{r.actual_size[0]}x{r.actual_size[1]}"
            if r.size_mismatch
            else ""
        )
        pytest.fail(
            f"golden {name}: {r.diff_pixels} of {r.total_pixels} pixels differ from {golden} "
            f"(threshold {threshold}, {max_diff_pixels} allowed){sizes}; expected, actual and "
            f"diff images are in {failed}{where}; pytest --splinefig-update accepts the change",
            pytrace=False,
        )

    def _record(self, name: str, golden: Any, png: bytes, threshold: float, failed: Path) -> None:
        """Saves the failure's images in ``failed`` (and in the report's folders)."""
        self._config.stash[_FAILURES].append((name, threshold))
        failed.mkdir(parents=True, exist_ok=True)
        _native.write_atomic(str(failed / "actual.png"), png)
        for stale in ("expected.png", "diff.png"):
            (failed / stale).unlink(missing_ok=True)
        if golden is not None:
            shutil.copyfile(golden, failed / "expected.png")
            diff(
                str(golden),
                str(failed / "actual.png"),
                threshold=threshold,
                include_aa=True,
                diff_out=str(failed / "diff.png"),
            )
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


_CHECKER = pytest.StashKey[GoldenChecker]()


@pytest.fixture
def splinefig_golden(request: Any) -> GoldenChecker:
    """Checks figures against golden PNGs (see the module documentation)."""
    checker = GoldenChecker(request.config, request.node.name)
    request.node.stash[_CHECKER] = checker
    return checker


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: Any, call: Any) -> Any:
    """A test whose checks wrote goldens (``--splinefig-update``) fails once it has run,
    naming each, as Rust's ``UPDATE_GOLDEN=1`` does: no golden lands unreviewed."""
    outcome = yield
    report = outcome.get_result()
    checker = item.stash.get(_CHECKER, None)
    if call.when == "call" and report.passed and checker is not None and checker.written:
        report.outcome = "failed"
        report.longrepr = (
            "; ".join(checker.written)
            + "; the run fails so that no golden lands unreviewed: look at them, then run "
            "pytest again without --splinefig-update"
        )


def pytest_sessionfinish(session: Any, exitstatus: Any) -> None:
    config = session.config
    report = config.getoption("--splinefig-report")
    failures = config.stash.get(_FAILURES, [])
    if not report or not failures:
        return
    out = Path(report).resolve()
    (out / "expected").mkdir(parents=True, exist_ok=True)
    # The page counts pixels as the failures did (the smallest threshold of them, anti-aliased
    # pixels included), and its accept command updates the tests' own golden folder.
    golden_dir = os.fspath(_golden_dir(config))
    accept = (
        f"pytest --splinefig-update   (or: splinefig diff {shlex.quote(golden_dir)} "
        f"{shlex.quote(os.fspath(out / 'actual'))} --update)"
    )
    summary = _native.suite_report(
        str(out / "expected"),
        str(out / "actual"),
        str(out),
        "splinefig golden failures",
        threshold=min(t for _, t in failures),
        include_aa=True,
        accept=accept,
    )
    tr = config.pluginmanager.get_plugin("terminalreporter")
    if tr is not None:
        tr.write_line(f"splinefig goldens: {summary}; report: {out / 'index.html'}")


def pytest_report_header(config: Any) -> str:
    return f"splinefig {_native.__version__}: goldens in {os.fspath(_golden_dir(config))}"
