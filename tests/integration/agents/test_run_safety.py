"""A training run survives what breaks long runs, and loses nothing (issue 21, items 1-5): kills at
many moments, an existing run under ``--out``, SIGTERM/SIGINT, unreadable run files, and env
workers that die or hang. Each broken run, once resumed or recovered, equals an uninterrupted one:
the same progress.csv (every column but wall_s) and the same nets, Adam state and RNG state.

Tiny nets on paper_example (10 control steps per episode), so that many processes stay cheap."""

import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from dataclasses import replace

import pytest
import torch

from sioux_marl.agents import maa2c
from sioux_marl.agents.checkpoints import read_checkpoint
from sioux_marl.agents.maa2c import Args, load_policy, train
from sioux_marl.agents.rundir import kept_rows
from sioux_marl.cli import main
from sioux_marl.envs.vector import VectorEnv
from sioux_marl.errors import (
    AlreadyTrainedWarning,
    ConfigError,
    EnvWorkerError,
    RecoveryWarning,
    RunDirError,
    TrainingStopped,
)

TINY_NETS = dict(signal_hidden=(8, 8, 8, 8), route_hidden=(8, 8, 8, 8), lstm_size=8)
# 10 episodes of 10 control steps, checkpoints at episodes 2, 4, ... 10; one thread, as a resume is
# bit-exact only with the thread count it started with.
TINY = Args(
    scenario="paper_example",
    mode="joint",
    horizon_s=50,
    n_steps=5,
    checkpoint_every=2,
    total_steps=100,
    torch_threads=1,
    progress=False,
    tensorboard=False,
    **TINY_NETS,
)
# Two envs in workers, 3 rounds of 2 episodes, checkpoints at episodes 4 and 6.
TWO = replace(TINY, n_envs=2, total_steps=120, checkpoint_every=4)
CLI = [
    "--scenario",
    "paper_example",
    "--horizon-s",
    "50",
    "--n-steps",
    "5",
    "--checkpoint-every",
    "2",
    "--total-steps",
    "100",
    "--torch-threads",
    "1",
    "--no-tensorboard",
    "--no-progress",
]
# `sioux-marl train` in a process of its own, with TINY's nets as the defaults of a fresh run.
DRIVER = textwrap.dedent("""
    import dataclasses, sys
    from sioux_marl.agents import maa2c
    from sioux_marl.cli import main

    @dataclasses.dataclass
    class TinyArgs(maa2c.Args):
        signal_hidden: tuple = (8, 8, 8, 8)
        route_hidden: tuple = (8, 8, 8, 8)
        lstm_size: int = 8

    if __name__ == "__main__":
        maa2c.Args = TinyArgs
        sys.exit(main(sys.argv[1:]))
""")


def rows(run_dir):
    with open(run_dir / "progress.csv", newline="") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


def assert_same_run(run, whole):
    assert rows(run) == rows(whole)
    a, b = read_checkpoint(run), read_checkpoint(whole)
    assert (a["episode"], a["global_step"]) == (b["episode"], b["global_step"])
    assert all(torch.equal(a["model"][k], b["model"][k]) for k in b["model"])
    sa, sb = a["optimizer"]["state"], b["optimizer"]["state"]
    assert all(torch.equal(sa[i][k], sb[i][k]) for i in sb for k in sb[i])
    assert a["numpy_rng"] == b["numpy_rng"] and torch.equal(a["torch_rng"], b["torch_rng"])


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    return train(replace(TINY, out=str(tmp_path_factory.mktemp("whole") / "run")))


@pytest.fixture(scope="module")
def whole_two(tmp_path_factory):
    return train(replace(TWO, out=str(tmp_path_factory.mktemp("whole_two") / "run")))


@pytest.fixture
def driver(tmp_path):
    path = tmp_path / "driver.py"
    path.write_text(DRIVER)

    def start(*argv, group=False):
        return subprocess.Popen(
            [sys.executable, str(path), "train", *argv],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            start_new_session=group,
        )

    return start


