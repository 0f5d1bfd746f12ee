"""Signal agents' phase machine (§3.2, Eq. 2) and their lane measurements (Eqs. 1, 3).

Choosing the phase already shown keeps it green. Choosing another runs the transition first:
movements losing green show yellow, movements gaining green stay red, for ``transition_s``; the
rest of the control step is the new green (none with the defaults 5 s / 5 s, so the new green
starts with the next control step). A transition always starts from the state on display, so an
interrupted transition never flashes green.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sioux_marl.scenario.model import Scenario, Signal
from sioux_marl.scenario.phases import fixed_time_program, transition_state

SIGNAL_PROGRAMS = ("fixed", "actuated", "network")
# SUMO's actuated control (a baseline): greens extend while detectors see traffic, within these bounds
ACTUATED_MIN_S, ACTUATED_MAX_S = 5.0, 50.0


class SignalBank:
    """All controlled signals: ``plan`` turns one control step's actions into per-second changes."""

    def __init__(self, signals: Sequence[Signal], control_step_s: int, transition_s: int):
        self.signals = tuple(signals)
        self.control_step_s = control_step_s
        self.transition_s = transition_s
        self._greens = [tuple(p.state for p in s.phases) for s in self.signals]
        self.phase = np.zeros(len(self.signals), dtype=np.int64)
        self.green_s = np.zeros(len(self.signals))  # how long each phase has shown green, at a step's end
        self.shown = [g[0] for g in self._greens]

    def reset(self) -> list[tuple[str, str]]:
        """Every signal on its first phase; returns the (junction, state) settings to apply."""
        self.phase[:] = 0
        self.green_s[:] = 0.0
        self.shown = [g[0] for g in self._greens]
        return [(s.junction, st) for s, st in zip(self.signals, self.shown)]

    def plan(self, actions: Sequence[int]) -> list[list[tuple[str, str]]]:
        """For each second of the control step, the (junction, state) settings due at its start."""
        schedule: list[list[tuple[str, str]]] = [[] for _ in range(self.control_step_s)]
        for i, (sig, a) in enumerate(zip(self.signals, actions)):
            green = self._greens[i][a]
            if a == self.phase[i]:
                self.green_s[i] += self.control_step_s
            else:
                self.green_s[i] = self.control_step_s - self.transition_s
            if a == self.phase[i] or self.transition_s == 0:
                if self.shown[i] != green:
                    schedule[0].append((sig.junction, green))
                    self.shown[i] = green
            else:
                between = transition_state(self.shown[i], green)
                schedule[0].append((sig.junction, between))
                self.shown[i] = between
                if self.transition_s < self.control_step_s:
                    schedule[self.transition_s].append((sig.junction, green))
                    self.shown[i] = green
            self.phase[i] = a
        return schedule


class LaneWatch:
    """Approach lanes of the watched signals, flattened once; per-agent slices into the arrays."""

    def __init__(self, signals: Sequence[Signal]):
        self.lanes: tuple[str, ...] = tuple(lane for s in signals for lane in s.approach_lanes)
        bounds = np.cumsum([0, *(len(s.approach_lanes) for s in signals)])
        self.starts = bounds[:-1]
        self.slices = {s.agent_id: slice(int(a), int(b)) for s, a, b in zip(signals, bounds[:-1], bounds[1:])}

    def per_signal(self, values: np.ndarray) -> np.ndarray:
        """Sum over each signal's lanes (every signal has at least one approach lane)."""
        return np.add.reduceat(values, self.starts) if len(values) else np.zeros(0)


def install_programs(sim, scenario: Scenario, kind: str = "fixed") -> None:
    """Put every signal on a SUMO-run program built from signals.csv: the fixed-time plan (green_s per
    phase, then the transition) or SUMO's actuated control over the same phases and transitions;
    ``"network"`` leaves each on the network file's own program, as SUMO alone runs it."""
    if kind == "network":
        return
    for sig in scenario.signals:
        plan = fixed_time_program([(p.state, p.green_s) for p in sig.phases], scenario.fixed_yellow_s)
        if kind == "fixed":
            sim.install_program(sig.junction, "sioux_marl_fixed", [(d, st) for d, st in plan])
        else:
            bounds = [(ACTUATED_MIN_S, ACTUATED_MAX_S) if "y" not in st else (d, d) for d, st in plan]
            sim.install_program(sig.junction, "sioux_marl_actuated", plan, bounds=bounds, actuated=True)
