"""Demand read from SUMO route files (:mod:`.importer`), without running SUMO.

Every ``<vehicle>``, ``<trip>`` and ``<flow>`` becomes a :class:`DemandItem`: when it departs (one
time, or a flow's interval and its expected number of vehicles), its routes (its own, a named
``<route>``, or a ``<routeDistribution>`` nested or named, each route with its probability) or
its ``from``/``to`` edges, and its vehicle type (a ``<vType>`` or a ``<vTypeDistribution>``).
Flows take ``vehsPerHour``, ``period`` (also ``exp(rate)``), ``probability`` (per one-second
step) or ``number``; ``end`` defaults to 24 h as in SUMO; ``<interval>`` blocks give their flows a
default begin and end. Elements that are not vehicle demand (persons, containers, stops of their
own), departures that are not a time (``triggered``), junction- or TAZ-only trips and repeated
routes are skipped and counted (:class:`Skipped`); malformed input raises a
:class:`~sioux_marl.errors.ScenarioError` naming the file and the element.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from sioux_marl.errors import ScenarioError

DEFAULT_TYPE = "DEFAULT_VEHTYPE"  # SUMO's type of a vehicle that names none
DAY_S = 86_400.0
VEHICLES = ("vehicle", "trip", "flow")
DEFINITIONS = ("vType", "vTypeDistribution", "route", "routeDistribution")
Routes = tuple[tuple[tuple[str, ...], float], ...]  # (edges, probability)


@dataclass(frozen=True)
class DemandItem:
    file: str
    element: str  # '<trip id="t1">', for messages and the report
    begin: float  # departure of one vehicle, or a flow's begin (s)
    end: float  # == begin for one vehicle
    count: float  # 1, or a flow's expected number of vehicles
    routes: Routes  # () for a trip given by its edges
    trip: tuple[str, str] | None  # (from edge, to edge) of a trip without a route
    vtype: str  # a vType or vTypeDistribution id


@dataclass
class Skipped:
    """What was left out, by reason: vehicles, elements and a first example."""

    reasons: dict[str, dict] = field(default_factory=dict)

    def add(self, reason: str, element: str, vehicles: float = 1.0) -> None:
        entry = self.reasons.setdefault(reason, {"vehicles": 0.0, "elements": 0, "example": element})
        entry["vehicles"] += vehicles
        entry["elements"] += 1

    def as_dict(self) -> dict[str, dict]:
        return {r: {**e, "vehicles": round(e["vehicles"], 3)} for r, e in sorted(self.reasons.items())}


@dataclass
class RouteFiles:
    items: list[DemandItem]
    vtypes: dict[str, dict[str, str]]  # vType id -> attributes (id left out)
    vtype_distributions: dict[str, tuple[tuple[str, float], ...]]  # id -> (vType id, probability)
    skipped: Skipped
    notes: list[str]


def seconds(file, element: str, attr: str, text: str, negative: bool = False) -> float:
    """A SUMO time: seconds, or ``[[D:]H:]M:S``; finite, and >= 0 unless ``negative``."""
    try:
        parts = [float(p) for p in text.split(":")]
    except ValueError:
        parts = []
    if not 1 <= len(parts) <= 4 or not all(math.isfinite(p) for p in parts):
        raise ScenarioError(file, f"{element}: {attr}={text!r} is not a time", field=attr)
    value = sum(p * f for p, f in zip(reversed(parts), (1, 60, 3600, 86_400)))
    if value < 0 and not negative:
        raise ScenarioError(file, f"{element}: {attr}={text!r} is negative; SUMO's times start at 0", field=attr)
    return value


def _number(file, element: str, el, attr: str, text: str | None = None) -> float:
    """An attribute's value (or ``text``) as a finite number >= 0, else a ScenarioError."""
    text = el.get(attr) if text is None else text
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value) or value < 0:
        raise ScenarioError(file, f"{element}: {attr}={text!r} is not a number >= 0", field=attr)
    return value


def _label(el) -> str:
    return f'<{el.tag} id="{el.get("id", "")}">'


