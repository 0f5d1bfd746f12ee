"""Vehicle types in the generated demand (imported scenarios): shares interleaved, types written."""

import dataclasses
from collections import Counter

from sioux_marl import load_scenario
from sioux_marl.envs.demand import departures, write_routes


def typed(scenario, shares):
    ods = tuple(dataclasses.replace(od, vehicle_types=shares) if od.index == 1 else od for od in scenario.ods)
    types = {"pkw": {"vClass": "passenger", "length": "4.3"}, "lkw": {"vClass": "truck"}}
    return dataclasses.replace(scenario, ods=ods, vehicle_types=types)


def test_types_interleave_in_their_shares_and_draw_nothing_from_the_seed():
    pe = load_scenario("paper_example")
    sc = typed(pe, (("pkw", 0.75), ("lkw", 0.25)))
    deps = departures(sc, 0)
    od1 = [d.vtype for d in deps if d.od == 1]
    assert Counter(od1)["lkw"] == round(0.25 * len(od1)) and set(od1) == {"pkw", "lkw"}
    assert all(od1[k : k + 4].count("lkw") == 1 for k in range(0, len(od1) - 3, 4))  # evenly: one in four
    assert {d.vtype for d in deps if d.od == 2} == {"car"}
    untyped = departures(pe, 0)
    assert [(d.vehicle, d.depart, d.compliant) for d in deps] == [(d.vehicle, d.depart, d.compliant) for d in untyped]


def test_route_file_defines_and_uses_the_types(tmp_path):
    sc = typed(load_scenario("paper_example"), (("lkw", 1.0),))
    text = write_routes(sc, departures(sc, 0)[:4], tmp_path / "r.rou.xml").read_text()
    assert '<vType id="car" length="5"' in text  # still there for the untyped OD
    assert '<vType id="pkw" vClass="passenger" length="4.3"/>' in text and '<vType id="lkw" vClass="truck"/>' in text
    assert 'type="lkw" route="od1_r0"' in text


def test_a_scenario_may_redefine_the_builtin_type(tmp_path):
    pe = load_scenario("paper_example")
    sc = dataclasses.replace(pe, vehicle_types={"car": {"length": "7"}})
    text = write_routes(sc, departures(sc, 0)[:2], tmp_path / "r.rou.xml").read_text()
    assert text.count('<vType id="car"') == 1 and '<vType id="car" length="7"/>' in text
