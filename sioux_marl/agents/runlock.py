"""One process at a time per run directory: an exclusive OS lock on ``<run>/run.lock``.

    with RunLock("runs/joint"):      # RunLockedError if another live process holds it
        ...                          # train, resume, overwrite or export

The lock is ``flock(2)``'s: the kernel releases it when the holder exits, however it dies (SIGKILL
included), so a stale lock never needs clearing by hand. The holder writes its pid into the file,
which the refused process names. The file stays (removing it on release would let two processes
lock two different files of one name); it is not one of the run's files, so it never makes a
directory look like a run.
"""

from __future__ import annotations

import os
from pathlib import Path

from sioux_marl.errors import RunDirError, RunLockedError

try:
    import fcntl
except ImportError:  # Windows: no flock
    fcntl = None

LOCK = "run.lock"


class RunLock:
    """Holds ``run_dir``'s lock from ``__enter__`` to ``__exit__`` (not re-entrant: a second
    RunLock on the same directory, in this process or another, is refused). ``create``: make the
    directory (with its parents) where it does not exist yet, as for a fresh run; if nothing but
    the lock is in it at the end (the run failed before it wrote a file), it is removed again."""

    def __init__(self, run_dir: str | Path, create: bool = False):
        self.run_dir, self.create, self._fd, self._made = Path(run_dir), create, None, False

    def __enter__(self) -> RunLock:
        if fcntl is None:
            raise RunDirError(self.run_dir, "cannot be locked on this platform (no fcntl)", "run on Linux or macOS")
        if self.create:
            self._made = not self.run_dir.exists()
            self.run_dir.mkdir(parents=True, exist_ok=True)
        elif not self.run_dir.is_dir():
            raise RunDirError(self.run_dir, "does not exist", "name a training run directory (one that holds checkpoint.pt)")
        fd = os.open(self.run_dir / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = _pid_in(fd)
            os.close(fd)
            raise RunLockedError(str(self.run_dir), holder) from None
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        self._fd = fd
        return self

    def __exit__(self, *exc: object) -> None:
        if self._fd is not None:
            if self._made and [p.name for p in self.run_dir.iterdir()] == [LOCK]:  # made for a run that never started
                os.unlink(self.run_dir / LOCK)
                self.run_dir.rmdir()
            os.ftruncate(self._fd, 0)
            os.close(self._fd)  # closing the last descriptor of the open file releases the lock
            self._fd = None


def _pid_in(fd: int) -> int | None:
    try:
        return int(os.pread(fd, 32, 0).decode().strip())
    except (OSError, ValueError):  # the holder is between truncating and writing its pid
        return None
