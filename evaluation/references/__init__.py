"""The benchmark's references: per task id and evaluation episode, the trivial reference and the best known."""
