"""A tiny end-to-end run of every experiment command on the paper example."""

import csv
import json

import pytest

from sioux_marl.cli import main


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    root = tmp_path_factory.mktemp("exp")
    code = main(
        [
            "experiment",
            "table2",
            "--scenario",
            "paper_example",
            "--runs-dir",
            str(root / "runs"),
            "--out",
            str(root / "t2"),
            "--seeds",
            "0",
            "1",
            "--total-steps",
            "40",
            "--episodes",
            "2",
            "--horizon-s",
            "100",
            "--baselines",
            "fixed_time",
            "max_pressure",
            "--workers",
            "2",
        ]
    )
    assert code == 0
    return root


def test_table2_trains_evaluates_and_writes_table_and_plot(table):
    report = json.loads((table / "t2" / "table2.json").read_text())
    assert set(report["summary"]) == {"maa2c joint", "maa2c signal", "maa2c routing", "fixed_time", "max_pressure"}
    for summary in report["summary"].values():
        assert summary["arrived"]["n"] == 2 and summary["average_delay_s"]["mean"] >= 0
    joint = report["summary"]["maa2c joint"]["arrived"]
    assert joint["interval"] == "across seeds" and sorted(joint["per_seed"]) == ["0", "1"]  # 2 seeds of 2 episodes each
    about = report["rows"]["maa2c joint"]
    assert (about["actions"], about["train_seeds"], about["episodes"]) == ("argmax", [0, 1], 2) and about["trained_steps"] > 0
    assert report["rows"]["fixed_time"]["actions"] == "rule" and report["horizon_s"] == about["horizon_s"]
    rows = list(csv.DictReader((table / "t2" / "episodes.csv").open()))
    assert len(rows) == 3 * 2 * 2 + 2 * 2
    md = (table / "t2" / "table2.md").read_text()
    assert "| maa2c joint |" in md and "3646" not in md  # the paper's table sits beside Sioux Falls only
    assert (table / "t2" / "table2.png").stat().st_size > 10_000
    for mode in ("joint", "signal", "routing"):
        for seed in (0, 1):
            assert (table / "runs" / f"{mode}_s{seed}" / "checkpoint.pt").is_file()


def test_table2_reuses_complete_runs(table):
    before = (table / "runs" / "joint_s0" / "checkpoint.pt").stat().st_mtime
    assert (
        main(
            [
                "experiment",
                "table2",
                "--scenario",
                "paper_example",
                "--runs-dir",
                str(table / "runs"),
                "--out",
                str(table / "t2b"),
                "--seeds",
                "0",
                "--modes",
                "joint",
                "--total-steps",
                "40",
                "--episodes",
                "1",
                "--horizon-s",
                "100",
                "--baselines",
                "actuated",
                "--workers",
                "1",
            ]
        )
        == 0
    )
    assert (table / "runs" / "joint_s0" / "checkpoint.pt").stat().st_mtime == before


@pytest.fixture(scope="module")
def evaluated(table):
    """The joint runs evaluated by ``sioux-marl evaluate`` (greedy, the table's 2 held-out seeds)."""
    for seed in (0, 1):
        run = table / "runs" / f"joint_s{seed}"
        assert main(["evaluate", str(run), "--episodes", "2", "--out", str(run / "ev.json"), "--no-progress"]) == 0
    return table


def from_evaluations(root, out, *extra, name="ev.json"):
    return main(
        [
            "experiment",
            "table2",
            "--scenario",
            "paper_example",
            "--runs-dir",
            str(root / "runs"),
            "--out",
            str(root / out),
            "--seeds",
            "0",
            "1",
            "--modes",
            "joint",
            "--total-steps",
            "40",
            "--from-evaluations",
            name,
            *extra,
        ]
    )


def test_table2_from_evaluations_equals_the_simulated_table(evaluated):
    assert json.loads((evaluated / "runs" / "joint_s0" / "ev.json").read_text())["greedy"] is True
    assert from_evaluations(evaluated, "t2c", "--baselines-from", str(evaluated / "t2" / "episodes.csv")) == 0
    simulated = json.loads((evaluated / "t2" / "table2.json").read_text())["summary"]
    reused = json.loads((evaluated / "t2c" / "table2.json").read_text())
    assert set(reused["summary"]) == {"maa2c joint", "fixed_time", "max_pressure"}
    for label, summary in reused["summary"].items():
        for key, stats in summary.items():
            assert stats["mean"] == pytest.approx(simulated[label][key]["mean"]), (label, key)
            assert stats["n"] == simulated[label][key]["n"]
    assert reused["summary"]["maa2c joint"]["arrived"]["ci95"] == pytest.approx(simulated["maa2c joint"]["arrived"]["ci95"])
    assert (
        from_evaluations(
            evaluated, "t2d", "--baselines", "max_pressure", "--baselines-from", str(evaluated / "t2" / "episodes.csv")
        )
        == 0
    )
    assert set(json.loads((evaluated / "t2d" / "table2.json").read_text())["summary"]) == {"maa2c joint", "max_pressure"}


