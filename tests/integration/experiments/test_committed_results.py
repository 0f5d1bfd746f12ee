"""The committed tables are what the current code writes from the committed result files: the
leaderboard (Markdown and CSV), Table 2 at the full budget (Markdown, episodes and JSON but the
command line) and the training curves' CSVs (Figs. 8-10), rebuilt by the commands
``results/README.md`` gives, into a temporary folder. A
table edited by hand, or one left behind when a result file or the code that formats it changed,
fails here. Nothing is simulated."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sioux_marl.cli import main as cli
from sioux_marl.experiments.leaderboard import main as leaderboard

ROOT = Path(__file__).resolve().parents[3]
RESULTS = ROOT / "results"


@pytest.fixture(autouse=True)
def at_the_root(monkeypatch):
    monkeypatch.chdir(ROOT)  # the commands name the result files relative to the repository


def test_the_leaderboard_is_rebuilt_exactly(tmp_path, capsys):
    assert leaderboard(["table", "--results", "results/v1/leaderboard", "--md", str(tmp_path / "leaderboard.md")]) == 0
    capsys.readouterr()
    for name in ("leaderboard.md", "leaderboard_sioux_marl_v1_sioux_falls.csv"):
        assert (tmp_path / name).read_text() == (RESULTS / name).read_text(), f"results/{name} is not what the code writes"


@pytest.mark.parametrize("seeds, how", [(s, how) for s in ("0", "01", "012") for how in ("sampled", "greedy")])
def test_table2_is_rebuilt_exactly(tmp_path, capsys, seeds, how):
    committed = RESULTS / "v1" / f"table2_s{seeds}_{how}"
    argv = ["experiment", "table2", "--runs-dir", "results/v1/runs", "--seeds", *seeds, "--out", str(tmp_path)]
    argv += ["--from-evaluations", f"eval_{how}.json", "--baselines-from", "results/v1/baselines/episodes.csv"]
    assert cli(argv + (["--sampled"] if how == "sampled" else [])) == 0
    capsys.readouterr()
    for name in ("table2.md", "episodes.csv"):
        assert (tmp_path / name).read_text() == (committed / name).read_text(), f"{committed.name}/{name} differs"
    mine, theirs = (json.loads((folder / "table2.json").read_text()) for folder in (tmp_path, committed))
    assert {**mine, "command": None} == {**theirs, "command": None}


def test_the_training_curves_are_rebuilt_exactly(tmp_path, capsys):
    assert cli(["experiment", "curves", "--runs-dir", "results/v1/runs", "--out", str(tmp_path)]) == 0
    capsys.readouterr()
    committed = sorted((RESULTS / "v1" / "figures").glob("*.csv"))
    assert [p.name for p in committed] == sorted(p.name for p in tmp_path.glob("*.csv"))
    for path in committed:
        assert (tmp_path / path.name).read_text() == path.read_text(), f"figures/{path.name} differs"
