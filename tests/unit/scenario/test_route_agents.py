import csv

from sioux_marl import load_scenario
from sioux_marl.scenario.scenario_json import assets_root


def table_b2_ra_column():
    rows = csv.DictReader((assets_root() / "sioux_falls" / "sources" / "demand.csv").open())
    return {f"route_{ra[2:]}": int(r["index"]) for r in rows for ra in r["route_agents"].split()}


def test_sioux_falls_has_exactly_the_12_ras_of_table_b2():
    s = load_scenario("sioux_falls")
    derived = {ra.agent_id: ra.od for ra in s.route_agents}
    assert derived == table_b2_ra_column()
    assert s.route_ids == tuple(f"route_{k}" for k in range(1, 13))


def test_sioux_falls_fork_nodes_and_upstream_edges():
    s = load_scenario("sioux_falls")
    got = {ra.k: (ra.fork, ra.upstream, ra.routes) for ra in s.route_agents}
    assert got == {
        1: ("5", "4_5", (0, 1)),
        2: ("3", "1_3", (0, 1)),
        3: ("6", "2_6", (0, 1, 2)),
        4: ("10", "16_10", (0, 2)),
        5: ("5", "4_5", (0, 1)),
        6: ("5", "e5_5", (0, 1, 2)),
        7: ("10", "9_10", (0, 2)),
        8: ("8", "7_8", (0, 1, 2)),
        9: ("6", "8_6", (0, 1)),
        10: ("13", "e13_13", (0, 1)),
        11: ("11", "14_11", (0, 1)),
        12: ("22", "23_22", (0, 1)),
    }


def test_paper_example_route_agents_and_downstream_distances():
    s = load_scenario("paper_example")
    ra1, ra2, ra3 = s.route_agents
    assert (ra1.upstream, ra1.fork, ra1.routes) == ("O1_1", "1", (0, 1, 2))
    assert (ra2.upstream, ra2.fork, ra2.routes) == ("1_2", "2", (0, 1))
    assert (ra3.upstream, ra3.fork, ra3.routes) == ("O2_2", "2", (0, 1))
    # Fig. 4: alpha_RA2,(I2,I3) = sigma^0, (I2,I5) = sigma^0, (I3,I6) = sigma^1, (I5,I6) = sigma^1, (I6,D1) = sigma^2
    assert dict(ra2.downstream) == {"2_3": 0, "2_5": 0, "3_6": 1, "5_6": 1, "6_D1": 2}
    assert dict(ra2.signals) == {"2": 0, "3": 1, "5": 1, "6": 2}
