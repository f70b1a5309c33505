"""Figure.subplots: panels in Python, as the CLI's render --panels draws them."""

from pathlib import Path

import numpy as np
import pytest

import splinefig
from conftest import run_cli

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "panels"
FOUR = ["strain", "stress", "temperature", "load"]


def test_subplots_draw_what_render_panels_draws(tmp_path):
    fig = splinefig.Figure(size="16cmx12cm", dpi=100, axes=True, grid=True,
                           title="Four quantities of one test", xlabel="time (s)")
    grid = fig.subplots(2, 2, sharex="col")
    assert len(grid) == 2 and len(grid[0]) == 2
    for panel, name in zip([p for row in grid for p in row], FOUR):
        points = splinefig.read(DATA / f"{name}.csv")[0].points
        panel.curve(points).set_title(name)
    ours = fig.to_png()
    out = tmp_path / "cli.png"
    run_cli("render", *[str(DATA / f"{n}.csv") for n in FOUR], "--panels", "2x2",
            "--share-x", "column", "--axes", "--grid", "--size", "16cmx12cm", "--dpi", "100",
            "--title", "Four quantities of one test", "--xlabel", "time (s)", "-o", str(out))
    assert ours == out.read_bytes()
    # The same picture as the README's.
    assert ours == (ROOT / "examples" / "panels_2x2.png").read_bytes()


def test_subplots_shapes_limits_and_errors(tmp_path):
    fig = splinefig.Figure(size="800x300")
    a, b, c = fig.subplots(1, 3, sharey=True, labels="i")
    a.plot(np.arange(4.0), np.array([0, 1, 0, 1.0]))
    b.curve([[0, 0], [1, 2], [2, 1]]).set_xlim(-1, 3).set_ylabel("y")
    c.curve([[0, 5], [1, 4], [2, 6]], name="c")
    fig.save(tmp_path / "strip.svg")
    svg = (tmp_path / "strip.svg").read_bytes()
    assert svg.count(b"<svg") == 1
    one = splinefig.Figure(size="400x300").subplots(1, 1)
    assert isinstance(one, splinefig.Panel)
    with pytest.raises(splinefig.OptionError, match="sharex='diagonal'"):
        splinefig.Figure().subplots(2, 2, sharex="diagonal")
    with pytest.raises(splinefig.OptionError, match="no panel has a curve"):
        f = splinefig.Figure()
        f.subplots(2, 2)
        f.to_png()
    with pytest.raises(splinefig.OptionError, match="a grid needs a row and a column"):
        splinefig.Figure().subplots(0, 2)


def test_the_readme_python_panel_block_draws_the_readme_picture(tmp_path, monkeypatch):
    text = (ROOT / "README.md").read_text()
    start = text.index("    fig = splinefig.Figure(size=\"16cmx12cm\"")
    block = []
    for line in text[start:].splitlines():
        if not line.startswith("    "):
            break
        block.append(line[4:])
    monkeypatch.chdir(ROOT)
    out = tmp_path / "panels.png"
    code = "\n".join(block).replace('"panels.png"', repr(str(out)))
    exec(compile("import splinefig\n" + code, "README.md", "exec"), {})
    assert out.read_bytes() == (ROOT / "examples" / "panels_2x2.png").read_bytes()


def test_a_style_files_panel_section_sets_one_panel(tmp_path):
    style = tmp_path / "panels.toml"
    style.write_text('axes = true\n\n[panel.2]\ntitle = "second"\n')
    fig = splinefig.Figure(style=style, size="600x300")
    a, b = fig.subplots(1, 2)
    a.curve([[0, 0], [1, 1], [2, 0]])
    b.curve([[0, 1], [1, 0], [2, 1]])
    plain = splinefig.Figure(size="600x300", axes=True)
    c, d = plain.subplots(1, 2)
    c.curve([[0, 0], [1, 1], [2, 0]])
    d.curve([[0, 1], [1, 0], [2, 1]]).set_title("second")
    assert fig.to_png() == plain.to_png()


def test_one_figure_legend_as_the_clis_legend_figure(tmp_path):
    def draw(**grid):
        fig = splinefig.Figure(size="16cmx8cm", dpi=80, axes=True, legend=True,
                               svg_text="text")
        for panel, k in zip(fig.subplots(1, 2, sharey=True, **grid), (1, 2)):
            points = splinefig.read(DATA / f"{FOUR[k]}.csv")[0].points
            panel.curve(points, label="measured").curve(points * [1, 0.5], label="model")
        return fig.to_svg()
    # One legend below the panels, each name once; the default: a legend per panel.
    assert draw(legend="figure").count(b">measured<") == 1
    assert draw().count(b">measured<") == 2
    with pytest.raises(splinefig.OptionError, match="legend='corner'"):
        splinefig.Figure().subplots(1, 2, legend="corner")


def test_the_letters_are_bold_unless_asked():
    def draw(**grid):
        fig = splinefig.Figure(size="400x200", svg_text="text")
        for panel in fig.subplots(1, 2, **grid):
            panel.curve([[0, 0], [1, 2], [2, 1]])
        return fig.to_svg()
    assert b'font-weight="700">(a)<' in draw()
    normal = draw(label_weight="normal")
    assert b">(a)<" in normal and b'font-weight="700">(a)<' not in normal
    with pytest.raises(splinefig.OptionError, match="label_weight='heavy'"):
        splinefig.Figure().subplots(1, 2, label_weight="heavy")
