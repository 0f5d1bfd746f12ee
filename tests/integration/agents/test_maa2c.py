"""MAA2C end to end on the tiny paper_example scenario: it learns, checkpoints, resumes exactly, and
its CLI reports bad input clearly."""

import csv
import json
import sys
from dataclasses import replace
from functools import partial

import pytest
import torch

import sioux_marl
from sioux_marl.agents.checkpoints import read_checkpoint
from sioux_marl.agents.maa2c import Args, load_policy, train, train_seed
from sioux_marl.benchmark import eval_seeds, evaluate, summarise
from sioux_marl.benchmark.policy import RandomPolicy
from sioux_marl.cli import main
from sioux_marl.errors import ConfigError, RunDirError

# Signal control of the 6-signal grid over 10 minutes: random phases waste every other step on a
# transition, so the learned policy's gain is large; lr 3e-3 (not 2.5e-4) makes it show in 10 episodes.
LEARN = Args(
    scenario="paper_example",
    mode="signal",
    horizon_s=600,
    total_steps=10 * 120,
    n_steps=20,
    lr_policy=3e-3,
    lr_value=3e-3,
    seed=0,
    checkpoint_every=5,
    progress=False,
    tensorboard=False,
)
SHORT = Args(
    scenario="paper_example", mode="joint", horizon_s=100, n_steps=8, checkpoint_every=2, progress=False, tensorboard=False
)


