"""The package's layering, read from every module's imports (those inside functions too): the
simulator is imported in one module, and the benchmark stands apart from the bundled learner."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "sioux_marl"


def imports(source: str, here: str) -> set[str]:
    """Every module the code of module ``here`` imports, at any depth (relative imports resolved)."""
    tree = ast.parse(source)
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parent = here.rsplit(".", node.level)[0]
                base = f"{parent}.{base}" if base else parent
            found.add(base)
    return found


MODULES = {
    p.relative_to(PACKAGE).as_posix(): imports(p.read_text(), ".".join(p.relative_to(PACKAGE.parent).with_suffix("").parts))
    for p in sorted(PACKAGE.rglob("*.py"))
}


def test_the_walk_sees_imports_inside_functions_and_resolves_relative_ones():
    code = "import os\ndef f():\n    import libsumo\n    from traci import constants\n    from ..agents import maa2c\n"
    assert imports(code, "sioux_marl.benchmark.spec") == {"os", "libsumo", "traci", "sioux_marl.agents"}
    assert "sioux_marl.sim" in MODULES["envs/sioux_env.py"]


@pytest.mark.parametrize("simulator", ["libsumo", "traci"])
def test_only_sim_py_imports_the_simulator(simulator):
    importers = sorted(m for m, names in MODULES.items() if any(n == simulator or n.startswith(simulator + ".") for n in names))
    assert importers == ["sim.py"]


def test_the_benchmark_imports_nothing_of_the_trainer():
    # MAA2C's policy-spec kinds reach the benchmark as entry points (pyproject.toml), not imports
    offenders = {
        m: sorted(n for n in names if n.startswith("sioux_marl.agents"))
        for m, names in MODULES.items()
        if m.startswith("benchmark/")
    }
    assert {m: n for m, n in offenders.items() if n} == {}
