"""Headless ``rgb_array`` renderer of the network state.

Roads are drawn as segments between junction coordinates, each direction shifted a little to
the right of travel so both directions of a road stay visible, and coloured by queue (halting
vehicles on the edge) through a fixed colour map: green at 0 to red at :data:`QUEUE_SATURATION`
and above. Each signalized junction is a marker coloured by its current state string: green if
any link is green (``G``/``g``), else yellow if any is amber (``y``/``Y``), else red; a junction
missing from ``signal_state`` is drawn dark grey. Priority and external nodes are small grey dots.

matplotlib is an optional extra, imported lazily, and used only through its object-oriented API
with the Agg canvas, so rendering needs no display and never touches the user's pyplot backend.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from sioux_marl.errors import SiouxMarlError
from sioux_marl.scenario.model import natural_key, signal_agent_id

if TYPE_CHECKING:
    from sioux_marl.scenario.model import Scenario

QUEUE_SATURATION = 10.0  # halting vehicles at which an edge is fully red
GREEN = (0.10, 0.70, 0.20, 1.0)
YELLOW = (1.00, 0.80, 0.00, 1.0)
RED = (0.85, 0.05, 0.05, 1.0)
UNKNOWN = (0.25, 0.25, 0.25, 1.0)
_DPI = 100.0


def signal_colour(state: str | None) -> tuple[float, float, float, float]:
    """RGBA of a signalized junction for its SUMO state string (``None``: state unknown)."""
    if state is None:
        return UNKNOWN
    if "G" in state or "g" in state:
        return GREEN
    if "y" in state or "Y" in state:
        return YELLOW
    return RED


class NetworkRenderer:
    """Draws frames of one scenario; geometry and artists are built once, frames only recolour."""

    def __init__(self, scenario: Scenario, width_px: int = 800, height_px: int = 800) -> None:
        try:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.collections import LineCollection
            from matplotlib.colors import LinearSegmentedColormap
            from matplotlib.figure import Figure
        except ImportError as e:  # pragma: no cover - depends on the installed extras
            raise SiouxMarlError(
                "rendering needs matplotlib, which is not installed; install it with: pip install sioux-marl[plot]"
            ) from e
        if int(width_px) < 16 or int(height_px) < 16:
            raise SiouxMarlError(f"frame size {width_px}x{height_px} px is invalid; allowed: at least 16x16")
        self.width_px, self.height_px = int(width_px), int(height_px)
        # Own green-amber-red map: stock diverging maps fade to near-white mid-range on white.
        self._cmap = LinearSegmentedColormap.from_list("queue", [GREEN, (0.95, 0.6, 0.0, 1.0), RED])

        self.edge_ids: tuple[str, ...] = tuple(sorted(scenario.edges, key=natural_key))
        self.signal_junctions: tuple[str, ...] = tuple(s.junction for s in scenario.signals)
        signalized = {n for s in scenario.signals for n in s.junctions}
        plain = sorted((n for n in scenario.nodes if n not in signalized), key=natural_key)

        xy = np.array(list(scenario.nodes.values()), dtype=float)
        lo, hi = xy.min(axis=0), xy.max(axis=0)
        # Limits grown to the pixel aspect ratio give equal x/y scale without set_aspect,
        # which would fight fixed limits on a full-figure axes.
        centre = (lo + hi) / 2.0
        half = (hi - lo) / 2.0 + 0.06 * float(max(hi[0] - lo[0], hi[1] - lo[1], 1.0))
        px_ratio = self.width_px / self.height_px
        half = np.maximum(half, [half[1] * px_ratio, half[0] / px_ratio])

        # Offsets and trims are sized in pixels so both directions stay apart and clear of the
        # junction markers whatever the network's extent (Sioux Falls has long external links).
        scale = min(self.width_px, self.height_px) / 800.0
        line_px, marker_px = max(1.0, 2.5 * scale) * _DPI / 72.0, max(3.0, 11.0 * scale)
        m_per_px = 2.0 * half[0] / self.width_px
        offset, trim_m = 0.9 * line_px * m_per_px, (marker_px / 2.0 + 2.0) * m_per_px
        segments = np.empty((len(self.edge_ids), 2, 2))
        lane: dict[tuple[str, str], int] = {}  # parallel edges between two junctions: drawn side by side
        for i, eid in enumerate(self.edge_ids):
            e = scenario.edges[eid]
            a = np.asarray(scenario.nodes[e.src], dtype=float)
            b = np.asarray(scenario.nodes[e.dst], dtype=float)
            d = b - a
            norm = float(np.hypot(*d)) or 1.0
            right = np.array([d[1], -d[0]]) / norm  # right of travel, y up
            trim = d / norm * min(trim_m, 0.3 * norm)
            nth = lane[(e.src, e.dst)] = lane.get((e.src, e.dst), -1) + 1
            shift = offset * (1 + 2 * nth) * right
            segments[i] = (a + trim + shift, b - trim + shift)

        self._fig = Figure(figsize=(self.width_px / _DPI, self.height_px / _DPI), dpi=_DPI)
        self._fig.patch.set_facecolor("white")
        self._canvas = FigureCanvasAgg(self._fig)
        ax = self._fig.add_axes((0.0, 0.0, 1.0, 1.0))
        ax.set_axis_off()
        ax.set_xlim(centre[0] - half[0], centre[0] + half[0])
        ax.set_ylim(centre[1] - half[1], centre[1] + half[1])

        self._roads = LineCollection(segments, linewidths=line_px * 72.0 / _DPI, capstyle="butt")
        ax.add_collection(self._roads)
        if plain:
            pxy = np.array([scenario.nodes[n] for n in plain], dtype=float)
            small = (0.5 * marker_px * 72.0 / _DPI) ** 2
            ax.scatter(pxy[:, 0], pxy[:, 1], s=small, c=[(0.6, 0.6, 0.6)], zorder=2)
        # a light joined over several junctions is drawn at their centre
        sxy = np.array([np.mean([scenario.nodes[n] for n in s.junctions], axis=0) for s in scenario.signals], float)
        sxy = sxy.reshape(-1, 2)
        self._signals = ax.scatter(
            sxy[:, 0],
            sxy[:, 1],
            s=(marker_px * 72.0 / _DPI) ** 2,
            c=[UNKNOWN] * len(sxy),
            edgecolors="black",
            linewidths=max(0.5, scale),
            zorder=3,
        )
        self._label = ax.text(
            0.01, 0.99, "", transform=ax.transAxes, ha="left", va="top", fontsize=max(6.0, 12.0 * scale), family="monospace"
        )

    def queue_colours(self, edge_queue: Mapping[str, float]) -> np.ndarray:
        """(n_edges, 4) RGBA per edge in :attr:`edge_ids` order; missing edges count as 0."""
        q = np.array([float(edge_queue.get(e, 0.0)) for e in self.edge_ids], dtype=float)
        return np.asarray(self._cmap(np.clip(np.nan_to_num(q) / QUEUE_SATURATION, 0.0, 1.0)))

    def frame(
        self,
        edge_queue: Mapping[str, float],
        signal_state: Mapping[str, str],
        sim_time: float | None = None,
    ) -> np.ndarray:
        """(H, W, 3) uint8 image; ``signal_state`` is keyed by junction id (or ``signal_<id>``)."""
        self._roads.set_colors(self.queue_colours(edge_queue))
        states: list[str | None] = [signal_state.get(j, signal_state.get(signal_agent_id(j))) for j in self.signal_junctions]
        self._signals.set_facecolors([signal_colour(s) for s in states])
        self._label.set_text("" if sim_time is None else f"t = {sim_time:7.0f} s")
        self._canvas.draw()
        rgba = np.asarray(self._canvas.buffer_rgba())
        # Copy: the canvas buffer is reused by the next draw.
        return rgba[: self.height_px, : self.width_px, :3].copy()
