import dataclasses

import numpy as np
import pytest

from sioux_marl.envs.config import EnvConfig, episode_horizon
from sioux_marl.errors import ConfigError


def test_paper_defaults():
    c = EnvConfig()
    assert (c.control_step_s, c.transition_s, c.horizon_s) == (5, 5, None)  # None: the scenario's
    assert (episode_horizon("sioux_falls"), c.replace(horizon_s=3600).num_steps) == (3600, 720)
    with pytest.raises(ValueError, match="env.config"):
        c.num_steps  # noqa: B018 (a property that refuses)
    k = c.coefficients
    assert (k.alpha1, k.alpha2, k.beta_ss, k.beta_sr, k.beta_rs, k.delta, k.sigma) == (1, 1000, 0.3, 0.3, 0.1, 0.5, 0.5)
    assert (k.wave_norm, k.wait_norm, k.arrival_norm, k.down_norm) == (2, 8, 16, 7)
    assert (k.signal_reward_norm, k.route_reward_norm, k.state_clip, k.reward_clip) == (400, 100, (0, 2), (-6, 6))
    assert c.controls_signals and c.controls_routes


def test_modes():
    assert not EnvConfig(mode="signal").controls_routes and not EnvConfig(mode="routing").controls_signals


def test_numpy_scalars_are_accepted_and_stored_as_python_numbers():
    c = EnvConfig(compliance=np.float32(0.5), seed=np.int64(3), state_clip=(np.float64(0), 2))
    assert type(c.compliance) is float and type(c.seed) is int and c.state_clip == (0.0, 2.0)


@pytest.mark.parametrize(
    ("kw", "field", "allowed"),
    [
        ({"mode": "both"}, "mode", "joint"),
        ({"compliance": 1.5}, "compliance", "[0.0, 1.0]"),
        ({"transition_s": 6}, "transition_s", "control_step_s=5"),
        ({"horizon_s": 101}, "horizon_s", "multiple"),
        ({"seed": 1.5}, "seed", "integer"),
        ({"reward_clip": (1, -1)}, "reward_clip", "low < high"),
        ({"wave_range_m": 0}, "wave_range_m", "(0.0"),
        ({"demand_scale": float("nan")}, "demand_scale", "number"),
        ({"info_metrics": "always"}, "info_metrics", "('end', 'step', 'none')"),
        ({"demand_model": "trips"}, "demand_model", "('od', 'source')"),
        ({"demand_model": "source", "departures": "poisson"}, "departures", "replayed vehicles depart"),
        ({"halting_counts": "detectors"}, "halting_counts", "('per_second', 'lane_data')"),
    ],
)
def test_invalid_values_name_field_and_allowed(kw, field, allowed):
    with pytest.raises(ConfigError) as err:
        EnvConfig(**kw)
    assert err.value.field == field and allowed in str(err.value)


def test_from_kwargs_rejects_unknown_fields_and_accepts_lists():
    with pytest.raises(ConfigError, match="a field of EnvConfig"):
        EnvConfig.from_kwargs(alpha3=1)
    assert EnvConfig.from_kwargs(reward_clip=[-1, 1]).reward_clip == (-1.0, 1.0)


def test_frozen():
    with pytest.raises(AttributeError):
        EnvConfig().mode = "signal"


def test_every_setting_is_documented_where_it_is_defined():
    import ast
    import inspect

    from sioux_marl.envs import config, cooperation

    documented = set()
    for module in (config, cooperation):
        body = ast.parse(inspect.getsource(module)).body
        for cls in (n for n in body if isinstance(n, ast.ClassDef) and n.name in ("EnvConfig", "Coefficients")):
            for field, doc in zip(cls.body, cls.body[1:]):
                is_doc = isinstance(doc, ast.Expr) and isinstance(doc.value, ast.Constant) and isinstance(doc.value.value, str)
                if isinstance(field, ast.AnnAssign) and is_doc and doc.value.value.strip():
                    documented.add(field.target.id)
    assert documented == {f.name for f in dataclasses.fields(EnvConfig)}


def test_halting_counts_default_to_the_scenarios_own():
    from sioux_marl.scenario.loader import load_scenario

    sc = load_scenario("paper_example")
    assert EnvConfig().for_scenario(sc).halting_counts == "per_second"
    summed = dataclasses.replace(sc, halting_counts="lane_data")
    assert EnvConfig().for_scenario(summed).halting_counts == "lane_data"
    assert EnvConfig(halting_counts="per_second").for_scenario(summed).halting_counts == "per_second"
