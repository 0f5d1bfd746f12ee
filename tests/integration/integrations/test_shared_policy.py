"""A parameter-sharing model trained on SuperSuit's vector env, through the benchmark protocol."""

import numpy as np
import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("supersuit")

from torch import nn  # noqa: E402

import sioux_marl  # noqa: E402
from sioux_marl.benchmark import Policy, eval_seeds, evaluate  # noqa: E402
from sioux_marl.benchmark.spec import resolve  # noqa: E402
from sioux_marl.errors import ConfigError  # noqa: E402
from sioux_marl.integrations.acting import PaddedGroups  # noqa: E402
from sioux_marl.integrations.shared_policy import ENV_VAR, SB3_VAR, from_file, from_model, from_sb3  # noqa: E402
from sioux_marl.integrations.supersuit import vec_env  # noqa: E402

ENV = {"scenario": "paper_example", "mode": "joint", "horizon_s": 300}
STEPS = ENV["horizon_s"] // 5  # 60 control steps an episode


def assert_is_the_padded_reset(obs, seed):
    """``obs`` is the batch the adapter builds from a plain env's ``reset(seed)``: what the model saw in training."""
    env = sioux_marl.parallel_env(**ENV)
    plain, _ = env.reset(seed=seed)
    np.testing.assert_array_equal(PaddedGroups(env, "all").batch("agents", plain), obs)
    env.close()


