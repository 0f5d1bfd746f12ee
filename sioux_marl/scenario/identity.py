"""What a result was computed on: the env version and a content hash of the scenario folder.

    scenario_hash("assets/sioux_falls")    # sha256 hex of scenario.json and the files it names
    env_identity("sioux_falls")            # {"env": "sioux_marl_v1", "scenario": "sioux_falls", "scenario_hash": "…"}
    same_task(folder_a, folder_b)          # the same task, even where a rebuild elsewhere changed the hash

The hash covers exactly what :func:`~sioux_marl.scenario.loader.load_scenario` reads, i.e.
``scenario.json`` and every file its ``files`` entry names, each keyed by its path relative to the
folder (``/``-separated) and taken byte for byte. It leaves out ``sources/`` and anything else in
the folder: those only rebuild the loaded files (``sioux_marl.scenario.build``), so a change there
that does not change them does not change the task, while a rebuild that does is seen in the files
themselves. File names, modification times and the folder's location do not count, so a copy of
the folder hashes the same; a byte changed in a loaded file (a line-ending conversion included)
changes the hash. A rebuild into another folder records another relative ``source.dir`` in
``scenario.json`` and so hashes differently; :func:`same_task` takes such folders as one task.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from sioux_marl.errors import ConfigError, EnvVersionError, ScenarioError
from sioux_marl.scenario.digest import files_digest
from sioux_marl.scenario.loader import _spec, resolve
from sioux_marl.scenario.model import Scenario
from sioux_marl.version import ENV_ID, UNVERSIONED_ENV


def loaded_files(folder: str | Path) -> dict[str, Path]:
    """The files the loader reads from a scenario folder: relative path -> path, sorted."""
    root = Path(folder)
    if not (root / "scenario.json").is_file():
        raise ScenarioError(root / "scenario.json", "file not found")
    spec = _spec(root)
    names = {"scenario.json", *(Path(v).as_posix() for v in spec["files"].values())}
    files = {}
    for name in sorted(names):
        path = root / name
        if not path.is_file():
            raise ScenarioError(path, "file not found")
        files[name] = path
    return files


def scenario_hash(folder: str | Path) -> str:
    """sha256 (hex) over the sorted relative paths and bytes of the files the loader reads."""
    return files_digest(loaded_files(folder))


# scenario.json's record of where the folder came from: a rebuild into another folder writes
# ``source.dir`` as another relative path, the same task all the same.
PROVENANCE = ("source", "build")


def same_task(a: str | Path, b: str | Path) -> bool:
    """Whether two scenario folders (or bundled names) pose the same task: one content hash, or the
    same loaded files byte for byte with ``scenario.json`` equal as data but for :data:`PROVENANCE`."""
    a, b = resolve(a), resolve(b)
    if scenario_hash(a) == scenario_hash(b):
        return True
    ours, theirs = loaded_files(a), loaded_files(b)
    if list(ours) != list(theirs):
        return False
    specs = [{k: v for k, v in _spec(root).items() if k not in PROVENANCE} for root in (a, b)]
    return specs[0] == specs[1] and all(ours[n].read_bytes() == theirs[n].read_bytes() for n in ours if n != "scenario.json")


def env_identity(source: Any) -> dict[str, str]:
    """``{"env", "scenario", "scenario_hash"}`` of an env, a :class:`~sioux_marl.scenario.Scenario`,
    or a bundled scenario name or folder (read as the current package's env would load it)."""
    env = ENV_ID
    inner = getattr(source, "unwrapped", source)  # the env under PettingZoo's AEC wrappers
    if isinstance(getattr(inner, "scenario", None), Scenario):
        env = inner.metadata.get("name", ENV_ID)
        source = inner.scenario
    if isinstance(source, Scenario):
        return {"env": env, "scenario": source.name, "scenario_hash": source.content_hash}
    if not isinstance(source, (str, Path)):
        raise ConfigError("source", type(source).__name__, "a sioux_marl env, a Scenario, or a bundled scenario name or folder")
    root = resolve(source)
    return {"env": env, "scenario": _spec(root)["name"], "scenario_hash": scenario_hash(root)}


def require_same_task(recorded: Mapping[str, Any] | None, scenario: Any, path: str | Path) -> None:
    """Refuse a result (a checkpoint, an evaluation, a table) whose ``recorded`` identity is not what
    ``scenario`` gives today: it was computed on another task (other signals, rewards or network),
    so it must neither be reported as this one's nor mixed with it. ``None``: the result records no
    identity, so it predates versioning (:data:`~sioux_marl.version.UNVERSIONED_ENV`)."""
    current = env_identity(scenario)
    note = ""
    if recorded is None:
        recorded = {"env": UNVERSIONED_ENV, "scenario": current["scenario"], "scenario_hash": None}
        note = f" (it records no env id: made before ids were recorded, so taken as {UNVERSIONED_ENV})"
    if (recorded.get("env"), recorded.get("scenario_hash")) != (current["env"], current["scenario_hash"]):
        raise EnvVersionError(str(path), dict(recorded), current, note)
