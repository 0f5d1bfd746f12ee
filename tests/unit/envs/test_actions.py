"""Actions and fingerprints as the env checks them (no SUMO)."""

import numpy as np
import pytest

from sioux_marl.envs.actions import check_actions, check_fingerprints
from sioux_marl.errors import InvalidActionError

AGENTS = ["signal_1", "route_1"]
N = np.array([4, 3])


def check(actions):
    return check_actions(actions, AGENTS, frozenset(AGENTS), N)


def test_actions_in_agent_order_whatever_their_integer_type():
    assert check({"route_1": 2, "signal_1": 0}).tolist() == [0, 2]
    assert check({"signal_1": np.int8(3), "route_1": np.array(1)}).tolist() == [3, 1]
    assert check({"signal_1": np.uint64(1), "route_1": 0}).dtype == np.int64


@pytest.mark.parametrize(
    ("actions", "message"),
    [
        ([0, 1], "must be a dict agent -> int, got list"),
        ({"signal_1": 0, "route_1": 0, "route_9": 1}, r"unknown agent\(s\) \['route_9'\]"),
        ({"signal_1": 0}, r"no action for agent\(s\) \['route_1'\]"),
        ({"signal_1": 4, "route_1": 0}, r"action of 'signal_1' is 4, outside \[0, 3\]"),
        ({"signal_1": 0, "route_1": -1}, r"action of 'route_1' is -1, outside \[0, 2\]"),
        ({"signal_1": True, "route_1": 0}, "action of 'signal_1' must be an integer in \\[0, 3\\], got True \\(bool\\)"),
        ({"signal_1": 1.0, "route_1": 0}, "got 1.0 \\(float\\)"),
        ({"signal_1": 2**70, "route_1": 0}, f"is {2**70}, outside"),
    ],
)
def test_bad_actions_name_the_agent_and_what_it_allows(actions, message):
    with pytest.raises(InvalidActionError, match=message):
        check(actions)


def n_of(agent):
    if agent not in AGENTS:
        raise InvalidActionError(f"unknown agent {agent!r}")
    return int(N[AGENTS.index(agent)])


def test_fingerprints_as_float_arrays_of_each_agents_actions():
    got = check_fingerprints({"route_1": [0.2, 0.3, 0.5]}, n_of)
    assert list(got) == ["route_1"] and got["route_1"].dtype == np.float64
    assert check_fingerprints({}, n_of) == {}


@pytest.mark.parametrize(
    ("fingerprints", "message"),
    [
        ({"route_1": [0.5, 0.5]}, "fingerprint of 'route_1' must be 3 probabilities"),
        ({"route_1": "abc"}, "fingerprint of 'route_1' must be 3 probabilities"),
        ({"signal_1": [0.25] * 4, "route_1": [0.5, np.nan, 0.5]}, "fingerprint of 'route_1'"),
        ({"signal_1": [1.5, 0, 0, 0]}, "fingerprint of 'signal_1' must be 4 probabilities in \\[0, 1\\]"),
        ({"route_7": [1.0]}, "unknown agent 'route_7'"),
    ],
)
def test_bad_fingerprints_name_the_agent(fingerprints, message):
    with pytest.raises(InvalidActionError, match=message):
        check_fingerprints(fingerprints, n_of)