def parse_xml(path: Path):
    """The root element of an XML file; ScenarioError naming the file if it is missing or not XML."""
    if not path.is_file():
        raise ScenarioError(path, "file not found")
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ScenarioError(path, f"not readable XML: {exc}") from None


def _elements(root) -> Iterable[tuple[object, dict[str, str]]]:
    """Top-level elements, those of ``<interval>`` blocks with the block's begin/end as defaults."""
    for el in root:
        if el.tag == "interval":
            defaults = {k: el.get(k) for k in ("begin", "end") if el.get(k) is not None}
            yield from ((child, defaults) for child in el)
        else:
            yield el, {}


class _Definitions:
    def __init__(self):
        self.routes: dict[str, tuple[str, ...]] = {}
        self.route_distributions: dict[str, Routes] = {}
        self.vtypes: dict[str, dict[str, str]] = {}
        self.vtype_distributions: dict[str, tuple[tuple[str, float], ...]] = {}

    def add(self, file, el) -> None:
        if el.tag == "vType":
            self._vtype(file, el)
        elif el.tag == "vTypeDistribution":
            if not el.get("id"):
                raise ScenarioError(file, "<vTypeDistribution> without an id", field="id")
            members = [(self._vtype(file, v), _number(file, _label(v), v, "probability", v.get("probability", "1"))) for v in el]
            if el.get("vTypes"):
                names = el.get("vTypes").split()
                probs = (el.get("probabilities") or "").split() or ["1"] * len(names)
                members += [(n, _number(file, _label(el), el, "probabilities", q)) for n, q in zip(names, probs)]
            self.vtype_distributions[el.get("id")] = _normalised(file, _label(el), members)
        elif el.tag == "route" and el.get("id"):
            self.routes[el.get("id")] = self.edges_of(file, _label(el), el)
        elif el.tag == "routeDistribution" and el.get("id"):
            self.route_distributions[el.get("id")] = self.distribution(file, el)

    def _vtype(self, file, el) -> str:
        vid = el.get("id")
        if not vid:
            raise ScenarioError(file, "<vType> without an id", field="id")
        self.vtypes[vid] = {k: v for k, v in el.attrib.items() if k not in ("id", "probability")}
        return vid

    def edges_of(self, file, element: str, route) -> tuple[str, ...]:
        if route.get("refId"):
            if route.get("refId") not in self.routes:
                raise ScenarioError(file, f"{element}: unknown route {route.get('refId')!r}", field="refId")
            return self.routes[route.get("refId")]
        edges = tuple((route.get("edges") or "").split())
        if not edges:
            raise ScenarioError(file, f"{element}: a route without edges", field="edges")
        return edges

    def distribution(self, file, el) -> Routes:
        members = [
            (self.edges_of(file, _label(el), r), _number(file, _label(el), r, "probability", r.get("probability", "1")))
            for r in el
            if r.tag == "route"
        ]
        return _normalised(file, _label(el), members)


def _normalised(file, element: str, members):
    total = math.fsum(p for _, p in members)
    if not members or not total > 0:
        raise ScenarioError(file, f"{element}: no members with a positive probability", field="probability")
    return tuple((m, p / total) for m, p in members)


def _flow_count(file, element: str, el, begin: float, end: float | None) -> tuple[float, float]:
    """(end, expected vehicles) of a flow: its rate over [begin, end), at most ``number``."""
    number = _number(file, element, el, "number") if el.get("number") is not None else None
    if el.get("vehsPerHour") is not None:
        rate = _number(file, element, el, "vehsPerHour") / 3600.0
    elif el.get("period") is not None:
        text = el.get("period")
        exp = text.startswith("exp(") and text.endswith(")")
        value = seconds(file, element, "period", text[4:-1] if exp else text)
        rate = value if exp else 1.0 / value if value > 0 else math.inf
    elif el.get("probability") is not None:
        rate = _number(file, element, el, "probability")  # per second: the env steps 1 s
    elif number is not None:
        return (DAY_S if end is None else end), number
    else:
        raise ScenarioError(file, f"{element}: a flow needs vehsPerHour, period, probability or number", field="number")
    if not math.isfinite(rate):
        raise ScenarioError(file, f"{element}: the flow's rate is not finite", field="period")
    if end is None:  # SUMO's default, or where ``number`` vehicles at this rate run out
        end = begin + number / rate if number is not None and rate > 0 else DAY_S
    expected = rate * max(end - begin, 0.0)
    return end, expected if number is None else min(number, expected)


