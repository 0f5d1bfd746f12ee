"""A training run's directory: ``args.json``, ``env.json``, the checkpoints (``checkpoint.pt`` and
``checkpoint.prev.pt``, each with its sha256: :mod:`~sioux_marl.agents.checkpoints`),
``progress.csv``, TensorBoard ``tb/`` and the lock ``run.lock`` (:mod:`~sioux_marl.agents.runlock`:
one process at a time trains, resumes or exports there).

``env.json`` and the checkpoint's ``identity`` record the env version and scenario content hash the
run trained on (:func:`~sioux_marl.scenario.identity.env_identity`); ``args.json`` stays exactly
the :class:`Args`, so ``Args.from_dict`` can stay strict.

What a kill at any moment leaves: every file is replaced whole (a temporary file renamed over it)
or appended to one flushed row at a time, so a kill loses at most the row being written and the
episodes since the last checkpoint. On resume, ``progress.csv`` is cut to the checkpoint's episode
(the later rows are trained again); a log that does not hold exactly the checkpoint's episodes
before that is refused, saying what is wrong.
"""

from __future__ import annotations

import csv
import io
import json
import os
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from sioux_marl.agents.checkpoints import CHECKPOINT, CHECKSUM, PREVIOUS, UNREADABLE
from sioux_marl.agents.checkpoints import FRESH_FIX as _FRESH_FIX
from sioux_marl.errors import ConfigError, RunDirError
from sioux_marl.scenario.identity import env_identity

# Episode metrics logged per episode (the env's infos; Table 2's four first).
METRICS = ("arrived", "average_delay_s", "average_speed_m_s", "average_queue_veh", "departed", "completion_rate", "teleports")
PROGRESS = "progress.csv"
# Any of these in a directory means a run lives there, which a fresh run must not overwrite by accident.
RUN_FILES = ("args.json", CHECKPOINT, PREVIOUS, PROGRESS)
# Everything a run writes (what ``overwrite`` clears): no other file of the directory is touched.
WRITTEN = (
    *RUN_FILES,
    "env.json",
    UNREADABLE,
    *(f"{name}{CHECKSUM}" for name in (CHECKPOINT, PREVIOUS, UNREADABLE)),
    *(f"{name}.tmp" for name in (*RUN_FILES, "env.json", f"{CHECKPOINT}{CHECKSUM}", f"{PREVIOUS}{CHECKSUM}")),
    "evaluation.json",
    "evaluation.md",
    "tb",
)


def claim_run_dir(out: Path, overwrite: bool) -> None:
    """Make ``out`` ready for a fresh run: an existing run there is refused, or with ``overwrite``
    its files are removed first (only the files a run writes, see ``WRITTEN``)."""
    found = [name for name in RUN_FILES if (out / name).exists()]
    if found and not overwrite:
        raise RunDirError(
            out,
            f"already holds a training run ({', '.join(found)})",
            f"continue it with 'sioux-marl train --resume {out}' (Args.resume), replace it with --overwrite "
            "(Args.overwrite=True), or choose another --out",
        )
    if overwrite:
        for name in WRITTEN:
            path = out / name
            if path.is_dir() and not path.is_symlink():
                shutil.rmtree(path)
            elif path.exists() or path.is_symlink():
                path.unlink()


def write_run_record(out: Path, args: Any) -> None:
    """``args.json`` (the Args, loadable by ``Args.load``) and ``env.json`` (what the run trains on)."""
    for name, record in (("args.json", args.to_dict()), ("env.json", env_identity(args.scenario, args.env_config()))):
        tmp = out / f"{name}.tmp"  # renamed in whole: a kill never leaves half a file for resume to trip on
        tmp.write_text(json.dumps(record, indent=2))
        os.replace(tmp, out / name)


