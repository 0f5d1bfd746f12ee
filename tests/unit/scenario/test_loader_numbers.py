"""Scenario numbers are checked at load (issue 21 item 6): one number of one file of a copy of
``paper_example`` is broken (NaN, inf, negative, huge, text) and the load must raise a
ScenarioError naming that file, row and field, never a raw ValueError/OverflowError/MemoryError.

``test_one_broken_number_is_a_typed_error`` runs MUTATIONS derandomized examples (the same ones
every run) and asserts that each kind of break and each file was tried at least MIN_PER_KIND /
MIN_PER_FILE times; run with ``-s`` to see the counts.
"""

from __future__ import annotations

import csv
import json
import math
import shutil
import tempfile
from collections import Counter
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sioux_marl import load_scenario
from sioux_marl.errors import ScenarioError
from sioux_marl.scenario.od_table import MAX_EPISODE_VEHICLES, MAX_PROFILE_RATIO
from sioux_marl.scenario.scenario_json import VEHICLE_BOUNDS, assets_root
from sioux_marl.scenario.sources import MAX_PEAK_FLOW_VEH_H

MUTATIONS = 300
MIN_PER_KIND = 20
MIN_PER_FILE = 20
PRISTINE = assets_root() / "paper_example"

# Every number the loader reads from paper_example: (file, row, field); row None for scenario.json.
# Id columns (index, phase, profile) have no upper bound, so "huge" is not a break for them.
_CSV_CELLS = (
    [("od.csv", r, f) for r in (1, 2) for f in ("peak_flow_veh_h", "index", "profile")]
    + [("profiles.csv", r, f"p{k}") for r in range(1, 5) for k in range(1, 11)]
    + [("profiles.csv", r, "profile") for r in range(1, 5)]
    + [("signals.csv", r, f) for r in range(1, 15) for f in ("green_s", "phase")]
)
_JSON_FIELDS = [
    "horizon_s",
    "period_s",
    "fixed_time.green_s",
    "fixed_time.yellow_s",
    *(f"vehicle.{k}" for k in VEHICLE_BOUNDS),
]
_IDS = {"index", "profile", "phase"}


def _read_csv(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        return list(reader.fieldnames), list(reader)


def _write_csv(path: Path, fields, rows) -> None:
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fields, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def _set_json(path: Path, dotted: str, value) -> None:
    spec = json.loads(path.read_text())
    *parents, leaf = dotted.split(".")
    node = spec
    for p in parents:
        node = node[p]
    node[leaf] = value
    path.write_text(json.dumps(spec))  # writes NaN / Infinity as Python's json reads them back


_negative = st.one_of(st.integers(max_value=-1), st.floats(max_value=-1e-9, allow_nan=False, allow_infinity=False))
# Above every cap (the largest per-field one is MAX_PEAK_FLOW_VEH_H = 1e5).
_huge = st.one_of(st.integers(min_value=10**6, max_value=10**40), st.floats(min_value=1e6, allow_nan=False, allow_infinity=False))
# Letters only: never a finite number ("nan", "inf" and "infinity" parse, to non-finite values).
_text = st.text(alphabet="abcdefghijklmnopqrstuvwxyz _-", min_size=1, max_size=12)


@st.composite
def mutations(draw):
    kind = draw(st.sampled_from(["nan", "inf", "-inf", "negative", "huge", "text"]))
    in_json = draw(st.integers(0, 3)) == 0  # about a quarter of the breaks in scenario.json
    if in_json:
        file, row, field = "scenario.json", None, draw(st.sampled_from(_JSON_FIELDS))
    else:
        file, row, field = draw(st.sampled_from(_CSV_CELLS))
        if kind == "huge" and field in _IDS:
            kind = "negative"
    value = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}.get(kind)
    if kind == "negative":
        value = draw(_negative)
    elif kind == "huge":
        value = draw(_huge)
    elif kind == "text":
        value = draw(_text) if not in_json else draw(st.one_of(_text, st.booleans(), st.none(), st.just([1])))
    return kind, file, row, field, value


def _apply(root: Path, file: str, row, field: str, value) -> None:
    if row is None:
        _set_json(root / file, field, value)
        return
    fields, rows = _read_csv(root / file)
    rows[row - 1][field] = value if isinstance(value, str) else repr(value)
    _write_csv(root / file, fields, rows)


def test_one_broken_number_is_a_typed_error(capsys):
    tried: Counter = Counter()
    files: Counter = Counter()

    @settings(
        max_examples=MUTATIONS, derandomize=True, database=None, deadline=None, suppress_health_check=[HealthCheck.too_slow]
    )
    @given(mutations())
    def one(m):
        kind, file, row, field, value = m
        tried[kind] += 1
        files[file] += 1
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp) / "paper_example"
            shutil.copytree(PRISTINE, root)
            _apply(root, file, row, field, value)
            with pytest.raises(ScenarioError) as err:
                load_scenario(root)
        assert err.value.file.endswith(file), (m, str(err.value))
        assert err.value.field == field, (m, str(err.value))
        assert err.value.row == row, (m, str(err.value))

    one()
    with capsys.disabled():
        print(
            f"\nmutated scenario folders tried: {sum(tried.values())}; by kind {dict(sorted(tried.items()))}; "
            f"by file {dict(sorted(files.items()))}"
        )
    assert sum(tried.values()) >= MUTATIONS
    assert all(tried[k] >= MIN_PER_KIND for k in ("nan", "inf", "-inf", "negative", "huge", "text")), tried
    assert all(files[f] >= MIN_PER_FILE for f in ("scenario.json", "od.csv", "profiles.csv", "signals.csv")), files


