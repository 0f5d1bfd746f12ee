"""Observation and reward-sharing math of the paper (Eqs. 1, 4, 7-12) as pure numpy code; the local
rewards (Eqs. 3, 6 and the others) are :mod:`~sioux_marl.envs.rewards`.

Observation of agent i: one flat float32 vector, blocks contiguous in this order (``layout[i]``
gives each block's slice; an empty block is a zero-length slice, still present):

* SA i:  ``wave``        wave_i (|L_i|), then wave_j for each relevant SA j (signal_signal order)
         ``wait``        wait_i (|L_i|)
         ``arrival``     arrival_j (1 each) for each relevant RA j (signal_route order)
         ``fingerprint`` pi_j (n_actions[j] each) for j in relevant SAs, then relevant RAs
* RA i:  ``arrival``     arrival_i, then arrival_j for each relevant RA j (route_route order)
         ``down``        down_i (one per downstream edge, sigma**d-weighted by :func:`down_state`)
         ``wave``        wave_j for each relevant SA j (route_signal order)
         ``fingerprint`` pi_j for j in relevant RAs, then relevant SAs

State values are ``clip(x / norm, state_clip)`` with the norm of their type (wave 2, wait 8,
arrival 16, down 7; clip [0, 2]); fingerprints pass through unchanged.

Shared reward (Eqs. 9-10) from the *raw* local rewards r_j:

* SA i:  r_i + beta_ss * sum_{j in SS(i)} r_j + sum_{j in SR(i)} beta_sr * delta**d_ij * r_j
* RA i:  r_i + sum_{j in RS(i)} beta_rs * delta**d_ij * r_j   (no RA-RA term, Eq. 10)

divided by the *receiving* agent's factor (SA 400, RA 100; Table B.3 normalises Eq. 9-10's r_{i,t},
as the authors' code does), then clipped to ``reward_clip`` ([-6, 6]). ``reward_norm_by="source"``
instead divides each local reward by its own type's factor before sharing (sioux_marl_v0's order):
an RA's arrival reward then reaches an SA 4x larger than the paper's order gives it.

Relevance is restricted to the ACTIVE agents: an inactive agent contributes no state block, no
fingerprint and no reward share, and its inputs are never read. So in ``signal`` mode an SA sees no
arrival block, and in ``routing`` mode an RA sees no wave block (fixed-time signals are not agents).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from sioux_marl.errors import ConfigError
from sioux_marl.scenario.model import Relevance, RouteAgent, Signal

SIGNAL_BLOCKS = ("wave", "wait", "arrival", "fingerprint")
REWARD_NORM_BY = ("receiver", "source")
ROUTE_BLOCKS = ("arrival", "down", "wave", "fingerprint")


@dataclass(frozen=True)
class Coefficients:
    """Table B.3 coefficients, normalisation factors and clips (the paper's values)."""

    alpha1: float = 1.0
    """Weight of the first vehicle's waiting time in an SA's local reward (Eq. 3)."""
    alpha2: float = 1000.0
    """Reward per vehicle of its OD arrived, an RA's local reward (Eq. 6)."""
    beta_ss: float = 0.3
    """Weight of a relevant SA's local reward in an SA's reward (Eq. 9). Rewards only: the
    observations pool the relevant agents' states unweighted (Eqs. 7-8)."""
    beta_sr: float = 0.3
    """Weight of a relevant RA's local reward in an SA's reward, times delta**d (Eqs. 9, 12)."""
    beta_rs: float = 0.1
    """Weight of a relevant SA's local reward in an RA's reward, times delta**d (Eqs. 10, 11)."""
    delta: float = 0.5
    """Agent-distance discount: a relevant agent d hops away weighs delta**d (Eqs. 11-12)."""
    sigma: float = 0.5
    """Downstream-edge discount: an edge d hops downstream of an RA weighs sigma**d (Eq. 4)."""
    wave_norm: float = 2.0
    """Divides the wave block of the observations."""
    wait_norm: float = 8.0
    """Divides the wait block."""
    arrival_norm: float = 16.0
    """Divides the arrival block."""
    down_norm: float = 7.0
    """Divides the downstream block."""
    state_clip: tuple[float, float] = (0.0, 2.0)
    """Clip of every normalised observation block."""
    signal_reward_norm: float = 400.0
    """Divides an SA's reward (its own plus the shared terms, Eq. 9)."""
    route_reward_norm: float = 100.0
    """Divides an RA's reward (Eq. 10)."""
    reward_clip: tuple[float, float] = (-6.0, 6.0)
    """Clip of every normalised reward."""
    reward_norm_by: str = "receiver"
    """``"receiver"``: the shared sum is divided by the receiving agent's factor (Eqs. 9-10);
    ``"source"``: each local reward by its own factor before sharing (sioux_marl_v0's order)."""


def down_state(counts: np.ndarray, distances: np.ndarray, sigma: float) -> np.ndarray:
    """Eq. 4: downstream counts weighted by sigma**d, so far edges matter less."""
    return np.power(sigma, np.asarray(distances, dtype=np.float64)) * np.asarray(counts, dtype=np.float64)


def normalise(x: np.ndarray | float, norm: float, clip: tuple[float, float]) -> np.ndarray:
    """clip(x / norm): puts every state or reward type on a comparable scale (§5.1.2)."""
    return np.clip(np.asarray(x, dtype=np.float64) / norm, clip[0], clip[1])


def _gather(inputs: Mapping[str, np.ndarray], ids: tuple[str, ...], size: int, kind: str) -> np.ndarray:
    """Concatenate one state type over its source agents; a length check guards the fixed index arrays."""
    if not ids:
        return np.zeros(0)
    try:
        flat = np.concatenate([np.ravel(inputs[a]) for a in ids])
    except KeyError as e:
        raise ValueError(f"observe: no '{kind}' input for active agent {e.args[0]!r}") from None
    if flat.shape[0] != size:
        raise ValueError(f"observe: '{kind}' inputs hold {flat.shape[0]} values, expected {size}")
    return flat


class Cooperation:
    """Built once from the relevance graph restricted to the ACTIVE agents."""

    def __init__(
        self,
        relevance: Relevance,
        signals: Sequence[Signal],
        route_agents: Sequence[RouteAgent],
        active: Sequence[str],
        coefficients: Coefficients = Coefficients(),
    ) -> None:
        self.coefficients = c = coefficients
        sig = {s.agent_id: s for s in signals}
        ras = {r.agent_id: r for r in route_agents}
        allowed = ", ".join([*sig, *ras])
        seen: set[str] = set()
        for a in active:
            if (a not in sig and a not in ras) or a in seen:
                raise ConfigError(field="agents", value=a, allowed=f"distinct ids among {allowed}")
            seen.add(a)
        self.agents: tuple[str, ...] = tuple(active)
        self.n_actions: dict[str, int] = {a: len(sig[a].phases) if a in sig else len(ras[a].routes) for a in self.agents}
        # Sources of each pooled state type: the active agents in agent order, so that index
        # arrays stay fixed and each call is a handful of concatenations plus one gather per agent.
        self._sa = tuple(a for a in self.agents if a in sig)
        self._ra = tuple(a for a in self.agents if a in ras)
        on = set(self.agents)
        ss = {a: tuple(j for j in relevance.signal_signal.get(a, ()) if j in on) for a in self._sa}
        sr = {a: tuple((j, d) for j, d in relevance.signal_route.get(a, ()) if j in on) for a in self._sa}
        rr = {a: tuple(j for j in relevance.route_route.get(a, ()) if j in on) for a in self._ra}
        rs = {a: tuple((j, d) for j, d in relevance.route_signal.get(a, ()) if j in on) for a in self._ra}
        self.fingerprint_sources: dict[str, tuple[str, ...]] = {
            a: ss[a] + tuple(j for j, _ in sr[a]) if a in sig else rr[a] + tuple(j for j, _ in rs[a]) for a in self.agents
        }
        # Only agents someone listens to need a fingerprint, so a trainer need not supply the rest.
        heard = {j for f in self.fingerprint_sources.values() for j in f}
        self._fp_ids = tuple(j for j in self.agents if j in heard)
        lane_n = {a: len(sig[a].approach_lanes) for a in self._sa}
        down_n = {a: len(ras[a].downstream) for a in self._ra}
        segments = {
            "wave": (self._sa, lane_n),
            "wait": (self._sa, lane_n),
            "arrival": (self._ra, dict.fromkeys(self._ra, 1)),
            "down": (self._ra, down_n),
            "fingerprint": (self._fp_ids, self.n_actions),
        }
        where: dict[str, dict[str, np.ndarray]] = {}  # type -> agent -> its indices in the pool
        self._sizes: dict[str, int] = {}
        base = 0
        for kind, (ids, n) in segments.items():
            where[kind] = {}
            for a in ids:
                where[kind][a] = np.arange(base, base + n[a])
                base += n[a]
            self._sizes[kind] = sum(n[a] for a in ids)

        self.layout: dict[str, dict[str, slice]] = {}
        self.obs_size: dict[str, int] = {}
        self._index: dict[str, np.ndarray] = {}
        idx = {a: i for i, a in enumerate(self.agents)}
        # Row i of the sharing matrix holds agent i's weights (Eqs. 9-12) on every raw local reward.
        weights = np.eye(len(self.agents))
        for a in self.agents:
            if a in sig:
                blocks = {
                    "wave": [(a, "wave"), *((j, "wave") for j in ss[a])],
                    "wait": [(a, "wait")],
                    "arrival": [(j, "arrival") for j, _ in sr[a]],
                }
                for j in ss[a]:
                    weights[idx[a], idx[j]] += c.beta_ss
                for j, d in sr[a]:
                    weights[idx[a], idx[j]] += c.beta_sr * c.delta**d
            else:
                blocks = {
                    "arrival": [(a, "arrival"), *((j, "arrival") for j in rr[a])],
                    "down": [(a, "down")],
                    "wave": [(j, "wave") for j, _ in rs[a]],
                }
                for j, d in rs[a]:
                    weights[idx[a], idx[j]] += c.beta_rs * c.delta**d
            blocks["fingerprint"] = [(j, "fingerprint") for j in self.fingerprint_sources[a]]
            parts: list[np.ndarray] = []
            self.layout[a] = {}
            start = 0
            for name, refs in blocks.items():
                block = [where[kind][j] for j, kind in refs]
                size = sum(len(b) for b in block)
                self.layout[a][name] = slice(start, start + size)
                parts.extend(block)
                start += size
            self.obs_size[a] = start
            self._index[a] = np.concatenate(parts) if parts else np.zeros(0, dtype=np.intp)
        self._fp_where = where["fingerprint"]
        # One gather for all agents, then slices: per step that is one fancy-index call, not 29.
        self._all_index = np.concatenate([self._index[a] for a in self.agents]) if self.agents else np.zeros(0, np.intp)
        ends = np.cumsum([self.obs_size[a] for a in self.agents]).tolist()
        self._obs_slices = [slice(b, e) for b, e in zip([0, *ends[:-1]], ends)]
        self._norm = np.concatenate(
            [
                np.full(self._sizes[kind], norm)
                for kind, norm in (
                    ("wave", c.wave_norm),
                    ("wait", c.wait_norm),
                    ("arrival", c.arrival_norm),
                    ("down", c.down_norm),
                )
            ]
        )
        if c.reward_norm_by not in REWARD_NORM_BY:
            raise ConfigError(field="reward_norm_by", value=c.reward_norm_by, allowed=f"one of {REWARD_NORM_BY}")
        norm = np.array([c.signal_reward_norm if a in sig else c.route_reward_norm for a in self.agents])
        # Both orders as one matrix product per step: receiver scales row i by 1/norm_i, source
        # scales column j by 1/norm_j.
        self._weights = weights / (norm[:, None] if c.reward_norm_by == "receiver" else norm[None, :])

    @property
    def fingerprint_slices(self) -> dict[str, slice]:
        """Where each listened-to agent's probabilities sit in the pooled fingerprint array."""
        base = sum(n for kind, n in self._sizes.items() if kind != "fingerprint")  # the pool ends with fingerprints
        return {a: slice(int(ix[0]) - base, int(ix[-1]) + 1 - base) for a, ix in self._fp_where.items()}

    def pool_sizes(self) -> dict[str, int]:
        """Length of each pooled input of :meth:`observe_pooled`."""
        return dict(self._sizes)

    def observe(
        self,
        wave: Mapping[str, np.ndarray],
        wait: Mapping[str, np.ndarray],
        arrival: Mapping[str, np.ndarray],
        down: Mapping[str, np.ndarray],
        fingerprints: Mapping[str, np.ndarray],
    ) -> dict[str, np.ndarray]:
        """Eqs. 7-8 for every active agent from raw inputs keyed by agent id.

        Reads wave/wait of active SAs, arrival/down of active RAs and the fingerprint of every agent
        in some ``fingerprint_sources``; other keys are ignored.
        """
        return self.observe_pooled(
            _gather(wave, self._sa, self._sizes["wave"], "wave"),
            _gather(wait, self._sa, self._sizes["wait"], "wait"),
            _gather(arrival, self._ra, self._sizes["arrival"], "arrival"),
            _gather(down, self._ra, self._sizes["down"], "down"),
            _gather(fingerprints, self._fp_ids, self._sizes["fingerprint"], "fingerprint"),
        )

    def observe_pooled(
        self, wave: np.ndarray, wait: np.ndarray, arrival: np.ndarray, down: np.ndarray, fingerprint: np.ndarray
    ) -> dict[str, np.ndarray]:
        """:meth:`observe` on inputs already concatenated in pool order (SAs and RAs in agent order,
        fingerprints as :attr:`fingerprint_slices`): the env's per-step path, with no dict building."""
        c = self.coefficients
        for kind, arr in (("wave", wave), ("wait", wait), ("arrival", arrival), ("down", down), ("fingerprint", fingerprint)):
            if arr.shape[0] != self._sizes[kind]:
                raise ValueError(f"observe: '{kind}' inputs hold {arr.shape[0]} values, expected {self._sizes[kind]}")
        lo, hi = c.state_clip
        states = np.concatenate([wave, wait, arrival, down], dtype=np.float64)
        states /= self._norm
        np.clip(states, lo, hi, out=states)
        gathered = np.concatenate([states, fingerprint]).astype(np.float32)[self._all_index]
        # The slices are views of one fresh buffer; no two overlap, so no agent sees another's edits.
        return dict(zip(self.agents, [gathered[sl] for sl in self._obs_slices]))

    def rewards(self, local: Mapping[str, float]) -> dict[str, float]:
        """Eqs. 9-12: shared, normalised (by the receiver's factor), clipped reward of each active agent
        from raw local rewards."""
        try:
            raw = np.array([local[a] for a in self.agents], dtype=np.float64)
        except KeyError as e:
            raise ValueError(f"rewards: no local reward for active agent {e.args[0]!r}") from None
        return dict(zip(self.agents, self.rewards_pooled(raw).tolist()))

    def rewards_pooled(self, raw: np.ndarray) -> np.ndarray:
        """:meth:`rewards` on raw local rewards in agent order."""
        lo, hi = self.coefficients.reward_clip
        return np.clip(self._weights @ raw, lo, hi)
