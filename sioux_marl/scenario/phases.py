"""Signal phase design (Table B.1's intersection types, read by movement from the authors' network)
and transitions, as pure functions.

A phase is a SUMO state string over the junction's controlled links: ``G`` protected green, ``g``
permissive green (yields to foes), ``r`` red, ``y`` yellow. A junction's *legs* are its neighbour
nodes, each at a bearing (degrees, from the junction towards the neighbour); an *approach* is a leg
traffic comes in from. Bearings grow counter-clockwise, so for a vehicle coming in from leg ``a``
the next leg counter-clockwise from ``a`` lies to its right.

Pairs (:func:`pair_approaches`): 3 approaches: the *main road* is the pair closest to opposite and
the third is the *side road*; 4: the approaches opposite each other in circular order (a skewed
cross keeps its pairs); 5 or more: the pairing with the widest angles, the rest unpaired.

Turns by movement (:func:`paired_turn`): from a paired approach, legs between it and its partner
(counter-clockwise) are right turns, the partner is through, the rest are left turns. Unpaired
approaches take their turns from geometry (the builder's angle rule).

Phases of ``design="overlap"`` (the default; the authors' programs):

* 3 approaches: (1) main road through and right ``G``, left ``g``; (2) side road, all ``G``, plus
  the main road's right turn into the side road (green in both phases);
* 4 approaches, per pair: (1) through and right; (2) its left turns plus every approach's right
  turn (so a right turn is green in 3 of the 4 phases);
* 5 or more, per pair: through and right, then its left turns; then per unpaired approach: all its
  movements plus the right turn into it from the approach next to it clockwise (junction 10: n17,
  with n15's right turn towards n17);
* 1 or 2 approaches: one phase per approach, all its movements ``G``.

``design="exclusive"`` (sioux_marl_v0) gives each movement green in one phase only: 3 approaches
main road then side road, 4 through-and-right then left per pair, otherwise one phase per approach.
:func:`protect` then enforces, against SUMO's foe matrix, that no two ``G`` links conflict.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

GREEN = "Gg"
DESIGNS = ("overlap", "exclusive")


@dataclass(frozen=True)
class Movement:
    """One controlled link: its approach, the approach's bearing, its turn, the bearing of its exit leg."""

    approach: str
    bearing: float  # degrees, from the junction towards the approach's upstream node
    turn: str  # 'l', 's' or 'r'
    exit_bearing: float  # degrees, from the junction towards the exit's downstream node


def _angle_gap(a: float, b: float) -> float:
    d = abs(a - b) % 360.0
    return min(d, 360.0 - d)


def _matchings(items: tuple[str, ...], size: int):
    """Every set of ``size`` disjoint pairs of ``items``, in a fixed order."""
    if size == 0:
        yield ()
        return
    for k, first in enumerate(items):
        for j in range(k + 1, len(items)):
            rest = items[k + 1 : j] + items[j + 1 :]
            for tail in _matchings(rest, size - 1):
                yield ((first, items[j]), *tail)
        if len(items) - k - 1 < 2 * size - 1:
            return


def pair_approaches(bearings: Mapping[str, float]) -> tuple[tuple[tuple[str, str], ...], tuple[str, ...]]:
    """(pairs, unpaired approaches) of a junction whose approaches lie at ``bearings``."""
    order = tuple(sorted(bearings, key=lambda a: (bearings[a], a)))
    n = len(order)
    if n == 3:
        main = max(itertools.combinations(order, 2), key=lambda p: _angle_gap(bearings[p[0]], bearings[p[1]]))
        return (main,), tuple(a for a in order if a not in main)
    if n == 4:
        return ((order[0], order[2]), (order[1], order[3])), ()
    if n < 3:
        return (), order
    best = max(_matchings(order, n // 2), key=lambda m: sum(_angle_gap(bearings[x], bearings[y]) for x, y in m))
    paired = {a for p in best for a in p}
    return best, tuple(a for a in order if a not in paired)


def paired_turn(legs: Mapping[str, float], approach: str, partner: str, exit_leg: str) -> str:
    """Turn from ``approach`` to ``exit_leg`` when ``approach`` is paired with ``partner``."""
    if exit_leg == partner:
        return "s"
    start = legs[approach]

    def ccw(leg: str) -> float:
        return (legs[leg] - start) % 360.0

    return "r" if ccw(exit_leg) < ccw(partner) else "l"


def design_phases(movements: Sequence[Movement], design: str = "overlap") -> list[tuple[str, str]]:
    """(name, state) of each phase for the junction whose links are ``movements``, in link order."""
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {DESIGNS}, got {design!r}")
    bearings = {m.approach: m.bearing for m in movements}
    pairs, alone = pair_approaches(bearings)
    order = sorted(bearings, key=lambda a: (bearings[a], a))

    def state(green: Mapping[int, str]) -> str:
        return "".join(green.get(i, "r") for i in range(len(movements)))

    def links(approach_set, turns) -> list[int]:
        return [i for i, m in enumerate(movements) if m.approach in approach_set and m.turn in turns]

    def into(side: str) -> list[int]:
        """The right turn into ``side`` from the approach next to it clockwise."""
        before = order[order.index(side) - 1]
        return [i for i in links((before,), "r") if movements[i].exit_bearing == bearings[side]]

    overlap = design == "overlap"
    phases: list[tuple[str, str]] = []
    if len(order) == 3:
        (main,), (side,) = pairs, alone
        phases.append((f"main {'+'.join(main)}", state({i: "G" for i in links(main, "sr")} | {i: "g" for i in links(main, "l")})))
        extra = into(side) if overlap else []
        phases.append((f"side {side}", state({i: "G" for i in links((side,), "lsr") + extra})))
    elif len(order) == 4 or (overlap and pairs):
        rights = links(order, "r") if len(order) == 4 and overlap else []
        for pair in pairs:
            for label, turns, extra in (("through", "sr", []), ("left", "l", rights)):
                green = links(pair, turns)
                if green:
                    phases.append((f"{label} {'+'.join(pair)}", state({i: "G" for i in green + extra})))
        for side in alone:
            phases.append((f"approach {side}", state({i: "G" for i in links((side,), "lsr") + into(side)})))
    else:
        for a in order:
            phases.append((f"approach {a}", state({i: "G" for i in links((a,), "lsr")})))
    return phases


TURN_RANK = {"s": 0, "r": 1, "l": 2}


def protect(phases: list[tuple[str, str]], movements: Sequence[Movement], foes: dict[int, set[int]]) -> list[tuple[str, str]]:
    """Demote protected greens that SUMO's foe matrix says conflict to permissive ``g``.

    At skewed junctions, and where right turns overlap other movements, the rules above may make
    two foes both ``G``; the lesser of each such pair (left before right before through, then the
    later link) yields instead.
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