def wait_for(proc, condition, timeout=120.0):
    """Poll ``condition`` every millisecond while ``proc`` runs; True once it holds, False if ``proc`` ended first."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            if condition():
                return True
        except (FileNotFoundError, ValueError):  # a file being replaced
            pass
        if proc.poll() is not None:
            return False
        time.sleep(0.001)
    proc.kill()
    raise AssertionError("timed out")


def data_rows(run):
    return max(0, len((run / "progress.csv").read_text().splitlines()) - 1)


def assert_consistent(run, columns):
    """What a kill left: a log that holds at least the checkpoint's episodes, whole and in order."""
    state = read_checkpoint(run)
    kept_rows(run / "progress.csv", columns, state["episode"], state["global_step"])


def test_sigkill_at_many_moments_then_resume_equals_an_uninterrupted_run(whole, driver, tmp_path):
    run = tmp_path / "run"
    progress, ckpt = run / "progress.csv", run / "checkpoint.pt"
    columns = next(csv.reader(open(whole / "progress.csv")))
    mtime = lambda p: p.stat().st_mtime_ns  # noqa: E731
    # (what to start, when to kill it: given the checkpoint's episode e at its start)
    moments = [
        ((*CLI, "--out", str(run)), lambda e: ckpt.exists()),  # just after the first checkpoint (episode 2)
        (("--resume", str(run)), "rewritten"),  # the resumed log was just rewritten: the window that once emptied it
        (("--resume", str(run)), lambda e: data_rows(run) > e),  # mid-episode, a row past the checkpoint
        (("--resume", str(run)), lambda e: data_rows(run) > e + 1),  # a row just written, its checkpoint not yet (or just)
        (("--resume", str(run)), "checkpoint"),  # just after a new checkpoint replaced the last one
        (
            ("--resume", str(run)),
            lambda e: (run / "checkpoint.pt.tmp").exists() or data_rows(run) > e + 2,
        ),  # mid-write, if caught
    ]
    landed = []
    for argv, when in moments:
        if run.exists():
            ino, before, e = progress.stat().st_ino, mtime(ckpt), read_checkpoint(run)["episode"]
        else:
            e = 0
        if when == "rewritten":
            when = lambda e: progress.stat().st_ino != ino  # noqa: E731
        elif when == "checkpoint":
            when = lambda e: mtime(ckpt) != before  # noqa: E731
        proc = driver(*argv)
        if wait_for(proc, lambda: when(e)):
            proc.send_signal(signal.SIGKILL)
            landed.append((read_checkpoint(run)["episode"] if ckpt.exists() else None, data_rows(run)))
        proc.wait(timeout=60)
        assert_consistent(run, columns)
    # the kills hit a running trainer at distinct points: (checkpoint's episode, rows) just after each
    assert len(landed) == len(moments) and len(set(landed)) >= 4 and max(e for e, _ in landed) < 10, landed
    proc = driver("--resume", str(run))
    out, err = proc.communicate(timeout=180)
    assert proc.returncode == 0, err
    assert_same_run(run, whole)


def test_train_onto_an_existing_run_is_refused_unless_resume_or_overwrite(whole, tmp_path, monkeypatch, capsys):
    run = shutil.copytree(whole, tmp_path / "run")
    (run / "notes.txt").write_text("kept")
    before = (run / "progress.csv").read_bytes()
    with pytest.raises(RunDirError, match="already holds a training run"):
        train(replace(TINY, out=str(run)))
    assert main(["train", *CLI, "--out", str(run)]) == 2
    err = capsys.readouterr().err
    assert f"{run}: already holds a training run (args.json, checkpoint.pt, checkpoint.prev.pt, progress.csv)" in err
    assert f"sioux-marl train --resume {run}" in err and "--overwrite" in err
    assert (run / "progress.csv").read_bytes() == before and read_checkpoint(run)["episode"] == 10
    with pytest.raises(SystemExit) as both:
        main(["train", "--resume", str(run), "--overwrite"])
    assert both.value.code == 2 and "not allowed with argument" in capsys.readouterr().err
    monkeypatch.setattr(maa2c, "Args", lambda **kw: Args(**{**TINY_NETS, **kw}))  # the CLI's fresh run, with tiny nets
    assert main(["train", *CLI, "--total-steps", "20", "--out", str(run), "--overwrite"]) == 0
    assert len(rows(run)) == 2 and read_checkpoint(run)["episode"] == 2 and (run / "notes.txt").read_text() == "kept"
    assert not (run / "checkpoint.prev.pt").exists()  # the old run's went with it
    assert Args.load(run).overwrite is False  # what a resume or a copy of the run's Args gets


