"""Evaluation of any :class:`~sioux_marl.agents.policies.Policy` on held-out seeds (Table 2's metrics).

    results = evaluate(policy, partial(sioux_marl.parallel_env, "sioux_falls", mode="joint"), eval_seeds(10))
    summary = summarise(results)                 # mean and 95% CI (Student t) per metric
    write_report(summary, "runs/joint/evaluation.json")   # + evaluation.md, a Markdown table

Evaluation seeds are ``EVAL_SEED_BASE + i``; training seeds are always below ``EVAL_SEED_BASE``.
"""

from __future__ import annotations

import json
import math
import multiprocessing as mp
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from sioux_marl.agents.a2c import select_actions
from sioux_marl.agents.inputs import Inputs
from sioux_marl.agents.networks import ActorCritic
from sioux_marl.errors import ConfigError
from sioux_marl.scenario.identity import env_identity
from sioux_marl.version import ENV_ID

EVAL_SEED_BASE = 10_000_000
# Table 2's metrics, then Fig. 12's completion rate and Eq. 17's total reward: (key, Markdown header).
# Time loss and waiting time average over arrived trips only, so a gridlock that lets few vehicles
# arrive can look good on them; the delay of all trips (arrived, running and never inserted) and the
# backlog cannot be gamed that way.
METRICS = (("arrived", "arrived (veh)"), ("average_delay_s", "time loss (s)"), ("average_waiting_s", "waiting (s)"),
           ("average_delay_all_s", "delay, all trips (s)"), ("backlog", "backlog (veh)"), ("average_speed_m_s", "speed (m/s)"),
           ("average_queue_veh", "queue (veh)"), ("completion_rate", "completion"), ("total_reward", "total reward"))
# Two-sided 95% Student t quantiles t_{0.975, df}, df = 1..30; beyond, a Cornish-Fisher expansion.
_T975 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
         2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042)


def eval_seeds(n: int, start: int = 0) -> list[int]:
    return [EVAL_SEED_BASE + start + i for i in range(n)]


class MAA2CPolicy:
    """Trained MAA2C nets behind the Policy interface (load one with :func:`~sioux_marl.agents.maa2c.load_policy`).

    ``act`` carries the LSTM state through the episode, takes argmax (``greedy``) or sampled
    actions and passes the action probabilities to the env as next step's fingerprints.
    ``trained_steps`` is the control steps the nets were trained for (None where unknown).
    """

    name = "maa2c"

    def __init__(self, model: ActorCritic, agents: Sequence[str], greedy: bool = True, *, mode: str, scenario: str,
                 env_config: Mapping[str, Any] | None = None, trained_steps: int | None = None):
        self.model, self.agents, self.greedy = model.eval(), list(agents), greedy
        self.mode, self.scenario, self.env_config = mode, scenario, dict(env_config or {})
        self.trained_steps = trained_steps

    def reset(self, env, seed: int) -> None:
        if list(env.possible_agents) != self.agents:
            raise ConfigError("env", list(env.possible_agents), f"an env with the trained agents {self.agents}")
        self._inputs = Inputs(self.agents, env.observation_layout, env.action_spaces)
        self._state = self.model.zero_state(1)  # LSTM memory starts empty each episode
        self._rng = np.random.default_rng(seed)

    def act(self, observations: Mapping[str, np.ndarray], env) -> dict[str, int]:
        with torch.no_grad():
            logits, self._state = self.model.act(self._inputs.pack([observations]), self._state)
        actions, probs = select_actions(logits[:, 0], self._rng, self.greedy)
        env.set_fingerprints(self._inputs.fingerprints(probs)[0])
        return self._inputs.actions(actions)[0]


def play_episode(policy, env, seed: int) -> dict[str, float]:
    """One full episode of ``policy`` on ``env``: its seed, Eq. 17 total reward and the env's metrics."""
    obs, _ = env.reset(seed=seed)
    policy.reset(env, seed)
    total = 0.0
    while env.agents:
        obs, _, _, _, infos = env.step(policy.act(obs, env))
        total += sum(info["local_reward"] for info in infos.values())
    return {"seed": seed, "total_reward": total, **env.episode_metrics()}


