"""BenchMARL tasks from a scenario name or folder, without starting SUMO: a bundled name is its own
member, a folder is ``FOLDER`` with the folder in its config, and what is neither is refused before
BenchMARL sees it."""

import pickle

import pytest

pytest.importorskip("benchmarl")

from sioux_marl.errors import ConfigError, UnknownScenarioError  # noqa: E402
from sioux_marl.integrations.torchrl import SiouxMarlTask, benchmarl_task, torchrl_env  # noqa: E402
from sioux_marl.scenario.scenario_json import assets_root  # noqa: E402


def env_fun(task):
    return task.get_env_fun(num_envs=1, continuous_actions=False, seed=0, device="cpu")


def test_a_scenario_folder_is_the_folder_task_and_its_envs_run_that_folder(tmp_path):
    folder = assets_root() / "paper_example"  # a folder, named by path: not the bundled name
    task = benchmarl_task(folder, mode="signal", horizon_s=100)
    assert task.name == "FOLDER" and task.config == {"scenario": str(folder), "mode": "signal", "horizon_s": 100}
    fun = env_fun(task)
    assert fun.func is torchrl_env and fun.args == (str(folder), "signal") and fun.keywords["horizon_s"] == 100
    assert pickle.loads(pickle.dumps(task)) == task


def test_a_bundled_name_is_its_own_task():
    task = benchmarl_task("paper_example", horizon_s=100)
    assert task.name == "PAPER_EXAMPLE" and env_fun(task).args == ("paper_example", "joint")


def test_what_is_no_scenario_is_refused_before_benchmarl_sees_it():
    with pytest.raises(UnknownScenarioError, match="nowhere"):
        benchmarl_task("nowhere")
    with pytest.raises(ConfigError, match="scenario"):
        benchmarl_task(42)
    with pytest.raises(ConfigError, match="FOLDER"):
        env_fun(SiouxMarlTask.FOLDER.get_task({"mode": "joint"}))
