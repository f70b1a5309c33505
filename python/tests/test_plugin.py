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
    r.stdout.fnmatch_lines(["*golden plots/arch: *missing; run pytest --splinefig-update*"])
    # --splinefig-update writes them; then they pass.
    pytester.runpytest("--splinefig-update").assert_outcomes(passed=2)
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
    # --splinefig-update accepts the change.
    pytester.runpytest("--splinefig-update").assert_outcomes(passed=2)
    pytester.runpytest().assert_outcomes(passed=2)


def test_golden_dir_is_configurable(pytester):
    pytester.makeini("[pytest]\nsplinefig_golden_dir = approved\n")
    pytester.makepyfile(test_figs=TEST.format(y=1))
    pytester.runpytest("--splinefig-update").assert_outcomes(passed=2)
    assert (pytester.path / "approved" / "bytes.png").is_file()
    other = pytester.path / "elsewhere"
    pytester.runpytest(f"--splinefig-golden-dir={other}").assert_outcomes(failed=2)
