"""Moved import paths work for one version, with a warning, and then go."""

import importlib
import sys

import pytest


def test_the_vector_envs_old_path_warns_and_gives_the_same_objects():
    sys.modules.pop("sioux_marl.agents.vector", None)
    with pytest.warns(DeprecationWarning, match="sioux_marl.envs.vector"):
        module = importlib.import_module("sioux_marl.agents.vector")
    moved = importlib.import_module("sioux_marl.envs.vector")
    assert module.__all__ and all(getattr(module, name) is getattr(moved, name) for name in moved.__all__)


@pytest.mark.parametrize("old", ["sioux_marl.agents.policies", "sioux_marl.agents.baselines"])
def test_the_paths_moved_in_0_2_are_gone(old):
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module(old)


def test_the_protocols_old_names_in_agents_evaluation_are_gone():
    import sioux_marl.agents.evaluation as evaluation

    for name in ("eval_seeds", "evaluate", "summarise", "markdown_table"):
        assert not hasattr(evaluation, name)
