"""Shipped policies: a tiny run exported and loaded back (policy nets only, float16, its figure
reproduced exactly), the spec and the CLI, every refusal, and each policy the package ships."""

import hashlib
import json
import shutil
from dataclasses import replace
from functools import partial

import pytest
import torch

import sioux_marl
from sioux_marl.agents import pretrained
from sioux_marl.agents.checkpoints import read_checkpoint
from sioux_marl.agents.maa2c import Args, load_policy, train
from sioux_marl.agents.pretrained import available, export_pretrained, load_pretrained
from sioux_marl.benchmark import eval_seeds, evaluate
from sioux_marl.benchmark.spec import resolve
from sioux_marl.cli import main
from sioux_marl.errors import ConfigError, EnvVersionError, PretrainedError
from sioux_marl.scenario.identity import env_identity

# Three 200 s joint episodes with nets narrower than the paper's: the exported widths must come back
# from about.json, not from Args' defaults. lr 3e-3 moves the weights well away from their initialisation.
TINY = Args(
    scenario="paper_example",
    mode="joint",
    horizon_s=200,
    n_steps=10,
    total_steps=3 * 40,
    checkpoint_every=3,
    signal_hidden=(32, 16, 16, 16),
    route_hidden=(8, 16, 32, 8),
    lstm_size=32,
    lr_policy=3e-3,
    progress=False,
    tensorboard=False,
    torch_threads=1,
)


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    base = tmp_path_factory.mktemp("pretrained")
    run = train(replace(TINY, out=str(base / "tiny_run")))
    return run, export_pretrained(run, "tiny", root=base / "root")


def held_out_episode_0(policy):
    make_env = partial(sioux_marl.parallel_env, policy.scenario, mode=policy.mode, **policy.env_config)
    return evaluate(policy, make_env, eval_seeds(1))[0]


def about(folder):
    return json.loads((folder / "about.json").read_text())


def test_the_export_holds_each_agents_policy_net_only_as_float16_and_says_what_they_are(exported):
    run, folder = exported
    state = read_checkpoint(run)
    env = sioux_marl.parallel_env("paper_example", mode="joint")
    files = sorted((folder / "nets").iterdir())
    assert [p.name for p in files] == sorted(f"{a}.pt" for a in env.possible_agents)
    parts = [torch.load(p, weights_only=True) for p in files]
    assert all(isinstance(v, torch.Tensor) and v.dtype == torch.float16 for part in parts for v in part.values())
    n = sum(v.numel() for part in parts for v in part.values())
    assert n == sum(v.numel() for k, v in state["model"].items() if k.startswith("policy."))  # the policy nets, no more
    size = sum(p.stat().st_size for p in files)
    assert size < (run / "checkpoint.pt").stat().st_size / 10
    assert size < 2 * n + len(files) * 64 * 1024  # 2 bytes a parameter, plus each zip's headers
    a = about(folder)
    assert a["identity"] == env_identity("paper_example") and (a["scenario"], a["mode"]) == ("paper_example", "joint")
    assert a["env_config"] == {"horizon_s": 200}
    assert a["nets"] == {"signal_hidden": [32, 16, 16, 16], "route_hidden": [8, 16, 32, 8], "lstm_size": 32}
    assert (a["trained_steps"], a["trained_episodes"]) == (state["global_step"], state["episode"]) == (120, 3)
    assert a["run"] == {"name": "tiny_run", "checkpoint": "checkpoint.pt", "seed": 0}
    assert a["weights"]["parameters"] == n and a["weights"]["dtype"] == "float16"
    assert sorted(a["weights"]["sha256"]) == sorted(env.possible_agents)
    assert a["figure"]["greedy"] is True and a["figure"]["episode"]["seed"] == eval_seeds(1)[0]
    assert sorted(p.name for p in folder.parent.iterdir()) == ["tiny"]  # no temporary folder left behind
    assert available(folder.parent) == {"tiny": "pretrained:tiny"}


def test_held_out_episode_0_of_the_loaded_policy_is_its_recorded_figure_exactly(exported):
    _, folder = exported
    policy = load_pretrained("tiny", root=folder.parent)
    assert (policy.scenario, policy.mode, policy.env_config) == ("paper_example", "joint", {"horizon_s": 200})
    assert policy.greedy and policy.trained_steps == 120 and not hasattr(policy.model, "value")  # the value nets are not shipped
    assert held_out_episode_0(policy) == about(folder)["figure"]["episode"]


def test_the_exported_policy_is_the_checkpoints_with_each_weight_rounded_to_float16(exported):
    run, folder = exported
    for greedy in (True, False):
        original, shipped = load_policy(run, greedy=greedy), load_pretrained("tiny", greedy=greedy, root=folder.parent)
        rounded = original.model.policy.state_dict()
        for key, weight in rounded.items():
            near = weight.half().float()
            # float16 keeps 11 significant bits; below 2**-14 its steps are 2**-24 wide
            assert ((weight - near).abs() <= weight.abs() * 2**-11 + 2**-25).all(), key
            weight.copy_(near)
        assert all(torch.equal(v, rounded[k]) for k, v in shipped.model.policy.state_dict().items())
        assert held_out_episode_0(shipped) == held_out_episode_0(original)  # the same weights act the same


