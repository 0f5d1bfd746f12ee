"""Reading a scenario's SUMO network (``sumolib``) with the checks every reader of one needs."""

from __future__ import annotations

from pathlib import Path

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.model import natural_key


def read_network(path: Path, with_programs: bool = False):
    """sumolib's network of ``path`` and the edges between each (from, to) junction pair (several
    for parallel edges, in id order). A missing or unreadable file or a network without edges is a
    ScenarioError."""
    import sumolib

    if not path.is_file():
        raise ScenarioError(path, "file not found")
    try:
        net = sumolib.net.readNet(str(path), withPrograms=with_programs)
    except Exception as exc:  # sumolib raises plain SAX/XML errors
        raise ScenarioError(path, f"not a readable SUMO network: {exc}") from None
    if not net.getEdges():
        raise ScenarioError(path, "not a readable SUMO network: it has no edges")
    between: dict[tuple[str, str], tuple[str, ...]] = {}
    for e in sorted(net.getEdges(), key=lambda e: natural_key(e.getID())):
        pair = (e.getFromNode().getID(), e.getToNode().getID())
        between[pair] = (*between.get(pair, ()), e.getID())
    return net, between
