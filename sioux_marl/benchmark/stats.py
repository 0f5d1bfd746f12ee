"""Statistics and reports of the benchmark: mean, sample std and 95 % Student-t CI per metric, a
Table 2-like Markdown table, and JSON reports that record the env id and scenario hash.

    summary = summarise(results)                 # per metric: mean, std, ci95, n
    write_report(summary, "runs/joint/evaluation.json", results)   # + evaluation.md
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from sioux_marl.scenario.identity import env_identity
from sioux_marl.version import ENV_ID, __version__

# Table 2's metrics, then Fig. 12's completion rate and Eq. 17's total reward: (key, Markdown header).
# Time loss and waiting time average over arrived trips only, so a gridlock that lets few vehicles
# arrive can look good on them; the delay of all trips (arrived, running and never inserted) and the
# backlog cannot be gamed that way.
METRICS = (
    ("arrived", "arrived (veh)"),
    ("average_delay_s", "time loss (s)"),
    ("average_waiting_s", "waiting (s)"),
    ("average_delay_all_s", "delay, all trips (s)"),
    ("backlog", "backlog (veh)"),
    ("average_speed_m_s", "speed (m/s)"),
    ("average_queue_veh", "queue (veh)"),
    ("completion_rate", "completion"),
    ("total_reward", "total reward"),
)
# Two-sided 95% Student t quantiles t_{0.975, df}, df = 1..30; beyond, a Cornish-Fisher expansion.
_T975 = (
    12.706,
    4.303,
    3.182,
    2.776,
    2.571,
    2.447,
    2.365,
    2.306,
    2.262,
    2.228,
    2.201,
    2.179,
    2.160,
    2.145,
    2.131,
    2.120,
    2.110,
    2.101,
    2.093,
    2.086,
    2.080,
    2.074,
    2.069,
    2.064,
    2.060,
    2.056,
    2.052,
    2.048,
    2.045,
    2.042,
)


def t_quantile_975(df: int) -> float:
    """The 97.5% quantile of Student's t with ``df`` degrees of freedom (two-sided 95% intervals)."""
    if df < 1:
        raise ValueError(f"degrees of freedom must be >= 1, got {df}")
    if df <= len(_T975):
        return _T975[df - 1]
    z = 1.959963984540054
    return (
        z
        + (z**3 + z) / (4 * df)
        + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * df**2)
        + (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / (384 * df**3)
    )


def summarise(results: Sequence[Mapping[str, float]]) -> dict[str, dict[str, float | None]]:
    """Per metric: mean, sample std, 95% CI half-width ``t * std / sqrt(n)`` (None for n < 2) and n."""
    out = {}
    for key, _ in METRICS:
        values = np.array([r[key] for r in results if key in r], dtype=np.float64)
        if not len(values):
            continue
        n = len(values)
        std = float(values.std(ddof=1)) if n > 1 else None
        ci = t_quantile_975(n - 1) * std / math.sqrt(n) if n > 1 else None
        out[key] = {"mean": float(values.mean()), "std": std, "ci95": ci, "n": n}
    return out


def places(ci: float | None) -> int:
    """Decimal places that two significant digits of ``ci`` need (0 for ci >= 10 and for no ci)."""
    if ci is None or not math.isfinite(ci) or ci == 0:
        return 0
    return max(0, 1 - math.floor(math.log10(abs(ci))))


def number(value: float, ci: float | None) -> str:
    """``value`` at the digits ``ci`` justifies; four significant digits where there is no spread."""
    if ci is None or not math.isfinite(ci) or ci == 0:
        return f"{value:.4g}"
    return f"{value:.{places(ci)}f}"


def fmt(mean: float, ci: float | None) -> str:
    """``mean ± ci`` with the digits the interval justifies (``0.437 ± 0.051``, ``3476 ± 102``)."""
    if ci is None or not math.isfinite(ci):
        return f"{mean:.4g}"
    return f"{number(mean, ci)} ± {number(ci, ci)}"


def format_cell(stat: Mapping[str, float | None] | None) -> str:
    """One metric's table cell: ``mean ± 95% CI`` at the digits the CI justifies (the mean alone
    without a CI; empty without a value)."""
    if stat is None:
        return ""
    return fmt(stat["mean"], stat["ci95"])


def markdown_table(summaries: Mapping[str, Mapping[str, Mapping[str, float | None]]]) -> str:
    """A Table 2-like Markdown table, one row per label: ``mean ± 95% CI`` per metric."""
    keys = [(k, h) for k, h in METRICS if any(k in s for s in summaries.values())]
    lines = ["| policy | " + " | ".join(h for _, h in keys) + " |", "|---" * (len(keys) + 1) + "|"]
    for label, summary in summaries.items():
        cells = [format_cell(summary.get(key)) for key, _ in keys]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_report(
    summary: Mapping[str, Any],
    path: str | Path,
    results: Sequence[Mapping] = (),
    title: str = "evaluation",
    label: str = "maa2c",
    about: Mapping[str, Any] | None = None,
    scenario: Any = None,
) -> tuple[Path, Path]:
    """Write ``summary`` (and the per-episode ``results``) as JSON to ``path`` and a Markdown table
    beside it (same name, ``.md``); returns both paths. ``about`` (e.g. the run, its mode and
    whether actions were greedy) goes into the JSON as fields, so that a reader need not parse the title.
    The JSON also records the env id (``env``) and, for ``scenario`` (default: ``about["scenario"]``),
    its ``scenario_hash``: numbers of another env version or scenario content do not compare; and
    the package version that wrote it (``package``)."""
    about = dict(about or {})
    scenario = about.get("scenario") if scenario is None else scenario
    identity = {"env": ENV_ID} if scenario is None else env_identity(scenario, about.get("env_config"))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # about's own "scenario" (the name or folder the run was given) wins over the scenario's name.
    report = {"title": title, **identity, "package": __version__, **about, "summary": summary, "episodes": list(results)}
    path.write_text(json.dumps(report, indent=2))
    md = path.with_suffix(".md")
    n = max((s["n"] for s in summary.values()), default=0)
    md.write_text(f"## {title}\n\n{n} episodes, mean ± 95% CI (Student t)\n\n" + markdown_table({label: summary}))
    return path, md
