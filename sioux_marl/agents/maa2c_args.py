"""The settings of a MAA2C training run (:class:`Args`), validated; defaults are the paper's.

Kept apart from :mod:`~sioux_marl.agents.maa2c` (which re-exports ``Args``) so that the trainer
reads top to bottom. Every field is documented once, in the docstring under its declaration: the
API reference renders it, and ``sioux-marl train --help`` shows it as the option's help
(:mod:`~sioux_marl.agents.field_docs`).
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sioux_marl.agents import PRECISIONS
from sioux_marl.envs.config import MODES
from sioux_marl.envs.vector import STEP_TIMEOUT_S
from sioux_marl.envs.worker import allowed_cpus
from sioux_marl.errors import ConfigError, RunDirError

RUN_SEEDS, EPISODE_SEEDS = 1_000, 10_000  # run seeds 0..999; 10 000 distinct episode seeds per run, all < 10**7
# Fields a resumed run may change; every other one shapes the run and must match the checkpoint.
RESUMABLE = (
    "total_steps",
    "checkpoint_every",
    "out",
    "resume",
    "tensorboard",
    "progress",
    "eval_episodes",
    "greedy_eval",
    "start_method",
    "pin_cpus",
    "overwrite",
    "step_timeout_s",
    "worker_retries",
    "time_limit_s",
)


@dataclass
class Args:
    """Every setting of a training run; defaults are the paper's (§5.1.2, Table B.3)."""

    scenario: str = "sioux_falls"
    """Bundled scenario name (``sioux_falls``, ``paper_example``) or a scenario folder."""
    mode: str = "joint"
    """``joint`` (SAs and RAs), ``signal`` (SAs only) or ``routing`` (RAs only, fixed-time signals)."""
    total_steps: int = 500_000
    """Control steps to train, summed over envs; training ends with the episode that reaches them."""
    seed: int = 0
    """Run seed, 0-999: it seeds the nets' initialisation, the action sampling and the training episodes' env seeds."""
    n_envs: int = 1
    """Envs stepped in parallel, one worker process each; 1 runs in-process (the paper's schedule)."""
    pipeline: bool = True
    """With ``n_envs >= 2``, the nets act for one half of the envs while the other half steps, so the
    cores are not left idle while the nets act or the slowest worker finishes; False: all envs step,
    then the nets act for all. Same random draws, so the same run up to the floating-point rounding
    of forwards batched over fewer envs."""
    n_steps: int = 144
    """Control steps per batch ``n``; a batch also ends at an episode end."""
    update_per_env: bool = True
    """One Adam step per env's batch, one env after the other (the paper's count of updates per
    control step at any ``n_envs``: ≈ 3 470 over 500 000 steps); False: one step over all envs'
    batches together (``n_envs`` times fewer updates; the schedule of sioux_marl_v0)."""
    gamma: float = 0.99
    """Discount factor."""
    lr_policy: float = 2.5e-4
    """Adam learning rate of the policy nets."""
    lr_value: float = 2.5e-4
    """Adam learning rate of the value nets."""
    adam_betas: tuple[float, float] = (0.9, 0.999)
    """Adam's exponential decay rates of the first and second moment estimates."""
    adam_eps: float = 1e-8
    """Adam's epsilon."""
    entropy_signal: float = 0.05
    """Entropy coefficient ``beta_en`` of the signal agents."""
    entropy_route: float = 0.01
    """Entropy coefficient ``beta_en`` of the routing agents."""
    max_grad_norm: float = 30.0
    """Gradient-norm threshold, applied to each agent's policy net and value net separately."""
    signal_hidden: tuple[int, int, int, int] = (140, 60, 50, 70)
    """SA FC widths for the wave, wait, arrival and fingerprint blocks (FC1-FC4)."""
    route_hidden: tuple[int, int, int, int] = (20, 70, 200, 50)
    """RA FC widths for the arrival, down, wave and fingerprint blocks (FC1-FC4)."""
    lstm_size: int = 128
    """LSTM units of every net."""
    horizon_s: int | None = None
    """Episode length (s, a multiple of the 5 s control step); None: the scenario's (3600)."""
    env: dict[str, Any] = field(default_factory=dict)
    """Further env settings (:func:`sioux_marl.parallel_env`), e.g. ``{"compliance": 0.7}``."""
    checkpoint_every: int = 10
    """Write ``out/checkpoint.pt`` every this many episodes, and at the end."""
    out: str = "runs/maa2c"
    """Run directory."""
    resume: str | None = None
    """Run directory to continue from its checkpoint (it is then the run directory)."""
    overwrite: bool = False
    """A fresh run onto a directory that holds a run (``args.json``, ``checkpoint.pt``,
    ``checkpoint.prev.pt`` or ``progress.csv``) first removes that run's files (only those a run
    writes); False refuses it (:class:`~sioux_marl.errors.RunDirError`). Not with ``resume``. Acts
    once, at the start: the run records False."""
    step_timeout_s: float | None = STEP_TIMEOUT_S
    """Seconds an env worker may take to answer one call (a step, a reset) before it is taken as
    hung, killed and handled as dead (see ``worker_retries``); None: wait for ever. The default is
    far above a step of Sioux Falls (well under 1 s) or a reset (SUMO's start, seconds), so only a
    stuck worker trips it. Workers only: with ``n_envs=1`` the env runs in this process."""
    worker_retries: int = 3
    """Times a run may restart after an env worker died or hung: it restores the last checkpoint
    (or starts over before the first) and goes on, so the finished run is the one an uninterrupted
    run gives; each restart warns (:class:`~sioux_marl.errors.RecoveryWarning`). 0: the first dead
    worker ends the run (:class:`~sioux_marl.errors.EnvWorkerError`)."""
    time_limit_s: float | None = None
    """Wall-clock seconds this call may train (a batch job's time limit): it stops with a checkpoint,
    as on SIGTERM (:class:`~sioux_marl.errors.TrainingStopped`), at the end of the first round of
    episodes after which another round as long as that one would end past the limit; at least one
    round is trained. None: no limit. Acts for this call only: the run records None, so a resume
    has no limit unless given one."""
    tensorboard: bool | None = None
    """Log to ``out/tb/``: True requires tensorboard, None uses it if installed, False never."""
    progress: bool = True
    """Show a progress bar."""
    eval_episodes: int = 0
    """After training, evaluate on this many held-out seeds into ``out/evaluation.{json,md}``."""
    greedy_eval: bool = True
    """That evaluation takes argmax actions (False: samples)."""
    start_method: str = "spawn"
    """multiprocessing start method of the env workers."""
    pin_cpus: bool = False
    """Pin env worker i to this process's i-th allowed CPU (cycling; see
    :class:`~sioux_marl.envs.vector.VectorEnv`). Only scheduling: the run is the same either way;
    on 2 cores it measured no faster. Two pinned runs on one machine need disjoint CPU sets."""
    precision: str = "float32"
    """Arithmetic of the training forward/backward: ``float32``, or ``bfloat16`` for the FC layers and
    the LSTM input projection (mixed precision: float32 weights, recurrence, losses and Adam; CPUs
    with AMX run these GEMMs several times faster). Acting always runs in float32."""
    torch_threads: int = 1
    """Intra-op threads of the nets; 0: every core this process may use. One is the default because
    runs are trained side by side: each with every core, two runs on 2 cores took 3.6 times as long
    per episode as one alone, and one thread each trains as fast as every core for one run of one
    env (the nets are small; ``benchmarks.side_by_side`` measures it). With ``n_envs >= 2`` on a
    machine of its own a run may gain from more: A2C is synchronous (the env workers wait while the
    nets learn), so updates can have the cores to themselves. A resume is bit-exact with the same
    thread count, so it keeps the run's own."""
    device: str = "cpu"
    """Torch device of the nets: ``cpu``, ``cuda`` or ``cuda:N`` (needs a CUDA build of torch and a
    GPU; the README's set-up installs the CPU build). The env workers, the action sampling (numpy's
    generator, so the draws are the same on any device) and the rewards stay on the CPU; checkpoints
    load on any device, and evaluation runs on the CPU. Part of the run: a resume keeps it."""

    def __post_init__(self) -> None:
        for name in ("signal_hidden", "route_hidden", "adam_betas"):
            if isinstance(getattr(self, name), list):  # as JSON gives them back
                setattr(self, name, tuple(getattr(self, name)))
        inf = float("inf")

        def integer(v: Any, lo: int) -> bool:
            return isinstance(v, int) and not isinstance(v, bool) and v >= lo

        def real(v: Any, lo: float, hi: float = inf, open_lo: bool = False) -> bool:
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                return False
            return (v > lo if open_lo else v >= lo) and v <= hi

        def tuple_of(v: Any, n: int, ok) -> bool:
            return isinstance(v, tuple) and len(v) == n and all(ok(x) for x in v)

        checks = [
            ("mode", self.mode in MODES, f"one of {MODES}"),
            ("precision", self.precision in PRECISIONS, f"one of {PRECISIONS}"),
            (
                "device",
                isinstance(self.device, str) and re.fullmatch(r"cpu|cuda(:\d+)?", self.device) is not None,
                "'cpu', 'cuda' or 'cuda:N'",
            ),
            ("scenario", isinstance(self.scenario, str) and bool(self.scenario), "a scenario name or folder"),
            *(
                (n, integer(getattr(self, n), lo), f"an integer >= {lo}")
                for n, lo in (
                    ("total_steps", 1),
                    ("n_envs", 1),
                    ("n_steps", 1),
                    ("lstm_size", 1),
                    ("checkpoint_every", 1),
                    ("eval_episodes", 0),
                    ("torch_threads", 0),
                    ("worker_retries", 0),
                )
            ),
            ("seed", integer(self.seed, 0) and self.seed < RUN_SEEDS, f"an integer in [0, {RUN_SEEDS - 1}]"),
            ("gamma", real(self.gamma, 0.0, 1.0), "a number in [0, 1]"),
            *(
                (n, real(getattr(self, n), 0.0, open_lo=True), "a finite number > 0")
                for n in ("lr_policy", "lr_value", "adam_eps", "max_grad_norm")
            ),
            *((n, real(getattr(self, n), 0.0), "a finite number >= 0") for n in ("entropy_signal", "entropy_route")),
            ("adam_betas", tuple_of(self.adam_betas, 2, lambda b: real(b, 0.0, 1.0) and b < 1), "two numbers in [0, 1)"),
            *(
                (n, tuple_of(getattr(self, n), 4, lambda w: integer(w, 1)), "four integers >= 1")
                for n in ("signal_hidden", "route_hidden")
            ),
            ("horizon_s", self.horizon_s is None or integer(self.horizon_s, 1), "None or an integer >= 1 (s)"),
            (
                "time_limit_s",
                self.time_limit_s is None or real(self.time_limit_s, 0.0, open_lo=True),
                "None or a finite number > 0 (s)",
            ),
            (
                "env",
                isinstance(self.env, dict) and not {"mode", "horizon_s"} & set(self.env),
                "a dict of env settings other than mode and horizon_s (Args fields)",
            ),
            ("tensorboard", self.tensorboard in (None, True, False), "None, True or False"),
            *(
                (n, isinstance(getattr(self, n), bool), "True or False")
                for n in ("pipeline", "pin_cpus", "update_per_env", "overwrite")
            ),
            ("overwrite", not (self.overwrite and self.resume), "False with resume (a resumed run keeps its files)"),
            (
                "step_timeout_s",
                self.step_timeout_s is None or real(self.step_timeout_s, 0.0, open_lo=True),
                "None or a finite number > 0 (s)",
            ),
        ]
        for name, ok, allowed in checks:
            if not ok:
                raise ConfigError(name, getattr(self, name), allowed)

    @property
    def threads(self) -> int:
        """``torch_threads`` resolved on this machine."""
        if self.torch_threads:
            return self.torch_threads
        return len(allowed_cpus())

    def env_config(self) -> dict[str, Any]:
        """Keyword arguments of :func:`sioux_marl.parallel_env` besides scenario and mode."""
        return {**self.env, **({} if self.horizon_s is None else {"horizon_s": self.horizon_s})}

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    def differs(self, other: Args, ignore: tuple[str, ...] = RESUMABLE) -> list[str]:
        """The fields, besides ``ignore``, in which ``other`` has another value (by default: the
        settings that make a run what it is, which a resume may not change)."""
        names = (f.name for f in dataclasses.fields(self) if f.name not in ignore)
        return [n for n in names if getattr(self, n) != getattr(other, n)]

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Args:
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ConfigError(unknown[0], data[unknown[0]], f"a field of Args: {sorted(known)}")
        # Runs saved before ``pipeline`` (``update_per_env``) existed stepped all envs together (made one
        # update over all envs): resume them that way.
        return cls(**{"pipeline": False, "update_per_env": False, **data})

    @classmethod
    def load(cls, run_dir: str | Path) -> Args:
        """The Args a run was started with (its ``args.json``); one that is not valid JSON of Args is a
        :class:`~sioux_marl.errors.RunDirError` naming the file and what is wrong."""
        path = Path(run_dir) / "args.json"
        if not path.is_file():
            raise ConfigError("run_dir", str(run_dir), "a training run directory holding args.json and checkpoint.pt")
        fix = "restore it (the checkpoint records the same settings under 'args'), or start the run anew with --overwrite"
        try:
            data = json.loads(path.read_text())
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise RunDirError(path, f"is not valid JSON ({exc})", fix) from None
        if not isinstance(data, dict):
            raise RunDirError(path, f"holds a JSON {type(data).__name__}, not an object of training settings", fix)
        try:
            return cls.from_dict(data)
        except (ConfigError, TypeError) as exc:
            raise RunDirError(path, f"records invalid training settings ({exc})", fix) from None
