"""Shipped policies without SUMO: what ``available`` lists, and every refusal that comes before an
episode is played (names, run directories, scenarios, weights, about.json)."""

import json
import pickle

import numpy as np
import pytest
import torch

import sioux_marl
from sioux_marl.agents import pretrained
from sioux_marl.agents.checkpoints import save_checkpoint
from sioux_marl.agents.maa2c_args import Args
from sioux_marl.agents.maa2c_nets import build_model
from sioux_marl.agents.pretrained import available, export_pretrained, load_pretrained, read_about
from sioux_marl.benchmark.spec import check, parse
from sioux_marl.errors import ConfigError, PolicySpecError, PretrainedError

SMALL = {"signal_hidden": (4, 4, 4, 4), "route_hidden": (4, 4, 4, 4), "lstm_size": 4}


def checkpoint(out, scenario="paper_example", scale=1.0):
    """A run directory holding an untrained checkpoint of small nets (``scale`` multiplies every weight)."""
    args = Args(scenario=str(scenario), mode="joint", out=str(out), **SMALL)
    env = sioux_marl.parallel_env(args.scenario, mode="joint")
    model = build_model(args, env.possible_agents, env.observation_layout, env.action_spaces)
    with torch.no_grad():
        for p in model.parameters():
            p.mul_(scale)
    out.mkdir(parents=True)
    optimizer = torch.optim.SGD(model.parameters(), lr=0.1)  # export never reads it; a fused Adam's first build takes seconds
    save_checkpoint(out, args, model, optimizer, np.random.default_rng(0), 0, 0, 0.0)
    return out


def policy_folder(root, name, about=None):
    (root / name).mkdir(parents=True)
    (root / name / "about.json").write_text(json.dumps(about if about is not None else {}))
    return root / name


def test_available_lists_the_folders_with_an_about_json_by_name(tmp_path):
    assert available(tmp_path / "nowhere") == {} and available(tmp_path) == {}
    for name in ("signal", "joint", ".joint.x1y2", "with space"):
        policy_folder(tmp_path, name)
    (tmp_path / "routing").mkdir()  # no about.json: not a policy
    assert available(tmp_path) == {"joint": "pretrained:joint", "signal": "pretrained:signal"}


def test_an_unknown_name_lists_the_available_ones(tmp_path):
    with pytest.raises(PretrainedError, match=r"is not a pretrained policy; available: none"):
        load_pretrained("joint", root=tmp_path)
    policy_folder(tmp_path, "signal")
    for name in ("joint", "../signal", "signal/", 3):
        with pytest.raises(PretrainedError, match=r"available: \['signal'\]"):
            load_pretrained(name, root=tmp_path)


def test_the_error_survives_pickling_with_its_fields():
    e = pickle.loads(pickle.dumps(PretrainedError("joint", "assets/pretrained/joint", "is missing", "reinstall")))
    assert (e.name, e.path, e.problem, e.fix) == ("joint", "assets/pretrained/joint", "is missing", "reinstall")
    assert str(e) == "pretrained policy 'joint': assets/pretrained/joint is missing; reinstall"


@pytest.mark.parametrize(
    "content, message",
    [
        ([1, 2], "lacks ['format', 'identity'"),
        ({"format": 1}, "lacks ['identity', 'scenario'"),
        (dict.fromkeys(pretrained._ABOUT_KEYS, 1), "records ['identity', 'env_config', 'nets', 'weights'] as something other"),
    ],
)
def test_an_about_json_this_version_cannot_read_is_refused(tmp_path, content, message):
    folder = policy_folder(tmp_path, "joint", content)
    with pytest.raises(PretrainedError) as info:
        read_about(folder)
    assert message in str(info.value)


def test_export_refuses_bad_names_missing_runs_scenario_folders_and_weights_beyond_float16(tmp_path, scenario_copy):
    with pytest.raises(ConfigError, match="'name' = 'a/b'"):
        export_pretrained(tmp_path, "a/b", root=tmp_path / "root")
    with pytest.raises(ConfigError, match="nowhere: does not exist"):
        export_pretrained(tmp_path / "nowhere", "joint", root=tmp_path / "root")
    folder_run = checkpoint(tmp_path / "folder_run", scenario=scenario_copy())
    with pytest.raises(ConfigError, match="a scenario folder is not shipped"):
        export_pretrained(folder_run, "joint", root=tmp_path / "root")
    huge = checkpoint(tmp_path / "huge", scale=1e6)
    with pytest.raises(ConfigError, match="weights fit float16"):
        export_pretrained(huge, "joint", root=tmp_path / "root")
    assert not (tmp_path / "root").exists() or available(tmp_path / "root") == {}


def test_the_spec_names_shipped_policies_only(tmp_path, monkeypatch):
    monkeypatch.setattr(pretrained, "default_root", lambda: tmp_path)
    for spec in ("pretrained:joint", "pretrained:"):
        with pytest.raises(PolicySpecError):
            check(spec)
    with pytest.raises(PolicySpecError, match=r"no pretrained policy 'joint' is shipped; allowed: \[\]"):
        parse("pretrained:joint")
    policy_folder(tmp_path, "joint")
    assert parse("pretrained:joint") == ("pretrained", "joint")


def test_each_agent_file_holds_that_agents_slices_only_and_the_stack_comes_back_exactly(tmp_path):
    args = Args(scenario="paper_example", mode="joint", **SMALL)
    env = sioux_marl.parallel_env(args.scenario, mode="joint")
    tower = build_model(args, env.possible_agents, env.observation_layout, env.action_spaces).policy
    stacked = {k: torch.randn_like(v) for k, v in tower.state_dict().items()}  # every slice differs from the others
    parts = pretrained._split(tower, env.possible_agents, stacked)
    assert sorted(parts) == sorted(env.possible_agents)
    signal, route = (next(a for a in env.possible_agents if a.startswith(k)) for k in ("signal_", "route_"))
    assert not any(k.endswith(".route.0.weight") for k in parts[signal]) and "fc.route.0.weight" in parts[route]
    for agent, part in parts.items():
        i = env.possible_agents.index(agent)
        assert torch.equal(part["hh.weight"], stacked["hh.weight"][i]) and torch.equal(part["head.bias"], stacked["head.bias"][i])
        torch.save(part, tmp_path / f"{agent}.pt")
        stored = torch.load(tmp_path / f"{agent}.pt", weights_only=True)
        # each tensor saved alone, not the whole stack it was sliced from
        assert sum(v.untyped_storage().nbytes() for v in stored.values()) == sum(v.nbytes for v in part.values())
    joined = pretrained._join(tower, env.possible_agents, parts)
    assert sorted(joined) == sorted(stacked) and all(torch.equal(joined[k], v) for k, v in stacked.items())


def test_pretrained_list_reports_a_bad_folder_and_lists_the_rest(tmp_path, capsys):
    from sioux_marl.cli import main

    shipped = json.loads((pretrained.default_root() / "joint" / "about.json").read_text())
    policy_folder(tmp_path, "good", shipped)
    policy_folder(tmp_path, "broken", {"format": 2})
    (policy_folder(tmp_path, "garbled") / "about.json").write_text("{not json")
    assert main(["pretrained", "list", "--root", str(tmp_path)]) == 1
    out, err = capsys.readouterr()
    assert out.startswith("good: joint control of sioux_falls, 500400 control steps")
    assert "broken: unusable: pretrained policy 'broken'" in err and "lacks ['identity'" in err
    assert "garbled: unusable:" in err and "is not readable JSON" in err
