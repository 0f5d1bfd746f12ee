"""What a killed process leaves behind (issue 21 item 7) and actions past int64 (item 6)."""

from __future__ import annotations

import fcntl
import gc
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

import sioux_marl
from sioux_marl.envs.tempdir import remove_orphaned_temp_dirs
from sioux_marl.errors import InvalidActionError

_OWNER = """
import sys, time
import sioux_marl
env = sioux_marl.parallel_env("paper_example", horizon_s=10)
env.reset(seed=0)
print(env._tmp.name, flush=True)
time.sleep(600)
"""


@pytest.fixture
def private_tmp(tmp_path, monkeypatch):
    """Envs of this test (and its subprocesses) make and sweep their folders here only, so that
    the sweep under test never meets the folders of other runs on this machine."""
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    return tmp_path


def _owner(tmp: Path) -> tuple[subprocess.Popen, Path]:
    proc = subprocess.Popen(
        [sys.executable, "-c", _OWNER], stdout=subprocess.PIPE, text=True, env=os.environ | {"TMPDIR": str(tmp)}
    )
    folder = Path(proc.stdout.readline().strip())
    assert folder.parent == tmp and (folder / "routes.rou.xml").is_file(), folder
    return proc, folder


def test_a_killed_envs_folder_is_removed_by_the_next_env_and_live_ones_are_kept(private_tmp):
    victim, victim_dir = _owner(private_tmp)
    survivor, survivor_dir = _owner(private_tmp)
    try:
        legacy = private_tmp / "sioux_marl_made_by_an_older_version"  # no owner lock: never judged dead
        legacy.mkdir()
        (legacy / "routes.rou.xml").write_text("<routes/>")
        victim.kill()
        victim.wait(timeout=30)
        assert victim_dir.is_dir()  # SIGKILL ran no cleanup
        env = sioux_marl.parallel_env("paper_example", horizon_s=10)
        own = Path(env._tmp.name)
        assert not victim_dir.exists()
        assert (survivor_dir / "routes.rou.xml").is_file() and legacy.is_dir() and own.is_dir()
        assert own.name.startswith(f"sioux_marl_{os.getpid()}_")

        survivor.kill()
        survivor.wait(timeout=30)
        other = sioux_marl.parallel_env("paper_example", horizon_s=10)  # a second env of this live process
        assert not survivor_dir.exists()
        assert own.is_dir() and Path(other._tmp.name).is_dir() and legacy.is_dir()
        env.close()
        other.close()
        del env, other
        gc.collect()
        assert not own.exists()  # a closed, dropped env removes its own folder, as before
    finally:
        for proc in (victim, survivor):
            if proc.poll() is None:
                proc.kill()
                proc.wait(timeout=30)


def test_the_lock_decides_not_the_pid(private_tmp):
    """A folder named after a live pid (this one: pids are reused) whose lock is free is an orphan;
    one whose lock is held is kept, whatever its name."""
    orphan = private_tmp / f"sioux_marl_{os.getpid()}_reused"
    orphan.mkdir()
    (orphan / ".owner.lock").touch()
    held = private_tmp / "sioux_marl_999999999_held"
    held.mkdir()
    fd = os.open(held / ".owner.lock", os.O_RDONLY | os.O_CREAT)
    fcntl.flock(fd, fcntl.LOCK_EX)
    try:
        not_a_dir = private_tmp / "sioux_marl_file"
        not_a_dir.write_text("x")
        assert remove_orphaned_temp_dirs() == [str(orphan)]
        assert held.is_dir() and not_a_dir.is_file()
    finally:
        os.close(fd)
    assert remove_orphaned_temp_dirs(str(private_tmp)) == [str(held)]


@pytest.fixture
def live_env():
    env = sioux_marl.parallel_env("paper_example", horizon_s=50)
    env.reset(seed=0)
    yield env
    env.close()


@pytest.mark.parametrize("huge", [2**70, -(2**70), np.uint64(2**64 - 1), np.array(2**70)])
def test_an_action_past_int64_is_an_invalid_action_naming_agent_and_range(live_env, huge):
    env = live_env
    agent = env.agents[1]
    n = env.action_space(agent).n
    actions = {a: 0 for a in env.agents} | {agent: huge}
    with pytest.raises(InvalidActionError, match=rf"action of '{agent}' is -?\d+, outside \[0, {n - 1}\]"):
        env.step(actions)
    env.step({a: 0 for a in env.agents})  # still usable
