"""Analyses behind ``evaluate.py``: the paper reproduction and the policy comparison."""
