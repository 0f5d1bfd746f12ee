"""The simulator wrapper: the only module that imports libsumo or traci.

libsumo runs one simulation per process. :class:`Simulation` with ``backend="auto"`` takes
libsumo when the process has no live libsumo simulation and otherwise falls back to TraCI (a
``sumo`` subprocess behind a socket, slower but independent); ``backend="libsumo"`` raises
:class:`~sioux_marl.errors.SimulationInUseError` instead, and ``backend="traci"`` always uses TraCI.
Two envs never share one simulation.

:meth:`Simulation.advance` runs the seconds of one control step, applying the signal settings due
at each second, and returns the stretch's network counters (:class:`Stretch`), the watched lanes'
halting vehicle-seconds among them: read after each second (``halting_counts="per_second"``), or
summed by SUMO itself in a laneData (``"lane_data"``, :func:`~sioux_marl.lane_data.lane_data_xml`; one read per stretch,
plus the vehicles inserted halting, which a laneData does not see in their first second). Trip
averages come from SUMO's tripinfo statistics (``--duration-log.statistics``), so they equal what
tripinfo output would give.
:meth:`Simulation.demand` adds what tripinfo with ``--tripinfo-output.write-unfinished`` and
``--tripinfo-output.write-undeparted`` would add: the vehicles due by now (scheduled departure
<= now, SUMO's rule for an undeparted trip), including those SUMO could not insert yet.
"""

from __future__ import annotations

import contextlib
import io
import itertools
import subprocess
import weakref
from collections.abc import Sequence

import numpy as np

from sioux_marl.due import DueDepartures
from sioux_marl.errors import ConfigError, SimulationInUseError, SimulationStartError, SumoNotFoundError
from sioux_marl.lane_data import LaneData
from sioux_marl.sim_reads import NetworkReads
from sioux_marl.sim_records import Demand, Stretch, TripStats
from sioux_marl.sumo_bin import sumo_command

BACKENDS = ("auto", "libsumo", "traci")
_libsumo_owner: weakref.ref | None = None
_labels = itertools.count()


class _HotCalls:
    """The calls made every simulated second or for every vehicle. With libsumo they bind the SWIG
    builtins, which skip a Python wrapper frame each (libsumo's own simulationStep wrapper only adds
    step-listener dispatch, which this package does not use)."""

    def __init__(self, api):
        native = getattr(api, "_libsumo", None)

        def pick(name: str, public):
            return getattr(native, name, public) if native is not None else public

        self.step = pick("simulation_step", api.simulationStep)
        self.departed = pick("simulation_getDepartedIDList", api.simulation.getDepartedIDList)
        self.arrived = pick("simulation_getArrivedIDList", api.simulation.getArrivedIDList)
        self.teleports = pick("simulation_getStartingTeleportNumber", api.simulation.getStartingTeleportNumber)
        self.halting = pick("lane_getLastStepHaltingNumber", api.lane.getLastStepHaltingNumber)
        self.distance = pick("vehicle_getDistance", api.vehicle.getDistance)
        self.edge_vehicles = pick("edge_getLastStepVehicleIDs", api.edge.getLastStepVehicleIDs)
        self.edge_count = pick("edge_getLastStepVehicleNumber", api.edge.getLastStepVehicleNumber)
        self.set_route_id = pick("vehicle_setRouteID", api.vehicle.setRouteID)
        self.lane_count = pick("lane_getLastStepVehicleNumber", api.lane.getLastStepVehicleNumber)
        self.lane_vehicles = pick("lane_getLastStepVehicleIDs", api.lane.getLastStepVehicleIDs)
        self.waiting_time = pick("vehicle_getWaitingTime", api.vehicle.getWaitingTime)
        self.parameter = pick("simulation_getParameter", api.simulation.getParameter)
        self.loaded = pick("simulation_getLoadedIDList", api.simulation.getLoadedIDList)
        self.depart_delay = pick("vehicle_getDepartDelay", api.vehicle.getDepartDelay)
        self.departure = pick("vehicle_getDeparture", api.vehicle.getDeparture)
        self.time_loss = pick("vehicle_getTimeLoss", api.vehicle.getTimeLoss)
        self.time = pick("simulation_getTime", api.simulation.getTime)
        self.set_signal_state = pick("trafficlight_setRedYellowGreenState", api.trafficlight.setRedYellowGreenState)
        self.lane_id = pick("vehicle_getLaneID", api.vehicle.getLaneID)
        self.speed = pick("vehicle_getSpeed", api.vehicle.getSpeed)


