"""Joint traffic-signal control and vehicle routing: a PettingZoo ``ParallelEnv`` over SUMO.

Usage::

    import sioux_marl
    env = sioux_marl.parallel_env()                  # scenario="sioux_falls", mode="joint"
    obs, infos = env.reset(seed=0)
    while env.agents:
        obs, rewards, terms, truncs, infos = env.step({a: env.action_space(a).sample() for a in env.agents})

Agents
    ``signal_<junction>`` (SAs, one per signalized intersection, 17 on Sioux Falls) and
    ``route_<k>`` (RAs, one per fork of an OD's route set, 12 on Sioux Falls, k as in Table B.2).
    ``mode="joint"`` has both, ``"signal"`` only SAs (vehicles keep their pre-defined routes),
    ``"routing"`` only RAs (signals run the scenario's fixed-time plan, or SUMO's actuated control
    with ``signal_program="actuated"``). ``possible_agents`` lists
    SAs in junction order, then RAs by k.

Actions
    ``Discrete``. SA: index of a phase of its set (``scenario.signals[i].phases``); a new phase first
    shows the transition (losing green yellow, gaining green red) for ``transition_s``. RA: index
    into its routes (``scenario.route_agents[i].routes``): every compliant vehicle of its OD on its
    upstream edge is rerouted onto that route's remaining edges.

Observations (Eqs. 7-8, or a plug-in: :mod:`~sioux_marl.envs.observations`)
    The paper's, by default: ``Box(0, max(state_clip[1], 1))`` float32, blocks in a fixed order, each normalised by its factor
    and clipped: SA ``wave`` (own approach lanes, then relevant SAs'), ``wait``, ``arrival`` of
    relevant RAs, ``fingerprint``; RA ``arrival`` (own, then relevant RAs'), ``down``, ``wave`` of
    relevant SAs, ``fingerprint``. ``env.observation_layout[agent]`` maps block name -> slice, so a
    trainer can feed each state type to its own layer. wave = vehicles on the approach lane (or
    within ``wave_range_m`` of the stop line); wait = halting vehicles summed over the control step's seconds
    (counted as ``halting_counts`` says); arrival = compliant
    vehicles of the RA's OD on its upstream edge; down = sigma**d * vehicles on each downstream edge.
    Fingerprints are the relevant agents' action probabilities at t-1: a trainer passes them with
    :meth:`SiouxParallelEnv.set_fingerprints` before ``step``; otherwise the one-hot of the last
    actions is used (uniform after reset). Relevance is restricted to the agents of the mode.
    ``state()`` concatenates every agent's own normalised blocks (for centralised critics).

Rewards (Eqs. 3, 6, 9-12; other local rewards: :mod:`~sioux_marl.envs.rewards`)
    SA local = -sum over lanes (wait + alpha1 * first-vehicle waiting time); RA local = alpha2 *
    vehicles of its OD arrived in the step. Relevant agents' raw local rewards are added to the
    agent's own (beta_ss; beta_sr * delta**d; beta_rs * delta**d), the sum is divided by the
    receiving agent's factor (signal_reward_norm for an SA, route_reward_norm for an RA) and clipped
    to ``reward_clip``. ``infos[agent]["local_reward"]`` holds the raw local reward (Eq. 17's terms).

Episode end
    After ``horizon_s / control_step_s`` steps (720) every agent is *truncated*; nothing terminates.
    Jams are resolved by SUMO's teleports (``time_to_teleport_s``), counted in the metrics.

Infos
    Per agent: ``local_reward``; at the last step (and with ``info_metrics="step"`` at every step
    and at reset) also the episode-so-far metrics (all floats; keys
    :data:`~sioux_marl.envs.metrics.METRIC_KEYS`, defined in :mod:`sioux_marl.envs.metrics`):
    ``scheduled`` (vehicles due: scheduled departure <= now), ``departed``, ``arrived``,
    ``backlog`` (due, not yet inserted by SUMO), ``running``; ``completion_rate`` = arrived /
    scheduled, ``arrived_of_departed``; ``average_delay_s`` and ``average_waiting_s`` (SUMO's
    time loss and waiting time of arrived trips); ``average_delay_all_s`` (departDelay + time loss
    so far, averaged over every due vehicle, those still driving or waiting to enter included,
    so a gridlock that holds vehicles out of the network does not lower it);
    ``average_speed_m_s``, ``average_queue_veh``, ``teleports``, ``sim_time_s``.
    ``env.episode_metrics()`` gives them at any time.

Arguments (``parallel_env(scenario="sioux_falls", mode="joint", render_mode=None, **config)``)
    scenario: bundled name, folder or :class:`~sioux_marl.scenario.Scenario`.
    render_mode: ``None`` | ``"human"`` (sumo-gui if a display exists) | ``"rgb_array"``.
    mode and every other keyword: a field of :class:`~sioux_marl.envs.config.EnvConfig`, where
    each is documented: timing (``control_step_s``, ``transition_s``, ``horizon_s``), demand
    (``demand_model``, ``demand_scale``, ``compliance``, ``departures``, ``seed``), SUMO (``time_to_teleport_s``,
    ``signal_program``, ``backend``, ``sumo_options``), observations (``wave_range_m``), infos
    (``info_metrics``), and the Table B.3 coefficients, normalisation factors and clips.

Version history
    The env id (``metadata["name"]``, :data:`ENV_ID`) changes whenever the task does; a checkpoint
    records it with its scenario's content hash (:mod:`sioux_marl.scenario.identity`), and
    evaluating or resuming it under another id or hash is refused.
    v0 (0.1.0): first release.
    v1 (0.2.0): the authors' signal programs (right-turn overlaps, three-leg lane use, junction 10's
    pairing), time_to_teleport_s 600; shared rewards normalised by the receiving agent's factor
    (Eqs. 9-10); metrics average_waiting_s, average_delay_all_s, backlog, completion relative to
    scheduled demand.
    v1 (0.3.0): the same task (results of 0.2.0 compare); the metrics come with the last step's
    infos only, unless ``info_metrics="step"``.
    v1 (0.3.1, 0.3.2): the same task.
    v1 (0.4.0): the same task; a mode whose agents the scenario lacks is refused (ConfigError).
    Rewards and observations are choices (``signal_reward``, ``route_reward``,
    ``signal_observation``, ``route_observation``); the identity records each that is not the
    paper's, so with the paper's every v1 result stays valid. An imported scenario replays its own
    route files (``demand_model="source"``, its default; the bundled ones keep the OD model); the
    identity records a demand model only where it is not the scenario's own. How the approach
    lanes' halting is counted is a choice too (``halting_counts``: ``"per_second"``, the bundled
    scenarios' and this version's before it, or ``"lane_data"``, SUMO's own sums, an import's
    default), recorded only where it is not the scenario's own.
"""

