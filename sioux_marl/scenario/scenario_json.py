"""Find a scenario folder and read its ``scenario.json`` (no network, no tables).

``scenario.json`` names the folder's files (``files``: network, signals, demand, profiles), the
episode's ``horizon_s`` and ``period_s``, the ``fixed_time`` plan's ``green_s``/``yellow_s`` and
optionally the ``vehicle``'s size and dynamics, ``vehicle_types``, ``uncontrolled_signals``,
``source_routes`` (with ``format`` 2) and ``halting_counts``. Its numbers must lie within the bounds
of :mod:`.loader`'s table (:data:`MAX_HORIZON_S`, :data:`MAX_GREEN_S`, :data:`MAX_YELLOW_S`,
:data:`VEHICLE_BOUNDS`); each bad key raises a :class:`~sioux_marl.errors.ScenarioError` naming it.
"""

from __future__ import annotations

import json
import math
import numbers
from pathlib import Path

from sioux_marl.errors import ScenarioError, UnknownScenarioError
from sioux_marl.scenario.model import HALTING_COUNTS
from sioux_marl.scenario.vtypes import check_vehicle_types

# "format": 1 (absent: the bundled scenarios) names routes by their junctions; 2 may give them as
# edges too (od.csv's route_edges), so that parallel edges can be told apart, and may name the
# source route files that SUMO replays as they are (source_routes, from source_begin_s).
FORMAT = 2
FORMATS = (1, 2)

MAX_HORIZON_S = 86_400
MAX_GREEN_S = 3_600.0
MAX_YELLOW_S = 60.0
VEHICLE_BOUNDS = {"length_m": 50.0, "accel_m_s2": 20.0, "decel_m_s2": 20.0, "max_speed_m_s": 100.0}


def assets_root() -> Path:
    """The bundled scenarios: inside the installed package, or the repository's ``assets/``."""
    here = Path(__file__).resolve().parent.parent
    for root in (here / "assets", here.parent / "assets"):
        if root.is_dir():
            return root
    raise UnknownScenarioError(f"bundled assets not found next to {here}")


def available_scenarios() -> tuple[str, ...]:
    return tuple(sorted(p.parent.name for p in assets_root().glob("*/scenario.json")))


def resolve(scenario: str | Path) -> Path:
    path = Path(scenario)
    if (path / "scenario.json").is_file():
        return path
    if isinstance(scenario, str) and "/" not in scenario and (assets_root() / scenario / "scenario.json").is_file():
        return assets_root() / scenario
    raise UnknownScenarioError(
        f"unknown scenario {str(scenario)!r}: not a bundled name {list(available_scenarios())} nor a folder holding scenario.json"
    )


def read_spec(path: Path) -> dict:
    """``path/scenario.json``, checked key by key (a :class:`~sioux_marl.errors.ScenarioError` names the
    key), with ``format`` filled in (1 if absent)."""
    file = path / "scenario.json"
    try:
        spec = json.loads(file.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ScenarioError(file, f"invalid JSON: {exc}") from None
    except (UnicodeDecodeError, RecursionError) as exc:
        raise ScenarioError(file, f"not readable as JSON text: {type(exc).__name__}") from None
    if not isinstance(spec, dict):
        raise ScenarioError(file, f"must hold a JSON object, got {type(spec).__name__}")
    for key in ("name", "horizon_s", "period_s", "files", "fixed_time"):
        if key not in spec:
            raise ScenarioError(file, "missing key", field=key)
    if not isinstance(spec["name"], str):
        raise ScenarioError(file, f"must be a string, got {spec['name']!r}", field="name")
    for key in ("files", "fixed_time", "vehicle"):
        if not isinstance(spec.get(key, {}), dict):
            raise ScenarioError(file, f"must be a JSON object, got {spec[key]!r}", field=key)
    for key in ("network", "signals", "demand", "profiles"):
        if key not in spec["files"]:
            raise ScenarioError(file, "missing key", field=f"files.{key}")
        if not isinstance(spec["files"][key], str):
            raise ScenarioError(file, f"must be a file name, got {spec['files'][key]!r}", field=f"files.{key}")
    spec["format"] = spec.get("format", 1)
    if isinstance(spec["format"], bool) or spec["format"] not in FORMATS:
        raise ScenarioError(file, f"format {spec['format']!r} is not one this version reads: {list(FORMATS)}", field="format")
    h = _json_number(file, "horizon_s", spec["horizon_s"], 1, MAX_HORIZON_S, integer=True)
    _json_number(file, "period_s", spec["period_s"], 1, h, integer=True)
    if h % spec["period_s"]:
        raise ScenarioError(
            file, f"horizon_s={h!r} must be a positive multiple of period_s={spec['period_s']!r}", field="horizon_s"
        )
    for key, lo, hi in (("green_s", 1.0, MAX_GREEN_S), ("yellow_s", 0.0, MAX_YELLOW_S)):
        if key in spec["fixed_time"]:
            _json_number(file, f"fixed_time.{key}", spec["fixed_time"][key], lo, hi)
    for key, value in spec.get("vehicle", {}).items():
        if key not in VEHICLE_BOUNDS:
            raise ScenarioError(file, f"unknown key; known: {sorted(VEHICLE_BOUNDS)}", field=f"vehicle.{key}")
        _json_number(file, f"vehicle.{key}", value, 0.0, VEHICLE_BOUNDS[key], open_lo=True)
    spec["vehicle_types"] = check_vehicle_types(file, spec.get("vehicle_types", {}))
    uncontrolled = spec.get("uncontrolled_signals", [])
    if not isinstance(uncontrolled, list) or not all(isinstance(j, str) for j in uncontrolled):
        raise ScenarioError(file, f"must be a list of traffic-light ids, got {uncontrolled!r}", field="uncontrolled_signals")
    sources = spec.get("source_routes", [])
    if not isinstance(sources, list) or not all(isinstance(f, str) for f in sources):
        raise ScenarioError(file, f"must be a list of route file names, got {sources!r}", field="source_routes")
    if sources and spec["format"] < 2:
        raise ScenarioError(file, f"source_routes needs format {FORMAT}", field="source_routes")
    if sources:
        _json_number(file, "source_begin_s", spec.get("source_begin_s", 0), 0.0, math.inf)
    counts = spec.get("halting_counts", HALTING_COUNTS[0])
    if counts not in HALTING_COUNTS:
        raise ScenarioError(file, f"{counts!r} is not one of {list(HALTING_COUNTS)}", field="halting_counts")
    return spec


def spec_files(spec: dict) -> list[str]:
    """The files a scenario.json names, relative to its folder (``/``-separated): what is loaded
    and hashed."""
    return [*(Path(v).as_posix() for v in spec["files"].values()), *(Path(v).as_posix() for v in spec.get("source_routes", []))]


def _range_text(lo, hi, open_lo: bool = False) -> str:
    return f"{'(' if open_lo else '['}{lo:g}, {hi:g}]"


def _json_number(file, field, value, lo, hi, *, integer=False, open_lo=False):
    # bool is an int to Python but never a meaningful count of seconds or metres
    kinds = numbers.Integral if integer else numbers.Real
    if isinstance(value, bool) or not isinstance(value, kinds):
        raise ScenarioError(file, f"{value!r} is not {'an integer' if integer else 'a number'}", field=field)
    if not (integer or math.isfinite(value)) or not (lo < value if open_lo else lo <= value) or value > hi:
        raise ScenarioError(file, f"{value!r} is outside the allowed range {_range_text(lo, hi, open_lo)}", field=field)
    return value
