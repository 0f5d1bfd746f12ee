"""Table 2's report from its episode rows: ``table2.json``, ``table2.md`` and ``table2.png``.

    report = write_report(rows, Path("results/table2"), scenario="sioux_falls", seeds=[0, 1, 2], modes=MODES)

A trained row (MAA2C, one run per training seed) is summarised across its runs: each cell is the
mean over seeds of each seed's mean over the held-out episodes, with a 95 % Student-t interval
across seeds (n seeds - 1 degrees of freedom), the spread the field reports when it compares
algorithms; each seed's own mean is listed beneath. With a single seed the interval is over that
run's episodes, and the table says so. A row of a fixed policy (a baseline, a policy spec) is
summarised over its episodes. Numbers carry the digits their interval justifies: two significant
digits of the interval, the mean to the same place (never rounded left of the units).

Every row records what it is: learner, mode, actions (argmax, sampled or the policy's own),
training budget, training seeds and wall time, episodes, horizon. Rows of different horizons do
not compare and are refused. Eq. 17's total reward sums each mode's own agents' rewards, so its
scale differs from mode to mode (signal-only rewards are negative, routing ones positive): it is
in the JSON, per row, not a table column. The paper's targets are tested on the table where its
rows are there (:func:`claims`), and the paper's own Table 2 is shown beside Sioux Falls only.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

import sioux_marl
from sioux_marl.benchmark.stats import METRICS, fmt, number, summarise, t_quantile_975
from sioux_marl.errors import ConfigError
from sioux_marl.experiments import plots
from sioux_marl.scenario.identity import env_identity

PAPER_TABLE_2 = """| paper (their network) | arrived (veh) | delay (s) | speed (m/s) | queue (veh) |
|---|---|---|---|---|
| Joint control | 3646 | 60.3 | 11.2 | 0.26 |
| Signal control | 3412 | 67.7 | 10.5 | 0.43 |
| Vehicle routing | 3157 | 86.6 | 8.6 | 0.73 |
"""
PAPER_SCENARIO = "sioux_falls"
COLUMNS = tuple((k, h) for k, h in METRICS if k != "total_reward")
# (claim, row A, row B, metric, sign): the claim holds where sign * (A - B) > 0 beyond the interval.
TARGETS = (
    ("learned signal-only control moves more vehicles than the fixed-time plan", "maa2c signal", "fixed_time", "arrived", 1),
    (
        "learned signal-only control has less time loss than the fixed-time plan",
        "maa2c signal",
        "fixed_time",
        "average_delay_s",
        -1,
    ),
    ("joint control moves more vehicles than signal-only control", "maa2c joint", "maa2c signal", "arrived", 1),
    ("signal-only control moves more vehicles than routing-only control", "maa2c signal", "maa2c routing", "arrived", 1),
    ("joint control moves more vehicles than max-pressure", "maa2c joint", "max_pressure", "arrived", 1),
)


def _seed_of(row: dict) -> int:
    return int(float(row.get("train_seed", -1)))


def summarise_policy(rows: list[dict]) -> dict:
    """Per metric: mean, std, ci95, n and ``interval`` ("across seeds" or "over episodes"); a
    trained row's also ``per_seed`` (seed -> mean), ``n_seeds`` and ``ci95_over_episodes``."""
    seeds = sorted({_seed_of(r) for r in rows if _seed_of(r) >= 0})
    pooled = summarise(rows)
    if not seeds:
        return {k: {**v, "interval": "over episodes"} for k, v in pooled.items()}
    out = {}
    for key, stat in pooled.items():
        means = [float(np.mean([r[key] for r in rows if _seed_of(r) == s])) for s in seeds]
        row = {"mean": float(np.mean(means)), "per_seed": dict(zip(map(str, seeds), means)), "n_seeds": len(seeds)}
        if len(seeds) > 1:
            std = float(np.std(means, ddof=1))
            row |= {"std": std, "ci95": t_quantile_975(len(seeds) - 1) * std / math.sqrt(len(seeds)), "n": len(seeds)}
            row |= {"interval": "across seeds", "ci95_over_episodes": stat["ci95"]}
        else:
            row |= {"std": stat["std"], "ci95": stat["ci95"], "n": stat["n"], "interval": "over episodes"}
        out[key] = row
    return out


def _truth(value) -> bool | None:
    if value in ("", None):
        return None
    return value is True or str(value) == "True"


def _number(value) -> float | None:
    try:
        number = float(value)
    except (TypeError, ValueError):
        return None
    return number if math.isfinite(number) else None


