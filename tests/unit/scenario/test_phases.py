import pytest

from sioux_marl.scenario.phases import (
    Movement,
    design_phases,
    fixed_time_program,
    pair_approaches,
    paired_turn,
    protect,
    transition_state,
)

# Bearings grow counter-clockwise: E 0, N 90, W 180, S 270. From an approach, the next leg
# counter-clockwise lies to the driver's right.
EXITS = {
    "E": {"r": 90.0, "s": 180.0, "l": 270.0},
    "N": {"r": 180.0, "s": 270.0, "l": 0.0},
    "W": {"r": 270.0, "s": 0.0, "l": 90.0},
    "S": {"r": 0.0, "s": 90.0, "l": 180.0},
}
BEARING = {"E": 0.0, "N": 90.0, "W": 180.0, "S": 270.0}


def cross():
    return [Movement(a, BEARING[a], t, EXITS[a][t]) for a in "ENWS" for t in "rsl"]


def test_four_leg_overlap_gives_every_right_turn_green_with_the_lefts():
    phases = design_phases(cross())
    assert [n for n, _ in phases] == ["through E+W", "left E+W", "through N+S", "left N+S"]
    assert [s for _, s in phases] == ["GGrrrrGGrrrr", "GrGGrrGrGGrr", "rrrGGrrrrGGr", "GrrGrGGrrGrG"]


def test_four_leg_exclusive_is_sioux_marl_v0():
    phases = design_phases(cross(), "exclusive")
    assert [s for _, s in phases] == ["GGrrrrGGrrrr", "rrGrrrrrGrrr", "rrrGGrrrrGGr", "rrrrrGrrrrrG"]


def three_leg():
    # main road E-W, side road S: W turns right into S, E turns left into it
    return [
        Movement("E", 0, "s", 180),
        Movement("E", 0, "l", 270),
        Movement("W", 180, "s", 0),
        Movement("W", 180, "r", 270),
        Movement("S", 270, "l", 180),
        Movement("S", 270, "r", 0),
    ]


def test_three_leg_main_left_permissive_and_its_right_turn_green_in_the_side_phase():
    assert design_phases(three_leg()) == [("main E+W", "GgGGrr"), ("side S", "rrrGGG")]
    assert design_phases(three_leg(), "exclusive") == [("main E+W", "GgGGrr"), ("side S", "rrrrGG")]


def test_five_legs_pair_the_opposite_approaches_and_give_the_fifth_its_own_phase():
    # junction 10's geometry: 16 at 0, 9 at 90, 11 at 180, 15 at 270, 17 at 329 degrees
    bearings = {"16": 0.0, "9": 90.0, "11": 180.0, "15": 270.0, "17": 329.0}
    assert pair_approaches(bearings) == ((("16", "11"), ("9", "15")), ("17",))
    legs = bearings
    ms = [
        Movement(a, bearings[a], paired_turn(legs, a, p, x), bearings[x])
        for a, p in (("16", "11"), ("11", "16"), ("9", "15"), ("15", "9"))
        for x in bearings
        if x != a
    ]
    ms += [Movement("17", 329.0, t, bearings[x]) for x, t in (("16", "r"), ("9", "r"), ("11", "s"), ("15", "l"))]
    phases = dict(design_phases(ms))
    green = {name: {(ms[i].approach, ms[i].exit_bearing) for i, c in enumerate(s) if c == "G"} for name, s in phases.items()}
    assert green["approach 17"] == {("17", b) for b in (0.0, 90.0, 180.0, 270.0)} | {("15", 329.0)}
    assert green["left 9+15"] == {("9", 0.0), ("9", 329.0), ("15", 180.0)}
    assert green["through 9+15"] == {("9", 180.0), ("9", 270.0), ("15", 329.0), ("15", 0.0), ("15", 90.0)}
    assert len(design_phases(ms, "exclusive")) == 5


def test_paired_turns_follow_the_circular_order_not_the_angles():
    # a skewed four-leg junction (Sioux Falls 20): every leg in the north-west half
    legs = {"18": 70.0, "19": 90.0, "22": 141.0, "21": 180.0}
    pairs, alone = pair_approaches(legs)
    assert pairs == (("18", "22"), ("19", "21")) and alone == ()
    assert [paired_turn(legs, "18", "22", x) for x in ("19", "22", "21")] == ["r", "s", "l"]
    assert [paired_turn(legs, "21", "19", x) for x in ("18", "19", "22")] == ["r", "s", "l"]


def test_three_leg_main_road_is_the_pair_closest_to_opposite():
    assert pair_approaches({"10": 149.0, "16": 90.0, "19": 270.0}) == ((("16", "19"),), ("10",))
    assert pair_approaches({"a": 0.0, "b": 180.0}) == ((), ("a", "b"))


def test_unknown_design_is_refused():
    with pytest.raises(ValueError, match="overlap"):
        design_phases(cross(), "v0")


def test_protect_demotes_the_lesser_of_two_foes():
    ms = [Movement("A", 0, "s", 180), Movement("B", 90, "l", 0)]
    assert protect([("p", "GG")], ms, {0: {1}, 1: {0}}) == [("p", "Gg")]
    assert protect([("p", "GG")], ms, {}) == [("p", "GG")]


def test_transition_yellow_for_losing_red_for_gaining():
    assert transition_state("GGrr", "rGGr") == "yGrr"
    assert transition_state("gr", "Gr") == "gr"


def test_fixed_time_program_cycles_green_then_transition():
    assert fixed_time_program([("Gr", 30), ("rG", 20)], 5) == [(30.0, "Gr"), (5.0, "yr"), (20.0, "rG"), (5.0, "ry")]
