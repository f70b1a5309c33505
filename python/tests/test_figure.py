"""Figures from Python: the bytes of `splinefig render` for the same options, the Jupyter
reprs, style files, saving, and rendering from threads (the GIL is released)."""

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import splinefig
from conftest import run_cli

ROOT = Path(__file__).resolve().parents[2]
OPTIONS = dict(size="8cmx6cm", dpi=150, axes=True, grid=True, legend=True, marker="square")
FLAGS = ["--size", "8cmx6cm", "--dpi", "150", "--axes", "--grid", "--legend", "--marker", "square"]


@pytest.mark.parametrize("fmt", ["png", "svg", "pdf"])
def test_from_file_is_the_cli_figure(tmp_path, fmt):
    out = tmp_path / f"cli.{fmt}"
    run_cli("render", str(ROOT / "examples" / "seed.csv"), "-o", str(out), *FLAGS)
    with pytest.warns(splinefig.SplinefigNote):
        ours = splinefig.Figure.from_file(ROOT / "examples" / "seed.csv", **OPTIONS).render(fmt)
    assert ours == out.read_bytes()


def test_points_in_memory_draw_the_file_figure(tmp_path):
    pts = np.array([[0.0, 0.5], [1.25, 2.0], [2.5, 1.75], [4.0, 3.0], [5.5, 0.25]])
    csv = tmp_path / "p.csv"
    np.savetxt(csv, pts, delimiter=",", fmt="%.17g")
    out = tmp_path / "cli.png"
    run_cli("render", str(csv), "-o", str(out), "--param", "centripetal", *FLAGS)
    ours = splinefig.Figure(param="centripetal", **OPTIONS).curve(pts).to_png()
    assert ours == out.read_bytes()


def test_spline_curves_names_colours_and_reprs():
    s = splinefig.fit([[0, 0], [1, 2], [3, 3], [4, 1]])
    f = (
        splinefig.Figure(size="400x300", axes=True, legend=True, title="Two curves")
        .curve(s, name="fitted", color="#d55e00")
        .curve([(0, 3), (2, 0.5), (4, 3)], name="raw")
    )
    png = f._repr_png_()
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    svg = f._repr_svg_()
    assert "<svg" in svg and isinstance(svg, str)
    assert f.to_pdf().startswith(b"%PDF-")
    # A named colour is drawn: the PNG differs from the palette's.
    plain = splinefig.Figure(size="400x300", axes=True, legend=True, title="Two curves").curve(s, name="fitted").curve(
        [(0, 3), (2, 0.5), (4, 3)], name="raw"
    )
    assert plain.to_png() != png


def test_style_file_and_save_by_extension(tmp_path):
    style = tmp_path / "report.toml"
    style.write_text('size = "6cmx4cm"\ndpi = 100\nmarker = "none"\n')
    f = splinefig.Figure(style=style).curve([[0, 0], [1, 1], [2, 0]])
    for ext in ("png", "svg", "pdf"):
        f.save(tmp_path / f"fig.{ext}")
        assert (tmp_path / f"fig.{ext}").read_bytes() == f.render(ext)
    r = splinefig.diff(tmp_path / "fig.png", tmp_path / "fig.png")
    assert r.identical and r.expected_size == (236, 157)  # 6 cm x 4 cm at 100 dpi
    with pytest.raises(splinefig.OptionError):
        f.save(tmp_path / "fig.gif")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig.pdf", "fig.png", "fig.svg", "report.toml"]


def test_options_are_checked():
    with pytest.raises(splinefig.OptionError, match="stroke_color"):
        splinefig.Figure(strok_color="red")
    with pytest.raises(splinefig.OptionError, match="size"):
        splinefig.Figure(size="16x12cm").curve([[0, 0], [1, 1]]).to_png()
    with pytest.raises(splinefig.OptionError):
        splinefig.Figure().curve([[0, 0], [1, 1]], color="not-a-colour")
        splinefig.Figure().curve([[0, 0], [1, 1]], color="not-a-colour").to_png()
    assert "stroke_width" in splinefig.option_names()
    with pytest.raises(splinefig.OptionError, match="figure option"):
        splinefig.Figure().curve([[0, 0], [1, 1]], marker="square")


def test_log_axes_and_limits_as_python_values():
    x = np.array([1.0, 10.0, 100.0, 1000.0])
    f = splinefig.Figure(size="400x300", axes=True, yscale="log", xlim=(0, 4)).curve(np.c_[np.arange(4), x])
    assert f.to_png().startswith(b"\x89PNG")


def test_threads_render_in_parallel_with_the_same_bytes():
    walks = [np.cumsum(np.random.default_rng(k).normal(size=(2000, 2)), axis=0) for k in range(4)]
    figs = [splinefig.Figure(size="640x480", marker="none").curve(w) for w in walks]
    serial = [f.to_png() for f in figs]
    with ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(lambda f: f.to_png(), figs))
    assert parallel == serial
