"""Runs and baselines swimming the same episode in stacked lanes, as a GIF or MP4."""
