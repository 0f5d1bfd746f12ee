"""Where a benchmark's time goes: the trainer's parts (:class:`Clock`) and the CPUs' (:func:`cpu_seconds`)."""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable, Iterator

import psutil

from sioux_marl.agents.timing import PARTS


class Clock:
    """A :class:`~sioux_marl.agents.timing.Timer` that sums, per part, the wall time and this
    process's CPU time (all its threads). ``sync`` (e.g. ``torch.cuda.synchronize``) runs before a
    timed call ends, so a GPU's queued work counts where it was launched."""

    def __init__(self, sync: Callable[[], None] | None = None):
        self.total = dict.fromkeys(PARTS, 0.0)
        self.cpu = dict.fromkeys(PARTS, 0.0)
        self.sync = sync

    @contextlib.contextmanager
    def __call__(self, part: str, /) -> Iterator[None]:
        t0, c0 = time.perf_counter(), time.process_time()
        try:
            yield
        finally:
            if self.sync is not None:
                self.sync()
            self.total[part] += time.perf_counter() - t0
            self.cpu[part] += time.process_time() - c0


def cpu_seconds(pids: list[int], cpus: list[int]) -> tuple[float, float, float]:
    """(CPU time of the processes ``pids``, idle and total time of the CPUs ``cpus``), in seconds."""
    workers = sum(sum(psutil.Process(pid).cpu_times()[:2]) for pid in pids)  # user + system
    per_cpu = psutil.cpu_times(percpu=True)
    times = [per_cpu[c] for c in cpus]
    idle = sum(t.idle + getattr(t, "iowait", 0.0) for t in times)
    # Linux counts guest time in user time as well
    total = sum(sum(t) - getattr(t, "guest", 0.0) - getattr(t, "guest_nice", 0.0) for t in times)
    return workers, idle, total
