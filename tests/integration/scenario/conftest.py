"""sumo-rl 1.4.5's networks, imported once per session (benchmarks/sumo_rl_nets.py finds them)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]


def _helper():
    spec = importlib.util.spec_from_file_location("sumo_rl_nets", ROOT / "benchmarks" / "sumo_rl_nets.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="session")
def sumo_rl_nets():
    helper = _helper()
    try:
        return helper, helper.nets_dir()
    except FileNotFoundError as exc:
        pytest.skip(str(exc))


@pytest.fixture(scope="session")
def imported_network(sumo_rl_nets, tmp_path_factory):
    """``imported_network(name, **options)``: the folder of one of sumo-rl's networks, imported once."""
    from sioux_marl.scenario.importer import import_network

    helper, nets = sumo_rl_nets
    done: dict = {}

    def make(name: str, **options) -> tuple[Path, dict]:
        key = (name, tuple(sorted((k, tuple(v) if isinstance(v, list) else v) for k, v in options.items())))
        if key not in done:
            out = tmp_path_factory.mktemp(name) / name
            done[key] = out, import_network(**helper.network_files(nets, name), out=out, **options)
        return done[key]

    return make
