"""Load a scenario folder into a frozen :class:`~sioux_marl.scenario.model.Scenario` (no SUMO run).

A scenario folder holds ``scenario.json`` and the files it names: the SUMO network (read with
sumolib), ``signals.csv`` (junction, phase, name, state, green_s), the OD table ``od.csv``
(index, origin, destination, peak_flow_veh_h, profile, routes as ``|``-separated node sequences)
and ``profiles.csv`` (profile, p1..pN with N = horizon_s / period_s). Each bad value raises a
:class:`~sioux_marl.errors.ScenarioError` naming file, row and field.
"""

from __future__ import annotations

import json
from pathlib import Path

from sioux_marl.errors import ScenarioError, UnknownScenarioError
from sioux_marl.scenario.model import OD, Edge, Phase, Route, Scenario, Signal, Vehicle, natural_key
from sioux_marl.scenario.sources import read_rows

STATE_CHARS = set("rugGyYoOs")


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
        f"unknown scenario {str(scenario)!r}: not a bundled name {list(available_scenarios())} "
        "nor a folder holding scenario.json"
    )


def _spec(path: Path) -> dict:
    file = path / "scenario.json"
    try:
        spec = json.loads(file.read_text())
    except json.JSONDecodeError as exc:
        raise ScenarioError(file, f"invalid JSON: {exc}") from None
    for key in ("name", "horizon_s", "period_s", "files", "fixed_time"):
        if key not in spec:
            raise ScenarioError(file, "missing key", field=key)
    for key in ("network", "signals", "demand", "profiles"):
        if key not in spec["files"]:
            raise ScenarioError(file, "missing key", field=f"files.{key}")
    h, p = spec["horizon_s"], spec["period_s"]
    if not (isinstance(h, int) and isinstance(p, int) and h > 0 and p > 0 and h % p == 0):
        raise ScenarioError(file, f"horizon_s={h!r} must be a positive multiple of period_s={p!r}", field="horizon_s")
    return spec


def _number(file, row, field, text, kind=float, minimum=0.0):
    try:
        value = kind(text)
    except (TypeError, ValueError):
        raise ScenarioError(file, f"{text!r} is not a number", row=row, field=field) from None
    if value < minimum:
        raise ScenarioError(file, f"{value} is below the minimum {minimum}", row=row, field=field)
    return value


def _signals(file: Path, net) -> tuple[Signal, ...]:
    links, out_links = {}, {}
    for tls in net.getTrafficLights():
        by_index = {idx: (lane.getID(), out.getID()) for lane, out, idx in tls.getConnections()}
        links[tls.getID()] = tuple(by_index[i][0] for i in range(len(by_index)))
        out_links[tls.getID()] = tuple(by_index[i][1] for i in range(len(by_index)))
    phases: dict[str, dict[int, Phase]] = {}
    for i, r in enumerate(read_rows(file, ("junction", "phase", "name", "state", "green_s")), start=1):
        j = r["junction"]
        if j not in links:
            raise ScenarioError(file, f"unknown traffic-light junction {j!r}; the network has {sorted(links, key=natural_key)}", row=i, field="junction")
        k = _number(file, i, "phase", r["phase"], int)
        if k in phases.setdefault(j, {}):
            raise ScenarioError(file, f"duplicate phase {k} of junction {j!r}", row=i, field="phase")
        state = r["state"]
        if len(state) != len(links[j]):
            raise ScenarioError(file, f"state {state!r} has {len(state)} signals but junction {j!r} controls {len(links[j])} links", row=i, field="state")
        if set(state) - STATE_CHARS:
            raise ScenarioError(file, f"state {state!r} has characters outside {''.join(sorted(STATE_CHARS))}", row=i, field="state")
        phases[j][k] = Phase(r["name"], state, _number(file, i, "green_s", r["green_s"], minimum=1.0))
    missing = sorted(set(links) - set(phases), key=natural_key)
    if missing:
        raise ScenarioError(file, f"traffic lights without phases: {missing}", field="junction")
    signals = []
    for j in sorted(phases, key=natural_key):
        if sorted(phases[j]) != list(range(len(phases[j]))):
            raise ScenarioError(file, f"phases of junction {j!r} must be numbered 0..n-1, got {sorted(phases[j])}", field="phase")
        signals.append(Signal(j, tuple(phases[j][k] for k in range(len(phases[j]))), links[j], out_links[j]))
    return tuple(signals)


