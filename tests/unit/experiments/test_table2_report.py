"""Table 2's report from episode rows (no SUMO): cells across training seeds with each seed's mean,
digits by the interval, what each row is, the paper's targets tested, and the paper's table only
beside Sioux Falls."""

import json
import math

import pytest

from sioux_marl.benchmark.stats import METRICS, fmt, places
from sioux_marl.errors import ConfigError
from sioux_marl.experiments.table2_report import claims, describe, summarise_policy, write_report

EVAL = [10_000_000 + i for i in range(4)]


def rows(label, policy, mode, per_seed, *, greedy="", steps="", wall="", horizon=600, spread=1.0):
    """Episodes of ``label``: for each training seed (None: a fixed policy) its episodes' arrived
    are mean + (-1.5, -0.5, 0.5, 1.5) * spread, every other metric a tenth of it."""
    out = []
    for seed, mean in per_seed.items():
        for i, e in enumerate(EVAL):
            value = mean + (i - 1.5) * spread
            out.append(
                {
                    "label": label,
                    "policy": policy,
                    "mode": mode,
                    "train_seed": -1 if seed is None else seed,
                    "seed": e,
                    "greedy": greedy,
                    "trained_steps": steps,
                    "trained_wall_s": wall if seed is None or wall == "" else wall + seed,
                    "horizon_s": horizon,
                    **{k: value / 10 for k, _ in METRICS},
                    "arrived": value,
                }
            )
    return out


def test_digits_follow_the_interval():
    assert fmt(0.4366, 0.0514) == "0.437 ± 0.051" and fmt(3476.5, 101.6) == "3476 ± 102"
    assert (
        fmt(119.06, 1.46) == "119.1 ± 1.5"
        and fmt(0.0, 0.0) == "0 ± 0"
        and fmt(0.9, 0.0) == "0.9 ± 0"
        and fmt(2081118.2, None) == "2.081e+06"
    )
    assert places(0.0128) == 3 and places(12.0) == 0 and places(9.99) == 1


def test_a_trained_row_is_the_mean_of_its_seeds_means_with_the_interval_across_seeds():
    s = summarise_policy(rows("maa2c joint", "maa2c:r", "joint", {0: 3500.0, 1: 3530.0, 2: 3560.0}, greedy=False))
    arrived = s["arrived"]
    assert arrived["per_seed"] == {"0": 3500.0, "1": 3530.0, "2": 3560.0} and arrived["mean"] == 3530.0
    # sd of (3500, 3530, 3560) is 30; t(0.975, 2) = 4.303; half-width 4.303 * 30 / sqrt(3)
    assert arrived["ci95"] == pytest.approx(4.303 * 30 / math.sqrt(3)) and arrived["interval"] == "across seeds"
    assert arrived["n"] == 3 and arrived["ci95_over_episodes"] is not None
    one = summarise_policy(rows("maa2c joint", "maa2c:r", "joint", {0: 3500.0}))["arrived"]
    assert one["interval"] == "over episodes" and one["n"] == 4 and one["ci95"] == pytest.approx(3.182 * 1.2909944 / 2, rel=1e-6)
    fixed = summarise_policy(rows("fixed_time", "baseline:fixed_time", "routing", {None: 3000.0}))["arrived"]
    assert fixed["interval"] == "over episodes" and "per_seed" not in fixed


def test_each_row_says_what_it_is():
    trained = describe(rows("maa2c signal", "maa2c:r", "signal", {0: 1.0, 1: 2.0}, greedy=False, steps=500400, wall=100.0))
    assert (trained["learner"], trained["actions"], trained["trained_steps"], trained["train_seeds"]) == (
        "MAA2C",
        "sampled",
        500400,
        [0, 1],
    )
    assert trained["trained_wall_s"] == {"0": 100.0, "1": 101.0} and trained["horizon_s"] == 600 and trained["episodes"] == 4
    user = describe(rows("mine", "my_pkg:make", "joint", {None: 1.0}, greedy=False))
    assert (user["learner"], user["actions"], user["trained_steps"], user["train_seeds"]) == ("my_pkg:make", "sampled", None, [])
    assert describe(rows("max_pressure", "baseline:max_pressure", "signal", {None: 1.0}))["actions"] == "rule"


