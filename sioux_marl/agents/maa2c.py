"""MAA2C (§4.2, the paper's pseudo-code): the bundled trainer, in the order it runs.

    from sioux_marl.agents.maa2c import Args, train
    run_dir = train(Args(scenario="sioux_falls", mode="joint", total_steps=500_000, out="runs/joint"))

:func:`train` → :func:`run_episode` → :func:`rollout` → :func:`update`, per env of a
:class:`VectorEnv`:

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

Training runs whole episodes, to the end of the one in which ``total_steps`` control steps (summed
over envs) are reached: 695 episodes for the paper's 500 000. Episode k (counted over all envs)
runs with env seed :func:`train_seed`; evaluation uses ``10**7 + i``, never seen in training.

The parts, each in its module: the settings (:class:`Args`, every field documented in
:mod:`~sioux_marl.agents.maa2c_args`); the nets, optimiser and their restoring from a checkpoint
(:mod:`~sioux_marl.agents.maa2c_nets`; every agent's own policy and value net, stacked so that the
58 nets run as a handful of batched ops: :mod:`~sioux_marl.agents.networks`); the
:class:`~sioux_marl.agents.batch.Batch`; the schedule over the envs, with ``n_envs >= 2`` two
halves, one stepping while the nets act for the other (:mod:`~sioux_marl.agents.pipeline`); the run
directory, its checkpoints and bit-exact ``resume`` (:mod:`~sioux_marl.agents.rundir`); stopping
on a signal and restarting after a lost env worker (:mod:`~sioux_marl.agents.stop`); the timing
hook (:mod:`~sioux_marl.agents.timing`).
"""

from __future__ import annotations

import dataclasses
import time
import warnings
from functools import partial
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

import sioux_marl
from sioux_marl.agents import a2c
from sioux_marl.agents.batch import Batch
from sioux_marl.agents.checkpoints import PREVIOUS, load_checkpoint, save_checkpoint, set_aside_unreadable
from sioux_marl.agents.evaluation import policy_about
from sioux_marl.agents.inputs import Inputs
from sioux_marl.agents.maa2c_args import EPISODE_SEEDS, RUN_SEEDS, Args
from sioux_marl.agents.maa2c_nets import build_model as build_model  # re-exported: the nets' API as of 0.3.0
from sioux_marl.agents.maa2c_nets import build_optimizer as build_optimizer
from sioux_marl.agents.maa2c_nets import entropy_coefs as entropy_coefs
from sioux_marl.agents.maa2c_nets import learner, load_policy, resume_state, torch_device
from sioux_marl.agents.networks import ActorCritic, State
from sioux_marl.agents.pipeline import EnvGroups
from sioux_marl.agents.rundir import RunLog, claim_run_dir, write_run_record
from sioux_marl.agents.runlock import RunLock
from sioux_marl.agents.stop import Restarts, StopSignals, WorkerLost
from sioux_marl.agents.timing import Timer, no_timer
from sioux_marl.benchmark import eval_seeds, evaluate, summarise, write_report
from sioux_marl.envs.vector import VectorEnv
from sioux_marl.errors import AlreadyTrainedWarning, EnvWorkerError, TrainingStopped


