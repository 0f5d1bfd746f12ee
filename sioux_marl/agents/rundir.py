"""A training run's directory: ``checkpoint.pt`` (atomic), ``progress.csv`` and TensorBoard ``tb/``."""

from __future__ import annotations

import csv
import os
from pathlib import Path
from typing import Any

import numpy as np
import torch

from sioux_marl.errors import ConfigError

# Episode metrics logged per episode (the env's infos; Table 2's four first).
METRICS = ("arrived", "average_delay_s", "average_speed_m_s", "average_queue_veh", "departed", "completion_rate", "teleports")


def save_checkpoint(out: Path, args: Any, model: torch.nn.Module, optimizer: torch.optim.Optimizer, rng: np.random.Generator,
                    episode: int, step: int, wall_s: float) -> None:
    """Everything a resumed run needs, written to a temporary file and renamed (never half-written)."""
    state = {"args": args.to_dict(), "model": model.state_dict(), "optimizer": optimizer.state_dict(),
             "episode": episode, "global_step": step, "wall_s": wall_s,
             "torch_rng": torch.get_rng_state(), "numpy_rng": rng.bit_generator.state}
    tmp = out / "checkpoint.pt.tmp"
    torch.save(state, tmp)
    os.replace(tmp, out / "checkpoint.pt")


def read_checkpoint(run_dir: str | Path) -> dict[str, Any]:
    """The checkpoint of a run directory; a missing one is a ConfigError naming the directory."""
    path = Path(run_dir) / "checkpoint.pt"
    if not path.is_file():
        raise ConfigError("run_dir", str(run_dir), "a training run directory holding checkpoint.pt")
    return torch.load(path, weights_only=True, map_location="cpu")  # a GPU run's checkpoint loads anywhere


class RunLog:
    """``progress.csv`` (one row per episode) and, when available or asked for, TensorBoard ``tb/``."""

    def __init__(self, out: Path, agents: list[str], first_episode: int, tensorboard: bool | None):
        self.columns = ["episode", "global_step", "total_reward", *(f"reward/{a}" for a in agents), *METRICS,
                        "policy_loss", "value_loss", "entropy", "wall_s"]
        self._tb = None
        if tensorboard is not False:
            try:
                from torch.utils.tensorboard import SummaryWriter
            except ImportError:
                if tensorboard:
                    raise ConfigError("tensorboard", True, "False or None: tensorboard is not installed; "
                                      "pip install sioux-marl[tensorboard]") from None
            else:
                self._tb = SummaryWriter(str(out / "tb"), purge_step=first_episode or None)
        path = out / "progress.csv"
        kept = []  # on resume, drop rows written after the checkpoint: they will be trained again
        if first_episode and path.is_file():
            with path.open(newline="") as f:
                kept = [row for row in csv.DictReader(f) if int(row["episode"]) < first_episode]
        self._file = path.open("w", newline="")
        self._csv = csv.DictWriter(self._file, self.columns)
        self._csv.writeheader()
        self._csv.writerows(kept)

    def episode(self, episode: int, step: int, local: np.ndarray, metrics: dict, stats: dict, wall_s: float) -> None:
        row = {"episode": episode, "global_step": step, "total_reward": float(local.sum()),  # Eq. 17
               **{c: float(v) for c, v in zip(self.columns[3:], local)}, **{m: metrics[m] for m in METRICS}, **stats,
               "wall_s": round(wall_s, 3)}
        self._csv.writerow(row)
        self._file.flush()
        if self._tb is not None:
            for key, value in row.items():
                if key not in ("episode", "wall_s"):
                    self._tb.add_scalar(key, value, episode)

    def close(self) -> None:
        self._file.close()
        if self._tb is not None:
            self._tb.close()
