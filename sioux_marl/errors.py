"""Typed errors. Each says what was given and what is allowed, so a user can fix the input."""

from __future__ import annotations


class SiouxMarlError(Exception):
    """Base class of every error this package raises on purpose."""


class ScenarioError(SiouxMarlError, ValueError):
    """A scenario file is malformed: names the file, the row (1-based data row) and the field."""

    def __init__(self, file: str, message: str, *, row: int | None = None, field: str | None = None):
        self.file = str(file)
        self.row = row
        self.field = field
        where = self.file
        if row is not None:
            where += f", row {row}"
        if field is not None:
            where += f", field '{field}'"
        super().__init__(f"{where}: {message}")
        self._message = message

    def __reduce__(self):  # custom __init__: rebuild from the original arguments (multiprocessing, Ray)
        return (_rebuild_scenario_error, (self.file, self._message, self.row, self.field))


class UnknownScenarioError(SiouxMarlError, ValueError):
    """A scenario name or path that does not exist."""


class ConfigError(SiouxMarlError, ValueError):
    """A configuration field outside its allowed values."""

    def __init__(self, field: str, value: object, allowed: str):
        self.field = field
        self.value = value
        self.allowed = allowed
        super().__init__(f"config field '{field}' = {value!r} is invalid; allowed: {allowed}")

    def __reduce__(self):
        return (type(self), (self.field, self.value, self.allowed))


class SumoNotFoundError(SiouxMarlError, RuntimeError):
    """SUMO (its binaries or the libsumo/traci bindings) cannot be found."""


class SimulationStartError(SiouxMarlError, RuntimeError):
    """SUMO refused to start (bad options or files); carries SUMO's own message."""


class SimulationInUseError(SiouxMarlError, RuntimeError):
    """A second libsumo simulation was requested in a process that already runs one."""


class InvalidActionError(SiouxMarlError, ValueError):
    """An action dict with an unknown or missing agent, or an action of the wrong type or range."""


class EpisodeEndedError(SiouxMarlError, RuntimeError):
    """``step`` was called after the episode ended (or before ``reset``)."""


def _rebuild_scenario_error(file: str, message: str, row: int | None, field: str | None) -> ScenarioError:
    return ScenarioError(file, message, row=row, field=field)
