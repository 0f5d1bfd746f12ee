"""TorchRL and BenchMARL: the env under ``torchrl.envs.libs.pettingzoo.PettingZooWrapper``.

Extra: ``pip install sioux-marl[torchrl]`` (torchrl; BenchMARL for :func:`benchmarl_task`).

Groups. TorchRL stacks the agents of a group into one tensor, so their shapes must match. The
default ``group_by="prefix"`` makes two groups, ``"signal"`` and ``"route"`` (one per agent type, as
the names ``signal_<junction>`` / ``route_<k>`` say), padded within the group by
:class:`~sioux_marl.integrations.padding.PaddedParallelEnv`: observations zero-padded to the
group's longest, actions ``Categorical(max n)`` with the valid ones in ``(group, "action_mask")``
(a policy should sample with ``MaskedCategorical``; a padded action that reaches the env anyway is
mapped to ``a % n``). ``group_by="agent"`` gives one group per agent (no padding at all, one network
per agent); ``"all"`` one group ``"agents"`` padded to the largest agent.

Keys per group ``g``: ``(g, "observation")`` [n_agents, width], ``(g, "action_mask")`` [n_agents,
max n] bool, ``(g, "action")`` [n_agents], ``(g, "reward"|"done"|"terminated"|"truncated")``
[n_agents, 1], ``(g, "info", <metric>)`` [n_agents]; plus ``"state"`` (``env.state()``, for a
centralised critic) and the global ``"done"``. Usage::

    from sioux_marl.integrations.torchrl import torchrl_env
    env = torchrl_env("paper_example", horizon_s=300)
    data = env.rollout(10)          # random masked actions
    data["next", "signal", "observation"].shape   # torch.Size([10, 6, 48])

BenchMARL: ``SiouxMarlTask.PAPER_EXAMPLE.get_task({"horizon_s": 300})`` (or :func:`benchmarl_task`)
is a BenchMARL task usable with any discrete-action algorithm (MAPPO, IPPO, QMIX...); your own
scenario folder is ``SiouxMarlTask.FOLDER.get_task({"scenario": "my_city/"})``, or
``benchmarl_task("my_city/")``.
"""

from __future__ import annotations

from functools import cache, partial
from pathlib import Path
from typing import Any

from sioux_marl.errors import ConfigError
from sioux_marl.integrations import require
from sioux_marl.integrations.padding import Groups, PaddedParallelEnv

_TASKS = {"PAPER_EXAMPLE": "paper_example", "SIOUX_FALLS": "sioux_falls"}


def group_map(env: Any) -> dict[str, list[str]]:
    """The group map of a :func:`torchrl_env` (or of a padded PettingZoo env)."""
    return dict(env.group_map) if hasattr(env, "group_map") else dict(env.groups)


def torchrl_env(
    scenario: Any = "sioux_falls",
    mode: str = "joint",
    *,
    group_by: Groups = "prefix",
    return_state: bool = True,
    seed: int | None = None,
    device: Any = "cpu",
    **config: Any,
) -> Any:
    """A ``PettingZooWrapper`` over ``sioux_marl.parallel_env(scenario, mode, **config)``.

    Starts the simulation (TorchRL resets the env to build its info specs). TorchRL needs the
    same info keys at every step, so by default the infos carry no metrics (``info_metrics="none"``:
    ``local_reward`` and ``action_mask`` only); reading them at every step (``"step"``) made a
    rollout 1.2x as long (``python -m benchmarks.torchrl_overhead``). The episodes' metrics are in
    ``episode_log`` or ``episode_metrics()``.
    """
    require("torchrl", "torchrl", "torchrl_env()")
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper

    from sioux_marl.envs.sioux_env import parallel_env

    config.setdefault("info_metrics", "none")
    padded = PaddedParallelEnv(partial(parallel_env, scenario, mode, **config), groups=group_by, action_mask="info")
    # categorical_actions: integer actions (not one-hot), which is what the env takes.
    return PettingZooWrapper(
        padded, group_map=padded.groups, return_state=return_state, seed=seed, device=device, categorical_actions=True
    )


