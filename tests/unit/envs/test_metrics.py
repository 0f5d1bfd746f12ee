import pytest

from sioux_marl.envs.metrics import METRIC_KEYS, EpisodeMetrics


def test_summary_from_hand_counted_seconds():
    m = EpisodeMetrics()
    m.add(departed=2, arrived=0, vehicle_seconds=2, teleports=0, halting_total=1.0, lane_seconds=4, running=2, sim_time=1.0)
    m.add(departed=1, arrived=1, vehicle_seconds=2, teleports=1, halting_total=3.0, lane_seconds=4, running=2, sim_time=2.0)
    s = m.summary(time_loss_mean=12.5, arrived_distance=100.0, running_distance=60.0)
    assert list(s) == list(METRIC_KEYS)
    assert s["departed"] == 3 and s["arrived"] == 1 and s["completion_rate"] == pytest.approx(1 / 3)
    assert s["average_delay_s"] == 12.5
    assert s["average_speed_m_s"] == pytest.approx(160.0 / 4)  # metres over vehicle-seconds
    assert s["average_queue_veh"] == pytest.approx(4.0 / 8)
    assert s["teleports"] == 1 and s["running"] == 2 and s["sim_time_s"] == 2.0


def test_empty_summary_is_zero_not_nan():
    s = EpisodeMetrics().summary(0.0, 0.0, 0.0)
    assert all(v == 0.0 for v in s.values())
