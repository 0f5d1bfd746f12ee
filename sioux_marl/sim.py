"""The simulator wrapper: the only module that imports libsumo or traci.

libsumo runs one simulation per process. :class:`Simulation` with ``backend="auto"`` takes
libsumo when the process has no live libsumo simulation and otherwise falls back to TraCI (a
``sumo`` subprocess behind a socket, slower but independent); ``backend="libsumo"`` raises
:class:`~sioux_marl.errors.SimulationInUseError` instead, and ``backend="traci"`` always uses TraCI.
Two envs never share one simulation.

Each :meth:`Simulation.step` advances one simulated second and returns that second's network
counters (:class:`SecondStats`); trip averages come from SUMO's tripinfo statistics
(tripinfo devices on every vehicle, output discarded), so they equal tripinfo output.
"""

from __future__ import annotations

import itertools
import os
import weakref
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from sioux_marl.errors import ConfigError, SimulationInUseError, SumoNotFoundError
from sioux_marl.sumo_bin import find_binary

BACKENDS = ("auto", "libsumo", "traci")
_libsumo_owner: weakref.ref | None = None
_labels = itertools.count()


@dataclass(frozen=True)
class SecondStats:
    departed: int
    arrived_ids: tuple[str, ...]
    running: int
    teleports: int

    @property
    def arrived(self) -> int:
        return len(self.arrived_ids)


@dataclass(frozen=True)
class TripStats:
    """SUMO's own averages over completed trips (the numbers tripinfo output would give)."""

    count: int
    time_loss_mean: float
    route_length_mean: float


