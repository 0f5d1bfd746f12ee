"""Policy specs without SUMO: the grammar, the resolution of each kind, and every error."""

import pickle
import sys

import pytest
from gymnasium.spaces import Discrete

from sioux_marl.benchmark import baselines as bl
from sioux_marl.benchmark.registry import BASELINES
from sioux_marl.benchmark.spec import CheckedPolicy, check, parse, resolve
from sioux_marl.errors import PolicySpecError, SiouxMarlError

POLICIES = """
class First:
    name = "first"

    def reset(self, env, seed):
        pass

    def act(self, observations, env):
        return {a: 0 for a in observations}


class Signals(First):
    mode = "signal"
    env_config = {"horizon_s": 50}


class Badmode(First):
    mode = "everything"


class Badconfig(First):
    env_config = [("horizon_s", 50)]


class Maker:
    @staticmethod
    def create():
        return First()


def needs_args(width):
    return First()


def not_a_policy():
    return object()


def raises_own():
    from sioux_marl.errors import ConfigError

    raise ConfigError("width", 0, "an integer >= 1")


NUMBER = 3
"""


@pytest.fixture
def module(tmp_path, monkeypatch):
    """A module of policies, importable as ``spec_policies`` for this test only."""
    (tmp_path / "spec_policies.py").write_text(POLICIES)
    (tmp_path / "spec_broken_dep.py").write_text("import sioux_marl_no_such_dependency\n")
    (tmp_path / "spec_broken.py").write_text("raise RuntimeError('boom at import')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    yield "spec_policies"
    for name in ("spec_policies", "spec_broken_dep", "spec_broken"):
        sys.modules.pop(name, None)


def raises(spec, *fragments, **kw):
    with pytest.raises(PolicySpecError) as info:
        resolve(spec, **kw)
    assert info.value.spec == spec and str(info.value).startswith(f"policy spec {spec!r}: ")
    for fragment in fragments:
        assert fragment in str(info.value), (fragment, str(info.value))
    return info.value


@pytest.mark.parametrize(
    "spec, kind, rest",
    [
        ("baseline:max_pressure", "baseline", "max_pressure"),
        ("maa2c:runs/joint", "maa2c", "runs/joint"),
        ("maa2c:C:/runs/x", "maa2c", "C:/runs/x"),
        ("pkg.mod:make", "factory", "pkg.mod:make"),
        ("mod:Class.create", "factory", "mod:Class.create"),
    ],
)
def test_the_grammar(spec, kind, rest):
    assert parse(spec) == (kind, rest)


@pytest.mark.parametrize("spec", ["max_pressure", ":make", "mod:", "my mod:make", "mod:1st", "a:b:c", "mod-x:make"])
def test_a_malformed_spec_says_what_is_expected(spec):
    error = raises(spec)
    assert isinstance(error, SiouxMarlError) and isinstance(error, ValueError)
    assert "'baseline:<name>', 'maa2c:<run dir>', 'pretrained:<name>' or '<module>:<factory>'" in str(error)


def test_an_unknown_baseline_lists_the_known_ones():
    raises("baseline:nope", "unknown baseline 'nope'", "max_pressure", "fixed_time")


def test_a_baseline_runs_in_its_own_mode_and_settings():
    got = resolve("baseline:fixed_time")
    assert isinstance(got.policy, bl.PredefinedRoutePolicy)
    assert (got.mode, got.settings) == ("routing", {"signal_program": "fixed"})
    assert resolve("baseline:max_pressure", mode="signal").mode == "signal"
    raises("baseline:max_pressure", "runs in mode 'signal', not the 'joint' asked for", mode="joint")
    raises("baseline:max_pressure", "mode 'both' is invalid", mode="both")


def test_each_baseline_is_reported_under_its_own_name():
    for name in BASELINES:  # fixed_time and actuated share the predefined-route policy's class
        assert resolve(f"baseline:{name}").policy.name == name


def test_a_factory_policy_runs_in_the_mode_asked_for_joint_by_default(module):
    got = resolve(f"{module}:First")
    assert isinstance(got.policy, CheckedPolicy) and got.policy.name == "first"
    assert (got.mode, got.settings) == ("joint", {})
    assert resolve(f"{module}:First", mode="routing").mode == "routing"
    assert resolve(f"{module}:Maker.create").policy.name == "first"


def test_a_factory_policy_may_declare_its_mode_and_env_settings(module):
    got = resolve(f"{module}:Signals")
    assert (got.mode, got.settings) == ("signal", {"horizon_s": 50})
    raises(f"{module}:Signals", "declares mode 'signal', not the 'joint' asked for", mode="joint")
    raises(f"{module}:Badmode", "declares mode 'everything'", "allowed: one of ('joint', 'signal', 'routing')")
    raises(f"{module}:Badconfig", "env_config is of type 'list'")


def test_a_missing_module_or_attribute_is_named(module):
    raises("spec_no_such_module:make", "no module named 'spec_no_such_module'")
    raises("spec_no_such_pkg.sub:make", "no module named 'spec_no_such_pkg'")
    raises(f"{module}:nope", f"'{module}' has no attribute 'nope'", "'First'", "'needs_args'")
    raises(f"{module}:Maker.nope", "has no attribute 'nope'")


def test_a_module_that_fails_to_import_says_why(module):
    raises("spec_broken_dep:make", "importing module 'spec_broken_dep' failed", "sioux_marl_no_such_dependency")
    raises("spec_broken:make", "importing module 'spec_broken' failed: RuntimeError: boom at import")


def test_a_factory_that_is_not_callable_fails_or_returns_no_policy(module):
    raises(f"{module}:NUMBER", "NUMBER is of type 'int', not callable")
    error = raises(f"{module}:needs_args", "calling needs_args() failed: TypeError")
    assert isinstance(error.__cause__, TypeError)
    raises(f"{module}:not_a_policy", "returned an object of type 'object', not a Policy", "['name', 'reset', 'act']")


def test_a_factory_raising_a_package_error_keeps_it(module):
    from sioux_marl.errors import ConfigError

    with pytest.raises(ConfigError, match="width"):
        resolve(f"{module}:raises_own")


def test_a_module_in_the_current_directory_is_found(tmp_path, monkeypatch):
    (tmp_path / "spec_here.py").write_text(POLICIES)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", str(tmp_path))])
    try:
        assert resolve("spec_here:First").policy.name == "first"
        assert str(tmp_path) in sys.path
    finally:
        sys.modules.pop("spec_here", None)


def test_check_resolves_all_but_maa2c_runs(module):
    check("maa2c:runs/not/trained/yet")  # its checkpoint may come from training later
    check(f"{module}:First")
    with pytest.raises(PolicySpecError, match="no attribute 'nope'"):
        check(f"{module}:nope")


class FakeEnv:
    def __init__(self, sizes):
        self.sizes = sizes

    def action_space(self, agent):
        return Discrete(self.sizes[agent])


class Scripted:
    name = "scripted"

    def __init__(self, *actions):
        self.actions = list(actions)

    def reset(self, env, seed):
        pass

    def act(self, observations, env):
        return self.actions.pop(0)


ENV = FakeEnv({"signal_1": 2, "route_1": 3})
OBS = {"signal_1": None, "route_1": None}


@pytest.mark.parametrize(
    "actions, fragments",
    [
        ({"signal_1": 0, "route_1": 0, "route_9": 1}, ["acts for ['route_9']", "mode 'signal'", "['route_1', 'signal_1']"]),
        ({"signal_1": 0}, ["gives no action for ['route_1']"]),
        ({"signal_1": 0, "route_1": 3}, ["action 3 for agent 'route_1'", "Discrete(3)", "allowed: an integer in 0..2"]),
        ({"signal_1": -1, "route_1": 0}, ["action -1 for agent 'signal_1'", "allowed: an integer in 0..1"]),
        ({"signal_1": 0.5, "route_1": 0}, ["action 0.5 for agent 'signal_1'"]),
        ([0, 0], ["act returned an object of type 'list'"]),
    ],
)
def test_the_first_act_of_an_episode_is_checked(actions, fragments):
    policy = CheckedPolicy(Scripted(actions), "mine:make", "signal")
    policy.reset(ENV, 0)
    with pytest.raises(PolicySpecError) as info:
        policy.act(OBS, ENV)
    assert info.value.spec == "mine:make"
    for fragment in fragments:
        assert fragment in str(info.value)


def test_only_the_first_act_of_each_episode_is_checked():
    good, bad = {"signal_1": 1, "route_1": 2}, {"signal_1": 7, "route_1": 0}
    policy = CheckedPolicy(Scripted(good, bad, bad), "mine:make", "joint")
    policy.reset(ENV, 0)
    assert policy.act(OBS, ENV) == good and policy.act(OBS, ENV) == bad  # the env itself rejects later ones
    policy.reset(ENV, 1)
    with pytest.raises(PolicySpecError, match="action 7 for agent 'signal_1'"):
        policy.act(OBS, ENV)


def test_the_error_survives_pickling():
    error = pickle.loads(pickle.dumps(PolicySpecError("m:f", "bad")))
    assert (error.spec, error.problem, str(error)) == ("m:f", "bad", "policy spec 'm:f': bad")


def test_the_checked_policy_pickles_for_worker_processes():
    policy = pickle.loads(pickle.dumps(CheckedPolicy(bl.MaxPressurePolicy(), "baseline:x", "signal")))
    assert policy.name == bl.MaxPressurePolicy.name and policy.mode == "signal"


class Kind:
    """A kind another package could install: ``mine:<size>``, a scripted policy in signal mode."""

    grammar = "<size>"

    def check(self, rest):
        return None if rest.isdigit() else f"{rest!r} is not a size"

    def load(self, rest, greedy):
        policy = Scripted()
        policy.mode, policy.env_config, policy.greedy = (
            ("signal" if rest != "0" else "nowhere"),
            {"horizon_s": int(rest) * 5},
            greedy,
        )
        return policy

    def describe(self, policy, rest, spec, mode, scenario):
        raise NotImplementedError  # sioux-marl evaluate's part, not resolve's


KIND, NOT_A_KIND = Kind(), object()


@pytest.fixture
def installed(monkeypatch):
    """The installed kinds with ``mine`` (and two broken entry points) beside the package's own."""
    from importlib.metadata import EntryPoint

    from sioux_marl.benchmark import spec

    own = spec._installed()
    extra = {
        "mine": EntryPoint("mine", f"{__name__}:KIND", spec.ENTRY_POINTS),
        "broken": EntryPoint("broken", "no_such_module_here:KIND", spec.ENTRY_POINTS),
        "plain": EntryPoint("plain", f"{__name__}:NOT_A_KIND", spec.ENTRY_POINTS),
    }
    monkeypatch.setattr(spec, "_installed", lambda: own | extra)
    return spec


def test_the_package_installs_its_two_kinds():
    from sioux_marl.agents.spec_kinds import PRETRAINED, RUN
    from sioux_marl.benchmark.spec import installed_kinds, policy_kind

    assert installed_kinds() == ("maa2c", "pretrained")
    assert policy_kind("maa2c") is RUN and policy_kind("pretrained") is PRETRAINED


def test_an_installed_kind_is_parsed_checked_and_resolved_through_its_entry_point(installed):
    assert parse("mine:12") == ("mine", "12")
    raises("mine:twelve", "'twelve' is not a size")
    got = resolve("mine:12", greedy=False)
    assert (type(got.policy), got.mode, got.settings, got.policy.greedy) == (Scripted, "signal", {"horizon_s": 60}, False)
    raises("mine:0", "the 'mine' kind's policy declares mode 'nowhere'")
    check("mine:3")
    error = raises("nomodule", "'mine:<size>'")  # the grammar lists every installed kind
    assert "'broken:...'" in str(error)


def test_a_broken_entry_point_is_a_policy_spec_error_naming_it(installed):
    raises("broken:1", "'no_such_module_here:KIND' fails to load", "ModuleNotFoundError")
    raises("plain:1", "is no PolicyKind: it lacks ['grammar', 'check', 'load', 'describe']")
    with pytest.raises(PolicySpecError, match=r"no installed policy kind 'other'; installed: \['broken', 'maa2c', 'mine'"):
        installed.policy_kind("other")


def test_without_the_package_metadata_the_grammar_says_to_install_it(monkeypatch):
    from sioux_marl.benchmark import spec

    monkeypatch.setattr(spec, "_installed", dict)
    raises("maa2c:runs/x", "expected 'baseline:<name>' or '<module>:<factory>' (no installed kinds", "pip install")


def test_a_kind_of_an_installed_distribution_is_found_by_its_entry_point(tmp_path, monkeypatch):
    from sioux_marl.benchmark import spec

    (tmp_path / "my_kinds.py").write_text(f"from {__name__} import Kind\nKIND = Kind()\n")
    info = tmp_path / "my_kinds-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: my-kinds\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(f"[{spec.ENTRY_POINTS}]\nmine = my_kinds:KIND\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    spec._installed.cache_clear()
    try:
        assert spec.installed_kinds() == ("maa2c", "mine", "pretrained")
        assert resolve("mine:4").settings == {"horizon_s": 20}
    finally:
        sys.modules.pop("my_kinds", None)
        monkeypatch.undo()
        spec._installed.cache_clear()
    assert spec.installed_kinds() == ("maa2c", "pretrained")
