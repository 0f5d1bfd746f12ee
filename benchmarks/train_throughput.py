"""MAA2C training throughput: where the wall time goes, against raw SUMO for the same simulated time.

    python -m benchmarks.train_throughput [--scenario sioux_falls] [--mode joint] [--batches 5] [--n-envs 1 2]
                                          [--pipeline on off] [--pin on off] [--updates per-env pooled]
                                          [--from-run RUN_DIR] [--device cpu] [--stand-in [--sumo-from JSON ...]]

For each ``n_envs`` it trains ``batches`` x 144-step batches of ``--mode`` control (joint by
default; the default 5 batches are one whole 3600 s episode, so the busy middle of the demand
profile is in the average) with the real trainer (:func:`sioux_marl.agents.maa2c.run_episode`;
fresh nets, or with ``--from-run`` the nets and Adam state of a training run's checkpoint, of that
run's mode: a trained joint policy keeps the traffic flowing, so SUMO is faster and the nets a
larger share), the nets on ``--device`` (a GPU: ``cuda``; the env workers stay on the CPU). The
trainer's timing hook (:mod:`sioux_marl.agents.timing`) splits the wall time into:
waiting for the envs (``VectorEnv.reset/step_async/step_wait``: SUMO, the env's own work,
inter-process transfer), the networks' forward when acting, the updates (forward + backward + Adam
over each batch), and the rest (packing observations, sampling, dicts). With ``--pipeline on`` (the
trainer's default for ``n_envs >= 2``) half the envs step while the nets act for the other half,
so acting overlaps SUMO and "waiting" is only the time the trainer is blocked. ``--updates
per-env pooled`` measures the paper's update count (one Adam step per env's batch, the default)
against one step over all envs' batches (sioux_marl_v0's), in one run and on the same traffic
up to the first update.

Raw SUMO time: the trainer's actions are recorded and replayed through ``benchmarks.env_step``'s
raw libsumo loop with the same seeds (the same traffic: a fresh, near-random policy jams the
network, which makes SUMO about 3x slower than under the fixed-time plan), every env's episode one
after another. Printed: control steps per second, the shares, network time / raw SUMO time (also
with the nets' CPU time, which counts every thread of an update and leaves out the time an
overlapped acting thread waits for a core), wall / raw SUMO time, and the wall time projected for
500 000 control steps; and the CPU budget (psutil): the CPU time of the env workers (SUMO, the
env's own work, their side of the transfers; with one env it runs in the trainer) and of the
trainer process (nets, packing, sampling), and the share of this process's CPUs left idle. Their
sum over the cores is the wall time the run would take if no core ever waited, so the projection
"at full use of the cores" is a floor for this machine at the measured per-step costs.

``--stand-in`` measures the nets alone (:mod:`benchmarks.stand_in`): the same trainer over stand-in
envs that answer at once, no SUMO; milliseconds per control step for acting, updates and the rest.
With ``--sumo-from`` (JSONs of runs without ``--stand-in``) it relates that time to raw SUMO's for
the same env steps in each of those runs.
"""

from __future__ import annotations

import argparse
import json
import time
from functools import partial
from pathlib import Path

import torch

import sioux_marl
from benchmarks.clock import Clock, cpu_seconds
from benchmarks.env_step import run_raw
from benchmarks.stand_in import against_sumo, measure_nets
from sioux_marl.agents import PRECISIONS
from sioux_marl.agents.checkpoints import read_checkpoint
from sioux_marl.agents.maa2c import Args, run_episode, train_seed
from sioux_marl.agents.maa2c_nets import learner, torch_device
from sioux_marl.envs.config import MODES
from sioux_marl.envs.vector import VectorEnv
from sioux_marl.envs.worker import allowed_cpus
from sioux_marl.errors import ConfigError


