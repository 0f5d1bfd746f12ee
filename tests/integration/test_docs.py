"""The documentation: the site builds with warnings as errors, and every Python snippet runs.

Snippets are the fenced ```` ```python ```` blocks of ``README.md`` and ``docs/*.md``. Each runs as
a script (``python snippet.py``) in a fresh subprocess, so that ``if __name__ == "__main__":`` and
spawned worker processes behave as they do for a reader who pastes it into a file; its working
directory is a temporary one, so what it writes (run directories, reports) lands there; and it has
a time limit. Snippets that run an env therefore use ``scenario="paper_example"`` and a short
``horizon_s``.

A block that is deliberately not run carries an HTML comment on the line directly above its
opening fence, ``<!-- no-test: why -->``, the reason required (e.g. a snippet that starts Ray, and
the test that covers the same calls instead). Shell commands go in ```` ```bash ```` or
```` ```console ```` blocks, which are not run.
"""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
import textwrap
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^(?P<indent>\s*)```(?P<lang>[\w-]*)\s*$")
NO_TEST = re.compile(r"^\s*<!--\s*no-test:\s*(?P<why>\S.*?)\s*-->\s*$")
SNIPPET_TIMEOUT_S = 120  # far above what any snippet takes (a few seconds), below a hung SUMO's forever


@dataclass(frozen=True)
class Snippet:
    page: Path
    line: int  # of the opening fence, 1-based
    code: str
    skip_reason: str | None

    @property
    def id(self) -> str:
        return f"{self.page.relative_to(ROOT)}:{self.line}"


def snippets(page: Path) -> list[Snippet]:
    """Every fenced Python block of a Markdown page, with its no-test reason if it has one."""
    lines = page.read_text().splitlines()
    found, i = [], 0
    while i < len(lines):
        fence = FENCE.match(lines[i])
        if not fence or not fence["lang"]:
            i += 1
            continue
        indent, start = fence["indent"], i
        i += 1
        while i < len(lines) and lines[i].rstrip() != indent + "```":
            i += 1
        if fence["lang"] == "python":
            marker = NO_TEST.match(lines[start - 1]) if start else None
            code = textwrap.dedent("\n".join(lines[start + 1 : i]))
            found.append(Snippet(page, start + 1, code + "\n", marker["why"] if marker else None))
        i += 1
    return found


ALL = [s for page in PAGES for s in snippets(page)]


def test_every_page_is_found_and_has_snippets():
    assert (ROOT / "mkdocs.yml").is_file()
    assert len(PAGES) > 5 and len(ALL) > 5, [p.name for p in PAGES]


def test_every_no_test_marker_stands_above_a_python_block():
    """A marker that drifted away from its block (or above a bash block) would silently test nothing."""
    marked = {(s.page, s.line - 1) for s in ALL if s.skip_reason}
    for page in PAGES:
        for n, line in enumerate(page.read_text().splitlines(), start=1):
            if "no-test" in line:
                assert NO_TEST.match(line), f"{page.name}:{n}: write the marker as <!-- no-test: reason -->"
                assert (page, n) in marked, f"{page.name}:{n}: the no-test marker must be directly above a ```python block"


def _installed(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except ModuleNotFoundError:  # its parent package is missing
        return False


@pytest.mark.parametrize("snippet", ALL, ids=[s.id for s in ALL])
def test_snippet_runs(snippet: Snippet, tmp_path: Path):
    if snippet.skip_reason:
        pytest.skip(f"marked no-test: {snippet.skip_reason}")
    script = tmp_path / "snippet.py"
    script.write_text(snippet.code)
    env = {**os.environ, "MPLBACKEND": "Agg"}
    try:
        out = subprocess.run(
            [sys.executable, script.name], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=SNIPPET_TIMEOUT_S
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"{snippet.id} ran past {SNIPPET_TIMEOUT_S} s; snippets must be small (paper_example, short horizon_s)")
    assert out.returncode == 0, (
        f"{snippet.id} failed (exit {out.returncode}):\n{snippet.code}\n--- stdout\n{out.stdout}\n--- stderr\n{out.stderr}"
    )


def test_site_builds_with_warnings_as_errors(tmp_path: Path):
    missing = [m for m in ("mkdocs", "material", "mkdocstrings", "mkdocstrings_handlers.python") if not _installed(m)]
    if missing:
        pytest.skip(f"the docs tools are not installed ({', '.join(missing)}): pip install -e '.[docs]'")
    # NO_MKDOCS_2_WARNING: Material's notice about MkDocs 2.0 is a banner, not a build warning; silence it.
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "mkdocs",
            "build",
            "--strict",
            "--config-file",
            str(ROOT / "mkdocs.yml"),
            "--site-dir",
            str(tmp_path / "site"),
        ],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, f"mkdocs build --strict failed:\n{out.stdout}\n{out.stderr}"
    for page in (
        "index",
        "environment",
        "training",
        "benchmark",
        "paper",
        "scenarios",
        "integrations",
        "performance",
        "changelog",
    ):
        path = tmp_path / "site" / (f"{page}/index.html" if page != "index" else "index.html")
        assert path.is_file(), f"{path} not built"
    # The API reference really came from the docstrings: Args' field docs and the env's settings.
    training = (tmp_path / "site" / "training" / "index.html").read_text()
    assert "update_per_env" in training and "One Adam step per env" in training
    environment = (tmp_path / "site" / "environment" / "index.html").read_text()
    assert "SUMO&#39;s jam teleport" in environment or "SUMO's jam teleport" in environment  # EnvConfig's field docs
    assert "info_metrics" in environment
