"""Reading a scenario's network: the checks every reader gets, on hand-written nets."""

import pytest

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.net_file import read_network


def _edge(edge_id, a, b):
    lane = f'<lane id="{edge_id}_0" index="0" speed="10" length="100" shape="0,0 100,0"/>'
    return f'<edge id="{edge_id}" from="{a}" to="{b}">{lane}</edge>'


def _net(tmp_path, *edges):
    junctions = "".join(
        f'<junction id="{j}" type="priority" x="{x}" y="0" incLanes="" intLanes="" shape=""/>' for j, x in (("a", 0), ("b", 100))
    )
    path = tmp_path / "n.net.xml"
    path.write_text(f'<net version="1.16">{"".join(edges)}{junctions}</net>')
    return path


def test_the_network_and_the_edge_between_each_junction_pair(tmp_path):
    net, between = read_network(_net(tmp_path, _edge("ab", "a", "b"), _edge("ba", "b", "a")))
    assert between == {("a", "b"): ("ab",), ("b", "a"): ("ba",)}
    assert sorted(e.getID() for e in net.getEdges()) == ["ab", "ba"]


def test_parallel_edges_are_all_kept_in_id_order(tmp_path):
    _, between = read_network(_net(tmp_path, _edge("ab2", "a", "b"), _edge("ab", "a", "b")))
    assert between == {("a", "b"): ("ab", "ab2")}


def test_a_network_without_edges_is_a_scenario_error(tmp_path):
    with pytest.raises(ScenarioError, match="it has no edges"):
        read_network(_net(tmp_path))


def test_a_missing_or_unreadable_file_is_a_scenario_error(tmp_path):
    with pytest.raises(ScenarioError, match="file not found"):
        read_network(tmp_path / "none.net.xml")
    (tmp_path / "bad.net.xml").write_text("<net><edge")
    with pytest.raises(ScenarioError, match="not a readable SUMO network"):
        read_network(tmp_path / "bad.net.xml")