def describe(rows: list[dict]) -> dict:
    """What a row of the table is: learner, mode, actions, training, episodes and horizon."""
    first = rows[0]
    seeds = sorted({_seed_of(r) for r in rows if _seed_of(r) >= 0})
    greedy = {_truth(r.get("greedy")) for r in rows}
    spec = str(first.get("policy", ""))
    learner = "MAA2C" if spec.startswith(("maa2c:", "pretrained:")) else "baseline" if spec.startswith("baseline:") else spec
    actions = {frozenset({True}): "argmax", frozenset({False}): "sampled"}.get(frozenset(greedy), "mixed")
    if greedy == {None}:
        actions = "rule" if learner == "baseline" else "the policy's own"
    steps = {_number(r.get("trained_steps")) for r in rows} - {None}
    walls = {}
    for r in rows:
        if _number(r.get("trained_wall_s")) is not None:
            walls[str(_seed_of(r))] = _number(r["trained_wall_s"])
    horizons = sorted({int(float(r["horizon_s"])) for r in rows if _number(r.get("horizon_s")) is not None})
    return {
        "learner": learner,
        "policy": spec if not seeds else sorted({str(r.get("policy")) for r in rows}),
        "mode": first.get("mode"),
        "actions": actions,
        "trained_steps": int(max(steps)) if steps else None,
        "train_seeds": seeds,
        "trained_wall_s": walls or None,
        "episodes": len({int(float(r["seed"])) for r in rows}),
        "horizon_s": horizons[0] if len(horizons) == 1 else horizons or None,
        "total_reward_scope": f"Eq. 17 over the agents of {first.get('mode')} mode",
    }


def claims(summary: dict, episodes: dict[str, list[dict]]) -> list[dict]:
    """The paper's targets that this table has both rows of, each tested: the 95 % interval of the
    difference A - B, across training seeds where both rows are trained (Welch's t, its degrees of
    freedom rounded down), else paired over the shared held-out episodes where one row is fixed
    and the other has one seed, else from the trained row's seeds against the fixed row's mean.
    ``holds`` where the interval lies wholly on the claimed side of 0, ``reversed`` where it lies on
    the other, ``not shown`` where it holds 0."""
    out = []
    for claim, a, b, key, sign in TARGETS:
        if a not in summary or b not in summary or key not in summary[a] or key not in summary[b]:
            continue
        diff, half, how = _difference(summary[a][key], summary[b][key], episodes[a], episodes[b], key)
        low, high = sign * diff - half, sign * diff + half
        verdict = "holds" if low > 0 else "reversed" if high < 0 else "not shown"
        out.append(
            {"claim": claim, "a": a, "b": b, "metric": key, "difference": diff, "ci95": half, "test": how, "verdict": verdict}
        )
    return out


def _difference(sa: dict, sb: dict, rows_a: list[dict], rows_b: list[dict], key: str) -> tuple[float, float, str]:
    seeds_a, seeds_b = sa.get("per_seed", {}), sb.get("per_seed", {})
    if len(seeds_a) > 1 and len(seeds_b) > 1:
        ma, mb = np.array(list(seeds_a.values())), np.array(list(seeds_b.values()))
        va, vb = ma.var(ddof=1) / len(ma), mb.var(ddof=1) / len(mb)
        se = math.sqrt(va + vb)
        df = (va + vb) ** 2 / (va**2 / (len(ma) - 1) + vb**2 / (len(mb) - 1)) if va + vb > 0 else len(ma) + len(mb) - 2
        return float(ma.mean() - mb.mean()), t_quantile_975(max(1, int(df))) * se, "Welch t across training seeds"
    for trained, fixed, sign in ((seeds_a, rows_b, 1), (seeds_b, rows_a, -1)):
        if len(trained) > 1 and not (seeds_a and seeds_b):
            fixed_mean = float(np.mean([r[key] for r in fixed]))
            means = np.array(list(trained.values())) - fixed_mean
            half = t_quantile_975(len(means) - 1) * means.std(ddof=1) / math.sqrt(len(means))
            return sign * float(means.mean()), float(half), "across training seeds, against the fixed policy's mean"
    by_seed_b = {int(float(r["seed"])): r[key] for r in rows_b}
    pairs = [r[key] - by_seed_b[int(float(r["seed"]))] for r in rows_a if int(float(r["seed"])) in by_seed_b]
    if len(pairs) == len(rows_a) == len(rows_b) and len(pairs) > 1:
        d = np.array(pairs, dtype=float)
        return (
            float(d.mean()),
            t_quantile_975(len(d) - 1) * float(d.std(ddof=1)) / math.sqrt(len(d)),
            "paired over held-out episodes",
        )
    n_a, n_b = len(rows_a), len(rows_b)
    va = np.var([r[key] for r in rows_a], ddof=1) / n_a
    vb = np.var([r[key] for r in rows_b], ddof=1) / n_b
    return float(sa["mean"] - sb["mean"]), t_quantile_975(max(1, n_a + n_b - 2)) * math.sqrt(va + vb), "Welch t over episodes"