@pytest.mark.parametrize(
    ("extra", "expected"),
    [
        (["--sampled"], "argmax"),  # the files hold greedy evaluations
        (["--total-steps", "1000"], "total_steps"),  # the runs trained 40 steps
        (["--modes", "signal"], "sioux-marl evaluate"),  # no ev.json in the signal runs
        (["--baselines", "actuated"], "--baselines-from"),
        (["--baselines", "actuated", "--baselines-from", "t2/episodes.csv"], "fixed_time"),  # names what the file holds
        (["--baselines-from", "nowhere.csv"], "baselines_from"),
    ],
)
def test_table2_from_evaluations_bad_input_is_a_clear_error(evaluated, capsys, monkeypatch, extra, expected):
    monkeypatch.chdir(evaluated)
    assert from_evaluations(evaluated, "bad", *extra) == 2
    assert expected in capsys.readouterr().err
    assert not (evaluated / "bad").exists()


def test_table2_from_evaluations_needs_no_checkpoint(evaluated, tmp_path):
    """Committed results keep args.json, progress.csv and evaluations, not the checkpoints; reports
    written before they recorded ``trained_steps`` take it from progress.csv."""
    for seed in (0, 1):
        run, copy = evaluated / "runs" / f"joint_s{seed}", tmp_path / "runs" / f"joint_s{seed}"
        copy.mkdir(parents=True)
        for name in ("args.json", "progress.csv"):
            (copy / name).write_text((run / name).read_text())
        report = json.loads((run / "ev.json").read_text())
        assert report.pop("trained_steps") == 40
        (copy / "ev.json").write_text(json.dumps(report))
    assert from_evaluations(tmp_path, "t2") == 0
    reused = json.loads((tmp_path / "t2" / "table2.json").read_text())["summary"]["maa2c joint"]["arrived"]["mean"]
    assert reused == pytest.approx(
        json.loads((evaluated / "t2" / "table2.json").read_text())["summary"]["maa2c joint"]["arrived"]["mean"]
    )
    assert from_evaluations(tmp_path, "t3", "--total-steps", "41") == 2


@pytest.mark.parametrize("tamper", [{"env": "sioux_marl_v0"}, {"scenario_hash": "0" * 64}, "drop"])
def test_table2_from_evaluations_refuses_another_env_version(evaluated, tmp_path, capsys, tamper):
    """An evaluation (or a baseline table) of another env version or scenario never joins a table."""
    for seed in (0, 1):
        run, copy = evaluated / "runs" / f"joint_s{seed}", tmp_path / "runs" / f"joint_s{seed}"
        copy.mkdir(parents=True)
        (copy / "args.json").write_text((run / "args.json").read_text())
        report = json.loads((run / "ev.json").read_text())
        if seed == 1:
            if tamper == "drop":
                del report["env"], report["scenario_hash"]
            else:
                report.update(tamper)
        (copy / "ev.json").write_text(json.dumps(report))
    assert from_evaluations(tmp_path, "t2") == 2
    assert "joint_s1" in capsys.readouterr().err and not (tmp_path / "t2").exists()
    old_table = tmp_path / "old"
    old_table.mkdir()
    (old_table / "episodes.csv").write_text((evaluated / "t2" / "episodes.csv").read_text())
    table = json.loads((evaluated / "t2" / "table2.json").read_text())
    (old_table / "table2.json").write_text(json.dumps(dict(table, env="sioux_marl_v0")))
    assert from_evaluations(evaluated, "t2e", "--baselines-from", str(old_table / "episodes.csv")) == 2
    assert "sioux_marl_v0" in capsys.readouterr().err


