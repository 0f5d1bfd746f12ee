"""Checkpoint files on their own (no SUMO): each save keeps the previous one and writes its sha256;
a damaged, unsummed, non-finite or foreign checkpoint is named with what is wrong, with a fallback
to the previous one; a full disk or an unwritable directory is a typed error that keeps the last
good checkpoint; checkpoints from before checksums still load, unchanged."""

import errno
import hashlib
import struct
import warnings
import zipfile

import numpy as np
import pytest
import torch

from sioux_marl.agents import checkpoints
from sioux_marl.agents.checkpoints import load_checkpoint, read_checkpoint, save_checkpoint, set_aside_unreadable
from sioux_marl.agents.maa2c_args import Args
from sioux_marl.agents.rundir import write_run_record
from sioux_marl.errors import CheckpointWriteError, NonFiniteStateError, RecoveryWarning, RunDirError

ARGS = Args(scenario="paper_example", total_steps=30, progress=False, tensorboard=False)


def parts():
    torch.manual_seed(0)
    model = torch.nn.Linear(2, 2)
    optimizer = torch.optim.Adam(model.parameters())
    model(torch.ones(1, 2)).sum().backward()
    optimizer.step()  # Adam has moments to save
    return model, optimizer, np.random.default_rng(0)


@pytest.fixture
def checkpointed(tmp_path):
    """Two checkpoints of a tiny model (episodes 2, then 4): checkpoint.pt and checkpoint.prev.pt."""
    model, optimizer, rng = parts()
    write_run_record(tmp_path, ARGS)
    for episode in (2, 4):
        save_checkpoint(tmp_path, ARGS, model, optimizer, rng, episode, 10 * episode, 1.0)
    return tmp_path


def truncate(path):
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def resum(path):
    """A checksum file that matches ``path`` as it is now."""
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    path.with_name(path.name + ".sha256").write_text(f"{digest}  {path.name}\n")


def test_each_save_keeps_the_previous_checkpoint_and_writes_each_ones_sum(checkpointed):
    assert read_checkpoint(checkpointed)["episode"] == 4
    assert torch.load(checkpointed / "checkpoint.prev.pt", weights_only=True)["episode"] == 2
    assert not list(checkpointed.glob("*.tmp")) and Args.load(checkpointed) == ARGS
    for name in ("checkpoint.pt", "checkpoint.prev.pt"):  # sha256sum's format: `sha256sum -c` checks it too
        digest = hashlib.sha256((checkpointed / name).read_bytes()).hexdigest()
        assert (checkpointed / f"{name}.sha256").read_text() == f"{digest}  {name}\n"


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
    resum(newest)  # as if written so: what is checked here is the content, not the checksum
    with pytest.warns(RecoveryWarning, match=message) as caught:
        state, path = load_checkpoint(checkpointed)
    assert (
        state["episode"] == 2 and path.name == "checkpoint.prev.pt" and "using the previous checkpoint" in str(caught[0].message)
    )
    set_aside_unreadable(checkpointed)
    assert (checkpointed / "checkpoint.bad.pt").is_file() and not newest.exists()
    assert (checkpointed / "checkpoint.bad.pt.sha256").is_file() and not (checkpointed / "checkpoint.pt.sha256").exists()
    with pytest.warns(RecoveryWarning, match="is missing"):
        assert read_checkpoint(checkpointed)["episode"] == 2
    (checkpointed / "checkpoint.bad.pt").rename(newest)
    (checkpointed / "checkpoint.bad.pt.sha256").rename(checkpointed / "checkpoint.pt.sha256")
    (checkpointed / "checkpoint.prev.pt").unlink()  # no fallback: the newest is named with what is wrong
    with pytest.raises(RunDirError, match=message) as refused:
        read_checkpoint(checkpointed)
    assert str(newest) in str(refused.value)


def test_both_checkpoints_unreadable_is_one_error_naming_both(checkpointed):
    truncate(checkpointed / "checkpoint.pt")
    resum(checkpointed / "checkpoint.pt")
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
    with pytest.raises(RunDirError, match="holds a run that stopped before its first checkpoint"):
        read_checkpoint(checkpointed)


def flip_tensor_bytes(path, count=16):
    """Flip ``count`` bytes inside the raw storage of the checkpoint's largest tensor (a torch
    checkpoint is an uncompressed zip), so that it still loads, with changed values."""
    with zipfile.ZipFile(path) as z:
        info = max((i for i in z.infolist() if "/data/" in i.filename), key=lambda i: i.file_size)
    data = bytearray(path.read_bytes())
    name_len, extra_len = struct.unpack("<HH", data[info.header_offset + 26 : info.header_offset + 30])
    at = info.header_offset + 30 + name_len + extra_len
    for i in range(min(count, info.file_size)):
        data[at + i] ^= 0x01
    path.write_bytes(bytes(data))


