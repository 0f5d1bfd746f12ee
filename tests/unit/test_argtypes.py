import argparse

import pytest

from sioux_marl.argtypes import integer


def test_integer_parses_and_names_the_bound():
    assert integer(1)("3") == 3 and integer(0)("0") == 0
    with pytest.raises(argparse.ArgumentTypeError, match="allowed: an integer >= 1"):
        integer(1)("0")
    with pytest.raises(argparse.ArgumentTypeError, match="'x' is not an integer"):
        integer(1)("x")
    assert integer(5).__name__ == "integer >= 5"