# --------------------------------------------------------------------------- the named cases


def _edit(root: Path, file: str, edit) -> None:
    fields, rows = _read_csv(root / file)
    new = edit(rows)  # a list replaces the rows; None means they were edited in place
    _write_csv(root / file, fields, rows if new is None else new)


def test_header_only_od_file_is_an_error(scenario_copy):
    root = scenario_copy()
    _edit(root, "od.csv", lambda rows: [])
    with pytest.raises(ScenarioError, match=r"od.csv: no demand rows"):
        load_scenario(root)


def test_all_zero_demand_is_an_error(scenario_copy):
    root = scenario_copy()
    _edit(root, "od.csv", lambda rows: [r.update(peak_flow_veh_h="0") for r in rows] and None)
    with pytest.raises(ScenarioError, match="no demand") as err:
        load_scenario(root)
    assert err.value.field == "peak_flow_veh_h"


def test_zero_profiles_of_every_od_are_no_demand(scenario_copy):
    root = scenario_copy()
    _edit(root, "profiles.csv", lambda rows: [r.update({f"p{k}": "0" for k in range(1, 11)}) for r in rows] and None)
    with pytest.raises(ScenarioError, match="no demand"):
        load_scenario(root)


def test_total_demand_above_the_cap_is_an_error_before_any_departure(scenario_copy):
    """Each number within its own bound, the product over MAX_EPISODE_VEHICLES."""
    root = scenario_copy()
    _edit(root, "od.csv", lambda rows: [r.update(peak_flow_veh_h=f"{MAX_PEAK_FLOW_VEH_H:g}") for r in rows] and None)
    _edit(
        root,
        "profiles.csv",
        lambda rows: [r.update({f"p{k}": f"{MAX_PROFILE_RATIO:g}" for k in range(1, 11)}) for r in rows] and None,
    )
    with pytest.raises(
        ScenarioError, match=rf"total scheduled demand, 2e\+06 vehicles per episode, is above the cap of {MAX_EPISODE_VEHICLES:,}"
    ) as err:
        load_scenario(root)
    assert (err.value.row, err.value.field) == (1, "peak_flow_veh_h")


def test_1e12_flow_names_row_and_field(scenario_copy):
    root = scenario_copy()
    _edit(root, "od.csv", lambda rows: rows[1].update(peak_flow_veh_h="1e12"))
    with pytest.raises(
        ScenarioError, match=r"od.csv, row 2, field 'peak_flow_veh_h': 1000000000000.0 is above the maximum 100000"
    ):
        load_scenario(root)


@pytest.mark.parametrize(
    ("value", "message"), [(-1, "outside the allowed range"), (1e9, "outside"), ("5", "not a number"), (True, "not a number")]
)
def test_bad_yellow_is_an_error_not_zero(scenario_copy, value, message):
    root = scenario_copy()
    _set_json(root / "scenario.json", "fixed_time.yellow_s", value)
    with pytest.raises(ScenarioError, match=message) as err:
        load_scenario(root)
    assert err.value.field == "fixed_time.yellow_s"


def test_zero_yellow_is_allowed(scenario_copy):
    root = scenario_copy()
    _set_json(root / "scenario.json", "fixed_time.yellow_s", 0)
    assert load_scenario(root).fixed_yellow_s == 0.0


@pytest.mark.parametrize(
    ("edit", "field", "message"),
    [
        (lambda s: s["vehicle"].update(wheels=4), "vehicle.wheels", "unknown key"),
        (lambda s: s["vehicle"].update(length_m=0), "vehicle.length_m", r"outside the allowed range \(0, 50\]"),
        (lambda s: s.update(vehicle=[5]), "vehicle", "must be a JSON object"),
        (lambda s: s.update(horizon_s=True), "horizon_s", "not an integer"),
        (lambda s: s.update(horizon_s=3600.0), "horizon_s", "not an integer"),
        (lambda s: s.update(period_s=7), "horizon_s", "multiple of period_s=7"),
        (lambda s: s.update(name=3), "name", "must be a string"),
        (lambda s: s["files"].update(demand=1), "files.demand", "must be a file name"),
    ],
)
def test_bad_spec_values(scenario_copy, edit, field, message):
    root = scenario_copy()
    spec = json.loads((root / "scenario.json").read_text())
    edit(spec)
    (root / "scenario.json").write_text(json.dumps(spec))
    with pytest.raises(ScenarioError, match=message) as err:
        load_scenario(root)
    assert err.value.field == field


@pytest.mark.parametrize(
    ("file", "text", "match"),
    [
        ("scenario.json", "[1, 2]", "must hold a JSON object"),
        ("scenario.json", "[" * 100_000, "scenario.json"),  # deeper than the JSON parser recurses
        ("od.csv", b"\xff\xfe index", "not readable as UTF-8 CSV"),
        (
            "signals.csv",
            "junction,phase,name,state,green_s\n1,0,main\n",
            r"row 1, field 'state': the row ends before column 'state'",
        ),
        (
            "od.csv",
            "index,origin,destination,peak_flow_veh_h,profile,routes\n1,O1,D1,720,1,O1 1 2 3 6 D1,extra\n",
            r"row 1: 7 cells, the header has 6",
        ),
    ],
)
def test_unreadable_files_are_scenario_errors(scenario_copy, file, text, match):
    root = scenario_copy()
    path = root / file
    path.write_bytes(text) if isinstance(text, bytes) else path.write_text(text)
    with pytest.raises(ScenarioError, match=match):
        load_scenario(root)
