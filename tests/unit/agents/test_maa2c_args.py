"""Args validation, the env grouping of the pipelined rollout and the train command's help (no SUMO)."""

import dataclasses

import pytest
import torch

from sioux_marl.agents.field_docs import field_docs
from sioux_marl.agents.maa2c import Args, torch_device
from sioux_marl.agents.pipeline import env_groups
from sioux_marl.cli import main
from sioux_marl.errors import ConfigError


@pytest.mark.parametrize(
    "n_envs, pipeline, groups",
    [
        (1, True, [(0, 1)]),
        (2, True, [(0, 1), (1, 2)]),
        (3, True, [(0, 2), (2, 3)]),
        (4, True, [(0, 2), (2, 4)]),
        (4, False, [(0, 4)]),
    ],
)
def test_env_groups_are_two_contiguous_halves_when_pipelining(n_envs, pipeline, groups):
    assert [(g.start, g.stop) for g in env_groups(n_envs, pipeline)] == groups


@pytest.mark.parametrize(
    "field, value",
    [
        ("pipeline", 1),
        ("pipeline", "yes"),
        ("pin_cpus", 0),
        ("n_envs", 0),
        ("precision", "float16"),
        ("torch_threads", -1),
        ("seed", 1000),
        ("gamma", 1.5),
        ("adam_betas", (0.9, 1.0)),
        ("device", "gpu"),
        ("device", "cuda:x"),
        ("device", "cuda:"),
        ("device", 0),
    ],
)
def test_args_reject_bad_values_naming_the_field(field, value):
    with pytest.raises(ConfigError, match=field):
        Args(**{field: value})


def test_runs_saved_before_pipelining_existed_load_with_their_lockstep_schedule():
    saved = Args(n_envs=4).to_dict()
    assert Args.from_dict(saved).pipeline is True
    del saved["pipeline"]
    assert Args.from_dict(saved).pipeline is False


def test_a_cuda_device_torch_cannot_use_is_refused_naming_why(monkeypatch):
    assert torch_device(Args()) == torch.device("cpu")
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    with pytest.raises(ConfigError, match=r"'device' = 'cuda'.*torch.cuda.is_available\(\) is False"):
        torch_device(Args(device="cuda"))
    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)
    monkeypatch.setattr(torch.cuda, "device_count", lambda: 2)
    assert torch_device(Args(device="cuda")) == torch.device("cuda") and torch_device(Args(device="cuda:1")) == torch.device(
        "cuda:1"
    )
    with pytest.raises(ConfigError, match="this machine has 2 CUDA device"):
        torch_device(Args(device="cuda:2"))


def test_every_args_field_is_documented_and_the_train_help_is_that_doc(capsys):
    docs = field_docs(Args)
    assert set(docs) == {f.name for f in dataclasses.fields(Args)}
    assert docs["overwrite"].startswith("A fresh run onto a directory that holds a run (args.json, checkpoint.pt,")
    assert "(RunDirError)" in docs["overwrite"] and "``" not in docs["overwrite"]  # reST made plain text
    with pytest.raises(SystemExit):
        main(["train", "--help"])
    shown = " ".join(capsys.readouterr().out.split())  # argparse wraps the help at spaces
    for option, field in [("--n-envs N_ENVS", "n_envs"), ("--step-timeout-s SECONDS|none", "step_timeout_s")]:
        assert f"{option} {docs[field]} [{getattr(Args(), field)}]" in shown
    for flag, setting in [("--no-pipeline", "pipeline=False"), ("--pin-cpus", "pin_cpus=True")]:
        assert f"{flag} {setting} ({setting.split('=')[0]}: {docs[setting.split('=')[0]]})" in shown
