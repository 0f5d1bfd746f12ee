"""Trained MAA2C policies shipped with the package, loaded by name.

    policy = load_pretrained("joint")                # a MAA2CPolicy; its env: policy.scenario, .mode, .env_config
    available()                                      # {"joint": "pretrained:joint", ...}: name -> policy spec
    export_pretrained("runs/joint", "joint")         # a run's checkpoint -> assets/pretrained/joint/

A shipped policy is one folder, ``<root>/<name>/``, of ``assets/pretrained/`` (carried into the
wheel with the scenarios; :func:`default_root`):

``nets/<agent>.pt``
    One file per agent: that agent's policy net only (no value net, no optimiser), as float16, 2
    bytes per parameter (about 0.5 MB for a Sioux Falls agent); in all about a twelfth of the run's
    checkpoint (both towers' weights and Adam's two moments, 4 bytes each). They load back as
    float32, so the shipped policy is the trained one with each weight rounded to float16 (relative
    error <= 2**-11). One file per agent, rather than the stacked tensors the trainer keeps, keeps
    each file small and lets one agent's net be read alone.
``about.json``
    What the nets were trained on (``identity``: env id and scenario content hash), their scenario,
    mode, env settings and net widths, the training run they come from, the sha256 of each agent's
    file, and ``figure``: held-out episode 0 (seed ``EVAL_SEED_BASE``, greedy actions)
    played by the policy loaded from these files, through the benchmark protocol. Loading the
    folder and playing that episode again gives the figure exactly, on the same kind of CPU: a test
    checks every shipped policy.

Loading refuses, with a typed error, a name that is not shipped (:class:`PretrainedError`, listing
those that are), a folder whose files are corrupt or do not fit together (:class:`PretrainedError`),
and a policy trained on another env version or scenario content (:class:`EnvVersionError`, as for a
checkpoint). From the shell: ``sioux-marl pretrained list``, ``sioux-marl pretrained export RUN_DIR
--name NAME``, ``sioux-marl evaluate --pretrained NAME``.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import re
import shutil
from functools import partial
from pathlib import Path
from typing import Any

import torch

import sioux_marl
from sioux_marl.agents.checkpoints import load_checkpoint, why
from sioux_marl.agents.evaluation import MAA2CPolicy
from sioux_marl.agents.maa2c_args import Args
from sioux_marl.agents.maa2c_nets import model_for
from sioux_marl.agents.networks import ActorCritic
from sioux_marl.agents.runlock import RunLock
from sioux_marl.errors import ConfigError, PretrainedError
from sioux_marl.scenario.identity import env_identity, require_same_task
from sioux_marl.scenario.scenario_json import assets_root, available_scenarios

FORMAT = 2  # of about.json and nets/ (1: one policy.pt of stacked tensors); a reader of another format refuses the folder
NETS, ABOUT = "nets", "about.json"
STORED = torch.float16  # more mantissa than bfloat16, and trained weights lie far inside its range
NET_FIELDS = ("signal_hidden", "route_hidden", "lstm_size")  # the Args fields that shape the policy nets
_NAME = re.compile(r"[A-Za-z0-9_-]+")  # a folder name and the rest of a spec: no path, no ':'
_FIX = "reinstall the package, or export the policy anew (sioux-marl pretrained export RUN_DIR --name NAME)"
_ABOUT_KEYS = ("format", "identity", "scenario", "mode", "env_config", "nets", "weights", "figure")


def default_root() -> Path:
    """``pretrained/`` of the bundled assets: in the installed package, or the repository's ``assets/``."""
    return assets_root() / "pretrained"


def available(root: str | Path | None = None) -> dict[str, str]:
    """Name -> policy spec (``pretrained:<name>``) of each policy in ``root`` (default: the shipped
    ones; empty where there are none). Only lists the folders that hold an ``about.json``: a corrupt
    one is reported when it is loaded. The specs resolve the default root's policies."""
    folder = Path(root) if root is not None else default_root()
    names = sorted(p.parent.name for p in folder.glob(f"*/{ABOUT}") if _NAME.fullmatch(p.parent.name))
    return {name: f"pretrained:{name}" for name in names}


def load_pretrained(name: str, greedy: bool = True, root: str | Path | None = None) -> MAA2CPolicy:
    """The policy ``<root>/<name>/`` (default root: the shipped ones), acting greedily (argmax) or
    sampling. Its value nets are not shipped, so the model has none: it acts, it does not learn."""
    folder = Path(root) if root is not None else default_root()
    if not isinstance(name, str) or not _NAME.fullmatch(name) or not (folder / name / ABOUT).is_file():
        shipped = sorted(available(folder)) or "none"
        raise PretrainedError(name, folder / str(name), "is not a pretrained policy", f"available: {shipped}")
    return _load(folder / name, greedy, name)


