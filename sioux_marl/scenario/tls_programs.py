"""Signal agents from a SUMO network's own traffic-light programs (:mod:`.importer`).

A program's *green phases* are those that give some link green (``G`` or ``g``) and show no
yellow (``y``, ``Y``, ``u``); the others (yellow, all-red) are its transitions. The green phases,
in program order and each state once, become the junction's phase set with their durations as the
fixed-time plan; the transition between two greens becomes the env's own (losing green yellow,
gaining green red, :func:`~sioux_marl.scenario.phases.transition_state`) lasting as long as the
program's yellow and all-red phases between them did.

A traffic light stays uncontrolled (it keeps its program in SUMO, and no agent acts for it) when
the user excludes it, when its program has fewer than two green states (nothing to choose), when it
is ``off``, or when its states do not cover its links one for one. A traffic light joined over
several junctions (``netconvert --tls.join``) is one agent, keeping the light's own id, that
controls every link of every junction it covers.
"""

from __future__ import annotations

import statistics
from collections.abc import Iterable
from dataclasses import dataclass, replace

from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.model import STATE_CHARS, natural_key
from sioux_marl.scenario.phases import GREEN
from sioux_marl.scenario.scenario_json import MAX_GREEN_S, MAX_YELLOW_S

TRANSITION_CHARS = set("yYu")


@dataclass(frozen=True)
class SignalPlan:
    junction: str
    program: str  # programID the phases came from
    phases: tuple[tuple[str, str, float], ...]  # (name, state, green_s) in program order
    transitions_s: tuple[float, ...]  # yellow + all-red time after each green phase
    notes: tuple[str, ...] = ()


def is_green(state: str) -> bool:
    return any(c in GREEN for c in state) and not any(c in TRANSITION_CHARS for c in state)


def plan_from_phases(junction: str, program: str, phases: Iterable[tuple[str, str, float]]) -> SignalPlan | str:
    """A :class:`SignalPlan` from a program's (name, state, duration) phases, or why there is none."""
    phases = list(phases)
    greens = [k for k, (_, state, _) in enumerate(phases) if is_green(state)]
    if not greens:
        return "its program has no green phase"
    notes, seen, out, transitions = [], set(), [], []
    for n, k in enumerate(greens):
        name, state, duration = phases[k]
        if state in seen:
            notes.append(f"green state {state} repeats in the program; the fixed-time plan shows it once")
            continue
        seen.add(state)
        green_s = min(max(float(duration), 1.0), MAX_GREEN_S)
        if green_s != float(duration):
            notes.append(f"phase {k} lasts {duration:g} s; its fixed-time green is {green_s:g} s")
        following = range(k + 1, greens[n + 1]) if n + 1 < len(greens) else [*range(k + 1, len(phases)), *range(greens[0])]
        transitions.append(float(sum(phases[j][2] for j in following)))
        out.append((name or f"phase {k}", state, green_s))
    if len(out) < 2:
        return "its program has a single green state: nothing to choose"
    return SignalPlan(junction, program, tuple(out), tuple(transitions), tuple(notes))


def _links_problem(tls, state_length: int) -> str | None:
    conns = tls.getConnections()
    indices = sorted({i for _, _, i in conns})
    if indices != list(range(state_length)):
        return f"its program's states have {state_length} signals but its links are numbered {indices[:3]}..{indices[-3:]}"
    return None


def signal_plans(net, net_file, exclude: Iterable[str] = ()) -> tuple[list[SignalPlan], dict[str, str]]:
    """Plans of the network's usable traffic lights (by junction) and, per skipped one, why."""
    lights = {tls.getID(): tls for tls in net.getTrafficLights()}
    exclude = set(exclude)
    unknown = sorted(exclude - set(lights), key=natural_key)
    if unknown:
        raise ScenarioError(
            net_file,
            f"excluded signals {unknown} are not traffic lights of the network; it has {sorted(lights, key=natural_key)}",
        )
    plans, skipped = [], {}
    for tl_id in sorted(lights, key=natural_key):
        tls = lights[tl_id]
        programs = tls.getPrograms()
        if tl_id in exclude:
            skipped[tl_id] = "excluded by the user"
            continue
        if not programs:
            skipped[tl_id] = "the network has no program for it"
            continue
        program_id = "0" if "0" in programs else sorted(programs, key=natural_key)[0]
        program = programs[program_id]
        phases = [(ph.name, ph.state, ph.duration) for ph in program.getPhases()]
        bad = sorted({c for _, state, _ in phases for c in state} - STATE_CHARS)
        if program.getType() == "off":
            why = "its program is 'off'"
        elif bad:
            why = f"its states use {''.join(bad)}, outside {''.join(sorted(STATE_CHARS))}"
        elif len({len(state) for _, state, _ in phases}) != 1:
            why = "its program's states differ in length"
        else:
            why = _links_problem(tls, len(phases[0][1]))
        plan = why or plan_from_phases(tl_id, program_id, phases)
        if isinstance(plan, str):
            skipped[tl_id] = plan
            continue
        if len(programs) > 1:
            plan = replace(plan, notes=(*plan.notes, f"program {program_id!r} of {sorted(programs, key=natural_key)}"))
        plans.append(plan)
    return plans, skipped


def common_transition_s(plans: Iterable[SignalPlan]) -> float:
    """The env's one transition time (scenario.json ``fixed_time.yellow_s``): the median of the
    programs' yellow + all-red times, within the loader's bounds."""
    times = [t for p in plans for t in p.transitions_s]
    return min(max(statistics.median(times), 0.0), MAX_YELLOW_S) if times else 0.0
