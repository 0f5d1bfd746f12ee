"""The due-vehicle count and sum, by hand: a departure counts once, when the clock reaches it."""

import pytest

from sioux_marl.due import Due, DueDepartures


def test_departures_count_once_when_due_in_any_order_of_loading():
    due = DueDepartures()
    assert due.by(0.0) == Due(0, 0.0)
    for t in (5.0, 1.0, 3.0):
        due.add(t)
    assert due.by(2.0) == Due(1, 1.0)
    assert due.by(3.0) == Due(2, 4.0)  # a departure at exactly now is due
    due.add(2.5)  # loaded late, already overdue: due at the next read
    assert due.by(3.0) == Due(3, 6.5)
    assert due.by(3.0) == Due(3, 6.5)  # reading again counts nothing twice
    assert due.by(10.0) == Due(4, 11.5)


def test_nothing_added_is_nothing_due():
    assert DueDepartures().by(1e9) == Due(0, pytest.approx(0.0))
