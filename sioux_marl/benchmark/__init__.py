"""The benchmark, apart from any learner: the :class:`Policy` interface, the classical baselines and
their registry, the protocol (held-out seeds, full episodes) and its statistics and reports.

    from sioux_marl.benchmark import evaluate, eval_seeds, summarise, markdown_table
    print(markdown_table({"mine": summarise(evaluate(MyPolicy(), make_env, eval_seeds(10)))}))
"""

from sioux_marl.benchmark.policy import Policy, RandomPolicy
from sioux_marl.benchmark.protocol import EVAL_SEED_BASE, eval_seeds, evaluate, play_episode
from sioux_marl.benchmark.registry import BASELINES
from sioux_marl.benchmark.stats import METRICS, markdown_table, summarise, t_quantile_975, write_report

__all__ = [
    "BASELINES",
    "EVAL_SEED_BASE",
    "METRICS",
    "Policy",
    "RandomPolicy",
    "eval_seeds",
    "evaluate",
    "markdown_table",
    "play_episode",
    "summarise",
    "t_quantile_975",
    "write_report",
]
