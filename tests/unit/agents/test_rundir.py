"""The run directory's files on their own (no SUMO): progress.csv checked and cut against the
checkpoint, an existing run refused or cleared, and a broken args.json named."""

import numpy as np
import pytest

from sioux_marl.agents.maa2c_args import Args
from sioux_marl.agents.rundir import PROGRESS, RunLog, claim_run_dir, kept_rows
from sioux_marl.errors import ConfigError, RunDirError

AGENTS = ["signal_1", "route_1"]
ARGS = Args(scenario="paper_example", total_steps=30, progress=False, tensorboard=False)


@pytest.fixture
def logged(tmp_path):
    """progress.csv of 5 episodes (global steps 10, 20, ...), as RunLog writes it, and its columns."""
    log = RunLog(tmp_path, AGENTS, 0, False)
    for e in range(5):
        log.episode(
            e,
            10 * (e + 1),
            np.array([1.0, 2.0]),
            {
                m: 0.5
                for m in (
                    "arrived",
                    "average_delay_s",
                    "average_speed_m_s",
                    "average_queue_veh",
                    "departed",
                    "completion_rate",
                    "teleports",
                )
            },
            {"policy_loss": 0.1, "value_loss": 0.2, "entropy": 0.3},
            1.0 + e,
        )
    log.close()
    return tmp_path / PROGRESS, log.columns


def test_rows_after_the_checkpoint_are_cut_and_the_kept_ones_keep_every_byte(logged):
    path, cols = logged
    lines = path.read_bytes().decode().splitlines(keepends=True)  # csv's own \r\n line ends, as on disk
    assert lines[1].endswith("\r\n") and kept_rows(path, cols, 3, 30) == lines[1:4]
    path.write_text("".join(lines) + lines[1][:10])  # a partial row after the checkpoint, as a kill leaves it
    assert kept_rows(path, cols, 5, 50) == lines[1:6]
    log = RunLog(path.parent, AGENTS, 3, False, 30)  # resume at episode 3: rewritten whole, then appended to
    log.close()
    assert path.read_bytes().decode() == "".join(lines[:4]) and not (path.parent / f"{PROGRESS}.tmp").exists()


@pytest.mark.parametrize(
    "damage, message",
    [
        (lambda ls: ls[:3], r"logs episodes 0-1 only, but the checkpoint is at episode 4: episodes 2-3 are missing"),
        (
            lambda ls: [ls[0], ls[1], ls[3], ls[4], ls[5]],
            r"line 3 should be episode 1 but is episode 2: episodes 1-1 are missing",
        ),
        (lambda ls: [ls[0], ls[1], ls[2], ls[2], ls[3], ls[4]], r"line 4 should be episode 2 but repeats episode 1"),
        (lambda ls: [ls[0], ls[1], ls[2][:15]], r"line 3 \(episode 1 of the checkpoint's 4\) is incomplete"),
        (lambda ls: [ls[0], ls[1], ",,,,,\r\n", *ls[2:]], r"line 3 \(episode 1 of the checkpoint's 4\) is incomplete"),
        (
            lambda ls: [ls[0], ls[1], ls[2].replace("0.5", "", 1), *ls[3:]],
            r"line 3 \(episode 1\) has a cell that is not a number",
        ),
        (lambda ls: [ls[0].replace("episode", "episod"), *ls[1:]], r"has the columns \['episod'"),
        (lambda ls: [], r"is empty, but the checkpoint is at episode 4"),
        (lambda ls: ["garbage\x00\x01 not a csv\n"], r"has the columns \['garbage"),
    ],
)
def test_a_log_that_does_not_hold_the_checkpoints_episodes_is_refused_naming_the_line(logged, damage, message):
    path, cols = logged
    path.write_text("".join(damage(path.read_text().splitlines(keepends=True))))
    before = path.read_bytes()
    with pytest.raises(RunDirError, match=message) as caught:
        RunLog(path.parent, AGENTS, 4, False, 40)
    assert str(path) in str(caught.value) and "--overwrite" in str(caught.value)
    assert path.read_bytes() == before  # a refused log is left as it was


def test_a_log_of_another_run_or_a_missing_one_is_refused(logged):
    path, cols = logged
    with pytest.raises(RunDirError, match=r"line 5 \(episode 3\) is at global_step 40, but the checkpoint is at 35"):
        kept_rows(path, cols, 4, 35)
    path.unlink()
    with pytest.raises(RunDirError, match=r"progress.csv: is missing, but the checkpoint is at episode 4"):
        RunLog(path.parent, AGENTS, 4, False, 40)
    assert isinstance(RunDirError("x", "y"), ConfigError)


def test_an_existing_run_is_refused_and_overwrite_clears_only_the_runs_files(tmp_path):
    claim_run_dir(tmp_path, overwrite=False)  # an empty directory is fine
    (tmp_path / "notes.txt").write_text("mine")
    claim_run_dir(tmp_path, overwrite=False)  # so is one of other files
    for name in ("progress.csv", "args.json", "checkpoint.pt", "checkpoint.prev.pt"):
        (tmp_path / name).write_text("x")
        with pytest.raises(RunDirError, match=rf"already holds a training run \({name}\).*--resume.*--overwrite"):
            claim_run_dir(tmp_path, overwrite=False)
        (tmp_path / name).unlink()
    for name in (
        "progress.csv",
        "args.json",
        "env.json",
        "checkpoint.pt",
        "checkpoint.pt.tmp",
        "checkpoint.bad.pt",
        "evaluation.md",
    ):
        (tmp_path / name).write_text("x")
    (tmp_path / "tb").mkdir()
    (tmp_path / "tb" / "events").write_text("x")
    claim_run_dir(tmp_path, overwrite=True)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]


@pytest.mark.parametrize(
    "text, message",
    [
        ("{not json", r"args.json: is not valid JSON \(Expecting property name"),
        ("", r"args.json: is not valid JSON"),
        ("[1, 2]", r"args.json: holds a JSON list, not an object of training settings"),
        ('{"bogus": 1}', r"args.json: records invalid training settings \(config field 'bogus'"),
        ('{"n_envs": 0}', r"args.json: records invalid training settings \(config field 'n_envs' = 0"),
    ],
)
def test_a_broken_args_json_is_named_with_what_is_wrong(tmp_path, text, message):
    (tmp_path / "args.json").write_text(text)
    with pytest.raises(RunDirError, match=message):
        Args.load(tmp_path)


def test_new_args_fields_are_checked_and_do_not_shape_the_run():
    from sioux_marl.agents.maa2c_args import RESUMABLE

    assert {"overwrite", "step_timeout_s", "worker_retries"} <= set(RESUMABLE)
    assert Args().step_timeout_s == 300.0 and Args(step_timeout_s=None).step_timeout_s is None
    for field, value in (("step_timeout_s", 0), ("step_timeout_s", float("nan")), ("worker_retries", -1), ("overwrite", "yes")):
        with pytest.raises(ConfigError, match=field):
            Args(**{field: value})
    with pytest.raises(ConfigError, match="'overwrite' = True is invalid; allowed: False with resume"):
        Args(resume="runs/x", overwrite=True)
