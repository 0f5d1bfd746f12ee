"""The built wheel carries the assets: install it outside the source tree and load scenarios and the
shipped policies (sioux_marl.agents.pretrained)."""

import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_wheel_ships_assets_and_loads_from_installed_package(tmp_path):
    subprocess.run(
        [sys.executable, "-m", "build", "--wheel", "--no-isolation", "--outdir", str(tmp_path / "dist"), str(ROOT)],
        check=True,
        capture_output=True,
    )
    (wheel,) = (tmp_path / "dist").glob("sioux_marl-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    for scenario in ("sioux_falls", "paper_example"):
        for f in ("scenario.json", "network.net.xml", "signals.csv", "od.csv", "profiles.csv"):
            assert f"sioux_marl/assets/{scenario}/{f}" in names
    shipped = sorted(p.parent.name for p in (ROOT / "assets" / "pretrained").glob("*/about.json"))
    assert shipped == ["joint", "routing", "signal"]
    for name in shipped:
        files = sorted(p.relative_to(ROOT / "assets").as_posix() for p in (ROOT / "assets" / "pretrained" / name).rglob("*.pt"))
        assert len(files) == {"joint": 29, "signal": 17, "routing": 12}[name]
        for f in (f"pretrained/{name}/about.json", *files):
            assert f"sioux_marl/assets/{f}" in names
    target = tmp_path / "site"
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "--target", str(target), str(wheel)],
        check=True,
        capture_output=True,
    )
    code = (
        "import sioux_marl, sys; s = sioux_marl.load_scenario('sioux_falls');"
        "assert sioux_marl.__file__.startswith(sys.argv[1]), sioux_marl.__file__;"
        "assert str(s.root).startswith(sys.argv[1]), s.root;"
        "from sioux_marl.agents.pretrained import available, default_root, load_pretrained;"
        "assert str(default_root()).startswith(sys.argv[1]), default_root();"
        "from sioux_marl.benchmark.spec import installed_kinds, resolve;"
        "r = resolve('pretrained:routing');"  # through the wheel's entry points
        "assert sys.modules['sioux_marl.agents.spec_kinds'].__file__.startswith(sys.argv[1]);"
        "print(len(s.signals), len(s.route_agents), len(load_pretrained('routing').agents), r.mode,"
        "      *installed_kinds(), *available())"
    )
    out = subprocess.run(
        [sys.executable, "-c", code, str(target)],
        check=True,
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env={"PYTHONPATH": str(target), "PATH": "/usr/bin:/bin"},
    )
    assert out.stdout.split() == ["17", "12", "12", "routing", "maa2c", "pretrained", *shipped]
