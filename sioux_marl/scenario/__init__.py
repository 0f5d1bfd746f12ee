"""Scenarios as data: loading, validation, route-agent derivation, the relevance graph, and importing
any SUMO network with its demand (:mod:`.importer`)."""

from sioux_marl.scenario.loader import load_scenario
from sioux_marl.scenario.model import OD, Relevance, Route, RouteAgent, Scenario, Signal
from sioux_marl.scenario.scenario_json import assets_root, available_scenarios

__all__ = ["OD", "Relevance", "Route", "RouteAgent", "Scenario", "Signal", "assets_root", "available_scenarios", "load_scenario"]
