import numpy as np

from sioux_marl import load_scenario
from sioux_marl.envs.signals import LaneWatch, SignalBank


def bank(transition_s=5, control_step_s=5):
    sig = load_scenario("paper_example").signals[:1]  # junction 1: phases ggrrGGG / rrGGGrr
    return sig, SignalBank(sig, control_step_s, transition_s)


def test_keeping_the_phase_sets_nothing_new():
    _, b = bank()
    assert b.reset() == [("1", "ggrrGGG")]
    assert b.plan([0]) == [[], [], [], [], []]


def test_change_shows_transition_for_the_whole_default_step_then_green_next_step():
    _, b = bank()
    b.reset()
    assert b.plan([1]) == [[("1", "yyrrGyy")], [], [], [], []]
    assert b.plan([1]) == [[("1", "rrGGGrr")], [], [], [], []]


def test_short_transition_then_green_within_the_step():
    _, b = bank(transition_s=2)
    b.reset()
    assert b.plan([1]) == [[("1", "yyrrGyy")], [], [("1", "rrGGGrr")], [], []]


def test_switching_again_during_a_transition_starts_from_the_shown_state():
    _, b = bank()
    b.reset()
    b.plan([1])  # shows yyrrGyy, the rest of phase 1 not yet green
    assert b.plan([0]) == [[("1", "rrrrGrr")], [], [], [], []]  # only the link green in both stays green: no flash
    assert b.plan([0]) == [[("1", "ggrrGGG")], [], [], [], []]


def test_zero_transition_switches_at_once():
    _, b = bank(transition_s=0)
    b.reset()
    assert b.plan([1]) == [[("1", "rrGGGrr")], [], [], [], []]


def test_lane_watch_slices_and_sums_per_signal():
    sigs = load_scenario("paper_example").signals
    w = LaneWatch(sigs)
    values = np.arange(len(w.lanes), dtype=float)
    per = w.per_signal(values)
    for s, total in zip(sigs, per):
        assert total == values[w.slices[s.agent_id]].sum()
