"""Episode metrics of Table 2 (and Fig. 12's completion rate), accumulated second by second.

A vehicle is *due* (``scheduled``) once its scheduled departure time is <= the simulation time:
SUMO's own rule for an undeparted trip in tripinfo output. A due vehicle has departed (entered
the network) or is still waiting to be inserted; SUMO cannot insert a vehicle whose departure lane
is full, so a gridlocked network holds demand back here instead of on its roads.

* scheduled, departed, arrived (veh); ``backlog`` = scheduled - departed (SUMO's insertion
  backlog, plus vehicles due within the last second that SUMO tries at its next step);
  ``running`` = departed and not arrived, at the end;
* ``completion_rate`` = arrived / scheduled (relative to the demand due so far, so holding
  vehicles out of the network does not raise it); ``arrived_of_departed`` = arrived / departed
  (what ``completion_rate`` was before env v1);
* ``average_delay_s`` (s): SUMO's time loss (tripinfo ``timeLoss``) of arrived trips, averaged
  over them (blind to vehicles still driving or never inserted);
* ``average_waiting_s`` (s): SUMO's waiting time (tripinfo ``waitingTime``: seconds spent at
  speed <= 0.1 m/s) of arrived trips, averaged over them: what the paper's authors logged (no
  time loss), so the metric to hold against the paper's "delay";
* ``average_delay_all_s`` (s): time lost since the scheduled departure, averaged over every due
  vehicle: departDelay + timeLoss so far, i.e. an arrived trip counts its tripinfo departDelay +
  timeLoss, a running vehicle its departDelay + SUMO's time loss so far, a vehicle not yet
  inserted the time since its scheduled departure. Equal to the mean of departDelay + timeLoss
  over tripinfo output written with ``--tripinfo-output.write-unfinished`` and
  ``--tripinfo-output.write-undeparted`` at the same time (to SUMO's 0.01 s rounding), and, unlike
  ``average_delay_s``, not lowered by a gridlock that keeps trips from finishing or starting;
* average speed (m/s): over running vehicles and seconds (sum of speeds / vehicle-seconds);
* average queue (veh): halting vehicles per signal approach lane per second;
* teleports: vehicles SUMO teleported out of a jam; ``sim_time_s``: seconds simulated in the episode.
"""

from __future__ import annotations

from dataclasses import dataclass

from sioux_marl.sim_records import Demand

# The keys of the first release keep their places; later ones are appended.
METRIC_KEYS = (
    "departed",
    "arrived",
    "completion_rate",
    "average_delay_s",
    "average_speed_m_s",
    "average_queue_veh",
    "teleports",
    "running",
    "sim_time_s",
    "scheduled",
    "backlog",
    "arrived_of_departed",
    "average_waiting_s",
    "average_delay_all_s",
)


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

    def add(
        self,
        *,
        departed: int,
        arrived: int,
        vehicle_seconds: int,
        teleports: int,
        halting_total: float,
        lane_seconds: int,
        running: int,
        sim_time: float,
    ) -> None:
        """Counters of one stretch of simulated seconds (the env adds a control step at a time)."""
        self.departed += departed
        self.arrived += arrived
        self.vehicle_seconds += vehicle_seconds
        self.teleports += teleports
        self.halting_sum += halting_total
        self.lane_seconds += lane_seconds
        self.running = running
        self.sim_time_s = sim_time

    def summary(
        self, time_loss_mean: float, arrived_distance: float, running_distance: float, *, waiting_time_mean: float, demand: Demand
    ) -> dict[str, float]:
        """Stable numeric keys (METRIC_KEYS); 0.0 where nothing was measured yet.

        ``time_loss_mean`` and ``waiting_time_mean`` are SUMO's means over arrived trips; speed is
        distance driven by all vehicles (arrived trips' route lengths plus running vehicles'
        distance so far) over vehicle-seconds, which equals the mean of speeds over running
        vehicles and seconds. ``demand`` holds the sums over due vehicles (:class:`~sioux_marl.sim_records.Demand`).

        The all-trips delay sums departDelay + timeLoss over due vehicles without listing the
        backlog: departed ones lose (departure - scheduled departure) + their time loss, waiting ones
        (now - scheduled departure), so the total is sum(departures) + backlog * now
        - sum(scheduled departures of all due vehicles) + time loss of arrived and running ones.
        """
        backlog = demand.scheduled - self.departed
        delay_all = (
            demand.departure_sum
            - demand.scheduled_depart_sum
            + backlog * demand.time
            + self.arrived * time_loss_mean
            + demand.running_time_loss
        )
        return {
            "departed": float(self.departed),
            "arrived": float(self.arrived),
            "completion_rate": self.arrived / demand.scheduled if demand.scheduled else 0.0,
            "average_delay_s": float(time_loss_mean) if self.arrived else 0.0,
            "average_speed_m_s": (arrived_distance + running_distance) / self.vehicle_seconds if self.vehicle_seconds else 0.0,
            "average_queue_veh": self.halting_sum / self.lane_seconds if self.lane_seconds else 0.0,
            "teleports": float(self.teleports),
            "running": float(self.running),
            "sim_time_s": float(self.sim_time_s),
            "scheduled": float(demand.scheduled),
            "backlog": float(backlog),
            "arrived_of_departed": self.arrived / self.departed if self.departed else 0.0,
            "average_waiting_s": float(waiting_time_mean) if self.arrived else 0.0,
            "average_delay_all_s": delay_all / demand.scheduled if demand.scheduled else 0.0,
        }


def summarise(metrics: EpisodeMetrics, sim) -> dict[str, float]:
    """:meth:`EpisodeMetrics.summary` with the trip averages read from a running simulation."""
    trips = sim.trip_stats()
    return metrics.summary(
        trips.time_loss_mean,
        trips.count * trips.route_length_mean,
        sim.running_distance(),
        waiting_time_mean=trips.waiting_time_mean,
        demand=sim.demand(),
    )