def train(args: Args) -> Path:
    """Train MAA2C as ``args`` says (or continue ``args.resume``); returns the run directory.

    A fresh run refuses a directory that holds a run unless ``args.overwrite`` (RunDirError); a
    directory that another process trains, resumes or exports in is refused (RunLockedError). SIGTERM,
    SIGINT or ``args.time_limit_s`` stop it at the end of a round of episodes with a checkpoint, raising
    :class:`~sioux_marl.errors.TrainingStopped` (see :class:`~sioux_marl.agents.stop.StopSignals`). A dead or hung env worker
    restarts it from its last checkpoint, up to ``args.worker_retries`` times (RecoveryWarning each).
    """
    torch.set_num_threads(args.threads)
    device = torch_device(args)  # an unusable device fails before any worker starts
    out = Path(args.resume or args.out)
    make_env = partial(sioux_marl.parallel_env, args.scenario, mode=args.mode, **args.env_config())
    with RunLock(out, create=not args.resume):  # held to the end: no second process writes this run
        checkpoint, source = load_checkpoint(out) if args.resume else (None, None)  # a bad run dir fails before any worker starts
        if checkpoint is not None and checkpoint["global_step"] >= args.total_steps:
            warnings.warn(
                f"{source} is at {checkpoint['global_step']} control steps, already at total_steps = {args.total_steps} "
                "or past it: nothing to train (raise --total-steps to train on)",
                AlreadyTrainedWarning,
                stacklevel=2,
            )
        if not args.resume and not args.overwrite:
            claim_run_dir(out, overwrite=False)  # an existing run is refused before any worker starts
        # overwrite acts once, when the run starts: its record says False, so that neither a restart nor
        # a copy of its Args (Args.load) clears the directory again
        overwrite, args = args.overwrite, dataclasses.replace(args, overwrite=False)
        # the time limit is this call's, not the run's (as overwrite): the run records None
        time_limit_s, args = args.time_limit_s, dataclasses.replace(args, time_limit_s=None)
        restarts, fresh = Restarts(out, args.worker_retries), not args.resume
        with StopSignals(time_limit_s) as stop:
            while True:
                try:
                    episode, step = _train_run(args, out, make_env, device, checkpoint, source, fresh, overwrite, stop)
                    break
                except WorkerLost as lost:
                    checkpoint, source = restarts.restart(lost, stop)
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


def train_seed(seed: int, episode: int) -> int:
    """Env seed of training episode ``episode`` (counted over all envs) of run seed ``seed``.

    ``1000 * (episode mod 10 000) + seed``: distinct over a run's first 10 000 episodes, never shared
    by two run seeds, always below EVAL_SEED_BASE = 10**7 (evaluation seeds are 10**7 + i).
    """
    return RUN_SEEDS * (episode % EPISODE_SEEDS) + seed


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
        inputs, model, optimizer, rng, beta = learner(args, agents, vec.observation_layout, vec.action_spaces, device)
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
                round_start = time.perf_counter()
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
                if step < args.total_steps:
                    stop.after_round(time.perf_counter() - round_start)
                checkpoint_due = episode // args.checkpoint_every > (episode - args.n_envs) // args.checkpoint_every
                if step >= args.total_steps or stop.name is not None or checkpoint_due:
                    save_checkpoint(out, args, model, optimizer, rng, episode, step, time.perf_counter() - t0)
                if stop.name is not None and step < args.total_steps:
                    raise TrainingStopped(str(out), episode, step, stop.name)
        finally:
            bar.close()
            log.close()
    finally:
        vec.close()
    return episode, step


def run_episode(
    vec: VectorEnv,
    model: ActorCritic,
    optimizer: torch.optim.Optimizer,
    args: Args,
    inputs: Inputs,
    rng: np.random.Generator,
    beta: torch.Tensor,
    seeds: list[int],
    timer: Timer = no_timer,
) -> tuple[np.ndarray, list[dict]]:
    """Train through one episode of every env (env i with ``seeds[i]``), batch after batch: a rollout,
    then its updates. Returns per-env, per-agent summed local rewards and each update's stats."""
    envs = EnvGroups(vec, args.pipeline, timer)
    envs.reset(seeds)
    # Updates have every core (the env workers wait); acting only those the workers leave free, as
    # idle OpenMP threads spin and would take CPU from the workers while they step.
    act_threads = args.threads if vec.n_envs == 1 else max(1, args.threads - vec.n_envs)
    policy_state = value_state = model.zero_state(vec.n_envs)  # LSTM memory starts empty each episode
    # One update per env's batch, one env after the other; or one over all envs' batches.
    parts = [slice(e, e + 1) for e in range(vec.n_envs)] if args.update_per_env else [slice(0, vec.n_envs)]
    stats = []
    while not envs.ended.any():
        torch.set_num_threads(act_threads)
        batch, policy_state = rollout(envs, model, inputs, rng, policy_state, value_state, args.n_steps, timer)
        torch.set_num_threads(args.threads)
        states = []
        for envs_of_part in parts:
            with timer("update"):
                state, part_stats = update(model, optimizer, args, batch.envs(envs_of_part), beta)
            states.append(state)
            stats.append(part_stats)
        value_state = tuple(torch.cat(part, dim=1) for part in zip(*states))
    return envs.local, stats