@pytest.mark.parametrize(
    "sig, two",
    [
        (signal.SIGTERM, False),  # what a cluster's preemption sends the trainer
        (signal.SIGINT, False),  # Ctrl-C, with SUMO in the trainer's own process
        (signal.SIGINT, True),  # Ctrl-C in a terminal: the whole process group, the env workers too (they ignore it)
    ],
)
def test_a_stop_signal_checkpoints_at_the_rounds_end_and_the_resume_equals_the_whole_run(
    whole, whole_two, driver, tmp_path, sig, two
):
    run = tmp_path / "run"
    argv = [*CLI, "--out", str(run)] + (["--n-envs", "2", "--total-steps", "120", "--checkpoint-every", "4"] if two else [])
    proc = driver(*argv, group=two)
    assert wait_for(proc, lambda: data_rows(run) >= 1)  # a round is under way (two: the second)
    if two:
        os.killpg(proc.pid, sig)
    else:
        proc.send_signal(sig)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    state, name = read_checkpoint(run), signal.Signals(sig).name
    assert out.strip() == (
        f"sioux-marl: stopped by {name} at the end of its round of episodes, checkpoint written at episode "
        f"{state['episode']} ({state['global_step']} control steps); resume with: sioux-marl train --resume {run}"
    )
    assert "Traceback" not in err and f"{name}: stopping at the end of the current round" in err
    assert state["episode"] == len(rows(run)) < (6 if two else 10) and state["episode"] % (2 if two else 1) == 0
    proc = driver("--resume", str(run))
    _, err = proc.communicate(timeout=180)
    assert proc.returncode == 0, err
    assert_same_run(run, whole_two if two else whole)


def test_the_time_limit_stops_with_a_checkpoint_the_run_records_none_and_the_resume_equals_the_whole_run(whole, tmp_path):
    run = tmp_path / "run"
    with pytest.raises(TrainingStopped, match=r"stopped by time_limit_s \(1e-06 s\) at the end of its round") as caught:
        train(replace(TINY, out=str(run), time_limit_s=1e-6))  # at least one round is trained
    assert (caught.value.episode, read_checkpoint(run)["episode"], len(rows(run))) == (1, 1, 1)
    assert Args.load(run).time_limit_s is None and read_checkpoint(run)["args"]["time_limit_s"] is None
    assert main(["train", "--resume", str(run), "--time-limit-s", "1h"]) == 0
    assert_same_run(run, whole)


def test_a_second_stop_signal_stops_at_once_without_a_traceback(driver, tmp_path):
    run = tmp_path / "run"
    proc = driver(*CLI, "--out", str(run))
    assert wait_for(proc, lambda: (run / "progress.csv").exists())  # training starts
    proc.send_signal(signal.SIGTERM)
    time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "Traceback" not in err and not (run / "checkpoint.pt.tmp").exists()
    if (run / "checkpoint.pt").exists():
        said = f"the work since the last checkpoint is lost: resume from it with: sioux-marl train --resume {run}"
    else:  # the signals came before the first checkpoint landed: there is nothing to resume
        said = f"no checkpoint had been written yet, so there is nothing to resume: start anew with --overwrite --out {run}"
    assert f"stopped at once; {said}" in err


