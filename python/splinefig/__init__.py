"""Smooth parametric cubic splines through points, and figures of them.

splinefig fits a parametric cubic spline x(t), y(t) (and z(t)) through points: one
tridiagonal solve, O(N); flattens it within a tolerance; and draws figures as PNG, SVG or
PDF. This package is the Rust library itself (built with PyO3): numpy arrays in and out,
the GIL released while it works, the same options and the same bytes as the
``splinefig`` command, which the wheel also installs.

>>> import numpy as np, splinefig
>>> s = splinefig.fit(np.array([[0, 0], [1, 2], [3, 3], [4, 1]]), param="uniform")
>>> s(1.0)
array([1., 2.])
>>> png = splinefig.Figure(size="8cmx6cm", dpi=150, axes=True).curve(s, name="fit").to_png()
"""

from __future__ import annotations

import difflib
import json
import os
import re
import sys
import warnings
from typing import Any, Iterable, Optional, Sequence, Union

import numpy as np

from . import _splinefig as _native
from ._splinefig import (
    Error,
    FitError,
    LimitError,
    OptionError,
    OutputError,
    ReadError,
    __version__,
)

__all__ = [
    "Curve",
    "Panel",
    "DiffReport",
    "Error",
    "Figure",
    "FitError",
    "LimitError",
    "OptionError",
    "OutputError",
    "ReadError",
    "Spline",
    "SplinefigNote",
    "SplinefigWarning",
    "SuiteResult",
    "diff",
    "diff_dirs",
    "fit",
    "option_names",
    "read",
]

PathLike = Union[str, "os.PathLike[str]"]


class SplinefigWarning(UserWarning):
    """Something was dropped, cut, merged or cannot be shown as asked (file, line, what)."""


class SplinefigNote(SplinefigWarning):
    """A choice splinefig made and says so: a first line taken as a header, a scale chosen."""


def _say(said: Iterable[tuple], verbose: bool = False) -> None:
    """Warns of what was said, as (text, kind): ``warning``, ``note``, or ``routine`` (a
    note of the ordinary reading, said only with ``verbose``), at the user's line."""
    level = _user_stacklevel()
    for text, kind in said:
        if kind == "routine" and not verbose:
            continue
        category = SplinefigWarning if kind == "warning" else SplinefigNote
        warnings.warn(_pythonic(text), category, stacklevel=level)


_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


def _user_stacklevel() -> int:
    """The ``stacklevel`` of the first frame outside this package, counted from the
    function that calls this one: a warning points at the user's line."""
    frame = sys._getframe(1)
    level = 1
    while frame is not None and os.path.dirname(os.path.abspath(frame.f_code.co_filename)) == _PACKAGE_DIR:
        frame = frame.f_back
        level += 1
    return level


# Words that follow a flag in a message without being its value (`--columns chooses others`).
_PROSE = frozenset(
    "a an and are as cannot chooses draws expects first for gives in is joins keeps lists "
    "makes must needs of on or overrides reads says selects sets smooths takes that the to "
    "with".split()
)
# Reading and fitting keywords by flag, with True for those without a value.
_READ_FLAGS = {
    "columns": False, "t-column": False, "labels": False, "3d": True, "missing": False,
    "decimal-comma": True, "delimiter": False, "index": False, "group": False,
    "timefmt": False, "skip-rows": False, "thousands": False, "gaps": False,
    "weights": False, "param": False, "bc": False, "closed": True, "smooth": False,
    "start-tangent": False, "end-tangent": False,
}
_FLAG = re.compile(r"--([a-z0-9][a-z0-9-]*)(?: ('[^']*'|\"[^\"]*\"|[^\s`);]+))?")