from __future__ import annotations

import dataclasses
import numbers
import os
import warnings
from collections.abc import Mapping
from pathlib import Path

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv
from pettingzoo.utils.conversions import parallel_to_aec, parallel_to_aec_wrapper

from sioux_marl.envs.actions import check_actions, check_fingerprints
from sioux_marl.envs.config import MAX_SEED, EnvConfig
from sioux_marl.envs.cooperation import Cooperation
from sioux_marl.envs.demand import episode_demand
from sioux_marl.envs.episode_log import append_episode
from sioux_marl.envs.metrics import EpisodeMetrics, summarise
from sioux_marl.envs.observations import Observations, is_paper
from sioux_marl.envs.rewards import Rewards
from sioux_marl.envs.routing import RouteBank
from sioux_marl.envs.signals import LaneWatch, SignalBank, install_programs
from sioux_marl.envs.tempdir import OwnedTempDir
from sioux_marl.envs.traffic_view import TrafficView, ViewSource
from sioux_marl.errors import ConfigError, EpisodeEndedError, InvalidActionError
from sioux_marl.lane_data import lane_data_xml
from sioux_marl.scenario.loader import load_scenario
from sioux_marl.scenario.model import Scenario, agent_kind
from sioux_marl.sim import Simulation
from sioux_marl.version import ENV_ID

