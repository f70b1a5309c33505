"""The pytest plugin (entry point pytest11), run on a small golden folder with pytester."""

import xml.etree.ElementTree as ET

TEST = """
import splinefig

def fig(y):
    return splinefig.Figure(size="160x120", marker="circle").curve([[0, 0], [1, y], [2, 0]])

def test_arch(splinefig_golden):
    splinefig_golden.check(fig({y}), "plots/arch")

def test_bytes(splinefig_golden):
    splinefig_golden.check(fig(1).to_png(), "bytes")
"""


def test_missing_update_pass_change_and_report(pytester):
    pytester.makepyfile(test_figs=TEST.format(y=1))
    # No golden yet: a missing golden fails, and says how to write it.
    r = pytester.runpytest("-p", "no:cacheprovider")
    r.assert_outcomes(failed=2)
    r.stdout.fnmatch_lines(["*golden plots/arch: *missing; the drawn image is *actual.png*"])
    # --splinefig-update writes them, and those checks fail (as Rust's UPDATE_GOLDEN=1);
    # then they pass.
    r = pytester.runpytest("--splinefig-update")
    r.assert_outcomes(failed=2)
    r.stdout.fnmatch_lines(["*golden plots/arch: wrote *arch.png (missing; --splinefig-update); the run fails*"])
    golden = pytester.path / "tests" / "golden"
    assert (golden / "plots" / "arch.png").is_file() and (golden / "bytes.png").is_file()
    pytester.runpytest().assert_outcomes(passed=2)
    # A changed figure fails with the count, and the report shows it.
    pytester.makepyfile(test_figs=TEST.format(y=1.4))
    report = pytester.path / "report"
    r = pytester.runpytest(f"--splinefig-report={report}")
    r.assert_outcomes(passed=1, failed=1)
    r.stdout.fnmatch_lines(["*golden plots/arch: * pixels differ from *"])
    r.stdout.fnmatch_lines(["*splinefig goldens: 0 passed, 1 changed*"])
    page = (report / "index.html").read_text()
    assert "plots/arch.png" in page
    suite = ET.parse(report / "junit.xml").getroot()
    cases = list(suite.iter("testcase"))
    assert [c.get("name") for c in cases] == ["plots/arch.png"]
    assert cases[0].find("failure") is not None
    # --splinefig-update accepts the change (the changed check fails once more, saying so).
    pytester.runpytest("--splinefig-update").assert_outcomes(passed=1, failed=1)
    pytester.runpytest().assert_outcomes(passed=2)


def test_golden_dir_is_configurable(pytester):
    pytester.makeini("[pytest]\nsplinefig_golden_dir = approved\n")
    pytester.makepyfile(test_figs=TEST.format(y=1))
    pytester.runpytest("--splinefig-update").assert_outcomes(failed=2)
    assert (pytester.path / "approved" / "bytes.png").is_file()
    other = pytester.path / "elsewhere"
    pytester.runpytest(f"--splinefig-golden-dir={other}").assert_outcomes(failed=2)


NAMED_BY_ID = """
import pytest, splinefig

@pytest.mark.parametrize("y", [1.0, 1.5])
def test_arch(splinefig_golden, y):
    fig = splinefig.Figure(size="160x120", marker="circle").curve([[0, 0], [1, y], [2, 0]])
    splinefig_golden.check(fig)
    splinefig_golden.check(fig.to_png())
"""


def test_goldens_are_named_by_the_test_and_failures_leave_their_images(pytester):
    pytester.makepyfile(test_named=NAMED_BY_ID)
    pytester.runpytest("--splinefig-update").assert_outcomes(failed=2)
    golden = pytester.path / "tests" / "golden"
    names = sorted(p.name for p in golden.iterdir())
    assert names == ["test_arch_1.0.png", "test_arch_1.0_2.png", "test_arch_1.5.png", "test_arch_1.5_2.png"]
    pytester.runpytest().assert_outcomes(passed=2)
    # A changed figure: the message and the report page give one count, and the images
    # are saved where the message says, without --splinefig-report.
    pytester.makepyfile(test_named=NAMED_BY_ID.replace("[1, y]", "[1.2, y]"))
    report = pytester.path / "report"
    r = pytester.runpytest(f"--splinefig-report={report}")
    r.assert_outcomes(failed=2)
    line = next(l for l in r.stdout.lines if "golden test_arch_1.0:" in l)
    count = int(line.split("golden test_arch_1.0: ")[1].split(" of ")[0])
    assert count > 0
    failed = pytester.path / ".splinefig" / "golden-failures" / "test_arch_1.0"
    assert f"images are in {failed}" in line
    for image in ("expected.png", "actual.png", "diff.png"):
        assert (failed / image).is_file(), image
    page = (report / "index.html").read_text()
    assert f"{count} of " in page, page[:3000]
    # The page's accept command updates the tests' own golden folder, not the report's copy.
    assert "pytest --splinefig-update" in page
    assert f"splinefig diff {golden}" in page
