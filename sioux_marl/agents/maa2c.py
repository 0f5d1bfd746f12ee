"""MAA2C (§4.2, the paper's pseudo-code): the bundled trainer, to be read top to bottom.

    from sioux_marl.agents.maa2c import Args, train
    run_dir = train(Args(scenario="sioux_falls", mode="joint", total_steps=500_000, out="runs/joint"))

Settings: :class:`Args` (:mod:`~sioux_marl.agents.maa2c_args`, every field documented there).
Every agent has its own policy and value net (:mod:`~sioux_marl.agents.networks`, stacked so that
the 58 nets run as a handful of batched ops). The loop, per env of a :class:`VectorEnv`:

1. roll out ``n_steps`` (144) control steps with the policy nets, carrying their LSTM state and
   passing every agent's action probabilities to the env as next step's fingerprints (§4.1);
   a batch ends early at the episode's end, so an update never mixes two episodes;
2. per env (``update_per_env``, the paper's count: one update per 144-step batch of each env, so
   ≈ 3 470 updates over 500 000 steps at any ``n_envs``), re-run its batch's inputs through policy
   *and* value nets from the LSTM states stored at batch start (truncated BPTT over the batch),
   bootstrap with ``V(s_{t_B})`` and take one Adam step on Eqs. 13-16; the first env's update sees
   the rollout's weights, the later ones weights up to ``n_envs - 1`` steps newer (``update_per_env
   = False``: one step over all envs' batches together, ``n_envs`` times fewer updates);
   the episode's time-limit end is a *truncation*, so the last batch bootstraps with the value of
   the final observation, not zero (the traffic goes on; only the simulation stops);
3. at the episode end log, maybe checkpoint, reset the envs and the LSTM states.

Speed: with ``n_envs >= 2`` the envs run in two halves (``pipeline``): while one half steps, the
nets act for the other, so neither the nets nor the slowest worker leave a core idle. The env
workers wait while the nets learn (A2C is synchronous), so updates use every core
(``torch_threads``) and acting the cores the workers leave free; Adam is the fused kernel;
``precision="bfloat16"`` runs the training pass's FC layers and LSTM input projections in bfloat16
(mixed precision, float32 weights and recurrence), which CPUs with AMX do several times faster.
``device="cuda"`` puts the nets (acting and updates) on a GPU and leaves the CPU cores to the env
workers; the sampling stays numpy's, so a GPU run draws what a CPU run draws.

Training runs whole episodes: it stops at the end of the episode in which ``total_steps`` control
steps (summed over envs) are reached — 695 episodes for the paper's 500 000 steps.
Training seeds: episode k (counted over all envs) runs with env seed ``1000 * (k mod 10**4) + seed``
(:func:`train_seed`); evaluation uses ``10**7 + i`` (:data:`~sioux_marl.benchmark.protocol.EVAL_SEED_BASE`),
never seen in training. With ``n_envs=1`` the schedule is the paper's: one env, 144-step batches, 5 per episode;
with more envs ``update_per_env`` keeps the paper's number of updates per control step.

Outputs in ``out``: ``args.json``; ``env.json`` (the env id and scenario hash trained on);
``progress.csv`` (one row per episode); ``tb/`` (TensorBoard); ``checkpoint.pt`` (model, optimiser, Args,
counters, RNG states; written atomically)
and ``checkpoint.prev.pt`` (the one before, the fallback should the newest be unreadable). ``resume``
continues a run bit for bit as if it had never stopped. A fresh run refuses a directory that holds
a run, unless ``overwrite`` (:func:`~sioux_marl.agents.rundir.claim_run_dir`).

Faults (:mod:`~sioux_marl.agents.rundir` for the files): SIGTERM or SIGINT stop training at the
end of the current round of episodes (one per env: checkpoints are only consistent at episode
ends), with a checkpoint, raising :class:`~sioux_marl.errors.TrainingStopped` (the CLI prints how to
resume and exits 0); a second signal stops at once. An env worker that dies or sends nothing for
``step_timeout_s`` restarts training from the last checkpoint, at most ``worker_retries`` times,
each with a :class:`~sioux_marl.errors.RecoveryWarning`; the finished run is the uninterrupted one.
"""

from __future__ import annotations

import dataclasses
import time
import warnings
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

