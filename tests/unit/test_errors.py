import pickle

from sioux_marl.errors import ConfigError, InvalidActionError, ScenarioError


def test_errors_survive_pickling_with_their_fields():
    e = pickle.loads(pickle.dumps(ScenarioError("od.csv", "bad node", row=3, field="routes")))
    assert (e.file, e.row, e.field, str(e)) == ("od.csv", 3, "routes", "od.csv, row 3, field 'routes': bad node")
    c = pickle.loads(pickle.dumps(ConfigError("mode", "x", "one of joint")))
    assert (c.field, c.value, c.allowed) == ("mode", "x", "one of joint") and "allowed: one of joint" in str(c)
    assert str(pickle.loads(pickle.dumps(InvalidActionError("no")))) == "no"


def test_env_version_error_names_the_checkpoint_the_field_and_the_allowed_value():
    from sioux_marl.errors import EnvVersionError

    recorded = {"env": "sioux_marl_v1", "scenario": "s", "scenario_hash": "a" * 64}
    current = {"env": "sioux_marl_v1", "scenario": "s", "scenario_hash": "b" * 64}
    e = pickle.loads(pickle.dumps(EnvVersionError("run/checkpoint.pt", recorded, current)))
    assert isinstance(e, ConfigError) and (e.path, e.field, e.value, e.allowed) == (
        "run/checkpoint.pt",
        "scenario_hash",
        "a" * 64,
        "b" * 64,
    )
    assert str(e).startswith("run/checkpoint.pt was trained on env sioux_marl_v1") and f"allowed: '{'b' * 64}'" in str(e)


def test_the_run_directory_errors_survive_pickling_with_their_fields():
    from sioux_marl.errors import CheckpointWriteError, NonFiniteStateError, RunLockedError

    locked = pickle.loads(pickle.dumps(RunLockedError("runs/j", 42)))
    assert (locked.path, locked.holder) == ("runs/j", 42) and "process 42" in str(locked)
    full = pickle.loads(pickle.dumps(CheckpointWriteError("runs/j/checkpoint.pt", "OSError: full", 0, 2**21, True, False, True)))
    assert (full.full, full.kept, full.needed_bytes) == (True, True, 2**21) and "2 MiB" in str(full)
    nan = pickle.loads(pickle.dumps(NonFiniteStateError("runs/j/checkpoint.pt", "model", "w", "1 NaN", 7, False)))
    assert (nan.tensor, nan.episode) == ("w", 7) and "no checkpoint had been written yet" in str(nan)
