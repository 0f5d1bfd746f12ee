"""The env's episode log on its own (no SUMO): a header once, one whole row per episode, appended
to where it holds this log's rows, refused where it holds another table."""

import pytest

from sioux_marl.envs.episode_log import append_episode
from sioux_marl.errors import ConfigError


def test_a_header_once_then_one_row_per_episode(tmp_path):
    path = tmp_path / "deep" / "episodes.csv"
    append_episode(path, {"control_steps": 720, "episode": 0, "seed": 7, "arrived": 3000.5})
    append_episode(path, {"control_steps": 1440, "episode": 1, "seed": 8, "arrived": 3100.0})
    assert path.read_text() == "control_steps,episode,seed,arrived\n720,0,7,3000.5\n1440,1,8,3100.0\n"


def test_a_file_of_other_columns_is_refused_untouched(tmp_path):
    path = tmp_path / "episodes.csv"
    path.write_text("a,b\n1,2\n")
    with pytest.raises(ConfigError, match=r"episode_log.*a new file, or one of these columns"):
        append_episode(path, {"control_steps": 1, "episode": 0, "seed": 0})
    assert path.read_text() == "a,b\n1,2\n"
