"""Learning agents and the tools they train with (vectorised environments)."""

# Arithmetic of MAA2C training (maa2c.Args.precision); here so the CLI lists it without importing torch.
PRECISIONS = ("float32", "bfloat16")
