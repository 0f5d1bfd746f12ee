import numpy as np
import pytest

from sioux_marl.envs.metrics import METRIC_KEYS, EpisodeMetrics
from sioux_marl.sim_records import Demand

# Four vehicles at t = 20 s: (scheduled departure, departure or None, time loss so far, arrived)
#   A: 0.0, departed 1.0, arrived with time loss 12.5  -> delay 1.0 + 12.5 = 13.5
#   B: 2.5, departed 3.0, running, time loss 4.0       -> 0.5 + 4.0 = 4.5
#   C: 3.0, departed 5.0, running, time loss 1.0       -> 2.0 + 1.0 = 3.0
#   D: 6.0, not inserted yet                           -> 20.0 - 6.0 = 14.0
FOUR = Demand(
    scheduled=4, scheduled_depart_sum=0.0 + 2.5 + 3.0 + 6.0, departure_sum=1.0 + 3.0 + 5.0, running_time_loss=4.0 + 1.0, time=20.0
)
NOTHING = Demand(0, 0.0, 0.0, 0.0, 0.0)


def four_vehicles() -> EpisodeMetrics:
    m = EpisodeMetrics()
    m.add(departed=2, arrived=0, vehicle_seconds=2, teleports=0, halting_total=1.0, lane_seconds=4, running=2, sim_time=10.0)
    m.add(departed=1, arrived=1, vehicle_seconds=2, teleports=1, halting_total=3.0, lane_seconds=4, running=2, sim_time=20.0)
    return m


def test_summary_from_hand_counted_seconds():
    s = four_vehicles().summary(
        time_loss_mean=12.5, arrived_distance=100.0, running_distance=60.0, waiting_time_mean=7.0, demand=FOUR
    )
    assert list(s) == list(METRIC_KEYS)
    assert all(type(v) is float for v in s.values())
    assert s["departed"] == 3 and s["arrived"] == 1 and s["scheduled"] == 4 and s["backlog"] == 1
    assert s["completion_rate"] == pytest.approx(1 / 4)  # of the demand due, the waiting vehicle D included
    assert s["arrived_of_departed"] == pytest.approx(1 / 3)
    assert s["average_delay_s"] == 12.5 and s["average_waiting_s"] == 7.0
    assert s["average_delay_all_s"] == pytest.approx((13.5 + 4.5 + 3.0 + 14.0) / 4)
    assert s["average_speed_m_s"] == pytest.approx(160.0 / 4)  # metres over vehicle-seconds
    assert s["average_queue_veh"] == pytest.approx(4.0 / 8)
    assert s["teleports"] == 1 and s["running"] == 2 and s["sim_time_s"] == 20.0


def test_empty_summary_is_zero_not_nan():
    s = EpisodeMetrics().summary(0.0, 0.0, 0.0, waiting_time_mean=0.0, demand=NOTHING)
    assert list(s) == list(METRIC_KEYS) and all(v == 0.0 for v in s.values())


def test_backlog_alone_counts_its_waiting_time():
    # Gridlock before anything enters: 3 vehicles due at 0, 10 and 30 s, none inserted by 40 s.
    s = EpisodeMetrics().summary(0.0, 0.0, 0.0, waiting_time_mean=0.0, demand=Demand(3, 40.0, 0.0, 0.0, 40.0))
    assert s["backlog"] == 3 and s["completion_rate"] == 0.0 and s["average_delay_s"] == 0.0
    assert s["average_delay_all_s"] == pytest.approx((40 + 30 + 10) / 3)


def test_arrived_trip_means_need_an_arrival():
    s = EpisodeMetrics().summary(5.0, 0.0, 0.0, waiting_time_mean=3.0, demand=NOTHING)
    assert s["average_delay_s"] == 0.0 and s["average_waiting_s"] == 0.0


def test_delay_all_equals_the_per_vehicle_definition():
    """The summary's sums (no list of waiting vehicles) against departDelay + timeLoss per vehicle."""
    rng = np.random.default_rng(0)
    now = 500.0
    scheduled = np.round(rng.uniform(0, 400.0, 200), 2)
    state = rng.choice(["arrived", "running", "waiting"], 200)
    departure = np.where(state == "waiting", np.nan, np.minimum(np.ceil(scheduled + rng.exponential(20, 200)), now))
    time_loss = np.where(state == "waiting", 0.0, rng.uniform(0, 100, 200))
    per_vehicle = np.where(state == "waiting", now - scheduled, departure - scheduled + time_loss)
    arrived, running, departed = (state == "arrived"), (state == "running"), (state != "waiting")
    m = EpisodeMetrics()
    m.add(
        departed=int(departed.sum()),
        arrived=int(arrived.sum()),
        vehicle_seconds=1,
        teleports=0,
        halting_total=0.0,
        lane_seconds=1,
        running=int(running.sum()),
        sim_time=now,
    )
    demand = Demand(200, float(scheduled.sum()), float(departure[departed].sum()), float(time_loss[running].sum()), now)
    s = m.summary(float(time_loss[arrived].mean()), 0.0, 0.0, waiting_time_mean=0.0, demand=demand)
    assert s["average_delay_all_s"] == pytest.approx(per_vehicle.mean(), rel=1e-12)
    assert s["backlog"] == (state == "waiting").sum()
