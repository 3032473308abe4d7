"""Policies under sensor noise, actuator delay and a size sensor only, against the perfect-sensing run."""