def test_the_spec_and_evaluate_pretrained_name_the_shipped_policy(exported, tmp_path, monkeypatch, capsys):
    _, folder = exported
    monkeypatch.setattr(pretrained, "default_root", lambda: folder.parent)
    monkeypatch.chdir(tmp_path)
    resolved = resolve("pretrained:tiny")
    assert (resolved.mode, resolved.settings) == ("joint", {"horizon_s": 200})
    assert main(["pretrained", "list"]) == 0
    assert "tiny: joint control of paper_example, 120 control steps" in capsys.readouterr().out
    assert main(["evaluate", "--pretrained", "tiny", "--episodes", "1", "--no-progress"]) == 0
    report = json.loads((tmp_path / "evaluations" / "pretrained_tiny.json").read_text())
    assert report["policy"] == "pretrained:tiny" and "run_dir" not in report and report["greedy"] is True
    assert (report["trained_steps"], report["train_seed"], report["trained_wall_s"]) == (120, 0, None)
    assert report["episodes"] == [about(folder)["figure"]["episode"]]
    for argv, message in (
        (["--pretrained", "tiny", "--policy", "baseline:fixed_time"], "or --pretrained NAME (one of them)"),
        (["runs/x", "--pretrained", "tiny"], "or --pretrained NAME (one of them)"),
        (["--pretrained", "nope"], "no pretrained policy 'nope' is shipped; allowed: ['tiny']"),
    ):
        assert main(["evaluate", *argv, "--episodes", "1"]) == 2
        assert message in capsys.readouterr().err


def test_export_refuses_a_taken_name_or_a_bad_one_and_overwrite_replaces(exported, tmp_path):
    run, folder = exported
    root = tmp_path / "root"
    shutil.copytree(folder, root / "tiny")
    with pytest.raises(ConfigError, match="overwrite=True"):
        export_pretrained(run, "tiny", root=root)
    (root / "tiny" / "stale").write_text("from the policy this one replaces")
    assert export_pretrained(run, "tiny", root=root, overwrite=True) == root / "tiny"
    assert sorted(p.name for p in (root / "tiny").iterdir()) == ["about.json", "nets"]
    assert about(root / "tiny") == about(folder) and sorted(p.name for p in root.iterdir()) == ["tiny"]
    for bad in ("a/b", "../up", "", "x:y"):
        with pytest.raises(ConfigError, match="'name'"):
            export_pretrained(run, bad, root=root)


def corrupt(folder, how):
    one = folder / "nets" / "route_1.pt"
    if how == "truncated weights":
        one.write_bytes(one.read_bytes()[: one.stat().st_size // 2])
    elif how == "missing weights":
        one.unlink()
    elif how == "garbled about":
        (folder / "about.json").write_text('{"format": 2, "identity"')
    else:
        a = about(folder)
        if how == "other nets":
            a["nets"]["lstm_size"] = 64
        elif how == "other format":
            a["format"] = 1
        elif how == "no figure":
            del a["figure"]
        elif how == "an agent unlisted":
            del a["weights"]["sha256"]["signal_2"]
        elif how == "garbled weights":
            one.write_bytes(b"not a zip" * 100)
            a["weights"]["sha256"]["route_1"] = hashlib.sha256(one.read_bytes()).hexdigest()
        (folder / "about.json").write_text(json.dumps(a))


@pytest.mark.parametrize(
    "how, message",
    [
        ("truncated weights", "sha256 differs: truncated or changed"),
        ("missing weights", "cannot be read"),
        ("garbled about", "is not readable JSON"),
        ("other nets", "holds no policy nets that fit about.json's settings"),
        ("other format", "is of format 1; this version reads format 2"),
        ("no figure", "lacks ['figure']"),
        ("an agent unlisted", "records no weights file for each agent of joint control"),
        ("garbled weights", "is not a weights file"),
    ],
)
def test_a_corrupt_folder_is_a_pretrained_error_naming_the_file(exported, tmp_path, how, message):
    _, folder = exported
    copy = shutil.copytree(folder, tmp_path / "tiny")
    corrupt(copy, how)
    with pytest.raises(PretrainedError, match="pretrained policy 'tiny'") as info:
        load_pretrained("tiny", root=tmp_path)
    assert message in str(info.value) and str(copy) in info.value.path


def test_a_policy_of_another_env_version_or_scenario_content_is_refused(exported, tmp_path):
    _, folder = exported
    for field, value in (("scenario_hash", "0" * 64), ("env", "sioux_marl_v0")):
        copy = shutil.copytree(folder, tmp_path / field / "tiny")
        a = about(copy)
        a["identity"][field] = value
        (copy / "about.json").write_text(json.dumps(a))
        with pytest.raises(EnvVersionError, match=f"field '{field}'"):
            load_pretrained("tiny", root=copy.parent)


# The policies this version ships (the full-budget seed-0 runs of Table 2): each must play held-out episode 0
# exactly as its about.json records, on the package's own env.
@pytest.mark.slow
@pytest.mark.parametrize("name", ["joint", "signal", "routing"])
def test_each_shipped_policy_plays_its_recorded_figure(name):
    assert available() == {n: f"pretrained:{n}" for n in ("joint", "routing", "signal")}
    policy = load_pretrained(name)
    assert (policy.mode, policy.trained_steps, policy.env_config) == (name, 500_400, {})
    assert held_out_episode_0(policy) == about(pretrained.default_root() / name)["figure"]["episode"]
