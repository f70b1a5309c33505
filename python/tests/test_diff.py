"""Image comparison: the counts `splinefig diff` reports, on files and on numpy arrays;
folder suites as `splinefig diff DIR DIR`."""

import json

import numpy as np
import pytest

import splinefig
from conftest import run_cli


def figure(points, **kw):
    return splinefig.Figure(size="320x240", marker="circle", **kw).curve(points)


def test_counts_match_the_cli(tmp_path):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    figure([[0, 0], [1, 2], [2, 1], [3, 3]]).save(a)
    figure([[0, 0], [1, 2.1], [2, 1], [3, 3]]).save(b)
    p = run_cli("diff", str(a), str(b), "--format", "json", check=False)
    assert p.returncode == 1
    cli = json.loads(p.stdout)
    for threshold in (0.1, 0.0):
        ours = splinefig.diff(a, b, threshold=threshold)
        if threshold == 0.1:
            assert (ours.diff_pixels, ours.aa_pixels, ours.total_pixels) == (
                cli["diff_pixels"],
                cli["aa_pixels"],
                cli["total_pixels"],
            )
            assert list(ours.bbox) == cli["bbox"]
        assert ours.diff_pixels > 0
    assert ours.diff_image.shape == (240, 320, 4) and ours.diff_image.dtype == np.uint8


def test_arrays_and_paths_agree(tmp_path):
    rng = np.random.default_rng(7)
    x = rng.integers(0, 256, size=(20, 30, 4), dtype=np.uint8)
    x[..., 3] = 255
    y = x.copy()
    y[5:8, 10:12, 0] ^= 0xFF
    r = splinefig.diff(x, y)
    assert r.diff_pixels <= 6 and r.bbox is not None
    assert splinefig.diff(x, x).identical
    rgb = splinefig.diff(x[..., :3], y[..., :3])  # RGB arrays are taken as opaque
    assert rgb.diff_pixels == r.diff_pixels
    with pytest.raises(splinefig.OptionError):
        splinefig.diff(x.astype(np.float32), y)
    with pytest.raises(splinefig.ReadError):
        splinefig.diff(tmp_path / "none.png", x)


def test_ignore_regions_and_aa():
    a = np.zeros((10, 10, 4), np.uint8)
    a[..., 3] = 255
    b = a.copy()
    b[2, 2] = [255, 255, 255, 255]
    assert splinefig.diff(a, b).diff_pixels == 1
    assert splinefig.diff(a, b, ignore=[(0, 0, 4, 4)]).diff_pixels == 0


def test_folders_as_the_cli(tmp_path):
    e, a = tmp_path / "expected", tmp_path / "actual"
    e.mkdir()
    a.mkdir()
    figure([[0, 0], [1, 1], [2, 0]]).save(e / "same.png")
    figure([[0, 0], [1, 1], [2, 0]]).save(a / "same.png")
    figure([[0, 0], [1, 1], [2, 0]]).save(e / "moved.png")
    figure([[0, 0], [1, 1.5], [2, 0]]).save(a / "moved.png")
    figure([[0, 0], [1, 1], [2, 0]]).save(a / "added.png")
    r = splinefig.diff_dirs(e, a)
    assert r.summary() == "1 passed, 1 changed, 1 new, 0 deleted, 0 failed"
    assert r.failed
    p = run_cli("diff", str(e), str(a), check=False)
    assert p.returncode == 1 and r.summary() in (p.stdout + p.stderr).decode()
