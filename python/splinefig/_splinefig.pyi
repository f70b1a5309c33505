"""Type stubs of the native module (the Python API is in splinefig/__init__.py)."""

from typing import Any, Optional, Sequence

import numpy as np

__version__: str

class Error(Exception):
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]

class ReadError(Error): ...
class FitError(Error): ...
class LimitError(Error): ...
class OptionError(Error): ...
class OutputError(Error): ...

class _Spline:
    dim: int
    knots: np.ndarray
    coefficients: np.ndarray
    param: str
    bc: str
    closed: bool
    def evaluate(self, t: np.ndarray, order: int) -> np.ndarray: ...
    def sample(self, per_segment: int) -> tuple[np.ndarray, np.ndarray]: ...
    def flatten(self, tolerance: float) -> tuple[np.ndarray, np.ndarray]: ...
    def arc_lengths(self) -> np.ndarray: ...
    def sample_by_arc_length(self, n: int) -> tuple[np.ndarray, np.ndarray]: ...

def fit(
    points: np.ndarray,
    param: str,
    bc: str,
    closed: bool,
    start_tangent: Optional[Sequence[float]] = None,
    end_tangent: Optional[Sequence[float]] = None,
    t: Optional[Sequence[float]] = None,
) -> tuple[_Spline, list[str]]: ...
def read(path: str, **options: Any) -> tuple[list[dict], list[tuple[str, str]], Optional[str]]: ...
def render(
    curves: list[tuple[Any, Optional[str], Optional[str]]],
    settings: list[tuple[str, str]],
    format: str,
    style_file: Optional[str] = None,
    points_file: Optional[str] = None,
    read: Optional[dict] = None,
    param: str = "uniform",
    bc: str = "natural",
    closed: bool = False,
) -> tuple[bytes, list[tuple[str, str]]]: ...
def render_panels(
    panels: list[tuple[Any, ...]],
    page: list[tuple[str, str]],
    grid: tuple[int, int, str, str, str, str, float],
    format: str,
) -> tuple[bytes, list[tuple[str, str]]]: ...
def diff(
    expected: Any,
    actual: Any,
    threshold: float = 0.1,
    include_aa: bool = False,
    alpha_background: str = "white",
    style: str = "overlay",
    ignore: Sequence[Sequence[int]] = ...,
    diff_out: Optional[str] = None,
) -> dict: ...
def diff_dirs(
    expected: str,
    actual: str,
    threshold: float = 0.1,
    include_aa: bool = False,
    max_diff_pixels: Optional[int] = None,
    jobs: Optional[int] = None,
    diff_dir: Optional[str] = None,
) -> str: ...
def suite_report(
    expected: str,
    actual: str,
    out: str,
    title: str,
    threshold: float = 0.1,
    include_aa: bool = False,
    accept: Optional[str] = None,
) -> str: ...
def main(argv: list[str]) -> int: ...
def write_atomic(path: str, data: bytes) -> None: ...
def option_names() -> list[str]: ...
def switch_names() -> list[str]: ...
