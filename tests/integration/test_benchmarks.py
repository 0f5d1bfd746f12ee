"""The benchmarks run and report consistent figures (on the small worked-example scenario)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import torch

ROOT = Path(__file__).resolve().parents[2]


def run_module(name, *args, timeout=300):
    """``python -m benchmarks.<name> *args`` from the repository root."""
    return subprocess.run(
        [sys.executable, "-m", f"benchmarks.{name}", *args], capture_output=True, text=True, timeout=timeout, cwd=ROOT
    )


def run_script(name, *args):
    # One thread for the nets: on a busy machine idle OpenMP threads spin against the env's SUMO.
    threads = ("--torch-threads", "1") if name == "train_throughput" else ()
    out = run_module(name, "--scenario", "paper_example", *threads, *args)
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_env_step_benchmark_reports_the_ratio(tmp_path):
    stdout = run_script("env_step", "--repeats", "2", "--json", str(tmp_path / "r.json"))
    r = json.loads((tmp_path / "r.json").read_text())
    assert r["steps"] == 720 and r["arrived"] > 0
    assert r["ratio"] == r["env_s"] / r["raw_s"] and len(r["pair_ratios"]) == 2
    assert r["env_s"] > 0 and r["raw_s"] > 0 and r["bare_sumo_s"] > 0
    assert f"ratio        {r['ratio']:.3f}" in stdout and "target" not in stdout  # the figures, not the goals


def test_train_throughput_benchmark_splits_the_wall_time(tmp_path):
    run_script("train_throughput", "--batches", "1", "--n-envs", "1", "--json", str(tmp_path / "t.json"))
    (r,) = json.loads((tmp_path / "t.json").read_text())
    assert r["control_steps"] == 144 and r["arrived"] == r["raw_arrived"]  # the replay drove the same traffic
    parts = r["env_s"] + r["act_s"] + r["update_s"] + r["other_s"]
    assert abs(parts - r["wall_s"]) < 1e-6 and r["act_s"] > 0 and r["update_s"] > 0
    # one env runs in the trainer: no worker CPU; the CPU that was used fits in the wall time on the cores
    assert r["workers_cpu_s"] == 0 and r["trainer_cpu_s"] >= r["network_cpu_s"] > 0 and 0 <= r["idle_share"] <= 1
    assert r["projected_500k_min_full_use"] == 500_000 / 144 * r["trainer_cpu_s"] / r["cores"] / 60
    assert r["projected_500k_min_full_use"] <= r["projected_500k_min"] * 1.05  # psutil counts 10 ms ticks


def test_train_throughput_benchmark_pipelined_and_lockstep_drive_the_same_traffic_from_a_run(tmp_path):
    run = tmp_path / "run"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "sioux_marl.cli",
            "train",
            "--scenario",
            "paper_example",
            "--horizon-s",
            "50",
            "--total-steps",
            "10",
            "--no-progress",
            "--no-tensorboard",
            "--out",
            str(run),
        ],
        check=True,
        capture_output=True,
        timeout=300,
    )
    run_script(
        "train_throughput",
        "--batches",
        "1",
        "--n-envs",
        "2",
        "--pipeline",
        "on",
        "off",
        "--from-run",
        str(run),
        "--json",
        str(tmp_path / "t.json"),
    )
    on, off = json.loads((tmp_path / "t.json").read_text())
    assert (on["pipeline"], off["pipeline"]) == (True, False) and on["from_run"] == str(run)
    assert on["arrived"] == off["arrived"] == on["raw_arrived"] and on["control_steps"] == off["control_steps"] == 288
    for r in (on, off):  # the env workers' CPU time is counted, and it all fits in the wall time on the cores
        assert r["workers_cpu_s"] > 0 and r["workers_cpu_over_sumo"] == r["workers_cpu_s"] / r["raw_sumo_s"]
        assert r["projected_500k_min_full_use"] <= r["projected_500k_min"] * 1.05  # psutil counts 10 ms ticks


def test_train_throughput_benchmark_times_both_update_schedules_on_the_same_traffic(tmp_path):
    run_script(
        "train_throughput",
        "--batches",
        "1",
        "--n-envs",
        "2",
        "--updates",
        "per-env",
        "pooled",
        "--json",
        str(tmp_path / "t.json"),
    )
    per_env, pooled = json.loads((tmp_path / "t.json").read_text())
    assert (per_env["update_per_env"], pooled["update_per_env"]) == (True, False)
    assert per_env["arrived"] == pooled["arrived"] == per_env["raw_arrived"]  # one batch: the updates come after it
    assert per_env["update_s"] > 0 and pooled["update_s"] > 0


@pytest.mark.parametrize("mode", ["signal", "routing"])
def test_train_throughput_benchmark_replays_each_mode_with_the_same_traffic(tmp_path, mode):
    # signal mode: vehicles keep their routes; routing mode: the fixed-time programs run the signals
    run_script("train_throughput", "--mode", mode, "--batches", "1", "--n-envs", "1", "--json", str(tmp_path / "t.json"))
    (r,) = json.loads((tmp_path / "t.json").read_text())
    assert r["mode"] == mode and r["control_steps"] == 144 and r["arrived"] == r["raw_arrived"]


def test_train_throughput_benchmark_takes_the_mode_of_its_run_and_refuses_another(tmp_path):
    run = tmp_path / "run"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "sioux_marl.cli",
            "train",
            "--scenario",
            "paper_example",
            "--mode",
            "signal",
            "--horizon-s",
            "50",
            "--total-steps",
            "10",
            "--no-progress",
            "--no-tensorboard",
            "--out",
            str(run),
        ],
        check=True,
        capture_output=True,
        timeout=300,
    )
    run_script("train_throughput", "--batches", "1", "--n-envs", "1", "--from-run", str(run), "--json", str(tmp_path / "t.json"))
    (r,) = json.loads((tmp_path / "t.json").read_text())
    assert r["mode"] == "signal" and r["from_run"] == str(run) and r["arrived"] == r["raw_arrived"]
    out = run_module("train_throughput", "--scenario", "paper_example", "--mode", "joint", "--from-run", str(run))
    assert (
        out.returncode != 0 and "--from-run" in out.stderr and "is a signal run" in out.stderr and "--mode signal" in out.stderr
    )


def test_train_throughput_stand_in_times_the_nets_alone_and_relates_them_to_sumo(tmp_path):
    throughput = [
        {"n_envs": 2, "control_steps": 288, "raw_sumo_s": 1.44, "pipeline": True, "from_run": None},
        {"n_envs": 4, "control_steps": 576, "raw_sumo_s": 2.0, "pipeline": True, "from_run": "run"},
    ]
    (tmp_path / "t.json").write_text(json.dumps(throughput))
    stdout = run_script(
        "train_throughput",
        "--stand-in",
        "--n-envs",
        "1",
        "2",
        "--batches",
        "1",
        "--sumo-from",
        str(tmp_path / "t.json"),
        "--json",
        str(tmp_path / "n.json"),
    )
    one, two = json.loads((tmp_path / "n.json").read_text())
    assert (one["n_envs"], one["pipeline"], two["n_envs"], two["pipeline"]) == (1, False, 2, True)
    for r in (one, two):
        assert r["stand_in"] and r["device"] == "cpu" and r["act_ms_per_step"] > 0 and r["update_ms_per_step"] > 0
        assert r["rest_ms_per_step"] > 0
        assert r["nets_ms_per_step"] == pytest.approx(r["act_ms_per_step"] + r["update_ms_per_step"] + r["rest_ms_per_step"])
        # raw SUMO per env step: 1.44 s over 288 env steps, 2.0 s over 576
        assert [row["sumo_ms_per_env_step"] for row in r["against_sumo"]] == pytest.approx([5.0, 2.0 / 576 * 1e3])
        assert [row["nets_over_sumo"] for row in r["against_sumo"]] == pytest.approx(
            [r["nets_ms_per_step"] / r["n_envs"] / 5.0, r["nets_ms_per_step"] / r["n_envs"] / (2.0 / 576 * 1e3)]
        )
    assert "nets / SUMO" in stdout and "target" not in stdout


@pytest.mark.skipif(torch.cuda.is_available(), reason="checks the message of a machine without a CUDA GPU")
def test_train_throughput_bad_input_says_why():
    out = run_module("train_throughput", "--scenario", "paper_example", "--stand-in", "--device", "cuda", timeout=120)
    assert out.returncode == 1 and "torch sees no CUDA GPU here" in out.stderr
    out = run_module("train_throughput", "--batches", "0", timeout=60)
    assert out.returncode == 2 and "must be at least 1" in out.stderr
    out = run_module("train_throughput", "--sumo-from", "t.json", timeout=60)
    assert out.returncode == 2 and "give --stand-in" in out.stderr


def test_run_wall_splits_a_runs_logged_wall_time_into_phases(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    rows = "".join(f"{e},{720 * (e + 1)},{w}\n" for e, w in enumerate([10, 30, 60, 72, 78]))
    (run / "progress.csv").write_text("episode,global_step,wall_s\n" + rows)
    out = run_module("run_wall", str(run), "--phases", "2", "--json", str(tmp_path / "w.json"))
    assert out.returncode == 0, out.stderr
    (r,) = json.loads((tmp_path / "w.json").read_text())
    # episodes 0-1 took 10 s and 20 s; 2-4 took 30, 12 and 6 s
    assert r["s_per_episode"] == {"0-1": 15.0, "2-4": 16.0} and (r["episodes"], r["steps"]) == (5, 3600)
    assert r["wall_h"] == 78 / 3600 and "5 episodes, 3600 control steps, 0.02 h" in out.stdout


def test_side_by_side_reports_each_episodes_ratio_to_a_run_alone(tmp_path):
    out = run_module(
        "side_by_side", "--scenario", "paper_example", "--episodes", "2", "--horizon-s", "50", "--json", str(tmp_path / "r.json")
    )
    assert out.returncode == 0, out.stderr
    (result,) = json.loads((tmp_path / "r.json").read_text())["results"]
    assert result["torch_threads"] == 1 and len(result["alone_s"]) == 2 and len(result["together_s"]) == 2
    for run, ratios in zip(result["together_s"], result["ratio"]):
        assert ratios == pytest.approx([t / a for t, a in zip(run, result["alone_s"])])
    assert "episode 1: alone" in out.stdout
    report = json.loads((tmp_path / "r.json").read_text())
    assert report["command"].startswith("python -m benchmarks.side_by_side --scenario paper_example")
    raw = report["raw_sumo"]
    assert len(raw["alone_s"]) == 2 and len(raw["together_s"]) == 2 and all(t > 0 for t in raw["alone_s"])
    for run, ratios in zip(raw["together_s"], raw["ratio"]):
        assert ratios == pytest.approx([t / a for t, a in zip(run, raw["alone_s"])])
    assert "raw libsumo, no learner" in out.stdout


def test_env_step_versions_times_each_version_with_its_own_package(tmp_path):
    out = run_module(
        "env_step_versions", "--before", "HEAD", "--pairs", "1", "--repeats", "1", "--scenario", "paper_example",
        "--json", str(tmp_path / "r.json"),
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    r = json.loads((tmp_path / "r.json").read_text())
    (pair,) = r["pairs"]
    assert r["arrived"] > 0 and pair["ratio"] == pair["after_cpu_s"] / pair["before_cpu_s"] == r["median_ratio"]
    assert "env CPU seconds after / before" in out.stdout


def test_halting_reads_times_every_way_of_counting_on_an_imported_network():
    from benchmarks.sumo_rl_nets import nets_dir

    try:
        nets_dir()
    except FileNotFoundError as exc:
        pytest.skip(str(exc))
    done = run_module("halting_reads", "--network", "grid4x4", "--seconds", "60", "--repeats", "1")
    assert done.returncode == 0, done.stderr
    assert "grid4x4: 192 watched lanes, 60 s" in done.stdout
    for way in ("steps alone", "calls", "subscription", "advance, per_second", "advance, lane_data"):
        assert f"  {way} " in done.stdout
