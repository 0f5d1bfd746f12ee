"""What :class:`~sioux_marl.sim.Simulation` reports: plain records, no SUMO import, so that the
parts that read them (metrics, tests) need not import the simulator wrapper."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np


class Stretch(NamedTuple):
    """Counters of a run of simulated seconds."""

    departed: int
    arrived_ids: list[str]
    vehicle_seconds: int  # running vehicles summed over the seconds
    teleports: int
    running: int  # at the end
    halting_seconds: np.ndarray  # per watched lane: vehicle-seconds halting over the stretch
    halting: np.ndarray  # per watched lane: halting vehicles after its last second
    departed_ids: list[str]  # in departure order
    departed_routes: list[tuple[str, ...]]  # each one's route as it departed (only if asked for)


@dataclass(frozen=True)
class TripStats:
    """SUMO's own averages over completed trips (the numbers tripinfo output would give)."""

    count: int
    time_loss_mean: float
    route_length_mean: float
    waiting_time_mean: float = 0.0


class Demand(NamedTuple):
    """Sums over the vehicles due by ``time`` (scheduled departure <= ``time``), from which
    :meth:`sioux_marl.envs.metrics.EpisodeMetrics.summary` derives the backlog and the delay of all trips."""

    scheduled: int  # due by now: departed, or waiting to be inserted
    scheduled_depart_sum: float  # their scheduled departure times, summed (s)
    departure_sum: float  # actual departure times of the departed vehicles, summed (s)
    running_time_loss: float  # SUMO's time loss so far of the departed, not arrived vehicles, summed (s)
    time: float
