"""``evaluate.py readme``: the generated sections of the README and docs/env.md, each between
``<!-- generated: NAME -->`` and
``<!-- end: NAME -->``, made from the registries (the env ids from the physics models, the vehicle
parameters from their table, the ``info`` keys from the table of step quantities, the performance targets
from the committed benchmark records). A test fails when the README's copy is stale."""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from pathlib import Path

from agents.gaits import GAITS
from evaluation.claims import TARGET_WORDS
from evaluation.findings.page import summary_lines
from evaluation.findings.records import Finding
from evaluation.performance.records import cold_start_claims, performance_claims
from swimmer_env import env_ids, env_reference
from swimmer_env.env import SizeChangingSwimmerEnv
from swimmer_env.models import models
from swimmer_env.parameter_table import markdown_rows
from swimmer_env.quantities import info_keys_markdown
from swimmer_env.tasks import DEFAULT_TASK, TASKS

README = Path(__file__).resolve().parents[2] / "README.md"
# the files with generated sections: the README (the front door) and the environment reference
GENERATED_FILES = (README, README.parent / "docs" / "env.md")


def env_ids_table() -> str:
    rows = ["| id | model | what it is | energy-cost weight | episode |", "|---|---|---|---|---|"]
    for m in models():
        if m.env_id is not None:
            episode = f"{m.max_episode_steps} steps ({m.episode_periods} periods)"
            weight = f"{m.energy_cost_weight:g}"
            rows.append(f"| `{m.env_id}` | `{m.name}` | {m.description} | {weight} | {episode} |")
    tasks = [i for i, (_, task) in env_ids().items() if task != DEFAULT_TASK]
    rows.append(
        "| " + ", ".join(f"`{i}`" for i in tasks) + " | the same | a task of the task registry on each model's id "
        "(`task=` set, its own episode) | the same | the task's horizon, else the model's |"
    )
    return "\n".join(rows)


def gaits_table() -> str:
    rows = ["| gait | label | class | parameters | what it is |", "|---|---|---|---|---|"]
    for g in GAITS.values():
        parameters = ", ".join(f"`{p}`" for p in g.parameters) or "-"
        rows.append(f"| `{g.name}` | {g.label} | `{g.cls.__name__}` | {parameters} | {g.description} |")
    return "\n".join(rows)


def tasks_table() -> str:
    """Each task of the registry (swimmer_env.tasks) in Gymnasium's terms."""
    rows = ["| task | what it is | extra observation | reward | episode end | `reward=` |", "|---|---|---|---|---|---|"]
    for t in TASKS.values():
        rewards = ", ".join(f"`{r}`" for r in t.rewards)
        rows.append(
            f"| `{t.name}` | {t.description} | {t.observation_doc} | {t.reward_doc} | {t.episode_end_doc} | {rewards} |"
        )
    return "\n".join(rows)


def performance_summary() -> str:
    """The performance targets' verdicts from docs/regression.json, docs/scaling.json and docs/cold_start.json."""
    docs = README.parent / "docs"
    regression = json.loads((docs / "regression.json").read_text())
    scaling = json.loads((docs / "scaling.json").read_text())
    cold = json.loads((docs / "cold_start.json").read_text())
    rows = [
        "| target (each ratio measured in one process, against what the target names) | judged by | measured | verdict |",
        "|---|---|---|---|",
    ]
    printed_cold = [c for c in cold_start_claims(cold) if c.id.endswith("_printed")]  # both: docs/performance.md
    for c in performance_claims(regression, scaling) + printed_cold:
        rows.append(
            f"| {c.statement}: {c.reference} | {c.comparison} | {c.value} | {TARGET_WORDS.get(c.verdict, c.verdict)} |"
        )
    return "\n".join(rows)


