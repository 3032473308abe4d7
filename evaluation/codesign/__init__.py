"""``evaluate.py codesign``: the vehicle and its gait chosen together by Optuna CMA-ES (compute), the command and its report (command)."""
