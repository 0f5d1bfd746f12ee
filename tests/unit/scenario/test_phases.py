from sioux_marl.scenario.phases import Movement, design_phases, fixed_time_program, protect, transition_state


def cross():
    # approaches from E (0 deg), N (90), W (180), S (270); per approach: right, straight, left
    out = []
    for name, bearing in (("E", 0.0), ("N", 90.0), ("W", 180.0), ("S", 270.0)):
        out += [Movement(name, bearing, t) for t in "rsl"]
    return out


def test_four_leg_cross_gets_through_and_left_phases_per_opposite_pair():
    phases = design_phases(cross())
    assert [n for n, _ in phases] == ["through E+W", "left E+W", "through N+S", "left N+S"]
    assert [s for _, s in phases] == ["GGrrrrGGrrrr", "rrGrrrrrGrrr", "rrrGGrrrrGGr", "rrrrrGrrrrrG"]


def test_three_leg_main_road_left_is_permissive():
    ms = [Movement("E", 0, "s"), Movement("E", 0, "l"), Movement("W", 180, "s"), Movement("W", 180, "r"),
          Movement("S", 270, "l"), Movement("S", 270, "r")]
    assert design_phases(ms) == [("main E+W", "GgGGrr"), ("side S", "rrrrGG")]


def test_five_legs_one_phase_per_approach():
    ms = [Movement(str(b), b, "s") for b in (0.0, 70.0, 140.0, 210.0, 280.0)]
    phases = design_phases(ms)
    assert len(phases) == 5 and all(s.count("G") == 1 for _, s in phases)


def test_protect_demotes_the_lesser_of_two_foes():
    ms = [Movement("A", 0, "s"), Movement("B", 90, "l")]
    assert protect([("p", "GG")], ms, {0: {1}, 1: {0}}) == [("p", "Gg")]
    assert protect([("p", "GG")], ms, {}) == [("p", "GG")]


def test_transition_yellow_for_losing_red_for_gaining():
    assert transition_state("GGrr", "rGGr") == "yGrr"
    assert transition_state("gr", "Gr") == "gr"


def test_fixed_time_program_cycles_green_then_transition():
    assert fixed_time_program([("Gr", 30), ("rG", 20)], 5) == [(30.0, "Gr"), (5.0, "yr"), (20.0, "rG"), (5.0, "ry")]
