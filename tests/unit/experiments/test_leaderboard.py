"""The leaderboard table from small synthetic result files: pooling, sources, and one table per env version."""

import json

import pytest

from sioux_marl.errors import ConfigError
from sioux_marl.experiments.leaderboard import main
from sioux_marl.experiments.third_party import TrainSpec

V1 = {"env": "sioux_marl_v1", "scenario": "sioux_falls", "scenario_hash": "a" * 64}
V0 = {"env": "sioux_marl_v0", "scenario": "sioux_falls", "scenario_hash": "b" * 64}


def episodes(*arrived):
    return [
        {"seed": 10_000_000 + i, "arrived": a, "average_delay_s": 100.0 + i, "total_reward": -a} for i, a in enumerate(arrived)
    ]


def third_party(path, learner, seed, identity, arrived, rate, command="python -m sioux_marl.experiments.leaderboard run"):
    report = {
        **identity,
        "learner": learner,
        "library": f"lib of {learner}",
        "mode": "joint",
        "seed": seed,
        "budget_steps": 7200,
        "greedy": False,
        "throughput_steps_s": rate,
        "command": command,
        "episodes": episodes(*arrived),
    }
    path.write_text(json.dumps(report))


def summary(mean, n=10):
    return {"arrived": {"mean": mean, "std": 1.0, "ci95": 0.5, "n": n}}


@pytest.fixture
def files(tmp_path):
    runs = tmp_path / "runs"
    runs.mkdir()
    third_party(runs / "mappo_s0.json", "mappo", 0, V1, [3000, 3100], 20.0)
    third_party(runs / "mappo_s1.json", "mappo", 1, V1, [3200, 3300], 10.0)
    third_party(runs / "ippo_s0.json", "ippo", 0, V0, [2000], 5.0)  # another env version
    (runs / "notes.json").write_text(json.dumps({"title": "not a run"}))  # ignored: no learner
    table2 = tmp_path / "table2.json"
    table2.write_text(json.dumps({**V1, "summary": {"max_pressure": summary(3441), "maa2c joint": summary(1)}}))
    maa2c = tmp_path / "v1_sampled.json"
    maa2c.write_text(
        json.dumps(
            {
                **V1,
                "run_dir": "runs/ablation/v1",
                "mode": "signal",
                "greedy": False,
                "trained_steps": 72000,
                "summary": summary(2830),
            }
        )
    )
    ablation = tmp_path / "ablation.json"
    ablation.write_text(json.dumps({"seed": 0, "variants": {"v1": {"run": "runs/ablation/v1", "wall_s": 1800.0}}}))
    return runs, table2, maa2c, ablation


def test_leaderboard_pools_seeds_and_never_mixes_env_versions(tmp_path, files, capsys):
    runs, table2, maa2c, ablation = files
    md = tmp_path / "leaderboard.md"
    args = [
        "table",
        "--results",
        str(runs),
        "--md",
        str(md),
        "--baselines",
        str(table2),
        "--maa2c",
        str(maa2c),
        "--ablation",
        str(ablation),
    ]
    assert main(args) == 0
    text = md.read_text()
    assert capsys.readouterr().out.strip() == text.strip()
    sections = text.split("## env ")[1:]
    assert [s.split(",")[0] for s in sections] == ["sioux_marl_v0", "sioux_marl_v1"]
    v0, v1 = sections
    assert "| ippo, sampled |" in v0 and "mappo" not in v0 and "max_pressure" not in v0
    tables = {}
    for block in v1.split("### ")[1:]:
        lines = [line.split(" | ") for line in block.splitlines() if line.startswith("| ") and "---" not in line]
        col = {name.strip("| "): i for i, name in enumerate(lines[0])}
        tables[block.splitlines()[0]] = (col, {cells[0].strip("| "): cells for cells in lines[1:]})
    assert set(tables) == {"Baselines", "Other budgets and modes"}
    base_col, base_rows = tables["Baselines"]
    col, rows = tables["Other budgets and modes"]
    # table2's MAA2C key is not a baseline; the baselines' table has no mode to say
    assert set(rows) == {"mappo, sampled", "maa2c (v1), sampled"} and set(base_rows) == {"max_pressure"}
    assert "mode" not in base_col
    mappo, maa2c_row, baseline = rows["mappo, sampled"], rows["maa2c (v1), sampled"], base_rows["max_pressure"]
    # a table without a mode in its heading says each row's: the 72 000-step MAA2C row is signal-only
    assert mappo[col["mode"]] == "joint" and maa2c_row[col["mode"]] == "signal"
    assert mappo[col["seeds"]] == "0 1" and mappo[col["training steps/s"]].strip("| ") == "20.0 / 10.0"
    # the seeds' means 3050 and 3250: 3150 ± t(0.975, 1) * 100 = 12.706 * 100
    assert mappo[col["budget (control steps)"]] == "7,200" and mappo[col["arrived (veh)"]] == "3150 ± 1271"
    assert maa2c_row[col["training steps/s"]].strip("| ") == "40.0"  # 72 000 steps / 1800 s
    assert maa2c_row[col["arrived (veh)"]] == "2830.00 ± 0.50" and maa2c_row[col["seeds"]] == "0"
    assert baseline[base_col["budget (control steps)"]] == "—"
    assert "python -m sioux_marl.experiments.leaderboard run" in v1
    csv_rows = (tmp_path / "leaderboard_sioux_marl_v1_sioux_falls.csv").read_text().splitlines()
    assert csv_rows[0].startswith("env,scenario,policy,learner,mode,budget,seeds,actions,interval,arrived,arrived_ci95")
    assert any(
        r.startswith("sioux_marl_v1,sioux_falls,mappo,lib of mappo,joint,7200,0 1,sampled,across seeds,3150.0,") for r in csv_rows
    )


