"""Paths the tests share: the source tree (scenes) and the verletbox binary of the same build."""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("VERLETBOX_SOURCE_DIR", Path(__file__).resolve().parents[2]))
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
