"""``evaluate.py sections``: the generated sections of the README, docs/env.md and CONTRIBUTING.md, each between
``<!-- generated: NAME -->`` and
``<!-- end: NAME -->``, made from the registries (the env ids from the physics models, the vehicle
parameters from their table, the ``info`` keys from the table of step quantities, the performance targets
from the committed benchmark records). A test fails when the README's copy is stale."""

from __future__ import annotations

import json
import os
import re
from collections.abc import Callable
from pathlib import Path

import gymnasium as gym
import yaml

from agents.distill import config_keys_markdown
from agents.gaits import GAITS
from agents.zoo import write_zoo_file
from evaluation.claims import TARGET_WORDS
from evaluation.findings.page import summary_lines
from evaluation.findings.records import Finding
from evaluation.performance.records import cold_start_claims, first_step_seconds, performance_claims
from evaluation.provenance import record_commit
from evaluation.registry import ANALYSES
from swimmer_env import ENV_ID, env_ids, env_reference, env_spec_kwargs
from swimmer_env.env import SizeChangingSwimmerEnv
from swimmer_env.models import models
from swimmer_env.parameter_table import markdown_rows
from swimmer_env.quantities import info_keys_markdown
from swimmer_env.tasks import DEFAULT_TASK, TASKS

README = Path(__file__).resolve().parents[2] / "README.md"
# the files with generated sections: the README (the front door), the environment reference, the training
# page (the DAgger config's keys) and the contributors' page (the records the README's figures come from, with their commits)
GENERATED_FILES = (README, README.parent / "docs" / "env.md", README.parent / "CONTRIBUTING.md",
                   README.parent / "docs" / "training.md")  # fmt: skip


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
    return "\n".join([*rows, "", model_keyword_on_v0()])


# the EnvSpec fields that define what an id makes (its id and its name aside)
SPEC_FIELDS = ("entry_point", "vector_entry_point", "kwargs", "max_episode_steps", "order_enforce", "reward_threshold")


def spec_differences(model_name: str) -> dict[str, tuple[object, object]]:
    """The spec fields where ``gym.make(v0, model=model_name)`` and the model's own id differ: (v0's, the id's)."""
    model = {m.name: m for m in models()}[model_name]
    on_v0, own = gym.spec(ENV_ID), gym.spec(model.env_id)
    values = {"kwargs": ({**on_v0.kwargs, **env_spec_kwargs(model)}, own.kwargs)}
    values |= {f: (getattr(on_v0, f), getattr(own, f)) for f in SPEC_FIELDS if f != "kwargs"}
    return {f: pair for f, pair in values.items() if pair[0] != pair[1]}


def runs_with_model_keyword(model_name: str) -> list[str]:
    """The committed agents (trained/<name>) whose config makes this model on another model's id."""
    own = {m.name: m for m in models()}[model_name].env_id
    names = []
    for config in sorted((README.parent / "trained").glob("*/seed0/config.yaml")):
        env = yaml.safe_load(config.read_text()).get("env", {})
        if env.get("kwargs", {}).get("model") == model_name and env.get("id") != own:
            names.append(config.parent.parent.name)
    return names


def model_keyword_on_v0() -> str:
    """What ``model=NAME`` on v0 is, for each model with its own id: the fields where it differs from that id."""
    sentences = []
    for m in models():
        if m.env_id in (None, ENV_ID):
            continue
        differences = spec_differences(m.name)
        what = ", ".join(f"`{f}` ({a} against {b})" for f, (a, b) in differences.items()) or "nothing"
        runs = runs_with_model_keyword(m.name)
        prefix = os.path.commonprefix(runs)  # noqa: RUF071 (the names' shared prefix, not a path)
        trained = (
            f" The {len(runs)} committed agents `trained/{prefix}*` were trained so (their config.yaml's `env`)."
            if runs
            else ""
        )
        sentences.append(
            f'`gym.make("{ENV_ID}", model="{m.name}")` makes `{m.env_id}`\'s env, step for step '
            f"(`tests/test_env.py`); only its spec's {what} differs.{trained}"
        )
    return " ".join(sentences)


def commands_table() -> str:
    """``python evaluate.py NAME``: what each analysis of the registry answers, and where its results are."""
    rows = ["| command (`--help`: its arguments) | what it answers | where |", "|---|---|---|"]
    for a in ANALYSES:
        where = f"[{a.page}]({a.page})" if a.page else "-"
        rows.append(f"| `python evaluate.py {a.name}` | {a.answers} | {where} |")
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


def _record(path: str) -> dict:
    """A committed record, by its path under docs/."""
    return json.loads((README.parent / "docs" / path).read_text())