def table(tmp_path, scenario="paper_example", **extra):
    every = (
        rows("maa2c joint", "maa2c:j", "joint", {0: 3540.0, 1: 3550.0, 2: 3560.0}, greedy=False, steps=500400)
        + rows("maa2c signal", "maa2c:s", "signal", {0: 3490.0, 1: 3495.0, 2: 3500.0}, greedy=False, steps=500400)
        + rows("maa2c routing", "maa2c:r", "routing", {0: 3480.0, 1: 3490.0, 2: 3500.0}, greedy=False, steps=500400)
        + rows("fixed_time", "baseline:fixed_time", "routing", {None: 3088.0})
        + rows("max_pressure", "baseline:max_pressure", "signal", {None: 3441.0})
    )
    for label, spec in extra.items():
        every += rows(label, spec, "joint", {None: 2000.0}, greedy=False)
    report = write_report(
        every, tmp_path, scenario=scenario, seeds=[0, 1, 2], modes=("joint", "signal", "routing"), command="cmd"
    )
    return report, (tmp_path / "table2.md").read_text()


def test_the_paper_targets_are_tested_on_the_table(tmp_path):
    report, md = table(tmp_path)
    verdicts = {(c["a"], c["b"], c["metric"]): c["verdict"] for c in report["claims"]}
    assert verdicts[("maa2c signal", "fixed_time", "arrived")] == "holds"
    assert verdicts[("maa2c joint", "maa2c signal", "arrived")] == "holds"  # 55 apart, seeds within 10
    assert verdicts[("maa2c signal", "maa2c routing", "arrived")] == "not shown"  # 5 apart, seeds 20 apart
    assert verdicts[("maa2c signal", "fixed_time", "average_delay_s")] == "reversed"  # the rows' delays are a tenth of arrived
    joint_mp = next(c for c in report["claims"] if c["b"] == "max_pressure")
    assert joint_mp["difference"] == pytest.approx(3550.0 - 3441.0) and joint_mp["test"].startswith("across training seeds")
    assert "| joint control moves more vehicles than signal-only control (maa2c joint − maa2c signal) | 55 ± " in md


def test_the_markdown_says_how_each_row_was_made_and_shows_the_papers_table_beside_sioux_falls_only(tmp_path):
    report, md = table(tmp_path, mine="my_pkg:make")
    assert "baselines only" not in md and "Table 2 (paper)" not in md and "total reward" not in md
    assert "mean over training seeds of each seed's mean, ± 95 % CI across seeds" in md and "Fixed policies" in md
    assert "| maa2c joint | MAA2C | sampled | 500,400 | 0 1 2 | 3550 ± 25 |" in md
    assert "| mine | my_pkg:make | sampled | - | - | 2000.0 ± 2.1 |" in md
    assert "| maa2c joint | 1 | 3550 |" in md  # each seed's mean, at the row's digits
    saved = json.loads((tmp_path / "table2.json").read_text())
    assert (
        saved["horizon_s"] == 600
        and saved["command"] == "cmd"
        and saved["package"]
        and saved["rows"]["mine"]["actions"] == "sampled"
    )
    assert "total_steps" not in saved and "greedy" not in saved  # per row, not one for the table
    _, sf = table(tmp_path / "sf", scenario="sioux_falls")
    assert sf.rstrip().endswith("| Vehicle routing | 3157 | 86.6 | 8.6 | 0.73 |")


def test_rows_of_different_horizons_are_refused(tmp_path):
    mixed = rows("a", "baseline:fixed_time", "routing", {None: 1.0}) + rows("b", "x:y", "joint", {None: 1.0}, horizon=3600)
    with pytest.raises(ConfigError, match=r"horizon_s.*one horizon for every row"):
        write_report(mixed, tmp_path, scenario="paper_example", seeds=[], modes=())
    assert not (tmp_path / "table2.json").exists()


def test_claims_with_one_seed_pair_the_shared_episodes():
    a = rows("maa2c signal", "maa2c:s", "signal", {0: 3100.0}, spread=5.0)
    b = rows("fixed_time", "baseline:fixed_time", "routing", {None: 3088.0}, spread=5.0)
    summary = {"maa2c signal": summarise_policy(a), "fixed_time": summarise_policy(b)}
    (c, _) = claims(summary, {"maa2c signal": a, "fixed_time": b})
    assert c["test"] == "paired over held-out episodes" and c["difference"] == pytest.approx(12.0) and c["ci95"] == 0.0
    assert c["verdict"] == "holds"
