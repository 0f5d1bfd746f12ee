"""Episode metrics of Table 2 (and Fig. 12's completion rate), accumulated second by second.

* arrived, departed (veh); completion rate = arrived / departed;
* average delay (s): SUMO's time loss of arrived vehicles, averaged over them;
* average speed (m/s): over running vehicles and seconds (sum of speeds / vehicle-seconds);
* average queue (veh): halting vehicles per signal approach lane per second;
* teleports: vehicles SUMO teleported out of a jam.
"""

from __future__ import annotations

from dataclasses import dataclass

METRIC_KEYS = ("departed", "arrived", "completion_rate", "average_delay_s", "average_speed_m_s", "average_queue_veh", "teleports", "running", "sim_time_s")


@dataclass
class EpisodeMetrics:
    departed: int = 0
    arrived: int = 0
    vehicle_seconds: int = 0
    halting_sum: float = 0.0
    lane_seconds: int = 0
    teleports: int = 0
    running: int = 0
    sim_time_s: float = 0.0

    def add(self, *, departed: int, arrived: int, vehicle_seconds: int, teleports: int, halting_total: float,
            lane_seconds: int, running: int, sim_time: float) -> None:
        """Counters of one stretch of simulated seconds (the env adds a control step at a time)."""
        self.departed += departed
        self.arrived += arrived
        self.vehicle_seconds += vehicle_seconds
        self.teleports += teleports
        self.halting_sum += halting_total
        self.lane_seconds += lane_seconds
        self.running = running
        self.sim_time_s = sim_time

    def summary(self, time_loss_mean: float, arrived_distance: float, running_distance: float) -> dict[str, float]:
        """Stable numeric keys (METRIC_KEYS); 0.0 where nothing was measured yet.

        ``time_loss_mean`` is SUMO's mean time loss of arrived trips; speed is distance driven by all
        vehicles (arrived trips' route lengths plus running vehicles' distance so far) over
        vehicle-seconds, which equals the mean of speeds over running vehicles and seconds.
        """
        return {
            "departed": float(self.departed),
            "arrived": float(self.arrived),
            "completion_rate": self.arrived / self.departed if self.departed else 0.0,
            "average_delay_s": float(time_loss_mean) if self.arrived else 0.0,
            "average_speed_m_s": (arrived_distance + running_distance) / self.vehicle_seconds if self.vehicle_seconds else 0.0,
            "average_queue_veh": self.halting_sum / self.lane_seconds if self.lane_seconds else 0.0,
            "teleports": float(self.teleports),
            "running": float(self.running),
            "sim_time_s": float(self.sim_time_s),
        }


def summarise(metrics: EpisodeMetrics, sim) -> dict[str, float]:
    """:meth:`EpisodeMetrics.summary` with the trip averages read from a running simulation."""
    trips = sim.trip_stats()
    return metrics.summary(trips.time_loss_mean, trips.count * trips.route_length_mean, sim.running_distance())