class RunLog:
    """``progress.csv`` (one row per episode) and, when available or asked for, TensorBoard ``tb/``.

    ``first_episode`` is the checkpoint's episode on resume (0 for a fresh run) and ``step`` its
    global step: the log is checked against them and cut to them (:func:`kept_rows`), then
    rewritten whole (a temporary file renamed over it) and appended to, one flushed row per episode.
    """

    def __init__(self, out: Path, agents: list[str], first_episode: int, tensorboard: bool | None, step: int | None = None):
        self.columns = [
            "episode",
            "global_step",
            "total_reward",
            *(f"reward/{a}" for a in agents),
            *METRICS,
            "policy_loss",
            "value_loss",
            "entropy",
            "wall_s",
        ]
        path = out / PROGRESS
        kept = kept_rows(path, self.columns, first_episode, step) if first_episode else []  # before tb/ is touched
        self._tb = None
        if tensorboard is not False:
            try:
                from torch.utils.tensorboard import SummaryWriter
            except ImportError:
                if tensorboard:
                    raise ConfigError(
                        "tensorboard", True, "False or None: tensorboard is not installed; pip install sioux-marl[tensorboard]"
                    ) from None
            else:
                self._tb = SummaryWriter(str(out / "tb"), purge_step=first_episode or None)
        tmp = path.with_name(f"{PROGRESS}.tmp")
        with tmp.open("w", newline="") as f:
            csv.writer(f).writerow(self.columns)
            f.writelines(kept)  # the lines as they were: a resume changes no byte of what it keeps
            f.flush()
            os.fsync(f.fileno())  # the kept rows are on disk before the old log is replaced
        os.replace(tmp, path)
        self._file = path.open("a", newline="")
        self._csv = csv.DictWriter(self._file, self.columns)

    def episode(self, episode: int, step: int, local: np.ndarray, metrics: dict, stats: dict, wall_s: float) -> None:
        row = {
            "episode": episode,
            "global_step": step,
            "total_reward": float(local.sum()),  # Eq. 17
            **{c: float(v) for c, v in zip(self.columns[3:], local)},
            **{m: metrics[m] for m in METRICS},
            **stats,
            "wall_s": round(wall_s, 3),
        }
        self._csv.writerow(row)
        self._file.flush()  # one write of the whole row: a kill loses at most this row, never a part of another
        if self._tb is not None:
            for key, value in row.items():
                if key not in ("episode", "wall_s"):
                    self._tb.add_scalar(key, value, episode)

    def close(self) -> None:
        self._file.close()
        if self._tb is not None:
            self._tb.close()


def kept_rows(path: Path, columns: list[str], episodes: int, step: int | None = None) -> list[str]:
    """The lines of ``progress.csv`` that a run resumed at episode ``episodes`` keeps: exactly one
    complete row for each episode ``0 .. episodes - 1``, in order, the last one at ``step`` (the
    checkpoint's global step) where given. Rows after them were written after the checkpoint (the
    resumed run writes them again) and are dropped, partial or not; anything else (a missing, partial,
    repeated or stray row before the checkpoint, other columns) is a RunDirError saying which line:
    the checkpoint cannot tell which rows to believe, and a resumed log with a gap or a duplicate
    would no longer be the run's history."""
    if not path.is_file():
        raise RunDirError(
            path,
            f"is missing, but the checkpoint is at episode {episodes}: the log of episodes 0-{episodes - 1} is lost",
            _FRESH_FIX,
        )
    try:
        with path.open(newline="") as f:  # as written: csv's \r\n line ends kept, byte for byte
            text = f.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise RunDirError(path, f"cannot be read as text ({exc})", _FRESH_FIX) from None
    lines = text.splitlines(keepends=True)
    if not lines:
        raise RunDirError(path, f"is empty, but the checkpoint is at episode {episodes}", _FRESH_FIX)
    header = next(csv.reader(io.StringIO(lines[0])), [])
    if header != columns:
        raise RunDirError(
            path,
            f"has the columns {header[:4]}... ({len(header)}), not this run's {columns[:4]}... ({len(columns)}): "
            "it is not this run's log",
            _FRESH_FIX,
        )
    kept = lines[1 : episodes + 1]
    for i, line in enumerate(kept):
        where = f"line {i + 2}"
        cells = next(csv.reader(io.StringIO(line)), [])
        if not line.endswith("\n") or len(cells) != len(columns):
            raise RunDirError(
                path,
                f"{where} (episode {i} of the checkpoint's {episodes}) is incomplete: {len(cells)} of {len(columns)} cells",
                _FRESH_FIX,
            )
        try:
            values = [float(c) for c in cells]
        except ValueError:
            raise RunDirError(
                path, f"{where} (episode {i}) has a cell that is not a number: {line.strip()[:80]!r}", _FRESH_FIX
            ) from None
        if values[0] != i:
            what = (
                f"repeats episode {values[0]:g} (a duplicate or stray row)"
                if values[0] < i
                else f"is episode {values[0]:g}: episodes {i}-{values[0] - 1:g} are missing"
            )
            raise RunDirError(path, f"{where} should be episode {i} but {what}", _FRESH_FIX)
    if len(kept) < episodes:
        raise RunDirError(
            path,
            f"logs episodes 0-{len(kept) - 1} only, but the checkpoint is at episode {episodes}: "
            f"episodes {len(kept)}-{episodes - 1} are missing",
            _FRESH_FIX,
        )
    last = float(next(csv.reader(io.StringIO(kept[-1])))[1])
    if step is not None and last != step:
        raise RunDirError(
            path,
            f"line {episodes + 1} (episode {episodes - 1}) is at global_step {last:g}, but the checkpoint "
            f"is at {step}: the log is of another run, or was edited",
            _FRESH_FIX,
        )
    return kept
