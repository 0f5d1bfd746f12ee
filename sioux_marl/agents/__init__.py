"""Learning agents and the tools they train with (vectorised environments)."""
