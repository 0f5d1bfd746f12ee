"""The simulator wrapper: the only module that imports libsumo or traci.

libsumo runs one simulation per process. :class:`Simulation` with ``backend="auto"`` takes
libsumo when the process has no live libsumo simulation and otherwise falls back to TraCI (a
``sumo`` subprocess behind a socket, slower but independent); ``backend="libsumo"`` raises
:class:`~sioux_marl.errors.SimulationInUseError` instead, and ``backend="traci"`` always uses TraCI.
Two envs never share one simulation.

Each :meth:`Simulation.step` advances one simulated second and returns that second's network
counters (:class:`SecondStats`); lane counters of watched lanes are read with one subscription call.
"""

from __future__ import annotations

import itertools
import weakref
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from sioux_marl.errors import ConfigError, SimulationInUseError, SumoNotFoundError
from sioux_marl.sumo_bin import find_binary

BACKENDS = ("auto", "libsumo", "traci")
_libsumo_owner: weakref.ref | None = None
_labels = itertools.count()


def _traci_constants():
    try:
        from traci import constants
    except ImportError as exc:
        raise SumoNotFoundError("the 'traci' package is missing; `pip install traci`") from exc
    return constants


@dataclass(frozen=True)
class SecondStats:
    departed: int
    arrived: int
    arrived_time_loss: float  # summed over this second's arrivals, from their last reading
    arrived_ids: tuple[str, ...]
    running: int
    speed_sum: float
    teleports: int


class Simulation:
    """One SUMO run. ``start`` may be called again after ``close`` (a new run, same backend rule)."""

    def __init__(self, backend: str = "auto"):
        if backend not in BACKENDS:
            raise ConfigError("backend", backend, f"one of {BACKENDS}")
        self.requested_backend = backend
        self.backend: str | None = None
        self.api = None
        self._lanes: tuple[str, ...] = ()
        self._time_loss: dict[str, float] = {}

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
        self._lanes = ()
        self._time_loss = {}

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

    def watch_lanes(self, lanes: Iterable[str]) -> None:
        """Subscribe these lanes' halting and vehicle counts, read back by :meth:`lane_counts`."""
        tc = _traci_constants()
        self._lanes = tuple(lanes)
        for lane in self._lanes:
            self.api.lane.subscribe(lane, (tc.LAST_STEP_VEHICLE_HALTING_NUMBER, tc.LAST_STEP_VEHICLE_NUMBER))

    def lane_counts(self) -> tuple[np.ndarray, np.ndarray]:
        """(halting, vehicles) per watched lane, in watch order."""
        tc = _traci_constants()
        res = self.api.lane.getAllSubscriptionResults()
        halting = np.fromiter((res[lane][tc.LAST_STEP_VEHICLE_HALTING_NUMBER] for lane in self._lanes), float, len(self._lanes))
        vehicles = np.fromiter((res[lane][tc.LAST_STEP_VEHICLE_NUMBER] for lane in self._lanes), float, len(self._lanes))
        return halting, vehicles

    def step(self) -> SecondStats:
        """Advance one second; departed vehicles are subscribed to speed and time loss."""
        tc = _traci_constants()
        api = self.api
        api.simulationStep()
        sim = api.simulation
        departed = sim.getDepartedIDList()
        for v in departed:
            api.vehicle.subscribe(v, (tc.VAR_SPEED, tc.VAR_TIMELOSS))
        arrived = sim.getArrivedIDList()
        loss = sum(self._time_loss.pop(v, 0.0) for v in arrived)
        res = api.vehicle.getAllSubscriptionResults()
        speed_sum = 0.0
        for v, vals in res.items():
            speed_sum += vals[tc.VAR_SPEED]
            self._time_loss[v] = vals[tc.VAR_TIMELOSS]
        return SecondStats(len(departed), len(arrived), loss, tuple(arrived), len(res), speed_sum, sim.getStartingTeleportNumber())

    def install_program(self, junction: str, program_id: str, phases: Sequence[tuple[float, str]]) -> None:
        """Install and switch to a static program of (duration, state) phases."""
        tl = self.api.trafficlight
        logic = tl.Logic(program_id, 0, 0, [tl.Phase(d, s) for d, s in phases])
        tl.setProgramLogic(junction, logic)
        tl.setProgram(junction, program_id)

    def set_signal_state(self, junction: str, state: str) -> None:
        self.api.trafficlight.setRedYellowGreenState(junction, state)
