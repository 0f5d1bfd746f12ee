"""The benchmark tools' old paths under sioux_marl.agents still work for one version, with a warning."""

import importlib
import sys

import pytest

import sioux_marl.benchmark as bench


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("sioux_marl.agents.policies", "sioux_marl.benchmark.policy"),
        ("sioux_marl.agents.baselines", "sioux_marl.benchmark.baselines"),
        ("sioux_marl.agents.vector", "sioux_marl.envs.vector"),
    ],
)
def test_old_module_paths_warn_and_give_the_same_objects(old, new):
    sys.modules.pop(old, None)
    with pytest.warns(DeprecationWarning, match=new):
        module = importlib.import_module(old)
    moved = importlib.import_module(new)
    assert module.__all__ and all(getattr(module, name) is getattr(moved, name) for name in moved.__all__)


@pytest.mark.parametrize(
    "name",
    [
        "EVAL_SEED_BASE",
        "eval_seeds",
        "evaluate",
        "play_episode",
        "METRICS",
        "summarise",
        "markdown_table",
        "t_quantile_975",
        "write_report",
    ],
)
def test_old_evaluation_names_warn_and_give_the_benchmarks(name):
    import sioux_marl.agents.evaluation as old

    with pytest.warns(DeprecationWarning, match="sioux_marl.benchmark"):
        assert getattr(old, name) is getattr(bench, name)


def test_unknown_names_are_still_attribute_errors():
    import sioux_marl.agents.evaluation as old

    with pytest.raises(AttributeError):
        old.no_such_name  # noqa: B018
