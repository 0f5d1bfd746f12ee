"""sioux_marl: joint traffic-signal control and vehicle routing with multi-agent deep RL over SUMO."""

from sioux_marl.envs.sioux_env import SiouxParallelEnv, env, parallel_env, raw_env
from sioux_marl.scenario import available_scenarios, load_scenario
from sioux_marl.version import __version__

__all__ = ["SiouxParallelEnv", "__version__", "available_scenarios", "env", "load_scenario", "parallel_env", "raw_env"]
