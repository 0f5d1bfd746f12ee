"""The benchmark scripts run and report consistent figures (on the small worked-example scenario)."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
import torch

import sioux_marl
from sioux_marl.agents import maa2c

ROOT = Path(__file__).resolve().parents[2]


def run_script(name, *args):
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / name), "--scenario", "paper_example", *args],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_env_step_benchmark_reports_the_ratio(tmp_path):
    stdout = run_script("env_step.py", "--repeats", "2", "--json", str(tmp_path / "r.json"))
    r = json.loads((tmp_path / "r.json").read_text())
    assert r["steps"] == 720 and r["arrived"] > 0
    assert r["ratio"] == r["env_s"] / r["raw_s"] and len(r["pair_ratios"]) == 2
    assert r["env_s"] > 0 and r["raw_s"] > 0 and r["bare_sumo_s"] > 0
    assert "target <= 1.15" in stdout


def test_train_throughput_benchmark_splits_the_wall_time(tmp_path):
    run_script("train_throughput.py", "--batches", "1", "--n-envs", "1", "--json", str(tmp_path / "t.json"))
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
        "train_throughput.py",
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
        "train_throughput.py",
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
    run_script("train_throughput.py", "--mode", mode, "--batches", "1", "--n-envs", "1", "--json", str(tmp_path / "t.json"))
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
    run_script(
        "train_throughput.py", "--batches", "1", "--n-envs", "1", "--from-run", str(run), "--json", str(tmp_path / "t.json")
    )
    (r,) = json.loads((tmp_path / "t.json").read_text())
    assert r["mode"] == "signal" and r["from_run"] == str(run) and r["arrived"] == r["raw_arrived"]
    out = subprocess.run(
        [
            sys.executable,
            str(ROOT / "benchmarks" / "train_throughput.py"),
            "--scenario",
            "paper_example",
            "--mode",
            "joint",
            "--from-run",
            str(run),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert (
        out.returncode != 0 and "--from-run" in out.stderr and "is a signal run" in out.stderr and "--mode signal" in out.stderr
    )


def test_acting_floor_benchmark_relates_the_weight_read_to_sumo(tmp_path):
    throughput = [
        {"n_envs": 2, "control_steps": 288, "raw_sumo_s": 1.44, "pipeline": True, "from_run": None, "act_s": 0.576},
        {"n_envs": 2, "control_steps": 288, "raw_sumo_s": 1.44, "pipeline": False, "from_run": None, "act_s": 0.432},
    ]
    (tmp_path / "t.json").write_text(json.dumps(throughput))
    stdout = run_script(
        "acting_floor.py",
        "--repeats",
        "3",
        "--n-envs",
        "1",
        "2",
        "--evict-mb",
        "8",
        "--throughput-json",
        str(tmp_path / "t.json"),
        "--json",
        str(tmp_path / "f.json"),
    )
    r = json.loads((tmp_path / "f.json").read_text())
    env = sioux_marl.parallel_env("paper_example")
    model = maa2c.build_model(
        maa2c.Args(scenario="paper_example"), env.possible_agents, env.observation_layout, env.action_spaces
    )
    assert r["policy_bytes"] == 4 * sum(p.numel() for p in model.policy.parameters())
    assert r["evict_mb"] == 8 and r["read_ms"] > 0 and r["cold_read_ms"] > 0
    assert (
        set(r["act_ms"]) == set(r["cold_act_ms"]) == {"1", "2"}
        and min(r["act_ms"].values()) > 0
        and min(r["cold_act_ms"].values()) > 0
    )
    assert r["cold_read_gb_s"] == r["policy_bytes"] / r["cold_read_ms"] / 1e6
    pipelined, lockstep = r["against_sumo"]
    sumo_ms = pipelined["sumo_ms_per_step"]
    assert sumo_ms == lockstep["sumo_ms_per_step"] == pytest.approx(10.0)  # 1.44 s over 144 steps of both envs
    assert pipelined["floor_over_sumo"] == 2 * r["read_ms"] / sumo_ms and lockstep["floor_over_sumo"] == r["read_ms"] / sumo_ms
    assert pipelined["cold_floor_over_sumo"] == 2 * r["cold_read_ms"] / sumo_ms
    assert lockstep["cold_floor_over_sumo"] == r["cold_read_ms"] / sumo_ms
    # 144 control steps of each env: 288 acting calls pipelined, 144 in lockstep
    assert pipelined["training_act_ms"] == pytest.approx(2.0) and lockstep["training_act_ms"] == pytest.approx(3.0)
    assert "floor / SUMO" in stdout and "cold" in stdout


def test_acting_floor_benchmark_rejects_an_empty_eviction_buffer():
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "acting_floor.py"), "--evict-mb", "0"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 2 and "--evict-mb must be at least 1 (MB), got 0" in out.stderr


def test_parallel_sumo_benchmark_relates_concurrent_runs_to_one_alone(tmp_path):
    stdout = run_script("parallel_sumo.py", "--procs", "2", "1", "--repeats", "1", "--json", str(tmp_path / "p.json"))
    r = json.loads((tmp_path / "p.json").read_text())
    one, two = r["rounds"]
    assert (one["procs"], two["procs"]) == (1, 2) and r["steps"] == 720 and r["alone_s"] == one["run_s"] > 0
    assert one["arrived"] == two["arrived"] > 0  # the same episode in every process
    assert two["speedup"] == 2 * one["run_s"] / two["wall_s"] and two["slowdown"] == two["run_s"] / one["run_s"]
    assert two["wall_s"] >= two["run_s"] > 0 and "2 at once" in stdout


def test_parallel_sumo_benchmark_rejects_zero_processes():
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "parallel_sumo.py"), "--procs", "0", "1"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2 and "--procs" in out.stderr and "[0, 1]" in out.stderr


def test_nets_speed_benchmark_times_acting_and_updates_and_relates_them_to_sumo(tmp_path):
    throughput = [
        {"n_envs": 2, "control_steps": 288, "raw_sumo_s": 1.44, "pipeline": True, "from_run": None},
        {"n_envs": 4, "control_steps": 576, "raw_sumo_s": 2.0, "pipeline": True, "from_run": "run"},
    ]
    (tmp_path / "t.json").write_text(json.dumps(throughput))
    stdout = run_script(
        "nets_speed.py",
        "--n-envs",
        "1",
        "2",
        "--n-steps",
        "4",
        "--batches",
        "2",
        "--precision",
        "float32",
        "--throughput-json",
        str(tmp_path / "t.json"),
        "--json",
        str(tmp_path / "n.json"),
    )
    one, two = json.loads((tmp_path / "n.json").read_text())
    assert (one["n_envs"], one["pipeline"], two["n_envs"], two["pipeline"]) == (1, False, 2, True)
    for r in (one, two):
        assert r["device"] == "cpu" and r["n_steps"] == 4 and r["act_ms_per_step"] > 0 and r["update_ms_per_step"] > 0
        assert r["rest_ms_per_step"] > 0
        assert r["nets_ms_per_step"] == pytest.approx(r["act_ms_per_step"] + r["update_ms_per_step"] + r["rest_ms_per_step"])
    for r in (one, two):  # raw SUMO per env step: 1.44 s over 288 env steps, 2.0 s over 576
        assert [row["sumo_ms_per_env_step"] for row in r["against_sumo"]] == pytest.approx([5.0, 2.0 / 576 * 1e3])
        assert [row["nets_over_sumo"] for row in r["against_sumo"]] == pytest.approx(
            [r["nets_ms_per_step"] / r["n_envs"] / 5.0, r["nets_ms_per_step"] / r["n_envs"] / (2.0 / 576 * 1e3)]
        )
    assert "nets / SUMO" in stdout and "target <= 0.15" in stdout


@pytest.mark.skipif(torch.cuda.is_available(), reason="checks the message of a machine without a CUDA GPU")
def test_nets_speed_benchmark_without_a_gpu_says_why():
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "nets_speed.py"), "--scenario", "paper_example", "--device", "cuda"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 1 and "torch sees no CUDA GPU here" in out.stderr
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "nets_speed.py"), "--batches", "0"], capture_output=True, text=True, timeout=60
    )
    assert out.returncode == 2 and "must be at least 1" in out.stderr
