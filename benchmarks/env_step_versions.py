"""The env's per-step cost at two code versions: :mod:`benchmarks.env_step` run by each, in turn.

    python -m benchmarks.env_step_versions --before REV [--after REV] [--pairs 3] [--repeats 3] [--scenario sioux_falls]

``--before`` (a commit, a tag) is checked out into a temporary git worktree, and so is ``--after``
(default: this checkout as it is, uncommitted changes included); then ``--pairs`` times,
``benchmarks.env_step`` runs once from each, back to back, each
in a fresh process with its own package on ``PYTHONPATH``. Each run times the same episode (same
actions, same traffic) through the env and through raw libsumo, so each gives the env's ratio over
raw stepping; the ratio of the two versions' env seconds is taken pair by pair. Printed and written
(``--json``): per pair both versions' env seconds, env/raw ratios and their quotient, and the
medians. Both versions must run the same traffic (equal arrivals), or the comparison is refused.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]


def _run(root: Path, args: argparse.Namespace, out: Path) -> dict:
    cmd = [sys.executable, "-m", "benchmarks.env_step", "--scenario", args.scenario, "--repeats", str(args.repeats)]
    env = {**os.environ, "PYTHONPATH": str(root)}
    done = subprocess.run([*cmd, "--json", str(out)], cwd=root, env=env, capture_output=True, text=True)
    if done.returncode:
        raise SystemExit(f"benchmarks.env_step failed in {root} (status {done.returncode}):\n{done.stderr}")
    return json.loads(out.read_text())


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--before", required=True, help="the commit or tag to compare with")
    p.add_argument("--after", help="the commit or tag to compare it with [this checkout as it is]")
    p.add_argument("--pairs", type=int, default=3)
    p.add_argument("--repeats", type=int, default=3, help="episodes each env_step run times (its fastest counts)")
    p.add_argument("--scenario", default="sioux_falls")
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        trees = {"before": a.before, "after": a.after}
        roots = {name: Path(tmp) / name if rev else HERE for name, rev in trees.items()}
        for name, rev in trees.items():
            if rev:
                subprocess.run(["git", "-C", str(HERE), "worktree", "add", "--detach", "-q", str(roots[name]), rev], check=True)
        try:
            pairs = []
            for k in range(a.pairs):
                old = _run(roots["before"], a, Path(tmp) / f"before_{k}.json")
                new = _run(roots["after"], a, Path(tmp) / f"after_{k}.json")
                if old.get("arrived") != new.get("arrived"):
                    raise SystemExit(f"the versions ran different traffic: {old.get('arrived')} vs {new.get('arrived')} arrived")
                pairs.append({"before": old, "after": new, "env_ratio": new["env_s"] / old["env_s"]})
                print(f"pair {k}: env {old['env_s']:.2f} s -> {new['env_s']:.2f} s ({pairs[-1]['env_ratio']:.3f}); "
                      f"env/raw {old['ratio']:.3f} -> {new['ratio']:.3f}")  # fmt: skip
        finally:
            for name, rev in trees.items():
                if rev:
                    subprocess.run(["git", "-C", str(HERE), "worktree", "remove", "--force", str(roots[name])], check=False)
    result = {
        "before": a.before,
        "after": a.after
        or subprocess.run(
            ["git", "-C", str(HERE), "rev-parse", "--short", "HEAD"], capture_output=True, text=True
        ).stdout.strip(),
        "scenario": a.scenario,
        "pairs": pairs,
        "median_env_ratio": statistics.median(p["env_ratio"] for p in pairs),
        "median_env_raw_before": statistics.median(p["before"]["ratio"] for p in pairs),
        "median_env_raw_after": statistics.median(p["after"]["ratio"] for p in pairs),
    }
    print(
        f"median over {a.pairs} pairs: env seconds after / before {result['median_env_ratio']:.3f}; env/raw "
        f"{result['median_env_raw_before']:.3f} before, {result['median_env_raw_after']:.3f} after"
    )
    if a.json:
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
