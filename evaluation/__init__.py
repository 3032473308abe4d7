"""The analyses behind ``evaluate.py``, one module or subpackage each, every one of the same shape: compute
(swimmers through the one batched runner, measured by the one metrics function), then records (claims with
computed verdicts, ``evaluation.pages``), then the page (``evaluation.pages`` for tables, ``evaluation.plots``
for figures). Subpackages split those steps into ``compute``, ``records``, ``page`` and ``command`` modules."""
