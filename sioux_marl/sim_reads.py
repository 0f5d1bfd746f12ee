"""The network reads of :class:`~sioux_marl.sim.Simulation`: what observations and rewards read
from a running simulation (lane and edge counts, halting, waiting, speeds, signal states, travel
times). A mixin over the simulation's started ``api`` (libsumo or a TraCI connection) and its bound
hot calls; it imports neither: :mod:`sioux_marl.sim` starts the simulator and owns both.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


class NetworkReads:
    """Read-only queries of the running simulation; ``self.api`` and ``self._hot`` are the
    :class:`~sioux_marl.sim.Simulation`'s."""

    # Plain getters rather than subscriptions: with libsumo a direct call costs less than the
    # dict-of-dicts that getAllSubscriptionResults builds every second.
    def lane_halting(self, lanes: Sequence[str]) -> np.ndarray:
        return np.fromiter(map(self._hot.halting, lanes), float, len(lanes))

    def lane_counts(self, lanes: Sequence[str]) -> np.ndarray:
        return np.fromiter(map(self._hot.lane_count, lanes), float, len(lanes))

    def lane_counts_near_end(self, lanes: Sequence[str], lengths: np.ndarray, range_m: float) -> np.ndarray:
        """Vehicles within ``range_m`` of each lane's end (scanning from the front, so only those)."""
        ids, pos = self.api.lane.getLastStepVehicleIDs, self.api.vehicle.getLanePosition
        out = np.zeros(len(lanes))
        for i, lane in enumerate(lanes):
            start = lengths[i] - range_m
            for v in reversed(ids(lane)):  # SUMO lists a lane's vehicles back to front
                if pos(v) < start:
                    break
                out[i] += 1
        return out

    def edge_counts(self, edges: Sequence[str]) -> np.ndarray:
        return np.fromiter(map(self._hot.edge_count, edges), float, len(edges))

    def edge_halting(self, edges: Sequence[str]) -> np.ndarray:
        get = self.api.edge.getLastStepHaltingNumber
        return np.fromiter((get(e) for e in edges), float, len(edges))

    def edge_vehicles(self, edge: str) -> tuple[str, ...]:
        return self._hot.edge_vehicles(edge)

    def lane_accumulated_waiting(self, lanes: Sequence[str]) -> np.ndarray:
        """Per lane: the accumulated waiting time (SUMO's, over its waiting-time memory) of the
        vehicles on it now, summed (what sumo-rl's diff-waiting-time reward reads)."""
        ids, acc = self._hot.lane_vehicles, self.api.vehicle.getAccumulatedWaitingTime
        return np.fromiter((sum(acc(v) for v in ids(lane)) for lane in lanes), float, len(lanes))

    def lane_speed_ratios(self, lanes: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """Per lane: the sum over its vehicles of speed / allowed speed, and how many there are."""
        ids, speed, allowed = self._hot.lane_vehicles, self.api.vehicle.getSpeed, self.api.vehicle.getAllowedSpeed
        sums, counts = np.zeros(len(lanes)), np.zeros(len(lanes))
        for i, lane in enumerate(lanes):
            vehicles = ids(lane)
            counts[i] = len(vehicles)
            sums[i] = sum(speed(v) / max(allowed(v), 1e-9) for v in vehicles)
        return sums, counts

    def lead_waiting_times(self, lanes: Sequence[str], halting: np.ndarray) -> np.ndarray:
        """Waiting time (since it stopped) of each lane's front vehicle; 0 where nothing halts."""
        out = np.zeros(len(lanes))
        ids, wait = self._hot.lane_vehicles, self._hot.waiting_time
        for i in np.flatnonzero(halting):
            vehicles = ids(lanes[i])
            if vehicles:
                out[i] = wait(vehicles[-1])  # SUMO lists a lane's vehicles back to front
        return out

    def signal_states(self, junctions: Sequence[str]) -> dict[str, str]:
        get = self.api.trafficlight.getRedYellowGreenState
        return {j: get(j) for j in junctions}

    def edge_travel_times(self, edges: Sequence[str]) -> np.ndarray:
        """SUMO's current travel-time estimate of each edge (length / mean speed now)."""
        return np.fromiter(map(self.api.edge.getTraveltime, edges), float, len(edges))
