"""The content hash of a set of scenario files (what :func:`~sioux_marl.scenario.identity.scenario_hash`
and the loader record): sha256 over their sorted relative paths and bytes."""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from pathlib import Path

# Bumped if what goes into the hash changes, so that hashes of different schemes never compare equal.
_SCHEME = b"sioux_marl scenario_hash 1\0"


def files_digest(files: Mapping[str, Path]) -> str:
    """sha256 (hex) of ``files`` (relative ``/``-separated path -> file), in sorted path order."""
    h = hashlib.sha256(_SCHEME)
    for name in sorted(files):
        data = Path(files[name]).read_bytes()
        # Length-prefixed fields: no two different file sets can concatenate to the same stream.
        encoded = name.encode()
        h.update(len(encoded).to_bytes(8, "big") + encoded + len(data).to_bytes(8, "big"))
        h.update(data)
    return h.hexdigest()
