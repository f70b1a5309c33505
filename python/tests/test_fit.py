"""Fitting against scipy.interpolate.CubicSpline on the same knots: every parameterization
and end condition, random cases, values and derivatives to 1e-12."""

from pathlib import Path

import numpy as np
import pytest
from scipy.interpolate import CubicSpline, make_smoothing_spline

import splinefig

RNG = np.random.default_rng(20261222)


def cases(n_cases=25):
    for _ in range(n_cases):
        n = int(RNG.integers(4, 40))
        dim = int(RNG.integers(2, 4))
        pts = np.cumsum(RNG.normal(size=(n, dim)), axis=0) * RNG.uniform(0.1, 100)
        yield pts


def knots_of(points, param):
    step = np.linalg.norm(np.diff(points, axis=0), axis=1)
    if param == "uniform":
        step = np.ones(len(points) - 1)
    elif param == "centripetal":
        step = np.sqrt(step)
    return np.concatenate([[0.0], np.cumsum(step)])


def close(a, b, scale):
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * scale)


@pytest.mark.parametrize("param", ["uniform", "chord", "centripetal"])
@pytest.mark.parametrize("bc", ["natural", "not-a-knot", "clamped", "periodic"])
def test_agrees_with_scipy(param, bc):
    for pts in cases():
        dim = pts.shape[1]
        kw = {}
        if bc == "clamped":
            kw = dict(start_tangent=RNG.normal(size=dim), end_tangent=RNG.normal(size=dim))
        s = splinefig.fit(pts, param=param, bc=bc, **kw)
        data = np.vstack([pts, pts[:1]]) if bc == "periodic" else pts
        knots = knots_of(data, param)
        close(s.knots, knots, knots[-1])
        scipy_bc = {
            "natural": "natural",
            "not-a-knot": "not-a-knot",
            "periodic": "periodic",
            "clamped": ((1, kw.get("start_tangent")), (1, kw.get("end_tangent"))),
        }[bc]
        ref = CubicSpline(knots, data, bc_type=scipy_bc)
        t = np.sort(RNG.uniform(knots[0], knots[-1], 200))
        scale = np.abs(data).max()
        for order in range(4):
            close(s.derivative(t, order), ref(t, order), scale * max(1.0, 1 / np.diff(knots).min()) ** order)
        # Coefficients: scipy's c[k, i, coord] is ours [i, coord, k].
        close(s.coefficients, np.transpose(ref.c, (1, 2, 0)), scale * max(1.0, 1 / np.diff(knots).min()) ** 3)
        assert s.param == param and s.bc == bc and s.closed == (bc == "periodic")


def test_interpolates_and_is_c2():
    pts = np.array([[0.0, 0.0], [1.0, 2.0], [2.5, 3.0], [4.0, 1.5], [6.0, 2.0]])
    s = splinefig.fit(pts)
    close(s(s.knots), pts, 6.0)
    inner = s.knots[1:-1]
    for order in (1, 2):
        left = s.derivative(inner - 1e-9, order)
        right = s.derivative(inner + 1e-9, order)
        np.testing.assert_allclose(left, right, atol=1e-5)
    np.testing.assert_allclose(s.derivative(s.knots[[0, -1]], 2), 0.0, atol=1e-12)  # natural ends


def test_the_article_example_uniform_natural():
    # The reference article's six points, uniform t = 0..5, natural ends (seed-notes.md).
    seed = Path(__file__).resolve().parents[2] / "examples" / "seed.csv"
    pts = np.loadtxt(seed, delimiter=",", skiprows=1)
    s = splinefig.fit(pts, param="uniform")
    assert list(s.knots) == [0, 1, 2, 3, 4, 5]
    ref = CubicSpline(np.arange(6.0), pts, bc_type="natural")
    close(s(0.25), ref(0.25), 1e4)


def test_vectorized_shapes_and_scalars():
    s = splinefig.fit([[0, 0], [1, 1], [2, 0], [3, 1]])
    assert s(0.5).shape == (2,)
    assert s(np.zeros((3, 4))).shape == (3, 4, 2)
    assert s.derivative([0.1, 0.2], order=3).shape == (2, 2)
    with pytest.raises(splinefig.OptionError):
        s.derivative(0.5, order=4)


