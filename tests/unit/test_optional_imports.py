"""The integrations stay optional: importing sioux_marl never imports ray/torchrl/supersuit/benchmarl/SB3,
and a missing library gives a SiouxMarlError that names the extra to install."""

import json
import subprocess
import sys
import textwrap

HEAVY = ["ray", "torchrl", "supersuit", "benchmarl", "tensordict", "stable_baselines3"]


def run_python(code: str) -> str:
    out = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], check=True, capture_output=True, text=True, timeout=120)
    return out.stdout.strip().splitlines()[-1]


def test_importing_the_package_and_integrations_imports_no_optional_library():
    loaded = json.loads(
        run_python(f"""
        import json, sys
        import sioux_marl, sioux_marl.integrations
        import sioux_marl.integrations.padding, sioux_marl.integrations.torchrl, sioux_marl.integrations.rllib
        import sioux_marl.integrations.supersuit, sioux_marl.integrations.shared_policy, sioux_marl.experiments.parallel
        print(json.dumps([m for m in {HEAVY!r} if m in sys.modules]))
    """)
    )
    assert loaded == []


def test_missing_libraries_raise_a_clear_error_naming_the_extra():
    # In a fresh interpreter, block every optional library as if it were not installed.
    results = json.loads(
        run_python(f"""
        import json, sys
        for name in {HEAVY!r}:
            sys.modules[name] = None  # `import name` now raises ImportError
        from sioux_marl.errors import SiouxMarlError
        from sioux_marl.integrations import MissingExtraError
        from sioux_marl.integrations import rllib, shared_policy, supersuit, torchrl
        from sioux_marl.experiments.parallel import run_tasks

        calls = {{
            "torchrl_env": lambda: torchrl.torchrl_env("paper_example"),
            "benchmarl_task": lambda: torchrl.benchmarl_task("paper_example"),
            "SiouxMarlTask": lambda: torchrl.SiouxMarlTask,
            "ppo_config": lambda: rllib.ppo_config("paper_example"),
            "rllib_make_env": lambda: rllib.make_env({{}}),
            "rllib_register": lambda: rllib.register(),
            "vec_env": lambda: supersuit.vec_env("paper_example"),
            "supersuit_padded": lambda: supersuit.supersuit_padded(None),
            "from_sb3": lambda: shared_policy.from_sb3(sys.executable),  # any existing file: the import fails first
            "run_tasks_ray": lambda: run_tasks(abs, [1], ray_address="local", progress=False),
        }}
        out = {{}}
        for name, call in calls.items():
            try:
                call()
                out[name] = "no error"
            except SiouxMarlError as exc:
                out[name] = [type(exc).__name__, isinstance(exc, ImportError), str(exc)]
        print(json.dumps(out))
    """)
    )
    extras = {
        "torchrl_env": "torchrl",
        "benchmarl_task": "torchrl",
        "SiouxMarlTask": "torchrl",
        "ppo_config": "rllib",
        "rllib_make_env": "rllib",
        "rllib_register": "rllib",
        "vec_env": "supersuit",
        "supersuit_padded": "supersuit",
        "from_sb3": "sb3",
        "run_tasks_ray": "rllib",
    }
    for name, extra in extras.items():
        kind, is_import_error, message = results[name]
        assert kind == "MissingExtraError" and is_import_error, name
        assert f"pip install sioux-marl[{extra}]" in message, (name, message)
    assert "'benchmarl'" in results["benchmarl_task"][2] and "'ray'" in results["run_tasks_ray"][2]
