"""Where training runs stand: ``sioux-marl runs DIR ...``.

    sioux-marl runs ~/sioux-runs/v1              # every run in the folder, one line each
    sioux-marl runs ~/sioux-runs/v1/joint_s2 --json

For each run directory (one named, or each one directly below a named folder): its mode and seed;
whether a process trains it now (the holder of its ``run.lock``, read from ``/proc/locks`` on Linux,
else the pid the lock file names, if that process lives); how far it is (control steps against
``total_steps``, episodes logged); the episode its checkpoint holds, checked as ``--resume`` checks
it (checksum, contents, env version; a bad newest checkpoint with a good previous one reports the
previous one; read again where a run in training is replacing it), so "stopped" means "resumes
from there"; the pace of its last episodes and the time left at that pace; the mean arrivals of
those episodes; and the evaluation files beside it. Nothing in the directories is written or
locked, so it is safe beside the runs it reports.
"""

from __future__ import annotations

import csv
import os
import time
import warnings
from pathlib import Path
from typing import Any

from sioux_marl.agents.checkpoints import CHECKPOINT, PREVIOUS, load_checkpoint
from sioux_marl.agents.maa2c_args import Args
from sioux_marl.agents.rundir import PROGRESS
from sioux_marl.agents.runlock import LOCK
from sioux_marl.errors import ConfigError, RecoveryWarning, RunDirError

WINDOW = 10  # episodes over which the pace and the arrivals are taken


def find_runs(paths: list[str | Path]) -> list[Path]:
    """The run directories named, or directly below the folders named (each holds ``args.json``)."""
    runs: list[Path] = []
    for path in map(Path, paths):
        if (path / "args.json").is_file():
            runs.append(path)
            continue
        if not path.is_dir():
            raise RunDirError(path, "does not exist", "name a run directory or a folder of run directories")
        below = sorted(p for p in path.iterdir() if (p / "args.json").is_file())
        if not below:
            raise RunDirError(path, "holds no training run (no args.json in it or in the folders directly below it)")
        runs.extend(below)
    return runs


def run_status(run_dir: str | Path, window: int = WINDOW) -> dict[str, Any]:
    """What :mod:`this module <sioux_marl.agents.runs_status>` reports of one run, as plain values."""
    run_dir = Path(run_dir)
    args = Args.load(run_dir)
    rows = _progress(run_dir)
    step = int(rows[-1]["global_step"]) if rows else 0
    status: dict[str, Any] = {
        "run": str(run_dir),
        "mode": args.mode,
        "seed": args.seed,
        "total_steps": args.total_steps,
        "global_step": step,
        "episodes_logged": len(rows),
        "holder_pid": holder_pid(run_dir),
        "evaluations": sorted(p.name for p in run_dir.glob("eval*.json")),
    }
    status.update(_checkpoint(run_dir, training=status["holder_pid"] is not None))
    recent = rows[-(window + 1) :]
    if len(recent) >= 2:
        seconds = recent[-1]["wall_s"] - recent[0]["wall_s"]
        steps = recent[-1]["global_step"] - recent[0]["global_step"]
        status["s_per_episode"] = seconds / (len(recent) - 1)
        status["steps_per_s"] = steps / seconds if seconds > 0 else None
    if rows:
        status["arrived_recent"] = sum(r["arrived"] for r in rows[-window:]) / len(rows[-window:])
    finished = step >= args.total_steps
    if status.get("steps_per_s") and not finished:
        status["left_s"] = (args.total_steps - step) / status["steps_per_s"]
    if status["holder_pid"] is not None:
        status["state"] = "training"
    else:
        status["state"] = "finished" if finished else "stopped" if status["checkpoint_episode"] is not None else "not resumable"
    return status


def holder_pid(run_dir: Path) -> int | None:
    """The pid of the process that holds ``run_dir``'s lock, or None; read only, never locking."""
    lock = run_dir / LOCK
    if not lock.is_file():
        return None
    try:
        table = Path("/proc/locks").read_text()
    except OSError:  # not Linux: trust the pid the holder wrote, if that process lives
        return _live_pid(lock)
    inode = str(lock.stat().st_ino)
    for line in table.splitlines():
        # "1: FLOCK  ADVISORY  WRITE <pid> <major>:<minor>:<inode> 0 EOF"; a waiter's line has "->" after
        # the number. Only the inode is compared: on overlay filesystems stat's device is not the lock's.
        fields = line.split()
        if len(fields) >= 6 and fields[1] == "FLOCK" and fields[5].rsplit(":", 1)[-1] == inode:
            return int(fields[4])
    return None


