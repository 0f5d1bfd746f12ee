"""Networks made on the spot with SUMO's own tools, for benchmarks of the importer: a grid, a random
network, a spider web, a grid whose lights are joined over several junctions (``--tls.join``), and
a corridor with parallel edges; demand from ``randomTrips.py`` (trips routed by SUMO as they
depart), one hour, a fixed seed.

    python -m benchmarks.generated_nets OUT_DIR   # writes OUT_DIR/<name>/{<name>.net.xml, <name>.trips.xml}
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

from sioux_marl.sumo_bin import find_binary

# name: netgenerate arguments (every junction a traffic light), and randomTrips' period (s per trip)
NETGENERATE = {
    "gen_grid": (["--grid", "--grid.number", "3", "--grid.length", "200", "--grid.attach-length", "150"], 3.0),
    "gen_random": (["--rand", "--rand.iterations", "60", "--seed", "7", "--rand.min-distance", "120"], 2.0),
    "gen_spider": (["--spider", "--spider.arm-number", "5", "--spider.circle-number", "3", "--spider.space-radius", "150"], 2.5),
    "gen_joined": (
        [
            "--grid",
            "--grid.x-number",
            "4",
            "--grid.y-number",
            "3",
            "--grid.x-length",
            "18",
            "--grid.y-length",
            "150",
            "--grid.attach-length",
            "120",
            "--tls.join",
        ],
        3.0,
    ),  # fmt: skip
}
# A corridor O-B-C-D whose middle link has two parallel edges, with side streets at B and C.
PARALLEL_NODES = """<nodes>
  <node id="O" x="-300" y="0"/><node id="B" x="0" y="0" type="traffic_light"/>
  <node id="C" x="400" y="0" type="traffic_light"/><node id="D" x="700" y="0"/>
  <node id="N" x="0" y="300"/><node id="S" x="0" y="-300"/><node id="N2" x="400" y="300"/><node id="S2" x="400" y="-300"/>
</nodes>"""
PARALLEL_EDGES = """<edges>
  <edge id="OB" from="O" to="B" numLanes="2" speed="13.9"/><edge id="BO" from="B" to="O" numLanes="2" speed="13.9"/>
  <edge id="BC" from="B" to="C" numLanes="1" speed="13.9"/>
  <edge id="BC_alt" from="B" to="C" numLanes="1" speed="13.9" shape="0,0 200,120 400,0"/>
  <edge id="CB" from="C" to="B" numLanes="2" speed="13.9"/>
  <edge id="CD" from="C" to="D" numLanes="2" speed="13.9"/><edge id="DC" from="D" to="C" numLanes="2" speed="13.9"/>
  <edge id="NB" from="N" to="B" speed="13.9"/><edge id="BN" from="B" to="N" speed="13.9"/>
  <edge id="SB" from="S" to="B" speed="13.9"/><edge id="BS" from="B" to="S" speed="13.9"/>
  <edge id="N2C" from="N2" to="C" speed="13.9"/><edge id="CN2" from="C" to="N2" speed="13.9"/>
  <edge id="S2C" from="S2" to="C" speed="13.9"/><edge id="CS2" from="C" to="S2" speed="13.9"/>
</edges>"""
NAMES = (*NETGENERATE, "gen_parallel")
TRIP_SEED = 42


def _tools() -> Path:
    return Path(find_binary("sumo")).resolve().parents[1] / "tools"


def _net(name: str, folder: Path) -> Path:
    net = folder / f"{name}.net.xml"
    if name == "gen_parallel":
        (folder / "p.nod.xml").write_text(PARALLEL_NODES)
        (folder / "p.edg.xml").write_text(PARALLEL_EDGES)
        cmd = [find_binary("netconvert"), "-n", str(folder / "p.nod.xml"), "-e", str(folder / "p.edg.xml"), "-o", str(net)]
    else:
        args, _ = NETGENERATE[name]
        cmd = [find_binary("netgenerate"), *args, "-j", "traffic_light", "--default.lanenumber", "2", "-o", str(net)]
    subprocess.run(cmd, check=True, capture_output=True)
    return net


def generate(name: str, out: Path) -> dict:
    """Write network ``name`` and its trips under ``out/name``; ``import_network`` arguments."""
    folder = out / name
    folder.mkdir(parents=True, exist_ok=True)
    net = _net(name, folder)
    trips = folder / f"{name}.trips.xml"
    period = NETGENERATE[name][1] if name in NETGENERATE else 3.0
    # run in the network's folder: randomTrips also writes a routes.rou.xml where it runs
    subprocess.run(
        [sys.executable, str(_tools() / "randomTrips.py"), "-n", str(net), "-e", "3600", "-p", f"{period:g}",
         "--seed", str(TRIP_SEED), "--fringe-factor", "10", "--min-distance", "100", "-o", str(trips)],
        check=True, capture_output=True, cwd=folder,
    )  # fmt: skip
    return {"net": net, "routes": [trips], "sumocfg": None}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", type=Path)
    a = p.parse_args()
    for name in NAMES:
        print(name, generate(name, a.out))


if __name__ == "__main__":
    main()
