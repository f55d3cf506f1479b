"""Paths the tests share: the source tree (scenes) and the verletbox binary of the same build."""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("VERLETBOX_SOURCE_DIR", Path(__file__).resolve().parents[2]))
# One circle of r = 0.4 m at x = %s in a 4 x 2 m window drawn at 120 x 60 (30 px/m): the
# golden tests move it and look for the change.
CIRCLE_SCENE = """
[world]
width = 4.0
height = 2.0

[time]
h = 0.01
duration = 1.0

[[particles]]
pos = [%s, 1.0]
radius = 0.4

[render]
width = 120
height = 60
"""
EXE = os.environ.get("VERLETBOX_EXE", str(SOURCE / "build" / "release" / "verletbox"))


@pytest.fixture
def scene_path():
    return lambda name: str(SOURCE / "scenes" / name)


@pytest.fixture
def cli():
    """Run the verletbox binary; returns the CompletedProcess (text)."""
    def run(*args, check=True):
        return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, check=check)
    return run
