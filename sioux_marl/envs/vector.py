"""N copies of the env, each in its own worker process (libsumo runs one simulation per process).

Usage::

    from functools import partial
    make = partial(sioux_marl.parallel_env, "paper_example", mode="joint", horizon_s=300)
    with VectorEnv(make, n_envs=2) as venv:                # make_env must be picklable
        obs, infos = venv.reset(seeds=[0, 1])              # lists: one dict per env
        obs, rewards, terms, truncs, infos = venv.step([{a: 0 for a in venv.possible_agents}] * 2)

All workers run each call concurrently. ``step_async(actions, envs=[...])`` starts some envs' step
and returns at once, ``step_wait(envs=[...])`` collects it: a trainer can act for one half of the
envs while the other half steps (:mod:`~sioux_marl.agents.maa2c` does). ``n_envs=1`` runs the env
in this process (no worker; its step runs in ``step_wait``), so it reproduces the plain env exactly.
Workers start with ``"spawn"`` by default (libsumo state never leaks through ``fork``): a script
needs the usual ``if __name__ == "__main__":`` guard.

``pin_cpus=True`` pins worker i to this process's i-th allowed CPU, cycling, so the kernel cannot
wake a worker on the parent's core and migrate it back; it is off by default, as MAA2C training
measured no gain from it (docs: performance), and two pinned runs on one machine need disjoint CPU
sets (``taskset``). Without CPU affinity (macOS, Windows) it does nothing.

An error in a worker is re-raised here with its type, message and attributes, the worker's
traceback as a note (:mod:`sioux_marl.remote`; one that cannot cross the pipe as a RuntimeError
naming its type); the worker stays usable, but the other envs did run the call (e.g. stepped). A worker that dies, or
sends nothing for ``step_timeout_s`` after a call was sent to it (default :data:`STEP_TIMEOUT_S`;
it is then killed: a hung SUMO, a stopped process), closes the vector env and raises
:class:`~sioux_marl.errors.EnvWorkerError` (a RuntimeError). Workers ignore SIGINT: Ctrl-C reaches the parent.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import time
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from sioux_marl.envs.worker import array_sizes, pack, run_worker, unpack, worker_cpus
from sioux_marl.errors import ConfigError, EnvWorkerError, InvalidActionError
from sioux_marl.remote import rebuild_error

if TYPE_CHECKING:
    from sioux_marl.envs.sioux_env import SiouxParallelEnv

__all__ = ["STEP_TIMEOUT_S", "VectorEnv"]

_POLL_S = 0.5  # how often a waiting parent checks that the worker is still alive
_JOIN_S = 5.0  # how long close() waits for a worker to shut SUMO down before terminating it
# Seconds a worker may take to answer one call before it is taken as hung: far above a Sioux Falls
# step (well under 1 s) or a reset (SUMO's start, seconds) even on a loaded machine, so only a
# worker that is stuck trips it, and still minutes, not the hours a frozen run would wait.
STEP_TIMEOUT_S = 300.0
# A worker's start (a fresh interpreter importing the package) gets at least this long: on a loaded
# machine or a cold file system it can take tens of seconds, which a timeout sized for steps must not trip.
_START_S = 60.0


class VectorEnv:
    """``n_envs`` envs from ``make_env``; every call takes and returns one item per env."""

    def __init__(
        self,
        make_env: Callable[[], SiouxParallelEnv],
        n_envs: int,
        start_method: str = "spawn",
        pin_cpus: bool = False,
        step_timeout_s: float | None = STEP_TIMEOUT_S,
    ):
        self._closed, self._procs, self._conns = True, [], []
        self._pending: set[int] = set()  # envs whose step was started and not yet collected
        self._sent_at: dict[int, float] = {}  # when each worker's outstanding call was sent: its deadline's start
        self._starting = False
        if step_timeout_s is not None and (
            isinstance(step_timeout_s, bool)
            or not isinstance(step_timeout_s, (int, float))
            or not step_timeout_s > 0
            or step_timeout_s == float("inf")
        ):
            raise ConfigError("step_timeout_s", step_timeout_s, "None or a finite number > 0 (s)")
        self.step_timeout_s = step_timeout_s
        if isinstance(n_envs, bool) or not isinstance(n_envs, int) or n_envs < 1:
            raise ConfigError("n_envs", n_envs, "an integer >= 1")
        if not isinstance(pin_cpus, bool):
            raise ConfigError("pin_cpus", pin_cpus, "True or False")
        if start_method not in mp.get_all_start_methods():
            raise ConfigError("start_method", start_method, f"one of {mp.get_all_start_methods()}")
        probe = make_env()  # no reset: starts no SUMO, only exposes agents, spaces and config
        self.n_envs = n_envs
        self.possible_agents: list[str] = list(probe.possible_agents)
        self.observation_layout = probe.observation_layout
        self.observation_spaces, self.action_spaces = probe.observation_spaces, probe.action_spaces
        self.config = probe.config
        self._obs_sizes, self._fp_sizes = array_sizes(probe)
        self._local = probe if n_envs == 1 else None
        # the CPU each worker is pinned to (None: not pinned, or no workers)
        self.worker_cpus = worker_cpus(n_envs) if pin_cpus and n_envs > 1 else None
        self._closed = False
        if n_envs == 1:
            return
        probe.close()
        ctx = mp.get_context(start_method)
        try:
            for i in range(n_envs):
                parent, child = ctx.Pipe()
                self._conns.append(parent)
                # daemon: workers die with the parent even if close() is never reached
                cpu = None if self.worker_cpus is None else self.worker_cpus[i]
                proc = ctx.Process(target=run_worker, args=(i, child, make_env, cpu), name=f"sioux_marl-vector-{i}", daemon=True)
                proc.start()  # pickles make_env under spawn/forkserver (a lambda fails here)
                self._procs.append(proc)
                self._sent_at[i] = time.monotonic()  # its "ready" counts against the timeout too
                child.close()  # only the worker holds its end, so its death shows here as EOF
            self._starting = True
            for i in range(n_envs):
                self._recv(i)  # "ready": the worker now ignores SIGINT
            self._starting = False
        except BaseException:
            self.close()
            raise

    @property
    def worker_pids(self) -> list[int]:
        """The worker processes' ids, env order (empty with ``n_envs=1``): to watch their CPU use."""
        return [proc.pid for proc in self._procs]

    def _died(self, index: int, hung: bool = False) -> EnvWorkerError:
        proc = self._procs[index]
        if hung:  # SIGKILL: a stopped (SIGSTOP) or wedged process ignores anything gentler
            proc.kill()
        proc.join(timeout=1.0)
        self.close()  # the other pipes may hold unread replies: this vector env cannot go on
        if not hung:
            reason = f"died with exit code {proc.exitcode}"
        elif self._starting:
            reason = (
                f"sent nothing for {max(self.step_timeout_s, _START_S):g} s at its start (step_timeout_s, at least "
                f"{_START_S:g} s), so it was taken as hung and killed"
            )
        else:
            reason = f"sent nothing for {self.step_timeout_s:g} s (step_timeout_s), so it was taken as hung and killed"
        return EnvWorkerError(index, proc.pid, reason)

    def _recv(self, index: int) -> tuple[bool, Any]:
        conn, proc = self._conns[index], self._procs[index]
        limit = self.step_timeout_s if self.step_timeout_s is None or not self._starting else max(self.step_timeout_s, _START_S)
        deadline = None if limit is None else self._sent_at.get(index, time.monotonic()) + limit
        try:
            while not conn.poll(_POLL_S if deadline is None else max(0.0, min(_POLL_S, deadline - time.monotonic()))):
                if not proc.is_alive():
                    raise self._died(index)
                if deadline is not None and time.monotonic() >= deadline:
                    raise self._died(index, hung=True)
            return conn.recv()
        except (EOFError, OSError):
            raise self._died(index) from None

    def _send(self, indices: Sequence[int], messages: Sequence[tuple[str, Any]]) -> None:
        try:
            for i, msg in zip(indices, messages):
                try:
                    self._conns[i].send(msg)
                except OSError:
                    raise self._died(i) from None
                self._sent_at[i] = time.monotonic()
        except BaseException:
            self.close()
            raise

    def _receive(self, indices: Sequence[int]) -> list[Any]:
        """Every reply of ``indices`` is read before any error is raised, so the pipes stay in step."""
        try:
            replies = [self._recv(i) for i in indices]
        except BaseException:  # e.g. Ctrl-C mid-call: unread replies would answer the next call
            self.close()
            raise
        for i, (ok, value) in zip(indices, replies):
            if not ok:
                raise rebuild_error(value, f"vector env worker {i}")
        return [value for _, value in replies]

    def _call(self, messages: Sequence[tuple[str, Any]]) -> list[Any]:
        """Send to every worker first, then receive from every one, so they all work concurrently."""
        everyone = range(self.n_envs)
        self._send(everyone, messages)
        return self._receive(everyone)

    def _open(self) -> None:
        if self._closed:
            raise RuntimeError("the vector env is closed")

    @staticmethod
    def _one_each(field: str, items: Sequence[Any] | None, n: int) -> None:
        if items is not None and len(items) != n:
            raise InvalidActionError(f"{field}: expected {n} items (one per env), got {len(items)}")

    def _idle(self, call: str) -> None:
        if self._pending:
            raise RuntimeError(f"{call}: envs {sorted(self._pending)} are still stepping; call step_wait first")

    def _envs(self, envs: Sequence[int] | None) -> list[int]:
        if envs is None:
            return list(range(self.n_envs))
        out = list(envs)
        if any(isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= i < self.n_envs for i in out) or len(
            set(out)
        ) != len(out):
            raise ConfigError("envs", envs, f"distinct env indices in [0, {self.n_envs - 1}]")
        return [int(i) for i in out]

    def reset(self, seeds: Sequence[int]) -> tuple[list[dict[str, np.ndarray]], list[dict[str, dict]]]:
        self._open()
        self._idle("reset")
        if len(seeds) != self.n_envs:
            raise ConfigError("seeds", seeds, f"{self.n_envs} seeds, one per env")
        if self._local is not None:
            obs, infos = self._local.reset(seed=seeds[0])
            return [obs], [infos]
        replies = self._call([("reset", seed) for seed in seeds])
        return [unpack(o, self._obs_sizes) for o, _ in replies], [infos for _, infos in replies]

    def step(
        self, actions: Sequence[Mapping[str, int]], fingerprints: Sequence[Mapping[str, np.ndarray] | None] | None = None
    ) -> tuple[list[dict], list[dict], list[dict], list[dict], list[dict]]:
        self.step_async(actions, fingerprints)
        return self.step_wait()

    def step_async(
        self,
        actions: Sequence[Mapping[str, int]],
        fingerprints: Sequence[Mapping[str, np.ndarray] | None] | None = None,
        envs: Sequence[int] | None = None,
    ) -> None:
        """Start stepping ``envs`` (indices; None: all) with one action dict (and fingerprints) each."""
        self._open()
        envs = self._envs(envs)
        self._one_each("actions", actions, len(envs))
        self._one_each("fingerprints", fingerprints, len(envs))
        if busy := sorted(self._pending & set(envs)):
            raise RuntimeError(f"step_async: envs {busy} are still stepping; call step_wait first")
        fps = fingerprints or [None] * len(envs)
        if self._local is not None:
            self._local_step = (actions[0], fps[0])
        else:
            self._send(envs, [("step", (a, None if fp is None else pack(fp, self._fp_sizes))) for a, fp in zip(actions, fps)])
        self._pending.update(envs)

    def step_wait(self, envs: Sequence[int] | None = None) -> tuple[list[dict], list[dict], list[dict], list[dict], list[dict]]:
        """The step results of ``envs`` (None: all), started by :meth:`step_async`, in that order."""
        self._open()
        envs = self._envs(envs)
        if idle := sorted(set(envs) - self._pending):
            raise RuntimeError(f"step_wait: envs {idle} are not stepping; call step_async first")
        self._pending.difference_update(envs)
        if self._local is not None:
            actions, fp = self._local_step
            if fp:
                self._local.set_fingerprints(fp)
            return tuple([part] for part in self._local.step(actions))  # type: ignore[return-value]
        replies = self._receive(envs)
        obs, rewards, terms, truncs, infos = (list(part) for part in zip(*replies))
        return [unpack(o, self._obs_sizes) for o in obs], rewards, terms, truncs, infos

    def episode_metrics(self) -> list[dict[str, float]]:
        self._open()
        self._idle("episode_metrics")
        if self._local is not None:
            return [self._local.episode_metrics()]
        return self._call([("metrics", None)] * self.n_envs)

    def close(self) -> None:
        """Idempotent. Asks each worker to close its SUMO; terminates those that do not exit in time."""
        if self._closed:
            return
        self._closed = True
        if self._local is not None:
            self._local.close()
        for conn in self._conns:
            with contextlib.suppress(OSError):  # already dead
                conn.send(("close", None))
        for proc in self._procs:
            proc.join(timeout=_JOIN_S)
            if proc.is_alive():
                proc.terminate()
                proc.join(timeout=1.0)
            if proc.is_alive():  # a stopped process (SIGSTOP) keeps SIGTERM pending; SIGKILL still ends it
                proc.kill()
                proc.join(timeout=1.0)
        for conn in self._conns:
            conn.close()

    def __enter__(self) -> VectorEnv:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        with contextlib.suppress(Exception):  # at interpreter exit what close() needs may be gone
            self.close()
