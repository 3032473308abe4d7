"""``evaluate.py compare``: trained runs against the baselines on each run's own vehicle (compute), the table and figures (page)."""
