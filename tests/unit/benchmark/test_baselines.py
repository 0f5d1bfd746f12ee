import numpy as np

from sioux_marl import load_scenario
from sioux_marl.benchmark.baselines import fastest_route, green_matrix, longest_queue_phase, max_pressure_phase


def test_green_matrix_of_paper_example_junction_1():
    g = green_matrix(load_scenario("paper_example").signals[0])  # ggrrGGG / rrGGGrr: O1's right turn in both
    assert g.tolist() == [[1, 1, 0, 0, 1, 1, 1], [0, 0, 1, 1, 1, 0, 0]]


def test_max_pressure_picks_the_highest_pressure_phase():
    # 4 links; phase 0 serves links 0, 1; phase 1 serves links 2, 3
    green = np.array([[1, 1, 0, 0], [0, 0, 1, 1]], dtype=bool)
    inc = np.array([5.0, 1.0, 3.0, 3.0])
    out = np.array([0.0, 2.0, 0.0, 1.0])
    # pressures: phase 0 = (5-0) + (1-2) = 4; phase 1 = 3 + 2 = 5
    assert max_pressure_phase(green, inc, out) == 1
    out[3] = 3.0  # phase 1 pressure 3 < 4
    assert max_pressure_phase(green, inc, out) == 0
    assert max_pressure_phase(green, np.zeros(4), np.zeros(4)) == 0  # ties: lowest index


def test_longest_queue_counts_a_shared_lane_once():
    # links 0 and 1 share lane 0 (through + right); link 2 uses lane 1
    green = np.array([[1, 1, 0], [0, 0, 1]], dtype=bool)
    link_lane = np.array([0, 0, 1])
    assert longest_queue_phase(green, link_lane, np.array([4.0, 6.0])) == 1  # 4 (not 8) vs 6
    assert longest_queue_phase(green, link_lane, np.array([7.0, 6.0])) == 0


def test_fastest_route_sums_remaining_edges():
    times = np.array([10.0, 50.0, 20.0, 25.0])
    assert fastest_route([np.array([0, 1]), np.array([2, 3])], times) == 1  # 60 vs 45
