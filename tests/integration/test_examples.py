import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_random_policy_example_runs_an_episode():
    out = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "random_policy.py"), "--scenario", "paper_example", "--mode", "signal"],
        check=True,
        capture_output=True,
        text=True,
    )
    lines = dict(line.split(None, 1) for line in out.stdout.splitlines()[1:])
    assert float(lines["sim_time_s"]) == 3600 and float(lines["arrived"]) > 0