def test_the_one_budget_table_says_who_beats_the_baselines_with_curves(tmp_path):
    pytest.importorskip("scipy")
    pytest.importorskip("matplotlib")
    runs = tmp_path / "runs"
    runs.mkdir()
    for learner, base in (("maa2c", 3500), ("ippo", 3300), ("mappo", 3000)):
        for seed in (0, 1, 2):
            third_party(runs / f"{learner}_s{seed}.json", learner, seed, V1, [base + 10 * seed, base + 10 * seed + 2], 20.0)
            report = json.loads((runs / f"{learner}_s{seed}.json").read_text()) | {"budget_steps": 72000}
            (runs / f"{learner}_s{seed}.curve.csv").write_text("control_steps,arrived\n720,2000\n1440,2500\n")
            (runs / f"{learner}_s{seed}.json").write_text(json.dumps(report | {"curve": f"{learner}_s{seed}.curve.csv"}))
    table2 = tmp_path / "table2.json"
    table2.write_text(json.dumps({**V1, "summary": {"max_pressure": summary(3441), "fixed_time": summary(3088)}}))
    md = tmp_path / "lb.md"
    assert main(["table", "--results", str(runs), "--md", str(md), "--baselines", str(table2), "--maa2c"]) == 0
    text = md.read_text()
    order = [line.split(" | ")[0] for line in text.splitlines() if line.startswith("| ") and "---" not in line][1:]
    assert order == ["| maa2c, sampled", "| mappo, sampled", "| ippo, sampled", "| fixed_time", "| max_pressure"]
    # each learner's seed means are base + 1, + 11, + 21: base + 11 ± t(0.975, 2) * 10 / sqrt(3) = 24.8
    fixed = "beat it maa2c (+423 ± 25), ippo (+223 ± 25); level (interval holds 0) none; below it mappo (-77 ± 25)."
    pressure = "beat it maa2c (+70 ± 25); level (interval holds 0) none; below it mappo (-430 ± 25), ippo (-130 ± 25)."
    assert (
        f"- Against fixed_time (3088 arrived): {fixed}" in text and f"- Against max_pressure (3441 arrived): {pressure}" in text
    )
    assert "Probability of improvement, maa2c over ippo (arrived, over their seeds): 1.00" in text
    assert (tmp_path / "lb_sioux_marl_v1_sioux_falls_curves.png").stat().st_size > 10_000


def test_a_learner_with_one_seed_is_named_as_not_judged_rather_than_left_out(tmp_path):
    pytest.importorskip("scipy")
    pytest.importorskip("matplotlib")
    runs = tmp_path / "runs"
    runs.mkdir()
    for learner, seeds in (("maa2c", (2,)), ("ippo", (0, 1))):
        for seed in seeds:
            third_party(runs / f"{learner}_s{seed}.json", learner, seed, V1, [3300 + seed, 3302 + seed], 20.0)
            report = json.loads((runs / f"{learner}_s{seed}.json").read_text()) | {"budget_steps": 72000}
            (runs / f"{learner}_s{seed}.json").write_text(json.dumps(report))
    table2 = tmp_path / "table2.json"
    table2.write_text(json.dumps({**V1, "summary": {"max_pressure": summary(3441), "fixed_time": summary(3088)}}))
    md = tmp_path / "lb.md"
    assert main(["table", "--results", str(runs), "--md", str(md), "--baselines", str(table2), "--maa2c"]) == 0
    text = md.read_text()
    assert "- Not judged against the baselines (one training seed, no interval across seeds): maa2c." in text
    assert "- Against fixed_time (3088 arrived): beat it ippo (+214 ± 6); " in text  # the two-seed learner is judged


def test_probability_of_improvement_by_hand():
    from sioux_marl.experiments.leaderboard_report import probability_of_improvement

    p, low, high = probability_of_improvement([3, 5], [4, 4])  # pairs: 3<4, 3<4, 5>4, 5>4
    assert p == 0.5 and 0.0 <= low <= p <= high <= 1.0
    assert probability_of_improvement([1, 2, 3], [1, 2, 3])[0] == 0.5  # ties count a half


def test_train_spec_refuses_bad_budgets():
    with pytest.raises(ConfigError, match="total_steps"):
        TrainSpec(total_steps=0)
    with pytest.raises(ConfigError, match="multiple of 5"):
        TrainSpec(batch_steps=722)
    with pytest.raises(ConfigError, match="seed"):
        TrainSpec(seed=True)


