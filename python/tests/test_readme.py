"""The README's Python example runs as written, from a folder that sees the repository's scenes."""
import os
import re

from conftest import SOURCE


def test_readme_python_example_runs(tmp_path, monkeypatch, capsys):
    readme = (SOURCE / "README.md").read_text()
    section = readme[readme.index("\n## Python\n"):]
    section = section[:section.index("\n## ", 1)]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) == 1
    (tmp_path / "scenes").symlink_to(SOURCE / "scenes")
    (tmp_path / "out").mkdir()
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("VERLETBOX_UPDATE_GOLDENS", raising=False)
    exec(compile(blocks[0], "README.md (Python)", "exec"), {})
    printed = capsys.readouterr().out
    assert "pixels moved" in printed
    assert int(printed.split("pixels moved")[0].split()[-1]) > 0
    assert os.path.getsize(tmp_path / "out" / "galton_py.png") > 1000
    assert (tmp_path / "out" / "golden" / "galton.png").exists()
