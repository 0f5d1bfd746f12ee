"""Argument types shared by the ``sioux-marl`` subcommands, so every command words a bad number
the same way (argparse turns an ``ArgumentTypeError`` into a usage error, exit code 2)."""

from __future__ import annotations

import argparse
from collections.abc import Callable


def integer(lo: int) -> Callable[[str], int]:
    """An argparse type: an integer ``>= lo``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if value < lo:
            raise argparse.ArgumentTypeError(f"{value} is invalid; allowed: an integer >= {lo}")
        return value

    parse.__name__ = f"integer >= {lo}"  # argparse names the type in its message
    return parse