class Simulation:
    """One SUMO run. ``start`` may be called again after ``close`` (a new run, same backend rule)."""

    def __init__(self, backend: str = "auto"):
        if backend not in BACKENDS:
            raise ConfigError("backend", backend, f"one of {BACKENDS}")
        self.requested_backend = backend
        self.backend: str | None = None
        self.api = None

    @property
    def running(self) -> bool:
        return self.api is not None

    def _take_libsumo(self) -> bool:
        global _libsumo_owner
        owner = _libsumo_owner() if _libsumo_owner is not None else None
        if owner is not None and owner is not self and owner.running:
            if self.requested_backend == "libsumo":
                raise SimulationInUseError(
                    "libsumo already runs a simulation in this process (libsumo allows one per process); "
                    "close that env first, use backend='traci'/'auto', or run the env in a subprocess"
                )
            return False
        _libsumo_owner = weakref.ref(self)
        return True

    def start(self, net_file, route_file, *, seed: int, additional: Sequence[str] = (), time_to_teleport: float = 300.0,
              gui: bool = False, options: Sequence[str] = ()) -> None:
        if self.running:
            self.close()
        binary = find_binary("sumo-gui" if gui else "sumo")
        cmd = [binary, "-n", str(net_file), "-r", str(route_file), "--seed", str(int(seed)), "--step-length", "1",
               "--time-to-teleport", f"{time_to_teleport:g}", "--no-step-log", "true", "--no-warnings", "true",
               "--duration-log.disable", "true", "--collision.action", "warn", *options]
        if "--tripinfo-output" not in options:  # tripinfo devices feed trip_stats(); the file is not needed
            cmd += ["--tripinfo-output", os.devnull]
        if additional:
            cmd += ["-a", ",".join(str(a) for a in additional)]
        if gui:
            cmd += ["--start", "true", "--quit-on-end", "true"]
        use_libsumo = self.requested_backend != "traci" and not gui and self._take_libsumo()
        if use_libsumo:
            try:
                import libsumo
            except ImportError as exc:
                raise SumoNotFoundError("the 'libsumo' package is missing; `pip install libsumo`") from exc
            libsumo.start(cmd)
            self.api, self.backend = libsumo, "libsumo"
        else:
            import traci

            label = f"sioux_marl_{next(_labels)}"
            traci.start(cmd, label=label)
            self.api, self.backend = traci.getConnection(label), "traci"

    def close(self) -> None:
        """Idempotent: closing a closed simulation does nothing."""
        if self.api is None:
            return
        api, self.api = self.api, None
        try:
            api.close()
        except Exception:  # the SUMO side may already be gone (e.g. sumo-gui closed by the user)
            pass

    def __del__(self):
        self.close()

    @property
    def time(self) -> float:
        return self.api.simulation.getTime()

    def step(self) -> SecondStats:
        """Advance one second and return its network counters."""
        api = self.api
        api.simulationStep()
        sim = api.simulation
        return SecondStats(sim.getDepartedNumber(), sim.getArrivedIDList(), api.vehicle.getIDCount(), sim.getStartingTeleportNumber())

    # Plain getters rather than subscriptions: with libsumo a direct call costs less than the
    # dict-of-dicts that getAllSubscriptionResults builds every second.
    def lane_halting(self, lanes: Sequence[str]) -> np.ndarray:
        get = self.api.lane.getLastStepHaltingNumber
        return np.fromiter((get(lane) for lane in lanes), float, len(lanes))

    def edge_counts(self, edges: Sequence[str]) -> np.ndarray:
        get = self.api.edge.getLastStepVehicleNumber
        return np.fromiter((get(e) for e in edges), float, len(edges))

    def edge_halting(self, edges: Sequence[str]) -> np.ndarray:
        get = self.api.edge.getLastStepHaltingNumber
        return np.fromiter((get(e) for e in edges), float, len(edges))

    def edge_vehicles(self, edge: str) -> tuple[str, ...]:
        return self.api.edge.getLastStepVehicleIDs(edge)

    def detector_counts(self, detectors: Sequence[str]) -> np.ndarray:
        get = self.api.lanearea.getLastStepVehicleNumber
        return np.fromiter((get(d) for d in detectors), float, len(detectors))

    def lead_waiting_times(self, lanes: Sequence[str], halting: np.ndarray) -> np.ndarray:
        """Waiting time (since it stopped) of each lane's front vehicle; 0 where nothing halts."""
        out = np.zeros(len(lanes))
        ids, wait = self.api.lane.getLastStepVehicleIDs, self.api.vehicle.getWaitingTime
        for i in np.flatnonzero(halting):
            vehicles = ids(lanes[i])
            if vehicles:
                out[i] = wait(vehicles[-1])  # SUMO lists a lane's vehicles back to front
        return out

    def set_route(self, vehicle: str, edges: Sequence[str]) -> None:
        self.api.vehicle.setRoute(vehicle, list(edges))

    def route_of(self, vehicle: str) -> tuple[str, ...]:
        return tuple(self.api.vehicle.getRoute(vehicle))

    def trip_stats(self) -> TripStats:
        p = self.api.simulation.getParameter
        count = int(float(p("", "device.tripinfo.count")))
        if count == 0:
            return TripStats(0, 0.0, 0.0)
        return TripStats(count, float(p("", "device.tripinfo.timeLoss")), float(p("", "device.tripinfo.routeLength")))

    def running_distance(self) -> float:
        """Metres driven so far by the vehicles still in the network."""
        get = self.api.vehicle.getDistance
        return float(sum(get(v) for v in self.api.vehicle.getIDList()))

    def signal_states(self, junctions: Sequence[str]) -> dict[str, str]:
        get = self.api.trafficlight.getRedYellowGreenState
        return {j: get(j) for j in junctions}

    def install_program(self, junction: str, program_id: str, phases: Sequence[tuple[float, str]]) -> None:
        """Install and switch to a static program of (duration, state) phases."""
        tl = self.api.trafficlight
        logic = tl.Logic(program_id, 0, 0, [tl.Phase(d, s) for d, s in phases])
        tl.setProgramLogic(junction, logic)
        tl.setProgram(junction, program_id)

    def set_signal_state(self, junction: str, state: str) -> None:
        self.api.trafficlight.setRedYellowGreenState(junction, state)
