"""Typed errors. Each says what was given and what is allowed, so a user can fix the input."""

from __future__ import annotations

import os

from sioux_marl.version import PAPER_CHOICE, SCENARIO_CHOICES, TASK_CHOICES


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


class EnvVersionError(ConfigError):
    """A checkpoint or result made on another env version, scenario content, reward or observation
    than asked for.

    ``recorded`` and ``current`` are identities (``env``, ``scenario``, ``scenario_hash`` and the
    rewards and observations that are not the paper's, see
    :func:`~sioux_marl.scenario.identity.env_identity`); ``field`` is the first that differs.
    """

    def __init__(self, path: str, recorded: dict, current: dict, note: str = ""):
        self.path, self.recorded, self.current, self.note = str(path), dict(recorded), dict(current), note
        choices = {**dict.fromkeys(TASK_CHOICES, PAPER_CHOICE), **dict.fromkeys(SCENARIO_CHOICES)}
        fields = {"env": None, "scenario_hash": None, **choices}
        self.field = next((k for k, d in fields.items() if recorded.get(k, d) != current.get(k, d)), "env")
        self.value, self.allowed = recorded.get(self.field, fields[self.field]), current.get(self.field, fields[self.field])
        # ValueError's own init: ConfigError's message would not say which checkpoint or why.
        ValueError.__init__(
            self,
            (
                f"{self.path} was trained on {_identity_text(recorded)}{note}, but this package runs {_identity_text(current)}: "
                f"field '{self.field}' = {self.value!r} is invalid; allowed: {self.allowed!r}. A policy fits only the task it "
                "was trained on: train a new run, or use the sioux_marl version that made this one."
            ),
        )

    def __reduce__(self):
        return (type(self), (self.path, self.recorded, self.current, self.note))


class RunDirError(ConfigError):
    """A training run directory that cannot be used as asked: an existing run that a fresh ``train``
    would overwrite, or a run file (``args.json``, ``checkpoint.pt``, ``progress.csv``) that is
    missing, unreadable or inconsistent with the others.

    ``path`` is the file (or directory), ``problem`` what is wrong with it, ``fix`` what the user can
    do; ``field`` is ``run_dir`` and ``value`` the path, as for the ConfigError it is.
    """

    def __init__(self, path: str, problem: str, fix: str = ""):
        self.path, self.problem, self.fix = str(path), problem, fix
        self.field, self.value, self.allowed = "run_dir", self.path, fix or "a run directory whose files are intact"
        # ValueError's own init: the file and what is wrong with it say more than ConfigError's template.
        ValueError.__init__(self, f"{self.path}: {problem}" + (f"; {fix}" if fix else ""))

    def __reduce__(self):
        return (type(self), (self.path, self.problem, self.fix))


class RunLockedError(RunDirError):
    """A run directory that another live process holds (it trains, resumes or exports there):
    ``holder`` is that process's pid (None where it could not be read)."""

    def __init__(self, path: str, holder: int | None):
        self.holder = holder
        who = f"process {holder}" if holder is not None else "another process (pid unreadable)"
        super().__init__(
            path,
            f"is in use by {who}, which holds its lock run.lock: two processes writing one run would corrupt it",
            f"wait for it to end, or stop it (kill -TERM {holder if holder is not None else 'PID'}: it checkpoints and exits), "
            "then try again",
        )

    def __reduce__(self):
        return (type(self), (self.path, self.holder))


class CheckpointWriteError(SiouxMarlError, OSError):
    """A checkpoint could not be written: a full disk (``full``), an unwritable directory
    (``unwritable``) or another fault of the device (``cause``). The temporary file is gone;
    ``kept`` says whether the last good checkpoint is still in place."""

    def __init__(self, path: str, cause: str, free_bytes: int, needed_bytes: int, full: bool, unwritable: bool, kept: bool):
        self.path, self.cause, self.free_bytes, self.needed_bytes = str(path), cause, free_bytes, needed_bytes
        self.full, self.unwritable, self.kept = full, unwritable, kept
        if full:
            what = (
                f"no space left on the device: {free_bytes / 2**20:.0f} MiB free, a checkpoint needs about "
                f"{needed_bytes / 2**20:.0f} MiB (and the previous one is kept beside it)"
            )
        else:
            what = "the directory is not writable" if unwritable else "it could not be written"
        stands = (
            "the last good checkpoint is still in place: free space, then resume with 'sioux-marl train --resume "
            f"{os.path.dirname(self.path)}'"
            if kept
            else "no checkpoint had been written yet: the run starts anew once the directory is writable"
        )
        OSError.__init__(self, f"writing {self.path} failed ({cause}): {what}; {stands}")

    def __reduce__(self):
        return (type(self), (self.path, self.cause, self.free_bytes, self.needed_bytes, self.full, self.unwritable, self.kept))


