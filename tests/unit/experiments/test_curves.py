"""Figs. 8-10 from runs' progress.csv (no SUMO): the mean over seeds per episode with the band from
the least to the greatest seed, as far as every seed went; a single seed has no band."""

import csv

import pytest

from sioux_marl.experiments.curves import curves, mean_over_seeds


def progress(path, arrived):
    path.mkdir(parents=True)
    with (path / "progress.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["episode", "total_reward", "reward/signal_1", "reward/route_1", "arrived", "average_delay_s"])
        for e, a in enumerate(arrived):
            w.writerow([e, 10.0 * a, -1.0, 2.0, a, 100.0 - a])


def test_the_mean_and_band_over_seeds_by_hand():
    runs = [[{"arrived": 1.0}, {"arrived": 4.0}], [{"arrived": 3.0}, {"arrived": 2.0}, {"arrived": 9.0}]]
    assert mean_over_seeds(runs, ["arrived"]) == [
        {"episode": 1, "seeds": 2, "arrived": 2.0, "arrived_min": 1.0, "arrived_max": 3.0},
        {"episode": 2, "seeds": 2, "arrived": 3.0, "arrived_min": 2.0, "arrived_max": 4.0},
    ]
    assert mean_over_seeds(runs[:1], ["arrived"])[0] == {"episode": 1, "seeds": 1, "arrived": 1.0}


def test_fig10_has_a_band_for_the_mode_with_seeds_and_none_for_one_run(tmp_path):
    pytest.importorskip("matplotlib")
    for name, arrived in (
        ("joint_s0", [10, 20, 30]),
        ("joint_s1", [30, 40, 50]),
        ("joint_s2", [20, 30, 40]),
        ("signal_s0", [5, 6, 7]),
    ):
        progress(tmp_path / "runs" / name, arrived)
    written = curves(tmp_path / "runs", tmp_path / "fig")
    assert {p.name for p in written} == {"fig8_total_reward.png", "fig9_agent_rewards.png", "fig10_modes.png"}
    joint = list(csv.DictReader((tmp_path / "fig" / "fig10_joint.csv").open()))
    assert [(r["arrived"], r["arrived_min"], r["arrived_max"], r["seeds"]) for r in joint][1] == ("30.0", "20.0", "40.0", "3")
    signal = list(csv.DictReader((tmp_path / "fig" / "fig10_signal.csv").open()))
    assert "arrived_min" not in signal[0] and signal[2]["arrived"] == "7.0"
    assert all(p.stat().st_size > 5_000 for p in written)
