"""PettingZoo environments over SUMO and their helpers (rendering)."""
