"""benchmarks.sumo_rl_compare runs against sumo-rl 1.4.5 (the dev extra) and reports its ratios."""

import json
import subprocess
import sys
from importlib.util import find_spec
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.skipif(find_spec("sumo_rl") is None, reason="sumo-rl is not installed (the dev extra)")
def test_the_comparison_drives_the_same_traffic_in_both_envs_and_reports_the_overhead_ratio(tmp_path):
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "benchmarks.sumo_rl_compare",
            "--networks",
            "grid4x4",
            "cologne8",
            "--repeats",
            "1",
            "--seconds",
            "60",
            "--json",
            str(tmp_path / "r.json"),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr
    results = json.loads((tmp_path / "r.json").read_text())["networks"]
    assert [r["network"] for r in results] == ["grid4x4", "cologne8"]
    for r in results:
        assert r["control_steps"] == 12
        # one demand, the source file's, and one signal timing: the same arrivals in all five runs
        assert len(r["arrived"]) == 5 and len(set(r["arrived"].values())) == 1, r["arrived"]
        assert set(r["overhead"]) == {"env", "env_per_second", "sumo_rl"}
        assert r["overhead_ratio"] == pytest.approx(r["overhead"]["env"] / r["overhead"]["sumo_rl"])
    assert out.stdout.count("target <= 0.5") == 2
