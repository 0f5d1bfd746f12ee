"""The adapters' acting helpers: padding as in training, never a padded action, groups from names,
and the adapter modules import no optional library until used."""

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from gymnasium import spaces

from sioux_marl.errors import ConfigError, InvalidActionError
from sioux_marl.integrations.acting import PaddedGroups, infer_groups, path_from, seeded_torch


class FakeEnv:
    """Three agents with different observation lengths and action counts (no simulation)."""

    possible_agents = ["signal_1", "signal_2", "route_1"]
    _spaces = {"signal_1": (3, 2), "signal_2": (5, 4), "route_1": (2, 3)}

    @property
    def unwrapped(self):
        return self

    def observation_space(self, agent):
        return spaces.Box(-1, 1, (self._spaces[agent][0],), np.float32)

    def action_space(self, agent):
        return spaces.Discrete(self._spaces[agent][1])


def test_padding_follows_the_padded_env_and_keeps_group_order():
    padded = PaddedGroups(FakeEnv(), "prefix")
    assert padded.groups == {"signal": ["signal_1", "signal_2"], "route": ["route_1"]}
    assert (padded.width, padded.n_max) == ({"signal": 5, "route": 2}, {"signal": 4, "route": 3})
    obs = {"signal_2": np.full(5, 2.0), "signal_1": np.array([1.0, 1.0, 1.0])}
    assert padded.batch("signal", obs).tolist() == [[1, 1, 1, 0, 0], [2, 2, 2, 2, 2]]
    assert padded.mask("signal").tolist() == [[True, True, False, False], [True, True, True, True]]
    assert padded.batch("signal", {"signal_2": np.ones(5)})[0].tolist() == [0] * 5  # an absent agent: zeros


def test_scores_of_padded_actions_are_never_chosen():
    padded = PaddedGroups(FakeEnv(), "prefix")
    scores = np.array([[0.0, 0.0, 50.0, 50.0], [0.0, 0.0, 0.0, 50.0]])  # the padded actions look best
    rng = np.random.default_rng(0)
    assert padded.choose("signal", scores, {"signal_1", "signal_2"}, True, rng) == {"signal_1": 0, "signal_2": 3}
    sampled = [padded.choose("signal", scores, {"signal_1"}, False, rng)["signal_1"] for _ in range(200)]
    assert set(sampled) == {0, 1}  # only real actions, both of them
    with pytest.raises(InvalidActionError, match="shape"):
        padded.choose("signal", np.zeros((2, 3)), {"signal_1"}, True, rng)


def test_integer_actions_fold_as_the_padded_env_did_and_others_are_refused():
    padded = PaddedGroups(FakeEnv(), "prefix")
    assert padded.actions("signal", np.array([3, 3]), {"signal_1", "signal_2"}) == {"signal_1": 1, "signal_2": 3}
    assert padded.actions("signal", np.array([2, 0]), {"signal_2"}) == {"signal_2": 0}  # only agents that act
    with pytest.raises(InvalidActionError, match="outside"):
        padded.actions("signal", np.array([4, 0]), {"signal_1"})
    with pytest.raises(InvalidActionError, match="integers"):
        padded.actions("signal", np.array([0.5, 1.0]), {"signal_1"})
    with pytest.raises(ConfigError, match="inputs"):
        padded.check_width("signal", 6, 4)


def test_groups_inferred_from_names_and_seeded_sampling_is_reproducible():
    agents = FakeEnv.possible_agents
    assert infer_groups({"signal", "route"}, agents) == {"signal": ["signal_1", "signal_2"], "route": ["route_1"]}
    assert infer_groups({"agents"}, agents) == {"agents": agents}
    assert set(infer_groups(agents, agents)) == set(agents)
    with pytest.raises(ConfigError, match="groups="):
        infer_groups({"lights"}, agents)
    import torch

    before = torch.get_rng_state()
    draws = []
    for _ in range(2):
        with seeded_torch(np.random.default_rng(3)):
            draws.append(torch.rand(3).tolist())
    assert draws[0] == draws[1] and torch.equal(torch.get_rng_state(), before)


def test_path_from_argument_or_environment(tmp_path, monkeypatch):
    monkeypatch.delenv("SIOUX_TEST_POLICY", raising=False)
    with pytest.raises(ConfigError, match=r"\$SIOUX_TEST_POLICY"):
        path_from(None, "SIOUX_TEST_POLICY", "a model")
    monkeypatch.setenv("SIOUX_TEST_POLICY", str(tmp_path))
    assert path_from(None, "SIOUX_TEST_POLICY", "a model") == str(tmp_path)
    with pytest.raises(ConfigError, match="existing"):
        path_from(tmp_path / "missing", "SIOUX_TEST_POLICY", "a model")


def test_adapters_import_lazily_and_name_the_extra_when_missing():
    code = textwrap.dedent("""
        import json, sys
        heavy = ["ray", "torchrl", "tensordict", "benchmarl", "supersuit"]
        import sioux_marl.integrations.torchrl_policy as t, sioux_marl.integrations.rllib_policy as r
        import sioux_marl.integrations.shared_policy, sioux_marl.experiments.third_party, sioux_marl.experiments.leaderboard
        loaded = [m for m in heavy if m in sys.modules]
        for name in heavy:
            sys.modules[name] = None  # `import name` now raises ImportError
        errors = []
        for call in (lambda: t.TorchRLPolicy(None), lambda: r.from_checkpoint("."), lambda: r.RLlibPolicy({})):
            try:
                call()
            except ImportError as exc:
                errors.append(str(exc))
        print(json.dumps([loaded, errors]))
    """)
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True, timeout=120)
    loaded, errors = json.loads(out.stdout.strip().splitlines()[-1])
    assert loaded == []
    assert len(errors) == 3 and "pip install sioux-marl[torchrl]" in errors[0] and "sioux-marl[rllib]" in errors[2]