def _item(file, el, defaults, defs: _Definitions, skipped: Skipped, notes: list[str]) -> DemandItem | None:
    element = _label(el)
    vtype = el.get("type", DEFAULT_TYPE)
    if vtype != DEFAULT_TYPE and vtype not in defs.vtypes and vtype not in defs.vtype_distributions:
        raise ScenarioError(file, f"{element}: unknown vType {vtype!r}", field="type")
    if el.tag == "flow":
        begin = seconds(file, element, "begin", el.get("begin", defaults.get("begin", "0")))
        end_text = el.get("end", defaults.get("end"))
        end, count = _flow_count(file, element, el, begin, None if end_text is None else seconds(file, element, "end", end_text))
    else:
        depart = el.get("depart")
        if depart is None:
            raise ScenarioError(file, f"{element}: no depart time", field="depart")
        try:
            begin = end = seconds(file, element, "depart", depart, negative=True)
        except ScenarioError:
            skipped.add(f"depart {depart!r} is not a time", element)
            return None
        if begin < 0:  # SUMO refuses such a vehicle; here it is counted among the skipped
            skipped.add(f"depart {depart!r} is negative", element)
            return None
        count = 1.0
    nested = [c for c in el if c.tag in ("route", "routeDistribution")]
    routes: Routes = ()
    trip = None
    if nested and nested[0].tag == "route":
        routes = ((defs.edges_of(file, element, nested[0]), 1.0),)
        repeat = nested[0].get("repeat")
    elif nested:
        routes = defs.distribution(file, nested[0])
        repeat = None
    elif el.get("route") is not None:
        ref = el.get("route")
        if ref in defs.routes:
            routes = ((defs.routes[ref], 1.0),)
        elif ref in defs.route_distributions:
            routes = defs.route_distributions[ref]
        else:
            raise ScenarioError(file, f"{element}: unknown route {ref!r}", field="route")
        repeat = None
    elif el.get("from") is not None and el.get("to") is not None:
        trip, repeat = (el.get("from"), el.get("to")), None
        if el.get("via"):
            notes.append(f"{file}: {element} and the like: 'via' is not kept (routes run from 'from' to 'to')")
    elif any(el.get(a) for a in ("fromJunction", "toJunction", "fromTaz", "toTaz", "fromXY", "toXY", "fromLonLat")):
        skipped.add("trip given by junctions, TAZs or coordinates only, not by edges", element, count)
        return None
    else:
        raise ScenarioError(file, f"{element}: no route, route id or from/to edges", field="route")
    if repeat not in (None, "0"):
        skipped.add("repeated route (a loop the env cannot reroute on)", element, count)
        return None
    return DemandItem(str(file), element, begin, end, count, routes, trip, vtype)


def read_route_files(paths: Iterable[str | Path]) -> RouteFiles:
    roots = [(Path(p), parse_xml(Path(p))) for p in paths]
    defs, skipped, notes, items = _Definitions(), Skipped(), [], []
    for path, root in roots:  # definitions first: SUMO reads types and routes before vehicles use them
        for el, _ in _elements(root):
            if el.tag in DEFINITIONS:
                defs.add(path, el)
    for path, root in roots:
        for el, defaults in _elements(root):
            if el.tag in VEHICLES:
                item = _item(path, el, defaults, defs, skipped, notes)
                if item is not None and item.count > 0:
                    items.append(item)
            elif el.tag not in DEFINITIONS:
                skipped.add(f"<{el.tag}> is not vehicle demand", _label(el), 0.0)
    return RouteFiles(items, defs.vtypes, defs.vtype_distributions, skipped, sorted(set(notes)))
