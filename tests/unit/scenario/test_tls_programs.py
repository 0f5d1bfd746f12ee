"""Signal agents from a network's traffic-light programs (sumolib only, no SUMO run)."""

import csv

import pytest
import sumolib

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.scenario_json import assets_root
from sioux_marl.scenario.tls_programs import common_transition_s, is_green, plan_from_phases, signal_plans

# Nguyen's program: green, yellow, all-red, twice
NGUYEN = [("", "GGrr", 30), ("", "yyrr", 2), ("", "rrrr", 1), ("", "rrGG", 30), ("", "rryy", 2), ("", "rrrr", 1)]


def test_green_phases_and_the_transitions_between_them():
    plan = plan_from_phases("11", "0", NGUYEN)
    assert plan.phases == (("phase 0", "GGrr", 30.0), ("phase 3", "rrGG", 30.0))
    assert plan.transitions_s == (3.0, 3.0) and plan.notes == ()


def test_transitions_wrap_round_the_cycle_and_keep_green_that_stays():
    # RESCO-style: a yellow phase that keeps some movements green is a transition, not a phase
    phases = [("", "rrrGGg", 38), ("", "rrryyg", 3), ("", "rrrrrG", 6), ("", "rrrrry", 3), ("", "GGgrrr", 37), ("", "yyyrrr", 4)]
    plan = plan_from_phases("j", "0", phases)
    assert [s for _, s, _ in plan.phases] == ["rrrGGg", "rrrrrG", "GGgrrr"]
    assert plan.transitions_s == (3.0, 3.0, 4.0)


def test_unusable_programs_say_why():
    assert plan_from_phases("j", "0", [("", "GGGG", 60)]) == "its program has a single green state: nothing to choose"
    assert plan_from_phases("j", "0", [("", "rrrr", 5), ("", "yyyy", 3)]) == "its program has no green phase"
    repeated = plan_from_phases("j", "0", [("", "Gr", 10), ("", "rG", 10), ("", "Gr", 20), ("", "rG", 0.5)])
    assert len(repeated.phases) == 2 and repeated.phases[1][2] == 10.0
    assert any("repeats" in n for n in repeated.notes)


def test_state_classes():
    assert is_green("GGrr") and is_green("sssgrr") and not is_green("GGyy") and not is_green("rrrr") and not is_green("ssrr")
    assert common_transition_s([plan_from_phases("a", "0", NGUYEN)]) == 3.0 and common_transition_s([]) == 0.0


@pytest.fixture(scope="module")
def paper_net():
    return sumolib.net.readNet(str(assets_root() / "paper_example" / "network.net.xml"), withPrograms=True)


def test_the_bundled_network_gives_back_its_own_phase_sets(paper_net):
    plans, skipped = signal_plans(paper_net, "network.net.xml")
    assert skipped == {}
    rows = list(csv.DictReader((assets_root() / "paper_example" / "signals.csv").open()))
    got = [(p.junction, str(k), name, state, f"{g:g}") for p in plans for k, (name, state, g) in enumerate(p.phases)]
    assert got == [(r["junction"], r["phase"], r["name"], r["state"], r["green_s"]) for r in rows]
    assert common_transition_s(plans) == 5.0  # the builder's yellow_s


def test_excluded_signals_stay_uncontrolled_and_unknown_ones_are_an_error(paper_net):
    plans, skipped = signal_plans(paper_net, "network.net.xml", exclude=["3"])
    assert [p.junction for p in plans] == ["1", "2", "4", "5", "6"] and skipped == {"3": "excluded by the user"}
    with pytest.raises(ScenarioError, match=r"excluded signals \['9'\] are not traffic lights"):
        signal_plans(paper_net, "network.net.xml", exclude=["9"])
