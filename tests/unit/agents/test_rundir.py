"""The run directory's files on their own (no SUMO): progress.csv checked and cut against the
checkpoint, an existing run refused or cleared, checkpoints rotated, unreadable ones named, with a
fallback to the previous one, and a broken args.json named (issue 21, items 1, 2 and 5)."""

import warnings

import numpy as np
import pytest
import torch

from sioux_marl.agents.maa2c_args import Args
from sioux_marl.agents.rundir import (
    PROGRESS,
    RunLog,
    claim_run_dir,
    kept_rows,
    load_checkpoint,
    read_checkpoint,
    save_checkpoint,
    set_aside_unreadable,
    write_run_record,
)
from sioux_marl.errors import ConfigError, RecoveryWarning, RunDirError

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
    lines = path.read_text().splitlines(keepends=True)
    assert kept_rows(path, cols, 3, 30) == lines[1:4]
    path.write_text("".join(lines) + lines[1][:10])  # a partial row after the checkpoint, as a kill leaves it
    assert kept_rows(path, cols, 5, 50) == lines[1:6]
    log = RunLog(path.parent, AGENTS, 3, False, 30)  # resume at episode 3: rewritten whole, then appended to
    log.close()
    assert path.read_text() == "".join(lines[:4]) and not (path.parent / f"{PROGRESS}.tmp").exists()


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


@pytest.fixture
def checkpointed(tmp_path):
    """Two checkpoints of a tiny model (episodes 2, then 4): checkpoint.pt and checkpoint.prev.pt."""
    model = torch.nn.Linear(2, 2)
    optimizer = torch.optim.Adam(model.parameters())
    rng = np.random.default_rng(0)
    write_run_record(tmp_path, ARGS)
    for episode in (2, 4):
        save_checkpoint(tmp_path, ARGS, model, optimizer, rng, episode, 10 * episode, 1.0)
    return tmp_path


def test_each_save_keeps_the_previous_checkpoint(checkpointed):
    assert read_checkpoint(checkpointed)["episode"] == 4
    assert torch.load(checkpointed / "checkpoint.prev.pt", weights_only=True)["episode"] == 2
    assert not list(checkpointed.glob("*.tmp")) and Args.load(checkpointed) == ARGS


def truncate(path):
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


@pytest.mark.parametrize(
    "damage, message",
    [
        (truncate, "is not a readable checkpoint"),
        (lambda p: p.write_bytes(b"\x00garbage" * 100), "is not a readable checkpoint"),
        (lambda p: p.write_bytes(b""), r"is empty \(0 bytes\)"),
        (lambda p: torch.save({"model": {}}, p), r"is not a sioux_marl training checkpoint: it lacks \['args'"),
        (lambda p: torch.save([1, 2], p), "is not a sioux_marl training checkpoint"),
        (lambda p: torch.save({**torch.load(p, weights_only=True), "episode": -1}, p), "records episode = -1"),
        (
            lambda p: torch.save({**torch.load(p, weights_only=True), "args": {"mode": "bogus"}}, p),
            r"records invalid training settings",
        ),
    ],
)
def test_an_unreadable_checkpoint_falls_back_to_the_previous_one_or_is_named(checkpointed, damage, message):
    newest = checkpointed / "checkpoint.pt"
    damage(newest)
    with pytest.warns(RecoveryWarning, match=message) as caught:
        state, path = load_checkpoint(checkpointed)
    assert (
        state["episode"] == 2 and path.name == "checkpoint.prev.pt" and "using the previous checkpoint" in str(caught[0].message)
    )
    set_aside_unreadable(checkpointed)
    assert (checkpointed / "checkpoint.bad.pt").is_file() and not newest.exists()
    with pytest.warns(RecoveryWarning, match="is missing"):
        assert read_checkpoint(checkpointed)["episode"] == 2
    (checkpointed / "checkpoint.bad.pt").rename(newest)
    (checkpointed / "checkpoint.prev.pt").unlink()  # no fallback: the newest is named with what is wrong
    with pytest.raises(RunDirError, match=message) as refused:
        read_checkpoint(checkpointed)
    assert str(newest) in str(refused.value)


def test_both_checkpoints_unreadable_is_one_error_naming_both(checkpointed):
    truncate(checkpointed / "checkpoint.pt")
    (checkpointed / "checkpoint.prev.pt").write_bytes(b"")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(
            RunDirError,
            match=r"checkpoint.pt: is not a readable checkpoint.*and so is the previous checkpoint "
            r".*checkpoint.prev.pt: is empty",
        ):
            read_checkpoint(checkpointed)
    for name in ("checkpoint.pt", "checkpoint.prev.pt"):
        (checkpointed / name).unlink()
    with pytest.raises(ConfigError, match="a training run directory holding checkpoint.pt"):
        read_checkpoint(checkpointed)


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
