"""The ablation experiment end to end on the tiny paper_example scenario."""

import csv
import json

import pytest

from sioux_marl.agents.maa2c_args import Args
from sioux_marl.cli import main
from sioux_marl.experiments.ablation import VARIANTS, run_args


def test_variants_change_one_thing_each(tmp_path):
    v1 = run_args("v1", "signal", 10, 0, tmp_path, "paper_example", 50)
    assert v1.n_envs == 4 and v1.update_per_env and v1.total_steps == 10 * 10
    for name in ("pooled", "n1", "source"):
        other = run_args(name, "joint", 10, 0, tmp_path, "paper_example", 50)
        differ = [k for k, v in other.to_dict().items() if v != v1.to_dict()[k] and k not in ("out", "mode")]
        assert differ == list(VARIANTS[name].changes), name


def test_ablation_trains_the_variants_and_reports(tmp_path, capsys):
    runs, out = tmp_path / "runs", tmp_path / "out"
    argv = [
        "experiment",
        "ablation",
        "--scenario",
        "paper_example",
        "--mode",
        "signal",
        "--episodes",
        "4",
        "--horizon-s",
        "50",
        "--window",
        "2",
        "--variants",
        "v1",
        "pooled",
        "exclusive",
        "--runs-dir",
        str(runs),
        "--out",
        str(out),
    ]
    assert main(argv) == 0
    report = json.loads((out / "ablation.json").read_text())["variants"]
    assert json.loads((out / "ablation.json").read_text())["n_envs"] == 4
    assert list(report) == ["v1", "pooled", "exclusive"]
    assert report["v1"]["updates"] == 4 and report["pooled"]["updates"] == 1  # 10-step episodes: one batch each
    assert report["v1"]["scenario_hash"] != report["exclusive"]["scenario_hash"]
    assert Args.load(runs / "exclusive").scenario == str(runs / "scenario_exclusive")
    rows = list(csv.DictReader((out / "ablation.csv").open()))
    assert len(rows) == 3 * 4 and all(0 < float(r["entropy_ratio"]) <= 1.0 + 1e-6 for r in rows)
    assert (out / "ablation.png").stat().st_size > 10_000
    capsys.readouterr()
    assert main([*argv, "--no-train", "--out", str(tmp_path / "again")]) == 0  # reads the runs, trains nothing
    assert json.loads((tmp_path / "again" / "ablation.json").read_text())["variants"] == report
    assert main([*argv, "--no-train", "--eval-episodes", "2", "--variants", "v1"]) == 0
    held = json.loads((out / "ablation.json").read_text())["variants"]["v1"]["held_out"]
    assert held["arrived"]["n"] == 2 and (out / "evaluations" / "v1_sampled.json").is_file()
    assert "held-out episodes" in (out / "ablation.md").read_text()


@pytest.mark.parametrize(
    ("extra", "expected"),
    [
        (["--variants", "source"], "change anything"),
        (["--variants", "nope"], "nope"),
        (["--no-train"], "train it"),
        (["--n-envs", "1", "--variants", "pooled", "n1"], "with 1 env(s)"),
    ],
)
def test_ablation_bad_input_is_a_clear_error(tmp_path, capsys, extra, expected):
    argv = [
        "experiment",
        "ablation",
        "--scenario",
        "paper_example",
        "--mode",
        "signal",
        "--episodes",
        "2",
        "--horizon-s",
        "50",
        "--runs-dir",
        str(tmp_path / "runs"),
        "--out",
        str(tmp_path / "out"),
        *extra,
    ]
    assert main(argv) == 2
    assert expected in capsys.readouterr().err


def test_a_run_of_other_settings_is_not_reused(tmp_path, capsys):
    runs = tmp_path / "runs"
    (runs / "v1").mkdir(parents=True)
    theirs = run_args("v1", "signal", 2, 0, runs, "paper_example", 50)
    (runs / "v1" / "args.json").write_text(json.dumps({**theirs.to_dict(), "seed": 3, "torch_threads": 1}))
    argv = ["experiment", "ablation", "--scenario", "paper_example", "--mode", "signal", "--episodes", "2"]
    argv += ["--horizon-s", "50", "--variants", "v1", "--runs-dir", str(runs), "--out", str(tmp_path / "out")]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "['seed']" in err and "v1 variant" in err  # the thread count is how it ran, not what it learned
