"""Regenerates every page made from committed data alone: design, robustness, time to solve, performance, the
findings and the generated sections, in the registry's order."""