def export_pretrained(run_dir: str | Path, name: str, root: str | Path | None = None, overwrite: bool = False) -> Path:
    """Write the policy of ``run_dir``'s checkpoint as ``<root>/<name>/`` (default root: the
    package's own, i.e. ship it) and return that folder. The figure in ``about.json`` is computed
    by loading the written files, so it is what the shipped weights do. The folder appears whole or
    not at all; one already there is refused unless ``overwrite``. The run directory's lock is held
    while its checkpoint is read (RunLockedError while it trains)."""
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise ConfigError("name", name, "letters, digits, '_' and '-' (a folder name and a policy spec's rest)")
    with RunLock(run_dir):  # not while a training process rotates its checkpoints
        state, path = load_checkpoint(run_dir)  # refuses a checkpoint of another env version or scenario
    args = Args.from_dict(state["args"])
    if args.scenario not in available_scenarios():
        raise ConfigError(
            "scenario", args.scenario, f"a bundled scenario {list(available_scenarios())}: a scenario folder is not shipped"
        )
    weights = {k.removeprefix("policy."): v for k, v in state["model"].items() if k.startswith("policy.")}
    about = {
        "name": name,
        "identity": env_identity(args.scenario, args.env_config()),
        "scenario": args.scenario,
        "mode": args.mode,
        "env_config": args.env_config(),
        "nets": {f: getattr(args, f) for f in NET_FIELDS},
        "trained_steps": int(state["global_step"]),
        "trained_episodes": int(state["episode"]),
        "run": {"name": Path(run_dir).resolve().name, "checkpoint": path.name, "seed": args.seed},
    }
    root = Path(root) if root is not None else default_root()
    return _write(weights, about, root / name, overwrite)


def _write(weights: dict[str, torch.Tensor], about: dict[str, Any], target: Path, overwrite: bool) -> Path:
    """The policy folder ``target`` from the policy tower's stacked weights (the trainer's layout),
    one float16 file per agent, with ``about`` (the fields before ``weights``) completed by the
    files' sha256 and the figure, played from the written files."""
    if target.exists() and not overwrite:  # before the figure's episode is played
        taken = f"a name not in {target.parent} (it holds {target}), or overwrite=True (--overwrite)"
        raise ConfigError("name", target.name, taken)
    stored = {k: v.to(STORED) for k, v in weights.items()}
    beyond = [k for k, v in stored.items() if not torch.isfinite(v).all()]
    if beyond:
        raise ConfigError("weights", target.name, f"a policy whose weights fit float16; {beyond} do not (or are not finite)")
    model, agents = _nets(about, target.name, target / ABOUT)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = _aside(target.parent, target.name, "new")
    try:
        (tmp / NETS).mkdir()
        files = {}
        for agent, part in _split(model.policy, agents, stored).items():
            torch.save(part, tmp / NETS / f"{agent}.pt")
            files[agent] = hashlib.sha256((tmp / NETS / f"{agent}.pt").read_bytes()).hexdigest()
        about = {
            "format": FORMAT,
            **about,
            "weights": {
                "dtype": str(STORED).removeprefix("torch."),
                "parameters": sum(v.numel() for v in stored.values()),
                "sha256": files,
            },
            "figure": None,
        }
        _write_about(tmp, about)
        about["figure"] = _figure(_load(tmp, True, target.name))
        _write_about(tmp, about)
        _replace(tmp, target)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)  # gone already where the export succeeded
    return target


def read_about(folder: str | Path) -> dict[str, Any]:
    """A policy folder's ``about.json``, checked to be one this version reads (PretrainedError if not)."""
    folder = Path(folder)
    path = folder / ABOUT
    try:
        about = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise PretrainedError(folder.name, path, f"is not readable JSON ({why(exc)})", _FIX) from None
    missing = [k for k in _ABOUT_KEYS if k not in about] if isinstance(about, dict) else list(_ABOUT_KEYS)
    if missing:
        raise PretrainedError(folder.name, path, f"lacks {missing}", _FIX)
    wrong = [k for k in ("identity", "env_config", "nets", "weights") if not isinstance(about[k], dict)]
    if wrong:
        raise PretrainedError(folder.name, path, f"records {wrong} as something other than JSON objects", _FIX)
    if about["format"] != FORMAT:
        problem = f"is of format {about['format']!r}; this version reads format {FORMAT}"
        raise PretrainedError(folder.name, path, problem, "use the sioux_marl version that made it")
    return about


