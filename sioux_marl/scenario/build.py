"""Generate a scenario's SUMO network and tables from its source CSVs (runs ``netconvert``).

Usage::

    python -m sioux_marl.scenario.build assets/sioux_falls      # rewrite the shipped files
    python -m sioux_marl.scenario.build assets/sioux_falls --out /tmp/x   # write elsewhere

``scenario.json``'s ``source`` block names the source dialect (see :mod:`.sources`), the road
attributes and optionally ``phase_design`` (:data:`~.phases.DESIGNS`; default ``overlap``, the
authors' programs). Written: ``network.net.xml`` (with the fixed-time plan as its default program),
``signals.csv`` (phase sets and plan) and ``od.csv`` (routes as node sequences).

Lane use (as the authors' network file has it, ``overlap``): the right lane carries through and right turns, the left lane left
turns; at a signalized three-leg junction the main road's left lane carries through and left (the
right lane through and right) and the side road turns right from both lanes, left from the left
one. A lane left without a movement takes the other lane's, so that no lane is a dead end; the
``exclusive`` design (sioux_marl_v0) keeps the first rule everywhere and takes every turn from
geometry. Edge lengths are the node-to-node distances (SUMO would otherwise subtract the junction
areas), so a road is as long as the layout says.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.phases import DESIGNS, Movement, design_phases, fixed_time_program, pair_approaches, paired_turn, protect
from sioux_marl.scenario.sources import DIALECTS, NetworkSource
from sioux_marl.sumo_bin import find_binary

STRAIGHT_DEG = 35.0
NODE_TYPES = {"signal": "traffic_light", "priority": "priority", "external": "dead_end"}


def turn_of(src: NetworkSource, in_from: str, via: str, out_to: str) -> str:
    """'l', 's' or 'r' for driving in_from -> via -> out_to (y axis north, left = counter-clockwise)."""
    a, b, c = src.node(in_from), src.node(via), src.node(out_to)
    ux, uy, vx, vy = b.x - a.x, b.y - a.y, c.x - b.x, c.y - b.y
    theta = math.degrees(math.atan2(ux * vy - uy * vx, ux * vx + uy * vy))
    if abs(theta) <= STRAIGHT_DEG:
        return "s"
    return "l" if theta > 0 else "r"


def bearing_of(src: NetworkSource, junction: str, leg: str) -> float:
    """Degrees from ``junction`` towards its neighbour ``leg`` (counter-clockwise, east = 0)."""
    j, n = src.node(junction), src.node(leg)
    return round(math.degrees(math.atan2(n.y - j.y, n.x - j.x)) % 360.0, 6)


def lane_connections(src: NetworkSource, design: str = "overlap") -> list[tuple[str, str, int, str]]:
    """(from edge, to edge, lane, turn) of every connection, lanes per that lane use."""
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {DESIGNS}, got {design!r}")
    out = []
    roles: dict[str, tuple[dict[str, float], dict[str, str], tuple[str, ...], bool]] = {}
    for inc in src.links:  # in link order, so that netconvert sees the connections as it always has
        node = src.node(inc.dst)
        if node.control == "external":
            continue
        if node.id not in roles:
            approaches = [e.src for e in src.links if e.dst == node.id]
            legs = {
                leg: bearing_of(src, node.id, leg)
                for e in src.links
                for leg in (e.src, e.dst)
                if node.id in (e.src, e.dst) and leg != node.id
            }
            pairs, alone = pair_approaches({a: legs[a] for a in approaches})
            partner = {a: b for pair in pairs for a, b in (pair, pair[::-1])}
            roles[node.id] = (legs, partner, alone, design == "overlap" and node.control == "signal" and len(approaches) == 3)
        legs, partner, alone, three_leg = roles[node.id]
        moves = []
        for o in src.links:
            if o.src != node.id or o.dst == inc.src:
                continue
            if design == "overlap" and inc.src in partner:
                turn = paired_turn(legs, inc.src, partner[inc.src], o.dst)
            else:
                turn = turn_of(src, inc.src, node.id, o.dst)
            moves.append((o, turn))
        if three_leg and inc.src in alone:  # the side road
            lane0 = [m for m in moves if m[1] == "r"]
            lane1 = [m for m in moves if m[1] in "rl"]
        elif three_leg:  # the main road
            lane0 = [m for m in moves if m[1] in "sr"]
            lane1 = [m for m in moves if m[1] in "sl"]
        else:
            lane0 = [m for m in moves if m[1] in "sr"]
            lane1 = [m for m in moves if m[1] == "l"]
            if not lane1:
                lane1 = [m for m in moves if m[1] == "s"] or lane0
        if not lane0:
            lane0 = lane1
        if not lane1:
            lane1 = lane0
        for lane, group in ((0, lane0), (1, lane1)):
            out += [(inc.id, o.id, lane, turn) for o, turn in group]
    return out


def _write_plain(src: NetworkSource, road: dict, tmp: Path, conns) -> None:
    nodes = "".join(f'  <node id={quoteattr(n.id)} x="{n.x}" y="{n.y}" type="{NODE_TYPES[n.control]}"/>\n' for n in src.nodes)
    edges = "".join(
        f'  <edge id={quoteattr(e.id)} from={quoteattr(e.src)} to={quoteattr(e.dst)} numLanes="{road["lanes"]}"'
        f' speed="{road["speed_m_s"]}" length="{src.length(e):.2f}"/>\n'
        for e in src.links
    )
    cons = "".join(
        f'  <connection from={quoteattr(f)} to={quoteattr(t)} fromLane="{lane}" toLane="{lane}"/>\n' for f, t, lane, _ in conns
    )
    (tmp / "net.nod.xml").write_text(f"<nodes>\n{nodes}</nodes>\n")
    (tmp / "net.edg.xml").write_text(f"<edges>\n{edges}</edges>\n")
    (tmp / "net.con.xml").write_text(f"<connections>\n{cons}</connections>\n")


def _netconvert(*args: str) -> None:
    cmd = [
        find_binary("netconvert"),
        *args,
        "--no-warnings",
        "--offset.disable-normalization",
        "true",
        "--no-turnarounds",
        "true",
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise ScenarioError("netconvert", f"failed ({proc.returncode}): {proc.stderr.strip()[-2000:]}")


def junction_movements(net, src: NetworkSource, turns: dict[tuple[str, str], str]) -> dict[str, list[Movement]]:
    """Per traffic light, its controlled links (in SUMO link-index order) as Movements."""
    out = {}
    for tls in net.getTrafficLights():
        by_index = {}
        for in_lane, out_lane, index in tls.getConnections():
            e_in = in_lane.getEdge()
            j = e_in.getToNode().getCoord()
            up = e_in.getFromNode().getCoord()
            down = out_lane.getEdge().getToNode().getCoord()
            bearing, exit_bearing = (round(math.degrees(math.atan2(p[1] - j[1], p[0] - j[0])) % 360.0, 6) for p in (up, down))
            turn = turns[(e_in.getID(), out_lane.getEdge().getID())]
            by_index[index] = Movement(e_in.getID(), bearing, turn, exit_bearing)
        out[tls.getID()] = [by_index[i] for i in range(len(by_index))]
    return out


def foe_matrix(net_file: Path) -> dict[str, dict[int, set[int]]]:
    """Per traffic-light junction, link index -> the link indices SUMO marks as its foes."""
    import xml.etree.ElementTree as ET

    out = {}
    for j in ET.parse(net_file).getroot().iter("junction"):
        if j.get("type") != "traffic_light":
            continue
        reqs = j.findall("request")
        n = len(reqs)
        out[j.get("id")] = {int(r.get("index")): {k for k in range(n) if r.get("foes")[n - 1 - k] == "1"} for r in reqs}
    return out


def _tll(phases: dict[str, list[tuple[str, str]]], green_s: float, yellow_s: float) -> str:
    body = []
    for tl, plist in sorted(phases.items()):
        names = {state: name for name, state in plist}
        body.append(f'  <tlLogic id={quoteattr(tl)} type="static" programID="0" offset="0">')
        for duration, state in fixed_time_program([(state, green_s) for _, state in plist], yellow_s):
            label = f" name={quoteattr(names[state])}" if state in names else ""
            body.append(f'    <phase duration="{duration:g}" state="{state}"{label}/>')
        body.append("  </tlLogic>")
    return "<tlLogics>\n" + "\n".join(body) + "\n</tlLogics>\n"


def _strip_header(text: str) -> str:
    """Drop netconvert's leading comment (date and temporary paths) so builds are reproducible."""
    start = text.find("<!-- generated on")
    if start < 0:
        return text
    end = text.index("-->", start) + 3
    return text[:start] + text[end:].lstrip("\n")