def test_flipped_bytes_no_longer_load_silently_but_fall_back_with_a_warning(checkpointed):
    newest = checkpointed / "checkpoint.pt"
    flip_tensor_bytes(newest)
    torch.load(newest, weights_only=True)  # the damage alone would load: only the sum catches it
    with pytest.warns(RecoveryWarning, match=r"checkpoint.pt: does not match its checksum in checkpoint.pt.sha256"):
        assert read_checkpoint(checkpointed)["episode"] == 2
    (checkpointed / "checkpoint.prev.pt").unlink()
    with pytest.raises(RunDirError, match="it was changed or damaged after it was written"):
        read_checkpoint(checkpointed)


@pytest.mark.parametrize("text", ["", "not a sum\n", "ab" * 31 + "  checkpoint.pt\n"])
def test_a_garbled_sum_file_is_named(checkpointed, text):
    (checkpointed / "checkpoint.pt.sha256").write_text(text)
    with pytest.warns(RecoveryWarning, match=r"checkpoint.pt.sha256: is not a sha256 sum"):
        assert read_checkpoint(checkpointed)["episode"] == 2


def test_a_checksummed_checkpoint_whose_sum_is_gone_is_refused(checkpointed):
    (checkpointed / "checkpoint.pt.sha256").unlink()
    with pytest.warns(RecoveryWarning, match=r"has no checksum file checkpoint.pt.sha256, which it was written with"):
        assert read_checkpoint(checkpointed)["episode"] == 2


def test_a_checkpoint_from_before_checksums_loads_unchanged_and_rotates(tmp_path):
    model, optimizer, rng = parts()
    write_run_record(tmp_path, ARGS)
    save_checkpoint(tmp_path, ARGS, model, optimizer, rng, 2, 20, 1.0)
    legacy = torch.load(tmp_path / "checkpoint.pt", weights_only=True)
    del legacy["format"]  # as 0.3.2 wrote it: no format, no sum file
    torch.save(legacy, tmp_path / "checkpoint.pt")
    (tmp_path / "checkpoint.pt.sha256").unlink()
    state = read_checkpoint(tmp_path)
    assert all(torch.equal(state["model"][k], legacy["model"][k]) for k in legacy["model"])
    assert state["numpy_rng"] == legacy["numpy_rng"] and torch.equal(state["torch_rng"], legacy["torch_rng"])
    save_checkpoint(tmp_path, ARGS, model, optimizer, rng, 4, 40, 2.0)  # the legacy one becomes the previous one
    assert not (tmp_path / "checkpoint.prev.pt.sha256").exists() and (tmp_path / "checkpoint.pt.sha256").is_file()
    (tmp_path / "checkpoint.pt").unlink()
    with pytest.warns(RecoveryWarning, match="is missing"):
        assert read_checkpoint(tmp_path)["episode"] == 2


def test_non_finite_weights_are_refused_at_save_keeping_the_last_good_checkpoint(checkpointed):
    model, optimizer, rng = parts()
    before = (checkpointed / "checkpoint.pt").read_bytes()
    with torch.no_grad():
        model.bias[1] = float("nan")
    with pytest.raises(NonFiniteStateError, match=r"model tensor 'bias' has 1 NaN and 0 infinite of 2 values") as info:
        save_checkpoint(checkpointed, ARGS, model, optimizer, rng, 6, 60, 3.0)
    assert "the last good checkpoint stays in place" in str(info.value) and info.value.episode == 6
    assert (checkpointed / "checkpoint.pt").read_bytes() == before and not list(checkpointed.glob("*.tmp"))
    model, optimizer, rng = parts()
    optimizer.state[model.weight]["exp_avg_sq"][0, 0] = float("inf")
    with pytest.raises(NonFiniteStateError, match=r"optimizer tensor 'state.0.exp_avg_sq' has 0 NaN and 1 infinite"):
        save_checkpoint(checkpointed, ARGS, model, optimizer, rng, 6, 60, 3.0)


