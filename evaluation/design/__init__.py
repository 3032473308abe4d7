"""docs/design.md: the design generalist and the co-design, from their committed records."""
