"""The local rewards on their own (no SUMO): each registered reward against hand-computed values on
a made-up junction pair, per-agent choices, a stateful reward reset, names and errors. The
functions tested are the ones the env runs (``Rewards`` over a ``TrafficView``)."""

import numpy as np
import pytest

from sioux_marl.envs import rewards
from sioux_marl.envs.config import EnvConfig
from sioux_marl.envs.rewards import Rewards
from sioux_marl.envs.signals import LaneWatch
from sioux_marl.envs.traffic_view import TrafficView, ViewSource
from sioux_marl.errors import ConfigError


class Signal:
    def __init__(self, agent_id, lanes):
        self.agent_id, self.approach_lanes = agent_id, lanes


class FakeSim:
    """Two signal agents: s1 with lanes a, b; s2 with lane c. Outgoing: s1 -> x, s2 -> y, z."""

    counts = {"a": 3, "b": 1, "c": 0, "x": 2, "y": 4, "z": 1}
    acc = {"a": 30.0, "b": 0.0, "c": 50.0}
    speed = {"a": (1.5, 3), "b": (0.5, 1), "c": (0.0, 0)}  # (sum of speed / allowed, vehicles)

    def lead_waiting_times(self, lanes, halting):
        return np.array([7.0, 0.0, 4.0])[: len(lanes)]

    def lane_counts(self, lanes):
        return np.array([float(self.counts[x]) for x in lanes])

    def lane_accumulated_waiting(self, lanes):
        return np.array([self.acc[x] for x in lanes])

    def lane_speed_ratios(self, lanes):
        return np.array([self.speed[x][0] for x in lanes]), np.array([float(self.speed[x][1]) for x in lanes])


class FakeRoutes:
    """Each routing agent's OD's running vehicles, as RouteBank.running counts them (test_routing)."""

    def running(self, sim):
        return np.array([2.0, 1.0])


def view(sim=None, **config):
    cfg = EnvConfig(**config)
    watch = LaneWatch([Signal("signal_1", ("a", "b")), Signal("signal_2", ("c",))])
    return TrafficView(
        cfg,
        ("signal_1", "signal_2"),
        ("route_1", "route_2"),
        ("a", "b", "c"),
        np.array([10.0, 5.0, 20.0]),  # halting vehicle-seconds over the step
        np.array([2.0, 1.0, 4.0]),  # halting at the step's end
        np.array([3.0, 0.0]),  # arrivals of each routing agent's OD
        np.array([0, 1]),  # phases
        np.array([5.0, 0.0]),  # seconds of green
        ViewSource(sim or FakeSim(), watch, FakeRoutes(), ("x", "y", "z"), np.array([0, 1, 1]), np.full(3, 75.0)),
    )


def run(kind, choice, v=None):
    agents = ("signal_1", "signal_2") if kind == "signal_reward" else ("route_1", "route_2")
    return Rewards(kind, choice, agents)(v or view()).tolist()


def test_eq3_and_eq6_by_hand():
    # Eq. 3: -(10 + 5 + alpha1 * (7 + 0)) for s1, -(20 + alpha1 * 4) for s2, alpha1 = 1
    assert run("signal_reward", "paper") == [-22.0, -24.0]
    assert run("signal_reward", "paper", view(alpha1=0.5)) == [-18.5, -22.0]
    assert run("route_reward", "paper") == [3000.0, 0.0]  # alpha2 = 1000 per arrival


def test_the_literatures_signal_rewards_by_hand():
    assert run("signal_reward", "queue") == [-3.0, -4.0]
    assert run("signal_reward", "pressure") == [2.0 - 4.0, 5.0 - 0.0]  # out minus in
    assert run("signal_reward", "average_speed") == [2.0 / 4.0, 1.0]  # no vehicle on c: 1
    diff = Rewards("signal_reward", "diff_waiting", ("signal_1", "signal_2"))
    assert diff(view()).tolist() == [-0.3, -0.5]  # from nothing to 30 s and 50 s, in 100 s units
    FakeSim.acc = {"a": 10.0, "b": 0.0, "c": 50.0}
    try:
        assert diff(view()).tolist() == pytest.approx([0.2, 0.0])
        diff.reset()  # a new episode starts from nothing again
        assert diff(view()).tolist() == pytest.approx([-0.1, -0.5])
    finally:
        FakeSim.acc = {"a": 30.0, "b": 0.0, "c": 50.0}


def test_travel_time_is_the_ods_vehicle_seconds_in_the_step():
    # the first agent's OD has two vehicles running, the second's one: -5 s x count
    assert run("route_reward", "travel_time") == [-10.0, -5.0]


def own(v):
    return np.full(len(v.signal_agents), 42.0)


class Counting:
    def __init__(self):
        self.calls = 0

    def __call__(self, v):
        self.calls += 1
        return np.full(len(v.signal_agents), float(self.calls))


def test_per_agent_choices_callables_and_names():
    assert run("signal_reward", {"signal_2": "queue"}) == [-22.0, -4.0]  # the others keep Eq. 3
    assert run("signal_reward", own) == [42.0, 42.0]
    assert run("signal_reward", f"{__name__}:own") == [42.0, 42.0]
    assert run("signal_reward", Counting) == [1.0, 1.0]  # a class is made once, per env


@pytest.mark.parametrize(
    "field, choice, message",
    [
        ("signal_reward", "speed", r"one of \['average_speed', 'diff_waiting', 'paper', 'pressure', 'queue'\]"),
        ("route_reward", "queue", r"one of \['paper', 'travel_time'\]"),
        ("signal_reward", "no_such_module:f", "an importable 'module:function'"),
        ("signal_reward", 3, "a callable, or a mapping"),
    ],
)
def test_a_bad_choice_is_a_config_error_naming_the_field(field, choice, message):
    with pytest.raises(ConfigError, match=message) as info:
        EnvConfig(**{field: choice})
    assert info.value.field == field


def test_a_mapping_to_unknown_agents_or_a_wrong_length_is_named():
    with pytest.raises(ConfigError, match=r"this kind's agents \['signal_1', 'signal_2'\] to rewards; not \['signal_9'\]"):
        Rewards("signal_reward", {"signal_9": "queue"}, ("signal_1", "signal_2"))
    with pytest.raises(ValueError, match="returned 1 values for the 2 agents"):
        Rewards("signal_reward", lambda v: [1.0], ("signal_1", "signal_2"))(view())
    assert rewards.SIGNAL_REWARDS.keys() >= {"paper", "queue", "diff_waiting", "pressure", "average_speed"}
