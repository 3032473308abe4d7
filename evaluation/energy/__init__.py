"""``evaluate.py energy``: the energy audit of every model, where the printed model's surplus comes from (compute), and docs/energy.md (page)."""
