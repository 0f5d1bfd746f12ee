"""Figures of the experiments (matplotlib's object-oriented API on the Agg canvas: no display,
no change to the user's pyplot backend). matplotlib is the ``[plot]`` extra."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from sioux_marl.errors import SiouxMarlError

METRICS = (
    ("arrived", "Total arrived (veh)"),
    ("average_delay_s", "Average delay (s)"),
    ("average_speed_m_s", "Average speed (m/s)"),
    ("average_queue_veh", "Average queue (veh)"),
)


def _figure(ncols: int = 1, nrows: int = 1, size=(6.4, 4.0)):
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError as exc:
        raise SiouxMarlError("plots need matplotlib: pip install sioux-marl[plot]") from exc
    fig = Figure(figsize=(size[0] * ncols, size[1] * nrows), layout="constrained")
    FigureCanvasAgg(fig)
    return fig, fig.subplots(nrows, ncols, squeeze=False)


def _save(fig, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    return path


def bars_with_ci(summary: Mapping[str, Mapping[str, tuple[float, float]]], path: Path, title: str) -> Path:
    """One panel per Table 2 metric; ``summary[label][metric] = (mean, ci half-width)``."""
    labels = list(summary)
    fig, axes = _figure(len(METRICS), 1, size=(3.6, 4.2))
    for ax, (key, name) in zip(axes[0], METRICS):
        means = [summary[lab][key][0] for lab in labels]
        errs = [summary[lab][key][1] for lab in labels]
        ax.bar(range(len(labels)), means, yerr=errs, capsize=3, color=[f"C{i}" for i in range(len(labels))])
        ax.set_xticks(range(len(labels)), labels, rotation=60, ha="right", fontsize=8)
        ax.set_title(name, fontsize=10)
    fig.suptitle(title)
    return _save(fig, path)


def _smooth(y: np.ndarray, window: int) -> np.ndarray:
    if window <= 1 or len(y) < window:
        return y
    return np.convolve(y, np.ones(window) / window, mode="valid")


def curves(
    series: Mapping[str, Sequence[Mapping[str, float]]], keys: Sequence[tuple[str, str]], path: Path, title: str, smooth: int = 5
) -> Path:
    """Training curves: one panel per (column, axis label), one line per run label (x = episode).
    Rows with ``<column>_min`` and ``_max`` (several seeds) get a band between them, smoothed as
    the line is; the label then says how many seeds."""
    fig, axes = _figure(len(keys), 1)
    for ax, (key, name) in zip(axes[0], keys):
        for i, (label, rows) in enumerate(series.items()):
            y = np.array([float(r[key]) for r in rows])
            if not len(y):
                continue
            ys = _smooth(y, smooth)
            x = np.arange(len(y) - len(ys) + 1, len(y) + 1)
            if f"{key}_min" in rows[0]:
                low, high = (_smooth(np.array([float(r[f"{key}_{edge}"]) for r in rows]), smooth) for edge in ("min", "max"))
                ax.fill_between(x, low, high, color=f"C{i}", alpha=0.2, linewidth=0)
                label = f"{label} (mean of {int(rows[0]['seeds'])} seeds, band: least to greatest)"
            else:
                ax.plot(np.arange(1, len(y) + 1), y, color=f"C{i}", alpha=0.25, linewidth=0.8)
            ax.plot(x, ys, color=f"C{i}", label=label)
        ax.set_xlabel("episode")
        ax.set_ylabel(name)
        ax.legend(fontsize=8)
    fig.suptitle(title)
    return _save(fig, path)


def per_agent_curves(rows: Sequence[Mapping[str, float]], path: Path, title: str, smooth: int = 5) -> Path:
    """Fig. 9: cumulative local reward per episode of every agent, signal agents left, routing right."""
    agents = [k[len("reward/") :] for k in rows[0] if k.startswith("reward/")] if rows else []
    fig, axes = _figure(2, 1)
    for ax, prefix, name in ((axes[0][0], "signal_", "(a) signal agents"), (axes[0][1], "route_", "(b) routing agents")):
        for i, agent in enumerate(a for a in agents if a.startswith(prefix)):
            y = _smooth(np.array([float(r[f"reward/{agent}"]) for r in rows]), smooth)
            ax.plot(np.arange(len(y)) + 1, y, color=f"C{i % 10}", linewidth=0.9, label=agent)
        ax.set_title(name)
        ax.set_xlabel("episode")
        ax.set_ylabel("cumulative local reward")
        ax.legend(fontsize=6, ncols=2)
    fig.suptitle(title)
    return _save(fig, path)


def sweep(xs: Sequence[float], summary: Mapping[str, Sequence[tuple[float, float]]], xlabel: str, path: Path, title: str) -> Path:
    """Fig. 11: each metric (mean +- CI) against the swept value."""
    fig, axes = _figure(len(summary), 1, size=(3.6, 3.6))
    for ax, (key, points) in zip(axes[0], summary.items()):
        means, errs = np.array(points).T
        ax.errorbar(xs, means, yerr=errs, marker="o", capsize=3)
        ax.set_xlabel(xlabel)
        ax.set_title(dict(METRICS).get(key, key), fontsize=10)
    fig.suptitle(title)
    return _save(fig, path)


def bars_and_line(
    xs: Sequence[float],
    bars: Sequence[tuple[float, float]],
    line: Sequence[float],
    path: Path,
    title: str,
    bar_label: str = "Total arrived (veh)",
    line_label: str = "Completion rate",
) -> Path:
    """Fig. 12: arrived vehicles as bars, completion rate as a line on a second axis."""
    fig, axes = _figure()
    ax = axes[0][0]
    means, errs = np.array(bars).T
    ax.bar([str(x) for x in xs], means, yerr=errs, capsize=3, color="C0", label=bar_label)
    ax.set_xlabel("demand multiplier")
    ax.set_ylabel(bar_label)
    twin = ax.twinx()
    twin.plot([str(x) for x in xs], line, color="C3", marker="o", label=line_label)
    twin.set_ylabel(line_label)
    twin.set_ylim(0, 1.05)
    fig.suptitle(title)
    return _save(fig, path)