RENDER_MODES = ("human", "rgb_array")


class SiouxParallelEnv(ParallelEnv):
    metadata = {"name": ENV_ID, "render_modes": list(RENDER_MODES), "render_fps": 5, "is_parallelizable": True}

    def __init__(
        self, scenario: str | Path | Scenario = "sioux_falls", mode: str = "joint", render_mode: str | None = None, **config
    ):
        if render_mode is not None and render_mode not in RENDER_MODES:
            raise ConfigError("render_mode", render_mode, f"None or one of {RENDER_MODES}")
        self.scenario = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        self.config = cfg = EnvConfig.from_kwargs(mode=mode, **config).for_scenario(self.scenario)
        self.render_mode = render_mode
        sc = self.scenario
        _require_agents(sc, cfg)
        self.possible_agents = [*(sc.signal_ids if cfg.controls_signals else ()), *(sc.route_ids if cfg.controls_routes else ())]
        self.cooperation = Cooperation(sc.relevance, sc.signals, sc.route_agents, self.possible_agents, cfg.coefficients)
        self.observation_layout = dict(self.cooperation.layout)
        high = max(cfg.state_clip[1], 1.0)
        self.observation_spaces = {
            a: spaces.Box(0.0, high, (self.cooperation.obs_size[a],), np.float32) for a in self.possible_agents
        }
        self.action_spaces = {a: spaces.Discrete(self.cooperation.n_actions[a]) for a in self.possible_agents}
        # state(): every agent's own blocks, i.e. the head of its wave/arrival block and all of wait/down
        own_lanes = {s.agent_id: len(s.approach_lanes) for s in sc.signals}
        self._state_index = {}
        for a, lay in self.cooperation.layout.items():
            first, second, n_first = ("wave", "wait", own_lanes[a]) if a in own_lanes else ("arrival", "down", 1)
            self._state_index[a] = np.r_[lay[first].start : lay[first].start + n_first, lay[second]]
        n_state = sum(len(ix) for ix in self._state_index.values())
        self.state_space = spaces.Box(cfg.state_clip[0], cfg.state_clip[1], (n_state,), np.float32)
        self._n_actions = np.array([self.action_spaces[a].n for a in self.possible_agents])
        self.agent_kinds = {a: agent_kind(a) for a in self.possible_agents}  # "signal" or "route", per agent
        self._signal_ids = [a for a, kind in self.agent_kinds.items() if kind == "signal"]
        self._signals = SignalBank(sc.signals if cfg.controls_signals else (), cfg.control_step_s, cfg.transition_s)
        self._routes = RouteBank(sc.route_agents if cfg.controls_routes else (), sc.ods)
        self._watch = LaneWatch(sc.signals)
        route_ids = tuple(a for a, kind in self.agent_kinds.items() if kind == "route")
        self._local = (
            Rewards("signal_reward", cfg.signal_reward, tuple(self._signal_ids)),
            Rewards("route_reward", cfg.route_reward, route_ids),
        )
        # Plug-in observations replace the paper's for their kind; the paper's still make state().
        self._observers = tuple(
            Observations(name, getattr(cfg, name), ids, sc, cfg)
            for name, ids in (("signal_observation", tuple(self._signal_ids)), ("route_observation", route_ids))
            if ids and not is_paper(getattr(cfg, name))
        )
        for observer in self._observers:
            self.observation_spaces.update(observer.spaces)
            self.observation_layout.update(observer.layouts)
        signals = {s.agent_id: s for s in sc.signals}
        out = [(lane, i) for i, a in enumerate(self._signal_ids) for lane in dict.fromkeys(signals[a].link_out_lanes)]
        lengths = {lane: e.length for e in sc.edges.values() for lane in e.lanes}
        self._lane_lengths = np.array([lengths[lane] for lane in self._watch.lanes])
        self._tmp = OwnedTempDir()  # also removes the folders of envs whose process was killed
        self._lane_data: Path | None = None
        if cfg.halting_counts == "lane_data" and self._watch.lanes:
            self._lane_data = Path(self._tmp.name) / "halting.add.xml"
            self._lane_data.write_text(lane_data_xml(self._watch.lanes), encoding="utf-8")
        self._steps_run = self._episodes_run = 0  # over all episodes: the episode log's x axis
        # Fingerprint pool: each listened-to agent's slice, and its position among the agents.
        self._fp_slices = fp = self.cooperation.fingerprint_slices
        self._fp_size = self.cooperation.pool_sizes()["fingerprint"]
        self._fp_base = np.array([fp[a].start for a in fp], dtype=np.int64)
        self._fp_agent = np.array([self.possible_agents.index(a) for a in fp], dtype=np.int64)
        self._uniform_fp = np.concatenate(
            [np.full(sl.stop - sl.start, 1.0 / (sl.stop - sl.start)) for sl in fp.values()] or [np.zeros(0)]
        )
        self._n_sa_lanes = len(self._watch.lanes) if cfg.controls_signals else 0
        self._sim = Simulation(cfg.backend)
        self._view_source = ViewSource(
            self._sim, self._watch, self._routes, tuple(lane for lane, _ in out), np.array([i for _, i in out], dtype=np.intp),
            self._lane_lengths,
        )  # fmt: skip
        self._seeds: np.random.Generator | None = None  # seeds of episodes reset without one
        self._renderer = None
        self.agents: list[str] = []
        self._fingerprints: dict[str, np.ndarray] | None = None
        self._paper_obs: dict[str, np.ndarray] = {}
        self._t0 = 0.0  # SUMO's time at the episode's start

    def observation_space(self, agent):
        return self.observation_spaces[self._known(agent)]

    def action_space(self, agent):
        return self.action_spaces[self._known(agent)]

    def _known(self, agent) -> str:
        if agent not in self.observation_spaces:
            raise InvalidActionError(f"unknown agent {agent!r}; agents of mode {self.config.mode!r}: {self.possible_agents}")
        return agent

    def reset(self, seed: int | None = None, options: dict | None = None):
        cfg, sc = self.config, self.scenario
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or not 0 <= seed <= MAX_SEED):
            raise ConfigError("seed", seed, f"None or an integer in [0, {MAX_SEED}] (SUMO's seeds are 32-bit)")
        if seed is None and self._seeds is not None:
            seed = int(self._seeds.integers(2**31))  # like Gymnasium: later episodes continue the seed stream
        else:
            seed = int(cfg.seed if seed is None else seed)  # a given seed, or the config seed first
            self._seeds = np.random.default_rng(seed)
        demand = episode_demand(sc, cfg, seed, Path(self._tmp.name))
        gui = self.render_mode == "human" and bool(os.environ.get("DISPLAY"))
        if self.render_mode == "human" and not gui:
            warnings.warn("render_mode='human' but no display (DISPLAY unset): running without sumo-gui", stacklevel=2)
        self._sim.start(
            sc.net_file,
            demand.routes,
            seed=seed,
            time_to_teleport=cfg.time_to_teleport_s,
            gui=gui,
            options=(*demand.options, *cfg.sumo_options),
            additional=() if self._lane_data is None else (str(self._lane_data),),
            lane_data=None if self._lane_data is None else self._watch.lanes,
        )
        if cfg.controls_signals:
            for junction, state in self._signals.reset():
                self._sim.set_signal_state(junction, state)
        else:
            install_programs(self._sim, sc, cfg.signal_program)
        self._routes.reset(self._sim, demand.noncompliant, demand.source)
        for part in (*self._local, *self._observers):
            part.reset()
        self._metrics = EpisodeMetrics()
        self._t, self._seed = 0, seed
        self._t0 = self._sim.time  # a replayed source starts at its own second; episode time starts at 0
        self.agents = list(self.possible_agents)
        self._agent_set = frozenset(self.agents)
        self._fingerprints = None
        lanes = self._watch.lanes
        at_start = None
        if self._observers:  # nothing has halted or arrived during a step yet
            at_start = self._view(np.zeros(len(lanes)), self._sim.lane_halting(lanes), np.zeros(len(self._local[1].agents)))
        obs = self._observe(np.zeros(len(lanes)), self._uniform_fp, at_start)
        summary = summarise(self._metrics, self._sim) if self.config.info_metrics == "step" else {}
        return obs, {a: {"local_reward": 0.0, **summary} for a in self.agents}

    def _view(self, halting_seconds: np.ndarray, halting: np.ndarray, arrived: np.ndarray) -> TrafficView:
        return TrafficView(
            self.config, self._local[0].agents, self._local[1].agents, self._watch.lanes, halting_seconds, halting, arrived,
            self._signals.phase.copy(), self._signals.green_s.copy(), self._view_source,
        )  # fmt: skip

    def _observe(self, wait: np.ndarray, fingerprint: np.ndarray, view: TrafficView | None) -> dict[str, np.ndarray]:
        """The paper's observations (kept for state()), with each plug-in's replacing its kind's."""
        n, lanes, sim = self._n_sa_lanes, self._watch.lanes[: self._n_sa_lanes], self._sim
        if self.config.wave_range_m is None:
            wave = sim.lane_counts(lanes)
        else:
            wave = sim.lane_counts_near_end(lanes, self._lane_lengths[:n], self.config.wave_range_m)
        self._paper_obs = obs = self.cooperation.observe_pooled(
            wave, wait[:n], self._routes.arrival(sim), self._routes.down(sim, self.config.sigma), fingerprint
        )
        if not self._observers:
            return obs
        obs = dict(obs)
        for observer in self._observers:
            obs.update(observer(view))
        return obs

    def set_fingerprints(self, probabilities: Mapping[str, np.ndarray]) -> None:
        """Action probabilities of this step's policies, shown as fingerprints in the next observation.

        Call before :meth:`step`; agents left out fall back to the one-hot of their action.
        """
        self._fingerprints = check_fingerprints(probabilities, lambda agent: self.action_space(agent).n)

    def step(self, actions):
        if not self.agents:
            raise EpisodeEndedError("the episode has ended (or reset() was never called); call reset()")
        act = check_actions(actions, self.agents, self._agent_set, self._n_actions)
        cfg, sim, n_sig = self.config, self._sim, len(self._signal_ids)
        schedule = self._signals.plan(act[:n_sig]) if cfg.controls_signals else [[] for _ in range(cfg.control_step_s)]
        if cfg.controls_routes:
            self._routes.apply(sim, act[n_sig:])
        lanes = self._watch.lanes
        run = sim.advance(schedule, lanes, routes=self._routes.replaying)
        self._routes.note_departed(run.departed_ids, run.departed_routes)
        wait, halting = run.halting_seconds, run.halting
        arrived = run.arrived_ids
        self._metrics.add(
            departed=run.departed,
            arrived=len(arrived),
            vehicle_seconds=run.vehicle_seconds,
            teleports=run.teleports,
            halting_total=float(wait.sum()),
            lane_seconds=len(lanes) * len(schedule),
            running=run.running,
            sim_time=sim.time - self._t0,
        )
        view = self._view(wait, halting, self._routes.arrivals(arrived))
        local = np.concatenate([self._local[0](view), self._local[1](view)])
        rewards = dict(zip(self.agents, self.cooperation.rewards_pooled(local).tolist()))
        fingerprint = np.zeros(self._fp_size)
        fingerprint[self._fp_base + act[self._fp_agent]] = 1.0  # one-hot of the actions just taken
        for agent, p in (self._fingerprints or {}).items():
            if agent in self._fp_slices:
                fingerprint[self._fp_slices[agent]] = p
        self._fingerprints = None
        obs = self._observe(wait, fingerprint, view)
        self._t += 1
        done = self._t >= cfg.num_steps
        # The metrics read every running vehicle's distance and time loss, about a fifth of the
        # env's own work per step (4.5 % of a step under max-pressure), so by default only the last step pays.
        summary = summarise(self._metrics, sim) if cfg.info_metrics == "step" or (done and cfg.info_metrics == "end") else {}
        agents = self.agents
        infos = {a: {"local_reward": r, **summary} for a, r in zip(agents, local.tolist())}
        self._steps_run += 1
        if done:
            self.agents = []
            if cfg.episode_log is not None:
                self._episodes_run += 1
                lead = {"control_steps": self._steps_run, "episode": self._episodes_run - 1, "seed": self._seed}
                append_episode(cfg.episode_log, {**lead, **(summary or summarise(self._metrics, sim))})
        return obs, rewards, dict.fromkeys(agents, False), dict.fromkeys(agents, done), infos

    def state(self) -> np.ndarray:
        if not self._paper_obs:
            return np.zeros(self.state_space.shape, np.float32)
        return np.concatenate([self._paper_obs[a][ix] for a, ix in self._state_index.items()])

    @property
    def sim(self):
        """The running :class:`~sioux_marl.sim.Simulation`, for policies that read the traffic state
        (max-pressure, travel-time routing). Read measurements only; stepping it breaks the env."""
        return self._sim

    def episode_metrics(self) -> dict[str, float]:
        return summarise(self._metrics, self._sim) if self._sim.running else {}

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        from sioux_marl.envs.render import NetworkRenderer

        if self._renderer is None:
            self._renderer = NetworkRenderer(self.scenario)
        if not self._sim.running:
            return self._renderer.frame({}, {}, None)
        edges = list(self.scenario.edges)
        queue = dict(zip(edges, self._sim.edge_halting(edges)))
        states = self._sim.signal_states([s.junction for s in self.scenario.signals])
        return self._renderer.frame(queue, states, self._sim.time - self._t0)

    def __reduce__(self):
        """A copy (pickle, deepcopy: SuperSuit, Ray, worker processes) is a fresh env with the same
        scenario and settings, never a share of this one's simulation or temporary files."""
        settings = {f.name: getattr(self.config, f.name) for f in dataclasses.fields(self.config) if f.name != "mode"}
        return (_rebuild, (self.scenario, self.config.mode, self.render_mode, settings))

    def close(self) -> None:
        """Idempotent; ``reset`` after ``close`` starts a new simulation."""
        self._sim.close()
        self.agents = []


