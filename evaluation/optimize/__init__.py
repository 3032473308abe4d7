"""``evaluate.py optimize``: the direct (open-loop) optimizer of the excitation over the gait registry's direct families (compute) and the command that writes optimize.json (command)."""