def _nets(about: dict[str, Any], name: str, path: Path) -> tuple[ActorCritic, list[str]]:
    """Blank nets of the widths ``about`` (read from ``path``) records, for the agents of its
    scenario and mode."""
    try:
        nets = Args(scenario=about["scenario"], mode=about["mode"], **about["nets"])
    except (ConfigError, TypeError) as exc:
        raise PretrainedError(name, path, f"records invalid net settings ({exc})", _FIX) from None
    return model_for(nets, about["env_config"])


def _split(tower: torch.nn.Module, agents: list[str], stacked: dict[str, torch.Tensor]) -> dict[str, dict[str, torch.Tensor]]:
    """Agent -> its slice of each stacked parameter (a copy: saving a view would save the whole stack)."""
    parts: dict[str, dict[str, torch.Tensor]] = {a: {} for a in agents}
    for key, ids in _slices(tower):
        for j, i in enumerate(ids.tolist()):
            parts[agents[i]][key] = stacked[key][j].clone()
    return parts


def _join(tower: torch.nn.Module, agents: list[str], parts: dict[str, dict[str, torch.Tensor]]) -> dict[str, torch.Tensor]:
    """The stacked parameters from each agent's slices (:func:`_split` undone)."""
    return {key: torch.stack([parts[agents[i]][key] for i in ids.tolist()]) for key, ids in _slices(tower)}


def _slices(tower: torch.nn.Module) -> list[tuple[str, torch.Tensor]]:
    """Each stacked parameter's name with the agent index of each slice along its first axis."""
    names = {id(p): k for k, p in tower.named_parameters()}
    return [(names[id(p)], ids) for p, ids in tower.agent_params()]


def _load(folder: Path, greedy: bool, name: str) -> MAA2CPolicy:
    about = read_about(folder)
    # EnvVersionError: nets of another task
    require_same_task(about["identity"], about["scenario"], folder / ABOUT, about["env_config"])
    model, agents = _nets(about, name, folder / ABOUT)
    files = about["weights"].get("sha256")
    if not isinstance(files, dict) or sorted(files) != sorted(agents):
        raise PretrainedError(name, folder / ABOUT, f"records no weights file for each agent of {about['mode']} control", _FIX)
    parts = {}
    for agent in agents:
        path = folder / NETS / f"{agent}.pt"
        try:
            data = path.read_bytes()
        except OSError as exc:
            raise PretrainedError(name, path, f"cannot be read ({why(exc)})", _FIX) from None
        if hashlib.sha256(data).hexdigest() != files[agent]:
            raise PretrainedError(name, path, f"is not the file its {ABOUT} records (sha256 differs: truncated or changed)", _FIX)
        try:
            parts[agent] = torch.load(io.BytesIO(data), weights_only=True, map_location="cpu")  # the bytes checked
        except Exception as exc:  # torch.load raises many types for a garbled file
            raise PretrainedError(name, path, f"is not a weights file ({why(exc)})", _FIX) from None
    try:
        model.policy.load_state_dict({k: v.float() for k, v in _join(model.policy, agents, parts).items()})
    except (KeyError, RuntimeError) as exc:  # a slice missing, or tensors of other shapes
        misfit = f"holds no policy nets that fit {ABOUT}'s settings ({why(exc)})"
        raise PretrainedError(name, folder / NETS, misfit, _FIX) from None
    del model.value  # not shipped: a call that needs values fails, rather than read the initialisation's
    return MAA2CPolicy(
        model,
        agents,
        greedy,
        mode=about["mode"],
        scenario=about["scenario"],
        env_config=about["env_config"],
        trained_steps=about.get("trained_steps"),
        train_seed=about.get("run", {}).get("seed"),
    )


def _figure(policy: MAA2CPolicy) -> dict[str, Any]:
    """What ``about.json`` records as the figure: held-out episode 0 of ``policy`` in its own env."""
    from sioux_marl.benchmark import eval_seeds, evaluate

    make_env = partial(sioux_marl.parallel_env, policy.scenario, mode=policy.mode, **policy.env_config)
    return {"greedy": policy.greedy, "episode": evaluate(policy, make_env, eval_seeds(1))[0]}


def _write_about(folder: Path, about: dict[str, Any]) -> None:
    (folder / ABOUT).write_text(json.dumps(about, indent=2) + "\n")


def _replace(tmp: Path, target: Path) -> None:
    """``tmp`` renamed to ``target``; an old ``target`` is first renamed aside, then removed."""
    old = None
    if target.exists():
        old = _aside(target.parent, target.name, "old")
        os.replace(target, old / target.name)
    os.replace(tmp, target)
    if old is not None:
        shutil.rmtree(old)


def _aside(root: Path, name: str, what: str) -> Path:
    """A fresh folder of ``root`` beside the policies: a dot name, which available() never lists
    (nor ``_NAME`` matches); one left by a killed export is cleared first."""
    folder = root / f".{name}.{what}.{os.getpid()}"
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir()
    return folder
