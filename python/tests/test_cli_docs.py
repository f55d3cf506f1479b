"""The README's command table and each command's --help list the same flags, and every --help
ends with examples."""
import re

from conftest import SOURCE


def help_flags(cli, command):
    text = cli(*command.split(), "--help").stdout
    assert "Examples:" in text, command
    return {f for f in re.findall(r"^\s+(?:-\w,)?(--[a-z0-9-]+)", text, re.M)} - {"--help"}


def readme_rows():
    readme = (SOURCE / "README.md").read_text()
    rows = {}
    for line in readme.splitlines():
        m = re.match(r"\| `([a-z]+(?: [a-z]+)?)(?: [^`]*)?` \| .* \| (.*) \|$", line)
        if m and m.group(1).split()[0] in {"check", "run", "diff", "frame", "bench", "compare", "golden", "report"}:
            rows[m.group(1)] = set(re.findall(r"`(--[a-z0-9-]+)", m.group(2)))
    return rows


def test_readme_table_and_help_agree(cli):
    rows = readme_rows()
    commands = ["check", "run", "diff", "frame", "bench", "compare", "golden check", "golden update", "report"]
    assert sorted(rows) == sorted(commands)
    for command in commands:
        assert rows[command] == help_flags(cli, command), command


def test_top_level_help_has_examples_and_version(cli):
    assert "Examples:" in cli("--help").stdout
    assert cli("--version").stdout.startswith("verletbox 0.2.0 (commit ")
