"""A run's checkpoint files: ``checkpoint.pt`` and the one before it, ``checkpoint.prev.pt``, each
with its sha256 beside it (``checkpoint.pt.sha256``, in ``sha256sum`` format, so ``sha256sum -c``
checks it too).

Writing: the state is checked finite (a NaN weight or Adam moment is a
:class:`~sioux_marl.errors.NonFiniteStateError` naming the tensor, and the last good checkpoint
stays), written to a temporary file, hashed and renamed into place; the checkpoint it replaces
becomes ``checkpoint.prev.pt``. A full disk or an unwritable directory is a
:class:`~sioux_marl.errors.CheckpointWriteError` saying so (with the space free and needed); the
temporary file is removed and the last good checkpoint left in place.

Reading: a checkpoint that is missing, empty, unreadable, does not match its checksum, holds
non-finite values or is not this run's (another mode or seed than ``args.json`` records) is a
:class:`~sioux_marl.errors.RunDirError` naming the file and what is wrong, unless
``checkpoint.prev.pt`` is good: then that one is used, with a
:class:`~sioux_marl.errors.RecoveryWarning`. Checkpoints written before checksums existed (no
``format`` field, no ``.sha256`` file) still load, unchanged, so such runs resume bit-exact.
A checkpoint of another env version or scenario content is an
:class:`~sioux_marl.errors.EnvVersionError`, with no fallback: the previous one shares it.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import shutil
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch

from sioux_marl.agents.maa2c_args import Args
from sioux_marl.errors import CheckpointWriteError, ConfigError, NonFiniteStateError, RecoveryWarning, RunDirError
from sioux_marl.scenario.identity import env_identity, require_same_task

CHECKPOINT, PREVIOUS, UNREADABLE = "checkpoint.pt", "checkpoint.prev.pt", "checkpoint.bad.pt"
CHECKSUM = ".sha256"  # suffix of a checkpoint's checksum file
# A checkpoint's "format": 2 has a checksum file; none (1) was written before checksums.
FORMAT = 2
# What a checkpoint holds; one lacking any of these was not written by save_checkpoint.
STATE_KEYS = ("args", "model", "optimizer", "episode", "global_step", "wall_s", "torch_rng", "numpy_rng")
FRESH_FIX = "restore the file, or start the run anew with 'sioux-marl train --overwrite' (Args.overwrite=True)"
_CHUNK = 1 << 20


def save_checkpoint(
    out: Path,
    args: Any,
    model: torch.nn.Module,
    optimizer: torch.optim.Optimizer,
    rng: np.random.Generator,
    episode: int,
    step: int,
    wall_s: float,
) -> None:
    """Everything a resumed run needs, written whole and checksummed (see the module doc); the
    checkpoint it replaces becomes ``checkpoint.prev.pt`` (one more checkpoint's worth of disk)."""
    state = {
        "format": FORMAT,
        "args": args.to_dict(),
        "identity": env_identity(args.scenario, args.env_config()),
        "model": model.state_dict(),
        "optimizer": optimizer.state_dict(),
        "episode": episode,
        "global_step": step,
        "wall_s": wall_s,
        "torch_rng": torch.get_rng_state(),
        "numpy_rng": rng.bit_generator.state,
    }
    bad = first_non_finite(state)
    if bad:
        raise NonFiniteStateError(out / CHECKPOINT, *bad, episode=episode, kept=(out / CHECKPOINT).is_file())
    tmp = out / f"{CHECKPOINT}.tmp"
    try:
        torch.save(state, tmp)
        digest = sha256_of(tmp)
        if (out / CHECKPOINT).is_file():
            _keep_previous(out)
        # the sum first: a kill before the rename leaves the old checkpoint.pt under the new sum, a
        # mismatch that falls back to checkpoint.prev.pt, which is that same old checkpoint
        _write_sum(out / CHECKPOINT, digest)
        os.replace(tmp, out / CHECKPOINT)
    except BaseException as exc:  # a full disk, a read-only directory, or a second stop signal mid-write
        tmp.unlink(missing_ok=True)
        if isinstance(exc, (OSError, RuntimeError)):
            raise _write_error(out, exc, _state_bytes(state)) from None
        raise


def _keep_previous(out: Path) -> None:
    """``checkpoint.pt`` (and its sum) also as ``checkpoint.prev.pt``, atomically. A hard link, not a
    rename: a rename would leave no ``checkpoint.pt`` until the new one is renamed in, and a kill in
    between would make the next resume fall back a checkpoint further than it needs to."""
    tmp = out / f"{PREVIOUS}.tmp"
    tmp.unlink(missing_ok=True)
    try:
        os.link(out / CHECKPOINT, tmp)
    except OSError:  # a filesystem without hard links: a copy, renamed in as well
        shutil.copyfile(out / CHECKPOINT, tmp)
    recorded = _recorded_sum(out / CHECKPOINT)
    if recorded is not None:
        _write_sum(out / PREVIOUS, recorded)
    else:  # a checkpoint from before checksums: its copy must not keep a stale sum of another
        _sum_file(out / PREVIOUS).unlink(missing_ok=True)
    os.replace(tmp, out / PREVIOUS)


def read_checkpoint(run_dir: str | Path) -> dict[str, Any]:
    """The checkpoint of a run directory (see :func:`load_checkpoint`)."""
    return load_checkpoint(run_dir)[0]


def load_checkpoint(run_dir: str | Path) -> tuple[dict[str, Any], Path]:
    """The checkpoint of a run directory and the file it came from: ``checkpoint.pt``, or
    ``checkpoint.prev.pt`` (with a RecoveryWarning) where the newest is missing or bad.

    A directory with neither is a RunDirError saying whether it holds a run that stopped before its
    first checkpoint; bad ones a RunDirError naming the file and what is wrong; one trained on
    another env version or scenario content an EnvVersionError (see :func:`check_identity`).
    """
    run_dir = Path(run_dir)
    newest, previous = run_dir / CHECKPOINT, run_dir / PREVIOUS
    if not newest.is_file() and not previous.is_file():
        raise _no_checkpoint(run_dir)
    record = _run_record(run_dir)
    try:
        state, path = _read_state(newest, record), newest
    except RunDirError as bad:
        if not previous.is_file():
            raise
        try:
            state, path = _read_state(previous, record), previous
        except RunDirError as also_bad:
            raise RunDirError(
                newest, f"{bad.problem}, and so is the previous checkpoint {previous}: {also_bad.problem}", FRESH_FIX
            ) from None
        warnings.warn(
            f"{bad}; using the previous checkpoint {previous} (episode {state['episode']}) instead: the episodes after "
            "it are trained again",
            RecoveryWarning,
            stacklevel=2,
        )
    check_identity(state, path)
    return state, path


def set_aside_unreadable(run_dir: Path) -> None:
    """After a resume fell back to ``checkpoint.prev.pt``: move the bad ``checkpoint.pt`` (and its
    sum) to ``checkpoint.bad.pt`` (kept to look at), so that the next save does not rotate it over
    the good previous one."""
    for suffix in ("", CHECKSUM):
        if (run_dir / f"{CHECKPOINT}{suffix}").exists():
            os.replace(run_dir / f"{CHECKPOINT}{suffix}", run_dir / f"{UNREADABLE}{suffix}")


def why(exc: BaseException) -> str:
    """An exception as one line for an error message: its type and the first line of its text."""
    text = str(exc).strip()
    return f"{type(exc).__name__}: {text.splitlines()[0] if text else 'no detail'}"


def sha256_of(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as f:
        while chunk := f.read(_CHUNK):
            digest.update(chunk)
    return digest.hexdigest()


def first_non_finite(state: dict[str, Any]) -> tuple[str, str, str] | None:
    """``(part, tensor name, what)`` of the first floating tensor of the model's or the optimiser's
    state holding a NaN or an infinity (``what``: how many of each), or None where all are finite."""
    for part in ("model", "optimizer"):
        for name, tensor in _tensors(state.get(part), ""):
            if tensor.is_floating_point() and not bool(torch.isfinite(tensor).all()):
                nan, inf = int(torch.isnan(tensor).sum()), int(torch.isinf(tensor).sum())
                return part, name, f"{nan} NaN and {inf} infinite of {tensor.numel()} values"
    return None


def _tensors(value: Any, prefix: str):
    if isinstance(value, torch.Tensor):
        yield prefix, value
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _tensors(item, f"{prefix}.{key}" if prefix else str(key))
    elif isinstance(value, (list, tuple)):
        for i, item in enumerate(value):
            yield from _tensors(item, f"{prefix}[{i}]")


def _read_state(path: Path, record: dict | None) -> dict[str, Any]:
    if not path.is_file():
        raise RunDirError(path, "is missing", FRESH_FIX)
    if path.stat().st_size == 0:
        raise RunDirError(path, "is empty (0 bytes)", FRESH_FIX)
    recorded = _recorded_sum(path)
    if recorded is not None and (actual := sha256_of(path)) != recorded:
        raise RunDirError(
            path,
            f"does not match its checksum in {_sum_file(path).name} (sha256 {actual[:12]}..., recorded "
            f"{recorded[:12]}...): it was changed or damaged after it was written",
            FRESH_FIX,
        )
    try:
        state = torch.load(path, weights_only=True, map_location="cpu")  # a GPU run's checkpoint loads anywhere
    except Exception as exc:  # torch, zipfile and pickle raise many types for a truncated or garbled file
        raise RunDirError(
            path, f"is not a readable checkpoint (truncated or corrupt; torch.load says {why(exc)})", FRESH_FIX
        ) from None
    missing = [k for k in STATE_KEYS if k not in state] if isinstance(state, dict) else list(STATE_KEYS)
    if missing:
        raise RunDirError(path, f"is not a sioux_marl training checkpoint: it lacks {missing}", FRESH_FIX)
    try:
        Args.from_dict(state["args"])
    except (ConfigError, TypeError) as exc:
        raise RunDirError(path, f"records invalid training settings ({exc})", FRESH_FIX) from None
    for key in ("episode", "global_step"):
        value = state[key]
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise RunDirError(path, f"records {key} = {value!r}, not an integer >= 0", FRESH_FIX)
    if state.get("format", 1) >= FORMAT and recorded is None:
        raise RunDirError(path, f"has no checksum file {_sum_file(path).name}, which it was written with", FRESH_FIX)
    bad = first_non_finite(state)
    if bad:
        raise RunDirError(path, f"holds non-finite values: {bad[0]} tensor '{bad[1]}' has {bad[2]}", FRESH_FIX)
    if record is not None:
        differ = {k: (state["args"].get(k), record.get(k)) for k in ("mode", "seed") if state["args"].get(k) != record.get(k)}
        if differ:
            said = ", ".join(f"{k} {mine!r} where args.json says {theirs!r}" for k, (mine, theirs) in differ.items())
            raise RunDirError(path, f"is not this run's checkpoint: it records {said}", FRESH_FIX)
    return state


def check_identity(state: dict[str, Any], path: str | Path) -> None:
    """Refuse a checkpoint whose env id, scenario hash, rewards or observations are not what its
    scenario and its run's env settings give today: its
    nets were fitted to another task, so evaluating them would report that task's policy as this
    one's, and resuming would mix the two (:func:`~sioux_marl.scenario.identity.require_same_task`)."""
    require_same_task(state.get("identity"), state["args"]["scenario"], path, state["args"].get("env") or {})


def _run_record(run_dir: Path) -> dict | None:
    """``args.json`` as a dict, where it is there and readable (its own errors are the resume's, in
    :meth:`Args.load`): what a checkpoint of this run must agree with."""
    try:
        record = json.loads((run_dir / "args.json").read_text())
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) else None


def _no_checkpoint(run_dir: Path) -> RunDirError:
    if not run_dir.is_dir():
        return RunDirError(run_dir, "does not exist", "name a training run directory (one that holds checkpoint.pt)")
    if (run_dir / "args.json").is_file():
        every = (_run_record(run_dir) or {}).get("checkpoint_every", "checkpoint_every")
        left = (
            " (only a half-written checkpoint.pt.tmp, from a stop during its write)"
            if (run_dir / f"{CHECKPOINT}.tmp").exists()
            else ""
        )
        return RunDirError(
            run_dir,
            f"holds a run that stopped before its first checkpoint (one is written every {every} episodes){left}: "
            "there is nothing to resume or evaluate",
            f"start it anew with 'sioux-marl train --overwrite --out {run_dir}' and its other options",
        )
    return RunDirError(run_dir, "holds no training run (no checkpoint.pt, no args.json)", "name a training run directory")


def _sum_file(path: Path) -> Path:
    return path.with_name(path.name + CHECKSUM)


def _recorded_sum(path: Path) -> str | None:
    try:
        text = _sum_file(path).read_text()
    except FileNotFoundError:
        return None
    except OSError as exc:
        raise RunDirError(_sum_file(path), f"cannot be read ({why(exc)})", FRESH_FIX) from None
    digest = text.split(maxsplit=1)[0] if text.strip() else ""
    if len(digest) != 64 or any(c not in "0123456789abcdef" for c in digest):
        raise RunDirError(_sum_file(path), f"is not a sha256 sum: {text.strip()[:80]!r}", FRESH_FIX)
    return digest


def _write_sum(path: Path, digest: str) -> None:
    tmp = path.with_name(path.name + CHECKSUM + ".tmp")
    tmp.write_text(f"{digest}  {path.name}\n")
    os.replace(tmp, _sum_file(path))


def _state_bytes(state: dict[str, Any]) -> int:
    return sum(t.numel() * t.element_size() for part in ("model", "optimizer") for _, t in _tensors(state[part], ""))


def _write_error(out: Path, exc: BaseException, needed: int) -> CheckpointWriteError:
    free = shutil.disk_usage(out).free if out.is_dir() else 0
    code = getattr(exc, "errno", None)
    return CheckpointWriteError(
        out / CHECKPOINT,
        why(exc),
        free_bytes=free,
        needed_bytes=needed,
        full=code in (errno.ENOSPC, errno.EDQUOT) or free < needed,  # torch's zip writer hides the errno
        unwritable=code in (errno.EACCES, errno.EPERM, errno.EROFS),
        kept=(out / CHECKPOINT).is_file(),
    )
