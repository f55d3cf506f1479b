"""`verletbox golden check|update` on a manifest in a temporary project: pass, fail (with the
actual and diff images and valid JUnit XML), update only when asked, errors located."""
import xml.etree.ElementTree as ET

import numpy as np

import verletbox as vb
from conftest import CIRCLE_SCENE

SCENE = CIRCLE_SCENE

MANIFEST = """
references = "refs"
out = "failures"

[[image]]
name = "circle"
scene = "scenes/circle.toml"
time = 0.0

[[image]]
name = "small"
scene = "scenes/circle.toml"
time = 0.0
width = 60
height = 30
"""


def project(tmp_path, x=1.0):
    (tmp_path / "scenes").mkdir(exist_ok=True)
    (tmp_path / "scenes" / "circle.toml").write_text(SCENE % x)
    (tmp_path / "golden.toml").write_text(MANIFEST)
    return tmp_path / "golden.toml"


def test_check_without_references_fails_and_update_writes_them(tmp_path, cli):
    manifest = project(tmp_path)
    r = cli("golden", "check", manifest, check=False)
    assert r.returncode == 1 and "no reference" in r.stdout
    assert not (tmp_path / "refs").exists()  # check never writes a reference
    r = cli("golden", "update", manifest)
    assert "circle: new" in r.stdout and "small: new" in r.stdout
    assert vb.read_png(tmp_path / "refs" / "circle.png").shape == (60, 120, 4)
    assert vb.read_png(tmp_path / "refs" / "small.png").shape == (30, 60, 4)
    r = cli("golden", "check", manifest, "--junit", tmp_path / "j.xml")
    assert r.returncode == 0 and "2 passed, 0 failed" in r.stdout
    suite = ET.parse(tmp_path / "j.xml").getroot()
    assert (suite.tag, suite.get("tests"), suite.get("failures")) == ("testsuite", "2", "0")
    assert [c.get("name") for c in suite.iter("testcase")] == ["circle", "small"]
    r = cli("golden", "update", manifest)
    assert "circle: unchanged" in r.stdout


def test_a_moved_circle_fails_with_actual_diff_and_junit(tmp_path, cli):
    manifest = project(tmp_path)
    cli("golden", "update", manifest)
    before = (tmp_path / "refs" / "circle.png").read_bytes()
    project(tmp_path, x=1.3)
    r = cli("golden", "check", manifest, "--junit", tmp_path / "j.xml", check=False)
    assert r.returncode == 1
    assert "FAIL" in r.stdout and "0 passed, 2 failed" in r.stdout
    actual = vb.read_png(tmp_path / "failures" / "circle.actual.png")
    diff = vb.read_png(tmp_path / "failures" / "circle.diff.png")
    np.testing.assert_array_equal(actual, vb.render(vb.load_scene(tmp_path / "scenes" / "circle.toml")))
    assert ((diff[..., 0] == 255) & (diff[..., 1] == 0) & (diff[..., 2] == 0)).sum() > 200
    suite = ET.parse(tmp_path / "j.xml").getroot()
    assert suite.get("failures") == "2"
    failure = next(suite.iter("testcase")).find("failure")
    assert "mismatched pixel" in failure.get("message")
    assert (tmp_path / "refs" / "circle.png").read_bytes() == before  # a failing check writes no reference
    # Updating one name rewrites that reference only, and says how much changed.
    r = cli("golden", "update", manifest, "circle")
    assert "circle: changed:" in r.stdout and "small" not in r.stdout
    r = cli("golden", "check", manifest, check=False)
    assert r.returncode == 1 and "1 passed, 1 failed" in r.stdout
    assert not (tmp_path / "failures" / "circle.actual.png").exists()  # a pass clears its old failure files


def test_errors_exit_2_with_the_location(tmp_path, cli):
    manifest = project(tmp_path)
    r = cli("golden", "update", manifest, "nosuch", check=False)
    assert r.returncode == 2 and "no image named 'nosuch'" in r.stderr
    manifest.write_text(MANIFEST.replace('name = "small"', 'name = "circle"'))
    r = cli("golden", "check", manifest, check=False)
    assert r.returncode == 2 and "image[1].name" in r.stderr and "used twice" in r.stderr
    manifest.write_text(MANIFEST.replace("time = 0.0\n\n", "time = 0.0\nspeed = 2\n\n", 1))
    r = cli("golden", "check", manifest, check=False)
    assert r.returncode == 2 and "golden.toml:9:" in r.stderr and "image[0].speed" in r.stderr
