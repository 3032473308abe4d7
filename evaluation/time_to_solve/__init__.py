"""docs/time_to_solve.md: the wall-clock time to solve, from its committed records."""
