"""The findings page and its records are what `python evaluate.py findings` makes of the committed results."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

from evaluation.findings.page import page, summary_lines
from evaluation.findings.records import MET, MISSED, findings

ROOT = Path(__file__).resolve().parents[1]


def test_the_findings_are_current_and_every_target_has_a_computed_verdict():
    records = findings()
    assert json.loads((ROOT / "docs" / "findings.json").read_text()) == [f.as_dict() for f in records]
    assert (ROOT / "docs" / "findings.md").read_text() == page(records), "run python evaluate.py findings"
    for f in records:
        assert (ROOT / f.source).is_file(), f.source
        assert f.verdict in ("", MET, MISSED)
        assert (f.verdict == "") == (f.comparison == ""), f.id
    summary = summary_lines(records)  # per model with committed results: a paragraph and a table of its gaits
    assert sum(line.startswith("**") for line in summary) == 2 and sum("| gait |" in line for line in summary) == 2


def test_a_verdict_follows_its_numbers():
    records = {f.id: f for f in findings()}
    beaten = records["printed_cosine_is_beaten"]
    assert (beaten.verdict == MET) == (beaten.value > 1)
    ratio = records["consistent_learned_over_bangbang"]
    assert (ratio.verdict == MET) == (ratio.value >= 1)


def test_a_value_beside_its_threshold_prints_on_its_own_side():
    """A value printed beside a threshold has the digits to fall on the right side of it."""
    from evaluation.claims import above, below, beside

    for value, bound in [(0.97999, 0.98), (1.1027, 1.1), (0.70001, 0.7), (0.69999, 0.7), (-0.00012, 0.0)]:
        shown = float(beside(value, bound))
        assert (shown > bound) == (value > bound) and (shown < bound) == (value < bound), (value, bound)
    assert beside(0.7184, 0.7) == "0.7184"  # four digits where they suffice
    assert above("x", "s", "r", 0.97999, 0.98).value == "0.97999"
    assert below("x", "s", "r", 1.1027, 1.1).value == "1.103"


# terms the README and the findings use in their prose and tables (the bold ones are found on the pages)
FRONT_PAGE_TERMS = ("MPPI", "PI cosine", "best open-loop pulse", "stroke start", "open-loop Fourier",
                    "speed agent", "efficiency agent", "covers", "tracking error", "compute per step", "omega_n",
                    "L omega_n", "f_n", "design generalist", "normalised score", "best known", "IQM",
                    "worst seed", "COT", "eta", "station keeping", "sprint", "speed tracking")  # fmt: skip


def test_every_term_the_front_pages_use_is_in_the_glossary():
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    findings_page = (root / "docs" / "findings.md").read_text()
    body, glossary = findings_page.split("## Glossary", 1)
    defined = " | ".join(re.findall(r"\*\*(.+?)\*\*", glossary))
    used = set(FRONT_PAGE_TERMS)
    for text in ((root / "README.md").read_text(), body):
        used |= {t for t in re.findall(r"\*\*(.+?)\*\*", text) if not t.endswith(":")}
    missing = sorted(t for t in used if t not in defined)
    assert not missing, f"terms the README or the findings use that the glossary lacks: {missing}"


MODEL_NAMES = ("printed", "consistent")


def _claims_in(node, model: str, found: list) -> None:
    """Every claim record (id, statement, verdict) under ``node``, with the model it belongs to."""
    if isinstance(node, dict):
        model = node["model"] if isinstance(node.get("model"), str) else model
        if {"id", "statement", "verdict"} <= set(node):
            found.append((model, node["id"], node["verdict"]))
        for key, value in node.items():  # a model's section: {"printed": ..., "consistent": ...}
            _claims_in(value, key if key in MODEL_NAMES else model, found)
    elif isinstance(node, list):
        for value in node:
            _claims_in(value, model, found)


def test_no_two_pages_give_one_claim_different_verdicts():
    """Where two records judge the same claim (one id, one model), their verdicts agree: one is generated from
    the other's record, or both from one."""
    import json
    from collections import defaultdict
    from pathlib import Path

    docs = Path(__file__).resolve().parents[1] / "docs"
    verdicts = defaultdict(set)
    for path in docs.rglob("*.json"):
        found: list = []
        default = "consistent" if "consistent" in path.relative_to(docs).parts[:1] else ""
        _claims_in(json.loads(path.read_text()), default, found)
        for model, claim, verdict in found:
            if verdict:
                verdicts[(model, claim)].add(verdict)
    differing = {key: v for key, v in verdicts.items() if len(v) > 1}
    assert not differing, f"claims with two verdicts: {differing}"


def test_a_record_older_than_the_code_it_measures_is_flagged():
    """A warning names each committed record whose commit is older than the last change to the code it
    measures (regenerate it); the check itself is tested on a commit that is certainly older."""
    import json
    import warnings
    from pathlib import Path

    from evaluation.provenance import MEASURED_RECORDS, changed_since, record_commit, stale_records

    root = Path(__file__).resolve().parents[1]
    for record, entry in MEASURED_RECORDS.items():
        assert record_commit(json.loads((root / record).read_text())), f"{record} names no commit"
        assert all((root / path).exists() for path in entry["code"]), f"{record} names code that is not there"
    for record, moved in stale_records(root).items():
        warnings.warn(f"{record}: its code changed since its commit in {moved}: {MEASURED_RECORDS[record]['command']}",
                      stacklevel=1)  # fmt: skip
    first = subprocess.run(["git", "rev-list", "--max-parents=0", "HEAD"], cwd=root, capture_output=True, text=True)
    if first.returncode == 0 and first.stdout.strip():
        assert changed_since(first.stdout.split()[0][:9], ["swimmer_env/tasks.py"])  # the code moved since the root
    assert changed_since("not-a-commit", ["swimmer_env"]) is None
