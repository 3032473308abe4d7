"""A design-space sweep of one gait over a grid of vehicles, run as one batch."""
