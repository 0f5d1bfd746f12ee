"""Observations to the nets' padded inputs, and the nets' outputs back to the env's dicts (no SUMO, no nets).
The layout and spaces (fixtures) are conftest.py's."""

import numpy as np

from sioux_marl.agents.inputs import Inputs


def observations(layout, scale: float = 1.0) -> dict[str, np.ndarray]:
    return {a: scale * np.arange(1, max(s.stop for s in blocks.values()) + 1, dtype=np.float32) for a, blocks in layout.items()}


def test_pack_places_each_block_at_its_padded_offset_for_every_env(layout, spaces):
    x = Inputs(list(layout), layout, spaces).pack([observations(layout), observations(layout, 10.0)])
    # SA pads: wave 5, wait 2, arrival 2, fingerprint 2; RA: arrival 1, down 2, wave 0, fingerprint 3
    assert tuple(x["signal"].shape) == (2, 1, 2, 11) and tuple(x["route"].shape) == (1, 1, 2, 6)
    assert x["signal"][0, 0, 0].tolist() == [1, 2, 3, 0, 0, 4, 5, 0, 0, 6, 7]
    assert x["signal"][1, 0, 0].tolist() == [1, 2, 3, 4, 5, 6, 0, 7, 8, 0, 0]
    assert x["signal"][1, 0, 1].tolist() == [10, 20, 30, 40, 50, 60, 0, 70, 80, 0, 0]
    assert x["route"][0, 0, 0].tolist() == [1, 2, 3, 4, 5, 6]


def test_pack_puts_the_inputs_on_the_given_device(layout, spaces):
    x = Inputs(list(layout), layout, spaces).pack([observations(layout)], "meta")
    assert {t.device.type for t in x.values()} == {"meta"}


def test_actions_and_fingerprints_go_back_to_per_agent_dicts_per_env(layout, spaces):
    inputs = Inputs(list(layout), layout, spaces)
    actions = np.array([[1, 0], [3, 2], [2, 1]])  # (agents, envs)
    assert inputs.actions(actions) == [{"signal_1": 1, "signal_2": 3, "route_1": 2}, {"signal_1": 0, "signal_2": 2, "route_1": 1}]
    probs = np.arange(3 * 2 * 4, dtype=float).reshape(3, 2, 4)  # (agents, envs, padded actions)
    fingerprints = inputs.fingerprints(probs)
    assert [list(fp) for fp in fingerprints] == [list(layout)] * 2
    assert fingerprints[1]["signal_1"].tolist() == [4, 5]  # unpadded: each agent's own actions only
    assert fingerprints[0]["signal_2"].tolist() == [8, 9, 10, 11] and fingerprints[1]["route_1"].tolist() == [20, 21, 22]
