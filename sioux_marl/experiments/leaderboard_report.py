"""The leaderboard's tables, statistics and learning curves (``results/leaderboard.md``).

    write_report(rows, Path("results/leaderboard.md"), budget=72_000)

Rows are policies (:mod:`~sioux_marl.experiments.leaderboard` builds them from result files): a
learner's runs, one per training seed, or a baseline. Three compact tables per env identity: every
learner at ``budget`` control steps in joint mode (MAA2C, MAPPO and IPPO first) beside every
baseline; MAA2C at the paper's full budget; and any other budget. A learner's cell is the mean over
its seeds of each seed's mean over the held-out episodes, with a 95 % Student-t interval across
seeds (``scipy.stats.t``); a baseline's is over its episodes. Which learners beat the fixed-time
plan and max-pressure at the budget is decided on the seeds' arrivals (the interval of the
difference excludes 0), and the probability of improvement between the two best learners,
P(a seed of the first arrives more vehicles than a seed of the second), is the Mann-Whitney
statistic with a bootstrap interval over runs (``scipy.stats``), as rliable reports it. Beside the
Markdown: a CSV with every metric of every row, and a PNG of the learning curves (arrived per
training episode against control steps, mean and band over seeds), the baselines as lines.
"""

from __future__ import annotations

import csv
import hashlib
import re
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from sioux_marl.benchmark.stats import METRICS, fmt
from sioux_marl.integrations import require

COMPACT = (
    ("arrived", "arrived (veh)"),
    ("average_waiting_s", "waiting (s)"),
    ("average_delay_all_s", "delay, all trips (s)"),
    ("backlog", "backlog (veh)"),
)
FIRST = ("maa2c", "mappo", "ippo")  # the paper's learner first, then the CTDE baselines a reader compares it with
FULL_BUDGET = 500_000


def seed_interval(values: Sequence[float]) -> tuple[float, float | None]:
    """Mean of per-seed values and the half-width of its 95 % Student-t interval (None for one seed)."""
    stats = require("scipy.stats", "stats", "the leaderboard's statistics")
    v = np.asarray(values, dtype=float)
    if len(v) < 2:
        return float(v.mean()), None
    sem = float(stats.sem(v))
    if sem == 0:  # every seed alike: no spread to put an interval on
        return float(v.mean()), 0.0
    low, high = stats.t.interval(0.95, len(v) - 1, loc=v.mean(), scale=sem)
    return float(v.mean()), float((high - low) / 2)


def cell(row: dict, key: str) -> tuple[float, float | None] | None:
    """A row's ``key``: across seeds where it has several, else over its episodes."""
    seeds = row.get("per_seed") or {}
    if len(seeds) > 1 and all(key in m for m in seeds.values()):
        return seed_interval([m[key] for m in seeds.values()])
    stat = row["summary"].get(key)
    return None if stat is None else (stat["mean"], stat["ci95"])


def probability_of_improvement(a: Sequence[float], b: Sequence[float], seed: int = 0) -> tuple[float, float, float]:
    """P(X > Y) + P(X = Y) / 2 for a run X of ``a`` and a run Y of ``b``, and its 95 % percentile
    bootstrap interval over the runs (each sample resampled on its own)."""
    stats = require("scipy.stats", "stats", "the leaderboard's statistics")

    def poi(x, y, axis=-1):
        x, y = np.expand_dims(x, -1), np.expand_dims(y, -2)
        return ((x > y) + 0.5 * (x == y)).mean(axis=(-1, -2))

    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    point = stats.mannwhitneyu(x, y, alternative="two-sided").statistic / (len(x) * len(y))
    boot = stats.bootstrap((x, y), poi, vectorized=True, method="percentile", n_resamples=5000, random_state=seed)
    return float(point), float(boot.confidence_interval.low), float(boot.confidence_interval.high)


def _seed_arrivals(row: dict) -> list[float]:
    return [m["arrived"] for m in (row.get("per_seed") or {}).values()]


