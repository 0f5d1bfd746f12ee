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
    time_loss_sum: float = 0.0
    speed_sum: float = 0.0
    vehicle_seconds: int = 0
    halting_sum: float = 0.0
    lane_seconds: int = 0
    teleports: int = 0
    running: int = 0
    sim_time_s: float = 0.0

    def add_second(self, stats, halting_total: float, n_lanes: int, sim_time: float) -> None:
        self.departed += stats.departed
        self.arrived += stats.arrived
        self.time_loss_sum += stats.arrived_time_loss
        self.speed_sum += stats.speed_sum
        self.vehicle_seconds += stats.running
        self.halting_sum += halting_total
        self.lane_seconds += n_lanes
        self.teleports += stats.teleports
        self.running = stats.running
        self.sim_time_s = sim_time

    def summary(self) -> dict[str, float]:
        """Stable numeric keys (METRIC_KEYS); 0.0 where nothing was measured yet."""
        return {
            "departed": float(self.departed),
            "arrived": float(self.arrived),
            "completion_rate": self.arrived / self.departed if self.departed else 0.0,
            "average_delay_s": self.time_loss_sum / self.arrived if self.arrived else 0.0,
            "average_speed_m_s": self.speed_sum / self.vehicle_seconds if self.vehicle_seconds else 0.0,
            "average_queue_veh": self.halting_sum / self.lane_seconds if self.lane_seconds else 0.0,
            "teleports": float(self.teleports),
            "running": float(self.running),
            "sim_time_s": float(self.sim_time_s),
        }
