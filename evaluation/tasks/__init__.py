"""docs/tasks.md: the benchmark's protocol, how to report a score, every committed policy's reports and targets."""
