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
        curves = splinefig.read(f, columns="east,north", labels="site", verbose=True)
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


READER4 = DATA / "reader4"


def test_round4_files_read_as_the_cli_reads_them():
    # Instrument settings above the data, R's row names, a LabVIEW file, an XYZ molecule.
    with pytest.warns(splinefig.SplinefigNote, match="settings above the data"):
        c = splinefig.read(READER4 / "settings_then_data.csv")
    assert c[0].points.tolist() == [[0.0, 0.5], [1.0, 0.7], [2.0, 0.4]]
    with pytest.warns(splinefig.SplinefigNote, match="row name"):
        c = splinefig.read(READER4 / "r_write_table.txt")
    assert c[0].points[0].tolist() == [4.0, 2.0]
    with pytest.warns(splinefig.SplinefigNote, match="LabVIEW"):
        c = splinefig.read(READER4 / "logger_decimal_comma.lvm")
    assert len(c) == 2 and c[1].points[0].tolist() == [0.5, 2.5]
    with pytest.warns(splinefig.SplinefigNote, match="XYZ"):
        c = splinefig.read(READER4 / "water.xyz")
    assert c[0].points.shape == (3, 3)


def test_round4_reader_options(tmp_path):
    with pytest.warns(splinefig.SplinefigNote, match="skip_rows=3"):
        c = splinefig.read(READER4 / "settings_then_data.csv", skip_rows=3)
    assert len(c[0].points) == 3
    c = splinefig.read(READER4 / "european_grouped.csv", decimal_comma=True, thousands=".")
    assert c[0].points[:, 1].tolist() == [1234567.5, 2345678.25, 3000.5, 2500.0]
    with pytest.warns(splinefig.SplinefigWarning, match="joined across"):
        c = splinefig.read(READER4 / "every_other_day.csv", gaps="join")
    assert len(c) == 1 and len(c[0].points) == 4
    with pytest.raises(splinefig.OptionError, match="break or join"):
        splinefig.read(READER4 / "every_other_day.csv", gaps="bridge")