import sioux_marl
from sioux_marl.agents import a2c
from sioux_marl.agents.evaluation import MAA2CPolicy, policy_about
from sioux_marl.agents.inputs import Inputs
from sioux_marl.agents.maa2c_args import EPISODE_SEEDS, RESUMABLE, RUN_SEEDS, Args
from sioux_marl.agents.networks import ActorCritic
from sioux_marl.agents.rundir import (
    CHECKPOINT,
    PREVIOUS,
    RunLog,
    claim_run_dir,
    load_checkpoint,
    save_checkpoint,
    set_aside_unreadable,
    why,
    write_run_record,
)
from sioux_marl.agents.stop import StopSignals, WorkerLost
from sioux_marl.agents.vector import VectorEnv
from sioux_marl.benchmark import eval_seeds, evaluate, summarise, write_report
from sioux_marl.errors import ConfigError, EnvWorkerError, RecoveryWarning, RunDirError, TrainingStopped


def train_seed(seed: int, episode: int) -> int:
    """Env seed of training episode ``episode`` (counted over all envs) of run seed ``seed``.

    ``1000 * (episode mod 10 000) + seed``: distinct over a run's first 10 000 episodes, never shared
    by two run seeds, always below EVAL_SEED_BASE = 10**7 (evaluation seeds are 10**7 + i).
    """
    return RUN_SEEDS * (episode % EPISODE_SEEDS) + seed


def build_model(args: Args, agents: list[str], layout, action_spaces, device: torch.device | str = "cpu") -> ActorCritic:
    """The nets, initialised on the CPU from the run seed (the same weights whatever ``device``), then moved there."""
    torch.manual_seed(args.seed)
    hidden = {"signal": args.signal_hidden, "route": args.route_hidden}
    return ActorCritic(Inputs(agents, layout).layouts, [action_spaces[a].n for a in agents], hidden, args.lstm_size).to(device)


def torch_device(args: Args) -> torch.device:
    """``args.device`` on this machine; a CUDA device that torch cannot use is a ConfigError."""
    device = torch.device(args.device)
    if device.type == "cuda":
        count = torch.cuda.device_count() if torch.cuda.is_available() else 0
        if (device.index or 0) >= count:
            why = (
                (
                    "torch sees no CUDA GPU here (torch.cuda.is_available() is False; the CPU build of torch, which the "
                    "README's set-up installs, has none)"
                )
                if count == 0
                else f"this machine has {count} CUDA device(s)"
            )
            raise ConfigError("device", args.device, f"'cpu', or a CUDA device torch can use: {why}")
    return device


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
    return torch.tensor([args.entropy_signal if a.startswith("signal_") else args.entropy_route for a in agents], device=device)


def batch_losses(model: ActorCritic, args: Args, batch: dict, beta: torch.Tensor):
    """Eqs. 13-16 over one batch: each net's policy and value loss (n_agents,), the log-probabilities
    (T, agents, envs, actions) and the value LSTM's state after the batch."""
    logits, values, _, value_state = model(batch["x"], batch["policy_state"], batch["value_state"], args.precision == "bfloat16")
    with torch.no_grad():
        boot, _ = model.evaluate(batch["x_next"], value_state)
        boot = boot[:, 0] * (0.0 if batch["terminal"] else 1.0)  # truncation: bootstrap with V(final obs)
    values = values.transpose(0, 1)  # (T, agents, envs), time first as in a2c.py
    log_probs = a2c.masked_log_probs(logits.transpose(0, 1))
    returns = a2c.td_targets(batch["rewards"], boot, args.gamma)
    adv = a2c.advantages(returns, values)
    policy_loss = a2c.policy_loss(log_probs, batch["actions"], adv, beta, reduce_dims=(0, 2))
    value_loss = a2c.value_loss(returns, values, reduce_dims=(0, 2))
    return policy_loss, value_loss, log_probs, value_state


def update(model: ActorCritic, optimizer: torch.optim.Optimizer, args: Args, batch: dict, beta: torch.Tensor):
    """One Adam step on Eqs. 13-16 for every agent's nets; returns the new value-LSTM state and stats."""
    policy_loss, value_loss, log_probs, value_state = batch_losses(model, args, batch, beta)
    optimizer.zero_grad(set_to_none=True)
    (policy_loss.sum() + value_loss.sum()).backward()
    for tower in (model.policy, model.value):  # each agent's policy net and value net on its own
        a2c.clip_grad_norm_per_net_(tower.agent_params(), model.n_agents, args.max_grad_norm)
    optimizer.step()
    stats = {
        "policy_loss": policy_loss.mean().item(),
        "value_loss": value_loss.mean().item(),
        "entropy": a2c.entropy(log_probs.detach()).mean().item(),
    }
    return tuple(s.detach() for s in value_state), stats


