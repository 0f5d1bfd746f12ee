"""Run one function over many tasks (seeds, configs) in processes or on a Ray cluster.

    from sioux_marl.experiments.parallel import add_parallel_args, run_tasks
    results = run_tasks(evaluate, [0, 1, 2, 3], workers=2)              # 2 spawned processes
    results = run_tasks(evaluate, seeds, ray_address="auto")             # an existing Ray cluster

``fn`` must be a picklable top-level function (workers import it by name) and each task and
result picklable. Backends:

* ``workers <= 1`` and no ``ray_address``: serial, in this process (easy to debug);
* ``workers >= 2``: a ``ProcessPoolExecutor`` with the ``"spawn"`` start method, so each worker is
  a fresh interpreter with its own libsumo simulation (libsumo allows one per process);
* ``ray_address`` given: Ray tasks, one CPU each. ``"local"`` starts a local Ray with ``workers``
  CPUs; ``"auto"`` joins the cluster this machine is part of; ``"ray://host:10001"`` connects a
  client (sioux_marl must be installed on the cluster). Ray is imported only then (extra
  ``sioux-marl[rllib]``); a Ray that this call started is shut down at the end.

With processes (spawn), a script calling this needs the ``if __name__ == "__main__":`` guard.

Results come back in task order. An exception in a task is re-raised here with its own type and
message (the worker's traceback added as a note), after the not yet started tasks are cancelled.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import pickle
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any, TypeVar

from tqdm.auto import tqdm

from sioux_marl.errors import ConfigError
from sioux_marl.remote import pack_error, rebuild_error

T = TypeVar("T")
R = TypeVar("R")


def add_parallel_args(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add ``--workers`` and ``--ray-address`` (pass them on with ``**parallel_kwargs(args)``)."""
    parser.add_argument("--workers", type=int, default=2, help="worker processes (1 = serial in this process; default 2)")
    parser.add_argument(
        "--ray-address",
        default=None,
        metavar="ADDRESS",
        help="run the tasks on Ray: 'local' (start one), 'auto' (join this cluster) or 'ray://host:10001'",
    )
    return parser


def parallel_kwargs(args: argparse.Namespace) -> dict[str, Any]:
    """``{"workers": ..., "ray_address": ...}`` from arguments added by :func:`add_parallel_args`."""
    return {"workers": args.workers, "ray_address": args.ray_address}


def _call(fn: Callable[[T], R], task: T) -> tuple[bool, Any]:
    """Run one task; on error return its parts (:func:`sioux_marl.remote.pack_error`) instead of raising."""
    try:
        return True, fn(task)
    except Exception as exc:
        return False, pack_error(exc)


def _unwrap(index: int, outcome: tuple[bool, Any]) -> Any:
    ok, value = outcome
    if ok:
        return value
    raise rebuild_error(value, f"task {index}")


def run_tasks(
    fn: Callable[[T], R],
    tasks: Sequence[T],
    *,
    workers: int = 2,
    ray_address: str | None = None,
    progress: bool = True,
    desc: str = "",
) -> list[R]:
    """``[fn(t) for t in tasks]``, run serially, in spawned processes or on Ray (module docstring)."""
    tasks = list(tasks)
    with tqdm(total=len(tasks), desc=desc or getattr(fn, "__name__", "tasks"), disable=not progress) as bar:
        if ray_address is not None:
            return _run_ray(fn, tasks, workers, ray_address, bar)
        if workers <= 1:
            out = []
            for t in tasks:
                out.append(fn(t))  # direct call: the native traceback, breakpoints work
                bar.update()
            return out
        if not tasks:
            return []
        try:
            pickle.dumps(fn)
        except Exception as exc:
            raise ConfigError("fn", fn, "a picklable top-level function (spawned workers import it by name)") from exc
        return _run_pool(fn, tasks, workers, bar)


def _run_pool(fn: Callable[[T], R], tasks: list[T], workers: int, bar: tqdm) -> list[R]:
    with ProcessPoolExecutor(max_workers=min(workers, len(tasks)), mp_context=mp.get_context("spawn")) as pool:
        futures = [pool.submit(_call, fn, t) for t in tasks]
        pending = set(futures)
        try:
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)  # _call never raises
                bar.update(len(done))
                for f in done:
                    if not f.result()[0]:  # a task failed: stop early, raise below in task order
                        pending = set()
        finally:
            for f in futures:
                f.cancel()  # only not-yet-started tasks; the pool then joins its workers
        return [_unwrap(i, f.result()) for i, f in enumerate(futures) if not f.cancelled()]


def _run_ray(fn: Callable[[T], R], tasks: list[T], workers: int, address: str, bar: tqdm) -> list[R]:
    from sioux_marl.integrations import require

    ray = require("ray", "rllib", f"run_tasks(ray_address={address!r})")  # a SiouxMarlError naming the extra
    if not tasks:
        return []
    started = not ray.is_initialized()
    if started:
        if address == "local":
            ray.init(num_cpus=max(1, workers), include_dashboard=False)
        else:
            ray.init(address=address)
    try:
        remote = ray.remote(num_cpus=1)(_call)
        refs = [remote.remote(fn, t) for t in tasks]
        index = {ref: i for i, ref in enumerate(refs)}
        results: list[Any] = [None] * len(refs)
        pending = list(refs)
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                results[index[ref]] = outcome = ray.get(ref)
                if not outcome[0]:
                    for other in pending:
                        ray.cancel(other)
                    _unwrap(index[ref], outcome)
            bar.update(len(done))
        return [_unwrap(i, r) for i, r in enumerate(results)]
    finally:
        if started:
            ray.shutdown()
