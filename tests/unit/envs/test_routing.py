import numpy as np

from sioux_marl import load_scenario
from sioux_marl.envs.routing import RouteBank, od_of


class FakeSim:
    """Stands in for sioux_marl.sim.Simulation: vehicles per edge, counts, recorded reroutes."""

    def __init__(self, on_edge, counts):
        self.on_edge, self.counts, self.routes, self.registered, self.sent = on_edge, counts, {}, {}, 0
        self.time = 0.0  # a test moves it on when it changes who is on which edge

    def edge_vehicles(self, edge):
        return self.on_edge.get(edge, ())

    def edge_counts(self, edges):
        return np.array([self.counts.get(e, 0.0) for e in edges])

    def add_route(self, route_id, edges):
        self.registered[route_id] = tuple(edges)

    def set_route_id(self, v, route_id):
        self.routes[v] = self.registered[route_id]
        self.sent += 1


def test_reroutes_only_compliant_vehicles_of_the_agents_od():
    sc = load_scenario("paper_example")
    bank = RouteBank(sc.route_agents, sc.ods)
    sim = FakeSim({"O1_1": ("1.0", "1.2", "2.0"), "1_2": ("1.1",), "O2_2": ("2.3",)}, {})
    bank.reset(sim, noncompliant={"1.2"})
    assert bank.apply(sim, [2, 1, 0]) == 3
    assert sim.routes == {
        "1.0": ("O1_1", "1_4", "4_5", "5_6", "6_D1"),  # route_1 action 2 = Route3
        "1.1": ("1_2", "2_5", "5_6", "6_D1"),  # route_2 action 1 = Route2, from its upstream edge
        "2.3": ("O2_2", "2_3", "3_6", "6_D1"),
    }
    assert bank.arrival(sim).tolist() == [1.0, 1.0, 1.0]  # 1.2 is not compliant, 2.0 is another OD


def test_a_route_is_sent_once_per_vehicle_until_the_choice_changes():
    sc = load_scenario("paper_example")
    bank = RouteBank(sc.route_agents, sc.ods)
    sim = FakeSim({"O1_1": ("1.0",)}, {})
    bank.reset(sim, noncompliant=())
    assert bank.apply(sim, [2, 0, 0]) == 1
    assert bank.apply(sim, [2, 0, 0]) == 0  # same choice, same vehicle: nothing to send
    sim.on_edge["O1_1"], sim.time = ("1.0", "1.5"), 1.0
    assert bank.apply(sim, [2, 0, 0]) == 1  # only the newcomer
    assert bank.apply(sim, [0, 0, 0]) == 2  # the choice changed: both get the new route
    assert sim.routes["1.0"] == sim.routes["1.5"] == sc.route_agents[0].remaining_edges(sc.od(1))[0]
    sim.on_edge["O1_1"], sim.time = (), 2.0
    bank.apply(sim, [0, 0, 0])
    sim.on_edge["O1_1"], sim.time = ("1.0",), 3.0  # forgotten once it left the edge (it cannot come back in SUMO)
    assert bank.apply(sim, [0, 0, 0]) == 1
    bank.reset(sim, noncompliant=())
    sim.time = 0.0
    assert bank.apply(sim, [0, 0, 0]) == 1  # a new episode forgets everything


def test_down_state_and_arrivals():
    sc = load_scenario("paper_example")
    bank = RouteBank(sc.route_agents, sc.ods)
    sim = FakeSim({}, {"2_3": 4.0, "3_6": 4.0, "6_D1": 4.0})
    down = bank.down(sim, 0.5)
    ra2 = slice(len(sc.route_agents[0].downstream), len(sc.route_agents[0].downstream) + len(sc.route_agents[1].downstream))
    assert dict(zip(bank.down_edges[ra2], down[ra2])) == {"2_3": 4.0, "2_5": 0.0, "3_6": 2.0, "5_6": 0.0, "6_D1": 1.0}
    assert bank.arrivals(["1.4", "1.5", "2.9"]).tolist() == [2.0, 2.0, 1.0]
    assert od_of("12.345") == 12


class ReplaySim(FakeSim):
    """Vehicles of a replayed route file: ids of their own, and their routes as they departed."""

    def __init__(self, on_edge, vehicle_routes, running=()):
        super().__init__(on_edge, {})
        self.vehicle_routes, self.running = vehicle_routes, running

    def departed(self, ids):
        return ids, [self.vehicle_routes[v] for v in ids]

    def running_vehicles(self):
        return self.running


def test_replayed_vehicles_get_their_od_from_their_route_ends():
    sc = load_scenario("paper_example")
    od1, od2 = (sc.od(i).routes[0].edges for i in (1, 2))
    bank = RouteBank(sc.route_agents, sc.ods)
    sim = ReplaySim(
        {"O1_1": ("car", "bus"), "O2_2": ("van",)},
        {"car": od1, "bus": ("O1_1", "1_2"), "van": od2},  # the bus ends where no OD does: no agent's
        running=("car", "bus", "van"),
    )
    bank.reset(sim, source=(7, 1.0))
    bank.note_departed(*sim.departed(["car", "bus", "van"]))
    assert bank.apply(sim, [2, 1, 0]) == 2
    assert set(sim.routes) == {"car", "van"}
    assert sim.routes["car"] == sc.route_agents[0].remaining_edges(sc.od(1))[2]
    assert bank.running(sim).tolist() == [1.0, 1.0, 1.0]  # route_1 and route_2 share OD 1
    assert bank.arrivals(["car", "bus"]).tolist() == [1.0, 1.0, 0.0]
    assert bank.od_of("car") is None  # forgotten once arrived


def test_replayed_compliance_is_drawn_per_vehicle_and_seed():
    sc = load_scenario("paper_example")
    od1 = sc.od(1).routes[0].edges
    ids = [f"v{k}" for k in range(400)]

    def kept(seed, compliance):
        bank = RouteBank(sc.route_agents, sc.ods)
        sim = ReplaySim({}, dict.fromkeys(ids, od1))
        bank.reset(sim, source=(seed, compliance))
        bank.note_departed(*sim.departed(ids))
        return set(bank.noncompliant)

    assert kept(3, 1.0) == set()
    assert len(kept(3, 0.0)) == 400
    half = kept(3, 0.5)
    assert 160 < len(half) < 240  # a binomial(400, 0.5) draw, far inside its 5-sigma range
    assert kept(3, 0.5) == half and kept(4, 0.5) != half  # the same seed, the same vehicles
    assert kept(3, 0.25) >= half  # a lower compliance keeps every vehicle a higher one kept


def test_od_model_running_counts_by_vehicle_id():
    sc = load_scenario("paper_example")
    bank = RouteBank(sc.route_agents, sc.ods)
    sim = ReplaySim({}, {}, running=("1.0", "1.1", "2.0", "12.0"))
    bank.reset(sim, noncompliant=())
    assert bank.running(sim).tolist() == [2.0, 2.0, 1.0]


def test_without_agents_nothing_is_read_or_counted():
    sc = load_scenario("paper_example")
    bank = RouteBank((), sc.ods)
    sim = ReplaySim({}, {"x_1": sc.od(1).routes[0].edges}, running=("x_1",))
    bank.reset(sim, source=(0, 1.0))
    assert not bank.replaying
    bank.note_departed(*sim.departed(["x_1"]))
    assert bank.od_of("x_1") is None and bank.arrivals(["x_1"]).size == bank.running(sim).size == 0
