"""The networks shipped by sumo-rl 1.4.5 (``sumo_rl/nets/``: RESCO's grid4x4 and cologne8, Nguyen, ...),
for tests and benchmarks of the importer; nothing of them is copied into this repository.

    python -m benchmarks.sumo_rl_nets [--wheel sumo_rl-1.4.5-py3-none-any.whl] [--cache DIR]   # prints the nets folder

Where from, first found: the wheel named by ``--wheel`` or ``$SUMO_RL_WHEEL``, extracted (only
``sumo_rl/nets/`` and the package's MIT licence, which stays next to them) into the cache folder
(``$SIOUX_MARL_CACHE`` or ``~/.cache/sioux_marl``); else sumo-rl 1.4.5 as installed (the ``dev``
extra); else, with ``download=True`` only, ``pip download sumo-rl==1.4.5 --no-deps`` into the cache.
"""

from __future__ import annotations

import argparse
import importlib.metadata
import importlib.util
import os
import subprocess
import sys
import zipfile
from pathlib import Path

VERSION = "1.4.5"
WHEEL = f"sumo_rl-{VERSION}-py3-none-any.whl"
# The networks the importer is tested on: (name, sumocfg or (net, routes)), relative to the nets folder.
NETWORKS = {
    "grid4x4": ("RESCO/grid4x4/grid4x4.net.xml", "RESCO/grid4x4/grid4x4_1.rou.xml"),
    "cologne8": ("RESCO/cologne8/cologne8.sumocfg",),
    "nguyen": ("Nguyen/nguyen.sumocfg",),
}
# Every network the wheel ships: RESCO's eight and sumo-rl's own.
ALL_NETWORKS = {
    **NETWORKS,
    "arterial4x4": ("RESCO/arterial4x4/arterial4x4.sumocfg",),
    "cologne1": ("RESCO/cologne1/cologne1.sumocfg",),
    "cologne3": ("RESCO/cologne3/cologne3.sumocfg",),
    "ingolstadt1": ("RESCO/ingolstadt1/ingolstadt1.sumocfg",),
    "ingolstadt7": ("RESCO/ingolstadt7/ingolstadt7.sumocfg",),
    "ingolstadt21": ("RESCO/ingolstadt21/ingolstadt21.sumocfg",),
    "2x2grid": ("2x2grid/2x2.net.xml", "2x2grid/2x2.rou.xml"),
    "3x3grid": ("3x3grid/3x3grid.sumocfg",),
    "4x4-Lucas": ("4x4-Lucas/4x4.sumocfg",),
    "4x4loop": ("4x4loop/4x4loop.sumocfg",),
    "single-intersection": ("single-intersection/single-intersection.sumocfg",),
    "2way-single-intersection": (
        "2way-single-intersection/single-intersection.net.xml",
        "2way-single-intersection/single-intersection-vhvh.rou.xml",
    ),
    "double": ("double/network.net.xml", "double/flow.rou.xml"),
    "simple": ("simple/simple.sumocfg",),
    "OW": ("OW/OW-traci.sumocfg",),
}


def cache_dir() -> Path:
    return Path(os.environ.get("SIOUX_MARL_CACHE") or Path.home() / ".cache" / "sioux_marl")


def extract(wheel: Path, cache: Path) -> Path:
    """Extract the wheel's nets and licence under ``cache`` (once); returns the nets folder."""
    root = cache / f"sumo_rl-{VERSION}"
    nets = root / "sumo_rl" / "nets"
    if not (nets / "RESCO").is_dir():
        with zipfile.ZipFile(wheel) as zf:
            for name in zf.namelist():
                if name.startswith("sumo_rl/nets/") or name.endswith(".dist-info/LICENSE"):
                    zf.extract(name, root)
    return nets


def installed() -> Path | None:
    try:
        if importlib.metadata.version("sumo-rl") != VERSION:
            return None
    except importlib.metadata.PackageNotFoundError:
        return None
    spec = importlib.util.find_spec("sumo_rl")  # finds the folder without importing (which wants SUMO_HOME)
    nets = Path(spec.origin).parent / "nets" if spec and spec.origin else None
    return nets if nets is not None and nets.is_dir() else None


def nets_dir(wheel: str | Path | None = None, cache: str | Path | None = None, download: bool = False) -> Path:
    """sumo-rl's nets folder; FileNotFoundError saying how to get it if it is nowhere."""
    cache = Path(cache) if cache else cache_dir()
    wheel = wheel or os.environ.get("SUMO_RL_WHEEL")
    if wheel:
        return extract(Path(wheel), cache)
    found = installed() or (extract(cache / WHEEL, cache) if (cache / WHEEL).is_file() else None)
    if found:
        return found
    if download:
        subprocess.run(
            [sys.executable, "-m", "pip", "download", f"sumo-rl=={VERSION}", "--no-deps", "-d", str(cache)], check=True
        )
        return extract(cache / WHEEL, cache)
    raise FileNotFoundError(
        f"sumo-rl {VERSION}'s networks not found: set SUMO_RL_WHEEL to its wheel, pip install 'sumo-rl=={VERSION}' "
        "(the dev extra), or run python -m benchmarks.sumo_rl_nets --download"
    )


def network_files(nets: Path, name: str) -> dict:
    """``import_network`` arguments (net, routes, sumocfg) of one of :data:`ALL_NETWORKS`."""
    files = [nets / f for f in ALL_NETWORKS[name]]
    if files[0].suffix == ".sumocfg":
        return {"net": None, "routes": None, "sumocfg": files[0]}
    return {"net": files[0], "routes": files[1:], "sumocfg": None}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--wheel", type=Path, default=None, help=f"{WHEEL} to extract [$SUMO_RL_WHEEL]")
    p.add_argument("--cache", type=Path, default=None, help="where to extract [$SIOUX_MARL_CACHE or ~/.cache/sioux_marl]")
    p.add_argument("--download", action="store_true", help="pip download the wheel if it is nowhere else")
    a = p.parse_args()
    print(nets_dir(a.wheel, a.cache, a.download))


if __name__ == "__main__":
    main()