def _live_pid(lock: Path) -> int | None:
    try:
        pid = int(lock.read_text().strip())
        os.kill(pid, 0)
    except (ValueError, ProcessLookupError):
        return None
    except PermissionError:  # alive, another user's
        pass
    return pid


def _progress(run_dir: Path) -> list[dict[str, float]]:
    """The columns read here of each complete row of the run's log, as numbers."""
    path = run_dir / PROGRESS
    if not path.is_file():
        return []
    with path.open(newline="") as f:
        rows = [row for row in csv.DictReader(f) if row.get("wall_s")]  # a kill may leave half a last row
    try:
        return [{key: float(row[key]) for key in ("global_step", "arrived", "wall_s")} for row in rows]
    except (KeyError, TypeError, ValueError):
        raise RunDirError(path, "is not a training log: a row lacks a number in global_step, arrived or wall_s") from None


def _checkpoint(run_dir: Path, training: bool) -> dict[str, Any]:
    # A run in training may be replacing its checkpoint while it is read (the new sum is written just
    # before the new file is renamed in): what looks unusable then is read again before it is said.
    for attempt in range(3 if training else 1):
        if attempt:
            time.sleep(0.5)
        found = _read_checkpoint(run_dir)
        if found["checkpoint_episode"] is not None and not found["checkpoint_fallback"]:
            break
    return found


def _read_checkpoint(run_dir: Path) -> dict[str, Any]:
    if not any((run_dir / name).is_file() for name in (CHECKPOINT, PREVIOUS)):  # e.g. a finished run's small files
        return {"checkpoint_episode": None, "checkpoint": "none", "checkpoint_fallback": False}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RecoveryWarning)
        try:
            state, path = load_checkpoint(run_dir)
        except ConfigError as exc:
            why = exc.problem if isinstance(exc, RunDirError) else str(exc)
            return {"checkpoint_episode": None, "checkpoint": why, "checkpoint_fallback": False}
    fallback = any(issubclass(w.category, RecoveryWarning) for w in caught)
    said = f"{'the newest is unusable, ' if fallback else ''}{path.name} at episode {state['episode']}"
    return {"checkpoint_episode": state["episode"], "checkpoint": said, "checkpoint_fallback": fallback}


def _duration(seconds: float | None) -> str:
    if not seconds:
        return "-"
    minutes = round(seconds / 60)
    return f"{minutes // 60} h {minutes % 60:02d} min" if minutes >= 60 else f"{minutes} min"


def status_lines(statuses: list[dict[str, Any]], window: int = WINDOW) -> list[str]:
    """A table, one row per run, then what a checkpoint that cannot be resumed says and the command
    each stopped (or finished, unevaluated) run needs next."""
    header = ("run", "mode", "seed", "state", "control steps", "episodes", "checkpoint", "s/episode", "left")
    header += (f"arrived (last {window})", "evaluations")
    table = [header]
    for s in statuses:
        table.append(
            (
                s["run"],
                s["mode"],
                str(s["seed"]),
                f"training, pid {s['holder_pid']}" if s["state"] == "training" else s["state"],
                f"{s['global_step']:,}/{s['total_steps']:,} ({100 * s['global_step'] / s['total_steps']:.0f} %)",
                str(s["episodes_logged"]),
                "-" if s["checkpoint_episode"] is None else str(s["checkpoint_episode"]),
                f"{s['s_per_episode']:.1f}" if "s_per_episode" in s else "-",
                _duration(s.get("left_s")),
                f"{s['arrived_recent']:.0f}" if "arrived_recent" in s else "-",
                ", ".join(s["evaluations"]) or "-",
            )
        )
    widths = [max(len(row[i]) for row in table) for i in range(len(header))]
    lines = ["  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip() for row in table]
    for s in statuses:
        if s["checkpoint"] != "none" and (s["checkpoint_episode"] is None or s["checkpoint_fallback"]):
            lines.append(f"{s['run']}: checkpoint: {s['checkpoint']}")
        if s["state"] == "stopped":
            lines.append(f"resume: sioux-marl train --resume {s['run']}")
        elif s["state"] == "finished" and not s["evaluations"]:
            lines.append(f"evaluate: sioux-marl evaluate {s['run']} --episodes 10")
    return lines
