"""Golden-image assertions for pytest, with the rule of ``verletbox golden``: the reference is
written only when asked (``VERLETBOX_UPDATE_GOLDENS=1`` or ``update=True``), never by a test on
its own; on a mismatch the actual image and the diff image are written beside the reference
(``NAME.actual.png``, ``NAME.diff.png``) or into ``out_dir``."""

import os
from pathlib import Path

from ._core import diff, read_png, write_png


def assert_matches_golden(image, reference, *, threshold=0.1, include_aa=False, max_mismatched=0,
                          out_dir=None, update=None):
    """Assert that ``image`` (H x W x 4 uint8) matches the PNG at ``reference``.

    Fails (AssertionError) when more than ``max_mismatched`` pixels differ above ``threshold``
    (anti-aliased pixels not counted unless ``include_aa``), when the sizes differ, or when the
    reference is missing. Returns the DiffResult, or None when the reference was written.
    """
    reference = Path(reference)
    if update is None:
        update = os.environ.get("VERLETBOX_UPDATE_GOLDENS") == "1"
    if update:
        reference.parent.mkdir(parents=True, exist_ok=True)
        write_png(image, str(reference))
        return None
    if not reference.exists():
        raise AssertionError(f"{reference}: no reference image; run with VERLETBOX_UPDATE_GOLDENS=1 to write it")
    expected = read_png(str(reference))
    out = Path(out_dir) if out_dir is not None else reference.parent
    stem = reference.name[:-4] if reference.name.endswith(".png") else reference.name
    actual_path, diff_path = out / f"{stem}.actual.png", out / f"{stem}.diff.png"
    if expected.shape != image.shape:
        out.mkdir(parents=True, exist_ok=True)
        write_png(image, str(actual_path))
        raise AssertionError(f"{reference}: size {expected.shape[1]}x{expected.shape[0]}, the image is "
                             f"{image.shape[1]}x{image.shape[0]} (actual: {actual_path})")
    out.mkdir(parents=True, exist_ok=True)
    result = diff(expected, image, threshold=threshold, include_aa=include_aa, diff_out=str(diff_path))
    if result.mismatched > max_mismatched:
        write_png(image, str(actual_path))
        raise AssertionError(f"{reference}: {result.mismatched} mismatched pixels (allowed {max_mismatched}, "
                             f"max channel delta {result.max_channel_delta})\n  actual {actual_path}\n"
                             f"  diff   {diff_path}\n  if the change is intended: VERLETBOX_UPDATE_GOLDENS=1")
    diff_path.unlink(missing_ok=True)
    return result
