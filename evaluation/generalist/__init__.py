"""``evaluate.py generalist``: trained runs on a grid of vehicles (compute), each design's direct optimum (direct_optimum), the targets as claims with the tables and heatmaps (page), the command."""