def _markdown(summary: dict, about: dict, claims_: list[dict], report: dict) -> str:
    keys = [(k, h) for k, h in COLUMNS if any(k in s for s in summary.values())]
    head = "| policy | learner | actions | trained (steps) | seeds | " + " | ".join(h for _, h in keys) + " |"
    lines = [head, "|---" * (len(keys) + 5) + "|"]
    for label, s in summary.items():
        a = about[label]
        steps = f"{a['trained_steps']:,}" if a["trained_steps"] else "-"
        seeds = " ".join(map(str, a["train_seeds"])) or "-"
        cells = [fmt(s[k]["mean"], s[k]["ci95"]) if k in s else "" for k, _ in keys]
        lines.append(f"| {label} | {a['learner']} | {a['actions']} | {steps} | {seeds} | " + " | ".join(cells) + " |")
    trained = [lab for lab in summary if about[lab]["train_seeds"]]
    across = any(summary[lab][keys[0][0]]["interval"] == "across seeds" for lab in trained)
    caption = (
        f"{report['scenario']} ({report['env']}, package {report['package']}); {report['episodes_per_policy']} held-out "
        f"episodes per run and per fixed policy (seeds {report['eval_seeds'][0]}..{report['eval_seeds'][-1]}), horizon "
        f"{report['horizon_s']} s. "
    )
    if trained:
        caption += (
            "Trained rows: mean over training seeds of each seed's mean, ± 95 % CI across seeds (Student t). "
            if across
            else "Trained rows have one training seed: ± 95 % CI over its episodes (Student t), not across seeds. "
        )
    if len(trained) < len(summary):
        caption += "Fixed policies (baselines, specs): mean ± 95 % CI over episodes (Student t)."
    text = f"## Table 2 (ours)\n\n{caption.strip()}\n\n" + "\n".join(lines) + "\n"
    if trained:
        text += "\nEach training seed's mean:\n\n| policy | seed | " + " | ".join(h for _, h in keys) + " |\n"
        text += "|---" * (len(keys) + 2) + "|\n"
        for label in trained:
            for seed in about[label]["train_seeds"]:
                cells = [number(summary[label][k]["per_seed"][str(seed)], summary[label][k]["ci95"]) for k, _ in keys]
                text += f"| {label} | {seed} | " + " | ".join(cells) + " |\n"
    if claims_:
        text += "\n## The paper's targets on this table\n\n| target | A − B, 95 % CI | test | verdict |\n|---|---|---|---|\n"
        for c in claims_:
            text += (
                f"| {c['claim']} ({c['a']} − {c['b']}) | {fmt(c['difference'], c['ci95'])} | {c['test']} | **{c['verdict']}** |\n"
            )
    if report["scenario"] == PAPER_SCENARIO:
        text += f"\n## Table 2 (paper)\n\n{PAPER_TABLE_2}"
    return text


def write_report(
    rows: list[dict], out: Path, *, scenario: str, seeds: list[int], modes: tuple[str, ...], command: str | None = None
) -> dict:
    """table2.json, table2.md and table2.png from the episode rows; returns the JSON report.
    ``command``: the command line that made it, recorded in the JSON."""
    labels = list(dict.fromkeys(r["label"] for r in rows))
    episodes = {lab: [r for r in rows if r["label"] == lab] for lab in labels}
    about = {lab: describe(episodes[lab]) for lab in labels}
    horizons = {lab: a["horizon_s"] for lab, a in about.items() if a["horizon_s"] is not None}
    if len({json.dumps(h) for h in horizons.values()}) > 1:
        raise ConfigError("horizon_s", horizons, "one horizon for every row: episodes of different lengths do not compare")
    summary = {lab: summarise_policy(episodes[lab]) for lab in labels}
    eval_seeds = sorted({int(float(r["seed"])) for r in rows})
    report = {
        **env_identity(scenario),
        "scenario": scenario,
        "package": sioux_marl.__version__,
        "command": command,
        "horizon_s": next(iter(horizons.values()), None),
        "train_seeds": seeds,
        "modes": list(modes),
        "episodes_per_policy": len(eval_seeds),
        "eval_seeds": eval_seeds,
        "rows": about,
        "summary": summary,
    }
    report["claims"] = claims(summary, episodes)
    out.mkdir(parents=True, exist_ok=True)
    (out / "table2.json").write_text(json.dumps(report, indent=2))
    (out / "table2.md").write_text(_markdown(summary, about, report["claims"], report))
    plots.bars_with_ci(
        {lab: {k: (v["mean"], v["ci95"] or 0.0) for k, v in s.items() if k != "total_reward"} for lab, s in summary.items()},
        out / "table2.png",
        f"Table 2 on {scenario}: mean ± 95% CI (trained rows: across seeds where several)",
    )
    return report