def env_batch(batch: dict, envs: slice) -> dict:
    """The part of ``batch`` that belongs to ``envs`` (inputs, actions and rewards hold envs in dim 2,
    LSTM states in dim 1)."""
    return {
        "x": {k: v[:, :, envs] for k, v in batch["x"].items()},
        "x_next": {k: v[:, :, envs] for k, v in batch["x_next"].items()},
        "policy_state": tuple(s[:, envs] for s in batch["policy_state"]),
        "value_state": tuple(s[:, envs] for s in batch["value_state"]),
        "actions": batch["actions"][:, :, envs],
        "rewards": batch["rewards"][:, :, envs],
        "terminal": batch["terminal"],
    }


def env_groups(n_envs: int, pipeline: bool) -> list[slice]:
    """The envs the nets act for together: all, or (pipelining) two halves, one stepping while the
    nets act for the other."""
    if not pipeline or n_envs == 1:
        return [slice(0, n_envs)]
    half = (n_envs + 1) // 2
    return [slice(0, half), slice(half, n_envs)]


def run_episode(
    vec: VectorEnv,
    model: ActorCritic,
    optimizer,
    args: Args,
    inputs: Inputs,
    rng: np.random.Generator,
    beta: torch.Tensor,
    seeds: list[int],
) -> tuple[np.ndarray, list[dict]]:
    """Train through one episode of every env; returns per-env, per-agent summed local rewards and stats.

    Each control step, for each env group in turn: collect the group's previous step, act, start its
    next step (``VectorEnv.step_async``). With two groups one steps while the nets act for the other.
    """
    agents, n_envs, n_max = vec.possible_agents, vec.n_envs, model.action_mask.shape[1]
    device = model.action_mask.device  # the nets' (Args.device); envs, sampling and rewards stay on the CPU
    groups = env_groups(n_envs, args.pipeline)
    members = [range(g.start, g.stop) for g in groups]  # the same groups as env indices, for the VectorEnv
    # Updates have every core (the env workers wait); acting only those the workers leave free, as
    # idle OpenMP threads spin and would take CPU from the workers while they step.
    act_threads = args.threads if n_envs == 1 else max(1, args.threads - n_envs)
    obs, _ = vec.reset(seeds)
    zero = model.zero_state(n_envs)  # LSTM memory starts empty each episode
    policy_state, value_state = [tuple(s[:, g] for s in zero) for g in groups], zero
    local = np.zeros((n_envs, len(agents)))
    ended, terminated = np.zeros(n_envs, dtype=bool), np.zeros(n_envs, dtype=bool)
    stats = []
    while not ended.any():
        batch = {"policy_state": tuple(torch.cat(part, dim=1) for part in zip(*policy_state)), "value_state": value_state}
        xs: list[list[dict[str, torch.Tensor]]] = []  # per step, per group
        actions = np.zeros((args.n_steps, len(agents), n_envs), dtype=np.int64)
        rewards = np.zeros((args.n_steps, n_envs, len(agents)))

        def collect(k: int, t: int) -> None:  # the results of step t of the envs of group k
            g = groups[k]
            obs[g], rew, terms, truncs, infos = vec.step_wait(members[k])
            rewards[t, g] = [[r[a] for a in agents] for r in rew]
            local[g] += [[info[a]["local_reward"] for a in agents] for info in infos]
            ended[g] = [all(te.values()) or all(tr.values()) for te, tr in zip(terms, truncs)]
            terminated[g] = [all(te.values()) for te in terms]

        torch.set_num_threads(act_threads)
        with torch.no_grad():
            while True:
                t, parts, noise = len(xs), [], None
                for k, g in enumerate(groups):
                    if t:
                        collect(k, t - 1)
                    if t == args.n_steps or ended[g].any():  # a batch also ends at the episode's end
                        continue
                    if noise is None:  # one draw for all envs: the same as without groups
                        noise = rng.gumbel(size=(len(agents), n_envs, n_max))
                    x = inputs.pack(obs[g], device)
                    logits, policy_state[k] = model.act(x, policy_state[k])
                    act, probs = a2c.select_actions(logits[:, 0], None, greedy=False, noise=noise[:, g])
                    vec.step_async(inputs.actions(act), inputs.fingerprints(probs), envs=members[k])
                    actions[t, :, g] = act
                    parts.append(x)
                if ended.any() and not ended.all():
                    raise RuntimeError(
                        f"envs {np.flatnonzero(ended).tolist()} ended before the others: the envs of a "
                        "VectorEnv must run episodes of one length"
                    )
                if not parts:
                    break
                xs.append(parts)
        steps = len(xs)
        batch["terminal"] = bool(terminated.all())  # truncation: bootstrap with V(final obs)
        batch["x"] = {kind: torch.cat([torch.cat([x[kind] for x in step], dim=2) for step in xs], dim=1) for kind in xs[0][0]}
        batch["x_next"] = inputs.pack(obs, device)
        batch["actions"] = torch.as_tensor(actions[:steps], device=device)
        batch["rewards"] = torch.as_tensor(rewards[:steps], dtype=torch.float32, device=device).transpose(1, 2)
        torch.set_num_threads(args.threads)
        parts = [slice(e, e + 1) for e in range(n_envs)] if args.update_per_env else [slice(0, n_envs)]
        states = []
        for envs in parts:
            state, s = update(model, optimizer, args, env_batch(batch, envs), beta)
            states.append(state)
            stats.append(s)
        value_state = tuple(torch.cat(part, dim=1) for part in zip(*states))
    return local, stats


