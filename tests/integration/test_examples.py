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


def ippo(tmp_path, episodes):
    out = subprocess.run(
        [
            sys.executable,
            str(ROOT / "examples" / "ippo_shared.py"),
            "--episodes",
            str(episodes),
            "--out",
            str(tmp_path / f"{episodes}.csv"),
        ],
        check=True,
        capture_output=True,
        text=True,
        timeout=600,
    )
    return float(out.stdout.strip().splitlines()[-1].rsplit(" ", 1)[1])


def test_the_learner_to_fork_improves_on_the_worked_example(tmp_path):
    untrained, trained = ippo(tmp_path, 0), ippo(tmp_path, 30)
    # greedy untrained nets pick phases that jam the junctions (no arrival in 300 s); 30 episodes fix that
    assert untrained < 2 and trained >= untrained + 8
    curve = (tmp_path / "30.csv").read_text().splitlines()
    assert curve[0] == "episode,total_reward,arrived" and len(curve) == 31
