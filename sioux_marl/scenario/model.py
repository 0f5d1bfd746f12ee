"""The scenario data model: frozen, validated at load, ids sorted once (see :mod:`.loader`)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path


def natural_key(s: str) -> tuple:
    """Sort key that puts '4' before '10' and numbers before names."""
    return (0, int(s), "") if s.isdigit() else (1, 0, s)


# An agent's id is its kind's prefix and its name: the scenario mints ids here, and agent_kind
# reads them back, so the kind of any id has this one source.
KIND_PREFIXES = {"signal": "signal_", "route": "route_"}


def signal_agent_id(junction: str) -> str:
    return f"{KIND_PREFIXES['signal']}{junction}"


def route_agent_id(k: int) -> str:
    return f"{KIND_PREFIXES['route']}{k}"


def agent_kind(agent_id: str) -> str:
    """``"signal"`` or ``"route"``: the kind of an agent id of any scenario, its junction id
    holding underscores or not (``signal_cluster_1098574052_1098574061`` is a signal agent)."""
    for kind, prefix in KIND_PREFIXES.items():
        if agent_id.startswith(prefix):
            return kind
    raise ValueError(f"{agent_id!r} is not an agent id: ids start with one of {list(KIND_PREFIXES.values())}")


@dataclass(frozen=True)
class Edge:
    id: str
    src: str
    dst: str
    length: float
    lanes: tuple[str, ...]


# SUMO's signal state letters (a phase's state has one per link of its light)
STATE_CHARS = frozenset("rugGyYoOs")


@dataclass(frozen=True)
class Phase:
    name: str
    state: str
    green_s: float


@dataclass(frozen=True)
class Signal:
    """A traffic-light program and its signal agent: its phase set (Eq. 2) and approach lanes L_i
    (Eq. 1). ``junction`` is the program's id in SUMO, which is the junction's for a light of its
    own; a light joined over several junctions (``netconvert --tls.join``) has its own id and covers
    each of ``nodes``."""

    junction: str
    phases: tuple[Phase, ...]
    link_lanes: tuple[str, ...]  # incoming lane of each controlled link, by SUMO link index
    link_out_lanes: tuple[str, ...] = ()  # outgoing lane of each controlled link (max-pressure)
    nodes: tuple[str, ...] = ()  # the network junctions its links enter; () for the junction of its id

    @property
    def junctions(self) -> tuple[str, ...]:
        """The network junctions this light controls (its id alone, unless it is joined)."""
        return self.nodes or (self.junction,)

    @property
    def agent_id(self) -> str:
        return signal_agent_id(self.junction)

    @cached_property
    def approach_lanes(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys(self.link_lanes))


@dataclass(frozen=True)
class Route:
    index: int  # 0-based within its OD; 0 is the pre-defined route
    nodes: tuple[str, ...]
    edges: tuple[str, ...]


@dataclass(frozen=True)
class OD:
    index: int
    origin: str
    destination: str
    peak_flow: float  # veh/h
    profile: int
    routes: tuple[Route, ...]
    # (SUMO vType id, share) of its vehicles; empty: all of the scenario's ``vehicle`` type
    vehicle_types: tuple[tuple[str, float], ...] = ()

    @property
    def predefined(self) -> Route:
        return self.routes[0]


@dataclass(frozen=True)
class RouteAgent:
    """An RA (§3.3): on the edge entering a fork of one OD's route set."""

    k: int
    od: int
    fork: str
    upstream: str
    fork_position: int  # index, in each of its routes' edges, of the first edge after the fork
    routes: tuple[int, ...]  # actions: route indices (within the OD) still possible here
    downstream: tuple[tuple[str, int], ...]  # (edge, d(RA, edge)), sorted by distance then order
    signals: tuple[tuple[str, int], ...]  # (junction, d(RA, SA)) of signalized nodes from the fork on

    @property
    def agent_id(self) -> str:
        return route_agent_id(self.k)

    def remaining_edges(self, od: OD) -> tuple[tuple[str, ...], ...]:
        """Per action, its route's edges from the upstream edge on: what a rerouted vehicle is given."""
        return tuple(od.routes[r].edges[self.fork_position - 1 :] for r in self.routes)


@dataclass(frozen=True)
class Relevance:
    """Relevant agents (Table 1) with distances; every list sorted by agent order."""

    signal_signal: Mapping[str, tuple[str, ...]]
    signal_route: Mapping[str, tuple[tuple[str, int], ...]]
    route_route: Mapping[str, tuple[str, ...]]
    route_signal: Mapping[str, tuple[tuple[str, int], ...]]


@dataclass(frozen=True)
class Vehicle:
    length_m: float = 5.0
    accel_m_s2: float = 5.0
    decel_m_s2: float = 10.0
    max_speed_m_s: float = 20.0


# How an env counts the approach lanes' halting vehicle-seconds (EnvConfig.halting_counts)
HALTING_COUNTS = ("per_second", "lane_data")


@dataclass(frozen=True)
class Scenario:
    name: str
    root: Path
    description: str
    net_file: Path
    horizon_s: int
    period_s: int
    fixed_yellow_s: float
    vehicle: Vehicle
    nodes: Mapping[str, tuple[float, float]]  # junction id -> (x, y)
    edges: Mapping[str, Edge]
    signals: tuple[Signal, ...]
    ods: tuple[OD, ...]
    profiles: Mapping[int, tuple[float, ...]]
    route_agents: tuple[RouteAgent, ...]  # derived from the route sets (scenario.route_agents)
    relevance: Relevance  # derived from signals, edges and RAs (scenario.relevance)
    content_hash: str  # of the files it was loaded from (scenario.identity)
    edge_between: Mapping[tuple[str, str], str] = field(repr=False)
    # SUMO vType id -> its attributes, as scenario.json's ``vehicle_types`` gives them (imported networks)
    vehicle_types: Mapping[str, Mapping[str, str]] = field(default_factory=dict)
    # traffic lights of the network that no agent controls: they run the network's own program
    uncontrolled_signals: tuple[str, ...] = ()
    # an imported network's own route files, which SUMO replays from source_begin_s (demand_model "source")
    source_routes: tuple[Path, ...] = ()
    source_begin_s: float = 0.0
    # how the env counts approach lanes' halting vehicle-seconds unless told (EnvConfig.halting_counts)
    halting_counts: str = "per_second"

    @property
    def signal_ids(self) -> tuple[str, ...]:
        return tuple(s.agent_id for s in self.signals)

    @property
    def route_ids(self) -> tuple[str, ...]:
        return tuple(r.agent_id for r in self.route_agents)

    @property
    def n_periods(self) -> int:
        return self.horizon_s // self.period_s

    def od(self, index: int) -> OD:
        return {o.index: o for o in self.ods}[index]
