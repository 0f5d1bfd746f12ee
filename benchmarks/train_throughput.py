"""MAA2C training throughput: where the wall time goes, against raw SUMO for the same simulated time.

    python benchmarks/train_throughput.py [--scenario sioux_falls] [--mode joint] [--batches 5] [--n-envs 1 2]
                                          [--pipeline on off] [--pin on off] [--updates per-env pooled]
                                          [--from-run RUN_DIR] [--device cpu]

For each ``n_envs`` it trains ``batches`` x 144-step batches of ``--mode`` control (joint by
default; the default 5 batches are one whole 3600 s episode, so the busy middle of the demand
profile is in the average) with the real trainer (:func:`sioux_marl.agents.maa2c.run_episode`;
fresh nets, or with ``--from-run`` the nets and Adam state of a training run's checkpoint, of that
run's mode: a trained joint policy keeps the traffic flowing, so SUMO is faster and the nets a
larger share), the nets on ``--device`` (a GPU: ``cuda``; the env workers stay on the CPU), and
splits the wall time into:
waiting for the envs (``VectorEnv.reset/step_async/step_wait``: SUMO, the env's own work,
inter-process transfer), the networks' forward when acting, the updates (forward + backward + Adam
over each batch), and the rest (packing observations, sampling, dicts). With ``--pipeline on`` (the
trainer's default for ``n_envs >= 2``) half the envs step while the nets act for the other half,
so acting overlaps SUMO and "waiting" is only the time the trainer is blocked. ``--updates
per-env pooled`` measures the paper's update count (one Adam step per env's batch, the default)
against one step over all envs' batches (sioux_marl_v0's), in one run and on the same traffic
up to the first update.

Raw SUMO time: the trainer's actions are recorded and replayed through ``benchmarks/env_step.py``'s
raw libsumo loop with the same seeds (the same traffic: a fresh, near-random policy jams the
network, which makes SUMO about 3x slower than under the fixed-time plan), every env's episode one
after another.

Prints control steps per second, the shares, network time / raw SUMO time (target <= 0.15; also
with the nets' CPU time, which counts every thread of an update and leaves out the time an
overlapped acting thread waits for a core), wall / raw SUMO time, and the wall time projected for
500 000 control steps (target <= 45 min).

It also prints the CPU budget of the training loop (psutil): the CPU time of the env workers
(SUMO, the env's own work, their side of the transfers; with one env it runs in the trainer) and of
the trainer process (nets, packing, sampling), and the share of this process's CPUs left idle.
Their sum over the cores is the wall time the run would take if no core ever waited, so the
projection "at full use of the cores" is a floor for this machine at the measured per-step costs.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from functools import partial
from pathlib import Path

import numpy as np
import psutil
import torch

import sioux_marl
from sioux_marl.agents import PRECISIONS, maa2c
from sioux_marl.agents.inputs import Inputs
from sioux_marl.agents.rundir import read_checkpoint
from sioux_marl.agents.vector import VectorEnv
from sioux_marl.envs.config import MODES
from sioux_marl.errors import ConfigError

sys.path.insert(0, str(Path(__file__).parent))
from env_step import run_raw  # noqa: E402  (the raw libsumo loop, beside this file)


class Clock:
    """Accumulates the wall time and this process's CPU time (all its threads) spent in the wrapped
    callables, by label. ``sync`` (e.g. ``torch.cuda.synchronize``) runs before each call ends, so
    a GPU's queued work counts where it was launched."""

    def __init__(self, sync=None):
        self.total: dict[str, float] = {}
        self.cpu: dict[str, float] = {}
        self.sync = sync

    def wrap(self, label: str, fn):
        def timed(*args, **kwargs):
            t0, c0 = time.perf_counter(), time.process_time()
            try:
                return fn(*args, **kwargs)
            finally:
                if self.sync is not None:
                    self.sync()
                self.total[label] = self.total.get(label, 0.0) + time.perf_counter() - t0
                self.cpu[label] = self.cpu.get(label, 0.0) + time.process_time() - c0

        return timed


def allowed_cpus() -> list[int]:
    return sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else list(range(psutil.cpu_count()))


def cpu_seconds(pids: list[int], cpus: list[int]) -> tuple[float, float, float]:
    """(CPU time of the processes ``pids``, idle and total time of the CPUs ``cpus``), in seconds."""
    workers = sum(sum(psutil.Process(pid).cpu_times()[:2]) for pid in pids)  # user + system
    per_cpu = psutil.cpu_times(percpu=True)
    times = [per_cpu[c] for c in cpus]
    idle = sum(t.idle + getattr(t, "iowait", 0.0) for t in times)
    # Linux counts guest time in user time as well
    total = sum(sum(t) - getattr(t, "guest", 0.0) - getattr(t, "guest_nice", 0.0) for t in times)
    return workers, idle, total


