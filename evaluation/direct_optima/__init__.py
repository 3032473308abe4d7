"""The committed direct optima (docs/direct_optima.json): the fastest open-loop gait per vehicle, from the optimize records."""
