"""Scratch folders of envs (their route files) that a killed process cannot leave behind.

A folder is ``<tmp>/sioux_marl_<pid>_<random>`` holding ``.owner.lock``, flock-ed by its env for as
long as the env lives. Every new env first removes the folders whose lock it can take: their
owner died, however it died (SIGKILL, the OOM killer), as the OS drops a dead process's locks.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import weakref

try:
    import fcntl
except ImportError:  # Windows: no flock, so no sweeping either (a killed worker's folder stays)
    fcntl = None


TMP_PREFIX = "sioux_marl_"
_OWNER_LOCK = ".owner.lock"


class OwnedTempDir:
    """The env's scratch folder (its route file), marked live by an flock held as long as the env.

    The OS drops the lock when its process dies however it dies (SIGKILL, OOM killer), so a folder
    whose lock can be taken was left by a dead process and is safe to remove; process ids, which
    the OS reuses, are in the name only to tell a reader whose folder it is.
    """

    def __init__(self):
        if fcntl is None:
            self._plain = tempfile.TemporaryDirectory(prefix=TMP_PREFIX)
            self.name = self._plain.name
            return
        remove_orphaned_temp_dirs()
        self.name = tempfile.mkdtemp(prefix=f"{TMP_PREFIX}{os.getpid()}_")
        staging = os.path.join(self.name, _OWNER_LOCK + ".new")
        fd = os.open(staging, os.O_RDONLY | os.O_CREAT | os.O_EXCL, 0o600)
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        # Published under the swept name only once locked: a sweep never finds this lock free.
        os.rename(staging, os.path.join(self.name, _OWNER_LOCK))
        self._finalizer = weakref.finalize(self, _remove_locked, self.name, fd, os.getpid())

    def cleanup(self) -> None:
        if fcntl is None:
            self._plain.cleanup()
        else:
            self._finalizer()


def _remove_locked(path: str, fd: int, owner: int | None = None) -> None:
    try:
        # A forked child that exits through atexit shares the lock but not the folder's use.
        if owner is None or owner == os.getpid():
            shutil.rmtree(path, ignore_errors=True)
    finally:
        os.close(fd)  # after the removal, so that no sweep starts on a half-removed folder


def remove_orphaned_temp_dirs(root: str | None = None) -> list[str]:
    """Remove the ``sioux_marl_*`` folders (under ``root``, default the temp dir) of dead envs.

    Folders without an owner lock (being created this instant, or made by an older version) and
    folders of other users are left alone. Returns the removed paths. Every new env calls it.
    """
    if fcntl is None:
        return []
    root = tempfile.gettempdir() if root is None else root
    removed = []
    try:
        entries = list(os.scandir(root))
    except OSError:
        return removed
    for entry in entries:
        try:
            if (
                not entry.name.startswith(TMP_PREFIX)
                or not entry.is_dir(follow_symlinks=False)
                or entry.stat().st_uid != os.getuid()
            ):
                continue
            fd = os.open(os.path.join(entry.path, _OWNER_LOCK), os.O_RDONLY)
        except OSError:
            continue
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)  # its owner lives
            continue
        _remove_locked(entry.path, fd)
        removed.append(entry.path)
    return removed