def run_mode(from_run: Path | None, mode: str | None) -> str:
    """The mode to measure: ``mode``, else the run's, else joint; a run of another mode is an error."""
    saved = None if from_run is None else maa2c.Args.load(from_run).mode
    if saved is not None and mode not in (None, saved):
        raise SystemExit(f"--mode {mode}: --from-run {from_run} is a {saved} run; leave --mode out or give --mode {saved}")
    return mode or saved or "joint"


def measure(
    scenario: str,
    n_envs: int,
    batches: int,
    seed: int,
    threads: int = 0,
    precision: str = "float32",
    pipeline: bool = True,
    from_run: Path | None = None,
    pin_cpus: bool = False,
    mode: str = "joint",
    device: str = "cpu",
    update_per_env: bool = True,
) -> dict:
    horizon = batches * 144 * 5
    args = maa2c.Args(
        scenario=scenario,
        mode=mode,
        n_envs=n_envs,
        horizon_s=horizon,
        total_steps=1,
        seed=seed,
        progress=False,
        torch_threads=threads,
        precision=precision,
        pipeline=pipeline,
        pin_cpus=pin_cpus,
        device=device,
        update_per_env=update_per_env,
    )
    torch.set_num_threads(args.threads)
    nets_on = maa2c.torch_device(args)
    vec = VectorEnv(partial(sioux_marl.parallel_env, scenario, mode=mode, **args.env_config()), n_envs, pin_cpus=args.pin_cpus)
    clock = Clock(torch.cuda.synchronize if nets_on.type == "cuda" else None)
    try:
        agents = vec.possible_agents
        model = maa2c.build_model(args, agents, vec.observation_layout, vec.action_spaces, nets_on)
        optimizer, beta = maa2c.build_optimizer(args, model), maa2c.entropy_coefs(args, agents, nets_on)
        if from_run is not None:
            state = read_checkpoint(from_run)
            saved = maa2c.Args.from_dict(state["args"])
            if (saved.scenario, saved.mode) != (scenario, mode):
                raise SystemExit(
                    f"--from-run {from_run}: a {mode} run on {scenario} is needed, not {saved.mode} on {saved.scenario}"
                )
            model.load_state_dict(state["model"])
            optimizer.load_state_dict(state["optimizer"])
        plans: list[list[dict]] = [[] for _ in range(n_envs)]

        def step_async(actions, fingerprints=None, envs=None, _step=vec.step_async):
            for i, a in zip(range(n_envs) if envs is None else envs, actions):
                plans[i].append(a)
            return _step(actions, fingerprints, envs)

        vec.reset, vec.step_async, vec.step_wait = (clock.wrap("env", f) for f in (vec.reset, step_async, vec.step_wait))
        model.act = clock.wrap("act", model.act)
        update, maa2c.update = maa2c.update, clock.wrap("update", maa2c.update)
        seeds = [maa2c.train_seed(seed, i) for i in range(n_envs)]
        cpus = allowed_cpus()
        w0, idle0, total0 = cpu_seconds(vec.worker_pids, cpus)
        t0, c0 = time.perf_counter(), time.process_time()
        try:
            maa2c.run_episode(
                vec,
                model,
                optimizer,
                args,
                Inputs(agents, vec.observation_layout, vec.action_spaces),
                np.random.default_rng(seed),
                beta,
                seeds,
            )
        finally:
            maa2c.update = update
        wall, trainer_cpu = time.perf_counter() - t0, time.process_time() - c0
        w1, idle1, total1 = cpu_seconds(vec.worker_pids, cpus)
        arrived = [m["arrived"] for m in vec.episode_metrics()]
    finally:
        vec.close()
    replays = [run_raw(scenario, plan, s, mode=mode) for plan, s in zip(plans, seeds)]
    raw = sum(dt for dt, _ in replays)
    steps = batches * 144 * n_envs
    net = clock.total["act"] + clock.total["update"]
    net_cpu = clock.cpu["act"] + clock.cpu["update"]
    return {
        "mode": mode,
        "device": device,
        "n_envs": n_envs,
        "torch_threads": args.threads,
        "precision": precision,
        "pipeline": pipeline and n_envs > 1,
        "update_per_env": update_per_env,
        "pin_cpus": vec.worker_cpus is not None,
        "from_run": None if from_run is None else str(from_run),
        "control_steps": steps,
        "wall_s": wall,
        "steps_per_s": steps / wall,
        "env_s": clock.total["env"],
        "act_s": clock.total["act"],
        "update_s": clock.total["update"],
        "other_s": wall - clock.total["env"] - net,
        "raw_sumo_s": raw,
        "network_over_sumo": net / raw,
        "network_cpu_s": net_cpu,
        "network_cpu_over_sumo": net_cpu / raw,
        "wall_over_sumo": wall / raw,
        "projected_500k_min": 500_000 / (steps / wall) / 60,
        "cores": len(cpus),
        "workers_cpu_s": w1 - w0,
        "trainer_cpu_s": trainer_cpu,
        "workers_cpu_over_sumo": (w1 - w0) / raw,
        "idle_share": (idle1 - idle0) / max(total1 - total0, 1e-9),
        "projected_500k_min_full_use": 500_000 / steps * (w1 - w0 + trainer_cpu) / len(cpus) / 60,
        "arrived": arrived,
        "raw_arrived": [n for _, n in replays],
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="sioux_falls")
    p.add_argument("--mode", choices=MODES, help="what the agents control (default: the --from-run run's mode, else joint)")
    p.add_argument("--batches", type=int, default=5, help="144-step batches per env (5 = one 3600 s episode)")
    p.add_argument("--n-envs", type=int, nargs="+", default=[1, 2])
    p.add_argument("--seed", type=int, default=0)
    p.add_argument(
        "--torch-threads", type=int, nargs="+", default=[0], help="nets' intra-op threads (0: every core); each is measured"
    )
    p.add_argument(
        "--precision", nargs="+", default=["float32"], choices=PRECISIONS, help="training arithmetic; each is measured"
    )
    p.add_argument(
        "--pipeline",
        nargs="+",
        default=["on"],
        choices=["on", "off"],
        help="n_envs >= 2: act for one half of the envs while the other steps (on, the default) or not; each is measured",
    )
    p.add_argument(
        "--pin",
        nargs="+",
        default=["off"],
        choices=["on", "off"],
        help="n_envs >= 2: pin env worker i to the i-th CPU (on) or let the OS place them (off, the default); each is measured",
    )
    p.add_argument(
        "--updates",
        nargs="+",
        default=["per-env"],
        choices=["per-env", "pooled"],
        help="n_envs >= 2: one update per env's batch (per-env, the default) or one over all envs' (pooled); each is measured",
    )
    p.add_argument("--from-run", type=Path, metavar="RUN_DIR", help="start from this run's checkpoint instead of fresh nets")
    p.add_argument("--device", default="cpu", help="torch device of the nets: cpu, cuda or cuda:N (the envs stay on the CPU)")
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    mode = run_mode(a.from_run, a.mode)
    results = []
    runs = [
        (n, t, x, pipe == "on", pin == "on", upd)
        for n in a.n_envs
        for t in a.torch_threads
        for x in a.precision
        for pipe in (a.pipeline if n > 1 else a.pipeline[:1])  # one env: nothing to pipeline or pin
        for pin in (a.pin if n > 1 else a.pin[:1])
        for upd in (a.updates if n > 1 else a.updates[:1])
    ]
    for n, threads, precision, pipeline, pin, upd in runs:
        try:
            r = measure(
                a.scenario, n, a.batches, a.seed, threads, precision, pipeline, a.from_run, pin, mode, a.device, upd == "per-env"
            )
        except ConfigError as exc:  # e.g. --device cuda without a GPU
            raise SystemExit(f"train_throughput.py: {exc}") from None
        results.append(r)
        w = r["wall_s"]
        print(
            f"{a.scenario} {mode}, nets on {a.device}, n_envs={n}, torch threads={r['torch_threads']}, {precision}, pipeline {'on' if r['pipeline'] else 'off'}, "
            f"pinned {'yes' if r['pin_cpus'] else 'no'}, updates {'per env' if upd == 'per-env' else 'pooled'}: {r['control_steps']} control steps in {w:.1f} s = {r['steps_per_s']:.0f} steps/s"
        )
        print(
            f"  waiting for envs {r['env_s']:6.1f} s ({r['env_s'] / w:4.0%})   acting forward {r['act_s']:5.1f} s ({r['act_s'] / w:4.0%})"
            f"   updates {r['update_s']:5.1f} s ({r['update_s'] / w:4.0%})   other {r['other_s']:4.1f} s ({r['other_s'] / w:4.0%})"
        )
        print(f"  raw SUMO replaying the same actions: {r['raw_sumo_s']:.1f} s (arrived {r['arrived']}, raw {r['raw_arrived']})")
        print(
            f"  network / raw SUMO = {r['network_over_sumo']:.2f} (target <= 0.15; network CPU time: {r['network_cpu_over_sumo']:.2f}),"
            f" wall / SUMO = {r['wall_over_sumo']:.2f}"
        )
        print(f"  projected wall time for 500 000 control steps: {r['projected_500k_min']:.0f} min (target <= 45)")
        print(
            f"  CPU budget: env workers {r['workers_cpu_s']:.1f} s ({r['workers_cpu_over_sumo']:.2f} x raw SUMO), trainer "
            f"{r['trainer_cpu_s']:.1f} s (nets {r['network_cpu_s']:.1f} s), {r['idle_share']:.0%} of {r['cores']} cores idle; "
            f"at full use of the cores: {r['projected_500k_min_full_use']:.0f} min for 500 000 steps"
        )
    if a.json:
        a.json.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
