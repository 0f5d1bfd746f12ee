"""Signal phase design (Table B.1's three intersection types) and transitions, as pure functions.

A phase is a SUMO state string over the junction's controlled links: ``G`` protected green, ``g``
permissive green (yields to foes), ``r`` red, ``y`` yellow.

Rules, by the number of approaches (incoming roads):

* 3 approaches: *main road* (the two approaches closest to opposite) with through/right ``G`` and
  left ``g``, then *side road* with all its movements ``G``;
* 4 approaches: for each opposite pair, through/right ``G``, then protected left ``G``;
* otherwise (2, 5 or more): one phase per approach, all its movements ``G``.

For 4 approaches the pairs are the pairing with the widest angles (opposite roads at a cross).
:func:`protect` then enforces, against SUMO's foe matrix, that no two ``G`` links conflict.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

GREEN = "Gg"


@dataclass(frozen=True)
class Movement:
    """One controlled link: the approach it comes from, that approach's bearing, its turn."""

    approach: str
    bearing: float  # degrees, from the junction towards the approach's upstream node
    turn: str  # 'l', 's' or 'r'


def _angle_gap(a: float, b: float) -> float:
    d = abs(a - b) % 360.0
    return min(d, 360.0 - d)


def design_phases(movements: Sequence[Movement]) -> list[tuple[str, str]]:
    """(name, state) of each phase for the junction whose links are ``movements``, in link order."""
    bearings = {m.approach: m.bearing for m in movements}
    approaches = sorted(bearings, key=lambda a: (bearings[a], a))

    def state(green: dict[int, str]) -> str:
        return "".join(green.get(i, "r") for i in range(len(movements)))

    def links(approach_set, turns) -> list[int]:
        return [i for i, m in enumerate(movements) if m.approach in approach_set and m.turn in turns]

    phases: list[tuple[str, str]] = []
    if len(approaches) == 3:
        main = max(itertools.combinations(approaches, 2), key=lambda p: _angle_gap(bearings[p[0]], bearings[p[1]]))
        side = [a for a in approaches if a not in main]
        green = {i: "G" for i in links(main, "sr")} | {i: "g" for i in links(main, "l")}
        phases.append((f"main {'+'.join(main)}", state(green)))
        phases.append((f"side {side[0]}", state({i: "G" for i in links(side, "lsr")})))
    elif len(approaches) == 4:
        a = approaches
        pairings = (((a[0], a[2]), (a[1], a[3])), ((a[0], a[1]), (a[2], a[3])), ((a[0], a[3]), (a[1], a[2])))
        best = max(pairings, key=lambda ps: (sum(_angle_gap(bearings[x], bearings[y]) for x, y in ps), -pairings.index(ps)))
        for pair in best:
            for label, turns in (("through", "sr"), ("left", "l")):
                green = links(pair, turns)
                if green:
                    phases.append((f"{label} {'+'.join(pair)}", state({i: "G" for i in green})))
    else:
        for a in approaches:
            phases.append((f"approach {a}", state({i: "G" for i in links((a,), "lsr")})))
    return phases


TURN_RANK = {"s": 0, "r": 1, "l": 2}


def protect(phases: list[tuple[str, str]], movements: Sequence[Movement], foes: dict[int, set[int]]) -> list[tuple[str, str]]:
    """Demote protected greens that SUMO's foe matrix says conflict to permissive ``g``.

    At skewed junctions the rule above may make two foes both ``G``; the lesser of each such pair
    (left before right before through, then the later link) yields instead.
    """
    out = []
    for name, state in phases:
        chars = list(state)
        order = sorted((i for i, c in enumerate(chars) if c == "G"), key=lambda i: (TURN_RANK[movements[i].turn], i))
        kept: list[int] = []
        for i in order:
            if any(j in foes.get(i, ()) or i in foes.get(j, ()) for j in kept):
                chars[i] = "g"
            else:
                kept.append(i)
        out.append((name, "".join(chars)))
    return out


def transition_state(old: str, new: str) -> str:
    """The state shown while switching ``old`` -> ``new``: losing green is yellow, gaining green
    stays red, green in both keeps its old (conflict-free) state."""
    out = []
    for o, n in zip(old, new, strict=True):
        if o in GREEN:
            out.append(o if n in GREEN else "y")
        else:
            out.append("r")
    return "".join(out)


def fixed_time_program(phases: Sequence[tuple[str, float]], yellow_s: float) -> list[tuple[float, str]]:
    """(duration, state) cycle of a fixed-time plan: each (state, green_s) then its transition."""
    program = []
    for k, (state, green_s) in enumerate(phases):
        program.append((float(green_s), state))
        if yellow_s > 0 and len(phases) > 1:
            program.append((float(yellow_s), transition_state(state, phases[(k + 1) % len(phases)][0])))
    return program
