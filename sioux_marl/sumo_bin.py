"""Locating SUMO's binaries (``sumo``, ``sumo-gui``, ``netconvert``) without starting anything, and
the command line that runs a simulation (:func:`sumo_command`).

The ``eclipse-sumo`` wheel ships the binaries and sets ``SUMO_HOME`` when imported; a system
install on ``PATH`` works as well.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Sequence
from pathlib import Path

from sioux_marl.errors import SumoNotFoundError

_INSTALL_HINT = "install it with `pip install eclipse-sumo libsumo sumolib` or set SUMO_HOME"


def sumo_home() -> Path | None:
    """SUMO_HOME from the environment, else from the ``eclipse-sumo`` wheel, else None."""
    home = os.environ.get("SUMO_HOME")
    if home:
        return Path(home)
    try:
        import sumo  # the eclipse-sumo wheel; it exports SUMO_HOME
    except ImportError:
        return None
    home = getattr(sumo, "SUMO_HOME", None) or os.environ.get("SUMO_HOME")
    return Path(home) if home else None


def find_binary(name: str) -> str:
    """Full path of a SUMO binary such as ``sumo`` or ``netconvert``; SumoNotFoundError if absent."""
    candidates = []
    home = sumo_home()
    if home is not None:
        candidates.append(home / "bin" / name)
    try:
        import sumo

        candidates.append(Path(sumo.__file__).parent / "bin" / name)
    except ImportError:
        pass
    for path in candidates:
        if path.is_file() and os.access(path, os.X_OK):
            return str(path)
    found = shutil.which(name)
    if found:
        return found
    raise SumoNotFoundError(
        f"SUMO binary '{name}' not found (looked in {[str(c) for c in candidates]} and PATH); {_INSTALL_HINT}"
    )


def sumo_command(
    net_file,
    route_file,
    *,
    seed: int,
    additional: Sequence[str] = (),
    time_to_teleport: float,
    gui: bool = False,
    options: Sequence[str] = (),
) -> list[str]:
    """The SUMO command line of a run (public so that benchmarks drive SUMO exactly as the env does)."""
    binary = find_binary("sumo-gui" if gui else "sumo")
    cmd = [
        binary,
        "-n",
        str(net_file),
        "-r",
        str(route_file) if isinstance(route_file, (str, Path)) else ",".join(str(r) for r in route_file),
        "--seed",
        str(int(seed)),
        "--step-length",
        "1",
        "--time-to-teleport",
        f"{time_to_teleport:g}",
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
        "--duration-log.statistics",
        "true",
        "--collision.action",
        "warn",
        *options,
    ]
    if "--log" not in options:  # the statistics would otherwise be printed at close
        cmd += ["--verbose", "false", "--log", os.devnull]
    if additional:
        cmd += ["-a", ",".join(str(a) for a in additional)]
    if gui:
        cmd += ["--start", "true", "--quit-on-end", "true"]
    return cmd