class NonFiniteStateError(SiouxMarlError, FloatingPointError):
    """Training diverged: a weight or optimiser moment is NaN or infinite, so no checkpoint of it is
    written (``kept``: the last good one stays in place)."""

    def __init__(self, path: str, part: str, tensor: str, what: str, episode: int, kept: bool):
        self.path, self.part, self.tensor, self.what, self.episode, self.kept = str(path), part, tensor, what, episode, kept
        stands = "the last good checkpoint stays in place" if kept else "no checkpoint had been written yet"
        super().__init__(
            f"not writing {self.path} at episode {episode}: {part} tensor '{tensor}' has {what} (training diverged); "
            f"{stands}. Lower lr_policy / lr_value or max_grad_norm, then resume from it or start anew"
        )

    def __reduce__(self):
        return (type(self), (self.path, self.part, self.tensor, self.what, self.episode, self.kept))


class TrainingStopped(SiouxMarlError):
    """Training was asked to stop (SIGTERM, SIGINT, its ``time_limit_s``) and did: at the end of the round of episodes it
    was in, with a checkpoint there (``saved``), so ``sioux-marl train --resume run_dir`` continues
    it as if it had never stopped. ``saved`` is False where the env workers died first (a signal sent
    to the whole process group): then the last checkpoint, at ``episode`` (0: none yet), stands.
    ``sioux-marl train`` prints the message and exits 0."""

    def __init__(self, run_dir: str, episode: int, step: int, signal_name: str, saved: bool = True):
        self.run_dir, self.episode, self.step, self.signal_name, self.saved = str(run_dir), episode, step, signal_name, saved
        if saved:
            what = f"at the end of its round of episodes, checkpoint written at episode {episode} ({step} control steps)"
        elif episode:
            what = (
                f"as its env workers died before the round ended (the signal reached them too), so its last checkpoint, at "
                f"episode {episode} ({step} control steps), stands"
            )
        else:
            super().__init__(
                f"stopped by {signal_name} as its env workers died before its first checkpoint: there is nothing to "
                f"resume; train it anew with: sioux-marl train --overwrite --out {self.run_dir} (and its other options)"
            )
            return
        super().__init__(f"stopped by {signal_name} {what}; resume with: sioux-marl train --resume {self.run_dir}")

    def __reduce__(self):
        return (type(self), (self.run_dir, self.episode, self.step, self.signal_name, self.saved))


class EnvWorkerError(SiouxMarlError, RuntimeError):
    """A vector env worker process died, or sent nothing within ``step_timeout_s`` (taken as hung
    and killed). The vector env is then closed: build a new one. ``reason`` says which."""

    def __init__(self, index: int, pid: int | None, reason: str):
        self.index, self.pid, self.reason = index, pid, reason
        super().__init__(f"vector env worker {index} {reason} (pid {pid}); the vector env is closed, build a new one")

    def __reduce__(self):
        return (type(self), (self.index, self.pid, self.reason))


class RecoveryWarning(UserWarning):
    """A run went on past a fault: an unreadable newest checkpoint (the previous one was used) or a
    dead or hung env worker (training restarted from the last checkpoint)."""


class AlreadyTrainedWarning(UserWarning):
    """``resume`` of a run that has already reached its ``total_steps``: there is nothing to train."""


class PolicySpecError(SiouxMarlError, ValueError):
    """A policy spec (``baseline:<name>``, ``maa2c:<run dir>``, ``pretrained:<name>``, ``module:factory``)
    that names no usable policy: malformed, not importable, a factory that is not callable or returns
    no Policy, or a policy that acts for agents the env lacks or outside an agent's action space.
    ``spec`` is the spec as given, ``problem`` what is wrong with it."""

    def __init__(self, spec: str, problem: str):
        self.spec, self.problem = str(spec), problem
        super().__init__(f"policy spec {self.spec!r}: {problem}")

    def __reduce__(self):
        return (type(self), (self.spec, self.problem))


class PretrainedError(SiouxMarlError, ValueError):
    """A shipped policy (:mod:`~sioux_marl.agents.pretrained`) that cannot be loaded: a name that is
    not shipped, or a file of its folder that is missing, corrupt or does not fit the others.
    ``name`` is the policy's name, ``path`` the folder or file, ``problem`` what is wrong, ``fix``
    what to do (for an unknown name: the names available)."""

    def __init__(self, name: str, path: str, problem: str, fix: str = ""):
        self.name, self.path, self.problem, self.fix = str(name), str(path), problem, fix
        super().__init__(f"pretrained policy {self.name!r}: {self.path} {problem}" + (f"; {fix}" if fix else ""))

    def __reduce__(self):
        return (type(self), (self.name, self.path, self.problem, self.fix))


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


def _identity_text(identity: dict) -> str:
    digest = identity.get("scenario_hash")
    chosen = "".join(f", {k} {identity[k]!r}" for k in TASK_CHOICES if identity.get(k, PAPER_CHOICE) != PAPER_CHOICE)
    chosen += "".join(f", {k} {identity[k]!r}" for k in SCENARIO_CHOICES if identity.get(k) is not None)
    return (
        f"env {identity.get('env')} with scenario {identity.get('scenario')!r} "
        f"(scenario_hash {digest[:12] + '...' if digest else 'not recorded'}{chosen})"
    )
