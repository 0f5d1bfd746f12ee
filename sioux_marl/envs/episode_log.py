"""An env's own record of the episodes it ran: one CSV row per finished episode, whatever trains it.

    env = sioux_marl.parallel_env("sioux_falls", episode_log="runs/ippo_s0/episodes.csv")

A third-party learner (BenchMARL, RLlib, Stable-Baselines3) logs its own way, if at all; this log
is the same for every learner, so their learning curves compare: ``control_steps`` is the env's
control steps up to the end of the episode, over all its episodes (with one training env, the
learner's training steps), then the episode's seed and its metrics. A file that holds rows already
is appended to (a resumed training goes on where it stopped), its header checked.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping
from pathlib import Path

from sioux_marl.errors import ConfigError

LEAD = ("control_steps", "episode", "seed")


def append_episode(path: str | Path, row: Mapping[str, object]) -> None:
    """Append ``row`` (its keys: :data:`LEAD`, then the metrics) to ``path``; write the header first
    where the file is new or empty. One write per row, so a reader never sees half of one."""
    path = Path(path)
    columns = list(row)
    if path.is_file() and path.stat().st_size:
        with path.open(newline="") as fh:
            header = next(csv.reader(fh), [])
        if header != columns:
            raise ConfigError("episode_log", str(path), f"a new file, or one of these columns: {columns} (it has {header})")
        head = ""
    else:
        path.parent.mkdir(parents=True, exist_ok=True)
        head = ",".join(columns) + "\n"
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow([row[c] for c in columns])
    with path.open("a", newline="") as fh:
        fh.write(head + buf.getvalue())
