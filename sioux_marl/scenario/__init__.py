"""Scenarios as data: loading, validation, route-agent derivation, the relevance graph, and importing
any SUMO network with its demand (:mod:`.importer`)."""

from sioux_marl.scenario.loader import available_scenarios, load_scenario
from sioux_marl.scenario.model import OD, Relevance, Route, RouteAgent, Scenario, Signal

__all__ = ["OD", "Relevance", "Route", "RouteAgent", "Scenario", "Signal", "available_scenarios", "load_scenario"]
