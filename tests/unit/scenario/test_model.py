"""Agent ids and their kinds (no SUMO): minted and read back in one place, whatever the junction id."""

import pytest

import sioux_marl
from sioux_marl.integrations.padding import prefix_groups
from sioux_marl.integrations.rllib import map_by_prefix
from sioux_marl.scenario.model import agent_kind, route_agent_id, signal_agent_id


def test_an_ids_kind_is_read_back_whatever_its_junction_holds():
    cologne = signal_agent_id("cluster_1098574052_1098574061_247379905")
    assert agent_kind(cologne) == "signal" and agent_kind(route_agent_id(12)) == "route"
    assert prefix_groups([cologne, "signal_4", "route_1"]) == {"signal": [cologne, "signal_4"], "route": ["route_1"]}
    assert map_by_prefix(cologne) == "signal"  # was "signal_cluster_1098574052_1098574061", a group of its own
    with pytest.raises(ValueError, match="'vehicle_3' is not an agent id"):
        agent_kind("vehicle_3")


def test_the_env_says_each_agents_kind():
    env = sioux_marl.parallel_env("paper_example", mode="joint")
    assert env.agent_kinds == {a: ("signal" if a in env.scenario.signal_ids else "route") for a in env.possible_agents}
