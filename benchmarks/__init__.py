"""Benchmarks, and the code they share.

Run them from the repository root as modules (``python -m benchmarks.env_step``, ``python -m
benchmarks.train_throughput``), so that they share code through imports: ``benchmarks.env_step``'s
raw libsumo loop, :mod:`benchmarks.clock`, :mod:`benchmarks.stand_in`.
"""