def verdicts(rows: Sequence[dict]) -> list[str]:
    """Lines saying which learners beat the fixed-time plan and max-pressure in arrivals, and the
    probability of improvement between the two best."""
    baselines = {r["policy"]: r["summary"]["arrived"]["mean"] for r in rows if r["learner"] == "baseline"}
    trained = sorted((r for r in rows if r["learner"] != "baseline"), key=_order)
    learners = [r for r in trained if len(_seed_arrivals(r)) > 1]
    lines = []
    # An interval across seeds needs two of them; a one-seed row is named, not left out of every list.
    single = [r["policy"] for r in trained if len(_seed_arrivals(r)) == 1]
    if single and baselines:
        lines.append(f"- Not judged against the baselines (one training seed, no interval across seeds): {', '.join(single)}.")
    for name in ("fixed_time", "max_pressure"):
        if name not in baselines:
            continue
        beat, level, below = [], [], []
        for r in learners:
            mean, half = seed_interval(np.array(_seed_arrivals(r)) - baselines[name])
            (beat if mean - half > 0 else below if mean + half < 0 else level).append(f"{r['policy']} ({mean:+.0f} ± {half:.0f})")
        lines.append(
            f"- Against {name} ({baselines[name]:.0f} arrived): beat it {', '.join(beat) or 'none'}; "
            f"level (interval holds 0) {', '.join(level) or 'none'}; below it {', '.join(below) or 'none'}."
        )
    ranked = sorted(learners, key=lambda r: -np.mean(_seed_arrivals(r)))
    if len(ranked) >= 2:
        a, b = ranked[:2]
        p, low, high = probability_of_improvement(_seed_arrivals(a), _seed_arrivals(b))
        lines.append(
            f"- Probability of improvement, {a['policy']} over {b['policy']} (arrived, over their seeds): "
            f"{p:.2f} (95 % bootstrap interval {low:.2f} to {high:.2f})."
        )
    return lines


def _order(row: dict) -> tuple:
    name = row["policy"].split(" ")[0]
    kind = 2 if row["learner"] == "baseline" else 0 if name in FIRST else 1
    return (kind, FIRST.index(name) if name in FIRST else 9, row["policy"])


def compact_table(rows: Sequence[dict], with_mode: bool = False) -> str:
    """The Markdown table of ``rows``; ``with_mode`` adds the control mode, for a table whose heading
    does not fix it."""
    header = ["policy", "learner", *(["mode"] if with_mode else []), "budget (control steps)", "seeds"]
    header += [*(h for _, h in COMPACT), "training steps/s"]
    lines = ["| " + " | ".join(header) + " |", "|---" * len(header) + "|"]
    for row in sorted(rows, key=_order):
        cells = [fmt(*c) if (c := cell(row, k)) else "" for k, _ in COMPACT]
        budget = f"{row['budget']:,}" if row.get("budget") else "—"
        policy = row["policy"] if row["learner"] == "baseline" else f"{row['policy']}, {row['actions']}"
        mode = [row["mode"]] if with_mode else []
        lines.append(
            f"| {' | '.join([policy, row['learner'], *mode, budget, str(row['seeds'])])} | "
            + " | ".join(cells)
            + f" | {row['training steps/s']} |"
        )
    return "\n".join(lines) + "\n"


def groups(rows: Sequence[dict], budget: int) -> list[tuple[str, list[dict]]]:
    """(heading, rows): the learners at ``budget`` in joint mode with the baselines, MAA2C at the
    full budget, and every other row."""
    baselines = [r for r in rows if r["learner"] == "baseline"]
    at_budget = [r for r in rows if r.get("budget") == budget and r["mode"] == "joint" and r["learner"] != "baseline"]
    full = [r for r in rows if (r.get("budget") or 0) >= FULL_BUDGET and r["learner"] != "baseline"]
    rest = [r for r in rows if r["learner"] != "baseline" and r not in at_budget and r not in full]
    out = (
        [(f"Every learner at {budget:,} control steps, joint mode", at_budget + baselines)]
        if at_budget
        else [("Baselines", baselines)]
    )
    if full:
        out.append(("MAA2C at the paper's full budget (Table 2's runs)", full))
    if rest:
        out.append(("Other budgets and modes", rest))
    return [(heading, members) for heading, members in out if members]


def write_csv(rows: Sequence[dict], path: Path) -> Path:
    """Every metric of every row: mean, its interval's half-width and what the interval is over."""
    keys = [k for k, _ in METRICS if any(k in r["summary"] for r in rows)]
    with path.open("w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["env", "scenario", "policy", "learner", "mode", "budget", "seeds", "actions", "interval",
                    *(f"{k}{s}" for k in keys for s in ("", "_ci95"))])  # fmt: skip
        for r in sorted(rows, key=_order):
            over = "across seeds" if len(r.get("per_seed") or {}) > 1 else "over episodes"
            values = [x for k in keys for x in (cell(r, k) or ("", ""))]
            w.writerow(
                [
                    r["identity"][0],
                    r["identity"][1],
                    r["policy"],
                    r["learner"],
                    r["mode"],
                    r.get("budget") or "",
                    r["seeds"],
                    r["actions"],
                    over,
                    *values,
                ]
            )
    return path


