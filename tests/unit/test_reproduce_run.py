"""benchmarks.reproduce_run's comparison (no SUMO): traffic and rewards must be equal; the logged
float32 losses may differ in their last bits, and are reported with their relative difference."""

from benchmarks.reproduce_run import compare


def row(**changed):
    return {
        "episode": "0",
        "arrived": "2054.0",
        "reward/signal_4": "-366890.0",
        "policy_loss": "-27.0044487",
        "wall_s": "16.2",
        **changed,
    }


def test_equal_logs_and_last_bit_losses_reproduce_a_changed_arrival_does_not():
    assert compare([row()], [row(wall_s="99.0")]) == {"episodes": [{"episode": 0, "differing": {}, "exact": True}], "exact": True}
    loss = compare([row()], [row(policy_loss="-27.0044476")])
    assert loss["exact"] and abs(loss["episodes"][0]["differing"]["policy_loss"]["relative"] - 1.1e-6 / 27.0044487) < 1e-12
    assert not compare([row()], [row(arrived="2053.0")])["exact"]
    assert not compare([row()], [])["exact"]  # nothing retrained reproduces nothing
