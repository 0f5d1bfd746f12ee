"""The inputs a SUMO configuration (``.sumocfg``) names: network, route files and time window."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.route_files import parse_xml, seconds


@dataclass(frozen=True)
class SumoConfig:
    file: Path
    net: Path
    routes: tuple[Path, ...]
    additional: tuple[Path, ...]  # not read by the importer: listed in its report
    begin: float | None
    end: float | None


def _values(root, *names: str) -> str | None:
    for name in names:
        el = root.find(f".//{name}")
        if el is not None and el.get("value") is not None:
            return el.get("value")
    return None


def read_sumocfg(path: str | Path) -> SumoConfig:
    file = Path(path)
    root = parse_xml(file)

    def paths(*names: str) -> tuple[Path, ...]:
        value = _values(root, *names) or ""
        return tuple(file.parent / p.strip() for p in value.replace(" ", ",").split(",") if p.strip())

    net = paths("net-file", "n")
    if len(net) != 1:
        raise ScenarioError(file, "needs exactly one <net-file value=...>", field="net-file")
    routes = paths("route-files", "r")
    if not routes:
        raise ScenarioError(file, "names no <route-files value=...>: the importer needs demand", field="route-files")
    begin, end = (_values(root, key, short) for key, short in (("begin", "b"), ("end", "e")))
    return SumoConfig(
        file,
        net[0],
        routes,
        paths("additional-files", "a"),
        None if begin is None else seconds(file, "<time>", "begin", begin),
        None if end is None else seconds(file, "<time>", "end", end),
    )
