"""``evaluate.py consistent``: the consistent model's targets as claims from the committed compare, optimize and pareto results (records), and docs/consistent.md (page)."""