def build(scenario_dir: Path, out_dir: Path | None = None, phase_design: str | None = None) -> Path:
    """Regenerate the scenario's SUMO network, signals.csv and od.csv; returns the output folder.

    Written elsewhere (``out_dir``), the folder is a whole scenario: its ``scenario.json`` (with the
    design used and its sources' path) and profiles come along. ``phase_design`` overrides the one
    ``scenario.json`` names.
    """
    import sumolib

    scenario_dir = Path(scenario_dir).resolve()
    out_dir = Path(out_dir or scenario_dir).resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    spec = json.loads((scenario_dir / "scenario.json").read_text())
    source = spec["source"]
    src = DIALECTS[source["dialect"]](scenario_dir / source["dir"])
    design = phase_design or source.get("phase_design", "overlap")
    if out_dir != scenario_dir:
        source["dir"] = os.path.relpath(scenario_dir / source["dir"], out_dir)
        source["phase_design"] = design
        (out_dir / "scenario.json").write_text(json.dumps(spec, indent=2) + "\n")
        shutil.copyfile(scenario_dir / spec["files"]["profiles"], out_dir / spec["files"]["profiles"])
    elif phase_design is not None:
        raise ScenarioError(
            scenario_dir / "scenario.json",
            f"phase_design {phase_design!r} differs from the file's; write it elsewhere (out_dir)",
            field="source.phase_design",
        )
    if design not in DESIGNS:
        raise ScenarioError(
            scenario_dir / "scenario.json", f"must be one of {DESIGNS}, got {design!r}", field="source.phase_design"
        )
    conns = lane_connections(src, design)
    turns = {(f, t): turn for f, t, _, turn in conns}
    plan = spec["fixed_time"]
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        _write_plain(src, source["road"], tmp, conns)
        _netconvert(
            "-n",
            str(tmp / "net.nod.xml"),
            "-e",
            str(tmp / "net.edg.xml"),
            "-x",
            str(tmp / "net.con.xml"),
            "--tls.default-type",
            "static",
            "-o",
            str(tmp / "pass1.net.xml"),
        )
        net = sumolib.net.readNet(str(tmp / "pass1.net.xml"))
        foes = foe_matrix(tmp / "pass1.net.xml")
        phases = {tl: protect(design_phases(ms, design), ms, foes[tl]) for tl, ms in junction_movements(net, src, turns).items()}
        (tmp / "plan.tll.xml").write_text(_tll(phases, plan["green_s"], plan["yellow_s"]))
        _netconvert("-s", str(tmp / "pass1.net.xml"), "-i", str(tmp / "plan.tll.xml"), "-o", str(tmp / "network.net.xml"))
        (out_dir / spec["files"]["network"]).write_text(_strip_header((tmp / "network.net.xml").read_text()))
    with (out_dir / spec["files"]["signals"]).open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["junction", "phase", "name", "state", "green_s"])
        for tl, plist in sorted(phases.items(), key=lambda kv: _natural(kv[0])):
            for k, (name, state) in enumerate(plist):
                w.writerow([tl, k, name, state, f"{plan['green_s']:g}"])
    with (out_dir / spec["files"]["demand"]).open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["index", "origin", "destination", "peak_flow_veh_h", "profile", "routes"])
        for od in src.ods:
            w.writerow(
                [od.index, od.origin, od.destination, f"{od.peak_flow:g}", od.profile, "|".join(" ".join(r) for r in od.routes)]
            )
    return out_dir


def _natural(s: str):
    return (0, int(s), "") if s.isdigit() else (1, 0, s)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario_dir", type=Path)
    p.add_argument("--out", type=Path, default=None, help="output folder (default: the scenario folder)")
    p.add_argument("--phase-design", choices=DESIGNS, default=None, help="phase design instead of scenario.json's (needs --out)")
    a = p.parse_args(argv)
    print(build(a.scenario_dir, a.out, a.phase_design))


if __name__ == "__main__":
    main()