def test_non_finite_values_in_a_checkpoint_are_refused_at_load_naming_the_tensor(checkpointed):
    newest = checkpointed / "checkpoint.pt"
    state = torch.load(newest, weights_only=True)
    state["model"]["weight"][0, 1] = float("nan")
    torch.save(state, newest)
    resum(newest)  # a sum that matches: the values themselves are what is refused
    with pytest.warns(RecoveryWarning, match=r"holds non-finite values: model tensor 'weight' has 1 NaN"):
        assert read_checkpoint(checkpointed)["episode"] == 2


def test_a_checkpoint_of_another_mode_than_its_runs_record_is_refused(checkpointed):
    model, optimizer, rng = parts()
    foreign = Args(scenario="paper_example", mode="signal", total_steps=30, progress=False, tensorboard=False)
    save_checkpoint(checkpointed, foreign, model, optimizer, rng, 6, 60, 3.0)
    (checkpointed / "checkpoint.prev.pt").unlink()
    with pytest.raises(
        RunDirError, match=r"checkpoint.pt: is not this run's checkpoint: it records mode 'signal' where args.json says 'joint'"
    ):
        read_checkpoint(checkpointed)


def partial_then(exc):
    def save(state, path):
        path.write_bytes(b"PK\x03\x04 half a checkpoint")
        raise exc

    return save


@pytest.mark.parametrize(
    "exc, free, message",
    [
        (OSError(errno.ENOSPC, "No space left on device"), 10**12, "no space left on the device"),
        (
            OSError(errno.EIO, "Input/output error"),
            10**12,
            r"\(OSError: \[Errno 5\] Input/output error\): it could not be written;",
        ),
        # torch's zip writer reports a full disk as this RuntimeError: the free space tells it apart
        (RuntimeError("[enforce fail at inline_container.cc:672] . unexpected pos 247680 vs 247592"), 0, "0 MiB free"),
        (PermissionError(errno.EACCES, "Permission denied"), 10**12, "the directory is not writable"),
    ],
)
def test_a_full_disk_or_an_unwritable_directory_is_a_typed_error_keeping_the_last_checkpoint(
    checkpointed, monkeypatch, exc, free, message
):
    model, optimizer, rng = parts()
    before = {p.name: p.read_bytes() for p in checkpointed.iterdir()}
    monkeypatch.setattr(checkpoints.torch, "save", partial_then(exc))
    monkeypatch.setattr(checkpoints.shutil, "disk_usage", lambda path: type("Usage", (), {"free": free})())
    with pytest.raises(CheckpointWriteError, match=message) as info:
        save_checkpoint(checkpointed, ARGS, model, optimizer, rng, 6, 60, 3.0)
    assert isinstance(info.value, OSError) and info.value.kept and "resume with 'sioux-marl train --resume" in str(info.value)
    assert {p.name: p.read_bytes() for p in checkpointed.iterdir()} == before  # no .tmp left, nothing replaced
    monkeypatch.undo()  # space freed: the next save lands
    save_checkpoint(checkpointed, ARGS, model, optimizer, rng, 6, 60, 3.0)
    assert read_checkpoint(checkpointed)["episode"] == 6


def test_a_full_disk_before_the_first_checkpoint_says_there_is_none(tmp_path, monkeypatch):
    model, optimizer, rng = parts()
    write_run_record(tmp_path, ARGS)
    monkeypatch.setattr(checkpoints.torch, "save", partial_then(OSError(errno.ENOSPC, "No space left on device")))
    with pytest.raises(CheckpointWriteError, match="no checkpoint had been written yet"):
        save_checkpoint(tmp_path, ARGS, model, optimizer, rng, 2, 20, 1.0)
    with pytest.raises(RunDirError, match=r"holds a run that stopped before its first checkpoint \(one is written every 10"):
        read_checkpoint(tmp_path)


def test_a_stop_mid_write_leaves_no_temporary_file_and_the_run_says_so(tmp_path, monkeypatch):
    model, optimizer, rng = parts()
    write_run_record(tmp_path, ARGS)
    monkeypatch.setattr(checkpoints.torch, "save", partial_then(KeyboardInterrupt()))
    with pytest.raises(KeyboardInterrupt):
        save_checkpoint(tmp_path, ARGS, model, optimizer, rng, 2, 20, 1.0)
    assert not (tmp_path / "checkpoint.pt.tmp").exists()
    (tmp_path / "checkpoint.pt.tmp").write_bytes(b"left by a kill -9 during the write")
    with pytest.raises(
        RunDirError, match=r"only a half-written checkpoint.pt.tmp.*start it anew with 'sioux-marl train --overwrite"
    ):
        read_checkpoint(tmp_path)
