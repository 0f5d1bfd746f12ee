"""A tiny end-to-end run of every experiment command on the paper example."""

import csv
import json

import pytest

from sioux_marl.cli import main


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    root = tmp_path_factory.mktemp("exp")
    code = main(["experiment", "table2", "--scenario", "paper_example", "--runs-dir", str(root / "runs"), "--out", str(root / "t2"),
                 "--seeds", "0", "1", "--total-steps", "40", "--episodes", "2", "--horizon-s", "100",
                 "--baselines", "fixed_time", "max_pressure", "--workers", "2"])
    assert code == 0
    return root


def test_table2_trains_evaluates_and_writes_table_and_plot(table):
    report = json.loads((table / "t2" / "table2.json").read_text())
    assert set(report["summary"]) == {"maa2c joint", "maa2c signal", "maa2c routing", "fixed_time", "max_pressure"}
    for summary in report["summary"].values():
        assert summary["arrived"]["n"] in (2, 4) and summary["average_delay_s"]["mean"] >= 0
    assert report["summary"]["maa2c joint"]["arrived"]["n"] == 4  # 2 seeds x 2 episodes
    rows = list(csv.DictReader((table / "t2" / "episodes.csv").open()))
    assert len(rows) == 3 * 2 * 2 + 2 * 2
    md = (table / "t2" / "table2.md").read_text()
    assert "| maa2c joint |" in md and "3646" in md  # ours next to the paper's
    assert (table / "t2" / "table2.png").stat().st_size > 10_000
    for mode in ("joint", "signal", "routing"):
        for seed in (0, 1):
            assert (table / "runs" / f"{mode}_s{seed}" / "checkpoint.pt").is_file()


def test_table2_reuses_complete_runs(table):
    before = (table / "runs" / "joint_s0" / "checkpoint.pt").stat().st_mtime
    assert main(["experiment", "table2", "--scenario", "paper_example", "--runs-dir", str(table / "runs"), "--out", str(table / "t2b"),
                 "--seeds", "0", "--modes", "joint", "--total-steps", "40", "--episodes", "1", "--horizon-s", "100",
                 "--baselines", "actuated", "--workers", "1"]) == 0
    assert (table / "runs" / "joint_s0" / "checkpoint.pt").stat().st_mtime == before


def test_curves_and_sweeps(table):
    assert main(["experiment", "curves", "--runs-dir", str(table / "runs"), "--out", str(table / "fig")]) == 0
    for name in ("fig8_total_reward.png", "fig9_agent_rewards.png", "fig10_modes.png", "fig10_joint.csv"):
        assert (table / "fig" / name).is_file(), name
    run = str(table / "runs" / "joint_s0")
    assert main(["experiment", "compliance", "--runs", run, "--levels", "0", "1", "--scenario", "paper_example", "--episodes", "1",
                 "--out", str(table / "f11"), "--workers", "1"]) == 0
    summary = json.loads((table / "f11" / "compliance.json").read_text())["summary"]
    assert set(summary) == {"0.0", "1.0"}
    assert main(["experiment", "demand", "--runs", run, "--levels", "0.5", "1.5", "--scenario", "paper_example", "--episodes", "1",
                 "--out", str(table / "f12"), "--workers", "2"]) == 0
    demand = json.loads((table / "f12" / "demand.json").read_text())["summary"]
    rows = list(csv.DictReader((table / "f12" / "demand.csv").open()))
    departed = {float(r["demand_scale"]): float(r["departed"]) for r in rows}
    assert departed[1.5] > departed[0.5] and set(demand) == {"0.5", "1.5"}
    assert (table / "f12" / "demand.png").is_file() and (table / "f11" / "compliance.png").is_file()


def test_unknown_baseline_is_a_clear_error_before_any_work(tmp_path, capsys):
    assert main(["experiment", "table2", "--baselines", "nope", "--runs-dir", str(tmp_path), "--out", str(tmp_path / "o")]) == 2
    assert "baselines" in capsys.readouterr().err and not any(tmp_path.iterdir())
