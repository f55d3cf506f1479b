"""verletbox.assert_matches_golden: passes on the same frame, fails on a moved circle with the
actual and diff images written, and writes a reference only when asked."""
import numpy as np
import pytest

import verletbox as vb
from conftest import CIRCLE_SCENE

SCENE = CIRCLE_SCENE


def frame(x):
    return vb.render(vb.scene_from_toml(SCENE % x, "circle.toml"))


def test_same_frame_passes(tmp_path, monkeypatch):
    monkeypatch.delenv("VERLETBOX_UPDATE_GOLDENS", raising=False)
    ref = tmp_path / "golden" / "circle.png"
    assert vb.assert_matches_golden(frame(1.0), ref, update=True) is None
    result = vb.assert_matches_golden(frame(1.0), ref)
    assert result.mismatched == 0
    assert not (tmp_path / "golden" / "circle.actual.png").exists()
    assert not (tmp_path / "golden" / "circle.diff.png").exists()


def test_moved_circle_fails_and_writes_actual_and_diff(tmp_path, monkeypatch):
    monkeypatch.delenv("VERLETBOX_UPDATE_GOLDENS", raising=False)
    ref = tmp_path / "circle.png"
    vb.write_png(frame(1.0), ref)
    before = ref.read_bytes()
    moved = frame(1.3)  # 0.3 m = 9 pixels to the right
    with pytest.raises(AssertionError, match="mismatched pixels") as e:
        vb.assert_matches_golden(moved, ref, out_dir=tmp_path / "out")
    assert "circle.actual.png" in str(e.value)
    actual = vb.read_png(tmp_path / "out" / "circle.actual.png")
    np.testing.assert_array_equal(actual, moved)
    diff = vb.read_png(tmp_path / "out" / "circle.diff.png")
    red = (diff[..., 0] == 255) & (diff[..., 1] == 0) & (diff[..., 2] == 0)
    # 30 px/m: the circle (r = 12 px) spanned x = 18..42 px and now spans 27..51. Red where it
    # left and where it arrived: two crescents, nothing outside 16..53.
    assert red.sum() > 200
    cols = np.nonzero(red.any(axis=0))[0]
    assert cols.min() >= 16 and cols.max() <= 53
    assert red[:, :27].any() and red[:, 42:].any()
    assert ref.read_bytes() == before  # the reference is never touched by a failing check


def test_reference_written_only_when_asked(tmp_path, monkeypatch):
    ref = tmp_path / "new.png"
    monkeypatch.delenv("VERLETBOX_UPDATE_GOLDENS", raising=False)
    with pytest.raises(AssertionError, match="no reference"):
        vb.assert_matches_golden(frame(1.0), ref)
    assert not ref.exists()
    monkeypatch.setenv("VERLETBOX_UPDATE_GOLDENS", "1")
    vb.assert_matches_golden(frame(1.0), ref)
    assert ref.exists()
    np.testing.assert_array_equal(vb.read_png(ref), frame(1.0))
    # An update rewrites a reference that no longer matches; without it the check fails.
    vb.assert_matches_golden(frame(1.3), ref)
    monkeypatch.delenv("VERLETBOX_UPDATE_GOLDENS")
    vb.assert_matches_golden(frame(1.3), ref)
    with pytest.raises(AssertionError):
        vb.assert_matches_golden(frame(1.0), ref)