def _profiles(file: Path, n_periods: int) -> dict[int, tuple[float, ...]]:
    rows = read_rows(file, ("profile",))
    out: dict[int, tuple[float, ...]] = {}
    for i, r in enumerate(rows, start=1):
        k = _number(file, i, "profile", r["profile"], int)
        if k in out:
            raise ScenarioError(file, f"duplicate profile {k}", row=i, field="profile")
        values = [v for key, v in r.items() if key != "profile" and v not in (None, "")]
        if len(values) != n_periods:
            raise ScenarioError(file, f"profile {k} has {len(values)} ratios, expected {n_periods} (horizon_s / period_s)", row=i, field="profile")
        out[k] = tuple(_number(file, i, f"p{n + 1}", v) for n, v in enumerate(values))
    return out


def _ods(file: Path, nodes, edge_between, profiles) -> tuple[OD, ...]:
    cols = ("index", "origin", "destination", "peak_flow_veh_h", "profile", "routes")
    ods: dict[int, OD] = {}
    for i, r in enumerate(read_rows(file, cols), start=1):
        idx = _number(file, i, "index", r["index"], int)
        if idx in ods:
            raise ScenarioError(file, f"duplicate OD index {idx}", row=i, field="index")
        for fld in ("origin", "destination"):
            if r[fld] not in nodes:
                raise ScenarioError(file, f"unknown node {r[fld]!r}", row=i, field=fld)
        profile = _number(file, i, "profile", r["profile"], int)
        if profile not in profiles:
            raise ScenarioError(file, f"unknown profile {profile}; profiles.csv has {sorted(profiles)}", row=i, field="profile")
        routes = []
        for seq in (part.split() for part in r["routes"].split("|") if part.strip()):
            for n in seq:
                if n not in nodes:
                    raise ScenarioError(file, f"unknown node {n!r} in route {' '.join(seq)!r}", row=i, field="routes")
            if seq[0] != r["origin"] or seq[-1] != r["destination"]:
                raise ScenarioError(file, f"route {' '.join(seq)!r} must run from {r['origin']!r} to {r['destination']!r}", row=i, field="routes")
            hops = [edge_between.get(pair) for pair in zip(seq, seq[1:])]
            if None in hops:
                a, b = list(zip(seq, seq[1:]))[hops.index(None)]
                raise ScenarioError(file, f"route {' '.join(seq)!r} is not a path on the network: no edge {a!r} -> {b!r}", row=i, field="routes")
            if len(set(seq)) != len(seq):
                raise ScenarioError(file, f"route {' '.join(seq)!r} visits a node twice", row=i, field="routes")
            routes.append(Route(len(routes), tuple(seq), tuple(hops)))
        if not routes:
            raise ScenarioError(file, f"OD {idx} has no route", row=i, field="routes")
        if len({r_.edges for r_ in routes}) != len(routes):
            raise ScenarioError(file, f"OD {idx} lists the same route twice", row=i, field="routes")
        ods[idx] = OD(idx, r["origin"], r["destination"], _number(file, i, "peak_flow_veh_h", r["peak_flow_veh_h"]), profile, tuple(routes))
    return tuple(ods[k] for k in sorted(ods))


def load_scenario(scenario: str | Path = "sioux_falls") -> Scenario:
    """Load a bundled scenario by name (``sioux_falls``, ``paper_example``) or a scenario folder."""
    import sumolib

    root = resolve(scenario)
    spec = _spec(root)
    files = {k: root / v for k, v in spec["files"].items()}
    if not files["network"].is_file():
        raise ScenarioError(files["network"], "file not found")
    try:
        net = sumolib.net.readNet(str(files["network"]))
    except Exception as exc:  # sumolib raises plain SAX/XML errors
        raise ScenarioError(files["network"], f"not a readable SUMO network: {exc}") from None
    nodes = {n.getID(): n.getCoord()[:2] for n in net.getNodes()}
    edges = {}
    edge_between: dict[tuple[str, str], str] = {}
    for e in net.getEdges():
        pair = (e.getFromNode().getID(), e.getToNode().getID())
        if pair in edge_between:
            raise ScenarioError(files["network"], f"two edges join {pair[0]!r} -> {pair[1]!r}; node paths would be ambiguous")
        edge_between[pair] = e.getID()
        edges[e.getID()] = Edge(e.getID(), *pair, e.getLength(), tuple(lane.getID() for lane in e.getLanes()))
    signals = _signals(files["signals"], net)
    profiles = _profiles(files["profiles"], spec["horizon_s"] // spec["period_s"])
    ods = _ods(files["demand"], nodes, edge_between, profiles)
    return Scenario(
        name=spec["name"],
        root=root,
        description=spec.get("description", ""),
        net_file=files["network"],
        horizon_s=spec["horizon_s"],
        period_s=spec["period_s"],
        fixed_yellow_s=float(spec["fixed_time"].get("yellow_s", 5)),
        vehicle=Vehicle(**spec.get("vehicle", {})),
        nodes=nodes,
        edges={k: edges[k] for k in sorted(edges)},
        signals=signals,
        ods=ods,
        profiles=profiles,
        edge_between=edge_between,
    )
