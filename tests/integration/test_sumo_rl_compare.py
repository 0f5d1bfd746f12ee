"""benchmarks.sumo_rl_compare runs against sumo-rl 1.4.5 (the dev extra) and reports its ratios."""

import json
import subprocess
import sys
from importlib.util import find_spec
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.skipif(find_spec("sumo_rl") is None, reason="sumo-rl is not installed (the dev extra)")
def test_the_comparison_drives_the_same_traffic_and_reports_the_overhead_ratio(tmp_path):
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "benchmarks.sumo_rl_compare",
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
    r = json.loads((tmp_path / "r.json").read_text())
    assert r["control_steps"] == 12 and r["arrived"]["env"] == r["arrived"]["raw_env"]
    assert r["arrived"]["sumo_rl"] == r["arrived"]["raw_sumo_rl"]
    assert r["overhead_ratio"] == pytest.approx(r["overhead"]["env"] / r["overhead"]["sumo_rl"])
    assert "target <= 0.5" in out.stdout
