"""What a learner hands the env each step, checked: actions and fingerprints. A bad one is an
:class:`~sioux_marl.errors.InvalidActionError` naming the agent and what it allows. Both run every
control step, so the common case is checked in one vectorised pass and only a bad input is
looked at agent by agent."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import NoReturn

import numpy as np

from sioux_marl.errors import InvalidActionError

# Exact types, so bools (a subclass of int) take the checked path and are refused there.
_INTEGER_TYPES = frozenset({int, *(t for t in np.sctypeDict.values() if issubclass(t, np.integer))})


def check_actions(actions, agents: Sequence[str], agent_set: frozenset[str], n_actions: np.ndarray) -> np.ndarray:
    """``actions`` (agent -> action) as an int64 array in ``agents`` order; ``n_actions[i]`` is the
    i-th agent's number of actions."""
    if not isinstance(actions, Mapping):
        raise InvalidActionError(f"actions must be a dict agent -> int, got {type(actions).__name__}")
    if actions.keys() != agent_set:
        unknown = sorted(set(actions) - agent_set, key=str)
        if unknown:
            raise InvalidActionError(f"unknown agent(s) {unknown}; live agents: {list(agents)}")
        missing = [a for a in agents if a not in actions]
        raise InvalidActionError(f"no action for agent(s) {missing}; every live agent must act")
    values = list(map(actions.__getitem__, agents))
    if all(type(v) in _INTEGER_TYPES for v in values):
        try:
            out = np.array(values, dtype=np.int64)
        except OverflowError:  # beyond int64 (2**70, a large uint64): the loop below names the agent
            pass
        else:
            if np.all((out >= 0) & (out < n_actions[: len(out)])):
                return out
    out = np.empty(len(agents), dtype=np.int64)
    for i, (a, v) in enumerate(zip(agents, values)):
        n = int(n_actions[i])
        if isinstance(v, np.ndarray) and v.shape == ():
            v = v.item()
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
            raise InvalidActionError(f"action of {a!r} must be an integer in [0, {n - 1}], got {v!r} ({type(v).__name__})")
        if not 0 <= v < n:
            raise InvalidActionError(f"action of {a!r} is {v}, outside [0, {n - 1}]")
        out[i] = v
    return out


def _in_range(p: np.ndarray) -> np.ndarray:
    return (p >= 0) & (p <= 1)


def _bad_fingerprint(agent: str, n: int, p) -> NoReturn:
    raise InvalidActionError(f"fingerprint of {agent!r} must be {n} probabilities in [0, 1], got {p!r}")


def check_fingerprints(probabilities: Mapping[str, np.ndarray], n_of: Callable[[str], int]) -> dict[str, np.ndarray]:
    """Each agent's action probabilities as a float64 array of its ``n_of(agent)`` actions, each in
    [0, 1]; ``n_of`` raises for an unknown agent."""
    checked = {}
    for agent, p in probabilities.items():
        n = n_of(agent)
        try:
            checked[agent] = np.asarray(p, dtype=np.float64)
        except (TypeError, ValueError):
            _bad_fingerprint(agent, n, p)
        if checked[agent].shape != (n,):
            _bad_fingerprint(agent, n, p)
    # NaN fails both comparisons, so this also rejects non-finite values.
    if checked and not np.all(_in_range(np.concatenate(list(checked.values())))):
        agent, p = next((a, p) for a, p in checked.items() if not np.all(_in_range(p)))
        _bad_fingerprint(agent, n_of(agent), p)
    return checked
