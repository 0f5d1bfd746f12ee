"""The import report (:mod:`.importer`): what was imported and what was skipped, and why; written as
``import_report.json`` into the scenario folder and printed by ``sioux-marl scenario import``."""

from __future__ import annotations

from pathlib import Path


def build_report(scenario, out: Path, cfg, files, window, signals) -> dict:
    """The sources, window, signals and agents of an import (:func:`demand_report` adds the rest)."""
    (net_file, route_paths), (w, how), (plans, uncontrolled, transition_s) = files, window, signals
    return {
        "scenario": scenario.name,
        "folder": str(out),
        "sources": {
            "network": str(net_file),
            "routes": [str(p) for p in route_paths],
            "sumocfg": None if cfg is None else str(cfg.file),
            "additional_files_not_read": [] if cfg is None else [str(p) for p in cfg.additional],
        },
        "window": {"begin_s": w.begin_s, "end_s": w.end_s, "horizon_s": w.horizon_s, "period_s": w.period_s, "how": how},
        "signals": {
            "controlled": [p.junction for p in plans],
            "phases": {p.junction: len(p.phases) for p in plans},
            "transition_s": transition_s,
            "uncontrolled": uncontrolled,
            "notes": {p.junction: list(p.notes) for p in plans if p.notes},
        },
        "agents": {"signal": len(scenario.signal_ids), "route": len(scenario.route_ids)},
        "vehicle_types": sorted(scenario.vehicle_types),
    }


def demand_report(demand, sets, rf, k: int) -> dict:
    """The ODs and routes imported, and the demand skipped by reason."""
    from_file = sum(min(len(demand[key].file_routes), len(sets[key])) for key in sets)
    n_routes = sum(len(r) for r in sets.values())
    return {
        "demand": {
            "vehicles_imported": round(sum(demand[key].vehicles for key in sets), 3),
            "ods": len(sets),
            "skipped": rf.skipped.as_dict(),
            "notes": rf.notes,
        },
        "routes": {
            "k": k,
            "routed_ods": sum(len(r) > 1 for r in sets.values()),
            "routes": n_routes,
            "from_file": from_file,
            "fastest_paths": n_routes - from_file,
            # vehicles the file sent along a route other than their OD's first: the env starts them on the first
            "vehicles_moved_to_first_route": round(
                sum(n for key in sets for r, n in demand[key].file_routes.items() if r != sets[key][0]), 3
            ),
        },
    }


def report_text(report: dict) -> str:
    """The report as a few lines for the terminal."""
    w, s, d, r, a = (report[k] for k in ("window", "signals", "demand", "routes", "agents"))
    skipped = d["skipped"].items()
    lines = [
        f"imported {report['scenario']!r} into {report['folder']}",
        f"  window   source seconds [{w['begin_s']:g}, {w['end_s']:g}) from episode second 0; horizon {w['horizon_s']} s, "
        f"periods of {w['period_s']} s ({w['how']})",
        f"  signals  {len(s['controlled'])} controlled, transition {s['transition_s']:g} s; "
        f"{len(s['uncontrolled'])} uncontrolled",
        *(f"           {j}: {why}" for j, why in s["uncontrolled"].items()),
        f"  demand   {d['vehicles_imported']:g} vehicles in {d['ods']} ODs; types {', '.join(report['vehicle_types'])}",
        *(f"  skipped  {e['vehicles']:g} vehicles ({e['elements']} elements, e.g. {e['example']}): {why}" for why, e in skipped),
        f"  routes   {r['routes']} ({r['from_file']} from the file, {r['fastest_paths']} fastest paths); "
        f"{r['routed_ods']} ODs with alternatives (k={r['k']})",
        f"  agents   {a['signal']} signal agents, {a['route']} route agents",
    ]
    return "\n".join(lines)
