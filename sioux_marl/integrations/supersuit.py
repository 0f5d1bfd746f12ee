"""SuperSuit: parameter-sharing vector envs (every agent of every env copy is one sub-env).

Extra: ``pip install sioux-marl[supersuit]``. SuperSuit's ``pettingzoo_env_to_vec_env_v1`` needs
identical spaces for all agents, so the env is wrapped in
:class:`~sioux_marl.integrations.padding.PaddedParallelEnv` with one group: observations
zero-padded to the longest agent's, actions ``Discrete(max n)`` where a padded action ``a >= n``
is mapped to the valid ``a % n``, and the valid actions in ``infos[i]["action_mask"]`` (int8).
SuperSuit's own ``pad_observations_v0`` / ``pad_action_space_v0`` also work on the env
(:func:`supersuit_padded`); they map invalid actions to 0 and give no mask.

Usage::

    from sioux_marl.integrations.supersuit import vec_env
    venv = vec_env("paper_example", num_envs=2, horizon_s=300)     # 2 processes, 2 x 9 sub-envs
    obs, infos = venv.reset(seed=0)                                 # obs: (18, 58)
    obs, rewards, terms, truncs, infos = venv.step(venv.action_space.sample())
    venv.close()

``num_cpus`` (default ``num_envs``) sets the worker processes: each env copy then runs in its own
process (SuperSuit's ``ProcConcatVec``) with its own libsumo simulation; ``num_cpus=0`` keeps all
copies in this process (copies after the first fall back to TraCI). SuperSuit starts workers with
multiprocessing's default method (``fork`` on Linux); each worker builds a fresh env from the
pickled factory. Copy ``i`` of ``reset(seed=s)`` gets seed ``s + i``.
"""

from __future__ import annotations

import weakref
from typing import Any, Literal

from sioux_marl.integrations import require
from sioux_marl.integrations.padding import PaddedParallelEnv, padded_parallel_env


def _supersuit() -> Any:
    return require("supersuit", "supersuit", "sioux_marl.integrations.supersuit")


def markov_vec_env(
    scenario: Any = "sioux_falls", mode: str = "joint", *, action_mask: Literal["info"] | None = "info", **config: Any
) -> Any:
    """One env as a gymnasium ``VectorEnv`` of its agents (``supersuit.pettingzoo_env_to_vec_env_v1``)."""
    ss = _supersuit()
    return ss.pettingzoo_env_to_vec_env_v1(padded_parallel_env(scenario, mode, groups="all", action_mask=action_mask, **config))


def vec_env(
    scenario: Any = "sioux_falls",
    mode: str = "joint",
    *,
    num_envs: int = 2,
    num_cpus: int | None = None,
    base_class: str = "gymnasium",
    action_mask: Literal["info"] | None = "info",
    **config: Any,
) -> Any:
    """``num_envs`` env copies x agents as one vector env (``supersuit.concat_vec_envs_v1``).

    ``base_class``: ``"gymnasium"`` or ``"stable_baselines3"`` (SuperSuit's choices). Sub-env
    ``k * n_agents + j`` is agent ``possible_agents[j]`` of copy ``k``.
    """
    ss = _supersuit()
    markov = markov_vec_env(scenario, mode, action_mask=action_mask, **config)
    cpus = num_envs if num_cpus is None else num_cpus
    # SuperSuit runs everything in-process for num_cpus <= 1; above, it splits the copies evenly
    # over min(num_cpus, num_envs) processes, so num_cpus == num_envs gives one process per copy.
    venv = ss.concat_vec_envs_v1(markov, num_envs, num_cpus=cpus, base_class=base_class)
    _fix_proc_vec(getattr(venv, "venv", venv))  # the SB3 wrapper keeps SuperSuit's env in .venv
    if base_class == "stable_baselines3":
        _fix_sb3_seed(venv)
    return venv


def _fix_sb3_seed(venv: Any) -> None:
    """SuperSuit's SB3 wrapper (3.11) passes ``seed`` to an env that has no such method (an
    AttributeError as soon as an SB3 model is given ``seed=``) and resets unseeded. As SB3's own
    vector envs do, the seed is kept for the next ``reset``, which passes it on (copy ``i`` gets
    seed ``s + i``); ``seed`` returns it once per sub-env."""

    class _SB3VecEnvWrapper(type(venv)):  # same layout, two methods changed: safe to swap __class__
        def seed(self, seed: int | None = None) -> list[int | None]:
            self._next_seed = seed
            return [seed] * self.num_envs

        def reset(self, seed: int | None = None, options: dict | None = None):
            if seed is not None:
                self._next_seed = seed
            observations, self.reset_infos = self.venv.reset(seed=self._next_seed, options=options)
            self._next_seed = None
            return observations

    venv.__class__ = _SB3VecEnvWrapper
    venv._next_seed = None


def _fix_proc_vec(venv: Any) -> None:
    """Two fixes to SuperSuit's ProcConcatVec (3.11), applied in place when ``venv`` is one.

    Its ``reset`` returns the workers' compressed ``(index, info)`` lists instead of one info per
    sub-env, and its non-daemon workers block the interpreter's exit (a hang) when a script
    fails before ``close()``: a finalizer closes them, also at exit.
    """
    from supersuit.vector.multiproc_vec import ProcConcatVec, decompress_info

    if not isinstance(venv, ProcConcatVec):
        return

    class _ProcConcatVec(type(venv)):  # same layout, one method changed: safe to swap __class__
        def reset(self, seed: int | None = None, options: dict | None = None):
            obs, compressed = super().reset(seed=seed, options=options)
            return obs, decompress_info(self.num_envs, self.idx_starts, compressed)

    venv.__class__ = _ProcConcatVec
    weakref.finalize(venv, _shutdown, list(venv.pipes), list(venv.procs))


def _shutdown(pipes: list[Any], procs: list[Any]) -> None:
    for pipe, proc in zip(pipes, procs):
        try:
            if proc.is_alive():
                pipe.send(("close", None))  # what ProcConcatVec.close sends: the worker exits
        except OSError:
            pass
    for proc in procs:
        proc.join(5)
        if proc.is_alive():
            proc.kill()
            proc.join(1)


def supersuit_padded(env: Any) -> Any:
    """SuperSuit's own padding wrappers applied to a sioux_marl env (invalid actions -> action 0)."""
    ss = _supersuit()
    return ss.pad_action_space_v0(ss.pad_observations_v0(env))


__all__ = ["PaddedParallelEnv", "markov_vec_env", "supersuit_padded", "vec_env"]