def performance_summary() -> str:
    """The performance targets' verdicts from docs/regression.json, docs/scaling.json and docs/cold_start.json."""
    regression, scaling, cold = _record("regression.json"), _record("scaling.json"), _record("cold_start.json")
    rows = [
        "| target (each ratio measured in one process, against what the target names) | judged by | measured | verdict |",
        "|---|---|---|---|",
    ]
    printed_cold = [c for c in cold_start_claims(cold) if c.id.endswith("_printed")]  # both: docs/performance.md
    for c in performance_claims(regression, scaling) + printed_cold:
        rows.append(
            f"| {c.statement}: {c.reference} | {c.comparison} | {c.value} | {TARGET_WORDS.get(c.verdict, c.verdict)} |"
        )
    return "\n".join(
        [
            *rows,
            "",
            "The records behind each row, with the commit each was measured at: "
            "[CONTRIBUTING.md](CONTRIBUTING.md#measured-records).",
        ]
    )


def time_to_solve_section() -> str:
    """The time-to-solve figures from their record (docs/time_to_solve/time_to_solve.json) with its commit."""
    record = _record("time_to_solve/time_to_solve.json")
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
        f"{record['torch_import_s']:.2f} s."
    )


def render_speed_section() -> str:
    """The renderer's speed-up from its record (docs/performance_log/render_speed.json) with its commit."""
    record = _record("performance_log/render_speed.json")
    return (
        f"`{record['command']}` times the Pillow renderer against the matplotlib renderer it replaced on the same "
        f"{record['frames']} states: {record['pillow_fps']:.0f} against {record['matplotlib_fps']:.0f} frames per "
        f"second, {record['ratio']:.1f} x. Measured at {record_commit(record)}."
    )


def first_step_section() -> str:
    """The quickstart's first step, cold and warm, from docs/cold_start.json with its commit."""
    cold = _record("cold_start.json")
    first = {cache: first_step_seconds(cold, "printed/single", cache) for cache in ("cold", "warm")}
    return (
        f"The first `step` of a fresh install compiles the physics kernel, announced on stderr: {first['cold']:.1f} s "
        f"from the import to the first step with an empty compile cache, {first['warm']:.2f} s once numba's cache "
        "holds it (`SizeChangingSwimmer-v0`; "
        "[docs/performance.md](docs/performance.md#the-first-step-cold-and-warm-compile-cache))."
    )


def timings_section() -> str:
    """The main job's and the suites' durations from their records (docs/performance_log/main_job.json,
    suite_duration.json), each with its commit and the machine's core count."""
    job, suite = _record("performance_log/main_job.json"), _record("performance_log/suite_duration.json")
    full = suite.get("full_cold")
    counts = {k: re.sub(r"(, \d+ warnings?)? in [\d.]+s( \(\d+:\d+:\d+\))?$", "", v["summary"]) for k, v in suite.items()
              if isinstance(v, dict)}  # fmt: skip
    full_words = (
        f"The test suite (the README's command) takes {full['seconds']:.0f} s with an empty compile cache, as on a "
        f"fresh clone ({counts['full_cold']}); "
        if full
        else "The full suite was not timed in the record; "
    )
    return (
        f"On the project's {job['cpus']}-core machine the main job takes {job['warm_median_s']:.0f} s after the "
        f"set-up with numba's compile cache warm, and {job['cold_median_s']:.0f} s on its first run, which "
        f"compiles the kernels (`python benchmarks/main_job.py`). {full_words}the edit-test "
        f"loop {suite['fast_warm']['seconds']:.0f} s warm and {suite['fast_cold']['seconds']:.0f} s when it "
        f"compiles ({counts['fast_warm']}; `python benchmarks/suite_duration.py`)."
    )


# the records the README's generated sentences read, each measured at a commit (CONTRIBUTING.md lists them)
README_RECORDS = (
    "regression.json",
    "scaling.json",
    "cold_start.json",
    "time_to_solve/time_to_solve.json",
    "performance_log/main_job.json",
    "performance_log/suite_duration.json",
    "performance_log/render_speed.json",
)


def records_section() -> str:
    """Each record the README's timings and performance rows come from, with its command and commit."""
    rows = ["| record | command | measured at |", "|---|---|---|"]
    for path in README_RECORDS:
        record = _record(path)
        command = record.get("command") or f"python benchmarks/{Path(path).stem}.py"  # each record's benchmark
        rows.append(f"| `docs/{path}` | `{command}` | {record_commit(record) or 'an unrecorded commit'} |")
    return "\n".join([*rows, "", render_speed_section()])


def findings_section() -> str:
    """The README's answer in words, from docs/findings.json (the committed records)."""
    records = [Finding(**r) for r in _record("findings.json")]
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
    "records": records_section,
    "commands": commands_table,
    "timings": timings_section,
    "first-step": first_step_section,
    "clients": clients_table,
    "dagger-keys": config_keys_markdown,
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
    """Rewrite the generated sections of ``paths`` in place; True when anything changed. KeyError when a
    section is in none of them."""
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


def regenerate() -> None:
    """Every generated section and configs/zoo/ppo.yml (``evaluate.py pages`` runs it after the findings)."""
    write_readme()
    write_zoo_file()
