"""RLlib (Ray): the env as an RLlib ``MultiAgentEnv``, with a policy (RLModule) per agent group.

Extra: ``pip install sioux-marl[rllib]``. Usage::

    import ray
    from sioux_marl.integrations.rllib import ppo_config
    ray.init()                                               # or ray.init(address="auto") on a cluster
    algo = ppo_config("paper_example", num_env_runners=2, horizon_s=300).build_algo()
    print(algo.train()["env_runners"]["episode_return_mean"])

Spaces. RLlib takes per-agent spaces (``observation_spaces``/``action_spaces`` dicts), so agents
may differ; what must match is the spaces of the agents that share one RLModule. ``group_by``
picks the sharing: ``"prefix"`` (default) maps ``signal_*`` to module ``"signal"`` and ``route_*``
to ``"route"``, padding within each group (zeros for observations; a padded action ``a >= n`` is
mapped to the valid ``a % n``, since RLlib's default modules do not mask); ``"agent"`` gives every
agent its own module and its own, unpadded spaces (fully heterogeneous); ``"all"`` one module.

Each env runner is its own Ray worker process, so each has its own libsumo simulation. Env config
keys: ``scenario``, ``mode``, ``group_by``, plus any :func:`sioux_marl.parallel_env` config.
"""

from __future__ import annotations

from functools import cache, partial
from typing import Any

from sioux_marl.integrations import require
from sioux_marl.integrations.padding import Groups, PaddedParallelEnv, resolve_groups
from sioux_marl.scenario.model import agent_kind

ENV_NAME = "sioux_marl"


def map_by_prefix(agent_id: str, *args: Any, **kwargs: Any) -> str:
    """Policy mapping ``signal_4 -> "signal"``, ``route_2 -> "route"`` by kind (RLlib's mapping signature)."""
    return agent_kind(agent_id)


def map_per_agent(agent_id: str, *args: Any, **kwargs: Any) -> str:
    """Policy mapping: every agent its own module."""
    return agent_id


def map_to_one(agent_id: str, *args: Any, **kwargs: Any) -> str:
    """Policy mapping: one module ``"agents"`` for everyone (needs ``group_by="all"``)."""
    return "agents"


MAPPINGS = {"prefix": map_by_prefix, "agent": map_per_agent, "all": map_to_one}


@cache  # built once: every lookup (and pickle) must see the very same classes
def _build_env_class() -> type:
    require("ray.rllib", "rllib", "the RLlib env")
    from ray.rllib.env.multi_agent_env import MultiAgentEnv

    class SiouxMultiAgentEnv(MultiAgentEnv):
        """``sioux_marl.parallel_env`` under RLlib's multi-agent API (``env_config`` dict as kwargs)."""

        def __init__(self, config: dict[str, Any] | None = None):
            super().__init__()
            cfg = dict(config or {})  # RLlib passes an EnvContext (a dict with worker indices)
            scenario, mode = cfg.pop("scenario", "sioux_falls"), cfg.pop("mode", "joint")
            group_by = cfg.pop("group_by", "prefix")
            from sioux_marl.envs.sioux_env import parallel_env

            # Not reset here: RLlib resets before sampling, so no simulation starts on construction.
            self.env = PaddedParallelEnv(partial(parallel_env, scenario, mode, **cfg), groups=group_by, action_mask=None)
            self.possible_agents = list(self.env.possible_agents)
            self.agents = list(self.possible_agents)
            self.observation_spaces = {a: self.env.observation_space(a) for a in self.possible_agents}
            self.action_spaces = {a: self.env.action_space(a) for a in self.possible_agents}

        def reset(self, *, seed: int | None = None, options: dict | None = None):
            obs, infos = self.env.reset(seed=seed, options=options)
            self.agents = list(self.env.agents)
            return obs, infos

        def step(self, action_dict: dict[str, Any]):
            obs, rewards, terms, truncs, infos = self.env.step(action_dict)
            self.agents = list(self.env.agents)
            terms["__all__"], truncs["__all__"] = all(terms.values()), all(truncs.values())
            return obs, rewards, terms, truncs, infos

        def render(self) -> Any:
            return self.env.render()

        def close(self) -> None:
            self.env.close()

    SiouxMultiAgentEnv.__module__, SiouxMultiAgentEnv.__qualname__ = __name__, "SiouxMultiAgentEnv"
    return SiouxMultiAgentEnv


def make_env(env_config: dict[str, Any] | None = None) -> Any:
    """RLlib env creator (picklable, module level): builds a ``SiouxMultiAgentEnv``."""
    return __getattr__("SiouxMultiAgentEnv")(env_config)


def register(name: str = ENV_NAME) -> str:
    """Register the env with ``ray.tune`` under ``name`` (for ``config.environment(name)``); returns it."""
    require("ray", "rllib", "register()")
    from ray.tune.registry import register_env

    register_env(name, make_env)
    return name


def policies(scenario: Any = "sioux_falls", mode: str = "joint", group_by: Groups = "prefix") -> list[str]:
    """The module ids ``group_by`` gives for this scenario/mode (e.g. ``["signal", "route"]``)."""
    from sioux_marl.envs.sioux_env import parallel_env

    agents = parallel_env(scenario, mode).possible_agents
    return list(resolve_groups(group_by, agents))


def ppo_config(
    scenario: Any = "sioux_falls", mode: str = "joint", *, group_by: str = "prefix", num_env_runners: int = 2, **env_config: Any
) -> Any:
    """A ``PPOConfig`` (new API stack) over the registered env with one module per group.

    Tune further with the usual ``.training(...)``, ``.env_runners(...)``, ``.learners(...)`` calls.
    """
    require("ray.rllib", "rllib", "ppo_config()")
    from ray.rllib.algorithms.ppo import PPOConfig

    if group_by not in MAPPINGS:
        from sioux_marl.errors import ConfigError

        raise ConfigError("group_by", group_by, f"one of {sorted(MAPPINGS)}")
    config = {"scenario": scenario, "mode": mode, "group_by": group_by, **env_config}
    return (
        PPOConfig()
        .environment(register(), env_config=config)
        .env_runners(num_env_runners=num_env_runners)
        .multi_agent(policies=set(policies(scenario, mode, group_by)), policy_mapping_fn=MAPPINGS[group_by])
    )


def __getattr__(name: str) -> Any:
    if name == "SiouxMultiAgentEnv":
        cls = _build_env_class()
        globals()[name] = cls  # built once, so pickle-by-reference finds this very class
        return cls
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
