"""verletbox from Python: scenes, worlds, frames and the image diff (README "Python").

The work is done by the C++ library through the extension ``verletbox._core``; this package
adds the exception classes and the pytest golden helper (``verletbox.golden``).
"""


class SceneError(ValueError):
    """A scene file problem, located: ``str(e)`` is "file:line:col: key: what is wrong"."""

    def __init__(self, message, file, line, column, key, reason):
        super().__init__(message)
        self.file, self.line, self.column, self.key, self.reason = file, line, column, key, reason


class RunError(RuntimeError):
    """The simulation produced a non-finite value (step and particle named)."""


from ._core import (  # noqa: E402  (the classes above must exist before the extension raises them)
    CollisionDef,
    DiffResult,
    Scene,
    World,
    WorldDef,
    best_kernels,
    compare,
    diff,
    gl_backends,
    kernels,
    load_scene,
    read_png,
    render,
    scene_from_toml,
    use_kernels,
    write_png,
)
from .golden import assert_matches_golden  # noqa: E402

__all__ = [
    "CollisionDef", "DiffResult", "RunError", "Scene", "SceneError", "World", "WorldDef",
    "assert_matches_golden", "best_kernels", "compare", "diff", "gl_backends", "kernels", "load_scene",
    "read_png", "render", "scene_from_toml", "use_kernels", "write_png",
]
