"""Reading point files: the repository's real files (gnuplot's demo data, airfoils)."""

from pathlib import Path

import numpy as np
import pytest

import splinefig

DATA = Path(__file__).resolve().parents[2] / "tests" / "data"


def test_gnuplot_world_coastlines():
    with pytest.warns(splinefig.SplinefigWarning):  # lone points and duplicates are said
        curves = splinefig.read(DATA / "world.dat")
    assert len(curves) > 100
    assert all(c.points.shape[1] == 2 for c in curves)
    first = curves[0]
    assert first.lines[0] >= 1 and len(first.lines) == len(first.points)
    assert {c.dataset for c in curves} == {0}


def test_gnuplot_hull_three_columns():
    curves = splinefig.read(DATA / "hull.dat", three_d=True)
    assert curves and all(c.points.shape[1] == 3 for c in curves)


def test_airfoils_selig_and_lednicer_agree():
    selig = splinefig.read(DATA / "airfoils" / "naca2412_selig.dat")
    lednicer = splinefig.read(DATA / "airfoils" / "naca2412_lednicer.dat")
    s = np.vstack([c.points for c in selig])
    l = np.vstack([c.points for c in lednicer])
    assert s[:, 0].min() == pytest.approx(0.0, abs=1e-6) and s[:, 0].max() == pytest.approx(1.0, abs=1e-3)
    assert l[:, 1].max() == pytest.approx(s[:, 1].max(), abs=1e-4)


def test_header_columns_and_notes(tmp_path):
    f = tmp_path / "survey.csv"
    f.write_text("site,east,north\nA,1.5,2\nB,2.5,3\nC,4,1\n")
    with pytest.warns(splinefig.SplinefigNote, match="header"):
        curves = splinefig.read(f, columns="east,north", labels="site")
    assert curves[0].points.tolist() == [[1.5, 2.0], [2.5, 3.0], [4.0, 1.0]]
    assert curves[0].labels == ["A", "B", "C"]


def test_read_errors_name_file_line_and_column(tmp_path):
    f = tmp_path / "bad.csv"
    f.write_text("0 0\n1 x\n2 2\n")
    with pytest.raises(splinefig.ReadError) as e:
        splinefig.read(f)
    assert (Path(e.value.file).name, e.value.line, e.value.column) == ("bad.csv", 2, 3)
    with pytest.raises(splinefig.ReadError):
        splinefig.read(tmp_path / "missing.csv")
    with pytest.raises(splinefig.OptionError, match="no reader option"):
        splinefig.read(f, colums="1,2")
