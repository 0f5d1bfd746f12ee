"""Train third-party learners on sioux_marl at a given control-step budget, timed like for like.

Every learner gets the same budget and the same batch: ``batch_steps`` control steps (one full
episode by default) per iteration, then 3 PPO epochs over it, each library's default networks and
learning rate otherwise. A control step is one env step (every agent acts once), what BenchMARL
counts as a frame and RLlib as an env step. Throughput is control steps over the wall time of
training alone (sampling and updates, not building the learner), so it compares libraries.

=============  ==================================================================================
learner        what trains
=============  ==================================================================================
``maa2c``      the bundled MAA2C, the paper's settings, one env (resumed where its run was stopped)
``mappo``      BenchMARL MAPPO (critic over the global ``state``), one env in a worker process
``ippo``       BenchMARL IPPO (decentralised critics), one env in a worker process
``rllib_ppo``  RLlib PPO (new API stack), one module per group, one env runner process
``sb3_ppo``    Stable-Baselines3 PPO, one model shared by every agent (SuperSuit's vector env, the
               env in this process), no agent id: the padded observation alone tells agents apart
=============  ==================================================================================

Each trains over :func:`~sioux_marl.integrations.torchrl.torchrl_env` /
:func:`~sioux_marl.integrations.rllib.ppo_config`'s padded groups (``signal``, ``route``), or
:func:`~sioux_marl.integrations.supersuit.vec_env`'s one group of all agents (``sb3_ppo``), and
returns its trained policy as a :class:`~sioux_marl.benchmark.policy.Policy` (the adapters of
:mod:`sioux_marl.integrations`), with its artefacts (a BenchMARL run folder, an RLlib checkpoint)
under ``run_dir``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, fields, replace
from importlib.metadata import version
from pathlib import Path
from typing import Any

import sioux_marl
from sioux_marl.errors import ConfigError
from sioux_marl.integrations import require

EPOCHS = 3
MINIBATCHES = 5  # per epoch, over one batch


@dataclass(frozen=True)
class TrainSpec:
    scenario: str = "sioux_falls"
    mode: str = "joint"
    seed: int = 0
    total_steps: int = 7200
    batch_steps: int = 720
    horizon_s: int | None = None  # None: the scenario's (3600 s, 720 control steps)
    episode_log: str | None = None  # the training env's episode log (its learning curve), see sioux_marl.envs.episode_log

    def __post_init__(self) -> None:
        for name, low in (("total_steps", 1), ("batch_steps", MINIBATCHES), ("seed", 0)):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < low:
                raise ConfigError(name, value, f"an integer >= {low}")
        if self.batch_steps % MINIBATCHES:
            raise ConfigError("batch_steps", self.batch_steps, f"a multiple of {MINIBATCHES} (the minibatches per epoch)")

    def env_config(self) -> dict[str, Any]:
        """The training env's settings (the evaluation env takes only the horizon: it logs nothing)."""
        return {
            **({} if self.horizon_s is None else {"horizon_s": self.horizon_s}),
            **({} if self.episode_log is None else {"episode_log": self.episode_log}),
        }


@dataclass
class Trained:
    """A trained learner: its policy, what it trained on and how fast."""

    policy: Any
    library: str
    steps: int
    train_wall_s: float
    setup_wall_s: float
    artefact: str
    hyperparameters: dict[str, Any] = field(default_factory=dict)

    @property
    def throughput(self) -> float:
        """Control steps per second of training."""
        return self.steps / self.train_wall_s

    def record(self) -> dict[str, Any]:
        out = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "policy"}  # asdict would deep-copy the policy
        return {**out, "throughput_steps_s": self.throughput}