def test_register_adds_the_command_to_a_cli(tmp_path, files):
    import argparse

    from sioux_marl.experiments.leaderboard import register

    runs, table2, maa2c, ablation = files
    cli = argparse.ArgumentParser(prog="sioux-marl")
    register(cli.add_subparsers(dest="command").add_parser("experiment").add_subparsers(dest="experiment"))
    md = tmp_path / "via_cli.md"
    args = ["experiment", "leaderboard", "table", "--results", str(runs), "--md", str(md), "--baselines", str(table2), "--maa2c"]
    ns = cli.parse_args(args)
    assert ns.func(ns) == 0 and "| mappo, sampled |" in md.read_text() and "maa2c" not in md.read_text()


def test_a_maa2c_run_without_an_ablation_record_takes_its_speed_and_seed_from_its_run_dir(tmp_path):
    from sioux_marl.experiments.leaderboard_rows import maa2c_rows

    run = tmp_path / "joint_s2"
    run.mkdir()
    (run / "args.json").write_text(json.dumps({"seed": 2, "mode": "joint"}))
    (run / "progress.csv").write_text("episode,global_step,wall_s\n0,720,30.0\n9,7200,360.0\n")
    report = tmp_path / "eval.json"
    report.write_text(
        json.dumps(
            {**V1, "run_dir": str(run), "mode": "joint", "greedy": False, "trained_steps": 7200, "summary": summary(2900, n=3)}
        )
    )
    (row,) = maa2c_rows([report])
    assert (row["seeds"], row["training steps/s"], row["episodes"]) == ("2", "20.0", 3)
    (run / "progress.csv").unlink()
    (row,) = maa2c_rows([report])
    assert (row["seeds"], row["training steps/s"]) == ("?", "—")
    # what sioux-marl evaluate records since 0.3.2: no run directory needed
    recorded = json.loads(report.read_text()) | {"train_seed": 2, "trained_wall_s": 240.0}
    report.write_text(json.dumps(recorded))
    (row,) = maa2c_rows([report])
    assert (row["seeds"], row["training steps/s"]) == ("2", "30.0")


def test_maa2c_runs_of_one_mode_and_budget_pool_into_one_row(tmp_path):
    from sioux_marl.experiments.leaderboard_rows import maa2c_rows

    paths = []
    for seed, arrived in ((1, [2000, 2200]), (0, [2100])):
        run = tmp_path / f"joint_s{seed}"
        run.mkdir()
        (run / "args.json").write_text(json.dumps({"seed": seed}))
        (run / "progress.csv").write_text(f"episode,global_step,wall_s\n9,7200,{360.0 * (seed + 1)}\n")
        path = tmp_path / f"eval_s{seed}.json"
        report = {**V1, "run_dir": str(run), "mode": "joint", "greedy": False, "trained_steps": 7200,
                  "summary": summary(0, n=len(arrived)), "episodes": episodes(*arrived)}  # fmt: skip
        path.write_text(json.dumps(report))
        paths.append(path)
    (row,) = maa2c_rows(paths)
    assert (row["seeds"], row["training steps/s"], row["episodes"]) == ("0 1", "20.0 / 10.0", 3)
    assert row["summary"]["arrived"]["mean"] == 2100 and row["policy"] == "maa2c (joint_s0, joint_s1)"


def test_bad_run_options_are_refused_before_anything_trains(tmp_path, capsys):
    out = ["--runs-dir", str(tmp_path / "runs"), "--out", str(tmp_path / "out")]
    for bad in (["--total-steps", "-5"], ["--seeds", "-1"], ["--eval-episodes", "0"], ["--mode", "signa"]):
        with pytest.raises(SystemExit) as exc:
            main(["run", "--learners", "mappo", *bad, *out])
        assert exc.value.code == 2 and bad[0] in capsys.readouterr().err
    assert main(["run", "--learners", "mappo", "--scenario", "nowhere", *out]) == 2
    assert "unknown scenario 'nowhere'" in capsys.readouterr().err
    assert not (tmp_path / "runs").exists() and not (tmp_path / "out").exists()


def test_a_scenario_folder_names_its_files_by_its_last_part_and_hash(tmp_path):
    from sioux_marl.experiments.leaderboard_report import file_name

    assert file_name("sioux_falls", "a" * 64) == "sioux_falls"
    assert file_name("/data/cities/my city/", "0123456789" * 6) == "my_city_01234567"
    runs = tmp_path / "runs"
    runs.mkdir()
    folder = {"env": "sioux_marl_v1", "scenario": str(tmp_path / "my city"), "scenario_hash": "c" * 64}
    third_party(runs / "mappo_s0.json", "mappo", 0, folder, [300, 310], 4.0)
    md = tmp_path / "out" / "lb.md"
    assert main(["table", "--results", str(runs), "--md", str(md), "--baselines", str(tmp_path / "none.json")]) == 0
    assert (md.parent / "lb_sioux_marl_v1_my_city_cccccccc.csv").is_file()
    assert f"scenario {tmp_path / 'my city'} (" in md.read_text()
