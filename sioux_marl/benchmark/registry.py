"""The baselines by name, each with the env mode and settings it needs: the fixed-time plan and
SUMO's actuated control run the signals inside SUMO (routing mode, everyone on the pre-defined
route), max-pressure acts for the signal agents, and so on. ``baseline:<name>`` names one wherever
a policy is named (``sioux-marl experiment table2``, ``compliance``, ``demand``)."""

from __future__ import annotations

from collections.abc import Callable

from sioux_marl.benchmark import baselines as bl

# name -> (env mode, env settings, policy factory)
BASELINES: dict[str, tuple[str, dict, Callable[[], object]]] = {
    "fixed_time": ("routing", {"signal_program": "fixed"}, bl.PredefinedRoutePolicy),
    "actuated": ("routing", {"signal_program": "actuated"}, bl.PredefinedRoutePolicy),
    "max_pressure": ("signal", {}, bl.MaxPressurePolicy),
    "longest_queue": ("signal", {}, bl.LongestQueuePolicy),
    "random_split": ("routing", {}, bl.RandomSplitPolicy),
    "travel_time": ("routing", {}, bl.TravelTimePolicy),
    "max_pressure+travel_time": ("joint", {}, lambda: bl.CombinedPolicy(bl.MaxPressurePolicy(), bl.TravelTimePolicy())),
}
