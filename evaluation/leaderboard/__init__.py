"""The leaderboard: one score report per (policy, task id), its page and its performance profile."""