class Simulation(NetworkReads):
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

    def start(
        self,
        net_file,
        route_file,
        *,
        seed: int,
        additional: Sequence[str] = (),
        time_to_teleport: float,
        gui: bool = False,
        options: Sequence[str] = (),
        lane_data: Sequence[str] | None = None,
    ) -> None:
        """``lane_data``: the watched lanes, where ``additional`` holds :func:`~sioux_marl.lane_data.lane_data_xml` of them,
        so that :meth:`advance` takes their halting vehicle-seconds from SUMO's sums."""
        if self.running:
            self.close()
        cmd = sumo_command(
            net_file, route_file, seed=seed, additional=additional, time_to_teleport=time_to_teleport, gui=gui, options=options
        )
        use_libsumo = self.requested_backend != "traci" and not gui and self._take_libsumo()
        if use_libsumo:
            try:
                import libsumo
            except ImportError as exc:
                raise SumoNotFoundError("the 'libsumo' package is missing; `pip install libsumo`") from exc
            try:
                libsumo.start(cmd)
            except Exception as exc:  # libsumo raises TraCIException / FatalTraCIError
                raise SimulationStartError(f"SUMO did not start: {exc} (command: {' '.join(cmd)})") from exc
            self.api, self.backend = libsumo, "libsumo"
        else:
            self.api, self.backend = _start_traci(cmd), "traci"
        self._hot = _HotCalls(self.api)
        self._alive: dict[str, None] = {}  # departed, not arrived; a dict keeps a deterministic order
        self._arrived_total = 0
        self._trips: TripStats | None = None  # SUMO's trip averages as of _arrived_total arrivals
        self._departure_sum = 0.0
        self._due = DueDepartures()
        self._loaded_at, self._loaded_seen = float("nan"), 0  # when SUMO's loaded list was last read, and its length then
        self._read_loaded()  # SUMO loads the first vehicles while starting
        self._lane_data = None if lane_data is None else LaneData(self.api, self._hot, lane_data)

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

    def advance(self, schedule: Sequence[Sequence[tuple[str, str]]], lanes: Sequence[str], routes: bool = False) -> Stretch:
        """One simulated second per entry of ``schedule`` (the (junction, state) settings due at its
        start); ``routes``: read each departing vehicle's route the second it departs (a vehicle may
        be gone by the stretch's end). One tight loop, as it runs every simulated second."""
        hot, alive, get_route, summed = self._hot, self._alive, self.api.vehicle.getRoute, self._lane_data
        if summed is not None and lanes is not summed.lanes and tuple(lanes) != summed.lanes:
            raise ValueError("advance() must watch the lanes that start(lane_data=...) gave SUMO's laneData")
        per_second = summed is None
        inserted_halting = summed.inserted_halting if summed is not None else None
        step, departed_ids, arrived_ids, teleported, set_state, halting, loaded_ids = (
            hot.step,
            hot.departed,
            hot.arrived,
            hot.teleports,
            hot.set_signal_state,
            hot.halting,
            hot.loaded,
        )
        rows: list[list[int]] = []
        arrived: list[str] = []
        departed_list: list[str] = []
        departed_routes: list[tuple[str, ...]] = []
        vehicle_seconds = teleports = 0
        time, note_loaded = hot.time, self._note_loaded
        now = self._read_loaded()  # vehicles added through the API since the last step count too
        departure_sum = 0.0
        for settings in schedule:
            for junction, state in settings:
                set_state(junction, state)
            step()
            new, gone = departed_ids(), arrived_ids()
            if new:
                departure_sum += len(new) * now  # SUMO inserts at the step's start time
                if not per_second:
                    inserted_halting(new)
            now = time()
            # SUMO reads the route file ahead in batches (--route-steps), so this is mostly empty.
            loaded = loaded_ids()
            if loaded:
                note_loaded(loaded, now)
            for v in new:
                alive[v] = None
            for v in gone:
                del alive[v]
            departed_list += new
            if routes and new:
                departed_routes += [tuple(get_route(v)) for v in new]
            arrived += gone
            self._arrived_total += len(gone)
            vehicle_seconds += len(alive)
            teleports += teleported()
            if per_second:
                rows.append(list(map(halting, lanes)))
        self._departure_sum += departure_sum
        if per_second:
            seconds = np.array(rows, dtype=float).reshape(len(schedule), len(lanes))
            halting_seconds, last = seconds.sum(axis=0), seconds[-1]
        else:
            halting_seconds, last = summed.take(), self.lane_halting(lanes)
        return Stretch(
            len(departed_list),
            arrived,
            vehicle_seconds,
            teleports,
            len(alive),
            halting_seconds,
            last,
            departed_list,
            departed_routes,
        )

    def running_vehicles(self) -> tuple[str, ...]:
        """The vehicles in the network now (departed, not arrived), in departure order."""
        return tuple(self._alive)

    def add_route(self, route_id: str, edges: Sequence[str]) -> None:
        """Register a route (its first edge is where vehicles switched to it must be)."""
        self.api.route.add(route_id, list(edges))

    def set_route_id(self, vehicle: str, route_id: str) -> None:
        """Switch a vehicle to a registered route (cheaper than sending its edges with ``setRoute``)."""
        self._hot.set_route_id(vehicle, route_id)

    def trip_stats(self) -> TripStats:
        """Read from SUMO only when a vehicle arrived since the last read (they change only then;
        SUMO's getParameter formats and parses strings, several microseconds a call)."""
        if self._trips is None or self._trips.count != self._arrived_total:
            p = self._hot.parameter
            count = int(float(p("", "device.tripinfo.count")))
            if count == 0:
                self._trips = TripStats(0, 0.0, 0.0)
            else:
                self._trips = TripStats(
                    count,
                    float(p("", "device.tripinfo.timeLoss")),
                    float(p("", "device.tripinfo.routeLength")),
                    float(p("", "device.tripinfo.waitingTime")),
                )
        return self._trips

    def _read_loaded(self) -> float:
        now = self._hot.time()
        loaded = self._hot.loaded()
        if loaded:
            self._note_loaded(loaded, now)
        return now

    def _note_loaded(self, vehicles: Sequence[str], now: float) -> None:
        """Record the scheduled departures of newly loaded vehicles (once per vehicle). SUMO's
        loaded list holds the vehicles loaded since its last step and grows until the next one
        (vehicle.add), so of a second read at the same time only the tail is new. SUMO gives a
        vehicle's depart delay, not its scheduled departure: now - delay before it departs, its
        departure - delay after (a vehicle may be loaded and inserted in one step)."""
        seen = self._loaded_seen if now == self._loaded_at else 0
        self._loaded_at, self._loaded_seen = now, len(vehicles)
        delay, departure = self._hot.depart_delay, self._hot.departure
        for v in vehicles[seen:]:
            t = departure(v)
            # rounded to SUMO's millisecond clock, so that a departure due exactly now counts as due
            self._due.add(round((t if t >= 0 else now) - delay(v), 3))

    def demand(self) -> Demand:
        """The vehicles due by now and the sums the all-trips delay needs (see :class:`Demand`).
        Per call: a sorted-array search (:class:`~sioux_marl.due.DueDepartures`) and one time-loss
        read per running vehicle."""
        now = self._read_loaded()
        due = self._due.by(now)
        return Demand(
            due.count,
            due.depart_sum,
            self._departure_sum,
            float(sum(map(self._hot.time_loss, self._alive))),
            now,
        )

    def running_distance(self) -> float:
        """Metres driven so far by the vehicles departed and not yet arrived (teleporting ones too,
        as in the vehicle-seconds of the speed metric). Kept from the departed/arrived lists, which
        is much cheaper than building vehicle.getIDList() at every step."""
        return float(sum(map(self._hot.distance, self._alive)))

    def install_program(
        self,
        junction: str,
        program_id: str,
        phases: Sequence[tuple[float, str]],
        *,
        bounds: Sequence[tuple[float, float]] | None = None,
        actuated: bool = False,
    ) -> None:
        """See :func:`install_program`."""
        install_program(self.api, junction, program_id, phases, bounds=bounds, actuated=actuated)

    def set_signal_state(self, junction: str, state: str) -> None:
        self._hot.set_signal_state(junction, state)


