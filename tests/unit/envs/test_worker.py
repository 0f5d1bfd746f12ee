"""What crosses a vector env worker's pipe: per-agent arrays as one array (no SUMO, no workers)."""

import numpy as np

from sioux_marl.envs.worker import pack, unpack

SIZES = [("signal_1", 2), ("route_1", 3)]


def test_every_agent_in_order_with_its_size_goes_as_one_array_and_comes_back():
    parts = {"signal_1": np.array([0.25, 0.75], np.float32), "route_1": np.array([1.0, 0.0, 0.0])}
    packed = pack(parts, SIZES)
    assert isinstance(packed, np.ndarray) and packed.shape == (5,)
    back = unpack(packed, SIZES)
    assert list(back) == list(parts)
    for agent, p in parts.items():
        np.testing.assert_array_equal(back[agent], p)  # float32 -> float64 is exact


def test_anything_else_goes_as_it_is():
    cases = [
        {"route_1": np.zeros(3), "signal_1": np.zeros(2)},  # other order
        {"signal_1": np.zeros(2)},  # some agents only
        {"signal_1": np.zeros(3), "route_1": np.zeros(2)},  # right total, wrong split
        {"signal_1": [0.5, 0.5], "route_1": np.zeros(3)},  # not an array
        {"signal_1": np.zeros((1, 2)), "route_1": np.zeros(3)},  # not 1-D
    ]
    for parts in cases:
        assert pack(parts, SIZES) is parts
        assert unpack(parts, SIZES) is parts
