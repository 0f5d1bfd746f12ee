"""Every ``sioux-marl`` command in the docs' and results' ``bash`` blocks parses with the CLI's own
parser (no SUMO, nothing runs): a renamed or removed flag, a value outside an option's choices or a
subcommand that no longer exists fails here, naming the page and the command.

The blocks are read as a shell would split them, enough for how the docs write commands: ``\\``
continuations joined, ``;``, ``&&``, ``||``, ``&`` and ``|`` separating commands, ``nice``/``nohup``
in front dropped, and a ``for VAR in FIRST ...`` loop's variable taken at its first value. A
``$([ $VAR = VALUE ] && echo --flag)`` is read as the loop's first value makes it; any other
``$(...)`` skips its command.
"""

from __future__ import annotations

import contextlib
import io
import re
import shlex
from pathlib import Path

import pytest

from sioux_marl.cli import build_parser

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), *sorted((ROOT / "results").rglob("*.md"))]
# How each documented entry point maps onto the CLI parser's arguments.
PROGRAMS = {"sioux-marl": [], "python -m sioux_marl.experiments.leaderboard": ["experiment", "leaderboard"]}
_SPLIT = re.compile(r";|&&|\|\||(?<![>&])&(?!>)|\|")
_LEAD = re.compile(r"^(?:(?:do|then|else|nice(?: -n \d+)?|nohup|setsid|time)\s+)+")
_ECHO_FLAG = re.compile(r"\$\(\[ \$(\w+) = (\w+) \] && echo (--[\w-]+)\)")


def documented_commands() -> list[tuple[str, str]]:
    found = []
    for page in PAGES:
        for block in re.findall(r"```bash\n(.*?)```", page.read_text(), re.S):
            loops: dict[str, str] = {}
            for line in block.replace("\\\n", " ").splitlines():
                loops.update((m.group(1), m.group(2).split()[0]) for m in re.finditer(r"for (\w+) in ([^;]+);", line))
                line = _ECHO_FLAG.sub(lambda m: m.group(3) if loops.get(m.group(1)) == m.group(2) else "", line)
                for part in _SPLIT.split(re.sub(r"(^|\s)#.*", "", line)):
                    command = _LEAD.sub("", part.strip())
                    if not any(command.startswith(p + " ") for p in PROGRAMS):
                        continue
                    if "$(" in command:
                        continue
                    command = re.sub(r"\$\{?(\w+)\}?", lambda m: loops.get(m.group(1), m.group(0)), command)
                    found.append((f"{page.relative_to(ROOT)}: {command}", command))
    return found


COMMANDS = documented_commands()


def test_the_docs_hold_enough_commands_for_this_test_to_mean_something():
    assert len(COMMANDS) >= 60
    assert any(c.startswith("python -m sioux_marl.experiments.leaderboard") for _, c in COMMANDS)
    assert any(" runs " in f" {c} " for _, c in COMMANDS)


@pytest.mark.parametrize("command", [c for _, c in COMMANDS], ids=[i for i, _ in COMMANDS])
def test_a_documented_command_parses(command):
    program = next(p for p in PROGRAMS if command.startswith(p + " "))
    argv = PROGRAMS[program] + shlex.split(command[len(program) :])
    assert not any("$" in a for a in argv), f"a shell variable the docs never bind: {command}"
    said = io.StringIO()
    with contextlib.redirect_stderr(said), contextlib.redirect_stdout(io.StringIO()):
        try:
            build_parser().parse_args(argv)
        except SystemExit as exc:
            assert not exc.code, f"{command}\n{said.getvalue()}"


def test_a_command_with_a_dropped_flag_is_refused():
    """The check itself: the parser rejects what a drifted doc would say."""
    for argv in (["train", "--no-such-flag"], ["evaluate", "runs/x", "--episodes", "ten"], ["runs"]):
        with contextlib.redirect_stderr(io.StringIO()), pytest.raises(SystemExit) as exc:
            build_parser().parse_args(argv)
        assert exc.value.code == 2
