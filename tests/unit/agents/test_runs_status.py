"""``sioux-marl runs`` on hand-made run directories (no SUMO): the state of each run (training,
stopped, finished, not resumable), the checkpoint a resume would use, the pace and time left from
``progress.csv``, and the command each run needs next."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from sioux_marl.agents import runs_status
from sioux_marl.agents.checkpoints import save_checkpoint
from sioux_marl.agents.maa2c_args import Args
from sioux_marl.agents.rundir import write_run_record
from sioux_marl.agents.runlock import RunLock
from sioux_marl.agents.runs_status import find_runs, holder_pid, run_status, status_lines
from sioux_marl.cli import main
from sioux_marl.errors import RunDirError


def make_run(path, episodes, checkpoints=(), total_steps=1000, seconds=(5.0,), steps_per_episode=100, half_row=False):
    """A run of ``episodes`` logged episodes; episode i took ``seconds[i % len(seconds)]`` and
    arrived 10 * i vehicles; a checkpoint (of a tiny model) at each episode of ``checkpoints``."""
    path.mkdir(parents=True)
    args = Args(scenario="paper_example", seed=3, total_steps=total_steps, progress=False, tensorboard=False)
    write_run_record(path, args)
    lines, wall = ["episode,global_step,arrived,wall_s"], 0.0
    for i in range(episodes):
        wall += seconds[i % len(seconds)]
        lines.append(f"{i},{(i + 1) * steps_per_episode},{10 * i},{wall}")
    if half_row:
        lines.append(f"{episodes},{(episodes + 1) * steps_per_episode},")
    (path / "progress.csv").write_text("\n".join(lines) + "\n")
    model = torch.nn.Linear(2, 2)
    optimizer = torch.optim.Adam(model.parameters())
    for episode in checkpoints:
        save_checkpoint(path, args, model, optimizer, np.random.default_rng(0), episode, episode * steps_per_episode, 1.0)
    return path


def test_a_stopped_run_reports_its_checkpoint_pace_time_left_and_the_resume_command(tmp_path):
    run = make_run(tmp_path / "joint_s3", episodes=6, checkpoints=(2, 4), seconds=(4.0, 8.0))
    status = run_status(run, window=4)
    assert status["state"] == "stopped" and status["holder_pid"] is None
    assert (status["mode"], status["seed"], status["global_step"], status["episodes_logged"]) == ("joint", 3, 600, 6)
    assert status["checkpoint_episode"] == 4 and status["checkpoint"] == "checkpoint.pt at episode 4"
    # the last 4 episodes (1 to 5 are 8, 4, 8, 4 s after episode 1's end): 24 s for 400 control steps
    assert status["s_per_episode"] == pytest.approx(6.0) and status["steps_per_s"] == pytest.approx(400 / 24)
    assert status["left_s"] == pytest.approx(400 / (400 / 24))
    assert status["arrived_recent"] == pytest.approx((20 + 30 + 40 + 50) / 4)
    lines = status_lines([status], window=4)
    assert "arrived (last 4)" in lines[0]
    assert "stopped" in lines[1] and "600/1,000 (60 %)" in lines[1]
    assert lines[-1] == f"resume: sioux-marl train --resume {run}"


def test_a_run_whose_lock_is_held_is_training_under_that_pid(tmp_path):
    run = make_run(tmp_path / "r", episodes=3, checkpoints=(2,))
    with RunLock(run):
        assert holder_pid(run) == os.getpid()
        status = run_status(run)
        assert status["state"] == "training" and f"training, pid {os.getpid()}" in status_lines([status])[1]
        assert not any(line.startswith("resume:") for line in status_lines([status]))
    assert holder_pid(run) is None and run_status(run)["state"] == "stopped"


def test_without_proc_locks_the_pid_in_the_lock_file_counts_only_while_that_process_lives(tmp_path):
    lock = tmp_path / "run.lock"
    lock.write_text(f"{os.getpid()}\n")
    assert runs_status._live_pid(lock) == os.getpid()
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()
    lock.write_text(f"{gone.pid}\n")
    assert runs_status._live_pid(lock) is None
    lock.write_text("")  # a holder between truncating and writing, or a clean release
    assert runs_status._live_pid(lock) is None


def test_a_finished_run_without_checkpoints_lists_its_evaluations_or_says_to_evaluate(tmp_path):
    done = make_run(tmp_path / "done", episodes=10, total_steps=1000)
    (done / "eval_sampled.json").write_text("{}")
    todo = make_run(tmp_path / "todo", episodes=10, total_steps=1000)
    statuses = [run_status(done), run_status(todo)]
    assert [s["state"] for s in statuses] == ["finished", "finished"]
    assert statuses[0]["evaluations"] == ["eval_sampled.json"] and "left_s" not in statuses[0]
    lines = status_lines(statuses)
    assert lines[-1] == f"evaluate: sioux-marl evaluate {todo} --episodes 10"
    assert not any(str(done) in line and "evaluate:" in line for line in lines)


def test_a_bad_newest_checkpoint_reports_the_previous_one_and_two_bad_ones_are_not_resumable(tmp_path):
    run = make_run(tmp_path / "r", episodes=5, checkpoints=(2, 4))
    newest = run / "checkpoint.pt"
    newest.write_bytes(newest.read_bytes()[:100])
    status = run_status(run)
    assert status["checkpoint_episode"] == 2 and status["state"] == "stopped"
    assert f"{run}: checkpoint: the newest is unusable, checkpoint.prev.pt at episode 2" in status_lines([status])
    previous = run / "checkpoint.prev.pt"
    previous.write_bytes(previous.read_bytes()[:100])
    status = run_status(run)
    assert status["checkpoint_episode"] is None and status["state"] == "not resumable"
    assert "does not match its checksum" in status["checkpoint"]
    assert not any(line.startswith("resume:") for line in status_lines([status]))


def test_a_half_written_last_row_and_a_run_without_episodes(tmp_path):
    status = run_status(make_run(tmp_path / "a", episodes=3, checkpoints=(2,), half_row=True))
    assert status["episodes_logged"] == 3 and status["global_step"] == 300
    empty = run_status(make_run(tmp_path / "b", episodes=0))
    assert empty["state"] == "not resumable" and "s_per_episode" not in empty and "arrived_recent" not in empty
    assert status_lines([empty])[1].split()[-3:] == ["-", "-", "-"]


def test_find_runs_takes_runs_and_folders_of_runs_and_names_what_holds_none(tmp_path):
    second, first = make_run(tmp_path / "runs" / "b", episodes=1), make_run(tmp_path / "runs" / "a", episodes=1)
    (tmp_path / "runs" / "notes").mkdir()
    assert find_runs([tmp_path / "runs"]) == [first, second] and find_runs([second]) == [second]
    with pytest.raises(RunDirError, match="holds no training run"):
        find_runs([tmp_path / "runs" / "notes"])
    with pytest.raises(RunDirError, match="does not exist"):
        find_runs([tmp_path / "nowhere"])


def test_the_cli_reports_every_usable_run_and_names_the_unusable_one(tmp_path, capsys):
    make_run(tmp_path / "runs" / "good", episodes=4, checkpoints=(2,))
    (tmp_path / "runs" / "broken").mkdir()
    (tmp_path / "runs" / "broken" / "args.json").write_text("{not json")
    assert main(["runs", str(tmp_path / "runs"), "--json"]) == 1
    out, err = capsys.readouterr()
    assert [s["run"] for s in json.loads(out)] == [str(tmp_path / "runs" / "good")]
    assert f"{tmp_path / 'runs' / 'broken'}: unusable:" in err
    assert main(["runs", str(tmp_path / "runs" / "good"), "--window", "2"]) == 0
    assert "arrived (last 2)" in capsys.readouterr().out
    assert main(["runs", str(tmp_path / "nowhere")]) == 2


def test_a_checkpoint_being_replaced_under_a_run_in_training_is_read_again(tmp_path, monkeypatch):
    run = make_run(tmp_path / "r", episodes=5, checkpoints=(2, 4))
    reads = []

    def racing(run_dir):  # the first read lands between the new sum and the new file's rename
        reads.append(run_dir)
        if len(reads) == 1:
            return {"checkpoint_episode": 2, "checkpoint": "the newest is unusable, ...", "checkpoint_fallback": True}
        return real(run_dir)

    real = runs_status._read_checkpoint
    monkeypatch.setattr(runs_status, "_read_checkpoint", racing)
    monkeypatch.setattr(runs_status.time, "sleep", lambda s: None)
    with RunLock(run):
        assert run_status(run)["checkpoint"] == "checkpoint.pt at episode 4" and len(reads) == 2
    reads.clear()
    assert run_status(run)["checkpoint_fallback"] and len(reads) == 1  # stopped: as it is


def test_a_log_that_is_no_training_log_is_named(tmp_path):
    run = make_run(tmp_path / "r", episodes=2)
    (run / "progress.csv").write_text("episode,global_step,arrived,wall_s\n0,720,many,5.0\n")
    with pytest.raises(RunDirError, match="progress.csv: is not a training log"):
        run_status(run)