def rows(run_dir):
    with open(run_dir / "progress.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def learned(tmp_path_factory):
    return train(replace(LEARN, out=str(tmp_path_factory.mktemp("learn") / "run")))


def test_training_beats_random_on_held_out_seeds(learned):
    make_env = partial(sioux_marl.parallel_env, "paper_example", mode="signal", horizon_s=600)
    seeds = eval_seeds(3)
    random = summarise(evaluate(RandomPolicy(), make_env, seeds))
    sampled = summarise(evaluate(load_policy(learned, greedy=False), make_env, seeds))
    # Eq. 17 total reward (minus the waiting time here): random about -27 000, learned about -4 000
    assert sampled["total_reward"]["mean"] > 0.5 * random["total_reward"]["mean"]
    assert sampled["arrived"]["mean"] > random["arrived"]["mean"] + 5
    log = rows(learned)
    assert [int(r["episode"]) for r in log] == list(range(10))
    first, last = (sum(float(r["total_reward"]) for r in part) / 3 for part in (log[:3], log[-3:]))
    assert last > 0.5 * first  # the training curve (Fig. 8) rises


def test_run_directory_contents(learned):
    assert json.loads((learned / "args.json").read_text())["mode"] == "signal"
    header = rows(learned)[0].keys()
    assert {
        "episode",
        "global_step",
        "total_reward",
        "reward/signal_1",
        "arrived",
        "average_delay_s",
        "average_speed_m_s",
        "average_queue_veh",
        "wall_s",
    } <= set(header)
    r = rows(learned)[0]
    assert float(r["total_reward"]) == pytest.approx(sum(float(r[f"reward/signal_{j}"]) for j in range(1, 7)), abs=1e-6)
    state = read_checkpoint(learned)
    assert state["episode"] == 10 and state["global_step"] == 1200 and not (learned / "checkpoint.pt.tmp").exists()


def test_checkpoint_round_trip_gives_the_same_outputs(learned):
    state = read_checkpoint(learned)
    a, b = load_policy(learned, greedy=False), load_policy(learned, greedy=False)
    assert all(torch.equal(state["model"][k], v) for k, v in a.model.state_dict().items())
    make_env = partial(sioux_marl.parallel_env, "paper_example", mode="signal", horizon_s=100)
    assert evaluate(a, make_env, [7]) == evaluate(b, make_env, [7])


@pytest.mark.parametrize("n_envs", [1, 2])  # 2: pipelined workers
def test_resume_equals_an_uninterrupted_run(tmp_path, n_envs):
    whole = train(replace(SHORT, n_envs=n_envs, total_steps=4 * 20, out=str(tmp_path / "whole")))
    part = train(replace(SHORT, n_envs=n_envs, total_steps=2 * 20, out=str(tmp_path / "part")))
    # Pinning the workers is scheduling only: a resume may change it and still equal the whole run.
    resumed = train(replace(Args.load(part), resume=str(part), total_steps=4 * 20, pin_cpus=True))
    assert resumed == part and Args.load(part).pin_cpus is False
    a, b = read_checkpoint(whole), read_checkpoint(part)
    assert a["episode"] == b["episode"] == 4 and a["global_step"] == b["global_step"] == 80
    assert all(torch.equal(a["model"][k], b["model"][k]) for k in a["model"])
    sa, sb = a["optimizer"]["state"], b["optimizer"]["state"]
    assert all(torch.equal(sa[i][k], sb[i][k]) for i in sa for k in sa[i])
    assert a["numpy_rng"] == b["numpy_rng"]
    whole_log, part_log = ([{k: v for k, v in r.items() if k != "wall_s"} for r in rows(run)] for run in (whole, part))
    assert whole_log == part_log and len(whole_log) == 4


def test_resume_rejects_changed_run_settings_and_missing_checkpoints(tmp_path):
    run = train(replace(SHORT, total_steps=20, out=str(tmp_path / "run")))
    with pytest.raises(
        RunDirError, match=r"checkpoint.pt: was trained with other settings .*lr_policy = 0.00025 \(asked: 0.001\)"
    ):
        train(replace(Args.load(run), resume=str(run), total_steps=40, lr_policy=1e-3))
    with pytest.raises(ConfigError, match="checkpoint.pt"):
        train(replace(SHORT, resume=str(tmp_path / "nowhere")))


def test_two_envs_in_workers_run_distinct_training_seeds(tmp_path):
    run = train(replace(SHORT, mode="routing", horizon_s=50, n_envs=2, total_steps=2 * 2 * 10, out=str(tmp_path / "two")))
    log = rows(run)
    assert [int(r["episode"]) for r in log] == [0, 1, 2, 3] and [int(r["global_step"]) for r in log] == [20, 20, 40, 40]
    seeds = {train_seed(s, e) for s in range(3) for e in range(10_000)}
    assert len(seeds) == 30_000 and max(seeds) < eval_seeds(1)[0] and train_seed(999, 9_999) < eval_seeds(1)[0]


@pytest.mark.parametrize("n_envs", [2, 3])
def test_pipelined_rollout_drives_the_traffic_of_the_lockstep_one(tmp_path, n_envs):
    """Acting for one half of the envs while the other half steps changes no draw: the same actions,
    so the same traffic; the nets' numbers differ only by the rounding of smaller batched forwards."""
    runs = {
        p: rows(train(replace(SHORT, n_envs=n_envs, total_steps=2 * n_envs * 20, pipeline=p, out=str(tmp_path / str(p)))))
        for p in (True, False)
    }
    traffic = ("episode", "global_step", "total_reward", "arrived", "departed", "average_delay_s", "teleports")
    assert len(runs[True]) == 2 * n_envs
    for piped, lockstep in zip(runs[True], runs[False]):
        assert {k: piped[k] for k in traffic} == {k: lockstep[k] for k in traffic}
        for k in ("policy_loss", "value_loss", "entropy"):
            assert float(piped[k]) == pytest.approx(float(lockstep[k]), rel=1e-4, abs=1e-6)


def test_cli_schedule_flags_are_recorded_in_the_run(tmp_path):
    out = tmp_path / "lockstep"
    assert (
        main(
            [
                "train",
                "--scenario",
                "paper_example",
                "--horizon-s",
                "50",
                "--total-steps",
                "20",
                "--n-envs",
                "2",
                "--no-pipeline",
                "--pin-cpus",
                "--pooled-update",
                "--env",
                "reward_norm_by=source",
                "--env",
                "compliance=0.5",
                "--no-progress",
                "--no-tensorboard",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    args = Args.load(out)
    assert args.pipeline is False and args.pin_cpus is True and args.update_per_env is False and len(rows(out)) == 2
    assert args.env == {"reward_norm_by": "source", "compliance": 0.5}


@pytest.mark.parametrize("per_env", [True, False])
def test_updates_per_env_batch_keep_the_papers_count_at_any_n_envs(tmp_path, monkeypatch, per_env):
    """60 control steps in batches of 20, 3 envs: 3 batches each, so 9 updates per env batch (as 3 runs
    of one env would make), or 3 over the envs pooled."""
    from sioux_marl.agents import maa2c

    calls = []
    real = maa2c.update
    monkeypatch.setattr(maa2c, "update", lambda *a, **k: calls.append(a[3].actions.shape[2]) or real(*a, **k))
    train(
        replace(
            SHORT,
            mode="routing",
            horizon_s=300,
            n_steps=20,
            n_envs=3,
            total_steps=3 * 60,
            update_per_env=per_env,
            out=str(tmp_path / "run"),
        )
    )
    assert calls == ([1] * 9 if per_env else [3] * 3)


def test_tensorboard_logs_when_installed(tmp_path):
    pytest.importorskip("tensorboard")
    run = train(replace(SHORT, total_steps=20, tensorboard=True, out=str(tmp_path / "tb")))
    assert any((run / "tb").iterdir())


def test_tensorboard_asked_for_but_missing_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "torch.utils.tensorboard", None)  # as if not installed
    with pytest.raises(ConfigError, match=r"pip install sioux-marl\[tensorboard\]"):
        train(replace(SHORT, total_steps=20, tensorboard=True, out=str(tmp_path / "asked")))
    train(replace(SHORT, total_steps=20, tensorboard=None, out=str(tmp_path / "auto")))  # auto: goes on without it


@pytest.mark.parametrize(
    "argv, message",
    [
        (["train", "--mode", "bogus"], "invalid choice: 'bogus'"),
        (["train", "--total-steps", "-5"], "-5 is invalid; allowed: an integer >= 1"),
        (["train", "--n-envs", "zero"], "'zero' is not an integer"),
        (["evaluate", "{tmp}/missing"], "missing: does not exist; name a training run directory"),
        (["train", "--resume", "{tmp}/missing"], "a training run directory holding args.json"),
        (["train", "--precision", "float16"], "invalid choice: 'float16'"),
        (["train", "--torch-threads", "-1"], "-1 is invalid; allowed: an integer >= 0"),
        (["train", "--device", "tpu"], "'device' = 'tpu' is invalid; allowed: 'cpu', 'cuda' or 'cuda:N'"),
    ],
)
def test_cli_bad_input_is_a_clear_error_with_status_2(argv, message, tmp_path, capsys):
    argv = [a.format(tmp=tmp_path) for a in argv]
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own errors
        code = exc.code
    assert code == 2 and message in capsys.readouterr().err


def test_cli_train_resume_and_evaluate_write_reports(tmp_path, capsys):
    out = tmp_path / "cli"
    base = ["train", "--scenario", "paper_example", "--horizon-s", "50", "--n-steps", "5", "--no-progress", "--no-tensorboard"]
    assert main([*base, "--total-steps", "10", "--out", str(out)]) == 0
    assert main(["train", "--resume", str(out), "--total-steps", "20", "--no-progress"]) == 0
    assert read_checkpoint(out)["episode"] == 2 and len(rows(out)) == 2
    assert main(["evaluate", str(out), "--episodes", "2", "--sampled", "--out", str(tmp_path / "ev.json"), "--no-progress"]) == 0
    printed = capsys.readouterr().out
    assert "arrived (veh)" in printed and "time loss (s)" in printed and "| maa2c joint |" in printed
    report = json.loads((tmp_path / "ev.json").read_text())
    assert report["summary"]["arrived"]["n"] == 2 and len(report["episodes"]) == 2
    assert report["episodes"][0]["seed"] == eval_seeds(1)[0]
    assert (report["trained_steps"], report["train_seed"]) == (20, 0)
    assert report["trained_wall_s"] == read_checkpoint(out)["wall_s"] == pytest.approx(float(rows(out)[-1]["wall_s"]), abs=1e-3)
    assert "| maa2c joint |" in (tmp_path / "ev.md").read_text()


def test_bfloat16_training_runs_and_args_reject_unknown_precisions(tmp_path):
    out = train(replace(SHORT, total_steps=20, precision="bfloat16", torch_threads=1, out=str(tmp_path / "bf16")))
    assert Args.load(out).precision == "bfloat16" and (out / "checkpoint.pt").is_file()
    with pytest.raises(ConfigError, match="precision"):
        Args(precision="float16")
    with pytest.raises(ConfigError, match="torch_threads"):
        Args(torch_threads=-1)
    assert Args(torch_threads=3).threads == 3 and Args().threads >= 1


@pytest.mark.skipif(torch.cuda.is_available(), reason="checks the message of a machine without a CUDA GPU")
def test_cli_train_on_a_gpu_torch_cannot_see_is_a_clear_error_before_anything_starts(tmp_path, capsys):
    out = tmp_path / "gpu"
    assert main(["train", "--scenario", "paper_example", "--device", "cuda", "--no-progress", "--out", str(out)]) == 2
    assert "torch sees no CUDA GPU here" in capsys.readouterr().err and not out.exists()


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA GPU and a CUDA build of torch")
def test_nets_on_a_gpu_train_the_run_of_the_cpu_and_evaluate_on_the_cpu(tmp_path):
    """The same initial weights and draws on either device: the same actions, so the same traffic;
    the nets' numbers differ by the GPU's rounding only. The GPU run's checkpoint acts on the CPU."""
    runs = {
        d: rows(train(replace(SHORT, n_envs=2, total_steps=2 * 2 * 20, device=d, out=str(tmp_path / d)))) for d in ("cpu", "cuda")
    }
    traffic = ("episode", "global_step", "total_reward", "arrived", "departed", "average_delay_s", "teleports")
    for cpu, gpu in zip(runs["cpu"], runs["cuda"], strict=True):
        assert {k: cpu[k] for k in traffic} == {k: gpu[k] for k in traffic}
        for k in ("policy_loss", "value_loss", "entropy"):
            assert float(gpu[k]) == pytest.approx(float(cpu[k]), rel=1e-3, abs=1e-5)
    policy = load_policy(tmp_path / "cuda", greedy=False)
    assert next(policy.model.parameters()).device.type == "cpu"
    make_env = partial(sioux_marl.parallel_env, "paper_example", mode="joint", horizon_s=100)
    assert len(evaluate(policy, make_env, [7])) == 1
