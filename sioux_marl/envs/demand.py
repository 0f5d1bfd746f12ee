"""Time-varying demand (§5.1, Table B.2, Fig. B.1): departures from fluctuation profiles, seeded.

Per OD, the flow in period p is ``ratio[p] * peak_flow * demand_scale`` (veh/h). ``even``
departures place the k-th vehicle where the cumulative expected count reaches k - 1/2, so a
period's fractional vehicle carries over to the next; ``poisson`` draws a Poisson count per period
with uniform departure times. Compliance (§5.3) is drawn per vehicle from its own stream, so the
same seed gives the same departures whatever the compliance rate. An OD with vehicle types
(:mod:`~sioux_marl.scenario.vtypes`) gives its k-th vehicle the type furthest behind its share
after k vehicles, so the types interleave evenly and draw nothing from the seed. The expected number of
departures after ``demand_scale`` may not exceed
:data:`~sioux_marl.scenario.od_table.MAX_EPISODE_VEHICLES` (a ConfigError, raised before any
departure is drawn).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from sioux_marl.errors import ConfigError
from sioux_marl.scenario.model import OD, Scenario
from sioux_marl.scenario.od_table import MAX_EPISODE_VEHICLES, expected_vehicles
from sioux_marl.scenario.vtypes import BUILTIN

DEPARTURE_MODES = ("even", "poisson")


@dataclass(frozen=True)
class Departure:
    vehicle: str
    od: int
    depart: float
    compliant: bool
    vtype: str = BUILTIN


def route_id(od: int, route: int) -> str:
    return f"od{od}_r{route}"


def _even_times(rates: np.ndarray, period_s: float) -> np.ndarray:
    """Times where the cumulative expected count of a piecewise-constant rate reaches k - 1/2."""
    per_period = rates * period_s / 3600.0
    cumulative = np.concatenate(([0.0], np.cumsum(per_period)))
    targets = np.arange(0.5, cumulative[-1], 1.0)
    edges = np.arange(len(cumulative)) * period_s
    return np.interp(targets, cumulative, edges)  # monotone: zero-rate periods are skipped over


def _vehicle_types(od: OD, n: int) -> list[str]:
    if len(od.vehicle_types) < 2:
        return [od.vehicle_types[0][0] if od.vehicle_types else BUILTIN] * n
    ids = [vid for vid, _ in od.vehicle_types]
    shares = np.array([share for _, share in od.vehicle_types])
    given = np.zeros(len(ids))
    out = []
    for k in range(1, n + 1):
        t = int(np.argmax(shares * k - given))
        given[t] += 1
        out.append(ids[t])
    return out


def _poisson_times(rates: np.ndarray, period_s: float, rng: np.random.Generator) -> np.ndarray:
    counts = rng.poisson(rates * period_s / 3600.0)
    return np.concatenate([np.sort(rng.uniform(p * period_s, (p + 1) * period_s, n)) for p, n in enumerate(counts)])


def departures(
    scenario: Scenario, seed: int, *, demand_scale: float = 1.0, spacing: str = "even", compliance: float = 1.0
) -> list[Departure]:
    """All departures of one episode, sorted by time then vehicle id; ``spacing``: the env's
    ``departures`` setting, ``even`` or ``poisson``."""
    if spacing not in DEPARTURE_MODES:
        raise ConfigError("departures", spacing, f"one of {DEPARTURE_MODES}")
    if not _real(demand_scale) or not demand_scale >= 0:
        raise ConfigError("demand_scale", demand_scale, "a finite number >= 0")
    if not _real(compliance) or not 0.0 <= compliance <= 1.0:
        raise ConfigError("compliance", compliance, "a number in [0, 1]")
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
        raise ConfigError("seed", seed, "an integer >= 0")
    base = math.fsum(expected_vehicles(od, scenario.profiles, scenario.period_s) for od in scenario.ods)
    if not math.isfinite(base):  # only a Scenario built by hand gets here: load_scenario refuses these
        raise ConfigError("scenario", scenario.name, "a scenario whose flows and profile ratios are finite numbers")
    # Checked on the expectation, before the per-vehicle arrays exist; a Poisson draw exceeds it by
    # a few standard deviations at most.
    if not base * demand_scale <= MAX_EPISODE_VEHICLES:
        cap = MAX_EPISODE_VEHICLES / base if base > 0 else math.inf
        raise ConfigError(
            "demand_scale",
            demand_scale,
            f"a number in [0, {cap:.6g}]: scenario {scenario.name!r} schedules {base:.6g} "
            f"vehicles per episode at scale 1, and an episode may hold at most {MAX_EPISODE_VEHICLES:,}",
        )
    demand_rng, compliance_rng = np.random.default_rng(seed).spawn(2)
    out = []
    for od in scenario.ods:
        rates = np.asarray(scenario.profiles[od.profile]) * od.peak_flow * demand_scale
        times = (
            _even_times(rates, scenario.period_s) if spacing == "even" else _poisson_times(rates, scenario.period_s, demand_rng)
        )
        types = _vehicle_types(od, len(times))
        out += [Departure(f"{od.index}.{k}", od.index, round(float(t), 2), False, types[k]) for k, t in enumerate(times)]
    out.sort(key=lambda d: (d.depart, d.od, d.vehicle))
    draws = compliance_rng.random(len(out))
    return [Departure(d.vehicle, d.od, d.depart, bool(u < compliance), d.vtype) for d, u in zip(out, draws)]


@dataclass(frozen=True)
class EpisodeDemand:
    """What one episode's SUMO run is fed: its route files, the SUMO options they need, and how
    the routing agents tell compliant vehicles (:meth:`~sioux_marl.envs.routing.RouteBank.reset`)."""

    routes: tuple[Path, ...]
    options: tuple[str, ...]
    noncompliant: tuple[str, ...]  # the OD model's vehicles that keep their route
    source: tuple[int, float] | None  # replayed route files: (episode seed, compliance)


def episode_demand(scenario: Scenario, config, seed: int, folder: Path) -> EpisodeDemand:
    """The demand of the episode of ``seed`` under ``config`` (an env's EnvConfig, its demand model
    resolved): the OD model's departures written to ``folder``, or the scenario's own route files."""
    if config.demand_model == "source":
        options = ("--begin", f"{scenario.source_begin_s:g}", "--scale", f"{config.demand_scale:g}")
        return EpisodeDemand(scenario.source_routes, options, (), (seed, config.compliance))
    drawn = departures(scenario, seed, demand_scale=config.demand_scale, spacing=config.departures, compliance=config.compliance)
    deps = [d for d in drawn if d.depart < config.horizon_s]
    routes = write_routes(scenario, deps, folder / "routes.rou.xml")
    return EpisodeDemand((routes,), (), tuple(d.vehicle for d in deps if not d.compliant), None)


def _real(x) -> bool:
    return isinstance(x, numbers.Real) and not isinstance(x, bool) and math.isfinite(x)


def write_routes(scenario: Scenario, deps: list[Departure], path: Path) -> Path:
    """A SUMO route file: the vehicle types, every OD's routes, and the vehicles on the
    pre-defined route (route agents change it at run time)."""
    v = scenario.vehicle
    lines = ["<routes>"]
    if BUILTIN not in scenario.vehicle_types:
        lines.append(
            f'  <vType id="{BUILTIN}" length="{v.length_m:g}" accel="{v.accel_m_s2:g}" decel="{v.decel_m_s2:g}"'
            f' maxSpeed="{v.max_speed_m_s:g}"/>'
        )
    for vid, attrs in scenario.vehicle_types.items():
        lines.append(f"  <vType id={quoteattr(vid)}" + "".join(f" {k}={quoteattr(a)}" for k, a in attrs.items()) + "/>")
    for od in scenario.ods:
        lines += [f'  <route id="{route_id(od.index, r.index)}" edges="{" ".join(r.edges)}"/>' for r in od.routes]
    lines += [
        f'  <vehicle id={quoteattr(d.vehicle)} type={quoteattr(d.vtype)} route="{route_id(d.od, 0)}" depart="{d.depart:.2f}"'
        ' departLane="best" departSpeed="max"/>'
        for d in deps
    ]
    lines.append("</routes>")
    path = Path(path)
    path.write_text("\n".join(lines) + "\n")
    return path
