"""Regenerates the pages made from committed data alone: design, robustness, time to solve, performance."""
