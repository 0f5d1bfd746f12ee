"""Source tables a scenario's SUMO files are generated from (read without SUMO).

Two source dialects exist:

* ``sioux_falls``: the shared Sioux Falls CSVs as published (``paper_layout.csv`` with ``n<k>``
  intersections and ``e<k>`` external nodes, ``links.csv`` and ``demand.csv`` with bare node
  numbers). External node ``e<k>`` is joined to intersection ``k`` by a two-way stub road, and a
  route ``1 3 4 5`` starts on stub ``e1 -> 1`` and ends on stub ``5 -> e5``.
* ``canonical``: ``layout.csv`` (node, x_m, y_m, control), ``links.csv`` (from, to; directed, node
  ids as in layout) and ``demand.csv`` whose routes are full node sequences, external ends included.

Both become one :class:`NetworkSource`, so the builder and the loader know a single format.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

from sioux_marl.errors import ScenarioError

CONTROLS = ("signal", "priority", "external")
MAX_COORDINATE_M = 1e7  # 10,000 km from the origin: past it a layout is in the wrong unit
MAX_PEAK_FLOW_VEH_H = 100_000.0  # about 50 saturated lanes between one origin and destination


@dataclass(frozen=True)
class NodeSource:
    id: str
    x: float
    y: float
    control: str


@dataclass(frozen=True)
class LinkSource:
    src: str
    dst: str

    @property
    def id(self) -> str:
        return f"{self.src}_{self.dst}"


@dataclass(frozen=True)
class ODSource:
    index: int
    origin: str
    destination: str
    peak_flow: float
    profile: int
    routes: tuple[tuple[str, ...], ...]
    route_agents: tuple[str, ...]


@dataclass(frozen=True)
class NetworkSource:
    nodes: tuple[NodeSource, ...]
    links: tuple[LinkSource, ...]
    ods: tuple[ODSource, ...]

    def node(self, node_id: str) -> NodeSource:
        return {n.id: n for n in self.nodes}[node_id]

    def length(self, link: LinkSource) -> float:
        a, b = self.node(link.src), self.node(link.dst)
        return math.hypot(b.x - a.x, b.y - a.y)


def read_rows(path: Path, required: tuple[str, ...]) -> list[dict[str, str]]:
    """Rows of a CSV as dicts; ScenarioError if the file or a required column or cell is missing,
    a row has more cells than the header, or the file is not UTF-8 CSV."""
    if not path.is_file():
        raise ScenarioError(path, "file not found")
    try:
        with path.open(newline="", encoding="utf-8") as fh:  # not the locale's: the same file reads alike everywhere
            reader = csv.DictReader(fh)
            missing = [c for c in required if c not in (reader.fieldnames or [])]
            if missing:
                raise ScenarioError(path, f"missing column(s) {missing}; has {reader.fieldnames}")
            rows = list(reader)
    except (UnicodeDecodeError, csv.Error) as exc:
        raise ScenarioError(path, f"not readable as UTF-8 CSV: {exc}") from None
    for i, r in enumerate(rows, start=1):
        if None in r:  # DictReader files surplus cells under the key None
            raise ScenarioError(
                path, f"{len(reader.fieldnames) + len(r[None])} cells, the header has {len(reader.fieldnames)}", row=i
            )
        short = [c for c in required if r[c] is None]
        if short:
            raise ScenarioError(path, f"the row ends before column {short[0]!r}", row=i, field=short[0])
    return rows


def read_number(file, row, field, text, kind=float, minimum=0.0, maximum=math.inf):
    """``kind(text)`` of a table cell, finite and in [minimum, maximum], else a ScenarioError naming
    file, row and field (the one number reader of the scenario files and their sources)."""
    try:
        value = kind(text)
    except (TypeError, ValueError, OverflowError):
        what = "an integer" if kind is int else "a number"
        raise ScenarioError(file, f"{text!r} is not {what}", row=row, field=field) from None
    if kind is float and not math.isfinite(value):
        raise ScenarioError(file, f"{text!r} is not a finite number", row=row, field=field)
    if value < minimum:
        raise ScenarioError(file, f"{value} is below the minimum {minimum}", row=row, field=field)
    if value > maximum:
        raise ScenarioError(file, f"{value} is above the maximum {maximum:g}", row=row, field=field)
    return value


def _layout(path: Path, rename) -> list[NodeSource]:
    nodes = []
    for i, r in enumerate(read_rows(path, ("node", "x_m", "y_m", "control")), start=1):
        if r["control"] not in CONTROLS:
            raise ScenarioError(path, f"control '{r['control']}' not in {CONTROLS}", row=i, field="control")
        nodes.append(
            NodeSource(
                rename(r["node"]),
                *(read_number(path, i, c, r[c], minimum=-MAX_COORDINATE_M, maximum=MAX_COORDINATE_M) for c in ("x_m", "y_m")),
                r["control"],
            )
        )
    return nodes


def _ods(path: Path, route_nodes) -> list[ODSource]:
    cols = ("index", "origin", "destination", "peak_flow_veh_h", "fluctuation_type", "routes", "route_agents")
    ods = []
    for i, r in enumerate(read_rows(path, cols), start=1):
        routes = tuple(route_nodes(part.split()) for part in r["routes"].split("|") if part.strip())
        ods.append(
            ODSource(
                index=read_number(path, i, "index", r["index"], int),
                origin=routes[0][0] if routes else r["origin"],
                destination=routes[0][-1] if routes else r["destination"],
                peak_flow=read_number(path, i, "peak_flow_veh_h", r["peak_flow_veh_h"], maximum=MAX_PEAK_FLOW_VEH_H),
                profile=read_number(path, i, "fluctuation_type", r["fluctuation_type"], int, minimum=-math.inf),
                routes=routes,
                route_agents=tuple(r["route_agents"].split()),
            )
        )
    return ods


def read_sioux_falls(src: Path) -> NetworkSource:
    """The shared Sioux Falls tables, with stubs and external route ends made explicit."""
    nodes = _layout(src / "paper_layout.csv", lambda n: n[1:] if n.startswith("n") else n)
    links = [LinkSource(r["from"], r["to"]) for r in read_rows(src / "links.csv", ("from", "to"))]
    for node in nodes:
        if node.control == "external":
            inner = node.id[1:]
            links += [LinkSource(node.id, inner), LinkSource(inner, node.id)]
    ods = _ods(src / "demand.csv", lambda seq: (f"e{seq[0]}", *seq, f"e{seq[-1]}"))
    return NetworkSource(tuple(nodes), tuple(links), tuple(ods))


def read_canonical(src: Path) -> NetworkSource:
    nodes = _layout(src / "layout.csv", lambda n: n)
    links = [LinkSource(r["from"], r["to"]) for r in read_rows(src / "links.csv", ("from", "to"))]
    ods = _ods(src / "demand.csv", tuple)
    return NetworkSource(tuple(nodes), tuple(links), tuple(ods))


DIALECTS = {"sioux_falls": read_sioux_falls, "canonical": read_canonical}
