"""Observation plug-ins on their own (no SUMO): sumo-rl's observation against hand-computed values
on a made-up junction pair, a user's class with and without a layout, and every refusal. The
classes tested are the ones the env runs (``Observations`` over a ``TrafficView``)."""

import sys
import types

import numpy as np
import pytest
from gymnasium import spaces

from sioux_marl.envs.config import EnvConfig
from sioux_marl.envs.observations import Observations, ObservationSetup, SumoRLObservation, check
from sioux_marl.envs.signals import LaneWatch, SignalBank
from sioux_marl.envs.traffic_view import TrafficView, ViewSource
from sioux_marl.errors import ConfigError


class Phase:
    def __init__(self, state):
        self.state = state


class Signal:
    def __init__(self, agent_id, lanes, n_phases):
        self.agent_id, self.approach_lanes, self.junction = agent_id, lanes, agent_id
        self.phases = tuple(Phase("".join("G" if i == k else "r" for i in range(n_phases))) for k in range(n_phases))


class Scenario:
    signals = (Signal("signal_1", ("a", "b"), 2), Signal("signal_2", ("c",), 3))
    route_agents = ()


class FakeSim:
    def lane_counts(self, lanes):
        return np.array([{"a": 5.0, "b": 12.0, "c": 1.0}[x] for x in lanes])


AGENTS = ("signal_1", "signal_2")


def view(phases=(1, 2), green_s=(5.0, 0.0)):
    watch = LaneWatch(Scenario.signals)
    source = ViewSource(FakeSim(), watch, None, (), np.zeros(0, np.intp), np.array([75.0, 75.0, 15.0]))
    return TrafficView(
        EnvConfig(),
        AGENTS,
        (),
        watch.lanes,
        np.zeros(3),
        np.array([2.0, 10.0, 0.0]),  # halting at the step's end
        np.zeros(0),
        np.array(phases),
        np.array(green_s),
        source,
    )


def make(choice, **config):
    return Observations("signal_observation", choice, AGENTS, Scenario(), EnvConfig(**config))


def test_sumo_rl_by_hand():
    obs = make("sumo_rl")
    out = obs(view())
    # capacity: 75 m / 7.5 m = 10 vehicles on a and b, 15 / 7.5 = 2 on c
    # signal_1: phase 1 of 2, green 5 s >= one control step, density 5/10, 12/10 -> 1, queue 2/10, 10/10
    assert out["signal_1"].tolist() == pytest.approx([0, 1, 1, 0.5, 1.0, 0.2, 1.0])
    # signal_2: phase 2 of 3, green 0 s (it has just changed), density 1/2, queue 0
    assert out["signal_2"].tolist() == pytest.approx([0, 0, 1, 0, 0.5, 0.0])
    assert obs.spaces["signal_1"] == spaces.Box(0.0, 1.0, (7,), np.float32)
    blocks = {"phase": slice(0, 3), "min_green": slice(3, 4), "density": slice(4, 5), "queue": slice(5, 6)}
    assert obs.layouts["signal_2"] == blocks
    assert all(obs.spaces[a].contains(out[a]) for a in AGENTS)


def test_min_green_follows_the_signal_bank():
    """The green time the observation reads is the phase machine's: held phases add a control step,
    a change starts from what the transition leaves of the step."""
    bank = SignalBank(Scenario.signals, control_step_s=5, transition_s=3)
    bank.reset()
    bank.plan([0, 0])
    assert bank.green_s.tolist() == [5.0, 5.0]
    bank.plan([1, 0])
    assert bank.green_s.tolist() == [2.0, 10.0]
    # with min_green_s 4 s: signal_1 (2 s of green) is not there yet, signal_2 (10 s) is
    obs = SumoRLObservation(ObservationSetup("signal", AGENTS, Scenario(), EnvConfig()), min_green_s=4)
    out = obs(view(phases=bank.phase, green_s=bank.green_s))
    assert (out["signal_1"][2], out["signal_2"][3]) == (0.0, 1.0)
    assert out["signal_1"][:2].tolist() == [0.0, 1.0]  # its new phase


class Counts:
    """A user's observation: the approach lanes' counts, one block."""

    def __init__(self, setup):
        self.setup = setup
        self.resets = 0

    def space(self, agent):
        return spaces.Box(0.0, np.inf, (len(self.setup.signal(agent).approach_lanes),), np.float32)

    def reset(self):
        self.resets += 1

    def __call__(self, view):
        return {a: view.counts[view.lane_slices[a]] for a in self.setup.agents}


def test_a_users_class_with_its_own_space():
    obs = make(Counts)
    assert obs.layouts == {"signal_1": {"obs": slice(0, 2)}, "signal_2": {"obs": slice(0, 1)}}
    assert obs.spaces["signal_2"].shape == (1,)
    obs.reset()
    assert obs._fn.resets == 1 and obs._fn.setup.kind == "signal"
    assert obs(view())["signal_1"].tolist() == [5.0, 12.0]


def test_a_class_by_module_name(monkeypatch):
    module = types.ModuleType("my_observations")
    module.Counts = Counts
    monkeypatch.setitem(sys.modules, "my_observations", module)
    check("signal_observation", "my_observations:Counts")
    assert make("my_observations:Counts")(view())["signal_2"].tolist() == [1.0]


class Bad(Counts):
    def __call__(self, view):
        return {"signal_1": np.array([5.0, -1.0])}


class Wide(Counts):
    def __call__(self, view):
        return {a: np.zeros(4) for a in AGENTS}


@pytest.mark.parametrize(
    ("cls", "message"), [(Bad, "gave none for agent"), (Wide, "outside its space")], ids=["missing agent", "wrong shape"]
)
def test_an_observation_outside_its_space_is_refused_naming_it(cls, message):
    with pytest.raises(ValueError, match=message) as err:
        make(cls)(view())
    assert cls.__qualname__ in str(err.value)


class NoSpace:
    def __init__(self, setup):
        pass

    def __call__(self, view):
        return {}


class NotASpace(Counts):
    def space(self, agent):
        return (3,)


@pytest.mark.parametrize(
    ("choice", "message"),
    [
        ("nope", "one of \\['paper', 'sumo_rl'\\]"),
        ("no_such_module:X", "ModuleNotFoundError"),
        (3, "a class made with an ObservationSetup"),
        (NoSpace, "it has no space"),
        (NotASpace, "returning a gymnasium Space"),
    ],
)
def test_refusals_name_the_field(choice, message):
    with pytest.raises(ConfigError, match=message) as err:
        make(choice)
    assert err.value.field == "signal_observation"


def test_the_config_checks_each_kind_against_its_own_registry():
    assert EnvConfig(signal_observation="sumo_rl").signal_observation == "sumo_rl"
    with pytest.raises(ConfigError, match="route_observation.*one of \\['paper'\\]"):
        EnvConfig(route_observation="sumo_rl")  # sumo-rl's observation is a traffic light's
