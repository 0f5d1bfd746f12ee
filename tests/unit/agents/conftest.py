"""A three-agent observation layout (two SAs, one RA, in the env's agent order) whose state blocks
differ in size across agents of a kind, some empty: the padding cases of the stacked nets' inputs."""

import pytest
from gymnasium.spaces import Discrete


@pytest.fixture
def layout() -> dict[str, dict[str, slice]]:
    return {
        "signal_1": {"wave": slice(0, 3), "wait": slice(3, 5), "arrival": slice(5, 5), "fingerprint": slice(5, 7)},
        "signal_2": {"wave": slice(0, 5), "wait": slice(5, 6), "arrival": slice(6, 8), "fingerprint": slice(8, 8)},
        "route_1": {"arrival": slice(0, 1), "down": slice(1, 3), "wave": slice(3, 3), "fingerprint": slice(3, 6)},
    }


@pytest.fixture
def spaces() -> dict[str, Discrete]:
    return {"signal_1": Discrete(2), "signal_2": Discrete(4), "route_1": Discrete(3)}
