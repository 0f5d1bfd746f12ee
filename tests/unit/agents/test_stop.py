"""The time limit of a training call, without SUMO: when it asks for a stop, what the CLI takes as a
duration, and which values Args refuses."""

import pytest

from sioux_marl.agents import stop as stop_module
from sioux_marl.agents.maa2c_args import RESUMABLE, Args
from sioux_marl.agents.stop import StopSignals
from sioux_marl.cli import main
from sioux_marl.errors import ConfigError


class Clock:
    def __init__(self):
        self.now = 1000.0

    def __call__(self):
        return self.now


def test_a_stop_is_asked_once_another_round_like_the_last_would_end_past_the_limit(monkeypatch):
    clock = Clock()
    monkeypatch.setattr(stop_module.time, "monotonic", clock)
    stop = StopSignals(time_limit_s=100)  # deadline at 1100
    clock.now = 1060
    stop.after_round(30)  # the next round would end at 1090
    assert stop.name is None
    clock.now = 1075
    stop.after_round(30)  # ... at 1105
    assert stop.name == "time_limit_s (100 s)"
    stop.after_round(1e9)
    assert stop.name == "time_limit_s (100 s)"
    unlimited = StopSignals()
    clock.now = 1e12
    unlimited.after_round(1e9)
    assert unlimited.name is None


def test_a_signal_asked_first_is_the_stop_the_limit_leaves_standing(monkeypatch):
    monkeypatch.setattr(stop_module.time, "monotonic", Clock())
    stop = StopSignals(time_limit_s=1)
    stop.name = "SIGTERM"
    stop.after_round(10)
    assert stop.name == "SIGTERM"


@pytest.mark.parametrize("bad", [0, -1.0, float("inf"), float("nan"), "1h", True])
def test_args_refuse_a_time_limit_that_is_no_positive_finite_number(bad):
    with pytest.raises(ConfigError, match="time_limit_s"):
        Args(time_limit_s=bad)


def test_a_resume_may_set_its_own_time_limit():
    assert "time_limit_s" in RESUMABLE and Args(time_limit_s=2.5).time_limit_s == 2.5


@pytest.mark.parametrize("text, seconds", [("30", 30.0), ("2s", 2.0), ("90m", 5400.0), ("1.5h", 5400.0), ("2H", 7200.0)])
def test_the_cli_takes_seconds_or_minutes_or_hours(monkeypatch, text, seconds):
    from sioux_marl.agents import maa2c

    seen = []
    monkeypatch.setattr(maa2c, "train", lambda args: seen.append(args) or args.out)
    assert main(["train", "--time-limit-s", text, "--no-progress"]) == 0
    assert seen[0].time_limit_s == seconds


@pytest.mark.parametrize(
    "text, message", [("0", "'0' is invalid"), ("soon", "'soon' is not a duration"), ("m", "not a duration")]
)
def test_the_cli_names_a_bad_duration(capsys, text, message):
    with pytest.raises(SystemExit) as caught:
        main(["train", "--time-limit-s", text])
    assert caught.value.code == 2 and message in capsys.readouterr().err
