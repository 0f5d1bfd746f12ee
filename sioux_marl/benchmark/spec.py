"""Policy specs: one string names any policy wherever a policy is named (``sioux-marl evaluate
--policy``, ``sioux-marl experiment table2 --policy LABEL=SPEC``, ``experiment compliance`` and
``demand --policy``, :class:`~sioux_marl.experiments.episodes.EpisodeTask`)::

    baseline:<name>          a baseline of BASELINES, e.g. baseline:max_pressure
    maa2c:<run dir>          a trained MAA2C run, e.g. maa2c:runs/joint
    pretrained:<name>        a MAA2C policy shipped with the package, e.g. pretrained:joint
    <module>:<factory>       e.g. my_policies:make or my_pkg.policies:Greedy.create

``<factory>`` is a callable (a function or a class) of ``<module>`` that, called without
arguments, returns a :class:`~sioux_marl.benchmark.policy.Policy`. The module is imported from
``sys.path`` and, failing that, from the current directory (as ``python -m`` would), so a
``my_policies.py`` beside the shell works; ``baseline``, ``maa2c`` and ``pretrained`` are not taken
as modules.

The env a policy runs in: a baseline, a MAA2C run and a pretrained policy fix their own mode and
settings. A factory's policy may declare its own with the optional attributes ``mode`` (one of
MODES) and ``env_config`` (``parallel_env`` settings), as MAA2C's does; a policy that declares no
mode runs in the mode asked for (``--mode``), ``joint`` by default. Asking for another mode than a
policy fixes is an error.

A factory's policy is checked when it first acts in each episode: an action for an agent the env
does not have, no action for one of its agents, or one outside the agent's action space raises
:class:`~sioux_marl.errors.PolicySpecError` naming the agent and the allowed values.

Kinds beyond ``baseline`` come from installed packages, as entry points of the group
``sioux_marl.policies``: ``maa2c`` and ``pretrained`` are this package's own (its
``pyproject.toml``), and a package of yours adds ``<kind>:<rest>`` the same way::

    [project.entry-points."sioux_marl.policies"]
    mine = "my_pkg.specs:KIND"

The object named is a :class:`PolicyKind`: ``grammar`` (what follows the colon, for messages),
``check(rest)`` (the problem with ``rest`` that is known before anything is loaded, or None),
``load(rest, greedy)`` (the Policy; it fixes its env with ``mode`` and ``env_config`` and names
its scenario with ``scenario``) and ``describe(...)`` (how ``sioux-marl evaluate`` titles, labels,
records and files its report). A kind's policies take ``--sampled``; a factory's do not.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import os
import sys
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Protocol

from sioux_marl.benchmark.policy import Policy
from sioux_marl.benchmark.registry import BASELINES
from sioux_marl.envs.config import MODES
from sioux_marl.errors import PolicySpecError, SiouxMarlError

DEFAULT_MODE = "joint"
ENTRY_POINTS = "sioux_marl.policies"


@dataclass(frozen=True)
class Described:
    """What ``sioux-marl evaluate`` writes for a kind's policy: the report's title, its row label,
    what it records about the policy, and the file it goes to unless ``--out`` says otherwise."""

    title: str
    label: str
    about: dict
    out: Path


class PolicyKind(Protocol):
    grammar: str

    def check(self, rest: str) -> str | None:
        """What is wrong with ``rest``, known before anything is loaded; None when nothing is."""

    def load(self, rest: str, greedy: bool) -> Policy:
        """The policy ``<kind>:<rest>`` names, acting greedily (argmax) or sampling."""

    def describe(self, policy: Policy, rest: str, spec: str, mode: str, scenario: str) -> Described:
        """The report of ``policy``, evaluated in ``mode`` on ``scenario``."""


@cache
def _installed() -> dict[str, importlib.metadata.EntryPoint]:
    found = importlib.metadata.entry_points(group=ENTRY_POINTS)
    # "baseline" is built in and "factory" is parse's tag for module:factory: neither can be taken
    return {ep.name: ep for ep in sorted(found, key=lambda ep: ep.name) if ep.name not in ("baseline", "factory")}


def installed_kinds() -> tuple[str, ...]:
    """The spec kinds installed packages add (entry points ``sioux_marl.policies``), by name."""
    return tuple(sorted(_installed()))


def policy_kind(name: str, spec: str | None = None) -> PolicyKind:
    """The installed kind ``name``; PolicySpecError (for ``spec``, default ``<name>:``) where none is
    installed or its entry point is broken."""
    spec = f"{name}:" if spec is None else spec
    if name not in _installed():
        raise PolicySpecError(spec, f"no installed policy kind {name!r}; installed: {list(installed_kinds())}")
    entry = _installed()[name]
    try:
        kind = entry.load()
    except Exception as exc:  # an entry point runs another package's import
        raise PolicySpecError(spec, f"its entry point {entry.value!r} fails to load: {type(exc).__name__}: {exc}") from exc
    lacks = [m for m in ("grammar", "check", "load", "describe") if not hasattr(kind, m)]
    if lacks:
        raise PolicySpecError(spec, f"its entry point {entry.value!r} is no PolicyKind: it lacks {lacks}")
    return kind


def _grammar() -> str:
    kinds = ["'baseline:<name>'"]
    for name in installed_kinds():
        try:
            kinds.append(f"'{name}:{policy_kind(name).grammar}'")
        except PolicySpecError:
            kinds.append(f"'{name}:...'")
    hint = "" if installed_kinds() else " (no installed kinds: sioux_marl runs from a tree without its metadata; pip install it)"
    return ", ".join(kinds) + " or '<module>:<factory>'" + hint


@dataclass(frozen=True)
class ResolvedPolicy:
    """A spec's policy and the env it runs in: ``parallel_env(scenario, mode=mode, **settings)``."""

    policy: Policy
    mode: str
    settings: dict = field(default_factory=dict)