class Recording(VectorEnv):
    """A VectorEnv that keeps each env's actions (``plans``), for the raw SUMO replay."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.plans: list[list[dict]] = [[] for _ in range(self.n_envs)]

    def step_async(self, actions, fingerprints=None, envs=None) -> None:
        for i, a in zip(range(self.n_envs) if envs is None else envs, actions):
            self.plans[i].append(a)
        super().step_async(actions, fingerprints, envs)


def run_mode(from_run: Path | None, mode: str | None) -> str:
    """The mode to measure: ``mode``, else the run's, else joint; a run of another mode is an error."""
    saved = None if from_run is None else Args.load(from_run).mode
    if saved is not None and mode not in (None, saved):
        raise SystemExit(f"--mode {mode}: --from-run {from_run} is a {saved} run; leave --mode out or give --mode {saved}")
    return mode or saved or "joint"


def measure(args: Args, batches: int, from_run: Path | None = None) -> dict:
    """One episode of ``batches`` batches of every env of ``args`` through the trainer, timed by part."""
    torch.set_num_threads(args.threads)
    nets_on = torch_device(args)
    make_env = partial(sioux_marl.parallel_env, args.scenario, mode=args.mode, **args.env_config())
    vec = Recording(make_env, args.n_envs, pin_cpus=args.pin_cpus)
    clock = Clock(torch.cuda.synchronize if nets_on.type == "cuda" else None)
    try:
        agents = vec.possible_agents
        inputs, model, optimizer, rng, beta = learner(args, agents, vec.observation_layout, vec.action_spaces, nets_on)
        if from_run is not None:
            state = read_checkpoint(from_run)
            saved = Args.from_dict(state["args"])
            if (saved.scenario, saved.mode) != (args.scenario, args.mode):
                raise SystemExit(
                    f"--from-run {from_run}: a {args.mode} run on {args.scenario} is needed, not {saved.mode} on {saved.scenario}"
                )
            model.load_state_dict(state["model"])
            optimizer.load_state_dict(state["optimizer"])
        seeds = [train_seed(args.seed, i) for i in range(args.n_envs)]
        cpus = allowed_cpus()
        w0, idle0, total0 = cpu_seconds(vec.worker_pids, cpus)
        t0, c0 = time.perf_counter(), time.process_time()
        run_episode(vec, model, optimizer, args, inputs, rng, beta, seeds, timer=clock)
        wall, trainer_cpu = time.perf_counter() - t0, time.process_time() - c0
        w1, idle1, total1 = cpu_seconds(vec.worker_pids, cpus)
        arrived = [m["arrived"] for m in vec.episode_metrics()]
    finally:
        vec.close()
    replays = [run_raw(args.scenario, plan, s, mode=args.mode) for plan, s in zip(vec.plans, seeds)]
    raw = sum(dt for dt, _ in replays)
    steps = batches * args.n_steps * args.n_envs
    net = clock.total["act"] + clock.total["update"]
    net_cpu = clock.cpu["act"] + clock.cpu["update"]
    return {
        "from_run": None if from_run is None else str(from_run),
        "pin_cpus": vec.worker_cpus is not None,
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


def report(r: dict) -> None:
    w = r["wall_s"]
    pinned = "yes" if r["pin_cpus"] else "no"
    print(f"  {r['control_steps']} control steps in {w:.1f} s = {r['steps_per_s']:.0f} steps/s; pinned {pinned}")
    print(
        f"  waiting for envs {r['env_s']:6.1f} s ({r['env_s'] / w:4.0%})"
        f"   acting forward {r['act_s']:5.1f} s ({r['act_s'] / w:4.0%})"
        f"   updates {r['update_s']:5.1f} s ({r['update_s'] / w:4.0%})   other {r['other_s']:4.1f} s ({r['other_s'] / w:4.0%})"
    )
    print(f"  raw SUMO replaying the same actions: {r['raw_sumo_s']:.1f} s (arrived {r['arrived']}, raw {r['raw_arrived']})")
    print(
        f"  network / raw SUMO = {r['network_over_sumo']:.2f} (network CPU time: {r['network_cpu_over_sumo']:.2f}),"
        f" wall / SUMO = {r['wall_over_sumo']:.2f}"
    )
    print(f"  projected wall time for 500 000 control steps: {r['projected_500k_min']:.0f} min")
    print(
        f"  CPU budget: env workers {r['workers_cpu_s']:.1f} s ({r['workers_cpu_over_sumo']:.2f} x raw SUMO), trainer "
        f"{r['trainer_cpu_s']:.1f} s (nets {r['network_cpu_s']:.1f} s), {r['idle_share']:.0%} of {r['cores']} cores idle; "
        f"at full use of the cores: {r['projected_500k_min_full_use']:.0f} min for 500 000 steps"
    )


def report_stand_in(r: dict) -> None:
    print(
        f"  per control step: acting {r['act_ms_per_step']:.2f} ms + updates {r['update_ms_per_step']:.2f} ms"
        f" + the rest {r['rest_ms_per_step']:.2f} ms = {r['nets_ms_per_step']:.2f} ms"
    )
    for row in r.get("against_sumo", []):
        print(
            f"  against raw SUMO {row['sumo_ms_per_env_step']:.2f} ms per env step ({row['from_run'] or 'fresh nets'}, "
            f"{row['n_envs']} envs, {'pipelined' if row['pipeline'] else 'lockstep'}): nets / SUMO = {row['nets_over_sumo']:.3f}"
        )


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
    p.add_argument("--stand-in", action="store_true", help="the nets alone: stand-in envs that answer at once, no SUMO")
    p.add_argument(
        "--sumo-from", type=Path, nargs="+", default=[], metavar="JSON", help="with --stand-in: relate to these runs' raw SUMO"
    )
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    if a.batches < 1 or min(a.n_envs) < 1:
        p.error(f"--batches and --n-envs must be at least 1, got {a.batches} and {a.n_envs}")
    if a.stand_in and (a.from_run or "on" in a.pin):
        p.error("--stand-in runs no env workers and trains fresh nets: --from-run and --pin on do not apply")
    if a.sumo_from and not a.stand_in:
        p.error("--sumo-from relates the nets' time under --stand-in to raw SUMO's: give --stand-in")
    mode = run_mode(a.from_run, a.mode)
    throughput = [r for path in a.sumo_from for r in json.loads(path.read_text()) if "raw_sumo_s" in r]
    runs = [
        (n, t, x, pipe == "on", pin == "on", upd)
        for n in a.n_envs
        for t in a.torch_threads
        for x in a.precision
        for pipe in (a.pipeline if n > 1 else a.pipeline[:1])  # one env: nothing to pipeline or pin
        for pin in (a.pin if n > 1 else a.pin[:1])
        for upd in (a.updates if n > 1 else a.updates[:1])
    ]
    results = []
    for n, threads, precision, pipeline, pin, upd in runs:
        try:
            args = Args(
                scenario=a.scenario,
                mode=mode,
                n_envs=n,
                horizon_s=a.batches * 144 * 5,
                seed=a.seed,
                progress=False,
                torch_threads=threads,
                precision=precision,
                pipeline=pipeline,
                pin_cpus=pin,
                device=a.device,
                update_per_env=upd == "per-env",
            )
            r = measure_nets(args, a.batches) if a.stand_in else measure(args, a.batches, a.from_run)
        except ConfigError as exc:  # e.g. --device cuda without a GPU
            raise SystemExit(f"benchmarks.train_throughput: {exc}") from None
        r = {
            "stand_in": a.stand_in,
            "scenario": a.scenario,
            "mode": mode,
            "device": a.device,
            "n_envs": n,
            "torch_threads": args.threads,
            "precision": precision,
            "pipeline": pipeline and n > 1,
            "update_per_env": upd == "per-env",
            "batches": a.batches,
            **r,
        }
        print(
            f"{a.scenario} {mode}{' (stand-in envs)' if a.stand_in else ''}, nets on {a.device}, n_envs={n}, torch threads="
            f"{r['torch_threads']}, {precision}, pipeline {'on' if r['pipeline'] else 'off'}, updates {upd}:"
        )
        if a.stand_in:
            if throughput:
                r["against_sumo"] = against_sumo(r["nets_ms_per_step"], n, throughput)
            report_stand_in(r)
        else:
            report(r)
        results.append(r)
    if a.json:
        a.json.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