def test_table2_from_evaluations_needs_the_same_held_out_seeds(evaluated, capsys):
    ev = evaluated / "runs" / "joint_s1" / "ev.json"
    report = json.loads(ev.read_text())
    short = evaluated / "runs" / "joint_s1" / "ev_short.json"
    short.write_text(json.dumps(report | {"episodes": report["episodes"][:1]}))
    (evaluated / "runs" / "joint_s0" / "ev_short.json").write_text((evaluated / "runs" / "joint_s0" / "ev.json").read_text())
    code = from_evaluations(evaluated, "bad2", name="ev_short.json")
    assert code == 2 and "evaluation seeds" in capsys.readouterr().err


def test_baselines_from_needs_from_evaluations(table, capsys):
    assert (
        main(
            [
                "experiment",
                "table2",
                "--runs-dir",
                str(table / "runs"),
                "--out",
                str(table / "bad3"),
                "--baselines-from",
                str(table / "t2" / "episodes.csv"),
            ]
        )
        == 2
    )
    assert "--from-evaluations" in capsys.readouterr().err and not (table / "bad3").exists()


def test_curves_and_sweeps(table):
    assert main(["experiment", "curves", "--runs-dir", str(table / "runs"), "--out", str(table / "fig")]) == 0
    for name in ("fig8_total_reward.png", "fig9_agent_rewards.png", "fig10_modes.png", "fig10_joint.csv"):
        assert (table / "fig" / name).is_file(), name
    run = str(table / "runs" / "joint_s0")
    assert (
        main(
            [
                "experiment",
                "compliance",
                "--runs",
                run,
                "--levels",
                "0",
                "1",
                "--scenario",
                "paper_example",
                "--episodes",
                "1",
                "--out",
                str(table / "f11"),
                "--workers",
                "1",
            ]
        )
        == 0
    )
    summary = json.loads((table / "f11" / "compliance.json").read_text())["summary"]
    assert set(summary) == {"0.0", "1.0"}
    assert (
        main(
            [
                "experiment",
                "demand",
                "--runs",
                run,
                "--levels",
                "0.5",
                "1.5",
                "--scenario",
                "paper_example",
                "--episodes",
                "1",
                "--out",
                str(table / "f12"),
                "--workers",
                "2",
            ]
        )
        == 0
    )
    demand = json.loads((table / "f12" / "demand.json").read_text())["summary"]
    rows = list(csv.DictReader((table / "f12" / "demand.csv").open()))
    departed = {float(r["demand_scale"]): float(r["departed"]) for r in rows}
    assert departed[1.5] > departed[0.5] and set(demand) == {"0.5", "1.5"}
    assert (table / "f12" / "demand.png").is_file() and (table / "f11" / "compliance.png").is_file()


def test_unknown_baseline_is_a_clear_error_before_any_work(tmp_path, capsys):
    assert main(["experiment", "table2", "--baselines", "nope", "--runs-dir", str(tmp_path), "--out", str(tmp_path / "o")]) == 2
    assert "baselines" in capsys.readouterr().err and not any(tmp_path.iterdir())


def test_table2_trains_new_runs_with_the_trainer_options_given(tmp_path):
    runs = tmp_path / "runs"
    assert (
        main(
            [
                "experiment",
                "table2",
                "--scenario",
                "paper_example",
                "--runs-dir",
                str(runs),
                "--out",
                str(tmp_path / "t2"),
                "--seeds",
                "0",
                "--modes",
                "routing",
                "--total-steps",
                "40",
                "--episodes",
                "1",
                "--horizon-s",
                "50",
                "--baselines",
                "--n-envs",
                "2",
                "--precision",
                "bfloat16",
                "--workers",
                "1",
            ]
        )
        == 0
    )
    args = json.loads((runs / "routing_s0" / "args.json").read_text())
    assert (args["n_envs"], args["precision"], args["device"]) == (2, "bfloat16", "cpu")


@pytest.mark.parametrize(
    "option, message",
    [
        (["--device", "tpu"], "'cpu', 'cuda' or 'cuda:N'"),
        (["--n-envs", "0"], "0 is invalid; allowed: an integer >= 1"),
        (["--n-envs", "2", "--no-train"], "only when table2 trains runs"),
        (["--precision", "bfloat16", "--from-evaluations", "ev.json"], "only when table2 trains runs"),
    ],
)
def test_table2_bad_trainer_options_are_clear_errors_before_any_work(tmp_path, capsys, option, message):
    try:
        code = main(["experiment", "table2", "--runs-dir", str(tmp_path), "--out", str(tmp_path / "o"), "--baselines", *option])
    except SystemExit as exc:  # argparse's own errors
        code = exc.code
    assert code == 2 and message in capsys.readouterr().err and not any(tmp_path.iterdir())
