"""A training run's directory: ``args.json``, ``env.json``, ``checkpoint.pt`` (atomic), ``progress.csv``
and TensorBoard ``tb/``.

``env.json`` and the checkpoint's ``identity`` record the env version and scenario content hash the
run trained on (:func:`~sioux_marl.scenario.identity.env_identity`); ``args.json`` stays exactly
the :class:`Args`, so ``Args.from_dict`` can stay strict. :func:`read_checkpoint` refuses a
checkpoint of another identity with :class:`~sioux_marl.errors.EnvVersionError`, which stops both
evaluation and ``resume`` of it; a checkpoint that records none predates versioning: ``sioux_marl_v0``.
"""

from __future__ import annotations

import csv
import json
import os
from pathlib import Path
from typing import Any

import numpy as np
import torch

from sioux_marl.errors import ConfigError, EnvVersionError
from sioux_marl.scenario.identity import env_identity

# Episode metrics logged per episode (the env's infos; Table 2's four first).
METRICS = ("arrived", "average_delay_s", "average_speed_m_s", "average_queue_veh", "departed", "completion_rate", "teleports")
# What a checkpoint that records no identity was trained on: versions before ids were recorded.
UNVERSIONED_ENV = "sioux_marl_v0"


def write_run_record(out: Path, args: Any) -> None:
    """``args.json`` (the Args, loadable by ``Args.load``) and ``env.json`` (what the run trains on)."""
    (out / "args.json").write_text(json.dumps(args.to_dict(), indent=2))
    (out / "env.json").write_text(json.dumps(env_identity(args.scenario), indent=2))


def save_checkpoint(out: Path, args: Any, model: torch.nn.Module, optimizer: torch.optim.Optimizer, rng: np.random.Generator,
                    episode: int, step: int, wall_s: float) -> None:
    """Everything a resumed run needs, written to a temporary file and renamed (never half-written)."""
    state = {"args": args.to_dict(), "identity": env_identity(args.scenario), "model": model.state_dict(),
             "optimizer": optimizer.state_dict(), "episode": episode, "global_step": step, "wall_s": wall_s,
             "torch_rng": torch.get_rng_state(), "numpy_rng": rng.bit_generator.state}
    tmp = out / "checkpoint.pt.tmp"
    torch.save(state, tmp)
    os.replace(tmp, out / "checkpoint.pt")


def read_checkpoint(run_dir: str | Path) -> dict[str, Any]:
    """The checkpoint of a run directory; a missing one is a ConfigError naming the directory, one
    trained on another env version or scenario content an EnvVersionError (see :func:`check_identity`)."""
    path = Path(run_dir) / "checkpoint.pt"
    if not path.is_file():
        raise ConfigError("run_dir", str(run_dir), "a training run directory holding checkpoint.pt")
    state = torch.load(path, weights_only=True, map_location="cpu")  # a GPU run's checkpoint loads anywhere
    check_identity(state, path)
    return state


def check_identity(state: dict[str, Any], path: str | Path) -> None:
    """Refuse a checkpoint whose env id or scenario hash is not what its scenario gives today: its
    nets were fitted to another task (other signals, rewards or network), so evaluating them would
    report that task's policy as this one's, and resuming would mix the two."""
    current = env_identity(state["args"]["scenario"])
    recorded, note = state.get("identity"), ""
    if recorded is None:
        recorded = {"env": UNVERSIONED_ENV, "scenario": current["scenario"], "scenario_hash": None}
        note = f" (it records no env id: made before ids were recorded, so taken as {UNVERSIONED_ENV})"
    if (recorded.get("env"), recorded.get("scenario_hash")) != (current["env"], current["scenario_hash"]):
        raise EnvVersionError(str(path), recorded, current, note)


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