def install_program(
    api,
    junction: str,
    program_id: str,
    phases: Sequence[tuple[float, str]],
    *,
    bounds: Sequence[tuple[float, float]] | None = None,
    actuated: bool = False,
) -> None:
    """Install and switch to a program of (duration, state) phases on a started ``api`` (libsumo or a
    TraCI connection); ``actuated`` makes SUMO extend greens within ``bounds`` (min, max) using
    detectors it places itself. A function of the api, so a raw-libsumo baseline installs the very
    programs the env does."""
    tl = api.trafficlight
    spans = bounds or [(d, d) for d, _ in phases]
    logic = tl.Logic(program_id, 3 if actuated else 0, 0, [tl.Phase(d, s, lo, hi) for (d, s), (lo, hi) in zip(phases, spans)])
    tl.setProgramLogic(junction, logic)
    tl.setProgram(junction, program_id)


def _start_traci(cmd: list[str]):
    """A SUMO process behind a TraCI connection. Not ``traci.start``: it tries to connect before SUMO
    listens, then prints "Retrying in 1 seconds" and sleeps a whole second, on every start. Here the
    retries are 20 ms apart (for up to a minute, while SUMO loads a large network) and silent."""
    import traci

    port = traci.getFreeSocketPort()
    proc = subprocess.Popen([*cmd, "--remote-port", str(port)])
    try:
        with contextlib.redirect_stdout(io.StringIO()):  # traci prints each failed try
            return traci.connect(port, numRetries=3000, proc=proc, waitBetweenRetries=0.02, label=f"sioux_marl_{next(_labels)}")
    except Exception as exc:  # TraCIException (SUMO exited), FatalTraCIError (no connection)
        if proc.poll() is None:
            proc.kill()
        code = proc.wait()
        raise SimulationStartError(f"SUMO did not start: {exc} (exit status {code}; command: {' '.join(cmd)})") from exc