def parse(spec: str) -> tuple[str, str]:
    """``(kind, rest)``: kind ``baseline``, an installed kind (``maa2c``, ``pretrained``, ...) or
    ``factory`` (rest then ``module:attr``)."""
    head, sep, rest = str(spec).partition(":")
    if not sep or not head or not rest:
        raise PolicySpecError(spec, f"expected {_grammar()}")
    if head == "baseline":
        if rest not in BASELINES:
            raise PolicySpecError(spec, f"unknown baseline {rest!r}; allowed: {sorted(BASELINES)}")
        return head, rest
    if head in installed_kinds():
        problem = policy_kind(head, spec).check(rest)
        if problem is not None:
            raise PolicySpecError(spec, problem)
        return head, rest
    if not all(part.isidentifier() for part in (*head.split("."), *rest.split("."))):
        raise PolicySpecError(spec, f"{head!r}:{rest!r} is not a dotted module and attribute name; expected {_grammar()}")
    return "factory", f"{head}:{rest}"


def resolve(spec: str, mode: str | None = None, greedy: bool = True) -> ResolvedPolicy:
    """The policy ``spec`` names and its env; ``mode`` for a policy that declares none (default
    joint); ``greedy``: argmax rather than sampled actions, for an installed kind's policy (MAA2C's)."""
    if mode is not None and mode not in MODES:
        raise PolicySpecError(spec, f"mode {mode!r} is invalid; allowed: one of {MODES}")
    kind, rest = parse(spec)
    if kind == "baseline":
        fixed, settings, factory = BASELINES[rest]
        policy = factory()
        policy.name = rest  # its name in reports: fixed_time and actuated share one class, predefined_route
        resolved = ResolvedPolicy(policy, fixed, dict(settings))
    elif kind == "factory":
        return _from_factory(spec, rest, mode)
    else:
        policy = policy_kind(kind, spec).load(rest, greedy)
        declared = getattr(policy, "mode", None)
        if declared not in MODES:
            raise PolicySpecError(spec, f"the {kind!r} kind's policy declares mode {declared!r}; allowed: one of {MODES}")
        resolved = ResolvedPolicy(policy, declared, dict(getattr(policy, "env_config", {})))
    if mode is not None and mode != resolved.mode:
        raise PolicySpecError(spec, f"it runs in mode {resolved.mode!r}, not the {mode!r} asked for; omit the mode")
    return resolved


def check(spec: str) -> None:
    """Fail now, not in a worker later, on a spec that names no policy: a baseline or a factory is
    made, an installed kind's spec only checked (a MAA2C run's checkpoint may not be trained yet)."""
    if parse(spec)[0] in ("baseline", "factory"):
        resolve(spec)


