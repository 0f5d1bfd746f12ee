import pickle

from sioux_marl.errors import ConfigError, InvalidActionError, ScenarioError


def test_errors_survive_pickling_with_their_fields():
    e = pickle.loads(pickle.dumps(ScenarioError("od.csv", "bad node", row=3, field="routes")))
    assert (e.file, e.row, e.field, str(e)) == ("od.csv", 3, "routes", "od.csv, row 3, field 'routes': bad node")
    c = pickle.loads(pickle.dumps(ConfigError("mode", "x", "one of joint")))
    assert (c.field, c.value, c.allowed) == ("mode", "x", "one of joint") and "allowed: one of joint" in str(c)
    assert str(pickle.loads(pickle.dumps(InvalidActionError("no")))) == "no"
