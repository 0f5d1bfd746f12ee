"""Reading a scenario's SUMO network (``sumolib``) with the checks every reader of one needs."""

from __future__ import annotations

from pathlib import Path

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.model import natural_key


def read_network(path: Path, with_programs: bool = False):
    """sumolib's network of ``path`` and the edge between each (from, to) junction pair. A missing or
    unreadable file, a network without edges, or two edges joining the same junctions (a scenario
    names routes by their junctions, so they could not be told apart) is a ScenarioError."""
    import sumolib

    if not path.is_file():
        raise ScenarioError(path, "file not found")
    try:
        net = sumolib.net.readNet(str(path), withPrograms=with_programs)
    except Exception as exc:  # sumolib raises plain SAX/XML errors
        raise ScenarioError(path, f"not a readable SUMO network: {exc}") from None
    if not net.getEdges():
        raise ScenarioError(path, "not a readable SUMO network: it has no edges")
    between: dict[tuple[str, str], str] = {}
    for e in sorted(net.getEdges(), key=lambda e: natural_key(e.getID())):
        pair = (e.getFromNode().getID(), e.getToNode().getID())
        if pair in between:
            raise ScenarioError(
                path,
                f"edges {between[pair]!r} and {e.getID()!r} both join {pair[0]!r} -> {pair[1]!r}; a scenario names routes "
                "by their junctions, so parallel edges cannot be told apart",
            )
        between[pair] = e.getID()
    return net, between
