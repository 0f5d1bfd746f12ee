"""run_tasks: serial, spawned processes (one libsumo each) and Ray local; order, errors, CLI args."""

import argparse
import os
import sys

import pytest

import sioux_marl
from sioux_marl.errors import ConfigError
from sioux_marl.experiments.parallel import add_parallel_args, parallel_kwargs, run_tasks


def episode(seed: int) -> dict:
    """A short episode: what it measured, and where it ran."""
    env = sioux_marl.parallel_env("paper_example", "signal", horizon_s=100, departures="poisson")
    env.reset(seed=seed)
    while env.agents:
        _, _, _, _, infos = env.step(dict.fromkeys(env.agents, 0))
    out = {"seed": seed, "departed": infos["signal_1"]["departed"], "backend": env._sim.backend, "pid": os.getpid()}
    env.close()
    return out


def square(x: int) -> int:
    return x * x


def fail_on_two(x: int) -> int:
    if x == 2:
        raise ConfigError("x", x, "anything but 2")  # custom __init__: not picklable as such
    return x


def measured(results: list[dict]) -> list[tuple]:
    return [(r["seed"], r["departed"]) for r in results]


def test_serial_runs_in_this_process():
    results = run_tasks(episode, [0, 1], workers=1, progress=False)
    assert {r["pid"] for r in results} == {os.getpid()} and measured(results)[0][0] == 0


def test_processes_each_with_their_own_libsumo_match_serial_in_order():
    seeds = [3, 0, 2]
    serial = run_tasks(episode, seeds, workers=1, progress=False)
    parallel = run_tasks(episode, seeds, workers=2, progress=False)
    assert measured(parallel) == measured(serial)  # same numbers, task order kept
    assert len({r["departed"] for r in serial}) > 1  # the seeds do differ
    assert {r["backend"] for r in parallel} == {"libsumo"} and os.getpid() not in {r["pid"] for r in parallel}


def test_a_task_error_is_re_raised_with_its_type_and_attributes():
    with pytest.raises(ConfigError, match="anything but 2") as info:
        run_tasks(fail_on_two, [1, 2, 3, 4], workers=2, progress=False)
    assert info.value.field == "x" and info.value.value == 2
    assert any("raised in task 1" in note for note in info.value.__notes__)
    with pytest.raises(ConfigError, match="picklable top-level function"):
        run_tasks(lambda x: x, [1, 2], workers=2, progress=False)


def test_progress_bar_and_empty_tasks(capsys):
    assert run_tasks(square, [1, 2, 3], workers=1, desc="squares") == [1, 4, 9]
    err = capsys.readouterr().err
    assert "squares" in err and "3/3" in err
    assert run_tasks(square, [], workers=2, progress=False) == []


def test_cli_arguments():
    parser = add_parallel_args(argparse.ArgumentParser())
    assert parallel_kwargs(parser.parse_args([])) == {"workers": 2, "ray_address": None}
    args = parser.parse_args(["--workers", "4", "--ray-address", "auto"])
    assert parallel_kwargs(args) == {"workers": 4, "ray_address": "auto"}


def test_ray_local_matches_serial():
    ray = pytest.importorskip("ray")
    from ray import cloudpickle  # Ray's own (vendored) cloudpickle serialises task arguments

    # Ray workers cannot import this test module by name: ship its functions by value.
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    try:
        seeds = [1, 0]
        results = run_tasks(episode, seeds, ray_address="local", workers=2, progress=False)
        assert measured(results) == measured(run_tasks(episode, seeds, workers=1, progress=False))
        assert {r["backend"] for r in results} == {"libsumo"} and os.getpid() not in {r["pid"] for r in results}
        assert not ray.is_initialized()  # the Ray it started is shut down
        with pytest.raises(ConfigError, match="anything but 2"):
            run_tasks(fail_on_two, [1, 2], ray_address="local", workers=2, progress=False)
    finally:
        cloudpickle.unregister_pickle_by_value(sys.modules[__name__])