def train_benchmarl(algorithm: str, spec: TrainSpec, run_dir: Path) -> Trained:
    """BenchMARL MAPPO or IPPO (``algorithm``), its run folder and checkpoint under ``run_dir``."""
    require("benchmarl", "torchrl", f"the {algorithm} learner")
    from benchmarl.algorithms import IppoConfig, MappoConfig
    from benchmarl.experiment import Experiment, ExperimentConfig
    from benchmarl.models.mlp import MlpConfig

    from sioux_marl.integrations.torchrl import benchmarl_task
    from sioux_marl.integrations.torchrl_policy import from_benchmarl

    started = time.perf_counter()
    cfg = ExperimentConfig.get_from_yaml()
    cfg.max_n_iters, cfg.max_n_frames = None, spec.total_steps
    cfg.on_policy_collected_frames_per_batch, cfg.on_policy_n_envs_per_worker = spec.batch_steps, 1
    cfg.on_policy_minibatch_size = spec.batch_steps // MINIBATCHES
    cfg.on_policy_n_minibatch_iters = EPOCHS * MINIBATCHES
    # A worker process for the training env: BenchMARL also builds a test env in this process,
    # which takes this process's libsumo; in-process, the training env would fall back to TraCI.
    cfg.parallel_collection = True
    cfg.evaluation, cfg.render, cfg.loggers, cfg.create_json, cfg.checkpoint_at_end = False, False, ["csv"], False, True
    cfg.save_folder = str(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    algo = {"mappo": MappoConfig, "ippo": IppoConfig}[algorithm].get_from_yaml()
    experiment = Experiment(
        task=benchmarl_task(spec.scenario, mode=spec.mode, **spec.env_config()),
        algorithm_config=algo,
        model_config=MlpConfig.get_from_yaml(),
        critic_model_config=MlpConfig.get_from_yaml(),
        seed=spec.seed,
        config=cfg,
    )
    setup = time.perf_counter() - started
    started = time.perf_counter()
    experiment.run()  # closes its envs at the end
    wall = time.perf_counter() - started
    checkpoints = sorted((experiment.folder_name / "checkpoints").glob("checkpoint_*.pt"))
    hyper = {
        "lr": cfg.lr,
        "gamma": cfg.gamma,
        "batch_steps": spec.batch_steps,
        "minibatch_steps": cfg.on_policy_minibatch_size,
        "epochs": EPOCHS,
        "share_policy_params": cfg.share_policy_params,
        "model": "BenchMARL MlpConfig default",
    }
    return Trained(
        from_benchmarl(experiment, name=algorithm),
        f"benchmarl {version('benchmarl')} (torchrl {version('torchrl')})",
        int(experiment.total_frames),
        wall,
        setup,
        str(checkpoints[-1]) if checkpoints else str(experiment.folder_name),
        hyper,
    )


def train_rllib_ppo(spec: TrainSpec, run_dir: Path, num_env_runners: int = 1) -> Trained:
    """RLlib PPO, one module per group; its checkpoint in ``run_dir/checkpoint``. Starts (and stops) a local Ray."""
    ray = require("ray", "rllib", "the rllib_ppo learner")
    from sioux_marl.envs.sioux_env import parallel_env
    from sioux_marl.integrations.padding import prefix_groups
    from sioux_marl.integrations.rllib import ppo_config
    from sioux_marl.integrations.rllib_policy import from_checkpoint

    started = time.perf_counter()
    owns_ray = not ray.is_initialized()
    if owns_ray:
        ray.init(include_dashboard=False, log_to_driver=False)
    try:
        # RLlib's minibatch rows are agent steps of one module (the largest module sets the count per
        # epoch), BenchMARL's control steps with the group's agents stacked: the same 5 per epoch would
        # be batch / 5 x agents rows, but RLlib refuses a minibatch above the batch's env steps.
        agents = parallel_env(spec.scenario, spec.mode).possible_agents  # not started: no simulation
        largest = max(len(members) for members in prefix_groups(agents).values())
        config = (
            ppo_config(spec.scenario, spec.mode, num_env_runners=num_env_runners, **spec.env_config())
            .env_runners(rollout_fragment_length=spec.batch_steps // max(1, num_env_runners))
            .training(
                train_batch_size_per_learner=spec.batch_steps,
                minibatch_size=min(spec.batch_steps, spec.batch_steps // MINIBATCHES * largest),
                num_epochs=EPOCHS,
            )
            .debugging(seed=spec.seed)
        )
        algo = config.build_algo()
        setup = time.perf_counter() - started
        started, steps = time.perf_counter(), 0
        while steps < spec.total_steps:
            steps = int(algo.train()["env_runners"]["num_env_steps_sampled_lifetime"])
        wall = time.perf_counter() - started
        checkpoint = run_dir / "checkpoint"
        algo.save_to_path(str(checkpoint.resolve()))
        hyper = {
            "lr": config.lr,
            "gamma": config.gamma,
            "batch_steps": spec.batch_steps,
            "minibatch_agent_steps": config.minibatch_size,
            "epochs": EPOCHS,
            "num_env_runners": num_env_runners,
            "model": "RLlib DefaultPPOTorchRLModule default",
        }
        algo.stop()
    finally:
        if owns_ray:
            ray.shutdown()
    return Trained(
        from_checkpoint(checkpoint, name="rllib_ppo"), f"ray[rllib] {version('ray')}", steps, wall, setup, str(checkpoint), hyper
    )


def train_sb3_ppo(spec: TrainSpec, run_dir: Path) -> Trained:
    """Stable-Baselines3 PPO over every agent at once (parameter sharing); its model in ``run_dir/model.zip``."""
    sb3 = require("stable_baselines3", "sb3", "the sb3_ppo learner")
    from sioux_marl.integrations.shared_policy import from_sb3
    from sioux_marl.integrations.supersuit import vec_env

    started = time.perf_counter()
    venv = vec_env(spec.scenario, spec.mode, num_envs=1, num_cpus=0, base_class="stable_baselines3", **spec.env_config())
    try:
        agents = venv.num_envs  # one env copy: a sub-env per agent, all acting at each control step
        # SB3 counts sub-env steps and rows: the batch's control steps times the agents, in MINIBATCHES parts.
        model = sb3.PPO(
            "MlpPolicy",
            venv,
            n_steps=spec.batch_steps,
            batch_size=spec.batch_steps * agents // MINIBATCHES,
            n_epochs=EPOCHS,
            seed=spec.seed,
            device="cpu",
        )
        setup = time.perf_counter() - started
        started = time.perf_counter()
        model.learn(total_timesteps=spec.total_steps * agents)
        wall = time.perf_counter() - started
        steps = int(model.num_timesteps) // agents
    finally:
        venv.close()
    run_dir.mkdir(parents=True, exist_ok=True)
    path = run_dir / "model.zip"
    model.save(path)
    hyper = {
        "lr": model.learning_rate,
        "gamma": model.gamma,
        "batch_steps": spec.batch_steps,
        "minibatch_agent_steps": model.batch_size,
        "epochs": EPOCHS,
        "model": "SB3 MlpPolicy default, shared by all agents",
    }
    policy = from_sb3(path)  # as the spec sioux_marl.integrations.shared_policy:from_sb3 loads it
    policy.name = "sb3_ppo"
    return Trained(policy, f"stable-baselines3 {version('stable-baselines3')}", steps, wall, setup, str(path), hyper)


def train_maa2c(spec: TrainSpec, run_dir: Path) -> Trained:
    """The bundled MAA2C (one env, the paper's settings) at the same budget; its learning curve is
    its own ``progress.csv``. A run already in ``run_dir`` is resumed (or, when complete, kept)."""
    from sioux_marl.agents.maa2c import Args
    from sioux_marl.agents.maa2c import train as train_run
    from sioux_marl.agents.maa2c_nets import load_policy
    from sioux_marl.experiments.table2 import logged_wall_s, trained_steps

    started = time.perf_counter()
    kept = trained_steps(run_dir)
    if kept >= spec.total_steps:
        args = Args.load(run_dir)
    elif kept:
        args = replace(Args.load(run_dir), resume=str(run_dir), total_steps=spec.total_steps)
    else:
        args = Args(scenario=spec.scenario, mode=spec.mode, seed=spec.seed, total_steps=spec.total_steps, out=str(run_dir))
        args = replace(args, horizon_s=spec.horizon_s, torch_threads=1, progress=False, tensorboard=False, overwrite=True)
    if kept < spec.total_steps:
        train_run(args)
    policy = load_policy(run_dir, greedy=False)
    wall = logged_wall_s(run_dir)
    hyper = {f: getattr(args, f) for f in ("n_steps", "gamma", "lr_policy", "lr_value", "entropy_signal", "entropy_route")}
    setup = time.perf_counter() - started - wall if kept < spec.total_steps else 0.0
    return Trained(
        policy, f"sioux_marl MAA2C {sioux_marl.__version__}", policy.trained_steps, wall, max(setup, 0.0), str(run_dir), hyper
    )


LEARNERS = ("maa2c", "mappo", "ippo", "rllib_ppo", "sb3_ppo")


def train(learner: str, spec: TrainSpec, run_dir: Path) -> Trained:
    """Train ``learner`` (one of :data:`LEARNERS`) as ``spec`` says, on one torch thread in this
    process; a third-party learner's training env logs its episodes to ``run_dir/episodes.csv``."""
    import torch

    # As MAA2C's runs (--torch-threads 1): on a few shared cores, more threads only contend with
    # the env processes (10x slower updates measured on 2 cores with the default).
    torch.set_num_threads(1)
    if learner == "maa2c":
        return train_maa2c(spec, run_dir)
    log = Path(run_dir).resolve() / "episodes.csv"
    log.unlink(missing_ok=True)  # a third-party run starts anew: an earlier attempt's rows are not its curve
    spec = replace(spec, episode_log=str(log))
    if learner in ("mappo", "ippo"):
        return train_benchmarl(learner, spec, run_dir)
    if learner == "rllib_ppo":
        return train_rllib_ppo(spec, run_dir)
    if learner == "sb3_ppo":
        return train_sb3_ppo(spec, run_dir)
    raise ConfigError("learner", learner, f"one of {list(LEARNERS)}")
