"""Results as data: a claim is a record of the reference's statement, the comparison that judges it, the
project's value, and a verdict the code computes. No verdict or number is typed into prose: the
``comparison`` text is made from the comparison's own parameters and ``value`` from the measurement.

Verdicts: ``reproduced``, ``not reproduced``, ``by construction`` (a calibration target, checked).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass

REPRODUCED, NOT_REPRODUCED, BY_CONSTRUCTION = "reproduced", "not reproduced", "by construction"
CALIBRATION_BROKEN = "calibration broken"


@dataclass(frozen=True)
class Claim:
    id: str
    statement: str  # the reference's claim, in words
    reference: str  # its value as stated ("> 10 L/s", "~17")
    comparison: str  # how the project's value is judged (made from the comparison's parameters)
    value: str  # the project's value, formatted from the measurement
    verdict: str  # computed
    note: str = ""  # what explains a difference (no numbers that the code did not produce)

    def as_dict(self) -> dict[str, str]:
        return asdict(self)


def cell(value: float) -> str:
    """A table cell of the generated pages: 4 significant digits, "-" for a missing or non-finite value."""
    return f"{value:.4g}" if isinstance(value, (int, float)) and math.isfinite(value) else "-"


def _fmt(value: float, unit: str = "") -> str:
    return f"{value:.4g}{(' ' + unit) if unit else ''}"


def beside(value: float, bound: float, digits: int = 4) -> str:
    """``value`` with at least ``digits`` significant digits and as many more as it takes to fall, as printed,
    on its own side of ``bound`` (0.97999 beside 0.98 prints as 0.97999, not 0.98)."""
    if not math.isfinite(value):
        return f"{value}"
    side = (value > bound) - (value < bound)
    for d in range(digits, 18):
        text = f"{value:.{d}g}"
        shown = float(text)
        if ((shown > bound) - (shown < bound) == side and text != f"{bound:g}") or shown == value:
            return text
    return repr(value)


def _fmt_beside(value: float, bound: float, unit: str = "") -> str:
    return f"{beside(value, bound)}{(' ' + unit) if unit else ''}"


def approximately(
    id: str, statement: str, reference: str, value: float, target: float, rel_tol: float, unit: str = "", note: str = ""
) -> Claim:
    """'~target': reproduced when within ``rel_tol`` of the target."""
    ok = math.isfinite(value) and abs(value - target) <= rel_tol * abs(target)
    comparison = f"within {100 * rel_tol:.0f} % of {target:g}{(' ' + unit) if unit else ''}"
    return Claim(id, statement, reference, comparison, _fmt(value, unit), REPRODUCED if ok else NOT_REPRODUCED, note)


def above(id: str, statement: str, reference: str, value: float, bound: float, unit: str = "", note: str = "") -> Claim:
    ok = math.isfinite(value) and value > bound
    comparison = f"> {bound:g}{(' ' + unit) if unit else ''}"
    value_text = _fmt_beside(value, bound, unit)
    return Claim(id, statement, reference, comparison, value_text, REPRODUCED if ok else NOT_REPRODUCED, note)


def calibrated(
    id: str, statement: str, reference: str, value: float, target: float, abs_tol: float, unit: str, note: str
) -> Claim:
    """A value the project sets by calibration: 'by construction' when the calibration holds."""
    ok = abs(value - target) <= abs_tol
    comparison = f"calibration target {target:g} {unit} (checked to {abs_tol:g})"
    return Claim(
        id, statement, reference, comparison, _fmt(value, unit), BY_CONSTRUCTION if ok else CALIBRATION_BROKEN, note
    )


def spans(
    id: str,
    statement: str,
    reference: str,
    labels: Sequence[float],
    values: Sequence[float],
    target: float,
    unit: str,
    note: str = "",
) -> Claim:
    """'falls to ~target': reproduced when the values pass through the target."""
    finite = [v for v in values if math.isfinite(v)]
    ok = bool(finite) and min(finite) <= target <= max(finite)
    comparison = f"the values span {target:g} {unit}"
    value = ", ".join(f"{v:.3g} ({x:g})" for x, v in zip(labels, values, strict=True)) + f" {unit}"
    return Claim(id, statement, reference, comparison, value, REPRODUCED if ok else NOT_REPRODUCED, note)


def largest_at(
    id: str,
    statement: str,
    reference: str,
    labels: Sequence[float],
    values: Sequence[float],
    at: float,
    tol: float,
    label_name: str,
    note: str = "",
) -> Claim:
    """'largest at x = at': reproduced when the largest value is within ``tol`` of ``at``."""
    pairs = [(v, x) for x, v in zip(labels, values, strict=True) if math.isfinite(v)]
    best_value, best_label = max(pairs) if pairs else (math.nan, math.nan)
    ok = math.isfinite(best_label) and abs(best_label - at) <= tol
    comparison = f"largest within {tol:g} of {label_name} = {at:g}"
    value = f"largest at {label_name} = {best_label:g} ({best_value:.4g})"
    return Claim(id, statement, reference, comparison, value, REPRODUCED if ok else NOT_REPRODUCED, note)


def drops_on_both_sides(
    id: str,
    statement: str,
    reference: str,
    labels: Sequence[float],
    values: Sequence[float],
    at: float,
    label_name: str,
    note: str = "",
) -> Claim:
    """'drops off the point at': reproduced when the values at both ends of the range are below the
    value at ``at``."""
    by_label = dict(zip(labels, values, strict=True))
    low, high, centre = by_label[min(labels)], by_label[max(labels)], by_label[at]
    ok = all(math.isfinite(v) for v in (low, high, centre)) and low < centre and high < centre
    comparison = f"below the value at {label_name} = {at:g} at both ends ({min(labels):g}, {max(labels):g})"
    value = f"{low:.4g} / {centre:.4g} / {high:.4g} at {label_name} = {min(labels):g} / {at:g} / {max(labels):g}"
    return Claim(id, statement, reference, comparison, value, REPRODUCED if ok else NOT_REPRODUCED, note)


def markdown_table(claims: Sequence[Claim]) -> str:
    lines = ["| claim | paper | judged by | project | verdict | note |", "|---|---|---|---|---|---|"]
    for c in claims:
        lines.append(f"| {c.statement} | {c.reference} | {c.comparison} | {c.value} | {c.verdict} | {c.note} |")
    return "\n".join(lines)


def below(id: str, statement: str, reference: str, value: float, bound: float, unit: str = "", note: str = "") -> Claim:
    ok = math.isfinite(value) and value < bound
    comparison = f"< {bound:g}{(' ' + unit) if unit else ''}"
    value_text = _fmt_beside(value, bound, unit)
    return Claim(id, statement, reference, comparison, value_text, REPRODUCED if ok else NOT_REPRODUCED, note)


TARGET_WORDS = {REPRODUCED: "met", NOT_REPRODUCED: "missed"}


def targets_table(claims: list[Claim]) -> str:
    """Claims that are targets of this project (not the paper's): target, measured value, met or missed."""
    lines = ["| target | judged by | measured | verdict | note |", "|---|---|---|---|---|"]
    for c in claims:
        lines.append(
            f"| {c.statement} | {c.comparison} | {c.value} | {TARGET_WORDS.get(c.verdict, c.verdict)} | {c.note} |"
        )
    return "\n".join(lines)