def time_to_solve_section() -> str:
    """The time-to-solve figures from their record (docs/time_to_solve/time_to_solve.json) with its commit."""
    record = json.loads((README.parent / "docs" / "time_to_solve" / "time_to_solve.json").read_text())
    medians = {c["config"]: c["median_s"] for c in record["configs"]}
    reference = next(iter(medians))
    others = "; ".join(
        f"`{name}` {median:.1f} s ({medians[reference] / median:.1f} x)"
        for name, median in medians.items()
        if name != reference
    )
    return (
        f"Time to solve (`python benchmarks/time_to_solve.py`, [docs/time_to_solve.md](docs/time_to_solve.md)): the "
        f"whole-process time of `train.py --stop-at {record['stop_at']:g}`, median of seeds "
        f"{', '.join(str(s) for s in record['configs'][0]['seeds'])}, against `{reference}` "
        f"({medians[reference]:.1f} s) in the same run: {others}. A process that only imports torch takes "
        f"{record['torch_import_s']:.2f} s. Measured at {record.get('commit', 'an unrecorded commit')}."
    )


def render_speed_section() -> str:
    """The renderer's speed-up from its record (docs/performance_log/render_speed.json) with its commit."""
    record = json.loads((README.parent / "docs" / "performance_log" / "render_speed.json").read_text())
    return (
        f"`{record['command']}` times the Pillow renderer against the matplotlib renderer it replaced on the same "
        f"{record['frames']} states: {record['pillow_fps']:.0f} against {record['matplotlib_fps']:.0f} frames per "
        f"second, {record['ratio']:.1f} x. Measured at {record['commit']}."
    )


def findings_section() -> str:
    """The README's answer in words, from docs/findings.json (the committed records)."""
    records = [Finding(**r) for r in json.loads((README.parent / "docs" / "findings.json").read_text())]
    return "\n".join(
        [
            *summary_lines(records),
            "",
            "Every number with its source and verdict: [docs/findings.md](docs/findings.md); the terms: "
            "[its glossary](docs/findings.md#glossary).",
        ]
    )


def client_pins() -> dict[str, str]:
    """The ``clients`` extra of pyproject.toml, distribution -> pinned version (the client matrix's libraries)."""
    text = (README.parent / "pyproject.toml").read_text()
    block = re.search(r"^clients = \[(.*?)^\]", text, re.S | re.M)
    if block is None:
        raise KeyError("pyproject.toml has no clients extra")
    return dict(re.findall(r'"([A-Za-z0-9_.-]+)==([^"]+)"', block.group(1)))


def clients_table() -> str:
    rows = ["| library | version |", "|---|---|"]
    rows += [f"| {name} | {version} |" for name, version in client_pins().items()]
    return "\n".join(rows)


SECTIONS: dict[str, Callable[[], str]] = {
    "env-ids": env_ids_table,
    "parameters": lambda: "\n".join(markdown_rows()),
    "info-keys": info_keys_markdown,
    "gaits": gaits_table,
    "tasks": tasks_table,
    "performance": performance_summary,
    "findings": findings_section,
    "time-to-solve": time_to_solve_section,
    "render-speed": render_speed_section,
    "clients": clients_table,
    "arguments": lambda: env_reference.arguments_markdown(SizeChangingSwimmerEnv),
    "attributes": env_reference.attributes_markdown,
    "reset-options": env_reference.reset_options_markdown,
    "termination-reasons": env_reference.termination_reasons_markdown,
}


def _pattern(name: str) -> re.Pattern:
    return re.compile(rf"(<!-- generated: {name} -->\n)(?:.*?\n)?(<!-- end: {name} -->)", re.S)


def regenerated(text: str) -> str:
    """``text`` with every generated section it has made anew."""
    for name, make in SECTIONS.items():
        pattern = _pattern(name)
        if pattern.search(text):
            body = make()
            text = pattern.sub(lambda m, body=body: m.group(1) + body + "\n" + m.group(2), text)
    return text


def sections_in(text: str) -> set[str]:
    return {name for name in SECTIONS if _pattern(name).search(text)}


def write_readme(paths: tuple[Path, ...] = GENERATED_FILES) -> bool:
    """Rewrite the generated sections of the README and docs/env.md in place; True when anything changed.
    KeyError when a section is in neither file."""
    texts = {path: path.read_text() for path in paths}
    missing = set(SECTIONS) - set().union(*(sections_in(t) for t in texts.values()))
    if missing:
        raise KeyError(f"no file has the generated section(s) {sorted(missing)}")
    changed = False
    for path, text in texts.items():
        new = regenerated(text)
        path.write_text(new)
        changed |= new != text
    return changed
