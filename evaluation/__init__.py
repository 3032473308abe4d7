"""The analyses behind ``evaluate.py``, every one a package of the same shape, listed once in
``evaluation.registry``: ``command`` (``add_arguments(parser)`` and ``run(args) -> int``, what the CLI calls),
then the steps it has of ``compute`` (swimmers through the one batched runner, measured by the one metrics
function), ``records`` (claims with computed verdicts, ``evaluation.claims``) and ``page`` (the document it
writes; ``regenerate(docs)`` where the page rebuilds from committed data, which ``evaluate.py pages`` runs).
Beside them only shared modules: ``claims``, ``plots``, ``arguments`` and ``registry``."""
