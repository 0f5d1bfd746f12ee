"""The protocol leaves the caller's process as it found it: a torch-free policy is evaluated without
importing torch, and the caller's torch thread count is restored after the episodes."""

import subprocess
import sys

SCRIPT = """
import sys
from functools import partial
import sioux_marl
from sioux_marl.benchmark import eval_seeds, evaluate
from sioux_marl.benchmark.baselines import MaxPressurePolicy

make_env = partial(sioux_marl.parallel_env, "paper_example", mode="signal", horizon_s=50)
evaluate(MaxPressurePolicy(), make_env, eval_seeds(1))
print("torch imported:", "torch" in sys.modules)
import torch
torch.set_num_threads(2)
evaluate(MaxPressurePolicy(), make_env, eval_seeds(1))
print("threads after:", torch.get_num_threads())
"""


def test_a_torch_free_policy_imports_no_torch_and_the_callers_threads_are_restored():
    out = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "torch imported: False" in out.stdout and "threads after: 2" in out.stdout
