"""A first live run: one episode with the scenario's fixed-time plan and pre-defined routes."""

from __future__ import annotations

import tempfile
from pathlib import Path

from sioux_marl.envs.demand import departures, write_routes
from sioux_marl.envs.metrics import EpisodeMetrics, summarise
from sioux_marl.envs.signals import install_programs
from sioux_marl.scenario.model import Scenario
from sioux_marl.sim import Simulation


def simulate_fixed_time(scenario: Scenario, *, seed: int = 0, demand_scale: float = 1.0, mode: str = "even",
                        backend: str = "auto", progress: bool = True, sumo_options: tuple[str, ...] = ()) -> dict[str, float]:
    """Run ``scenario.horizon_s`` seconds and return the episode metrics (see :mod:`.envs.metrics`)."""
    from tqdm.auto import tqdm

    lanes = tuple(lane for sig in scenario.signals for lane in sig.approach_lanes)
    metrics = EpisodeMetrics()
    sim = Simulation(backend)
    with tempfile.TemporaryDirectory(prefix="sioux_marl_") as tmp:
        routes = write_routes(scenario, departures(scenario, seed, demand_scale=demand_scale, mode=mode), Path(tmp) / "routes.rou.xml")
        sim.start(scenario.net_file, routes, seed=seed, options=sumo_options)
        try:
            install_programs(sim, scenario, "fixed")
            bar = tqdm(total=scenario.horizon_s, desc=f"{scenario.name} fixed-time", unit="s", disable=not progress)
            for _ in range(scenario.horizon_s):
                st = sim.step()
                metrics.add(departed=st.departed, arrived=st.arrived, vehicle_seconds=st.running, teleports=st.teleports,
                            halting_total=float(sim.lane_halting(lanes).sum()), lane_seconds=len(lanes), running=st.running, sim_time=sim.time)
                bar.update(1)
                if bar.n % 60 == 0:
                    bar.set_postfix(arrived=metrics.arrived, running=st.running, refresh=False)
            bar.close()
            result = summarise(metrics, sim)
        finally:
            sim.close()
    return result
