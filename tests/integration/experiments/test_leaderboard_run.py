"""``leaderboard run`` trains a third-party learner, plays its policy on held-out seeds and writes its row
(Stable-Baselines3 PPO on the worked example: the fastest of the learners to train)."""

import json

import pytest

from sioux_marl.experiments.leaderboard import main

pytestmark = pytest.mark.sumo


def test_an_sb3_ppo_run_is_trained_evaluated_and_listed(tmp_path, capsys):
    pytest.importorskip("stable_baselines3")
    argv = ["run", "--learners", "sb3_ppo", "--scenario", "paper_example", "--horizon-s", "300", "--batch-steps", "60"]
    argv += ["--total-steps", "120", "--eval-episodes", "1", "--runs-dir", str(tmp_path / "runs"), "--out", str(tmp_path / "out")]
    argv += ["--md", str(tmp_path / "leaderboard.md"), "--baselines", str(tmp_path / "none.json"), "--maa2c"]
    assert main(argv) == 0
    report = json.loads((tmp_path / "out" / "sb3_ppo_120_s0.json").read_text())
    assert (report["learner"], report["mode"], report["budget_steps"], report["steps"]) == ("sb3_ppo", "joint", 120, 120)
    assert report["library"].startswith("stable-baselines3 ") and report["throughput_steps_s"] > 0
    assert report["hyperparameters"]["minibatch_agent_steps"] == 60 * 9 // 5  # 9 agents share the model
    assert (tmp_path / "runs" / "sb3_ppo_120_s0" / "model.zip").is_file() and report["artefact"].endswith("model.zip")
    (episode,) = report["episodes"]
    assert episode["seed"] == 10_000_000 and episode["sim_time_s"] == 3600  # held out, at the scenario's own length
    table = (tmp_path / "leaderboard.md").read_text()
    assert "| sb3_ppo, sampled | stable-baselines3 " in table and table in capsys.readouterr().out
    assert "### Every learner at 120 control steps, joint mode" in table
    # the training env's own episode log: the learning curve, copied beside the result
    assert report["curve"] == "sb3_ppo_120_s0.curve.csv"
    assert (tmp_path / "out" / "sb3_ppo_120_s0.curve.csv").read_text().splitlines()[:3] == [
        "control_steps,arrived",
        *(f"{steps},{arrived}" for steps, arrived in [(60, _arrived(tmp_path, 0)), (120, _arrived(tmp_path, 1))]),
    ]


def _arrived(tmp_path, episode):
    import csv

    rows = list(csv.DictReader((tmp_path / "runs" / "sb3_ppo_120_s0" / "episodes.csv").open()))
    return float(rows[episode]["arrived"])


def test_maa2c_is_a_learner_and_a_finished_result_is_kept(tmp_path, capsys):
    argv = ["run", "--learners", "maa2c", "--scenario", "paper_example", "--horizon-s", "300", "--batch-steps", "60"]
    argv += ["--total-steps", "120", "--eval-episodes", "1", "--runs-dir", str(tmp_path / "runs"), "--out", str(tmp_path / "out")]
    argv += ["--md", str(tmp_path / "leaderboard.md"), "--baselines", str(tmp_path / "none.json"), "--maa2c"]
    assert main(argv) == 0
    report = json.loads((tmp_path / "out" / "maa2c_120_s0.json").read_text())
    assert (report["learner"], report["steps"], report["library"].split(" ")[:2]) == ("maa2c", 120, ["sioux_marl", "MAA2C"])
    assert (tmp_path / "out" / "maa2c_120_s0.curve.csv").read_text().splitlines()[0] == "control_steps,arrived"
    before = (tmp_path / "out" / "maa2c_120_s0.json").read_text()
    capsys.readouterr()
    assert main(argv) == 0  # a sweep started again keeps what it finished
    assert "kept: " in capsys.readouterr().out and (tmp_path / "out" / "maa2c_120_s0.json").read_text() == before
