"""The all-trips metrics against SUMO's own tripinfo output, unfinished and undeparted trips included.

With ``--tripinfo-output.write-unfinished`` and ``--tripinfo-output.write-undeparted`` SUMO writes,
at close, one ``tripinfo`` per vehicle due by the end (scheduled departure <= end time): arrived
trips (``arrival`` >= 0), vehicles still on the network (``arrival`` -1) and vehicles never inserted
(``depart`` -1, ``departDelay`` = end - scheduled departure, ``timeLoss`` 0). Counts must match
exactly; means to 0.01 s, as SUMO writes times (and its running statistics) with 2 decimals.
"""

import bisect
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import sioux_marl
from sioux_marl.envs.demand import departures

ALL_TRIPS = ("--tripinfo-output.write-unfinished", "true", "--tripinfo-output.write-undeparted", "true")


def random_episode(tmp_path, scenario, horizon_s, demand_scale, seed):
    """The last infos of a random-action episode and the tripinfo elements SUMO wrote at close;
    checks on the way that ``scheduled`` counts the departures due by each step's end."""
    out = tmp_path / "trips.xml"
    env = sioux_marl.parallel_env(
        scenario,
        horizon_s=horizon_s,
        demand_scale=demand_scale,
        info_metrics="step",
        sumo_options=("--tripinfo-output", str(out), *ALL_TRIPS),
    )
    env.reset(seed=seed)
    due = sorted(d.depart for d in departures(env.scenario, seed, demand_scale=demand_scale) if d.depart < horizon_s)
    rng = np.random.default_rng(seed)
    while env.agents:
        _, _, _, _, infos = env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
        info = infos[next(iter(infos))]
        assert info["scheduled"] == bisect.bisect_right(due, info["sim_time_s"])
        assert info["scheduled"] == info["departed"] + info["backlog"]
    env.close()  # writes the unfinished and undeparted trips
    return info, ET.parse(out).getroot().findall("tripinfo")


def check_against_tripinfo(info, trips):
    def attr(name):
        return np.array([float(t.get(name)) for t in trips])

    depart, arrival, time_loss, depart_delay, waiting = (
        attr(a) for a in ("depart", "arrival", "timeLoss", "departDelay", "waitingTime")
    )
    arrived, waiting_to_enter = arrival >= 0, depart < 0
    assert info["scheduled"] == len(trips)
    assert info["backlog"] == waiting_to_enter.sum()
    assert info["arrived"] == arrived.sum()
    assert info["running"] == (~arrived & ~waiting_to_enter).sum()
    assert info["completion_rate"] == pytest.approx(arrived.sum() / len(trips))
    assert info["arrived_of_departed"] == pytest.approx(arrived.sum() / (~waiting_to_enter).sum())
    assert info["average_delay_s"] == pytest.approx(time_loss[arrived].mean(), abs=0.01)
    assert info["average_waiting_s"] == pytest.approx(waiting[arrived].mean(), abs=0.01)
    assert info["average_delay_all_s"] == pytest.approx((depart_delay + time_loss).mean(), abs=0.01)


def test_paper_example_matches_tripinfo_with_unfinished_trips(tmp_path):
    info, trips = random_episode(tmp_path, "paper_example", 900, 1.0, seed=3)
    assert info["arrived"] > 30 and info["running"] > 0
    check_against_tripinfo(info, trips)


def test_sioux_falls_backlog_matches_tripinfo_undeparted_trips(tmp_path):
    # Four times the demand with random signals: SUMO cannot insert everything, so a backlog exists.
    info, trips = random_episode(tmp_path, "sioux_falls", 600, 4.0, seed=1)
    assert info["backlog"] > 50 and info["arrived"] > 100
    assert info["average_delay_all_s"] > info["average_delay_s"]  # the vehicles left out cost time too
    check_against_tripinfo(info, trips)
