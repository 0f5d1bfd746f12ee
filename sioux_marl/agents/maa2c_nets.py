"""What MAA2C trains, built from its :class:`~sioux_marl.agents.maa2c_args.Args`: the device, the
nets, the optimiser and the entropy coefficients; restored from a checkpoint to go on training
(:func:`resume_state`), or loaded as a policy (:func:`load_policy`).

The training loop that uses them is :mod:`~sioux_marl.agents.maa2c`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import torch

import sioux_marl
from sioux_marl.agents.checkpoints import load_checkpoint, why
from sioux_marl.agents.evaluation import MAA2CPolicy
from sioux_marl.agents.inputs import Inputs
from sioux_marl.agents.maa2c_args import Args
from sioux_marl.agents.networks import ActorCritic
from sioux_marl.errors import ConfigError, RunDirError
from sioux_marl.scenario.model import agent_kind


def torch_device(args: Args) -> torch.device:
    """``args.device`` on this machine; a CUDA device that torch cannot use is a ConfigError."""
    device = torch.device(args.device)
    if device.type == "cuda":
        count = torch.cuda.device_count() if torch.cuda.is_available() else 0
        if (device.index or 0) >= count:
            reason = (
                (
                    "torch sees no CUDA GPU here (torch.cuda.is_available() is False; the CPU build of torch, which the "
                    "README's set-up installs, has none)"
                )
                if count == 0
                else f"this machine has {count} CUDA device(s)"
            )
            raise ConfigError("device", args.device, f"'cpu', or a CUDA device torch can use: {reason}")
    return device


def build_model(args: Args, agents: list[str], layout, action_spaces, device: torch.device | str = "cpu") -> ActorCritic:
    """The nets, initialised on the CPU from the run seed (the same weights whatever ``device``), then moved there."""
    torch.manual_seed(args.seed)
    hidden = {"signal": args.signal_hidden, "route": args.route_hidden}
    return ActorCritic(Inputs(agents, layout).layouts, [action_spaces[a].n for a in agents], hidden, args.lstm_size).to(device)


class Learner(NamedTuple):
    """What a run learns with: the input packer, the nets, their optimiser, the action-sampling RNG
    and the agents' entropy coefficients (the arguments of ``maa2c.run_episode`` besides the envs)."""

    inputs: Inputs
    model: ActorCritic
    optimizer: torch.optim.Adam
    rng: np.random.Generator
    beta: torch.Tensor


def learner(args: Args, agents: list[str], layout, action_spaces, device: torch.device | str = "cpu") -> Learner:
    """A run's initial :class:`Learner` (the nets from the run seed, the RNG seeded by it)."""
    model = build_model(args, agents, layout, action_spaces, device)
    return Learner(
        Inputs(agents, layout, action_spaces),
        model,
        build_optimizer(args, model),
        np.random.default_rng(args.seed),
        entropy_coefs(args, agents, device),
    )


def model_for(nets: Args, env_config: dict[str, Any]) -> tuple[ActorCritic, list[str]]:
    """The nets ``nets`` sets, freshly initialised, for the agents of its scenario and mode in the env
    ``env_config`` makes (built, not reset: no SUMO starts), and those agents."""
    env = sioux_marl.parallel_env(nets.scenario, mode=nets.mode, **env_config)
    return build_model(nets, env.possible_agents, env.observation_layout, env.action_spaces), env.possible_agents


def build_optimizer(args: Args, model: ActorCritic) -> torch.optim.Adam:
    """One Adam over the stacked weights: being elementwise, it is exactly one Adam per agent net.
    The fused kernel makes no temporaries: over 14 M parameters the default loop's fresh buffers
    cost more than the arithmetic."""
    return torch.optim.Adam(
        [{"params": model.policy.parameters(), "lr": args.lr_policy}, {"params": model.value.parameters(), "lr": args.lr_value}],
        betas=args.adam_betas,
        eps=args.adam_eps,
        fused=True,
    )


def entropy_coefs(args: Args, agents: list[str], device: torch.device | str = "cpu") -> torch.Tensor:
    """Each agent's entropy coefficient ``beta_en`` (Eq. 16): ``entropy_signal`` or ``entropy_route``."""
    return torch.tensor([args.entropy_signal if agent_kind(a) == "signal" else args.entropy_route for a in agents], device=device)


def resume_state(
    state: dict[str, Any], args: Args, model: ActorCritic, optimizer, rng: np.random.Generator, path: Path | str = "checkpoint"
) -> tuple[int, int, float]:
    """Load a checkpoint (read from ``path``, named in errors) into model, optimiser and RNGs;
    returns its episode, step and wall time."""
    saved = Args.from_dict(state["args"])
    changed = saved.differs(args)
    if changed:
        raise RunDirError(
            path,
            "was trained with other settings than this resume asks for: "
            + ", ".join(f"{k} = {getattr(saved, k)!r} (asked: {getattr(args, k)!r})" for k in changed),
            "resume with the run's own settings (args.json), or train a new run with --out",
        )
    try:
        model.load_state_dict(state["model"])
        optimizer.load_state_dict(state["optimizer"])
        torch.set_rng_state(state["torch_rng"])
        rng.bit_generator.state = state["numpy_rng"]
    except (RuntimeError, ValueError, TypeError, KeyError) as exc:  # what torch and numpy raise for states of another shape
        raise RunDirError(
            path,
            f"holds state that does not fit its own settings' nets, optimiser or RNGs ({why(exc)})",
            "restore it, or start the run anew with --overwrite",
        ) from None
    return state["episode"], state["global_step"], state["wall_s"]


def load_policy(run_dir: str | Path, greedy: bool = True) -> MAA2CPolicy:
    """The policy saved in ``run_dir/checkpoint.pt`` (greedy: argmax actions; else sampled), or in
    ``checkpoint.prev.pt`` where that one is unreadable (RecoveryWarning; neither: RunDirError). A
    checkpoint of another env version or scenario hash is refused (EnvVersionError): its nets fit another task."""
    state, path = load_checkpoint(run_dir)  # checks the identity before any env is built
    args = Args.from_dict(state["args"])
    model, agents = model_for(args, args.env_config())
    try:
        model.load_state_dict(state["model"])
    except (RuntimeError, TypeError, KeyError) as exc:  # tensors of other shapes or names
        raise RunDirError(
            path, f"holds nets that do not fit its own settings ({why(exc)})", "restore it from a backup, or train the run anew"
        ) from None
    return MAA2CPolicy(
        model,
        agents,
        greedy,
        mode=args.mode,
        scenario=args.scenario,
        env_config=args.env_config(),
        trained_steps=int(state["global_step"]),
        train_seed=args.seed,
        trained_wall_s=float(state["wall_s"]),
    )
