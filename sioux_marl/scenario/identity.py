"""What a result was computed on: the env version and a content hash of the scenario folder.

    scenario_hash("assets/sioux_falls")    # sha256 hex of scenario.json and the files it names
    env_identity("sioux_falls")            # {"env": "sioux_marl_v1", "scenario": "sioux_falls", "scenario_hash": "…"}
    env_identity(env)                      # the same, plus each reward or observation that is not the paper's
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
from sioux_marl.scenario.model import HALTING_COUNTS, Scenario
from sioux_marl.scenario.scenario_json import read_spec, resolve, spec_files
from sioux_marl.version import ENV_ID, PAPER_CHOICE, SCENARIO_CHOICES, TASK_CHOICES, UNVERSIONED_ENV


def loaded_files(folder: str | Path) -> dict[str, Path]:
    """The files the loader reads from a scenario folder: relative path -> path, sorted."""
    root = Path(folder)
    if not (root / "scenario.json").is_file():
        raise ScenarioError(root / "scenario.json", "file not found")
    spec = read_spec(root)
    names = {"scenario.json", *spec_files(spec)}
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
    specs = [{k: v for k, v in read_spec(root).items() if k not in PROVENANCE} for root in (a, b)]
    return specs[0] == specs[1] and all(ours[n].read_bytes() == theirs[n].read_bytes() for n in ours if n != "scenario.json")


def choice_name(value: Any) -> Any:
    """How an identity records a reward or observation choice: a name as given, a class or function
    as ``"module:qualname"``, a mapping per agent as a dict of those."""
    if isinstance(value, str):
        return value
    if isinstance(value, Mapping):
        return {str(k): choice_name(v) for k, v in sorted(value.items(), key=lambda kv: str(kv[0]))}
    target = value if hasattr(value, "__qualname__") else type(value)  # an instance of a class: its class
    return f"{target.__module__}:{target.__qualname__}"


def task_choices(config: Any) -> dict[str, Any]:
    """The rewards and observations of ``config`` (an EnvConfig or a dict of ``parallel_env``
    settings) that are not the paper's, by :func:`choice_name`."""
    if config is None:
        return {}
    get = config.get if isinstance(config, Mapping) else (lambda k, d: getattr(config, k, d))
    named = {k: choice_name(get(k, PAPER_CHOICE)) for k in TASK_CHOICES}
    return {k: v for k, v in named.items() if v != PAPER_CHOICE}


def env_identity(source: Any, config: Any = None) -> dict[str, Any]:
    """``{"env", "scenario", "scenario_hash"}`` of an env, a :class:`~sioux_marl.scenario.Scenario`,
    or a bundled scenario name or folder (read as the current package's env would load it), and the
    rewards and observations chosen that are not the paper's (:func:`task_choices` of an env's
    config, or of ``config``: the settings a run or an evaluation gave the env)."""
    env = ENV_ID
    inner = getattr(source, "unwrapped", source)  # the env under PettingZoo's AEC wrappers
    if isinstance(getattr(inner, "scenario", None), Scenario):
        env = inner.metadata.get("name", ENV_ID)
        source = inner.scenario
        config = inner.config if config is None else config
    chosen = task_choices(config)
    if isinstance(source, Scenario):
        own = _scenario_choices(config, _scenario_defaults(bool(source.source_routes), source.halting_counts))
        return {"env": env, "scenario": source.name, "scenario_hash": source.content_hash, **chosen, **own}
    if not isinstance(source, (str, Path)):
        raise ConfigError("source", type(source).__name__, "a sioux_marl env, a Scenario, or a bundled scenario name or folder")
    root = resolve(source)
    spec = read_spec(root)
    own = _scenario_choices(
        config, _scenario_defaults(bool(spec.get("source_routes")), spec.get("halting_counts", HALTING_COUNTS[0]))
    )
    return {"env": env, "scenario": spec["name"], "scenario_hash": scenario_hash(root), **chosen, **own}


def _scenario_defaults(replays: bool, halting_counts: str) -> dict[str, str]:
    """A scenario's own value of each of :data:`~sioux_marl.version.SCENARIO_CHOICES` (``replays``:
    it has route files of its own)."""
    return dict(zip(SCENARIO_CHOICES, ("source" if replays else "od", halting_counts), strict=True))


def _scenario_choices(config: Any, own: Mapping[str, str]) -> dict[str, str]:
    """Each of :data:`~sioux_marl.version.SCENARIO_CHOICES` where ``config`` chose other than the
    scenario's ``own``."""
    if config is None:
        return {}
    get = config.get if isinstance(config, Mapping) else (lambda k: getattr(config, k, None))
    given = {k: get(k) for k in SCENARIO_CHOICES}
    return {k: v for k, v in given.items() if v not in (None, own[k])}


def same_identity(a: Mapping[str, Any], b: Mapping[str, Any]) -> bool:
    """Whether two identities are one task: env id, scenario hash, rewards and observations (a
    choice an identity leaves out is the paper's)."""
    keys = ("env", "scenario_hash", *SCENARIO_CHOICES)
    return all(a.get(k) == b.get(k) for k in keys) and task_choices(a) == task_choices(b)


def require_same_task(recorded: Mapping[str, Any] | None, scenario: Any, path: str | Path, config: Any = None) -> None:
    """Refuse a result (a checkpoint, an evaluation, a table) whose ``recorded`` identity is not what
    ``scenario`` (with the rewards and observations of ``config``) gives today: it was computed on
    another task (other signals, rewards, observations or network), so it must neither be reported
    as this one's nor mixed with it. ``None``: the result records no identity, so it predates
    versioning (:data:`~sioux_marl.version.UNVERSIONED_ENV`)."""
    current = env_identity(scenario, config)
    note = ""
    if recorded is None:
        recorded = {"env": UNVERSIONED_ENV, "scenario": current["scenario"], "scenario_hash": None}
        note = f" (it records no env id: made before ids were recorded, so taken as {UNVERSIONED_ENV})"
    if not same_identity(recorded, current):
        raise EnvVersionError(str(path), dict(recorded), current, note)
