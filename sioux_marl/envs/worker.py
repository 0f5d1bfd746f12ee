"""The worker process of :class:`~sioux_marl.envs.vector.VectorEnv` and what crosses its pipe.

Each worker owns one env (and so one libsumo simulation) and answers the parent's commands
("reset", "step", "metrics", "close") in order. Per-agent arrays travel as one array (:func:`pack`),
errors as their parts (:func:`sioux_marl.remote.pack_error`), so the parent re-raises them with their type.
"""

from __future__ import annotations

import os
import signal
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from sioux_marl.remote import pack_error

if TYPE_CHECKING:
    from sioux_marl.envs.sioux_env import SiouxParallelEnv


Sizes = list[tuple[str, int]]  # (agent, length of its array), in possible_agents order


def pack(parts: Mapping[str, Any], sizes: Sizes) -> np.ndarray | Mapping[str, Any]:
    """Per-agent arrays (observations, fingerprints) for the pipe. Usual case, every agent in order
    with an array of its own size: one array, which pickles 5-20x faster than one per agent.
    Anything else goes as it is, for the env to judge."""
    if (
        sizes
        and len(parts) == len(sizes)
        and all(
            agent == name and isinstance(p, np.ndarray) and p.shape == (n,) for (agent, p), (name, n) in zip(parts.items(), sizes)
        )
    ):
        return np.concatenate(list(parts.values()))
    return parts


def unpack(packed: np.ndarray | Mapping[str, Any], sizes: Sizes) -> Mapping[str, Any]:
    if not isinstance(packed, np.ndarray):
        return packed
    out, start = {}, 0
    for agent, size in sizes:  # views into the one array
        out[agent], start = packed[start : start + size], start + size
    return out


def array_sizes(env) -> tuple[Sizes, Sizes]:
    """Per agent: the length of its observation and of its fingerprint (its number of actions)."""
    agents = env.possible_agents
    return ([(a, int(env.observation_spaces[a].shape[0])) for a in agents], [(a, int(env.action_spaces[a].n)) for a in agents])


def allowed_cpus() -> list[int]:
    """The CPUs this process may run on: its affinity, or every CPU where the OS has none."""
    if hasattr(os, "sched_getaffinity"):
        return sorted(os.sched_getaffinity(0))
    return list(range(os.cpu_count() or 1))


def worker_cpus(n_envs: int) -> list[int] | None:
    """The CPU each worker is pinned to: this process's allowed CPUs in turn; None without affinity."""
    if not hasattr(os, "sched_setaffinity"):
        return None
    cpus = allowed_cpus()
    return [cpus[i % len(cpus)] for i in range(n_envs)]


def run_worker(index: int, conn: Any, make_env: Callable[[], SiouxParallelEnv], cpu: int | None = None) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is for the parent, which then closes us
    if cpu is not None:
        os.sched_setaffinity(0, {cpu})
    conn.send((True, "ready"))  # the parent waits for this: past here a SIGINT cannot kill us half-started
    env, error = None, None
    try:
        env = make_env()
        obs_sizes, fp_sizes = array_sizes(env)
    except Exception as exc:
        error = pack_error(exc)
    try:
        while True:
            cmd, data = conn.recv()
            if cmd == "close":
                break
            if error is not None:  # make_env failed: every call reports why
                conn.send((False, error))
                continue
            try:
                if cmd == "metrics":
                    reply: Any = env.episode_metrics()
                else:
                    if cmd == "step" and data[1] is not None:
                        env.set_fingerprints(unpack(data[1], fp_sizes))
                    obs, *rest = env.step(data[0]) if cmd == "step" else env.reset(seed=data)
                    reply = (pack(obs, obs_sizes), *rest)
            except Exception as exc:
                conn.send((False, pack_error(exc)))
            else:
                conn.send((True, reply))
    except (EOFError, OSError):  # the parent is gone
        pass
    finally:
        if env is not None:
            env.close()
        conn.close()
