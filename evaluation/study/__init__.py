"""The report of an Optuna study (train.py sweep or seeds): its trials, the best, the parameters' importance."""
