"""The scenario content hash: it identifies what the loader reads, and nothing else."""

import json
import os
import shutil

import pytest

from sioux_marl import load_scenario
from sioux_marl.envs.sioux_env import ENV_ID
from sioux_marl.errors import ConfigError, EnvVersionError, ScenarioError
from sioux_marl.scenario.identity import (
    env_identity,
    loaded_files,
    require_same_task,
    same_identity,
    same_task,
    scenario_hash,
    task_choices,
)
from sioux_marl.scenario.scenario_json import assets_root, resolve

LOADED = ("scenario.json", "network.net.xml", "signals.csv", "od.csv", "profiles.csv")


def test_the_hash_covers_scenario_json_and_the_files_it_names():
    assert list(loaded_files(assets_root() / "paper_example")) == sorted(LOADED)
    digest = scenario_hash(assets_root() / "paper_example")
    assert len(digest) == 64 and int(digest, 16) >= 0
    assert digest != scenario_hash(assets_root() / "sioux_falls")


def test_copies_of_a_folder_hash_the_same_whatever_their_place_and_mtimes(scenario_copy, tmp_path):
    a = scenario_copy()
    b = shutil.copytree(a, tmp_path / "elsewhere" / "other_name")
    for f in b.iterdir():
        if f.is_file():
            os.utime(f, (1_000_000, 1_000_000))
    assert scenario_hash(a) == scenario_hash(b) == scenario_hash(assets_root() / "paper_example")


@pytest.mark.parametrize("name", LOADED)
def test_a_byte_changed_in_any_loaded_file_changes_the_hash(scenario_copy, name):
    folder = scenario_copy()
    before = scenario_hash(folder)
    f = folder / name
    data = f.read_bytes()
    f.write_bytes(data + b"\n")
    assert scenario_hash(folder) != before
    f.write_bytes(data)
    assert scenario_hash(folder) == before


def test_files_the_loader_does_not_read_do_not_count(scenario_copy):
    folder = scenario_copy()
    before = scenario_hash(folder)
    (folder / "sources" / "README.md").write_text("rewritten")
    (folder / "notes.txt").write_text("not named by scenario.json")
    assert scenario_hash(folder) == before


def test_a_renamed_file_changes_the_hash_through_scenario_json(scenario_copy):
    folder = scenario_copy()
    before = scenario_hash(folder)
    (folder / "od.csv").rename(folder / "demand.csv")
    spec = json.loads((folder / "scenario.json").read_text())
    spec["files"]["demand"] = "demand.csv"
    (folder / "scenario.json").write_text(json.dumps(spec))
    assert scenario_hash(folder) != before


def test_a_missing_named_file_is_a_scenario_error(scenario_copy):
    folder = scenario_copy()
    (folder / "signals.csv").unlink()
    with pytest.raises(ScenarioError, match="signals.csv: file not found"):
        scenario_hash(folder)


def test_identity_of_a_name_a_folder_and_a_loaded_scenario_agree(scenario_copy):
    folder = scenario_copy()
    expected = {"env": ENV_ID, "scenario": "paper_example", "scenario_hash": scenario_hash(folder)}
    scenario = load_scenario(folder)
    assert scenario.content_hash == expected["scenario_hash"]
    assert (
        env_identity("paper_example") == env_identity(folder) == env_identity(str(folder)) == env_identity(scenario) == expected
    )
    assert ENV_ID == "sioux_marl_v1"
    with pytest.raises(ConfigError, match="source"):
        env_identity(42)


def _rewrite_spec(folder, **changes):
    spec = json.loads((folder / "scenario.json").read_text())
    (folder / "scenario.json").write_text(json.dumps({**spec, **changes}))


def test_a_rebuild_elsewhere_is_the_same_task_though_its_hash_differs(scenario_copy, tmp_path):
    a = scenario_copy()
    b = shutil.copytree(a, tmp_path / "rebuilt")
    _rewrite_spec(b, source={"dialect": "sioux_falls", "dir": "../../elsewhere/sources"}, build="another command")
    assert scenario_hash(a) != scenario_hash(b)
    assert same_task(a, b) and same_task("paper_example", b)


