"""Parallel edges (two edges joining the same junctions, common in OpenStreetMap networks): the
importer writes routes as edges (scenario.json format 2), a routing agent chooses between the
parallel edges, and a route named by junctions alone across them is refused, saying why."""

import csv
import json
import shutil
import subprocess

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

import sioux_marl
from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.importer import import_network
from sioux_marl.sumo_bin import find_binary

pytestmark = pytest.mark.sumo

NODES = """<nodes>
  <node id="O" x="-200" y="0"/><node id="B" x="0" y="0" type="traffic_light"/>
  <node id="C" x="300" y="0" type="traffic_light"/><node id="D" x="500" y="0"/>
  <node id="N" x="0" y="200"/><node id="S" x="300" y="-200"/>
</nodes>"""
EDGES = """<edges>
  <edge id="OB" from="O" to="B" numLanes="1" speed="13.9"/>
  <edge id="BC" from="B" to="C" numLanes="1" speed="13.9"/>
  <edge id="BC_alt" from="B" to="C" numLanes="1" speed="13.9" shape="0,0 150,80 300,0"/>
  <edge id="CD" from="C" to="D" numLanes="1" speed="13.9"/>
  <edge id="NB" from="N" to="B" numLanes="1" speed="13.9"/>
  <edge id="CS" from="C" to="S" numLanes="1" speed="13.9"/>
</edges>"""
DEMAND = """<routes>
    <flow id="od" begin="0" end="600" vehsPerHour="600" from="OB" to="CD"/>
    <flow id="side" begin="0" end="600" vehsPerHour="300" from="NB" to="CS"/>
</routes>"""


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    root = tmp_path_factory.mktemp("parallel")
    (root / "n.nod.xml").write_text(NODES)
    (root / "n.edg.xml").write_text(EDGES)
    net = root / "par.net.xml"
    cmd = [find_binary("netconvert"), "-n", str(root / "n.nod.xml"), "-e", str(root / "n.edg.xml"), "-o", str(net)]
    subprocess.run(cmd, check=True, capture_output=True)
    (root / "day.rou.xml").write_text(DEMAND)
    import_network(net, [root / "day.rou.xml"], root / "scenario")
    return root / "scenario"


def test_routes_are_written_and_read_as_edges(folder):
    assert json.loads((folder / "scenario.json").read_text())["format"] == 2
    sc = sioux_marl.load_scenario(folder)
    od = next(o for o in sc.ods if (o.origin, o.destination) == ("O", "D"))
    assert sorted(r.edges for r in od.routes) == [("OB", "BC", "CD"), ("OB", "BC_alt", "CD")]
    assert {r.nodes for r in od.routes} == {("O", "B", "C", "D")}  # the same junctions, told apart by edge
    ra = next(r for r in sc.route_agents if r.od == od.index)
    assert (ra.upstream, ra.fork) == ("OB", "B")
    assert ("B", "C") not in sc.edge_between  # no single edge joins them
    env = sioux_marl.parallel_env(folder, horizon_s=100, render_mode="rgb_array")  # both kinds of agents
    env.reset(seed=0)
    assert env.render().shape[2] == 3 and len(env.possible_agents) == 4


def test_routing_agents_send_their_vehicles_down_the_parallel_edge_they_choose(folder):
    sc = sioux_marl.load_scenario(folder)
    # per routing agent (both ODs cross B -> C): parallel edge -> the action that chooses it
    via = {ra.agent_id: {sc.od(ra.od).routes[i].edges[1]: k for k, i in enumerate(ra.routes)} for ra in sc.route_agents}
    assert all(set(v) == {"BC", "BC_alt"} for v in via.values())
    parallel_api_test(sioux_marl.parallel_env(folder, mode="routing", horizon_s=100), num_cycles=20)
    for edge in ("BC", "BC_alt"):
        env = sioux_marl.parallel_env(folder, mode="routing", horizon_s=300, compliance=1.0)
        env.reset(seed=0)
        seen = np.zeros(2)
        while env.agents:
            env.step({a: via[a][edge] for a in env.agents})
            seen += env.sim.edge_counts(["BC", "BC_alt"])
        chosen, other = (0, 1) if edge == "BC" else (1, 0)
        assert seen[chosen] > 0 and seen[other] == 0, (edge, seen)
        assert env.episode_metrics()["arrived"] > 0


def test_a_route_named_by_junctions_across_parallel_edges_is_refused(folder, tmp_path):
    copy = shutil.copytree(folder, tmp_path / "by_nodes")
    spec = json.loads((copy / "scenario.json").read_text())
    for key in ("format", "source_routes", "source_begin_s"):  # format 1 names no route files either
        del spec[key]
    (copy / "scenario.json").write_text(json.dumps(spec))
    with pytest.raises(ScenarioError, match="route_edges column, which scenario.json format 2 reads"):
        sioux_marl.load_scenario(copy)
    rows = list(csv.DictReader((copy / "od.csv").open()))
    with (copy / "od.csv").open("w", newline="") as fh:
        w = csv.DictWriter(fh, [k for k in rows[0] if k != "route_edges"])
        w.writeheader()
        w.writerows({k: v for k, v in r.items() if k != "route_edges"} for r in rows)
    with pytest.raises(ScenarioError, match=r"parallel edges \['BC', 'BC_alt'\] join: give the route's edges"):
        sioux_marl.load_scenario(copy)
