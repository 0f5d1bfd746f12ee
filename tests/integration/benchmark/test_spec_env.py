"""``sioux-marl evaluate --policy SPEC`` on the paper example: a policy from a module in the
current directory, in the mode asked or the one it declares, and each bad policy a clear error."""

import json
import sys

import pytest

from sioux_marl.cli import main

POLICIES = """
class First:
    name = "first"

    def reset(self, env, seed):
        pass

    def act(self, observations, env):
        return {a: 0 for a in observations}


class Declared(First):
    name = "declared"
    mode = "signal"
    env_config = {"horizon_s": 20}


class Wide(First):
    def act(self, observations, env):
        return {a: 99 for a in observations}


class JointOnly(First):
    def act(self, observations, env):
        return {a: 0 for a in env.possible_agents} | {"route_1": 0, "route_2": 0, "route_3": 0}
"""
SHORT = ["--scenario", "paper_example", "--horizon-s", "50", "--no-progress"]


@pytest.fixture
def here(tmp_path, monkeypatch):
    """A policies module in the current directory (not on sys.path: the spec finds it there)."""
    (tmp_path / "spec_env_policies.py").write_text(POLICIES)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", str(tmp_path))])
    yield tmp_path
    sys.modules.pop("spec_env_policies", None)


def test_evaluate_a_module_policy_in_the_mode_asked_for(here, capsys):
    assert main(["evaluate", "--policy", "spec_env_policies:First", "--mode", "signal", *SHORT, "--episodes", "2"]) == 0
    report = json.loads((here / "evaluations" / "first.json").read_text())
    assert (report["policy"], report["mode"], report["env"]) == ("spec_env_policies:First", "signal", "sioux_marl_v1")
    assert [e["sim_time_s"] for e in report["episodes"]] == [50, 50] and report["summary"]["arrived"]["n"] == 2
    assert "| first |" in capsys.readouterr().out


def test_evaluate_a_policy_that_declares_its_env_and_a_baseline(here):
    out = here / "declared.json"
    assert (
        main(
            [
                "evaluate",
                "--policy",
                "spec_env_policies:Declared",
                "--scenario",
                "paper_example",
                "--episodes",
                "2",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    report = json.loads(out.read_text())
    assert report["mode"] == "signal" and report["episodes"][0]["sim_time_s"] == 20 and len(report["episodes"]) == 2
    assert main(["evaluate", "--policy", "baseline:max_pressure", *SHORT, "--episodes", "1", "--out", str(here / "mp.json")]) == 0
    assert json.loads((here / "mp.json").read_text())["mode"] == "signal"


@pytest.mark.parametrize(
    "args, fragments",
    [
        (["--policy", "spec_env_policies:Wide"], ["action 99 for agent 'signal_1'", "allowed: an integer in 0..1"]),
        (
            ["--policy", "spec_env_policies:JointOnly", "--mode", "signal"],
            ["acts for ['route_1', 'route_2', 'route_3']", "(mode 'signal')"],
        ),
        (["--policy", "spec_env_policies:Declared", "--mode", "joint"], ["declares mode 'signal'"]),
        (["--policy", "spec_env_policies:nope"], ["'spec_env_policies' has no attribute 'nope'"]),
        (["--policy", "spec_env_nowhere:make"], ["no module named 'spec_env_nowhere'"]),
        (["--policy", "baseline:max_pressure", "--mode", "joint"], ["runs in mode 'signal'"]),
        (["--policy", "baseline:max_pressure", "--sampled"], ["only for a policy of an installed kind: maa2c, pretrained"]),
        (["runs/x", "--policy", "baseline:max_pressure"], ["either a run directory DIR or --policy SPEC"]),
        ([], ["either a run directory DIR or --policy SPEC"]),
    ],
)
def test_a_bad_policy_exits_2_naming_the_spec_and_what_is_wrong(here, capsys, args, fragments):
    assert main(["evaluate", *args, *SHORT, "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("sioux-marl: error: ") and "Traceback" not in err
    for fragment in fragments:
        assert fragment in err, (fragment, err)