def _keyword(m: "re.Match[str]") -> str:
    flag, value = m.group(1), m.group(2)
    if flag in _READ_FLAGS:
        switch = _READ_FLAGS[flag]
    elif flag in _OPTIONS:
        switch = flag in _SWITCHES
    else:
        return m.group(0)
    name = "three_d" if flag == "3d" else flag.replace("-", "_")
    if switch:
        return f"{name}=True" + (f" {value}" if value else "")
    if value is None:
        return f"{name}="
    tail = ""
    while value and value[-1] in ":.,":
        value, tail = value[:-1], value[-1] + tail
    if not value or value.lower() in _PROSE or value.startswith("("):
        return f"{name}= {m.group(2)}"
    if value[0] in "'\"":
        value = value[1:-1]
    if re.fullmatch(r"-?[0-9]+(\.[0-9]+)?", value):
        return f"{name}={value}{tail}"
    return f'{name}="{value}"{tail}'


def _pythonic(text: str) -> str:
    """A message of the library in Python's words: ``--aspect equal`` as
    ``aspect="equal"``, ``--3d`` as ``three_d=True``."""
    return _FLAG.sub(_keyword, text)


def _points(points: Any) -> np.ndarray:
    a = np.ascontiguousarray(np.asarray(points, dtype=np.float64))
    if a.ndim != 2 or a.shape[1] not in (2, 3):
        raise OptionError(
            f"points must be an (N, 2) or (N, 3) array or a sequence of pairs or triples, "
            f"got shape {a.shape}"
        )
    return a


class Spline:
    """A fitted parametric cubic spline: x(t), y(t) (and z(t)) in data units.

    Segment ``i`` is ``v(t) = a u^3 + b u^2 + c u + d`` with ``u = t - knots[i]`` for every
    coordinate (:attr:`coefficients`). Evaluation outside the knots extends the end
    segments (a closed curve wraps ``t`` by its period).
    """

    __slots__ = ("_s",)

    def __init__(self, native: Any) -> None:
        self._s = native

    @property
    def dim(self) -> int:
        """2 or 3."""
        return self._s.dim

    @property
    def knots(self) -> np.ndarray:
        """The parameter values t_0 < ... < t_N of the points."""
        return self._s.knots

    @property
    def coefficients(self) -> np.ndarray:
        """Shape (segments, dim, 4): a, b, c, d of each segment and coordinate."""
        return self._s.coefficients

    @property
    def smoothing(self) -> Optional[dict]:
        """A smoothing spline's figures: ``method``, ``lambda``, ``df``, ``gcv``, ``rss``,
        ``rms``; ``None`` for an interpolating spline."""
        return self._s.smoothing

    @property
    def residuals(self) -> Optional[np.ndarray]:
        """A smoothing spline's residuals (measured minus fitted), shape (N, dim); ``None``
        for an interpolating spline (which goes through its points)."""
        return self._s.residuals

    @property
    def segments(self) -> int:
        """The number of segments N."""
        return len(self._s.knots) - 1

    @property
    def param(self) -> str:
        """``uniform``, ``chord``, ``centripetal`` or ``column`` (knots of your own)."""
        return self._s.param

    @property
    def bc(self) -> str:
        """``natural``, ``not-a-knot``, ``clamped`` or ``periodic``."""
        return self._s.bc

    @property
    def closed(self) -> bool:
        """True for a closed (periodic) curve."""
        return self._s.closed

    def derivative(self, t: Any, order: int = 1) -> np.ndarray:
        """The ``order``-th derivative (0 to 3) at ``t``: shape ``t.shape + (dim,)``."""
        arr = np.asarray(t, dtype=np.float64)
        out = self._s.evaluate(np.ascontiguousarray(arr.reshape(-1)), int(order))
        return out[0] if arr.ndim == 0 else out.reshape(arr.shape + (self.dim,))

    def __call__(self, t: Any) -> np.ndarray:
        """The position at ``t`` (a number or an array of them)."""
        return self.derivative(t, order=0)

    def sample(self, per_segment: int = 4, with_t: bool = False) -> Any:
        """``per_segment`` equal parameter steps per segment (the article's table): the
        points (M, dim), or ``(t, points)`` with ``with_t``."""
        t, p = self._s.sample(int(per_segment))
        return (t, p) if with_t else p

    def flatten(self, tolerance: float, with_t: bool = False) -> Any:
        """A polyline within ``tolerance`` (data units) of the curve, guaranteed."""
        t, p = self._s.flatten(float(tolerance))
        return (t, p) if with_t else p

    def arc_lengths(self) -> np.ndarray:
        """The arc length of each segment, data units (relative error below 1e-11)."""
        return self._s.arc_lengths()

    def arc_length(self) -> float:
        """The length of the whole curve, data units."""
        return float(self._s.arc_lengths().sum())

    def sample_by_arc_length(self, n: int, with_t: bool = False) -> Any:
        """``n`` points evenly spaced along the curve (arc length), ends included."""
        t, p = self._s.sample_by_arc_length(int(n))
        return (t, p) if with_t else p

    def __repr__(self) -> str:
        return (
            f"Spline(dim={self.dim}, segments={self.segments}, param={self.param!r}, "
            f"bc={self.bc!r})"
        )


