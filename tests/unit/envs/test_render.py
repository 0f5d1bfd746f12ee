"""NetworkRenderer: headless frames, recoloured from queues and signal states (no SUMO)."""

from __future__ import annotations

import sys

import numpy as np
import pytest

pytest.importorskip("matplotlib")

import sioux_marl
from sioux_marl.envs.render import (
    GREEN,
    RED,
    UNKNOWN,
    YELLOW,
    NetworkRenderer,
    signal_colour,
)
from sioux_marl.errors import SiouxMarlError
from sioux_marl.scenario.model import Scenario

SCENARIOS = ("sioux_falls", "paper_example")


@pytest.fixture(scope="module", params=SCENARIOS)
def scenario(request: pytest.FixtureRequest) -> Scenario:
    return sioux_marl.load_scenario(request.param)


@pytest.fixture(scope="module")
def renderer(scenario) -> NetworkRenderer:
    return NetworkRenderer(scenario, 400, 400)


def _reddish(img: np.ndarray) -> int:
    r, g, b = (img[..., i].astype(int) for i in range(3))
    return int(np.count_nonzero((r > 150) & (g < 90) & (b < 90)))


def _greenish(img: np.ndarray) -> int:
    r, g, b = (img[..., i].astype(int) for i in range(3))
    return int(np.count_nonzero((g > 120) & (r < 90) & (b < 110)))


def _states(scenario, char: str) -> dict[str, str]:
    return {s.junction: char * len(s.link_lanes) for s in scenario.signals}


def test_frame_shape_and_dtype_default_size(scenario) -> None:
    img = NetworkRenderer(scenario).frame({}, {})
    assert img.shape == (800, 800, 3)
    assert img.dtype == np.uint8


@pytest.mark.parametrize(("w", "h"), [(640, 480), (333, 517), (101, 999), (16, 16)])
def test_frame_shape_custom_sizes(scenario, w: int, h: int) -> None:
    img = NetworkRenderer(scenario, width_px=w, height_px=h).frame({}, {}, sim_time=12.0)
    assert img.shape == (h, w, 3)
    assert img.dtype == np.uint8


def test_too_small_size_rejected(scenario) -> None:
    with pytest.raises(SiouxMarlError, match="16x16"):
        NetworkRenderer(scenario, 8, 400)


def test_empty_mappings_draw_the_network(renderer: NetworkRenderer) -> None:
    img = renderer.frame({}, {})
    assert (img < 250).any(), "something besides the white background is drawn"
    assert (img == 255).all(axis=-1).mean() > 0.5, "background is mostly white"
    assert _greenish(img) > 0, "empty roads are green"
    assert _reddish(img) == 0


def test_same_inputs_give_identical_arrays(scenario, renderer: NetworkRenderer) -> None:
    q = {e: float(i % 13) for i, e in enumerate(scenario.edges)}
    sig = {s.junction: s.phases[0].state for s in scenario.signals}
    a = renderer.frame(q, sig, 300.0)
    renderer.frame({}, {})  # an unrelated frame in between must leave no trace
    b = renderer.frame(q, sig, 300.0)
    c = NetworkRenderer(scenario, 400, 400).frame(q, sig, 300.0)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, c)


def test_frame_is_a_copy(renderer: NetworkRenderer) -> None:
    a = renderer.frame({}, {})
    keep = a.copy()
    renderer.frame({e: 50.0 for e in renderer.edge_ids}, {})
    np.testing.assert_array_equal(a, keep)


def test_heavy_queues_turn_roads_red(scenario, renderer: NetworkRenderer) -> None:
    sig = _states(scenario, "G")
    light = renderer.frame({}, sig)
    heavy = renderer.frame({e: 10.0 for e in scenario.edges}, sig)
    assert not np.array_equal(light, heavy)
    assert _reddish(heavy) > _reddish(light) + 100
    assert _greenish(heavy) < _greenish(light)


def test_queue_above_saturation_saturates(scenario, renderer: NetworkRenderer) -> None:
    at = renderer.frame({e: 10.0 for e in scenario.edges}, {})
    above = renderer.frame({e: 1e6 for e in scenario.edges}, {})
    np.testing.assert_array_equal(at, above)
    colours = renderer.queue_colours({e: 1e6 for e in scenario.edges})
    np.testing.assert_allclose(colours, np.tile(RED, (len(scenario.edges), 1)))


