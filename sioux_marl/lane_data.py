"""Halting vehicle-seconds summed by SUMO: a laneData over the watched lanes' edges, read once per
control step (the env's ``halting_counts="lane_data"``). It holds no SUMO import: it works on the
API object :class:`~sioux_marl.sim.Simulation` started.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from xml.sax.saxutils import quoteattr

import numpy as np

from sioux_marl.errors import SimulationStartError

LANE_DATA_ID = "sioux_marl_halting"
HALTING_SPEED_M_S = 0.1  # SUMO's halting threshold: lane.getLastStepHaltingNumber's and laneData's default


def lane_data_xml(lanes: Sequence[str]) -> str:
    """A SUMO additional file with one laneData over the edges of ``lanes`` that sums, per lane, the
    seconds its vehicles spend halting (``waitingTime``, below :data:`HALTING_SPEED_M_S`) from the
    start, never reset: :meth:`~sioux_marl.sim.Simulation.start` with ``lane_data=lanes`` reads it. SUMO judges a
    second by the vehicle's speed over it and keeps a vehicle that changed lanes while halting on its
    old lane until it moves, where ``getLastStepHaltingNumber`` takes the speed and lane after the
    second: the counts of single lanes differ now and then, their sums over a signal's lanes hardly
    (``benchmarks.halting_reads``)."""
    edges = " ".join(dict.fromkeys(lane.rsplit("_", 1)[0] for lane in lanes))
    return (
        f'<additional>\n    <laneData id="{LANE_DATA_ID}" file={quoteattr(os.devnull)} edges={quoteattr(edges)} '
        f'speedThreshold="{HALTING_SPEED_M_S}" writeAttributes="waitingTime"/>\n</additional>\n'
    )


class LaneData:
    """The watched lanes' halting vehicle-seconds from SUMO's laneData (:func:`lane_data_xml`): its
    running sums read once per stretch, less the last read, plus the vehicles inserted halting on a
    watched lane (counted by the per-second reads in their first second, not yet by the laneData)."""

    def __init__(self, api, hot, lanes: Sequence[str]):
        """``api``: a started libsumo or TraCI connection; ``hot``: its per-vehicle getters
        (``lane_id``, ``speed``); ``lanes``: the watched lanes, which the laneData covers."""
        values = getattr(api.meandata, "getAttributeValues", None)
        if values is None:
            raise SimulationStartError(
                "halting_counts='lane_data' needs SUMO's meandata.getAttributeValues, which this SUMO lacks: "
                "upgrade libsumo/eclipse-sumo, or use halting_counts='per_second'"
            )
        order = {lane: i for i, lane in enumerate(api.meandata.getIDs(LANE_DATA_ID))}
        missing = [lane for lane in lanes if lane not in order]
        if missing:
            raise SimulationStartError(f"SUMO's laneData {LANE_DATA_ID!r} does not cover the watched lanes {missing[:5]}")
        self.lanes = tuple(lanes)
        self._values, self._index = values, np.array([order[lane] for lane in lanes], dtype=int)
        self._where: dict[str, list[int]] = {}
        for i, lane in enumerate(self.lanes):
            self._where.setdefault(lane, []).append(i)
        self._lane_id, self._speed = hot.lane_id, hot.speed
        self._sums = np.asarray(values(LANE_DATA_ID, "waitingTime"), dtype=float)[self._index]
        self._inserted = np.zeros(len(self.lanes))

    def inserted_halting(self, vehicles: Sequence[str]) -> None:
        where, lane_id, speed = self._where, self._lane_id, self._speed
        for v in vehicles:
            at = where.get(lane_id(v))
            if at is not None and speed(v) < HALTING_SPEED_M_S:
                self._inserted[at] += 1

    def take(self) -> np.ndarray:
        """The vehicle-seconds since the last take."""
        sums = np.asarray(self._values(LANE_DATA_ID, "waitingTime"), dtype=float)[self._index]
        out = sums - self._sums + self._inserted
        self._sums, self._inserted = sums, np.zeros(len(self.lanes))
        return out
