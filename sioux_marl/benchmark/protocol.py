"""The benchmark protocol: full episodes of any :class:`~sioux_marl.benchmark.policy.Policy` on the
held-out seeds, Table 2's metrics per episode.

    results = evaluate(policy, partial(sioux_marl.parallel_env, "sioux_falls", mode="joint"), eval_seeds(10))

Evaluation seeds are ``EVAL_SEED_BASE + i``; training seeds (:func:`~sioux_marl.agents.maa2c.train_seed`)
are always below ``EVAL_SEED_BASE``, so no learner ever trains on an evaluation episode.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor

from tqdm import tqdm

from sioux_marl.errors import ConfigError

EVAL_SEED_BASE = 10_000_000


def eval_seeds(n: int, start: int = 0) -> list[int]:
    return [EVAL_SEED_BASE + start + i for i in range(n)]


def play_episode(policy, env, seed: int) -> dict[str, float]:
    """One full episode of ``policy`` on ``env``: its seed, Eq. 17 total reward and the env's metrics."""
    obs, _ = env.reset(seed=seed)
    policy.reset(env, seed)
    total = 0.0
    while env.agents:
        obs, _, _, _, infos = env.step(policy.act(obs, env))
        total += sum(info["local_reward"] for info in infos.values())
    return {"seed": seed, "total_reward": total, **env.episode_metrics()}


@contextlib.contextmanager
def _one_torch_thread():
    """One torch thread while episodes play (idle OpenMP threads spin against SUMO), then the
    caller's count again. A policy that does not use torch has not imported it: nothing to set."""
    torch = sys.modules.get("torch")
    if torch is None:
        yield
        return
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def _episodes(policy, make_env: Callable, seeds: Sequence[int], progress: bool = False) -> list[dict[str, float]]:
    env = make_env()
    try:
        with _one_torch_thread():
            return [
                play_episode(policy, env, seed)
                for seed in tqdm(seeds, unit="ep", desc="evaluate", disable=not progress, dynamic_ncols=True)
            ]
    finally:
        env.close()


def evaluate(
    policy, make_env: Callable, seeds: Sequence[int], workers: int = 1, progress: bool = False
) -> list[dict[str, float]]:
    """One full episode per seed; per episode its seed, Eq. 17 total reward and the env's metrics.

    ``workers > 1`` splits the seeds over that many spawned processes (``policy`` and ``make_env``
    must pickle); each episode depends only on its seed, so the results do not depend on ``workers``.
    """
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ConfigError("workers", workers, "an integer >= 1")
    seeds = list(seeds)
    if workers == 1 or len(seeds) < 2:
        return _episodes(policy, make_env, seeds, progress)
    chunks = [seeds[i::workers] for i in range(min(workers, len(seeds)))]
    with ProcessPoolExecutor(len(chunks), mp_context=mp.get_context("spawn")) as pool:
        parts = list(pool.map(_episodes, [policy] * len(chunks), [make_env] * len(chunks), chunks))
    by_seed = {r["seed"]: r for part in parts for r in part}
    return [by_seed[s] for s in seeds]
