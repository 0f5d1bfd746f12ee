"""The environment's frozen, validated configuration (defaults: the paper's §5.1 and Table B.3)."""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

from sioux_marl.envs import observations, rewards
from sioux_marl.envs.cooperation import REWARD_NORM_BY, Coefficients
from sioux_marl.envs.demand import DEPARTURE_MODES
from sioux_marl.envs.signals import SIGNAL_PROGRAMS
from sioux_marl.errors import ConfigError
from sioux_marl.scenario.model import HALTING_COUNTS, Scenario
from sioux_marl.scenario.scenario_json import MAX_HORIZON_S, read_spec, resolve
from sioux_marl.sim import BACKENDS

MODES = ("joint", "signal", "routing")
DEMAND_MODELS = ("od", "source")
INFO_METRICS = ("end", "step", "none")
# Beyond these a value is a slip, not an experiment: the scale that Fig. 12 sweeps is 0.5-2, and a
# scenario's own demand cap (MAX_EPISODE_VEHICLES) is checked again at reset, where it is known.
MAX_DEMAND_SCALE = 1000.0
MAX_SEED = 2**32 - 1  # SUMO parses --seed as a 32-bit integer


@dataclass(frozen=True)
class EnvConfig(Coefficients):
    """The env's settings: every keyword of ``sioux_marl.parallel_env`` but ``scenario`` and
    ``render_mode``. Each field is documented here, once. The Table B.3 coefficients,
    normalisation factors and clips are inherited from
    :class:`~sioux_marl.envs.cooperation.Coefficients`, so they are plain keyword fields here too.
    A bad value is a :class:`~sioux_marl.errors.ConfigError` naming the field and what it allows.
    """

    mode: str = "joint"
    """``"joint"`` (SAs and RAs), ``"signal"`` (SAs; vehicles keep their pre-defined routes) or
    ``"routing"`` (RAs; the signals run ``signal_program``)."""
    control_step_s: int = 5
    """Simulated seconds per env step (Table B.3)."""
    transition_s: int = 5
    """Seconds of yellow (losing green) / red (gaining green) shown when an SA changes phase;
    at most ``control_step_s``."""
    horizon_s: int | None = None
    """Episode length (s), a multiple of ``control_step_s``, at most the scenario's. ``None``: the
    scenario's own (``scenario.json``'s ``horizon_s``: 3600 s, 720 control steps, for both bundled
    scenarios); the env's config holds the number it runs."""
    demand_model: str | None = None
    """Where the vehicles come from. ``"od"``: the scenario's OD table (``od.csv``, ``profiles.csv``),
    departures drawn anew per episode seed (``demand_scale``, ``departures``). ``"source"``: an
    imported scenario's own route files, replayed as SUMO runs them (each vehicle, trip and flow at
    its own time, lane, speed, type and ``via``; SUMO expands the flows), from the source's second
    ``source_begin_s``. ``None``: ``"source"`` where the scenario has route files of its own (an
    import's default), else ``"od"`` (the bundled scenarios). Either way a routing agent acts on
    its OD's vehicles (first and last edge) at its fork, and ``compliance`` is drawn per vehicle."""
    halting_counts: str | None = None
    """How the halting vehicle-seconds of each approach lane over a control step (Eq. 1's wait, the
    ``wait`` observation, ``view.halting_seconds``) are counted. ``"per_second"``: the env reads each
    lane's halting vehicles after every simulated second. ``"lane_data"``: SUMO sums them itself in a
    laneData and the env reads the sums once per step, which costs a fraction of the per-second reads
    on networks with many approach lanes. It is not quite the same count: SUMO judges a second by the
    speed over it and keeps a vehicle that changed lanes while halting on its old lane until it
    moves. On grid4x4's hour under random phases 2.4 % of lane-steps differ (1.1 % of the
    vehicle-seconds), while each signal's sum over its lanes agrees to 0.004 %
    (``python -m benchmarks.halting_reads``).
    ``None``: the scenario's own (``scenario.json``'s ``halting_counts``): ``"per_second"`` for the
    bundled scenarios, ``"lane_data"`` for imports."""
    demand_scale: float = 1.0
    """Multiplies every OD flow (Fig. 12); at most 1000, and at most 10**6 expected vehicles per
    episode (checked at reset, where the scenario's demand is known). With ``demand_model="source"``
    it is SUMO's ``--scale``."""
    compliance: float = 1.0
    """Share of vehicles that follow the RAs, drawn per vehicle (Fig. 11); the others keep their
    pre-defined route."""
    departures: str = "even"
    """``"even"`` (each OD's vehicles evenly spaced within each demand interval) or ``"poisson"``;
    ``demand_model="od"`` only (replayed route files keep their own departure times)."""
    seed: int = 0
    """The first ``reset()`` without a seed uses it, later ones continue a seed stream started from
    it (as Gymnasium does); ``reset(seed=s)`` fixes SUMO's seed, the departures and the compliance
    draws. 0 to 2**32 - 1."""
    time_to_teleport_s: float = 600.0
    """SUMO's jam teleport: a vehicle stuck this long is moved on (the authors' value for this
    network); teleports are counted in the metrics."""
    wave_range_m: float | None = None
    """``None``: the wave counts the whole approach lane (the paper's "approaching vehicles"); a
    number counts only the vehicles within that many metres of the stop line."""
    signal_program: str = "fixed"
    """What runs the signals when SAs are not agents (routing mode): the scenario's ``"fixed"``-time
    plan, SUMO's ``"actuated"`` control over its phases, or the ``"network"`` file's own programs
    (an imported network's as its source ran them)."""
    backend: str = "auto"
    """libsumo runs one simulation per process: ``"auto"`` falls back to TraCI (a ``sumo``
    subprocess) for a second live env in the process, ``"libsumo"`` raises
    :class:`~sioux_marl.errors.SimulationInUseError` instead, ``"traci"`` always uses TraCI."""
    sumo_options: tuple[str, ...] = ()
    """Extra SUMO command-line arguments, e.g. ``("--collision.action", "warn")``."""
    info_metrics: str = "end"
    """When ``infos`` carry the episode-so-far metrics besides ``local_reward``: ``"end"`` at the
    last step only (reading them costs a call per running vehicle), ``"step"`` at reset and every
    step, ``"none"`` never (the same keys at every step, as TorchRL needs, at no cost: a learner's
    wrapper takes it). ``env.episode_metrics()`` gives them at any time."""
    signal_reward: Any = "paper"
    """The signal agents' local reward: a name (``"paper"``, Eq. 3; ``"queue"``, ``"diff_waiting"``,
    ``"pressure"``, ``"average_speed"``), ``"module:function"``, a callable of a
    :class:`~sioux_marl.envs.traffic_view.TrafficView`, or a mapping of agent ids to these (the others
    keep ``"paper"``). See :mod:`~sioux_marl.envs.rewards`."""
    route_reward: Any = "paper"
    """The routing agents' local reward: ``"paper"`` (Eq. 6), ``"travel_time"``, or as for
    ``signal_reward``."""
    signal_observation: Any = "paper"
    """The signal agents' observation: ``"paper"`` (Eq. 7), ``"sumo_rl"`` (sumo-rl's default:
    phase one-hot, min-green flag, lane densities and queues), ``"module:Class"`` or a class made
    with an :class:`~sioux_marl.envs.observations.ObservationSetup` that gives each agent's space.
    See :mod:`~sioux_marl.envs.observations`."""
    route_observation: Any = "paper"
    """The routing agents' observation: ``"paper"`` (Eq. 8), or as for ``signal_observation``."""
    episode_log: str | None = None
    """A CSV file the env appends one row to at the end of every episode: its control steps so far
    (over all its episodes), the episode's index and seed, and its metrics
    (:mod:`~sioux_marl.envs.episode_log`), so that any learner's training curve is recorded the same
    way. ``None``: no log. Not part of the task: it changes no observation, reward or metric."""

    def __post_init__(self) -> None:
        def need(name: str, ok: bool, allowed: str) -> None:
            if not ok:
                raise ConfigError(name, getattr(self, name), allowed)

        def integer(name: str, lo: int, hi: int | None = None) -> None:
            v = getattr(self, name)
            ok = isinstance(v, numbers.Integral) and not isinstance(v, bool) and v >= lo and (hi is None or v <= hi)
            need(name, ok, f"an integer >= {lo}" + ("" if hi is None else f" and <= {hi}"))
            object.__setattr__(self, name, int(v))  # numpy integers are welcome; store plain ints

        def real(name: str, lo: float, hi: float = math.inf, open_lo: bool = False) -> None:
            v = getattr(self, name)
            ok = (
                isinstance(v, numbers.Real)
                and not isinstance(v, bool)
                and math.isfinite(v)
                and (v > lo if open_lo else v >= lo)
                and v <= hi
            )
            need(name, ok, f"a number in {'(' if open_lo else '['}{lo}, {hi}]")
            object.__setattr__(self, name, float(v))

        need("mode", self.mode in MODES, f"one of {MODES}")
        need("departures", self.departures in DEPARTURE_MODES, f"one of {DEPARTURE_MODES}")
        need("demand_model", self.demand_model is None or self.demand_model in DEMAND_MODELS, f"None or one of {DEMAND_MODELS}")
        if self.demand_model == "source":
            replayed = "'even' (the default) with demand_model='source': replayed vehicles depart when their route files say"
            need("departures", self.departures == "even", replayed)
        counts_ok = self.halting_counts is None or self.halting_counts in HALTING_COUNTS
        need("halting_counts", counts_ok, f"None or one of {HALTING_COUNTS}")
        need("backend", self.backend in BACKENDS, f"one of {BACKENDS}")
        need("signal_program", self.signal_program in SIGNAL_PROGRAMS, f"one of {SIGNAL_PROGRAMS}")
        need("info_metrics", self.info_metrics in INFO_METRICS, f"one of {INFO_METRICS}")
        need("reward_norm_by", self.reward_norm_by in REWARD_NORM_BY, f"one of {REWARD_NORM_BY}")
        integer("control_step_s", 1)
        integer("transition_s", 0)
        integer("seed", 0, MAX_SEED)
        need("transition_s", self.transition_s <= self.control_step_s, f"an integer in [0, control_step_s={self.control_step_s}]")
        if self.horizon_s is not None:
            integer("horizon_s", 1, MAX_HORIZON_S)
            need("horizon_s", self.horizon_s % self.control_step_s == 0, f"a multiple of control_step_s={self.control_step_s}")
        real("demand_scale", 0.0, MAX_DEMAND_SCALE)
        real("compliance", 0.0, 1.0)
        real("time_to_teleport_s", 0.0)
        if self.wave_range_m is not None:
            real("wave_range_m", 0.0, open_lo=True)
        for name in ("alpha1", "alpha2"):
            real(name, 0.0)
        for name in ("beta_ss", "beta_sr", "beta_rs", "delta", "sigma"):
            real(name, 0.0, 1.0)
        for name in ("wave_norm", "wait_norm", "arrival_norm", "down_norm", "signal_reward_norm", "route_reward_norm"):
            real(name, 0.0, open_lo=True)
        for name in ("state_clip", "reward_clip"):
            v = getattr(self, name)
            ok = (
                isinstance(v, tuple)
                and len(v) == 2
                and all(isinstance(x, numbers.Real) and math.isfinite(x) for x in v)
                and v[0] < v[1]
            )
            need(name, ok, "a pair (low, high) with low < high")
            object.__setattr__(self, name, (float(v[0]), float(v[1])))
        need("episode_log", self.episode_log is None or isinstance(self.episode_log, str), "None or a file path (str)")
        for name in rewards.KINDS:
            rewards.check(name, getattr(self, name))
        for name in observations.KINDS:
            observations.check(name, getattr(self, name))
        need(
            "sumo_options",
            isinstance(self.sumo_options, tuple) and all(isinstance(o, str) for o in self.sumo_options),
            "a tuple of strings",
        )

    @classmethod
    def from_kwargs(cls, **kwargs) -> EnvConfig:
        """Like ``EnvConfig(**kwargs)`` but an unknown field is a ConfigError listing the known ones;
        lists for the tuple fields are accepted."""
        known = {f.name for f in fields(cls)}
        for key in kwargs:
            if key not in known:
                raise ConfigError(key, kwargs[key], f"a field of EnvConfig: {sorted(known)}")
        for key in ("state_clip", "reward_clip", "sumo_options"):
            if isinstance(kwargs.get(key), list):
                kwargs[key] = tuple(kwargs[key])
        return cls(**kwargs)

    def replace(self, **changes) -> EnvConfig:
        return dataclasses.replace(self, **changes)

    def for_scenario(self, scenario: Scenario) -> EnvConfig:
        """This config as an env on ``scenario`` runs it: ``horizon_s``, ``demand_model`` and
        ``halting_counts`` filled in with the scenario's own where ``None``, and checked against what it has."""
        cfg = self
        if cfg.horizon_s is None:
            cfg = cfg.replace(horizon_s=scenario.horizon_s)
        if cfg.horizon_s > scenario.horizon_s:
            raise ConfigError("horizon_s", cfg.horizon_s, f"at most the scenario's horizon {scenario.horizon_s}")
        if cfg.demand_model is None:
            cfg = cfg.replace(demand_model="source" if scenario.source_routes else "od")
        if cfg.demand_model == "source" and not scenario.source_routes:
            lacking = f"'od': scenario {scenario.name!r} has no route files of its own to replay"
            raise ConfigError("demand_model", "source", lacking)
        if cfg.halting_counts is None:
            cfg = cfg.replace(halting_counts=scenario.halting_counts)
        return cfg

    @property
    def num_steps(self) -> int:
        """Control steps per episode (720 with the defaults); the env's config knows it, a config
        still to take its scenario's horizon does not (ValueError)."""
        if self.horizon_s is None:
            raise ValueError("horizon_s is None (the scenario's): an env's config (env.config) holds the number")
        return self.horizon_s // self.control_step_s

    @property
    def controls_signals(self) -> bool:
        return self.mode in ("joint", "signal")

    @property
    def controls_routes(self) -> bool:
        return self.mode in ("joint", "routing")

    @property
    def coefficients(self) -> Coefficients:
        return Coefficients(**{f.name: getattr(self, f.name) for f in fields(Coefficients)})


def episode_horizon(scenario: Any, settings: Mapping[str, Any] | None = None) -> int:
    """The episode length (s) that ``parallel_env(scenario, **settings)`` runs: ``settings``'
    ``horizon_s``, or the scenario's own (a :class:`~sioux_marl.scenario.Scenario`'s, or its
    ``scenario.json``'s: neither an env nor the network is loaded)."""
    given = (settings or {}).get("horizon_s")
    if given is not None:
        return int(given)
    if isinstance(scenario, Scenario):
        return scenario.horizon_s
    return int(read_spec(resolve(scenario))["horizon_s"])
