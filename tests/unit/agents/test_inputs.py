"""Observations to the nets' padded inputs, and the nets' outputs back to the env's dicts (no SUMO, no nets)."""

import numpy as np
from gymnasium.spaces import Discrete

from sioux_marl.agents.inputs import Inputs

# Two SAs and an RA in the env's agent order; their blocks differ in size and some are empty.
LAYOUT = {"signal_1": {"wave": slice(0, 3), "wait": slice(3, 5), "arrival": slice(5, 5), "fingerprint": slice(5, 7)},
          "signal_2": {"wave": slice(0, 5), "wait": slice(5, 6), "arrival": slice(6, 8), "fingerprint": slice(8, 8)},
          "route_1": {"arrival": slice(0, 1), "down": slice(1, 3), "wave": slice(3, 3), "fingerprint": slice(3, 6)}}
SPACES = {"signal_1": Discrete(2), "signal_2": Discrete(4), "route_1": Discrete(3)}


def make_inputs() -> Inputs:
    return Inputs(list(LAYOUT), LAYOUT, SPACES)


def observations(scale: float = 1.0) -> dict[str, np.ndarray]:
    return {a: scale * np.arange(1, max(s.stop for s in blocks.values()) + 1, dtype=np.float32) for a, blocks in LAYOUT.items()}


def test_pack_places_each_block_at_its_padded_offset_for_every_env():
    x = make_inputs().pack([observations(), observations(10.0)])
    # SA pads: wave 5, wait 2, arrival 2, fingerprint 2; RA: arrival 1, down 2, wave 0, fingerprint 3
    assert tuple(x["signal"].shape) == (2, 1, 2, 11) and tuple(x["route"].shape) == (1, 1, 2, 6)
    assert x["signal"][0, 0, 0].tolist() == [1, 2, 3, 0, 0, 4, 5, 0, 0, 6, 7]
    assert x["signal"][1, 0, 0].tolist() == [1, 2, 3, 4, 5, 6, 0, 7, 8, 0, 0]
    assert x["signal"][1, 0, 1].tolist() == [10, 20, 30, 40, 50, 60, 0, 70, 80, 0, 0]
    assert x["route"][0, 0, 0].tolist() == [1, 2, 3, 4, 5, 6]


def test_pack_puts_the_inputs_on_the_given_device():
    x = make_inputs().pack([observations()], "meta")
    assert {t.device.type for t in x.values()} == {"meta"}


def test_actions_and_fingerprints_go_back_to_per_agent_dicts_per_env():
    inputs = make_inputs()
    actions = np.array([[1, 0], [3, 2], [2, 1]])  # (agents, envs)
    assert inputs.actions(actions) == [{"signal_1": 1, "signal_2": 3, "route_1": 2}, {"signal_1": 0, "signal_2": 2, "route_1": 1}]
    probs = np.arange(3 * 2 * 4, dtype=float).reshape(3, 2, 4)  # (agents, envs, padded actions)
    fingerprints = inputs.fingerprints(probs)
    assert [list(fp) for fp in fingerprints] == [list(LAYOUT)] * 2
    assert fingerprints[1]["signal_1"].tolist() == [4, 5]  # unpadded: each agent's own actions only
    assert fingerprints[0]["signal_2"].tolist() == [8, 9, 10, 11] and fingerprints[1]["route_1"].tolist() == [20, 21, 22]