def test_a_live_run_is_locked_against_resume_overwrite_export_and_a_second_fresh_run(driver, tmp_path, capsys):
    run = tmp_path / "run"
    proc = driver(*CLI, "--total-steps", "100000", "--out", str(run))  # long enough to be alive throughout
    try:
        assert wait_for(proc, lambda: (run / "checkpoint.pt").exists())
        for argv in (
            ["train", "--resume", str(run), "--no-progress"],
            ["train", *CLI, "--overwrite", "--out", str(run)],
            ["pretrained", "export", str(run), "--name", "x", "--root", str(tmp_path / "root")],
        ):
            assert main(argv) == 2
            assert f"{run}: is in use by process {proc.pid}, which holds its lock run.lock" in capsys.readouterr().err
    finally:
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=120)
    assert proc.returncode == 0 and "checkpoint written" in err + _
    assert_consistent(run, next(csv.reader(open(run / "progress.csv"))))
    assert not (tmp_path / "root").exists()


def test_two_fresh_runs_started_at_once_on_one_directory_one_trains_the_other_is_refused(driver, tmp_path, whole):
    run = tmp_path / "run"
    procs = [driver(*CLI, "--out", str(run)) for _ in range(2)]
    results = [(p.wait(timeout=300), p.stderr.read()) for p in procs]
    assert sorted(code for code, _ in results) == [0, 2]
    refused = next(err for code, err in results if code == 2)
    assert "is in use by process" in refused or "already holds a training run" in refused
    assert_same_run(run, whole)


@pytest.fixture
def copy(whole, tmp_path):
    return shutil.copytree(whole, tmp_path / "run")


def test_an_unreadable_newest_checkpoint_falls_back_to_the_previous_and_the_resume_equals_the_whole_run(copy, whole):
    newest = copy / "checkpoint.pt"
    newest.write_bytes(newest.read_bytes()[:1000])  # truncated
    with pytest.warns(RecoveryWarning, match="using the previous checkpoint"):  # and the evaluation goes on
        assert main(["evaluate", str(copy), "--episodes", "1", "--no-progress", "--out", str(copy.parent / "ev.json")]) == 0
    with pytest.warns(RecoveryWarning, match=rf"{newest}: does not match its checksum in checkpoint.pt.sha256.*episode 8"):
        train(replace(Args.load(copy), resume=str(copy)))
    assert (copy / "checkpoint.bad.pt").is_file()  # set aside: the next saves did not rotate it over the good one
    assert_same_run(copy, whole)


