"""Scoring one policy on one task id with the benchmark's public score function, from the command line."""
