"""Shared fixtures. Tests under tests/integration/ start SUMO or netconvert and get the `sumo` marker."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from sioux_marl.scenario.scenario_json import assets_root


def pytest_collection_modifyitems(config, items):
    for item in items:
        if "integration" in Path(str(item.fspath)).parts:
            item.add_marker(pytest.mark.sumo)


@pytest.fixture
def scenario_copy(tmp_path):
    """Copy a bundled scenario into tmp_path so a test can break one of its files."""

    def make(name: str = "paper_example") -> Path:
        dst = tmp_path / name
        shutil.copytree(assets_root() / name, dst)
        return dst

    return make
