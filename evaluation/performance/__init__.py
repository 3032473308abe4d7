"""docs/performance.md: the engine's speed targets with computed verdicts, from the benchmarks' records."""
