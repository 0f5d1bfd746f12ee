"""The simulator wrapper's parts that need no SUMO: the laneData that sums halting for the env."""

import xml.etree.ElementTree as ET

from sioux_marl.lane_data import HALTING_SPEED_M_S, LANE_DATA_ID, lane_data_xml


def test_lane_data_covers_each_edge_of_the_lanes_once():
    root = ET.fromstring(lane_data_xml(["a_0", "a_1", "b&c_0", "a_0", "d_e_2"]))
    (data,) = root.findall("laneData")
    assert data.get("id") == LANE_DATA_ID and data.get("edges") == "a b&c d_e"  # lane ids are <edge>_<index>
    # no begin, end or period: one sum from the start, never reset, so a take is a difference of two reads
    assert {k: data.get(k) for k in ("begin", "end", "period", "freq")} == dict.fromkeys(("begin", "end", "period", "freq"))
    assert float(data.get("speedThreshold")) == HALTING_SPEED_M_S == 0.1
    assert data.get("writeAttributes") == "waitingTime"