def fit(
    points: Any,
    param: str = "uniform",
    bc: str = "natural",
    closed: bool = False,
    start_tangent: Optional[Sequence[float]] = None,
    end_tangent: Optional[Sequence[float]] = None,
    t: Optional[Sequence[float]] = None,
    smooth: Optional[str] = None,
    weights: Optional[Sequence[float]] = None,
) -> Spline:
    """Fits a parametric cubic spline through ``points`` ((N, 2) or (N, 3)).

    ``param``: ``uniform`` (t = 0..N-1, the default of every door: the CLI, Rust and
    :class:`Figure`), ``chord``, ``centripetal``, ``x`` (y as a function
    of x, scipy's ``CubicSpline(x, y)``: x must increase strictly); or give the knots as
    ``t``. ``bc``: ``natural``, ``not-a-knot``, ``clamped`` (with ``start_tangent`` and
    ``end_tangent``, dP/dt at the ends) or ``periodic`` (the same as ``closed=True``: a
    closed curve, the last point joined to the first). Consecutive duplicate points are
    merged where chord or centripetal knots need distinct points, with a warning.

    ``smooth``: a smoothing spline instead of interpolation, as ``--smooth``: ``"auto"``
    (lambda by generalised cross-validation), ``"lambda=V"``, ``"df=V"`` or ``"rms=V"``;
    ``weights`` (one positive number per point) weight it. The result's
    :attr:`Spline.smoothing` and :attr:`Spline.residuals` say what was chosen.
    """
    a = _points(points)
    native, said = _native.fit(
        a,
        param,
        bc,
        bool(closed),
        None if start_tangent is None else [float(x) for x in start_tangent],
        None if end_tangent is None else [float(x) for x in end_tangent],
        None if t is None else [float(x) for x in t],
        smooth,
        None if weights is None else [float(x) for x in weights],
    )
    _say((w, "warning") for w in said)
    return Spline(native)


class Curve:
    """One curve of a point file: a block, or the part of one between missing values."""

    __slots__ = ("name", "points", "lines", "series", "dataset", "block", "t", "labels")

    def __init__(self, d: dict) -> None:
        for k in self.__slots__:
            setattr(self, k, d[k])

    def __repr__(self) -> str:
        return (
            f"Curve(name={self.name!r}, points=<{self.points.shape[0]}x{self.points.shape[1]}>, "
            f"lines={self.lines[0] if self.lines else None}..{self.lines[-1] if self.lines else None})"
        )


def read(path: PathLike, *, verbose: bool = False, **reader_options: Any) -> list:
    """The curves of a point file (CSV, TSV, whitespace columns, airfoil files...), each
    with its series name, points (N, 2|3) and source lines. Options are the CLI's reading
    flags with ``_`` for ``-``: ``columns``, ``t_column``, ``labels``, ``three_d``,
    ``missing``, ``decimal_comma``, ``delimiter``, ``index``, ``group``, ``timefmt``,
    ``skip_rows``, ``thousands``, ``gaps`` (``"break"`` or ``"join"``).
    What the reader guessed or dropped is said as a :class:`SplinefigWarning` (or
    :class:`SplinefigNote`); ``verbose=True`` adds the notes of an ordinary reading (the
    line read as the header), as the CLI's ``-v``."""
    curves, said, _title = _native.read(os.fspath(path), **reader_options)
    _say(said, verbose)
    return [Curve(c) for c in curves]


