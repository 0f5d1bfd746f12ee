"""Exceptions across a process boundary: one transport for every worker pool (the vector env's
workers, :func:`~sioux_marl.experiments.parallel.run_tasks`' processes and Ray tasks).

An exception goes as its parts, not as itself: pickle recreates an exception through
``__init__(*args)``, which the package's own (ConfigError, ScenarioError) reject, and a broken
pickle would take the pool or Ray's error path down with it. The other side rebuilds it with its
type, message and attributes, the worker's traceback as a note, so ``except ConfigError`` works
the same whether the error happened here or in a worker.
"""

from __future__ import annotations

import pickle
import traceback

Payload = tuple[type[BaseException], tuple, dict, str]


def pack_error(exc: BaseException) -> Payload:
    """(type, args, attributes, traceback) of ``exc``. What would not survive the trip (an
    unpicklable attribute or argument, an exception type the other side cannot import) becomes a
    RuntimeError that keeps the type's name and the message."""
    tb = "".join(traceback.format_exception(exc))
    payload = (type(exc), exc.args, dict(vars(exc)), tb)
    try:
        pickle.loads(pickle.dumps(payload))
    except Exception:
        payload = (RuntimeError, (f"{type(exc).__name__}: {exc}",), {}, tb)
    return payload


def rebuild_error(payload: Payload, where: str) -> BaseException:
    """The exception of a :func:`pack_error` payload, noted as raised in ``where`` with its traceback."""
    cls, args, state, tb = payload
    exc = cls.__new__(cls)  # bypass __init__: args and attributes are restored as they were
    exc.args = args
    exc.__dict__.update(state)
    exc.add_note(f"raised in {where}:\n{tb}")
    return exc
