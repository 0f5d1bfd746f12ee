"""Vehicle types beyond a scenario's single ``vehicle`` (imported networks, :mod:`.importer`).

``scenario.json`` may hold ``vehicle_types``: SUMO vType id -> {attribute: value}. They are
written as given into the route file the env generates, so every vType attribute SUMO knows works
and SUMO itself checks the values. ``od.csv`` may then have a ``vehicle_types`` column: per OD,
``id`` or ``id:share id:share ...``; the OD's vehicles take these types in these shares,
interleaved evenly (:func:`~sioux_marl.envs.demand.departures`). An empty cell, or no column, is
the ``vehicle`` type, id :data:`BUILTIN`, which ``vehicle_types`` may redefine.
"""

from __future__ import annotations

import math
import re

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.sources import read_number

BUILTIN = "car"  # the type the env writes from scenario.json's ``vehicle``
# SUMO ids hold no whitespace; ':' separates a share and '|' the routes of od.csv
_TYPE_ID = re.compile(r"^[^\s:|<>&\"']+$")
_ATTRIBUTE = re.compile(r"^[A-Za-z_][\w.\-]*$")


def check_vehicle_types(file, value) -> dict[str, dict[str, str]]:
    """scenario.json's ``vehicle_types``, validated: ids and attribute names SUMO can read, values
    strings or numbers (kept as text, SUMO parses them)."""
    if not isinstance(value, dict):
        raise ScenarioError(file, f"must be a JSON object of vType id -> attributes, got {value!r}", field="vehicle_types")
    out = {}
    for vid, attrs in value.items():
        where = f"vehicle_types.{vid}"
        if not _TYPE_ID.match(vid):
            raise ScenarioError(file, "not a usable vType id (no whitespace, ':', '|', quotes or markup)", field=where)
        if not isinstance(attrs, dict):
            raise ScenarioError(file, f"must be a JSON object of vType attributes, got {attrs!r}", field=where)
        for key, v in attrs.items():
            if key == "id" or not _ATTRIBUTE.match(key):
                raise ScenarioError(file, f"{key!r} is not a vType attribute name (the id is the key)", field=where)
            if isinstance(v, bool) or not isinstance(v, (str, int, float)) or (isinstance(v, float) and not math.isfinite(v)):
                raise ScenarioError(file, f"attribute {key!r} must be a string or a finite number, got {v!r}", field=where)
        out[vid] = {key: str(v) for key, v in attrs.items()}
    return out


def parse_shares(file, row: int, cell: str | None, known) -> tuple[tuple[str, float], ...]:
    """An od.csv ``vehicle_types`` cell as (type id, share) pairs summing to 1; () for an empty cell."""
    if cell is None or not cell.strip():
        return ()
    weights: dict[str, float] = {}
    for part in cell.split():
        vid, sep, text = part.partition(":")
        if vid not in known:
            raise ScenarioError(
                file,
                f"unknown vehicle type {vid!r}; scenario.json's vehicle_types has {sorted(known)}",
                row=row,
                field="vehicle_types",
            )
        if vid in weights:
            raise ScenarioError(file, f"vehicle type {vid!r} listed twice", row=row, field="vehicle_types")
        weights[vid] = read_number(file, row, "vehicle_types", text, maximum=1e9) if sep else 1.0
    total = math.fsum(weights.values())
    if total <= 0:
        raise ScenarioError(file, f"the shares of {cell!r} sum to 0", row=row, field="vehicle_types")
    return tuple((vid, w / total) for vid, w in weights.items())