@pytest.mark.parametrize(
    "damage, file, message",
    [
        (lambda run: (run / "checkpoint.pt").write_bytes(b"\x00" * 64), "checkpoint.pt", "does not match its checksum"),
        (lambda run: (run / "checkpoint.pt").write_bytes(b""), "checkpoint.pt", r"is empty \(0 bytes\)"),
        (lambda run: (run / "args.json").write_text('{"mode": "joint",'), "args.json", "is not valid JSON"),
        (lambda run: (run / "progress.csv").write_text("garbage\n1,2,3\n"), "progress.csv", "has the columns"),
    ],
)
def test_corrupt_run_files_are_named_with_what_is_wrong_in_resume_and_evaluate(copy, capsys, damage, file, message):
    (copy / "checkpoint.prev.pt").unlink()  # no fallback
    damage(copy)
    assert main(["train", "--resume", str(copy), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert f"{copy / file}: " in err and message.replace("\\", "") in err.replace("\\", "") and "Traceback" not in err
    if file == "checkpoint.pt":
        assert main(["evaluate", str(copy), "--episodes", "1", "--no-progress"]) == 2
        assert f"{copy / file}: " in capsys.readouterr().err
        with pytest.raises(RunDirError):
            load_policy(copy)


class Faulty(VectorEnv):
    """A VectorEnv that sends ``signal`` to the worker it just started stepping, at the ``at``-th step
    call of the test (counted over every VectorEnv built, so it happens once)."""

    calls, at, signal, victims = 0, None, None, []

    def step_async(self, actions, fingerprints=None, envs=None):
        super().step_async(actions, fingerprints, envs)
        Faulty.calls += 1
        if Faulty.calls == Faulty.at:
            pid = self.worker_pids[(envs or [0])[0]]
            Faulty.victims.append(pid)
            os.kill(pid, Faulty.signal)


@pytest.fixture
def faulty(monkeypatch):
    def plan(at, sig):
        Faulty.calls, Faulty.at, Faulty.signal, Faulty.victims = 0, at, sig, []
        monkeypatch.setattr(maa2c, "VectorEnv", Faulty)

    return plan


@pytest.mark.parametrize(
    "sig, at, since",
    [
        (signal.SIGKILL, 45, "its last checkpoint, at episode 4"),  # round 3 (2 step calls per control step, 20 per round)
        (signal.SIGSTOP, 25, "the start (no checkpoint yet)"),  # round 2: before the first checkpoint
    ],
)
def test_a_dead_or_hung_worker_restarts_from_the_checkpoint_and_the_run_equals_the_whole_one(
    whole_two, tmp_path, faulty, sig, at, since
):
    faulty(at, sig)
    with pytest.warns(RecoveryWarning) as caught:
        run = train(replace(TWO, out=str(tmp_path / "run"), step_timeout_s=5.0))
    messages = [str(w.message) for w in caught if issubclass(w.category, RecoveryWarning)]
    what = (
        "died with exit code -9"
        if sig == signal.SIGKILL
        else "sent nothing for 5 s (step_timeout_s), so it was taken as hung and killed"
    )
    assert what in messages[0] and f"restart 1 of at most 3 (worker_retries): training goes on from {since}" in messages[0]
    assert_same_run(run, whole_two)
    victim = Faulty.victims[0]
    with pytest.raises(ProcessLookupError):  # the hung one was killed and reaped, not left stopped
        os.kill(victim, 0)


def test_a_dead_worker_beyond_the_retries_is_a_typed_error(tmp_path, faulty):
    faulty(3, signal.SIGKILL)
    with pytest.raises(EnvWorkerError, match=r"vector env worker \d died") as caught:
        train(replace(TWO, out=str(tmp_path / "run"), worker_retries=0))
    assert isinstance(caught.value, RuntimeError) and "gave up after 0 restart(s)" in caught.value.__notes__[-1]


def test_a_stopped_worker_is_taken_as_hung_after_the_step_timeout_and_killed():
    from functools import partial

    import sioux_marl

    v = VectorEnv(partial(sioux_marl.parallel_env, "paper_example", mode="joint", horizon_s=50), n_envs=2, step_timeout_s=2.0)
    try:
        v.reset([0, 1])
        victim = v.worker_pids[0]
        os.kill(victim, signal.SIGSTOP)  # as a wedged SUMO: alive, silent
        start = time.monotonic()
        with pytest.raises(
            EnvWorkerError, match=r"worker 0 sent nothing for 2 s \(step_timeout_s\), so it was taken as hung"
        ) as caught:
            v.step([{a: 0 for a in v.possible_agents}] * 2)
        assert 2.0 <= time.monotonic() - start < 10 and caught.value.pid == victim and isinstance(caught.value, RuntimeError)
        with pytest.raises(RuntimeError, match="closed"):
            v.episode_metrics()
    finally:
        v.close()
    assert not any(p.is_alive() for p in v._procs)
    with pytest.raises(ProcessLookupError):
        os.kill(victim, 0)
    for bad in (0, -1.0, float("inf"), "5", True):
        with pytest.raises(ConfigError, match="step_timeout_s"):
            VectorEnv(partial(sioux_marl.parallel_env, "paper_example"), n_envs=2, step_timeout_s=bad)


@pytest.mark.parametrize(
    "argv, timeout, retries",
    [
        ([], 300.0, 3),
        (["--step-timeout-s", "none"], None, 3),
        (["--step-timeout-s", "2.5", "--worker-retries", "0"], 2.5, 0),
        (["--step-timeout-s", "2m"], 120.0, 3),
    ],
)
def test_cli_step_timeout_and_retries_reach_the_args(monkeypatch, argv, timeout, retries):
    seen = []
    monkeypatch.setattr(maa2c, "train", lambda args: seen.append(args) or args.out)
    assert main(["train", *argv, "--no-progress"]) == 0
    assert (seen[0].step_timeout_s, seen[0].worker_retries, seen[0].overwrite) == (timeout, retries, False)


@pytest.mark.parametrize(
    "value, message",
    [
        ("0", "'0' is invalid; allowed: a finite duration > 0: seconds, or a number with s, m or h, or none"),
        ("soon", "'soon' is not a duration"),
    ],
)
def test_cli_bad_step_timeout_is_a_clear_error(capsys, value, message):
    with pytest.raises(SystemExit) as caught:
        main(["train", "--step-timeout-s", value])
    assert caught.value.code == 2 and message in capsys.readouterr().err


def test_evaluate_refuses_a_checkpoint_that_is_not_its_runs_and_writes_nothing(copy, capsys):
    record = json.loads((copy / "args.json").read_text())
    (copy / "args.json").write_text(json.dumps({**record, "mode": "signal"}))  # a joint checkpoint in a signal run
    (copy / "checkpoint.prev.pt").unlink()
    assert main(["evaluate", str(copy), "--episodes", "1", "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert f"{copy / 'checkpoint.pt'}: is not this run's checkpoint: it records mode 'joint' where args.json says 'signal'" in err
    assert not (copy / "evaluation.json").exists()


def test_a_resume_past_its_target_says_there_is_nothing_to_train(copy):
    before = (copy / "progress.csv").read_bytes()
    with pytest.warns(AlreadyTrainedWarning, match=r"is at 100 control steps, already at total_steps = 50 or past it"):
        train(replace(Args.load(copy), resume=str(copy), total_steps=50))
    assert (copy / "progress.csv").read_bytes() == before


def test_a_run_from_before_checksums_resumes_bit_exact(tmp_path, whole):
    run = train(replace(TINY, total_steps=40, out=str(tmp_path / "run")))
    for name in ("checkpoint.pt", "checkpoint.prev.pt"):  # as 0.3.2 left them: no format field, no sum files
        state = torch.load(run / name, weights_only=True)
        del state["format"]
        torch.save(state, run / name)
        (run / f"{name}.sha256").unlink()
    train(replace(Args.load(run), resume=str(run), total_steps=TINY.total_steps))
    assert_same_run(run, whole)
    assert (run / "checkpoint.pt.sha256").is_file()  # its new checkpoints have their sums


def test_a_full_disk_mid_run_is_a_typed_error_and_the_resume_after_it_equals_the_whole_run(tmp_path, whole, monkeypatch):
    import errno

    from sioux_marl.agents import checkpoints
    from sioux_marl.errors import CheckpointWriteError

    real_save, saves = torch.save, []

    def full_at_the_third(state, path):
        saves.append(path)
        if len(saves) == 3:  # the checkpoint of episode 6: half written, then no space
            path.write_bytes(b"PK\x03\x04")
            raise OSError(errno.ENOSPC, "No space left on device")
        real_save(state, path)

    monkeypatch.setattr(checkpoints.torch, "save", full_at_the_third)
    run = tmp_path / "run"
    with pytest.raises(CheckpointWriteError, match="no space left on the device") as info:
        train(replace(TINY, out=str(run)))
    assert info.value.kept and not (run / "checkpoint.pt.tmp").exists() and read_checkpoint(run)["episode"] == 4
    monkeypatch.undo()  # space freed
    train(replace(Args.load(run), resume=str(run)))
    assert_same_run(run, whole)