def benchmarl_task(scenario: str | Path = "paper_example", **config: Any) -> Any:
    """A BenchMARL ``TaskClass`` for ``scenario``; ``config`` = env config plus ``mode``/``group_by``.

    A bundled name gives its own task (``SiouxMarlTask.SIOUX_FALLS``); a scenario folder (one of
    yours, e.g. from ``sioux-marl scenario import``) gives ``SiouxMarlTask.FOLDER`` with the folder
    in its config. Anything else is an UnknownScenarioError (a ConfigError for a non-path), raised
    here rather than inside BenchMARL's workers."""
    from sioux_marl.scenario.scenario_json import resolve

    if not isinstance(scenario, str | Path):  # BenchMARL keeps the task's config, so it must be plain data
        raise ConfigError("scenario", scenario, "a bundled scenario name or a scenario folder (str or Path)")
    folder = resolve(scenario)
    member = next((name for name, bundled in _TASKS.items() if bundled == scenario), None)
    task_enum = __getattr__("SiouxMarlTask")
    if member is None:
        return task_enum.FOLDER.get_task({"scenario": str(folder), **config})
    return task_enum[member].get_task(config)


@cache  # built once: every lookup (and pickle) must see the very same classes
def _build_benchmarl_classes() -> dict[str, type]:
    # BenchMARL's Task is an Enum that must be subclassed at class-definition time, which needs
    # benchmarl imported: so the classes are built on first access (module __getattr__ below).
    require("benchmarl", "torchrl", "the BenchMARL task")
    from benchmarl.environments.common import Task
    from benchmarl.environments.pettingzoo.common import PettingZooClass

    class SiouxMarlTaskClass(PettingZooClass):
        """BenchMARL task over :func:`torchrl_env`. Config: env config, ``mode``, ``group_by``."""

        def get_env_fun(self, num_envs: int, continuous_actions: bool, seed: int | None, device: Any):
            # The env is not vectorised: BenchMARL wraps it in a SerialEnv/ParallelEnv of num_envs.
            cfg = dict(self.config)
            scenario = cfg.pop("scenario", _TASKS.get(self.name))
            if scenario is None:
                raise ConfigError("scenario", None, "a scenario folder in FOLDER's config, e.g. {'scenario': 'my_city/'}")
            return partial(torchrl_env, scenario, cfg.pop("mode", "joint"), seed=seed, device=device, **cfg)

        def supports_continuous_actions(self) -> bool:
            return False

        def supports_discrete_actions(self) -> bool:
            return True

        def has_state(self) -> bool:
            return True

        def has_render(self, env: Any) -> bool:
            return False  # rgb_array rendering needs matplotlib ([plot]) and is slow

        def max_steps(self, env: Any) -> int:
            base = getattr(env, "base_env", env)
            return int(base._env.unwrapped.config.num_steps)

        @staticmethod
        def env_name() -> str:
            return "sioux_marl"

    class SiouxMarlTask(Task):
        """BenchMARL tasks: the bundled scenarios, and ``FOLDER`` for any scenario folder named by
        its config's ``scenario`` key. ``get_task(config)`` needs no YAML file."""

        PAPER_EXAMPLE = None
        SIOUX_FALLS = None
        FOLDER = None

        @staticmethod
        def associated_class():
            return SiouxMarlTaskClass

        def get_task(self, config: dict[str, Any] | None = None):
            return SiouxMarlTaskClass(name=self.name, config=dict(config or {}))

    for cls in (SiouxMarlTaskClass, SiouxMarlTask):  # so pickle finds them via this module's __getattr__
        cls.__module__, cls.__qualname__ = __name__, cls.__name__
    return {"SiouxMarlTaskClass": SiouxMarlTaskClass, "SiouxMarlTask": SiouxMarlTask}


def __getattr__(name: str) -> Any:
    if name in ("SiouxMarlTask", "SiouxMarlTaskClass"):
        classes = _build_benchmarl_classes()
        globals().update(classes)  # built once; later lookups are plain module attributes
        return classes[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
