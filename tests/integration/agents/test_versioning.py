"""A run records the env id and scenario hash it trained on, and a checkpoint of another env
version or scenario content is refused by evaluation and by resume (issue 17)."""

import hashlib
import json
import shutil
from dataclasses import replace

import pytest
import torch

from sioux_marl.agents.checkpoints import read_checkpoint
from sioux_marl.agents.maa2c import Args, load_policy, train
from sioux_marl.cli import main
from sioux_marl.envs.sioux_env import ENV_ID
from sioux_marl.errors import ConfigError, EnvVersionError
from sioux_marl.scenario.identity import env_identity, scenario_hash
from sioux_marl.scenario.scenario_json import assets_root

TINY = Args(mode="joint", horizon_s=50, n_steps=5, total_steps=10, checkpoint_every=1, progress=False, tensorboard=False)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """A 1-episode run on a copy of paper_example (a folder, so a test can change the scenario)."""
    root = tmp_path_factory.mktemp("versioning")
    scenario = shutil.copytree(assets_root() / "paper_example", root / "paper_example")
    return train(replace(TINY, scenario=str(scenario), out=str(root / "run"))), scenario


@pytest.fixture
def run(trained, tmp_path):
    """A private copy of the trained run, free to tamper with."""
    return shutil.copytree(trained[0], tmp_path / "run")


def tamper(run, change):
    """Change the checkpoint as if it had been written so: its sum rewritten to match."""
    path = run / "checkpoint.pt"
    state = torch.load(path, weights_only=True)
    change(state)
    torch.save(state, path)
    path.with_name("checkpoint.pt.sha256").write_text(f"{hashlib.sha256(path.read_bytes()).hexdigest()}  checkpoint.pt\n")


def test_a_run_records_its_identity_beside_args_json_and_in_the_checkpoint(trained):
    out, scenario = trained
    identity = {"env": ENV_ID, "scenario": "paper_example", "scenario_hash": scenario_hash(scenario)}
    assert json.loads((out / "env.json").read_text()) == identity == env_identity(str(scenario))
    assert read_checkpoint(out)["identity"] == identity
    assert Args.load(out).scenario == str(scenario)  # args.json stays plain Args
    assert not {"scenario_hash", "identity"} & set(json.loads((out / "args.json").read_text()))  # its "env" is Args.env


def test_evaluation_report_records_the_env_and_scenario_hash(run, tmp_path):
    assert main(["evaluate", str(run), "--episodes", "1", "--sampled", "--out", str(tmp_path / "ev.json"), "--no-progress"]) == 0
    report = json.loads((tmp_path / "ev.json").read_text())
    assert report["env"] == ENV_ID and report["scenario_hash"] == read_checkpoint(run)["identity"]["scenario_hash"]


@pytest.mark.parametrize(
    "change, field, recorded",
    [
        (lambda s: s["identity"].update(env="sioux_marl_v0"), "env", "sioux_marl_v0"),
        (lambda s: s.pop("identity"), "env", "sioux_marl_v0"),  # runs from before ids were recorded
        (lambda s: s["identity"].update(scenario_hash="0" * 64), "scenario_hash", "0" * 64),
    ],
)
def test_a_checkpoint_of_another_identity_is_refused_by_evaluation_and_resume(run, capsys, change, field, recorded):
    tamper(run, change)
    with pytest.raises(EnvVersionError) as caught:
        load_policy(run)
    e = caught.value
    assert isinstance(e, ConfigError) and (e.field, e.value, e.allowed) == (
        field,
        recorded,
        env_identity(Args.load(run).scenario)[field],
    )
    message = str(e)
    assert str(run / "checkpoint.pt") in message and recorded[:12] in message and ENV_ID in message
    assert f"field '{field}'" in message and "allowed:" in message
    if "identity" not in torch.load(run / "checkpoint.pt", weights_only=True):
        assert "records no env id" in message
    with pytest.raises(EnvVersionError):
        train(replace(Args.load(run), resume=str(run), total_steps=20))
    assert main(["evaluate", str(run), "--episodes", "1", "--no-progress"]) == 2
    assert str(run / "checkpoint.pt") in capsys.readouterr().err
    assert main(["train", "--resume", str(run), "--total-steps", "20", "--no-progress"]) == 2
    assert f"field '{field}'" in capsys.readouterr().err
    assert len((run / "progress.csv").read_text().splitlines()) == 2  # the refused resume trained nothing


def test_a_changed_scenario_file_is_refused_and_a_copy_of_the_folder_is_not(run, trained, tmp_path):
    moved = shutil.copytree(trained[1], tmp_path / "moved")
    tamper(run, lambda s: s["args"].update(scenario=str(moved)))  # the same files elsewhere: the same task
    assert load_policy(run).scenario == str(moved)
    signals = moved / "signals.csv"
    signals.write_text(signals.read_text().replace(",30", ",31", 1))
    with pytest.raises(EnvVersionError, match="field 'scenario_hash'"):
        load_policy(run)


def test_table2_json_records_the_env_and_scenario_hash(tmp_path):
    from sioux_marl.benchmark.stats import METRICS
    from sioux_marl.experiments.table2_report import write_report

    rows = [
        {
            "label": "fixed_time",
            "policy": "baseline:fixed_time",
            "seed": 10_000_000 + i,
            "train_seed": -1,
            **{key: 10.0 + i for key, _ in METRICS},
        }
        for i in range(2)
    ]
    write_report(rows, tmp_path, scenario="paper_example", seeds=[0], modes=())
    report = json.loads((tmp_path / "table2.json").read_text())
    assert {k: report[k] for k in ("env", "scenario", "scenario_hash")} == env_identity("paper_example")


def test_a_runs_reward_and_observation_are_part_of_its_identity(tmp_path, capsys):
    """Trained with sumo-rl's observation and the queue reward: both recorded, the run evaluates, and
    a checkpoint whose record says otherwise than its run's settings is refused by evaluation and resume."""
    chosen = {"signal_observation": "sumo_rl", "signal_reward": "queue"}
    out = train(replace(TINY, scenario="paper_example", env=chosen, out=str(tmp_path / "run")))
    identity = {**env_identity("paper_example"), **chosen}
    assert json.loads((out / "env.json").read_text()) == identity == read_checkpoint(out)["identity"]
    assert main(["evaluate", str(out), "--episodes", "1", "--out", str(tmp_path / "ev.json"), "--no-progress"]) == 0
    report = json.loads((tmp_path / "ev.json").read_text())
    assert (report["signal_observation"], report["signal_reward"]) == ("sumo_rl", "queue")
    tamper(out, lambda s: s["identity"].pop("signal_reward"))  # as if trained on Eq. 3
    with pytest.raises(EnvVersionError) as caught:
        load_policy(out)
    assert (caught.value.field, caught.value.value, caught.value.allowed) == ("signal_reward", "paper", "queue")
    assert main(["train", "--resume", str(out), "--total-steps", "20", "--no-progress"]) == 2
    assert "field 'signal_reward'" in capsys.readouterr().err