def train_shared_actor(venv, steps: int, seed: int = 0) -> nn.Module:
    """REINFORCE with a learned baseline on the vector env: one actor for all agents, fed their one-hot id."""
    torch.manual_seed(seed)
    n_sub, width, n_actions = venv.num_envs, venv.observation_space.shape[0], int(venv.action_space.n)
    agent_id = torch.eye(n_sub)  # one env copy: sub-env j is agent j
    actor = nn.Sequential(nn.Linear(width + n_sub, 32), nn.Tanh(), nn.Linear(32, n_actions))  # builtin layers: loads anywhere
    critic = nn.Sequential(nn.Linear(width + n_sub, 32), nn.Tanh(), nn.Linear(32, 1))
    optim = torch.optim.Adam([*actor.parameters(), *critic.parameters()], lr=1e-3)
    obs, infos = venv.reset(seed=seed)
    for _ in range(steps // 20):
        logps, values, rewards = [], [], []
        for _ in range(20):
            x = torch.cat([torch.as_tensor(obs), agent_id], dim=1)
            masks = torch.as_tensor(np.stack([i["action_mask"] for i in infos]), dtype=torch.bool)
            dist = torch.distributions.Categorical(logits=actor(x).masked_fill(~masks, -1e9))
            action = dist.sample()
            obs, reward, _, _, infos = venv.step(action.numpy())
            logps.append(dist.log_prob(action))
            values.append(critic(x).squeeze(-1))
            rewards.append(torch.as_tensor(reward, dtype=torch.float32) / 100.0)
        returns = torch.stack(rewards).flip(0).cumsum(0).flip(0)
        advantage = returns - torch.stack(values)
        loss = -(torch.stack(logps) * advantage.detach()).mean() + advantage.pow(2).mean()
        optim.zero_grad()
        loss.backward()
        optim.step()
    return actor


class WithAgentId(nn.Module):
    """The trained actor as a model of padded observations alone (appends the one-hot ids itself)."""

    def __init__(self, actor: nn.Module, n_agents: int):
        super().__init__()
        self.actor, self.n_agents = actor, n_agents

    def forward(self, obs):
        return self.actor(torch.cat([obs, torch.eye(self.n_agents)], dim=1))


class Predictor:
    """An SB3-like ``predict`` (sb3-contrib's MaskablePPO signature) over the trained actor."""

    def __init__(self, actor: nn.Module):
        self.actor, self.masks_seen = actor, []

    def predict(self, obs, state=None, episode_start=None, deterministic=False, action_masks=None):
        self.masks_seen.append(action_masks)
        with torch.no_grad():
            logits = self.actor(torch.as_tensor(obs)).masked_fill(~torch.as_tensor(action_masks), -1e9)
        actions = logits.argmax(-1) if deterministic else torch.distributions.Categorical(logits=logits).sample()
        return actions.numpy(), None


def test_shared_actor_trained_on_supersuit_plays_held_out_episodes(tmp_path, checked_env, monkeypatch, one_torch_thread):
    venv = vec_env(ENV["scenario"], ENV["mode"], num_envs=1, num_cpus=0, horizon_s=ENV["horizon_s"])
    try:
        actor = train_shared_actor(venv, 4 * STEPS)  # 240 control steps
        # The adapter builds exactly the batch SuperSuit gave the model in training.
        obs, _ = venv.reset(seed=7)
    finally:
        venv.close()
    assert_is_the_padded_reset(obs, seed=7)

    make_env, taken = checked_env(**ENV)
    n_agents = len(sioux_marl.parallel_env(**ENV).possible_agents)
    policy = from_model(actor, agent_id=True)
    assert isinstance(policy, Policy)
    (played,) = evaluate(policy, make_env, eval_seeds(1))
    assert len(taken) == STEPS and played["sim_time_s"] == ENV["horizon_s"]  # every action a real one
    sampled = list(taken)

    torch.save(WithAgentId(actor, n_agents), tmp_path / "shared.pt")  # the spec factory's file
    monkeypatch.setenv(ENV_VAR, str(tmp_path / "shared.pt"))
    taken.clear()
    assert evaluate(from_file(), make_env, eval_seeds(1)) == [played] and taken == sampled

    predictor = Predictor(WithAgentId(actor, n_agents))
    taken.clear()
    evaluate(from_model(predictor, greedy=True), make_env, eval_seeds(1))
    assert len(taken) == STEPS and predictor.masks_seen[0].shape == (n_agents, 4) and not predictor.masks_seen[0].all()


def test_a_stable_baselines3_ppo_trained_on_the_vector_env_plays_held_out_episodes(
    tmp_path, checked_env, monkeypatch, one_torch_thread
):
    sb3 = pytest.importorskip("stable_baselines3")
    venv = vec_env(**ENV, num_envs=1, num_cpus=0, base_class="stable_baselines3")
    try:
        model = sb3.PPO("MlpPolicy", venv, n_steps=STEPS, batch_size=STEPS, n_epochs=2, seed=0, device="cpu")
        model.learn(total_timesteps=2 * STEPS * venv.num_envs)  # two episodes of every agent
        model.save(tmp_path / "ppo")
        venv.seed(7)  # SB3's way to seed the next reset (SuperSuit's own wrapper fails on it)
        obs = venv.reset()
    finally:
        venv.close()
    assert_is_the_padded_reset(obs, seed=7)
    loaded = sb3.PPO.load(tmp_path / "ppo", device="cpu")
    make_env, taken = checked_env(**ENV)
    for greedy in (True, False):
        taken.clear()
        (played,) = evaluate(from_model(loaded, greedy=greedy), make_env, eval_seeds(1))
        assert len(taken) == STEPS and played["sim_time_s"] == ENV["horizon_s"]  # every action a real one
    sampled = list(taken)
    taken.clear()
    evaluate(from_model(loaded, greedy=False), make_env, eval_seeds(1))
    assert taken == sampled  # sampled actions are seeded by the episode

    monkeypatch.setenv(SB3_VAR, str(tmp_path / "ppo.zip"))  # the spec factory loads the same model
    spec = resolve("sioux_marl.integrations.shared_policy:from_sb3")
    taken.clear()
    evaluate(spec.policy, make_env, eval_seeds(1))
    assert taken == sampled
    with pytest.raises(ConfigError, match="'algo' = 'Nope'.*an algorithm class of stable_baselines3 with load"):
        from_sb3(algo="Nope")