def _episodes(policy, make_env: Callable, seeds: Sequence[int], progress: bool = False) -> list[dict[str, float]]:
    torch.set_num_threads(1)
    env = make_env()
    try:
        return [play_episode(policy, env, seed) for seed in tqdm(seeds, unit="ep", desc="evaluate", disable=not progress, dynamic_ncols=True)]
    finally:
        env.close()


def evaluate(policy, make_env: Callable, seeds: Sequence[int], workers: int = 1, progress: bool = False) -> list[dict[str, float]]:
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


def t_quantile_975(df: int) -> float:
    """The 97.5% quantile of Student's t with ``df`` degrees of freedom (two-sided 95% intervals)."""
    if df < 1:
        raise ValueError(f"degrees of freedom must be >= 1, got {df}")
    if df <= len(_T975):
        return _T975[df - 1]
    z = 1.959963984540054
    return (z + (z**3 + z) / (4 * df) + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * df**2)
            + (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / (384 * df**3))


def summarise(results: Sequence[Mapping[str, float]]) -> dict[str, dict[str, float | None]]:
    """Per metric: mean, sample std, 95% CI half-width ``t * std / sqrt(n)`` (None for n < 2) and n."""
    out = {}
    for key, _ in METRICS:
        values = np.array([r[key] for r in results if key in r], dtype=np.float64)
        if not len(values):
            continue
        n = len(values)
        std = float(values.std(ddof=1)) if n > 1 else None
        ci = t_quantile_975(n - 1) * std / math.sqrt(n) if n > 1 else None
        out[key] = {"mean": float(values.mean()), "std": std, "ci95": ci, "n": n}
    return out


def markdown_table(summaries: Mapping[str, Mapping[str, Mapping[str, float | None]]]) -> str:
    """A Table 2-like Markdown table, one row per label: ``mean ± 95% CI`` per metric."""
    keys = [(k, h) for k, h in METRICS if any(k in s for s in summaries.values())]
    lines = ["| policy | " + " | ".join(h for _, h in keys) + " |", "|---" * (len(keys) + 1) + "|"]
    for label, summary in summaries.items():
        cells = []
        for key, _ in keys:
            s = summary.get(key)
            cells.append("" if s is None else f"{s['mean']:.4g}" + ("" if s["ci95"] is None else f" ± {s['ci95']:.3g}"))
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def policy_about(policy: MAA2CPolicy, run_dir: str | Path) -> dict[str, Any]:
    """What an evaluation report records about the policy it evaluated (see :func:`write_report`)."""
    return {"run_dir": str(run_dir), "scenario": policy.scenario, "mode": policy.mode, "greedy": policy.greedy,
            "trained_steps": policy.trained_steps}


def write_report(summary: Mapping[str, Any], path: str | Path, results: Sequence[Mapping] = (), title: str = "evaluation",
                 label: str = "maa2c", about: Mapping[str, Any] | None = None, scenario: Any = None) -> tuple[Path, Path]:
    """Write ``summary`` (and the per-episode ``results``) as JSON to ``path`` and a Markdown table
    beside it (same name, ``.md``); returns both paths. ``about`` (e.g. the run, its mode and
    whether actions were greedy) goes into the JSON as fields, so that a reader need not parse the title.
    The JSON also records the env id (``env``) and, for ``scenario`` (default: ``about["scenario"]``),
    its ``scenario_hash``: numbers of another env version or scenario content do not compare."""
    about = dict(about or {})
    scenario = about.get("scenario") if scenario is None else scenario
    identity = {"env": ENV_ID} if scenario is None else env_identity(scenario)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # about's own "scenario" (the name or folder the run was given) wins over the scenario's name.
    report = {"title": title, **identity, **about, "summary": summary, "episodes": list(results)}
    path.write_text(json.dumps(report, indent=2))
    md = path.with_suffix(".md")
    n = max((s["n"] for s in summary.values()), default=0)
    md.write_text(f"## {title}\n\n{n} episodes, mean ± 95% CI (Student t)\n\n" + markdown_table({label: summary}))
    return path, md
