"""``halting_counts``: SUMO's laneData sums (an import's default) against the per-second reads, on
the same traffic of an imported network (RESCO's grid4x4, whose vehicles enter on approach lanes)."""

import numpy as np
import pytest

import benchmarks.halting_reads
import sioux_marl
from sioux_marl.scenario.identity import env_identity


def halting_record(folder, halting_counts, backend="auto", seconds=900):
    return benchmarks.halting_reads.halting_record(folder, halting_counts, seconds, backend=backend)


def _owners(folder):
    """Per watched lane (the env's order): the index of the signal whose approach it is."""
    return np.array([i for i, s in enumerate(sioux_marl.load_scenario(folder).signals) for _ in s.approach_lanes])


@pytest.fixture(scope="module")
def grid(imported_network):
    return imported_network("grid4x4")[0]


@pytest.fixture(scope="module")
def per_second(grid):
    return halting_record(grid, "per_second")


def test_an_import_sums_halting_in_sumo_unless_told(grid):
    assert sioux_marl.load_scenario(grid).halting_counts == "lane_data"
    env = sioux_marl.parallel_env(grid, mode="signal")
    assert env.config.halting_counts == "lane_data" and "halting_counts" not in env_identity(env)
    env.close()
    told = sioux_marl.parallel_env(grid, mode="signal", halting_counts="per_second")
    assert env_identity(told)["halting_counts"] == "per_second"
    told.close()


@pytest.fixture(scope="module")
def lane_data(grid):
    return halting_record(grid, "lane_data")


def test_lane_data_sums_agree_with_the_per_second_reads(grid, per_second, lane_data):
    seconds, queue, arrived = per_second
    summed, summed_queue, summed_arrived = lane_data
    # halting counts feed observations and rewards only: the traffic is the same
    assert summed_arrived == arrived > 0
    assert np.array_equal(summed_queue, queue)  # the queue at a step's end is read from the lanes either way
    assert seconds.sum() > 10_000
    differs = np.abs(summed - seconds) > 1e-9
    # A laneData keeps a vehicle that changed lanes while halting on its old lane until it moves,
    # and counts a second by the speed over it rather than after it: in this jam of random phases
    # some lane-steps differ (2.4 % over an hour), nearly all between two lanes of one edge, so the
    # sums over lanes (of a signal, of the network) hardly move.
    assert 0 < differs.mean() < 0.05
    assert abs(summed.sum() - seconds.sum()) < 0.001 * seconds.sum()
    per_signal = [np.add.reduceat(x, np.flatnonzero(np.r_[True, np.diff(_owners(grid)) != 0]), axis=1) for x in (summed, seconds)]
    assert np.abs(per_signal[0] - per_signal[1]).sum() < 0.01 * seconds.sum()


def test_lane_data_adds_the_vehicles_inserted_halting(grid, per_second, lane_data, monkeypatch):
    """A vehicle inserted at speed 0 halts in its first second, which the reads count and a laneData
    does not: the correction brings the sums to the reads' total, which without it falls short."""
    from sioux_marl.lane_data import LaneData

    seconds, summed = per_second[0].sum(), lane_data[0].sum()
    added = []
    original = LaneData.inserted_halting

    def left_out(self, vehicles):
        before = self._inserted.sum()
        original(self, vehicles)
        added.append(self._inserted.sum() - before)
        self._inserted[:] = 0

    monkeypatch.setattr(LaneData, "inserted_halting", left_out)
    uncorrected = halting_record(grid, "lane_data")[0].sum()
    assert sum(added) > 0 and summed - uncorrected == sum(added)
    assert abs(seconds - summed) < sum(added) / 3 < abs(seconds - uncorrected)


def test_lane_data_through_traci_gives_the_libsumo_figures(grid):
    libsumo_run = halting_record(grid, "lane_data", seconds=300)
    traci_run = halting_record(grid, "lane_data", backend="traci", seconds=300)
    for a, b in zip(libsumo_run, traci_run):
        assert np.array_equal(a, b)