def _from_factory(spec: str, target: str, mode: str | None) -> ResolvedPolicy:
    module_name, attr = target.split(":")
    obj = _import(spec, module_name)
    for part in attr.split("."):
        if not hasattr(obj, part):
            names = sorted(n for n in dir(obj) if not n.startswith("_") and callable(getattr(obj, n, None)))[:10]
            where = getattr(obj, "__name__", type(obj).__name__)
            raise PolicySpecError(spec, f"{where!r} has no attribute {part!r}; its callables include {names}")
        obj = getattr(obj, part)
    if not callable(obj):
        raise PolicySpecError(
            spec,
            f"{attr} is of type {type(obj).__name__!r}, not callable: name a class or function that returns a Policy",
        )
    try:
        policy = obj()
    except SiouxMarlError:
        raise
    except Exception as exc:
        raise PolicySpecError(spec, f"calling {attr}() failed: {type(exc).__name__}: {exc}") from exc
    if not isinstance(policy, Policy):
        lacks = [m for m in ("name", "reset", "act") if not hasattr(policy, m)]
        raise PolicySpecError(
            spec,
            f"{attr}() returned an object of type {type(policy).__name__!r}, not a Policy: it lacks {lacks} "
            "(a Policy has a name, reset(env, seed) and act(observations, env))",
        )
    declared = getattr(policy, "mode", None)
    if declared is not None and declared not in MODES:
        raise PolicySpecError(spec, f"the policy declares mode {declared!r}; allowed: one of {MODES}")
    if declared is not None and mode is not None and declared != mode:
        raise PolicySpecError(spec, f"the policy declares mode {declared!r}, not the {mode!r} asked for; omit the mode")
    settings = getattr(policy, "env_config", {})
    if not isinstance(settings, Mapping):
        raise PolicySpecError(
            spec, f"the policy's env_config is of type {type(settings).__name__!r}; allowed: a dict of env settings"
        )
    chosen = declared or mode or DEFAULT_MODE
    return ResolvedPolicy(CheckedPolicy(policy, spec, chosen), chosen, dict(settings))


def _import(spec: str, module_name: str, retried: bool = False):
    try:
        return importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name is None or not (module_name == exc.name or module_name.startswith(exc.name + ".")):
            raise PolicySpecError(spec, f"importing module {module_name!r} failed: {exc}") from exc  # a dependency of it
        here = os.getcwd()
        if retried or here in sys.path or "" in sys.path:
            raise PolicySpecError(spec, f"no module named {exc.name!r} (on sys.path or in {here})") from None
    except Exception as exc:
        raise PolicySpecError(spec, f"importing module {module_name!r} failed: {type(exc).__name__}: {exc}") from exc
    sys.path.append(here)  # appended: a file beside the shell never shadows an installed module
    importlib.invalidate_caches()
    return _import(spec, module_name, retried=True)


class CheckedPolicy:
    """A factory's policy whose first act of each episode is checked against the env's agents and
    action spaces, so that a mismatch names the spec, the agent and the allowed values."""

    def __init__(self, policy: Policy, spec: str, mode: str):
        self.policy, self.spec, self.mode, self.name = policy, spec, mode, policy.name

    def reset(self, env, seed: int) -> None:
        self._first = True
        self.policy.reset(env, seed)

    def act(self, observations, env) -> dict[str, int]:
        actions = self.policy.act(observations, env)
        if self._first:
            self._first = False
            self._check(actions, observations, env)
        return actions

    def _check(self, actions, observations, env) -> None:
        if not isinstance(actions, Mapping):
            raise PolicySpecError(
                self.spec, f"act returned an object of type {type(actions).__name__!r}; allowed: a dict {{agent: action}}"
            )
        agents = sorted(observations)
        unknown = sorted(set(actions) - set(observations))
        if unknown:
            raise PolicySpecError(
                self.spec,
                f"the policy acts for {unknown}, agents that the env (mode {self.mode!r}) does not have; its agents: {agents}. "
                "A policy declares the mode it needs with a `mode` attribute",
            )
        missing = sorted(set(observations) - set(actions))
        if missing:
            raise PolicySpecError(self.spec, f"the policy gives no action for {missing}; act returns one per agent of {agents}")
        for agent, action in actions.items():
            space = env.action_space(agent)
            if not space.contains(action):
                allowed = f"an integer in {space.start}..{space.start + space.n - 1}" if hasattr(space, "n") else str(space)
                raise PolicySpecError(
                    self.spec, f"action {action!r} for agent {agent!r} is outside its action space {space}; allowed: {allowed}"
                )
