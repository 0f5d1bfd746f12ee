"""The vehicles due by a time: of the vehicles SUMO has loaded, those whose scheduled departure is
at or before it (SUMO's rule for an undeparted trip in tripinfo output), kept as a running count
and sum. Plain numbers: :class:`~sioux_marl.sim.Simulation` feeds it what SUMO reports.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class Due(NamedTuple):
    count: int  # vehicles due so far
    depart_sum: float  # their scheduled departures, summed (s)


class DueDepartures:
    """Scheduled departures in, the ones due by ``now`` out. Times never go back, so each
    departure is counted once, at the first :meth:`by` whose ``now`` reaches it."""

    def __init__(self) -> None:
        self._new: list[float] = []  # added since the last by()
        self._not_due = np.empty(0)  # sorted
        self._count = 0
        self._sum = 0.0

    def add(self, departure: float) -> None:
        self._new.append(departure)

    def by(self, now: float) -> Due:
        if self._new:
            # Sorting once per read, not per vehicle: SUMO loads vehicles in batches.
            self._not_due = np.sort(np.concatenate((self._not_due, self._new)))
            self._new = []
        k = int(np.searchsorted(self._not_due, now, side="right"))
        if k:
            self._count += k
            self._sum += float(self._not_due[:k].sum())
            self._not_due = self._not_due[k:]
        return Due(self._count, self._sum)