def resume_state(
    state: dict[str, Any], args: Args, model: ActorCritic, optimizer, rng: np.random.Generator, path: Path | str = "checkpoint"
) -> tuple[int, int, float]:
    """Load a checkpoint (read from ``path``, named in errors) into model, optimiser and RNGs;
    returns its episode, step and wall time."""
    saved = Args.from_dict(state["args"])
    changed = [
        f.name for f in dataclasses.fields(Args) if f.name not in RESUMABLE and getattr(saved, f.name) != getattr(args, f.name)
    ]
    if changed:
        raise ConfigError("resume", args.resume, f"the run's own settings; these differ from its checkpoint: {changed}")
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


def train(args: Args) -> Path:
    """Train MAA2C as ``args`` says (or continue ``args.resume``); returns the run directory.

    A fresh run refuses a directory that holds a run unless ``args.overwrite`` (RunDirError). SIGTERM
    or SIGINT stop it at the end of the current round of episodes with a checkpoint, raising
    :class:`~sioux_marl.errors.TrainingStopped` (see :class:`~sioux_marl.agents.stop.StopSignals`). A dead or hung env worker
    restarts it from its last checkpoint, up to ``args.worker_retries`` times (RecoveryWarning each).
    """
    torch.set_num_threads(args.threads)
    device = torch_device(args)  # an unusable device fails before any worker starts
    out = Path(args.resume or args.out)
    checkpoint, source = load_checkpoint(out) if args.resume else (None, None)  # a bad run dir fails before any worker starts
    if not args.resume and not args.overwrite:
        claim_run_dir(out, overwrite=False)  # an existing run is refused before any worker starts
    # overwrite acts once, when the run starts: its record says False, so that neither a restart nor
    # a copy of its Args (Args.load) clears the directory again
    overwrite, args = args.overwrite, dataclasses.replace(args, overwrite=False)
    make_env = partial(sioux_marl.parallel_env, args.scenario, mode=args.mode, **args.env_config())
    restarts, fresh = 0, not args.resume
    with StopSignals() as stop:
        while True:
            try:
                episode, step = _train_run(args, out, make_env, device, checkpoint, source, fresh, overwrite, stop)
                break
            except WorkerLost as lost:
                on_disk = (out / CHECKPOINT).is_file() or (out / PREVIOUS).is_file()
                checkpoint, source = load_checkpoint(out) if on_disk else (None, None)
                episode, step = (checkpoint["episode"], checkpoint["global_step"]) if checkpoint else (0, 0)
                if stop.name is not None:  # asked to stop anyway: what is on disk is where it stops
                    raise TrainingStopped(str(out), episode, step, stop.name, saved=False) from lost.error
                restarts += 1
                if restarts > args.worker_retries:
                    lost.error.add_note(
                        f"the run gave up after {args.worker_retries} restart(s) (worker_retries); its last "
                        f"checkpoint stands: resume with 'sioux-marl train --resume {out}'"
                    )
                    raise lost.error from None
                since = f"its last checkpoint, at episode {episode}" if checkpoint else "the start (no checkpoint yet)"
                warnings.warn(
                    f"{lost.error}; restart {restarts} of at most {args.worker_retries} (worker_retries): training goes "
                    f"on from {since}",
                    RecoveryWarning,
                    stacklevel=2,
                )
                fresh = False
    if stop.name is not None and args.eval_episodes:  # trained to the end, but asked to stop: no evaluation now
        raise TrainingStopped(str(out), episode, step, stop.name)
    if args.eval_episodes:
        policy = load_policy(out, greedy=args.greedy_eval)
        results = evaluate(policy, make_env, eval_seeds(args.eval_episodes))
        write_report(
            summarise(results),
            out / "evaluation.json",
            results,
            title=f"MAA2C, {args.mode} control, {args.scenario}",
            label=f"maa2c {args.mode}",
            about=policy_about(policy, out),
        )
    return out


