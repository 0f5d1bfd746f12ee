"""Policy specs in the experiments: extra Table 2 rows (``table2 --policy LABEL=SPEC``) and a
sweep of one policy (``compliance`` / ``demand --policy SPEC``), each bad input a clear error."""

import csv
import json
import sys

import pytest

from sioux_marl.cli import main
from sioux_marl.errors import ConfigError, PolicySpecError
from sioux_marl.experiments.sweeps import sweep

POLICIES = """
class First:
    name = "first"
    env_config = {"horizon_s": 30}  # its own episode length: the sweeps have no --horizon-s

    def reset(self, env, seed):
        pass

    def act(self, observations, env):
        return {a: 0 for a in observations}


class Declares(First):
    env_config = {"horizon_s": 60}
"""


@pytest.fixture
def here(tmp_path, monkeypatch):
    (tmp_path / "spec_exp_policies.py").write_text(POLICIES)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", str(tmp_path))])
    yield tmp_path
    sys.modules.pop("spec_exp_policies", None)


def table2(root, *extra):
    base = ["experiment", "table2", "--scenario", "paper_example", "--modes", "--no-train", "--episodes", "2"]
    return main([*base, "--horizon-s", "30", "--runs-dir", str(root / "runs"), "--out", str(root / "t2"), *extra])


def test_table2_has_a_row_per_policy_spec_beside_the_baselines(here):
    extra = ["--baselines", "fixed_time", "--policy", "mine=spec_exp_policies:First", "--policy", "mp=baseline:max_pressure"]
    assert table2(here, *extra, "--workers", "1") == 0
    summary = json.loads((here / "t2" / "table2.json").read_text())["summary"]
    assert set(summary) == {"fixed_time", "mine", "mp"} and summary["mine"]["arrived"]["n"] == 2
    modes = {r["label"]: r["mode"] for r in csv.DictReader((here / "t2" / "episodes.csv").open())}
    assert modes == {"fixed_time": "routing", "mine": "joint", "mp": "signal"}
    md = (here / "t2" / "table2.md").read_text()
    assert "| mine | spec_exp_policies:First |" in md and "baselines only" not in md and "Table 2 (paper)" not in md
    report = json.loads((here / "t2" / "table2.json").read_text())
    assert report["horizon_s"] == 30 and report["rows"]["mine"]["trained_steps"] is None and "total_steps" not in report
    assert report["command"].startswith("sioux-marl experiment table2 --scenario paper_example")


def test_table2_refuses_a_horizon_that_contradicts_the_policys_own(here, capsys):
    assert table2(here, "--policy", "mine=spec_exp_policies:Declares") == 2
    assert "config field 'horizon_s' = 30 is invalid; allowed: the 60 s that policy 'mine'" in capsys.readouterr().err


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--baselines", "fixed_time", "--policy", "fixed_time=baseline:max_pressure"], "labels that are no baseline's"),
        (["--policy", "maa2c joint=baseline:max_pressure"], "do not start with 'maa2c '"),
        (["--policy", "a=baseline:fixed_time", "--policy", "a=baseline:actuated"], "one spec per label"),
        (["--policy", "a=spec_exp_policies:nope"], "policy spec 'spec_exp_policies:nope'"),
        (["--policy", "a=baseline:fixed_time", "--from-evaluations", "ev.json"], "none with --from-evaluations"),
    ],
)
def test_table2_bad_policies_are_clear_errors_before_any_work(here, capsys, extra, message):
    assert table2(here, *extra) == 2
    assert message in capsys.readouterr().err and not (here / "t2").exists()


def test_table2_policy_needs_a_label(here, capsys):
    with pytest.raises(SystemExit):
        table2(here, "--policy", "baseline:max_pressure")
    assert "expected LABEL=SPEC, got 'baseline:max_pressure'" in capsys.readouterr().err


def test_a_sweep_of_one_policy_spec(here):
    spec = "spec_exp_policies:First"
    for kind, levels in (("demand", ["0.5", "1.5"]), ("compliance", ["1"])):
        out = here / kind
        args = ["experiment", kind, "--policy", spec, "--levels", *levels, "--scenario", "paper_example", "--episodes", "1"]
        assert main([*args, "--out", str(out), "--workers", "1"]) == 0
        report = json.loads((out / f"{kind}.json").read_text())
        assert (report["policy"], report["runs"], len(report["summary"])) == (spec, [], len(levels))
        rows = list(csv.DictReader((out / f"{kind}.csv").open()))
        assert {(r["policy"], r["run"], r["sim_time_s"]) for r in rows} == {(spec, spec, "30.0")}


def test_a_sweep_takes_runs_or_one_policy(here, capsys):
    with pytest.raises(SystemExit):
        main(["experiment", "demand", "--runs", "r", "--policy", "baseline:max_pressure"])
    assert "not allowed with argument" in capsys.readouterr().err
    for runs, policy in (([], None), (["r"], "baseline:max_pressure")):
        with pytest.raises(ConfigError, match="either trained run directories or a policy spec"):
            sweep("demand", runs, [1.0], here / "o", policy=policy)
    with pytest.raises(PolicySpecError, match="unknown baseline"):
        sweep("demand", [], [1.0], here / "o", policy="baseline:nope")
    assert not (here / "o").exists()
