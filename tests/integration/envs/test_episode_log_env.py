"""The env logs each finished episode when asked: its control steps so far, index, seed and metrics,
the same metrics the episode ends with; nothing without the option."""

import csv

import pytest

import sioux_marl
from sioux_marl.errors import ConfigError


def test_each_finished_episode_is_one_row_with_its_metrics(tmp_path):
    log = tmp_path / "episodes.csv"
    env = sioux_marl.parallel_env("paper_example", horizon_s=50, episode_log=str(log))
    ends = []
    for seed in (3, 4):
        env.reset(seed=seed)
        while env.agents:
            env.step({a: 0 for a in env.agents})
        ends.append(env.episode_metrics())
    env.reset(seed=5)
    env.step({a: 0 for a in env.agents})  # an unfinished episode is not logged
    env.close()
    rows = list(csv.DictReader(log.open()))
    assert [(r["control_steps"], r["episode"], r["seed"]) for r in rows] == [("10", "0", "3"), ("20", "1", "4")]
    for row, end in zip(rows, ends):
        assert float(row["arrived"]) == end["arrived"] and float(row["average_delay_all_s"]) == pytest.approx(
            end["average_delay_all_s"]
        )


def test_no_option_no_log_and_a_bad_one_is_named(tmp_path):
    with pytest.raises(ConfigError, match="episode_log"):
        sioux_marl.parallel_env("paper_example", episode_log=3)
    env = sioux_marl.parallel_env("paper_example", horizon_s=50)
    env.reset(seed=0)
    while env.agents:
        env.step({a: 0 for a in env.agents})
    env.close()
    assert not list(tmp_path.iterdir())
