"""Shared by the policy-adapter tests: a plain env that checks and records every action it gets."""

from __future__ import annotations

import pytest

import sioux_marl


@pytest.fixture
def checked_env():
    """``checked_env(**config)`` -> ``(make_env, taken)``: ``make_env()`` builds ``sioux_marl.parallel_env(**config)``
    (what ``evaluate`` plays), which appends each action dict to ``taken`` after checking that every
    action is a real one of its agent (an ``int`` below its action count)."""

    def make(**config):
        taken: list[dict[str, int]] = []

        def make_env():
            env = sioux_marl.parallel_env(**config)
            step = env.step

            def checked_step(actions):
                assert set(actions) == set(env.agents)
                for agent, action in actions.items():
                    assert type(action) is int and 0 <= action < env.action_space(agent).n, (agent, action)
                taken.append(dict(actions))
                return step(actions)

            env.step = checked_step
            return env

        return make_env, taken

    return make


@pytest.fixture
def one_torch_thread():
    """Train on one torch thread, as the protocol evaluates: on a busy 2-core machine more only contend."""
    import torch

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)