def _rebuild(scenario, mode, render_mode, settings) -> SiouxParallelEnv:
    return SiouxParallelEnv(scenario, mode, render_mode, **settings)


def parallel_env(
    scenario: str | Path | Scenario = "sioux_falls", mode: str = "joint", render_mode: str | None = None, **config
) -> SiouxParallelEnv:
    """The environment in PettingZoo's parallel API (see the module docstring for every argument)."""
    return SiouxParallelEnv(scenario, mode, render_mode, **config)


def raw_env(scenario: str | Path | Scenario = "sioux_falls", mode: str = "joint", render_mode: str | None = None, **config):
    """The AEC form without PettingZoo's order-enforcing wrapper."""
    return parallel_to_aec_wrapper(parallel_env(scenario, mode, render_mode, **config))


def env(scenario: str | Path | Scenario = "sioux_falls", mode: str = "joint", render_mode: str | None = None, **config):
    """The AEC form (``parallel_to_aec``, order enforced)."""
    return parallel_to_aec(parallel_env(scenario, mode, render_mode, **config))


def _require_agents(sc: Scenario, cfg: EnvConfig) -> None:
    """A mode whose agents the scenario lacks would run empty episodes: refuse it, saying which mode
    the scenario does have agents for."""
    lacking = [
        what
        for what, needed, have in (
            ("traffic light a signal agent can control", cfg.controls_signals, sc.signal_ids),
            ("routing agent (no OD with two or more routes)", cfg.controls_routes, sc.route_ids),
        )
        if needed and not have
    ]
    if lacking:
        usable = [m for m, ok in (("signal", bool(sc.signal_ids)), ("routing", bool(sc.route_ids))) if ok]
        has = f"it has no {' and no '.join(lacking)}; modes it can run: {usable or 'none'}"
        raise ConfigError("mode", cfg.mode, f"a mode whose agents scenario {sc.name!r} has: {has}")
