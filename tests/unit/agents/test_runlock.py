"""The run directory's lock on its own (no SUMO): one holder at a time, in this process or another;
the refused one names the holder's pid; the kernel frees it when the holder dies, even by SIGKILL;
the lock file never makes a directory look like a run."""

import os
import signal
import subprocess
import sys
import time

import pytest

from sioux_marl.agents.rundir import claim_run_dir
from sioux_marl.agents.runlock import LOCK, RunLock
from sioux_marl.errors import RunDirError, RunLockedError

HOLD = """
import sys, time
from sioux_marl.agents.runlock import RunLock
with RunLock(sys.argv[1]):
    print("held", flush=True)
    time.sleep(120)
"""


def test_a_second_holder_in_the_same_process_is_refused_naming_this_pid(tmp_path):
    with RunLock(tmp_path):
        with pytest.raises(RunLockedError, match=rf"is in use by process {os.getpid()}, which holds its lock run.lock") as info:
            with RunLock(tmp_path):
                pass
        assert info.value.holder == os.getpid() and info.value.path == str(tmp_path)
    with RunLock(tmp_path):  # released on exit: the next one gets it
        pass


@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGTERM])
def test_another_process_holding_it_is_named_and_its_death_frees_the_lock(tmp_path, how):
    holder = subprocess.Popen([sys.executable, "-c", HOLD, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(RunLockedError, match=rf"process {holder.pid}.*kill -TERM {holder.pid}"):
            with RunLock(tmp_path):
                pass
    finally:
        holder.send_signal(how)
        holder.wait(timeout=30)
    deadline = time.monotonic() + 10
    while True:  # the kernel drops the lock as the process's files close
        try:
            with RunLock(tmp_path):
                break
        except RunLockedError:
            assert time.monotonic() < deadline
            time.sleep(0.01)


def test_a_missing_directory_is_made_only_when_asked(tmp_path):
    with pytest.raises(RunDirError, match="nowhere: does not exist"):
        with RunLock(tmp_path / "nowhere"):
            pass
    with RunLock(tmp_path / "new" / "run", create=True):
        assert (tmp_path / "new" / "run" / LOCK).read_text() == f"{os.getpid()}\n"
    assert not (tmp_path / "new" / "run").exists()  # nothing was written there: it goes again
    with RunLock(tmp_path / "new" / "run", create=True):
        (tmp_path / "new" / "run" / "args.json").write_text("{}")
    assert (tmp_path / "new" / "run" / LOCK).is_file()


def test_the_lock_file_is_not_a_run_and_overwrite_leaves_it(tmp_path):
    with RunLock(tmp_path):
        claim_run_dir(tmp_path, overwrite=False)  # only run.lock there: no run to refuse
        claim_run_dir(tmp_path, overwrite=True)
        assert (tmp_path / LOCK).is_file()
