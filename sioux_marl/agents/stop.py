"""How a training run stops: on request (SIGTERM, SIGINT, or its time limit) at a point it can resume
from, or when an env worker is lost (the trainer then restarts from its checkpoint)."""

from __future__ import annotations

import os
import signal
import threading
import time
import warnings
from pathlib import Path
from typing import Any

from sioux_marl.agents.checkpoints import CHECKPOINT, PREVIOUS, load_checkpoint
from sioux_marl.errors import EnvWorkerError, RecoveryWarning, TrainingStopped


class StopSignals:
    """While training: the first SIGTERM or SIGINT asks it to stop at the end of the current round of
    episodes (:attr:`name` is set; the loop then checkpoints and raises TrainingStopped), a second one
    stops it at once (KeyboardInterrupt; the work since the last checkpoint is lost).

    Why the end of the round, not of the current step: a checkpoint holds the nets, Adam and the RNGs,
    not the SUMO simulations, the LSTM states and the half-built batch of the episodes in flight;
    stopping mid-episode would need those saved too (SUMO's own saved state does not cover libsumo's
    RNG and routing state), or the resumed run would not be the uninterrupted one. So a stop waits at
    most for the rest of the current round (one episode per env) and loses nothing. A handler only
    sets a flag, and Python runs it between bytecodes, so no SUMO call is cut short either way.
    Handlers can only be set from the main thread: elsewhere the signals keep their own behaviour.
    """

    SIGNALS = (signal.SIGTERM, signal.SIGINT)

    def __init__(self, time_limit_s: float | None = None) -> None:
        self.name: str | None = None
        self._old: dict[int, Any] = {}
        self._limit = time_limit_s
        self._deadline = None if time_limit_s is None else time.monotonic() + time_limit_s

    def after_round(self, round_s: float) -> None:
        """Asks for a stop where one more round as long as the last (``round_s``) would end past the
        time limit: a batch scheduler's kill would lose that round, this stop loses nothing."""
        if self.name is None and self._deadline is not None and time.monotonic() + round_s > self._deadline:
            self.name = f"time_limit_s ({self._limit:g} s)"

    def __enter__(self) -> StopSignals:
        if threading.current_thread() is threading.main_thread():
            for sig in self.SIGNALS:
                self._old[sig] = signal.signal(sig, self._handle)
        return self

    def __exit__(self, *exc: object) -> None:
        for sig, old in self._old.items():
            signal.signal(sig, signal.SIG_DFL if old is None else old)  # None: set outside Python

    def _handle(self, signum: int, frame: Any) -> None:
        name = signal.Signals(signum).name
        if self.name is not None:
            raise KeyboardInterrupt(f"a second stop signal ({name}): stopped at once")
        self.name = name
        # os.write, not print: the handler may run inside a print of the main code (tqdm's bar)
        os.write(
            2,
            f"\nsioux-marl: {name}: stopping at the end of the current round of episodes, with a checkpoint "
            "(send it again to stop at once, losing the work since the last checkpoint)\n".encode(),
        )


class WorkerLost(Exception):
    """An env worker died or hung during the training loop: the run can restart from its checkpoint
    (unlike one lost while the vector env was being built, which would most likely fail again)."""

    def __init__(self, error: EnvWorkerError):
        super().__init__(str(error))
        self.error = error


class Restarts:
    """The restarts of the run in ``out`` after lost env workers: each goes on from the checkpoint on
    disk (or from the start, before the first), with a RecoveryWarning; at most ``retries`` of them."""

    def __init__(self, out: Path, retries: int):
        self.out, self.retries, self.count = out, retries, 0

    def restart(self, lost: WorkerLost, stop: StopSignals) -> tuple[dict[str, Any] | None, Path | None]:
        """The checkpoint to restart from after ``lost`` and its file (None, None: the start). Raises
        TrainingStopped where a stop was asked for, and the worker's error once past ``retries``."""
        on_disk = (self.out / CHECKPOINT).is_file() or (self.out / PREVIOUS).is_file()
        checkpoint, source = load_checkpoint(self.out) if on_disk else (None, None)
        if stop.name is not None:  # asked to stop anyway: what is on disk is where it stops
            episode, step = (checkpoint["episode"], checkpoint["global_step"]) if checkpoint else (0, 0)
            raise TrainingStopped(str(self.out), episode, step, stop.name, saved=False) from lost.error
        self.count += 1
        if self.count > self.retries:
            lost.error.add_note(
                f"the run gave up after {self.retries} restart(s) (worker_retries); its last "
                f"checkpoint stands: resume with 'sioux-marl train --resume {self.out}'"
            )
            raise lost.error from None
        since = f"its last checkpoint, at episode {checkpoint['episode']}" if checkpoint else "the start (no checkpoint yet)"
        warnings.warn(
            f"{lost.error}; restart {self.count} of at most {self.retries} (worker_retries): training goes on from {since}",
            RecoveryWarning,
            stacklevel=3,  # the caller of train()
        )
        return checkpoint, source
