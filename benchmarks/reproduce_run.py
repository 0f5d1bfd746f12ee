"""Does this machine and this code train what a reference run trained? Its first episodes again,
with its own settings, compared field by field with its ``progress.csv``.

    python -m benchmarks.reproduce_run results/v1/runs/joint_s0 [--episodes 3] [--json out.json]
    python -m benchmarks.reproduce_run results/v1/runs/joint_s0 --retrained /tmp/joint_s0_again   # compare only

The reference's ``args.json`` is the run (one env, its seed, nets, threads); only ``total_steps``
is cut to the first ``--episodes`` episodes and ``out`` moved to a temporary folder (or
``--retrained``, kept). Every column but the wall time is compared: the traffic (arrived, delay,
...) and each agent's reward must be equal; the logged losses and entropy are means of float32
values, whose last bits follow the CPU's vector width and the torch build, so they are reported
with their relative difference. Exit status 1 where a traffic or reward field differs.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import sys
import tempfile
from pathlib import Path

from sioux_marl.agents.maa2c import Args, train

LOGGED_FLOATS = ("policy_loss", "value_loss", "entropy")  # float32 means: their last bits may differ


def rows(run: Path) -> list[dict[str, str]]:
    with (run / "progress.csv").open() as fh:
        return list(csv.DictReader(fh))


def compare(reference: list[dict], again: list[dict]) -> dict:
    """Per episode of ``again``: the fields that differ from ``reference``, each with both values
    and the relative difference; ``exact`` where every traffic and reward field is equal."""
    out = []
    for i, (a, b) in enumerate(zip(reference, again)):
        diffs = {}
        for key in a:
            if key == "wall_s" or a[key] == b.get(key):
                continue
            x, y = float(a[key]), float(b[key])
            diffs[key] = {"reference": x, "again": y, "relative": abs(x - y) / max(abs(x), 1e-300)}
        exact = all(k in LOGGED_FLOATS for k in diffs)
        out.append({"episode": i, "differing": diffs, "exact": exact})
    return {"episodes": out, "exact": all(e["exact"] for e in out) and len(again) > 0}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("reference", type=Path, help="a run directory with args.json and progress.csv")
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--retrained", type=Path, help="where to train (kept), or where an earlier retraining is")
    p.add_argument("--json", type=Path)
    a = p.parse_args()
    reference = rows(a.reference)[: a.episodes]
    with tempfile.TemporaryDirectory(prefix="reproduce_") as tmp:
        out = a.retrained or Path(tmp) / "run"
        if not (out / "progress.csv").is_file():
            args = Args.load(a.reference)
            steps = int(float(reference[-1]["global_step"]))
            train(dataclasses.replace(args, total_steps=steps, out=str(out), progress=False, tensorboard=False, eval_episodes=0))
        result = compare(reference, rows(out)[: a.episodes])
    result["reference"] = str(a.reference)
    for e in result["episodes"]:
        worst = max((d["relative"] for d in e["differing"].values()), default=0.0)
        fields = ", ".join(f"{k} {d['reference']:.9g} vs {d['again']:.9g}" for k, d in e["differing"].items()) or "none"
        verdict = "equal" if not e["differing"] else "traffic and rewards equal" if e["exact"] else "DIFFERS"
        print(
            f"episode {e['episode']}: {verdict}; fields that differ: {fields}"
            + (f" (at most {worst:.1e} relative)" if worst else "")
        )
    if a.json:
        a.json.write_text(json.dumps(result, indent=2))
    return 0 if result["exact"] else 1


if __name__ == "__main__":
    sys.exit(main())
