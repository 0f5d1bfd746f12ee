"""The trainer's timing hook: a :class:`Timer` is told which part of the loop each call belongs to.

:func:`~sioux_marl.agents.maa2c.run_episode` (and the rollout under it) runs every call of one part
inside ``with timer(part):``, the parts being

* ``"env"``: the VectorEnv's ``reset``, ``step_async`` and ``step_wait`` (SUMO, the env's own work,
  the transfers to and from the workers; with pipelining only the time the trainer is blocked);
* ``"act"``: the policy nets' forward when acting;
* ``"update"``: each update (forward, backward, per-net clipping, Adam step).

The default, :func:`no_timer`, does nothing. A benchmark passes one that sums the time per part
(``benchmarks/train_throughput.py``) instead of patching the trainer's functions.
"""

from __future__ import annotations

import contextlib
from contextlib import AbstractContextManager
from typing import Protocol

PARTS = ("env", "act", "update")


class Timer(Protocol):
    """``timer(part)`` is a context manager around one call of ``part`` (one of :data:`PARTS`)."""

    def __call__(self, part: str, /) -> AbstractContextManager[object]: ...


_UNTIMED = contextlib.nullcontext()  # stateless, so one serves every call


def no_timer(part: str, /) -> AbstractContextManager[object]:
    """The default :class:`Timer`: times nothing."""
    return _UNTIMED
