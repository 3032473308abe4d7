"""``evaluate.py pareto``: the gait families (compute), their non-dominated fronts and summary (records), the figure and table (page), the command."""
