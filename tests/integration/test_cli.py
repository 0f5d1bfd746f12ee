import json
import subprocess
import sys


def test_simulate_prints_metrics_for_paper_example():
    out = subprocess.run(
        [sys.executable, "-m", "sioux_marl.cli", "simulate", "--scenario", "paper_example", "--json", "--no-progress"],
        check=True,
        capture_output=True,
        text=True,
    )
    m = json.loads(out.stdout)
    assert m["sim_time_s"] == 3600
    assert 0 < m["arrived"] <= m["departed"]
    assert m["average_delay_s"] > 0 and 0 < m["average_speed_m_s"] <= 20
    assert m["average_queue_veh"] >= 0


def test_simulate_text_output_and_bad_scenario():
    out = subprocess.run(
        [sys.executable, "-m", "sioux_marl.cli", "simulate", "--scenario", "nowhere"], capture_output=True, text=True
    )
    assert out.returncode == 2 and "unknown scenario 'nowhere'" in out.stderr
