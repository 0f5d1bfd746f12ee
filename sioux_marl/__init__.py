"""sioux_marl: joint traffic-signal control and vehicle routing with multi-agent deep RL over SUMO."""

from sioux_marl.scenario import available_scenarios, load_scenario

__version__ = "0.1.0"

__all__ = ["__version__", "available_scenarios", "load_scenario"]