def rollout(
    envs: EnvGroups,
    model: ActorCritic,
    inputs: Inputs,
    rng: np.random.Generator,
    policy_state: State,
    value_state: State,
    n_steps: int,
    timer: Timer = no_timer,
) -> tuple[Batch, State]:
    """Up to ``n_steps`` control steps of every env with the policy nets, sampling each agent's
    action and passing its action probabilities as fingerprints; returns the batch (with both
    towers' LSTM states at its start) and the policy LSTM state after it."""
    n_agents, n_max, device = model.n_agents, model.action_mask.shape[1], model.action_mask.device
    states = [tuple(s[:, group] for s in policy_state) for group in envs.groups]
    xs: list[list[dict[str, torch.Tensor]]] = []  # per step, per group: the nets' inputs
    actions = np.zeros((n_steps, n_agents, envs.n_envs), dtype=np.int64)
    with torch.no_grad():
        for t in envs.steps(n_steps):
            noise = rng.gumbel(size=(n_agents, envs.n_envs, n_max))  # one draw for all envs: the groups change no draw
            xs.append([])
            for k, group in envs.turns():
                x = inputs.pack(envs.obs[group], device)  # envs, sampling and rewards stay on the CPU
                with timer("act"):
                    logits, states[k] = model.act(x, states[k])
                act, probs = a2c.select_actions(logits[:, 0], None, greedy=False, noise=noise[:, group])
                envs.send(k, inputs.actions(act), inputs.fingerprints(probs))
                actions[t, :, group] = act
                xs[t].append(x)
    steps = len(xs)
    batch = Batch(
        x={kind: torch.cat([torch.cat([x[kind] for x in step], dim=2) for step in xs], dim=1) for kind in xs[0][0]},
        x_next=inputs.pack(envs.obs, device),
        policy_state=policy_state,
        value_state=value_state,
        actions=torch.as_tensor(actions[:steps], device=device),
        rewards=torch.as_tensor(envs.rewards[:steps], dtype=torch.float32, device=device).transpose(1, 2),
        terminal=bool(envs.terminated.all()),  # else truncated: bootstrap with V(final obs)
    )
    return batch, tuple(torch.cat(part, dim=1) for part in zip(*states))


def update(model: ActorCritic, optimizer: torch.optim.Optimizer, args: Args, batch: Batch, beta: torch.Tensor):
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


def batch_losses(model: ActorCritic, args: Args, batch: Batch, beta: torch.Tensor):
    """Eqs. 13-16 over one batch: each net's policy and value loss (n_agents,), the log-probabilities
    (T, agents, envs, actions) and the value LSTM's state after the batch."""
    logits, values, _, value_state = model(batch.x, batch.policy_state, batch.value_state, args.precision == "bfloat16")
    with torch.no_grad():
        boot, _ = model.evaluate(batch.x_next, value_state)
        boot = boot[:, 0] * (0.0 if batch.terminal else 1.0)  # truncation: bootstrap with V(final obs)
    values = values.transpose(0, 1)  # (T, agents, envs), time first as in a2c.py
    log_probs = a2c.masked_log_probs(logits.transpose(0, 1))
    returns = a2c.td_targets(batch.rewards, boot, args.gamma)
    adv = a2c.advantages(returns, values)
    policy_loss = a2c.policy_loss(log_probs, batch.actions, adv, beta, reduce_dims=(0, 2))
    value_loss = a2c.value_loss(returns, values, reduce_dims=(0, 2))
    return policy_loss, value_loss, log_probs, value_state
