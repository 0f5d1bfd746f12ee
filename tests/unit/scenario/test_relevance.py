"""Table 1 of the paper and the alpha distances of Figs. 2 and 4, on the worked example."""

from sioux_marl import load_scenario


def sa(*ids):
    return tuple(f"signal_{i}" for i in ids)


def ra(*ids):
    return tuple(f"route_{i}" for i in ids)


def test_table_1_relevant_agents():
    rel = load_scenario("paper_example").relevance
    assert rel.signal_signal["signal_1"] == sa(2, 4)
    assert tuple(a for a, _ in rel.signal_route["signal_1"]) == ra(1)
    assert rel.signal_signal["signal_2"] == sa(1, 3, 5)
    assert tuple(a for a, _ in rel.signal_route["signal_2"]) == ra(1, 2, 3)
    assert tuple(a for a, _ in rel.route_signal["route_1"]) == sa(1, 2, 3, 4, 5, 6)
    assert rel.route_route["route_1"] == ra(2)
    assert tuple(a for a, _ in rel.route_signal["route_2"]) == sa(2, 3, 5, 6)
    assert rel.route_route["route_2"] == ra(1)
    assert tuple(a for a, _ in rel.route_signal["route_3"]) == sa(2, 3, 5, 6)
    assert rel.route_route["route_3"] == ()


def test_alpha_distances_of_fig_2():
    rel = load_scenario("paper_example").relevance
    # alpha_RA2,SA2 = delta^0, SA3 = delta^1, SA5 = delta^1, SA6 = delta^2, and the mirror SA -> RA2
    assert dict(rel.route_signal["route_2"]) == {"signal_2": 0, "signal_3": 1, "signal_5": 1, "signal_6": 2}
    for s, d in {"signal_2": 0, "signal_3": 1, "signal_5": 1, "signal_6": 2}.items():
        assert dict(rel.signal_route[s])["route_2"] == d


def test_relevance_is_mutual_on_sioux_falls():
    rel = load_scenario("sioux_falls").relevance
    for r, sas in rel.route_signal.items():
        for s, d in sas:
            assert (r, d) in rel.signal_route[s]
    for s, nbrs in rel.signal_signal.items():
        for n in nbrs:
            assert s in rel.signal_signal[n]
    # SA-SA adjacency ignores priority nodes: 4's neighbours are 3, 5 (priority) and 11
    assert rel.signal_signal["signal_4"] == ("signal_11",)