def test_one_edge_changes_only_near_that_edge(scenario, renderer: NetworkRenderer) -> None:
    edge = renderer.edge_ids[0]
    base = renderer.frame({}, {})
    one = renderer.frame({edge: 20.0}, {})
    changed = (base != one).any(axis=-1)
    assert changed.any()
    assert changed.mean() < 0.05, "a single edge recolours a small part of the image"


def test_missing_keys_mean_zero_and_unknown_keys_ignored(scenario, renderer) -> None:
    base = renderer.frame({}, {})
    explicit = renderer.frame({e: 0.0 for e in scenario.edges} | {"no_such_edge": 99.0}, {})
    np.testing.assert_array_equal(base, explicit)
    with_unknown_signal = renderer.frame({}, {"no_such_junction": "GGG"})
    np.testing.assert_array_equal(base, with_unknown_signal)


def test_queue_colours_are_monotone_green_to_red(renderer: NetworkRenderer) -> None:
    e = renderer.edge_ids[0]
    cols = np.array([renderer.queue_colours({e: q})[0] for q in (0, 2.5, 5, 7.5, 10)])
    np.testing.assert_allclose(cols[0], GREEN)
    np.testing.assert_allclose(cols[-1], RED)
    assert np.all(np.diff(cols[:, 1][2:]) < 0), "green fades out towards red"
    assert np.all(np.diff(cols[:, 0][:3]) > 0), "red grows from green towards amber"


@pytest.mark.parametrize(
    ("state", "colour"),
    [("GgrrGGG", GREEN), ("rrgrrrr", GREEN), ("yyrryyy", YELLOW), ("rrYrr", YELLOW), ("rrrr", RED), ("", RED), (None, UNKNOWN)],
)
def test_signal_colour_rule(state: str | None, colour: tuple[float, ...]) -> None:
    assert signal_colour(state) == colour


def test_signal_colours_change_with_state(scenario, renderer: NetworkRenderer) -> None:
    green = renderer.frame({}, _states(scenario, "G"))
    yellow = renderer.frame({}, _states(scenario, "y"))
    red = renderer.frame({}, _states(scenario, "r"))
    unknown = renderer.frame({}, {})
    frames = [green, yellow, red, unknown]
    for i in range(len(frames)):
        for j in range(i + 1, len(frames)):
            assert not np.array_equal(frames[i], frames[j]), (i, j)
    # Roads are all green here, so red markers are the only red pixels.
    assert _reddish(red) > _reddish(green) == 0


def test_signal_state_accepts_agent_ids(scenario, renderer: NetworkRenderer) -> None:
    by_junction = renderer.frame({}, _states(scenario, "y"))
    by_agent = renderer.frame({}, {s.agent_id: "y" * len(s.link_lanes) for s in scenario.signals})
    np.testing.assert_array_equal(by_junction, by_agent)


def test_time_label_changes_image(renderer: NetworkRenderer) -> None:
    none = renderer.frame({}, {})
    t1 = renderer.frame({}, {}, sim_time=60.0)
    t2 = renderer.frame({}, {}, sim_time=3600.0)
    assert not np.array_equal(none, t1)
    assert not np.array_equal(t1, t2)


def test_does_not_import_pyplot_or_change_backend(scenario) -> None:
    import matplotlib

    before = matplotlib.get_backend() if "matplotlib.pyplot" in sys.modules else None
    NetworkRenderer(scenario, 64, 64).frame({}, {})
    if before is None:
        assert "matplotlib.pyplot" not in sys.modules
    else:
        assert matplotlib.get_backend() == before


def test_missing_matplotlib_raises_with_install_hint(scenario, monkeypatch) -> None:
    import builtins

    real_import = builtins.__import__

    def fake_import(name: str, *args, **kwargs):
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError(f"No module named {name!r}")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", fake_import)
    with pytest.raises(SiouxMarlError, match=r"pip install sioux-marl\[plot\]"):
        NetworkRenderer(scenario)