@pytest.mark.parametrize("change", ["horizon", "network"])
def test_another_task_is_not_the_same_task(scenario_copy, tmp_path, change):
    a = scenario_copy()
    b = shutil.copytree(a, tmp_path / "other")
    if change == "horizon":
        _rewrite_spec(b, horizon_s=json.loads((a / "scenario.json").read_text())["horizon_s"] + 360)
    else:
        (b / "network.net.xml").write_bytes((b / "network.net.xml").read_bytes() + b" ")
    assert not same_task(a, b)


def queue_length(view):
    return -view.per_signal(view.halting)


def test_rewards_and_observations_other_than_the_papers_enter_the_identity():
    base = env_identity("paper_example")
    assert env_identity("paper_example", {}) == env_identity("paper_example", {"signal_reward": "paper"}) == base
    chosen = env_identity("paper_example", {"signal_reward": "queue", "signal_observation": "sumo_rl", "alpha1": 2.0})
    assert chosen == {**base, "signal_reward": "queue", "signal_observation": "sumo_rl"}  # coefficients: the env id's
    by_agent = task_choices({"route_reward": {"route_2": queue_length, "route_1": "travel_time"}})
    assert by_agent == {"route_reward": {"route_1": "travel_time", "route_2": f"{__name__}:queue_length"}}


def test_an_identity_with_another_reward_is_another_task():
    recorded = env_identity("paper_example", {"signal_reward": "queue"})
    require_same_task(recorded, "paper_example", "run/checkpoint.pt", {"signal_reward": "queue"})
    with pytest.raises(EnvVersionError, match="signal_reward 'queue'") as err:
        require_same_task(recorded, "paper_example", "run/checkpoint.pt")
    assert (err.value.field, err.value.value, err.value.allowed) == ("signal_reward", "queue", "paper")
    with pytest.raises(EnvVersionError) as err:
        require_same_task(env_identity("paper_example"), "paper_example", "x.json", {"route_observation": "my_obs:Obs"})
    assert (err.value.field, err.value.value) == ("route_observation", "paper")
    assert same_identity(recorded, {**recorded}) and not same_identity(recorded, env_identity("paper_example"))


def test_a_demand_model_enters_the_identity_only_where_it_is_not_the_scenarios_own():
    base = env_identity("paper_example")
    assert env_identity("paper_example", {"demand_model": "od"}) == env_identity("paper_example", {"demand_model": None}) == base
    replayed = env_identity("paper_example", {"demand_model": "source"})
    assert replayed == {**base, "demand_model": "source"} and not same_identity(replayed, base)
    with pytest.raises(EnvVersionError, match="demand_model 'source'") as err:
        require_same_task(replayed, "paper_example", "run/checkpoint.pt")
    assert (err.value.field, err.value.value, err.value.allowed) == ("demand_model", "source", None)


def test_halting_counts_enter_the_identity_only_where_they_are_not_the_scenarios_own(tmp_path):
    base = env_identity("paper_example")
    assert env_identity("paper_example", {"halting_counts": "per_second"}) == base
    summed = env_identity("paper_example", {"halting_counts": "lane_data"})
    assert summed == {**base, "halting_counts": "lane_data"} and not same_identity(summed, base)
    with pytest.raises(EnvVersionError, match="halting_counts 'lane_data'") as err:
        require_same_task(summed, "paper_example", "run/checkpoint.pt")
    assert (err.value.field, err.value.value, err.value.allowed) == ("halting_counts", "lane_data", None)
    # a scenario whose own count is the laneData's: there it is the per-second count that is recorded
    folder = tmp_path / "summed"
    shutil.copytree(resolve("paper_example"), folder)
    spec = json.loads((folder / "scenario.json").read_text())
    (folder / "scenario.json").write_text(json.dumps({**spec, "halting_counts": "lane_data"}))
    own = env_identity(folder)
    assert "halting_counts" not in own and env_identity(folder, {"halting_counts": "lane_data"}) == own
    assert env_identity(folder, {"halting_counts": "per_second"}) == {**own, "halting_counts": "per_second"}
    assert env_identity(load_scenario(folder), {"halting_counts": "per_second"})["halting_counts"] == "per_second"
