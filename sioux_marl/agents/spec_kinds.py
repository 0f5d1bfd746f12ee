"""MAA2C's two policy-spec kinds, ``maa2c:<run dir>`` and ``pretrained:<name>``, installed under the
``sioux_marl.policies`` entry points (``pyproject.toml``) as any package installs its own kinds;
the grammar and the protocol of a kind: :mod:`sioux_marl.benchmark.spec`.
"""

from __future__ import annotations

from pathlib import Path

from sioux_marl.agents.evaluation import MAA2CPolicy, policy_about
from sioux_marl.agents.maa2c_nets import load_policy
from sioux_marl.agents.pretrained import available, load_pretrained
from sioux_marl.benchmark.spec import Described


def _how(policy: MAA2CPolicy) -> str:
    return "greedy" if policy.greedy else "sampled"


class RunKind:
    """``maa2c:<run dir>``: the policy of a training run's checkpoint."""

    grammar = "<run dir>"

    def check(self, rest: str) -> str | None:
        return None  # only parsed: its checkpoint may come from a training that has not run yet

    def load(self, rest: str, greedy: bool) -> MAA2CPolicy:
        return load_policy(rest, greedy=greedy)

    def describe(self, policy: MAA2CPolicy, rest: str, spec: str, mode: str, scenario: str) -> Described:
        return Described(
            title=f"MAA2C ({_how(policy)}), {mode} control, {scenario}",
            label=f"maa2c {mode}",
            about=policy_about(policy, rest),
            out=Path(rest) / "evaluation.json",
        )


class PretrainedKind:
    """``pretrained:<name>``: a MAA2C policy shipped with the package (:mod:`sioux_marl.agents.pretrained`)."""

    grammar = "<name>"

    def check(self, rest: str) -> str | None:
        if rest not in available():
            return f"no pretrained policy {rest!r} is shipped; allowed: {sorted(available())}"
        return None

    def load(self, rest: str, greedy: bool) -> MAA2CPolicy:
        return load_pretrained(rest, greedy=greedy)

    def describe(self, policy: MAA2CPolicy, rest: str, spec: str, mode: str, scenario: str) -> Described:
        # shipped with the package: no run directory to record or write into
        about = {"policy": spec, **{k: v for k, v in policy_about(policy, rest).items() if k != "run_dir"}}
        return Described(
            title=f"MAA2C ({_how(policy)}), {spec}, {mode} control, {scenario}",
            label=spec,
            about=about,
            out=Path("evaluations") / f"pretrained_{rest}.json",
        )


RUN = RunKind()
PRETRAINED = PretrainedKind()
