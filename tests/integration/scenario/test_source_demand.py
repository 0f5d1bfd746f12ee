"""An imported network's own route files, replayed: the env runs them as SUMO alone does.

The network is the bundled worked example; its demand is written here with what the OD model
cannot keep: flows, a trip with a ``via``, depart lanes, positions and speeds, two vTypes, and
departures every few seconds rather than per period."""

import filecmp
import json
import shutil

import pytest

import sioux_marl
from sioux_marl.benchmark import RandomPolicy, play_episode
from sioux_marl.envs.config import EnvConfig
from sioux_marl.errors import ConfigError, ScenarioError
from sioux_marl.scenario.identity import env_identity, scenario_hash
from sioux_marl.scenario.importer import import_network
from sioux_marl.scenario.scenario_json import assets_root
from sioux_marl.sim import Simulation

pytestmark = pytest.mark.sumo

NET = assets_root() / "paper_example" / "network.net.xml"
T0 = 25_200
ROUTE3 = ("O1_1", "1_4", "4_5", "5_6", "6_D1")
DEMAND = f"""<routes>
    <vType id="pkw" vClass="passenger" length="4.3" maxSpeed="20"/>
    <vType id="lkw" vClass="truck" length="12" accel="1.1"/>
    <routeDistribution id="alts">
        <route edges="O1_1 1_2 2_3 3_6 6_D1" probability="3"/>
        <route edges="O1_1 1_4 4_5 5_6 6_D1" probability="1"/>
    </routeDistribution>
    <flow id="f0" begin="{T0}" end="{T0 + 1800}" period="7" route="alts" type="pkw" departLane="random" departSpeed="max"/>
    <flow id="f1" begin="{T0 + 300}" end="{T0 + 1500}" vehsPerHour="400" from="O2_2" to="6_D1" type="lkw"/>
    <flow id="f2" begin="{T0 + 60}" end="{T0 + 2400}" probability="0.05" from="O2_2" to="6_D1" departPos="random"/>
    <trip id="t0" depart="{T0 + 10}" from="O2_2" to="6_D1" via="2_5" type="pkw"/>
    <vehicle id="v0" depart="{T0 + 20}" departLane="1"><route edges="O2_2 2_5 5_6 6_D1"/></vehicle>
</routes>
"""
HORIZON_S = 3600


@pytest.fixture(scope="module")
def replayed(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("replay")
    routes = tmp / "day.rou.xml"
    routes.write_text(DEMAND)
    out = tmp / "replayed"
    import_network(NET, [routes], out, end=T0 + HORIZON_S)
    return out, routes


def sumo_alone(routes, seed):
    """SUMO on the source files with the env's options, the network's own programs."""
    sim = Simulation("libsumo")
    sim.start(NET, [routes], seed=seed, time_to_teleport=EnvConfig().time_to_teleport_s, options=("--begin", str(T0)))
    run = sim.advance([()] * HORIZON_S, [])
    trips = sim.trip_stats()
    sim.close()
    return run.departed, trips.count, trips.time_loss_mean, trips.waiting_time_mean


def test_the_import_copies_the_route_files_and_replays_them_by_default(replayed):
    out, routes = replayed
    spec = json.loads((out / "scenario.json").read_text())
    assert spec["source_routes"] == ["routes/day.rou.xml"] and spec["source_begin_s"] == T0
    assert filecmp.cmp(routes, out / "routes" / "day.rou.xml", shallow=False)
    env = sioux_marl.parallel_env(out)
    assert env.config.demand_model == "source" and env_identity(env) == env_identity(out)
    env.close()


@pytest.mark.parametrize("seed", [0, 7])
def test_with_the_networks_programs_and_no_compliance_the_env_is_sumo_alone(replayed, seed):
    out, routes = replayed
    env = sioux_marl.parallel_env(out, mode="routing", signal_program="network", compliance=0.0)
    m = play_episode(RandomPolicy(), env, seed)
    env.close()
    departed, arrived, time_loss, waiting = sumo_alone(routes, seed)
    assert m["departed"] == departed and m["arrived"] == arrived > 300
    assert m["average_delay_s"] == pytest.approx(time_loss, rel=1e-12)
    assert m["average_waiting_s"] == pytest.approx(waiting, rel=1e-12)


def test_the_routing_agents_reroute_the_replayed_vehicles_of_their_od(replayed):
    out, _ = replayed
    env = sioux_marl.parallel_env(out, mode="routing")
    route_1 = next(ra for ra in env.scenario.route_agents if ra.upstream == "O1_1")
    choice = next(k for k, r in enumerate(route_1.routes) if env.scenario.od(route_1.od).routes[r].edges == ROUTE3)
    obs, _ = env.reset(seed=3)
    api = env.unwrapped._sim.api
    for _ in range(120):
        obs, *_ = env.step({a: choice if a == route_1.agent_id else 0 for a in env.agents})
    past_fork = [v for v in api.vehicle.getIDList() if v.startswith("f0.") and api.vehicle.getRouteIndex(v) > 0]
    assert len(past_fork) > 10
    assert all(tuple(api.vehicle.getRoute(v)) == ROUTE3 for v in past_fork)  # the file drew route 3 for 1 in 4
    env.close()


def test_compliance_is_drawn_per_vehicle_and_a_seed_replays_the_same_episode(replayed):
    out, _ = replayed
    env = sioux_marl.parallel_env(out, mode="routing", compliance=0.5)
    first = play_episode(RandomPolicy(), env, 11)
    again = play_episode(RandomPolicy(), env, 11)
    other = play_episode(RandomPolicy(), env, 12)
    env.close()
    assert first == again and first != other


def test_the_od_model_stays_an_option_and_is_another_task(replayed):
    out, _ = replayed
    env = sioux_marl.parallel_env(out, demand_model="od", demand_scale=0.5, departures="poisson")
    m = play_episode(RandomPolicy(), env, 0)
    assert env_identity(env)["demand_model"] == "od" and m["departed"] > 0
    env.close()
    with pytest.raises(ConfigError, match="demand_model.*has no route files of its own"):
        sioux_marl.parallel_env("paper_example", demand_model="source")
    scaled = sioux_marl.parallel_env(out, mode="routing", signal_program="network", demand_scale=2.0)
    twice = play_episode(RandomPolicy(), scaled, 0)["departed"]
    scaled.close()
    assert twice == pytest.approx(2 * first_departed(out), rel=0.1)  # SUMO's --scale


def first_departed(out):
    env = sioux_marl.parallel_env(out, mode="routing", signal_program="network")
    departed = play_episode(RandomPolicy(), env, 0)["departed"]
    env.close()
    return departed


def test_the_replayed_route_files_are_part_of_the_scenarios_content(replayed, tmp_path):
    out, _ = replayed
    copy = tmp_path / "edited"
    shutil.copytree(out, copy)
    assert scenario_hash(copy) == scenario_hash(out)
    routes = copy / "routes" / "day.rou.xml"
    routes.write_text(routes.read_text().replace('period="7"', 'period="8"'))
    assert scenario_hash(copy) != scenario_hash(out)


def test_a_missing_source_route_file_is_a_scenario_error(replayed, tmp_path):
    out, _ = replayed
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    (copy / "routes" / "day.rou.xml").unlink()
    with pytest.raises(ScenarioError, match=r"day\.rou\.xml.*named in scenario\.json's source_routes"):
        sioux_marl.load_scenario(copy)