def test_sampling_flattening_and_arc_length():
    theta = np.linspace(0, np.pi / 2, 9)
    s = splinefig.fit(np.c_[np.cos(theta), np.sin(theta)], param="chord")
    assert s.sample(4).shape == (8 * 4 + 1, 2)
    t, p = s.sample(2, with_t=True)
    close(p, s(t), 1.0)
    line = s.flatten(1e-6)
    assert line.shape[0] > 9
    fine = s.flatten(1e-10)
    assert abs(s.arc_length() - np.linalg.norm(np.diff(fine, axis=0), axis=1).sum()) < 1e-8
    assert abs(s.arc_length() - np.pi / 2) < 5e-4  # natural ends flatten the quarter circle's ends
    even = s.sample_by_arc_length(5)
    gaps = np.linalg.norm(np.diff(even, axis=0), axis=1)
    assert gaps.max() - gaps.min() < 1e-3
    assert len(s.arc_lengths()) == s.segments


def test_closed_3d_and_own_knots():
    square = [[0, 0, 0], [1, 0, 1], [1, 1, 0], [0, 1, 1]]
    s = splinefig.fit(square, closed=True)
    assert s.closed and s.segments == 4 and s.dim == 3
    close(s(s.knots[-1]), s(s.knots[0]), 1.0)
    own = splinefig.fit([[0, 0], [1, 1], [2, 0]], t=[0.0, 0.3, 1.0])
    assert own.param == "column" and list(own.knots) == [0.0, 0.3, 1.0]
    with pytest.raises(splinefig.OptionError, match="t= gives the knots"):
        splinefig.fit([[0, 0], [1, 1], [2, 0]], t=[0.0, 0.3, 1.0], param="chord")


def test_duplicates_are_merged_with_a_warning():
    with pytest.warns(splinefig.SplinefigWarning, match="line"):
        s = splinefig.fit([[0, 0], [1, 1], [1, 1], [2, 0]], param="chord")
    assert s.segments == 2


def test_bad_input_raises_splinefig_errors():
    with pytest.raises(splinefig.FitError) as e:
        splinefig.fit([[0, 0], [1, 1]], closed=True)
    assert e.value.line == 1
    with pytest.raises(splinefig.OptionError):
        splinefig.fit([[0, 0, 0, 0]])
    with pytest.raises(splinefig.OptionError, match="start_tangent"):
        splinefig.fit([[0, 0], [1, 1], [2, 0]], bc="clamped")
    with pytest.raises(splinefig.OptionError):
        splinefig.fit([[0, 0], [1, 1], [2, 0]], param="chordal")
    with pytest.raises(splinefig.Error):
        splinefig.fit([[0, 0], [np.nan, 1], [2, 0]])
    with pytest.raises(splinefig.LimitError):
        splinefig.fit([[0, 0], [1e6, 1e6], [2e6, 0]]).flatten(1e-300)


def test_smoothing_matches_scipy_and_reports_what_it_chose():
    """smooth="lambda=V" with param="x" is scipy's make_smoothing_spline(x, y, w, lam)."""
    rng = np.random.default_rng(7)
    x = np.sort(rng.uniform(0, 5, 50))
    y = np.sin(2 * x) + rng.normal(0, 0.1, 50)
    w = rng.uniform(0.5, 2.0, 50)
    s = splinefig.fit(np.column_stack([x, y]), param="x", smooth="lambda=0.01", weights=w)
    want = make_smoothing_spline(x, y, w=w, lam=0.01)(x)
    got = s(x)[:, 1]
    assert np.max(np.abs(got - want)) < 1e-9 * np.ptp(y)
    assert s.smoothing["method"] == "lambda" and s.smoothing["lambda"] == 0.01
    assert np.allclose(s.residuals[:, 1], y - got, atol=1e-12)
    auto = splinefig.fit(np.column_stack([x, y]), param="x", smooth="df=6")
    assert abs(auto.smoothing["df"] - 6) < 1e-6
    assert splinefig.fit(np.column_stack([x, y]), param="x").smoothing is None
    with pytest.raises(splinefig.OptionError):
        splinefig.fit(np.column_stack([x, y]), smooth="df=1")
