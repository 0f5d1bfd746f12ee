"""A traffic light joined over several junctions (``netgenerate --tls.join``) is one signal agent
that controls every link of every junction it covers, is related to its neighbours through any of
its junctions, and runs as any other light: the PettingZoo API test, max-pressure, rendering."""

import subprocess

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

import sioux_marl
from sioux_marl.benchmark.registry import BASELINES
from sioux_marl.scenario.importer import import_network
from sioux_marl.sumo_bin import find_binary

pytestmark = pytest.mark.sumo

# Three rows of four junctions 18 m apart: --tls.join makes one light of each row.
DEMAND = """<routes>
    <flow id="we0" begin="0" end="600" vehsPerHour="300" from="left0A0" to="D0right0"/>
    <flow id="ew2" begin="0" end="600" vehsPerHour="300" from="right2D2" to="A2left2"/>
    <flow id="ns1" begin="0" end="600" vehsPerHour="200" from="top1B2" to="B0bottom1"/>
    <flow id="diag" begin="0" end="600" vehsPerHour="200" from="left0A0" to="C2top2"/>
</routes>
"""
ROWS = [tuple(f"{c}{r}" for c in "ABCD") for r in range(3)]


@pytest.fixture(scope="module")
def joined(tmp_path_factory):
    root = tmp_path_factory.mktemp("joined")
    net = root / "joined.net.xml"
    subprocess.run(
        [find_binary("netgenerate"), "--grid", "--grid.x-number", "4", "--grid.y-number", "3", "--grid.x-length", "18",
         "--grid.y-length", "120", "--grid.attach-length", "100", "-j", "traffic_light", "--tls.join",
         "--default.lanenumber", "1", "-o", str(net)],
        check=True, capture_output=True,
    )  # fmt: skip
    (root / "day.rou.xml").write_text(DEMAND)
    report = import_network(net, [root / "day.rou.xml"], root / "scenario")
    return root / "scenario", report


def test_one_agent_per_joined_light_covering_its_junctions(joined):
    folder, report = joined
    sc = sioux_marl.load_scenario(folder)
    assert [s.junctions for s in sc.signals] == ROWS
    assert [s.agent_id for s in sc.signals] == [f"signal_joinedS_{'_'.join(row)}" for row in ROWS]
    assert all(len(s.link_lanes) == 64 for s in sc.signals)  # every link of its four junctions
    assert report["signals"]["controlled"] == [s.junction for s in sc.signals]
    a, b, c = (s.agent_id for s in sc.signals)
    assert sc.relevance.signal_signal == {a: (b,), b: (a, c), c: (b,)}  # rows are neighbours, not themselves
    owner = {n: s.agent_id for s in sc.signals for n in s.junctions}
    at_lights = [ra for ra in sc.route_agents if ra.fork in owner]
    assert at_lights
    for ra in at_lights:  # an RA forking inside a row meets that row's one light at distance 0
        named = dict(sc.relevance.route_signal[ra.agent_id])
        assert set(named) <= {a, b, c} and named[owner[ra.fork]] == 0


def test_a_joined_light_runs_as_any_other(joined, tmp_path):
    folder, _ = joined
    parallel_api_test(sioux_marl.parallel_env(folder, horizon_s=100), num_cycles=20)
    mode, settings, factory = BASELINES["max_pressure"]
    env = sioux_marl.parallel_env(folder, mode=mode, horizon_s=600, **settings)
    policy = factory()
    obs, _ = env.reset(seed=0)
    policy.reset(env, 0)
    phases = {a: set() for a in env.agents}
    while env.agents:
        actions = policy.act(obs, env)
        for agent, phase in actions.items():
            phases[agent].add(phase)
        obs, *_ = env.step(actions)
    assert env.episode_metrics()["arrived"] > 0 and all(len(p) > 1 for p in phases.values())  # it switches phases
    frame = sioux_marl.parallel_env(folder, horizon_s=100, render_mode="rgb_array")
    frame.reset(seed=0)
    image = frame.render()
    assert image.shape[2] == 3 and np.asarray(image).std() > 0
