"""Scenarios as data: loading, validation, route-agent derivation and the relevance graph."""

from sioux_marl.scenario.loader import available_scenarios, load_scenario
from sioux_marl.scenario.model import OD, Relevance, Route, RouteAgent, Scenario, Signal

__all__ = ["OD", "Relevance", "Route", "RouteAgent", "Scenario", "Signal", "available_scenarios", "load_scenario"]