def _train_run(
    args: Args,
    out: Path,
    make_env,
    device: torch.device,
    checkpoint: dict | None,
    source: Path | None,
    fresh: bool,
    overwrite: bool,
    stop: StopSignals,
) -> tuple[int, int]:
    """Build the envs and nets, from ``checkpoint`` where given (else the run's initial state), and
    train to ``args.total_steps``; returns the episode and step reached. ``fresh``: a new run, whose
    directory is claimed (cleared first with ``overwrite``) and recorded first."""
    vec = VectorEnv(make_env, args.n_envs, args.start_method, args.pin_cpus, args.step_timeout_s)
    try:
        agents = vec.possible_agents
        inputs = Inputs(agents, vec.observation_layout, vec.action_spaces)
        model = build_model(args, agents, vec.observation_layout, vec.action_spaces, device)
        optimizer = build_optimizer(args, model)
        rng = np.random.default_rng(args.seed)
        beta = entropy_coefs(args, agents, device)
        if checkpoint:
            episode, step, wall = resume_state(checkpoint, args, model, optimizer, rng, source or "checkpoint")
            del checkpoint  # its tensors now live in the model and the optimiser
            if source is not None and source.name == PREVIOUS:
                set_aside_unreadable(out)  # else the next save would rotate the unreadable one over the good one
        else:
            episode, step, wall = 0, 0, 0.0
            if fresh:
                out.mkdir(parents=True, exist_ok=True)
                claim_run_dir(out, overwrite)
                write_run_record(out, args)
        per_episode = vec.config.num_steps * args.n_envs  # control steps of one round of episodes
        rounds = -(-args.total_steps // per_episode)
        log = RunLog(out, agents, episode, args.tensorboard, step)
        bar = tqdm(total=rounds * args.n_envs, initial=episode, unit="ep", disable=not args.progress, dynamic_ncols=True)
        t0 = time.perf_counter() - wall
        try:
            while step < args.total_steps:
                seeds = [train_seed(args.seed, episode + i) for i in range(args.n_envs)]
                try:
                    local, stats = run_episode(vec, model, optimizer, args, inputs, rng, beta, seeds)
                    metrics = vec.episode_metrics()
                except EnvWorkerError as exc:
                    raise WorkerLost(exc) from None
                step += per_episode
                mean_stats = {k: float(np.mean([s[k] for s in stats])) for k in stats[0]}
                for i in range(args.n_envs):
                    log.episode(episode + i, step, local[i], metrics[i], mean_stats, time.perf_counter() - t0)
                episode += args.n_envs
                bar.update(args.n_envs)
                bar.set_postfix(
                    reward=f"{local.sum(1).mean():.4g}",
                    arrived=f"{np.mean([m['arrived'] for m in metrics]):.0f}",
                    delay=f"{np.mean([m['average_delay_s'] for m in metrics]):.1f}",
                )
                if (
                    step >= args.total_steps
                    or stop.name is not None
                    or episode // args.checkpoint_every > (episode - args.n_envs) // args.checkpoint_every
                ):
                    save_checkpoint(out, args, model, optimizer, rng, episode, step, time.perf_counter() - t0)
                if stop.name is not None and step < args.total_steps:
                    raise TrainingStopped(str(out), episode, step, stop.name)
        finally:
            bar.close()
            log.close()
    finally:
        vec.close()
    return episode, step


def load_policy(run_dir: str | Path, greedy: bool = True) -> MAA2CPolicy:
    """The policy saved in ``run_dir/checkpoint.pt`` (greedy: argmax actions; else sampled), or in
    ``checkpoint.prev.pt`` where that one is unreadable (RecoveryWarning; neither: RunDirError). A
    checkpoint of another env version or scenario hash is refused (EnvVersionError): its nets fit another task."""
    state, path = load_checkpoint(run_dir)  # checks the identity before any env is built
    args = Args.from_dict(state["args"])
    env = sioux_marl.parallel_env(args.scenario, mode=args.mode, **args.env_config())  # no reset: no SUMO starts
    model = build_model(args, env.possible_agents, env.observation_layout, env.action_spaces)
    try:
        model.load_state_dict(state["model"])
    except (RuntimeError, TypeError, KeyError) as exc:  # tensors of other shapes or names
        raise RunDirError(
            path, f"holds nets that do not fit its own settings ({why(exc)})", "restore it from a backup, or train the run anew"
        ) from None
    return MAA2CPolicy(
        model,
        env.possible_agents,
        greedy,
        mode=args.mode,
        scenario=args.scenario,
        env_config=args.env_config(),
        trained_steps=int(state["global_step"]),
    )