def option_names() -> list:
    """Every figure option (the flags of ``splinefig render``, ``_`` for ``-`` as keywords)."""
    return [n.replace("-", "_") for n in _native.option_names()]


_OPTIONS = set(_native.option_names())
_SWITCHES = set(_native.switch_names())


def _flag_value(name: str, value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return ",".join(str(v) for v in value)
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    return str(value)


# matplotlib's keywords with an obvious figure option, and their values.
_MPL_FIGURE = {"linewidth": "stroke_width", "lw": "stroke_width", "linestyle": "dash",
               "ls": "dash", "markersize": "marker_size", "ms": "marker_size"}
_MPL_DASH = {"-": "solid", "solid": "solid", "--": "dashed", "dashed": "dashed",
             ":": "dotted", "dotted": "dotted", "-.": "dashdot", "dashdot": "dashdot"}


def _mpl_figure_option(key: str, value: Any) -> tuple:
    """A matplotlib keyword of a figure as its option: ``linewidth=1`` as
    ``stroke_width=1``, ``linestyle="--"`` as ``dash="dashed"``."""
    name = _MPL_FIGURE[key]
    if name == "dash":
        if value not in _MPL_DASH:
            raise OptionError(
                f"{key}={value!r}: the dashes are dash= solid, dashed, dotted or dashdot "
                f"(matplotlib's '-', '--', ':', '-.')"
            )
        value = _MPL_DASH[value]
    return name, value


def _curve_hint(key: str) -> str:
    """What a keyword curve() does not take is, and where it goes."""
    option = _MPL_FIGURE.get(key, key)
    if option.replace("_", "-") in _OPTIONS:
        return (
            f"curve() takes name= (or label=) and color=; {key!r} is a figure option, for every curve: "
            f"Figure({key}=...) or fig.set({option}=...), and series_style=\"auto\" cycles "
            f"dashes and markers per curve"
        )
    near = difflib.get_close_matches(key, ["name", "label", "color"], n=1)
    return (
        f"curve() takes name= (or label=) and color=; {key!r} is no option"
        + (f" (did you mean {near[0]}=?)" if near else "")
        + "; splinefig.option_names() lists the figure's"
    )


class Figure:
    """A figure of curves, drawn as ``splinefig render`` draws it.

    Every figure option of the CLI is a keyword (``size="16cmx12cm"``, ``dpi=300``,
    ``axes=True``, ``marker="none"``, ``xlim=(0, 10)``, ``stroke_width="1pt"``...: the same
    table, defaults and checks; ``splinefig style --default`` lists them). ``style`` is a
    style file; ``param``, ``bc``, ``closed`` and ``smooth`` (as ``--smooth``: ``"auto"``,
    ``"df=7"``...) say how points are fitted, with the CLI's defaults (``uniform``,
    ``natural``, no smoothing, as :func:`fit`: the same options give the same bytes as
    ``splinefig render``). ``verbose=True`` also says the notes of an ordinary reading
    (the header row read, the aspect chosen), as the CLI's ``-v``. In Jupyter a figure
    shows itself.
    """

    def __init__(
        self,
        *,
        style: Optional[PathLike] = None,
        param: str = "uniform",
        bc: str = "natural",
        closed: bool = False,
        smooth: Optional[str] = None,
        verbose: bool = False,
        **options: Any,
    ) -> None:
        self._curves: list = []
        self._verbose = bool(verbose)
        self._settings: list = []
        self._style = None if style is None else os.fspath(style)
        self._fit = (param, bc, bool(closed), smooth)
        self._file: Optional[str] = None
        self._read: dict = {}
        self._panels: Optional[list] = None
        self._grid: tuple = ()
        self.set(**options)

    @classmethod
    def from_file(
        cls, path: PathLike, *, read: Optional[dict] = None, **options: Any
    ) -> "Figure":
        """The figure of a point file, as ``splinefig render FILE`` draws it; ``read`` holds
        :func:`read`'s options."""
        f = cls(**options)
        f._file = os.fspath(path)
        f._read = dict(read or {})
        return f

    def set(self, **options: Any) -> "Figure":
        """Sets figure options (see the class); returns the figure. matplotlib's
        ``linewidth``/``lw``, ``linestyle``/``ls`` (``"--"``...), ``markersize``/``ms`` and
        ``figsize=(w, h)`` (inches) are taken as ``stroke_width``, ``dash``,
        ``marker_size`` and ``size``."""
        for key, value in options.items():
            if key in _MPL_FIGURE:
                key, value = _mpl_figure_option(key, value)
            if key == "figsize":
                w, h = value
                key, value = "size", f"{w}inx{h}in"
            name = key.replace("_", "-")
            if name not in _OPTIONS:
                near = difflib.get_close_matches(name, sorted(_OPTIONS), n=1)
                hint = f" (did you mean {near[0].replace('-', '_')}?)" if near else ""
                raise OptionError(f"no figure option {key!r}{hint}")
            if value is None:
                continue
            self._settings.append((name, _flag_value(name, value)))
        return self

    def curve(
        self,
        data: Any,
        y: Any = None,
        name: Optional[str] = None,
        color: Optional[str] = None,
        *,
        label: Optional[str] = None,
        **other: Any,
    ) -> "Figure":
        """Adds a curve: points ((N, 2|3) array or sequence), or x and y as two arrays
        (``curve(x, y)``, as matplotlib's ``plot``), fitted when drawn with the figure's fit
        options and in its axes' space; or a :class:`Spline` drawn as it is. ``name`` (or
        ``label=``, matplotlib's word) is its legend entry; ``color`` a CSS colour,
        ``#rrggbb``, or matplotlib's ``C0``-``C9``, ``tab:blue`` and ``r``/``g``/``b``/``k``
        (else the palette's).

        Markers, dashes and widths are the figure's options, for every curve
        (``Figure(marker=..., dash="dashed", stroke_width="1pt")``, or matplotlib's
        ``linestyle="--"`` and ``linewidth=1``; ``series_style="auto"`` cycles dashes and
        markers per curve); a curve of its own takes only a name and a colour."""
        if isinstance(y, str):  # curve(points, "name"): the name given by position
            y, name = None, y if name is None else name
        if label is not None:
            if name is not None and name != label:
                raise OptionError(f"curve(): name={name!r} and label={label!r} disagree: give one")
            name = label
        if other:
            raise OptionError(_curve_hint(sorted(other)[0]))
        if y is not None:
            if isinstance(data, Spline):
                raise OptionError("curve(spline, y): a Spline is drawn as it is; y is for x and y arrays")
            x_arr = np.asarray(data, dtype=np.float64)
            y_arr = np.asarray(y, dtype=np.float64)
            if x_arr.ndim != 1 or x_arr.shape != y_arr.shape:
                raise OptionError(
                    f"curve(x, y): x and y must be 1-D arrays of one length, got shapes "
                    f"{x_arr.shape} and {y_arr.shape}"
                )
            data = np.column_stack([x_arr, y_arr])
        native = data._s if isinstance(data, Spline) else _points(data)
        self._curves.append((native, name, color))
        return self

    def plot(self, x: Any, y: Any = None, *, label: Optional[str] = None,
             color: Optional[str] = None, **other: Any) -> "Figure":
        """matplotlib's word for :meth:`curve`: ``plot(x, y, label=..., color=...)`` (or
        ``plot(points)``), a smooth curve through the points, with their markers."""
        return self.curve(x, y, color=color, label=label, **other)

    def scatter(self, *args: Any, **kwargs: Any) -> "Figure":
        """Not built: splinefig draws a curve through points, with a marker at each. Raises
        an :class:`OptionError` that names what does exist."""
        raise OptionError(
            "scatter(): splinefig draws curves through points, with a marker at every point; "
            "markers alone are not built. curve(x, y) or plot(x, y) draws the points with "
            "their curve; Figure(marker=\"circle\") sets the markers"
        )

    def savefig(self, path: PathLike, dpi: Optional[float] = None,
                format: Optional[str] = None) -> None:
        """matplotlib's word for :meth:`save`: the format from ``format`` or the
        extension; ``dpi`` draws at that resolution (lengths with units follow it) without
        changing the figure."""
        if dpi is None and format is None:
            return self.save(path)
        p = os.fspath(path)
        ext = (format or os.path.splitext(p)[1].lstrip(".")).lower()
        if ext not in ("png", "svg", "pdf"):
            raise OptionError(f"{p}: the format must be png, svg or pdf")
        saved = list(self._settings)
        try:
            if dpi is not None:
                self.set(dpi=dpi)
            _native.write_atomic(p, self.render(ext))
        finally:
            self._settings = saved

    def subplots(
        self,
        nrows: int = 1,
        ncols: int = 1,
        *,
        sharex: Union[bool, str] = False,
        sharey: Union[bool, str] = False,
        labels: str = "a",
        order: str = "row",
        gap: float = 0.0,
        legend: str = "panel",
        label_weight: str = "bold",
        squeeze: bool = True,
    ) -> Any:
        """Makes the figure a grid of ``nrows`` x ``ncols`` panels, as matplotlib's
        ``plt.subplots``, and returns them: a :class:`Panel` (1x1), a list (one row or
        column) or a list of rows. Each panel takes curves, a title, labels and limits;
        the figure's options (size, dpi, axes...) apply to every panel, its ``title`` is
        the whole figure's. ``sharex``/``sharey``: ``True`` or ``"all"``, ``"row"``,
        ``"col"``/``"column"``, ``False`` or ``"none"`` (one window per group, tick labels
        on the outer panels); ``labels``: ``"a"``, ``"A"``, ``"i"`` or ``"none"`` (the
        panels' letters); ``gap``: pixels between cells; ``legend``: ``"panel"`` (each
        panel's own, where ``legend=True`` asks for one) or ``"figure"`` (one legend below
        the panels, each series name once: the CLI's ``--legend figure``). Frames line up
        in rows and columns, as the CLI's ``render --panels`` draws them;
        ``label_weight``: ``"bold"`` or ``"normal"`` letters."""
        def share(v: Union[bool, str], name: str) -> str:
            if v is True:
                return "all"
            if v is False or v is None:
                return "none"
            word = {"col": "column"}.get(str(v), str(v))
            if word not in ("none", "all", "row", "column"):
                raise OptionError(f"{name}={v!r}: True, False, 'all', 'row', 'col' or 'none'")
            return word
        rows, cols = int(nrows), int(ncols)
        if rows < 1 or cols < 1:
            raise OptionError(f"subplots({nrows}, {ncols}): a grid needs a row and a column")
        if legend not in ("panel", "figure"):
            raise OptionError(f"legend={legend!r}: 'panel' or 'figure'")
        if label_weight not in ("bold", "normal"):
            raise OptionError(f"label_weight={label_weight!r}: 'bold' or 'normal'")
        self._grid = (rows, cols, share(sharex, "sharex"), share(sharey, "sharey"),
                      str(labels), str(order), float(gap), str(legend), str(label_weight))
        self._panels = [Panel(self) for _ in range(rows * cols)]
        if squeeze and rows * cols == 1:
            return self._panels[0]
        if squeeze and (rows == 1 or cols == 1):
            return list(self._panels)
        return [self._panels[r * cols:(r + 1) * cols] for r in range(rows)]

    def render(self, format: str = "png") -> bytes:
        """The figure's bytes: ``png``, ``svg`` or ``pdf``."""
        if self._panels is not None:
            return self._render_panels(format)
        param, bc, closed, smooth = self._fit
        data, said = _native.render(
            self._curves,
            self._settings,
            format,
            style_file=self._style,
            points_file=self._file,
            read=self._read,
            param=param,
            bc=bc,
            closed=closed,
            smooth=smooth,
        )
        _say(said, self._verbose)
        return data

    def _render_panels(self, format: str) -> bytes:
        # Panels without curves after the last one with curves are empty cells; every
        # panel takes the figure's options, then its own.
        used = [p for p in self._panels if p._curves or p._file]
        if not used:
            raise OptionError("subplots(): no panel has a curve")
        last = max(i for i, p in enumerate(self._panels) if p._curves or p._file)
        panels = []
        for p in self._panels[: last + 1]:
            param, bc, closed, smooth = p._fit
            # The figure's title is the figure's; its size and dpi resolve the panels'
            # lengths (auto widths follow the whole figure's size, as in the CLI).
            settings = [kv for kv in self._settings if kv[0] != "title"] + p._settings
            panels.append((p._curves, settings, self._style, p._file, p._read,
                           (param, bc, closed, smooth)))
        data, said = _native.render_panels(panels, self._settings, self._grid, format)
        _say(said, self._verbose)
        return data

    def to_png(self) -> bytes:
        """PNG bytes (with the figure's dpi recorded)."""
        return self.render("png")

    def to_svg(self) -> bytes:
        """SVG bytes."""
        return self.render("svg")

    def to_pdf(self) -> bytes:
        """PDF bytes."""
        return self.render("pdf")

    def save(self, path: PathLike) -> None:
        """Writes the figure to ``path`` in the format of its extension (.png, .svg, .pdf),
        atomically: a failed write leaves no partial file."""
        p = os.fspath(path)
        ext = os.path.splitext(p)[1].lower().lstrip(".")
        if ext not in ("png", "svg", "pdf"):
            raise OptionError(f"{p}: the extension must be .png, .svg or .pdf")
        _native.write_atomic(p, self.render(ext))

    def _repr_png_(self) -> bytes:
        return self.to_png()

    def _repr_svg_(self) -> str:
        return self.to_svg().decode("utf-8")

    def __repr__(self) -> str:
        return f"Figure(curves={len(self._curves)}, options={dict(self._settings)!r})"


class Panel(Figure):
    """One panel of a :meth:`Figure.subplots` grid: curves (:meth:`curve`, :meth:`plot`)
    and its own options (:meth:`set`), with matplotlib's axes words for its title, labels
    and limits. Drawn by its figure (``fig.save``), never alone."""

    def __init__(self, figure: Figure) -> None:
        super().__init__(param=figure._fit[0], bc=figure._fit[1], closed=figure._fit[2],
                         smooth=figure._fit[3])
        self._figure = figure

    def title(self, text: str) -> "Panel":
        """The panel's title, above its frame."""
        return self.set(title=text)

    def set_title(self, text: str) -> "Panel":
        """matplotlib's word for :meth:`title`."""
        return self.title(text)

    def set_xlabel(self, text: str) -> "Panel":
        """The x axis label (a shared x axis shows it on the bottom panels only)."""
        return self.set(xlabel=text)

    def set_ylabel(self, text: str) -> "Panel":
        """The y axis label (a shared y axis shows it on the left panels only)."""
        return self.set(ylabel=text)

    def set_xlim(self, lo: float, hi: float) -> "Panel":
        """A fixed x window, data units."""
        return self.set(xlim=(lo, hi))

    def set_ylim(self, lo: float, hi: float) -> "Panel":
        """A fixed y window, data units."""
        return self.set(ylim=(lo, hi))

    def render(self, format: str = "png") -> bytes:
        """The whole figure this panel belongs to."""
        return self._figure.render(format)

    def __repr__(self) -> str:
        return f"Panel(curves={len(self._curves)}, options={dict(self._settings)!r})"


def _image(v: Any) -> Any:
    if isinstance(v, (str, os.PathLike)):
        return os.fspath(v)
    a = np.asarray(v)
    if a.dtype != np.uint8:
        raise OptionError(f"an image array must be uint8, got {a.dtype}")
    if a.ndim == 3 and a.shape[2] == 3:
        a = np.concatenate([a, np.full(a.shape[:2] + (1,), 255, np.uint8)], axis=2)
    return np.ascontiguousarray(a)


class DiffReport:
    """What :func:`diff` found: the counts of ``splinefig diff`` and the diff image."""

    __slots__ = (
        "diff_pixels",
        "aa_pixels",
        "ignored_pixels",
        "total_pixels",
        "diff_ratio",
        "bbox",
        "max_channel_delta",
        "rms",
        "psnr_db",
        "size_mismatch",
        "expected_size",
        "actual_size",
        "diff_image",
    )

    def __init__(self, d: dict) -> None:
        for k in self.__slots__:
            setattr(self, k, d[k])

    @property
    def identical(self) -> bool:
        """No pixel differs and the sizes match."""
        return self.diff_pixels == 0 and not self.size_mismatch

    def __repr__(self) -> str:
        return (
            f"DiffReport(diff_pixels={self.diff_pixels}, total_pixels={self.total_pixels}, "
            f"aa_pixels={self.aa_pixels}, bbox={self.bbox})"
        )


def diff(
    expected: Any,
    actual: Any,
    threshold: float = 0.1,
    include_aa: bool = False,
    alpha_background: str = "white",
    style: str = "overlay",
    ignore: Sequence[Sequence[int]] = (),
    diff_out: Optional[PathLike] = None,
) -> DiffReport:
    """Compares two images, paths or (H, W, 4) uint8 arrays, with pixelmatch's metric
    (YIQ distance above ``threshold``, anti-aliased pixels told apart unless
    ``include_aa``): the counts ``splinefig diff`` reports and the diff image (also
    written to ``diff_out`` as a PNG when given)."""
    return DiffReport(
        _native.diff(
            _image(expected),
            _image(actual),
            threshold=float(threshold),
            include_aa=bool(include_aa),
            alpha_background=alpha_background,
            style=style,
            ignore=[list(map(int, r)) for r in ignore],
            diff_out=None if diff_out is None else os.fspath(diff_out),
        )
    )


class SuiteResult:
    """The outcome of :func:`diff_dirs`: every image's status and the summary."""

    def __init__(self, report: dict) -> None:
        self.report = report
        self.items: list = report["items"]

    def count(self, status: str) -> int:
        """How many images are ``passed``, ``changed``, ``new``, ``deleted`` or ``failed``."""
        return sum(1 for i in self.items if i["status"] == status)

    @property
    def failed(self) -> bool:
        """True when an image changed, could not be read, or is only on one side."""
        return any(i["status"] != "passed" for i in self.items)

    def summary(self) -> str:
        """``N passed, M changed, K new, L deleted, F failed``, as ``splinefig diff``."""
        return ", ".join(
            f"{self.count(s)} {s}" for s in ("passed", "changed", "new", "deleted", "failed")
        )

    def __repr__(self) -> str:
        return f"SuiteResult({self.summary()})"


def diff_dirs(
    expected: PathLike,
    actual: PathLike,
    threshold: float = 0.1,
    include_aa: bool = False,
    max_diff_pixels: Optional[int] = None,
    jobs: Optional[int] = None,
    diff_dir: Optional[PathLike] = None,
) -> SuiteResult:
    """Compares two folders of images as ``splinefig diff EXPECTED ACTUAL`` does."""
    text = _native.diff_dirs(
        os.fspath(expected),
        os.fspath(actual),
        threshold=float(threshold),
        include_aa=bool(include_aa),
        max_diff_pixels=max_diff_pixels,
        jobs=jobs,
        diff_dir=None if diff_dir is None else os.fspath(diff_dir),
    )
    return SuiteResult(json.loads(text))


def __dir__() -> list:
    """The API alone (not the modules this one imports)."""
    return sorted(__all__ + ["__version__"])