def curves_png(rows: Sequence[dict], path: Path, title: str) -> Path | None:
    """Arrived per training episode against control steps: each learner's mean over its seeds with
    a band from the least to the greatest seed; each baseline a horizontal line."""
    learners = [r for r in rows if r.get("curves")]
    if not learners:
        return None
    require("matplotlib", "plot", "the leaderboard's learning curves")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    shown: list[float] = []  # every value drawn: the y range holds the baselines' lines too, with a margin
    for i, row in enumerate(sorted(learners, key=_order)):
        n = min(len(c) for c in row["curves"])
        steps = np.array([s for s, _ in row["curves"][0][:n]])
        ys = np.array([[a for _, a in c[:n]] for c in row["curves"]])
        shown += [float(ys.min()), float(ys.max())]
        ax.plot(steps, ys.mean(axis=0), color=f"C{i}", label=f"{row['policy']} ({len(ys)} seed{'s' if len(ys) > 1 else ''})")
        if len(ys) > 1:
            ax.fill_between(steps, ys.min(axis=0), ys.max(axis=0), color=f"C{i}", alpha=0.2, linewidth=0)
    for j, row in enumerate(r for r in rows if r["learner"] == "baseline" and r["policy"] in ("fixed_time", "max_pressure")):
        ax.axhline(row["summary"]["arrived"]["mean"], color="k", linestyle=("--", ":")[j % 2], label=row["policy"])
        shown.append(float(row["summary"]["arrived"]["mean"]))
    pad = 0.04 * (max(shown) - min(shown) or 1.0)
    ax.set_ylim(min(shown) - pad, max(shown) + pad)
    ax.set_xlabel("training control steps")
    ax.set_ylabel("arrived per training episode (veh)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def file_name(scenario: str, digest: str | None) -> str:
    """``scenario`` as part of a file name: a bundled name as it is; a folder (a path, which may hold
    separators) as its last part and the first 8 digits of its content hash."""
    if re.fullmatch(r"[\w.-]+", scenario):
        return scenario
    name = re.sub(r"[^\w.-]+", "_", Path(scenario).name) or "scenario"
    return f"{name}_{(digest or 'unhashed')[:8]}"


def write_report(rows: Sequence[dict], md: Path, budget: int, note: str = "") -> Path:
    """``md`` (one section per env identity, its tables and verdicts), and beside it, per identity,
    ``<md stem>_<env>.csv`` and ``<md stem>_<env>_curves.png``."""
    by_identity: dict[tuple, list[dict]] = {}
    for row in rows:
        by_identity.setdefault(tuple(row["identity"]), []).append(row)
    parts = ["# Leaderboard\n", note] if note else ["# Leaderboard\n"]
    md.parent.mkdir(parents=True, exist_ok=True)
    for (env, scenario, digest, chosen), group in sorted(by_identity.items(), key=lambda kv: str(kv[0])):
        stem = f"{md.stem}_{env}_{file_name(scenario, digest)}"
        stem += f"_{hashlib.sha256(chosen.encode()).hexdigest()[:8]}" if chosen else ""
        recorded = f"scenario_hash {digest[:12] + '…' if digest else 'not recorded'}" + (f"; {chosen}" if chosen else "")
        parts.append(f"## env {env}, scenario {scenario} ({recorded})\n")
        for heading, members in groups(group, budget):
            mixed = not heading.startswith("Every learner") and any(r["learner"] != "baseline" for r in members)
            parts.append(f"### {heading}\n\n{compact_table(members, with_mode=mixed)}")
            said = verdicts(members) if heading.startswith("Every learner") else []
            if said:
                parts.append("\n".join(said) + "\n")
            at_budget = [r for r in members if r.get("budget") == budget] + [r for r in members if r["learner"] == "baseline"]
            if heading.startswith("Every learner") and curves_png(at_budget, md.parent / f"{stem}_curves.png", heading):
                parts.append(f"![learning curves]({stem}_curves.png)\n")
        write_csv(group, md.parent / f"{stem}.csv")
        parts.append(f"Every metric of every row: [`{stem}.csv`]({stem}.csv).\n")
        commands = sorted({c for row in group for c in row["commands"]})
        if commands:
            parts.append("\n".join(["Learner rows made by:", "", "```bash", *commands, "```", ""]))
    md.write_text("\n".join(parts))
    return md
