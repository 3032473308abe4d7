"""docs/tasks.md and docs/tasks.json: the benchmark's protocol, how to report a score, and per task id every
committed policy's score report (``swimmer_env.benchmark.score``, read from the leaderboard's entries), with the
targets as claims whose verdicts are computed from the reports and the references."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from agents.checkpoints import checkpoint_at
from agents.config import EXPERIMENT_DEFAULTS, EnvConfig, load_config, parse_schedule
from agents.runs import training_compute
from evaluation.claims import Claim, above, below, cell, targets_table
from evaluation.references.command import benchmark_ids
from swimmer_env.benchmark import EVALUATION_SEEDS, TUNING_SEEDS, Report, reference
from swimmer_env.benchmark.protocol import STUDY_SEED_BASE, benchmark_id
from swimmer_env.benchmark.references import load_references, references_file
from swimmer_env.core import STROKE_START
from swimmer_env.models import get_model
from swimmer_env.tasks import TASKS, TaskTarget, get_task

LEARNED = ("ppo", "sac", "dagger")  # the learned families' report names (their runs: the committed seeds)


def plot_file(task: str) -> str:
    return f"tasks_{task}.png"


def _worst(report: Report) -> float:
    """The raw mean of a report's worst run (``Report.worst_run``)."""
    return report.run_means()[report.worst_run()]


def worst_normalized(report: Report) -> float:
    """The normalised mean of a report's worst run (the one the targets judge)."""
    return float(np.mean(report.normalized_scores[report.worst_run()]))


def _tag(env_id: str, start: str) -> str:
    bench = benchmark_id(env_id)
    return f"{bench.model}_{bench.task}" + ("" if start == bench.start else f"_{start}")


def _who(env_id: str, start: str) -> str:
    bench = benchmark_id(env_id)
    return f"{bench.model}, {bench.task_class.label}" + ("" if start == bench.start else f", from {start}")


def claims(env_id: str, start: str, reports: list[Report]) -> list[tuple[Claim, float]]:
    """The targets of one (task id, start): no committed policy above the best known, and per learned family
    (its worst run) MPPI's normalised score and the task's own targets."""
    above_best = sum(r.beats_best_known for r in reports)
    found = [(below(f"{_tag(env_id, start)}_best_known", f"{_who(env_id, start)}: (run, episode) pairs above the "
                    "best known", "0 (the best known is the best of them all)", above_best, 1.0), float(above_best))]  # fmt: skip
    named = {r.policy: r for r in reports}
    families = [named[n] for n in LEARNED if n in named]
    for family in families:
        found += _family_claims(env_id, start, family, named)
        if start == benchmark_id(env_id).start:  # compute per step does not depend on the start
            found += _compute_claim(env_id, family.policy)
    if families and "mppi" in named:
        best = max(families, key=worst_normalized)
        margin = worst_normalized(best) - worst_normalized(named["mppi"])
        found.append((above(f"{_tag(env_id, start)}_best_vs_mppi", f"{_who(env_id, start)}: the best learned family's "
                            "normalised score - MPPI's", ">= 0", margin, -1e-12, note=f"the best: {best.policy.upper()}"),
                      margin))  # fmt: skip
    return found


# benchmarks/control_compute.py's record: each family's compute per control step, for one vehicle, on every task id
COMPUTE_RECORD = Path(__file__).resolve().parents[2] / "docs" / "performance_log" / "control_compute.json"
COMPUTE_SHARE = 1 / 20  # the target: a learned family at most 1/20 of MPPI's compute per control step
MPPI_MARGIN = 0.05  # the target: each learned family's normalised score within this of MPPI's (the best at or above)
MOONSHOT_MARGIN, MOONSHOT_BEST = 0.02, 0.95  # the moonshot: every family within 0.02 of MPPI, the best at 0.95 or more


def compute_rows() -> dict[str, dict[str, Any]]:
    """The record's rows by env id ({} without the record)."""
    if not COMPUTE_RECORD.exists():
        return {}
    return {row["env_id"]: row for row in json.loads(COMPUTE_RECORD.read_text())["rows"]}


def _compute_claim(env_id: str, family: str) -> list[tuple[Claim, float]]:
    row = compute_rows().get(env_id)
    if row is None or family not in row["families"]:
        return []
    share = row["families"][family]["numpy_actor_s"] / row["mppi_s"]
    who = f"{_who(env_id, benchmark_id(env_id).start)}, {family.upper()}"
    claim = below(f"{_tag(env_id, benchmark_id(env_id).start)}_{family}_compute",
                  f"{who}: learned compute per control step / MPPI's (the NumPy actor, one vehicle)",
                  f"<= {COMPUTE_SHARE:g}", share, COMPUTE_SHARE)  # fmt: skip
    return [(claim, share)]


FAMILIES = ("mppi", *LEARNED)  # the families the winners' table ranks: the planner and each learned one


def _compute_share(env_id: str, family: str) -> str:
    """A family's compute per control step as a share of MPPI's (the record's NumPy actor), as a cell."""
    if family == "mppi":
        return "1"
    row = compute_rows().get(env_id)
    if row is None or family not in row["families"]:
        return "-"
    return f"{row['families'][family]['numpy_actor_s'] / row['mppi_s']:.2g}"


def winner_lines(reports: list[Report]) -> list[str]:
    """Per (task id, start): the families ranked by their worst run's normalised score, the winner's margin over
    the next, each one's compute against MPPI's and how often its worst run acts at the bounds."""
    lines = [
        "| task id | start | winner | margin over the next | ranking (worst run, normalised) | compute per step / MPPI's | share of steps at +-psi_max |",
        "|---|---|---|---|---|---|---|",
    ]
    for env_id, start, ranked in _ranked(reports):
        if len(ranked) < 2:
            continue
        margin = worst_normalized(ranked[0]) - worst_normalized(ranked[1])
        ranking = ", ".join(f"{r.policy.upper()} {worst_normalized(r):.3f}" for r in ranked)
        compute = ", ".join(f"{r.policy.upper()} {_compute_share(env_id, r.policy)}" for r in ranked)
        bounds = ", ".join(f"{r.policy.upper()} {r.measures[r.worst_run()]['share_at_bounds']:.2f}" for r in ranked)
        lines.append(
            f"| {env_id} | {start} | {ranked[0].policy.upper()} | {margin:.3f} | {ranking} | {compute} | {bounds} |"
        )
    return lines


LOSS_MARGIN = 0.05  # an episode counts as lost where the worst run's normalised score is this far below the winner's


def _ranked(reports: list[Report]) -> list[tuple[str, str, list[Report]]]:
    """Per (task id, start) in the page's order: the families' reports ranked by their worst run."""
    order = {env_id: i for i, env_id in enumerate(benchmark_ids())}
    pairs = {(r.env_id, r.start) for r in reports}
    out = []
    for env_id, start in sorted(pairs, key=lambda k: (order[k[0]], k[1] != benchmark_id(k[0]).start)):
        named = {r.policy: r for r in reports if (r.env_id, r.start) == (env_id, start) and r.policy in FAMILIES}
        out.append((env_id, start, sorted(named.values(), key=lambda r: -worst_normalized(r))))
    return out


def loss_sentence(loser: Report, winner: Report) -> str:
    """Where a family loses to the winner, measured: its runs' spread (whether its best run reaches the winner's
    worst: the seeds, or every run below: the family), on how many episodes its worst run is LOSS_MARGIN below
    the winner's worst run, and the task's own measures of both (station: success and arrival)."""
    means = [float(np.mean(n)) for n in loser.normalized_scores]
    bar = worst_normalized(winner)
    cause = (
        "the seeds' spread: its best run reaches the winner's worst"
        if max(means) >= bar
        else "every run below the winner's worst"
    )
    mine, theirs = loser.normalized_scores[loser.worst_run()], winner.normalized_scores[winner.worst_run()]
    lost = sum(a < b - LOSS_MARGIN for a, b in zip(mine, theirs, strict=True))
    text = (f"{loser.policy.upper()} ({bar - worst_normalized(loser):.3f} below): {cause} (runs {min(means):.3f}-"
            f"{max(means):.3f}); its worst run is {LOSS_MARGIN} or more below on {lost} of {len(mine)} episodes")  # fmt: skip
    a, b = loser.measures[loser.worst_run()], winner.measures[winner.worst_run()]
    task = benchmark_id(loser.env_id).task_class
    details = [task.score_detail_words[n].format(a=a[n], b=b[n]) for n in task.score_detail_names if n in a]
    return text + (f"; {', '.join(details)}" if details else "") + "."


def moonshot_line(reports: list[Report]) -> str:
    """Where the moonshot target holds: every learned family within MOONSHOT_MARGIN of MPPI and the best at
    MOONSHOT_BEST or more (worst runs, normalised), and by how much it misses elsewhere."""
    held, missed = [], []
    for env_id, start, ranked in _ranked(reports):
        named = {r.policy: worst_normalized(r) for r in ranked}
        learned = {n: v for n, v in named.items() if n in LEARNED}
        if "mppi" not in named or not learned:
            continue
        gap, best = min(learned.values()) - named["mppi"], max(learned.values())
        where = f"{env_id} {start}"
        worst = min(learned, key=learned.get)
        why = [f"{worst.upper()} {gap:+.3f} from MPPI"] if gap < -MOONSHOT_MARGIN else []
        why += [f"the best {best:.3f}"] if best < MOONSHOT_BEST else []
        if why:
            missed.append(f"{where} ({', '.join(why)})")
        else:
            held.append(where)
    return (
        f"The moonshot (every learned family within {MOONSHOT_MARGIN} of MPPI, the best at {MOONSHOT_BEST} or "
        f"more): held on {len(held)} of {len(held) + len(missed)} (task id, start)s"
        + (f" ({', '.join(held)})" if held else "")
        + (f"; missed on {'; '.join(missed)}." if missed else ".")
    )


def loss_lines(reports: list[Report]) -> list[str]:
    """Per (task id, start), why each family behind the winner loses, in measured sentences."""
    lines = []
    for env_id, start, ranked in _ranked(reports):
        if len(ranked) >= 2:
            words = " ".join(loss_sentence(r, ranked[0]) for r in ranked[1:])
            lines.append(f"- {env_id}, {start} (winner {ranked[0].policy.upper()}): {words}")
    return lines


VARIANTS = Path(__file__).resolve().parents[2] / "docs" / "variants"  # scripts/score_variants.py's records


def _changes_words(changes: dict[str, list]) -> str:
    return "; ".join(f"`{k}` {a} -> {b}" for k, (a, b) in changes.items()) or "the reference"


def variant_lines(pattern: str = "*.json") -> list[str]:
    """Each record of docs/variants/ matching ``pattern``: the training variants of one family on one task id,
    side by side (the success rate where the task has one, the training wall clock where the record has it)."""
    lines = []
    for path in sorted(VARIANTS.glob(pattern)):
        record = json.loads(path.read_text())
        starts = list(record["variants"][0]["starts"])
        success = all("success_rate" in v["starts"][s] for v in record["variants"] for s in starts)
        stepped = all("timesteps" in v.get("training", {}) for v in record["variants"])
        timed = any("wall_clock_s" in v.get("training", {}) for v in record["variants"])  # a checkpoint has none
        per_start = ["normalised mean", "share at +-psi_max", "above the best known"] + (
            ["success rate"] if success else []
        )
        header = [f"{name}, {s}" for s in starts for name in per_start]
        header += (["env steps"] if stepped else []) + (["training wall clock (s)"] if timed else [])
        lines += [f"{record['env_id']}, from `{record['command']}` at {record['commit']}, on references "
                  f"v{record['references_version']} (each row one run):", "",
                  "| variant | its config against the first | " + " | ".join(header) + " |",
                  "|---|---|" + "---|" * len(header)]  # fmt: skip
        for v in record["variants"]:
            cells = [v["label"], _changes_words(v["changes"])]
            for s in starts:
                m = v["starts"][s]
                cells += [f"{m['normalized_mean']:.3f}", f"{m['share_at_bounds']:.2f}", str(m["beats_best_known"])]
                cells += [f"{m['success_rate']:.3f}"] if success else []
            cells += [f"{v['training']['timesteps']:,.0f}"] if stepped else []
            cells += (
                [f"{v['training']['wall_clock_s']:.0f}" if "wall_clock_s" in v["training"] else ""] if timed else []
            )
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    return lines


def observation_lines() -> list[str]:
    """What a station policy needs to see: the records docs/variants/*_observation.json (the same PPO without
    memory, with a short history of observations and recurrent), and which variant scored best."""
    lines = []
    for path in sorted(VARIANTS.glob("*_observation.json")):
        record = json.loads(path.read_text())
        variants = record["variants"]
        start = next(iter(variants[0]["starts"]))
        best = max(variants, key=lambda v: v["starts"][start]["normalized_mean"])
        steady = max(variants, key=lambda v: v["starts"][start]["success_rate"])
        steps = " or ".join(f"{n:,.0f}" for n in sorted({float(v["training"]["timesteps"]) for v in variants}))
        bench = benchmark_id(record["env_id"])
        committed = training_compute(TRAINED / f"{bench.model}_{bench.task}_ppo" / "seed0")
        lines += [
            f"The station's current is unobserved and the printed model's speed answers slowly, so a memoryless "
            f"policy may not undo what it cannot see. The same PPO at {steps} env steps each, seeds as labelled: "
            "the task's own observation, the last observations side by side (`ObservationHistory`, "
            "swimmer_env/sensing.py) and RecurrentPPO (`algo: ppo_lstm`, sb3-contrib: an LSTM before PPO's "
            f"networks). The committed PPO agents of the id are memoryless and trained {committed['timesteps']:,.0f} "
            "steps.",
            "",
            *variant_lines(path.name),
            f"Best on {record['env_id']} by the normalised mean: {best['label']} "
            f"({best['starts'][start]['normalized_mean']:.3f}); by the success rate: {steady['label']} "
            f"({steady['starts'][start]['success_rate']:.3f}). Below the best fixed cosine (normalised < 0): "
            f"{', '.join(v['label'] for v in variants if v['starts'][start]['normalized_mean'] < 0) or 'none'}.",
            "",
        ]
    return ["## What the station policy needs to see", "", *lines] if lines else []


# docs/variants/: learning curves from checkpoints, schedules and the entropy coefficient beside them
TRAINING_LENGTH_RECORDS = ("*_longer.json", "*_decay.json", "*_entropy.json")


def _held_variants(record: dict[str, Any]) -> str:
    """Which of a record's trained runs (not its checkpoints) the family's config now holds, computed from the
    config's changes against the record's reference."""
    bench = benchmark_id(record["env_id"])
    name = f"{bench.model}_{bench.task}_{record['reference_config']['algo']}"
    now = config_changes(load_config(CONFIGS / f"{name}.yaml").as_dict(), record["reference_config"])  # resolved
    held = [v["label"] for v in record["variants"] if checkpoint_at(Path(v["run"])) is None and v["changes"] == now]
    return f"`configs/tasks/{name}.yaml` now trains as: {', '.join(held) or 'none of these runs'}."


def _held_records(pattern: str) -> list[str]:
    """Each record of docs/variants/ matching ``pattern``, then which of its runs its family's config trains as."""
    return [line for path in sorted(VARIANTS.glob(pattern))
            for line in (*variant_lines(path.name), _held_variants(json.loads(path.read_text())), "")]  # fmt: skip


def training_length_lines() -> list[str]:
    """How long to train, and the learning rate's schedule: the records docs/variants/*_longer.json and
    *_decay.json, each a committed run beside longer or decayed runs and their checkpoints."""
    lines = [line for pattern in TRAINING_LENGTH_RECORDS for line in _held_records(pattern)]
    if not lines:
        return []
    return [
        "## How long to train",
        "",
        "Train as long as the curves rise: each record scores a run's checkpoints on the evaluation episodes "
        "(`scripts/score_variants.py` takes `RUN/checkpoints/model_N_steps.zip`, scored with the checkpoint's own "
        "normalisation statistics), so a row is a point on the learning curve by the benchmark's score, beside the "
        "run committed before. A learning rate `lin_X` starts at X and falls linearly to 0 at the last step "
        "(rl-zoo's notation); an `*_entropy.json` record sets `ent_coef` beside it, where a decayed rate let a "
        "seed's exploration collapse. A checkpoint's training wall clock is blank: train_time.txt times a whole run.",
        "",
        *lines,
    ]


def training_reward_lines() -> list[str]:
    """Training on the task's planning reward as well: the records docs/variants/*_reward.json (the committed
    runs before, then the same config with ``planning_reward_weight``, seed for seed)."""
    records = _held_records("*_reward.json")
    if not records:
        return []
    return [
        "## The training reward",
        "",
        "Station keeping's reward is 1 anywhere inside the band, so an agent trained on it alone is paid as much "
        "for hovering at the band's edge as for holding the mark, and the current's ripple then carries it out "
        "(the records below give each run's success rate). `planning_reward_weight: w` trains on the reward plus w "
        "times the task's planning reward, the dense aim MPPI plans on (here -|position_error|, the score's own "
        "term; agents/rewards.py); the monitor, the evaluation and every score keep the task's reward. Each "
        "record: the runs committed before, then the same config with the weight, seed for seed.",
        "",
        *records,
    ]


def discount_lines() -> list[str]:
    """Where SAC trailed MPPI: the records docs/variants/*_discount.json (the committed runs, then the same config
    with another discount, update ratio, network or reward scaling, seed for seed)."""
    records = _held_records("*_discount.json")
    if not records:
        return []
    return [
        "## SAC's discount and update ratio",
        "",
        f"Where SAC lay more than {MPPI_MARGIN} below MPPI, its config trained again, seed for seed against the "
        "committed runs (each row's changes in its second column): the discount (`gamma`, SAC's and the reward "
        "normalisation's together), the update-to-data ratio (`gradient_steps` equal to `n_envs`: one gradient "
        "step per transition collected), a wider network ([256, 256], SB3's default for SAC), the reward left "
        "unnormalised, the learning rate decayed linearly, the entropy coefficient fixed at the sprint's 0.001, "
        "and on the sprint the discount and the update ratio "
        "each with the two starts drawn at reset. A variant with fewer rows than seeds was stopped after the "
        "seeds shown.",
        "",
        *records,
    ]


def both_starts_lines() -> list[str]:
    """Training on both of the sprint's starts: the records docs/variants/*_start.json (PPO and SAC trained from
    ``stroke_or_rest`` against the committed runs; DAgger's fine-tune is in the planner's section)."""
    records = variant_lines("*_start.json")
    if not records:
        return []
    return [
        "## Training on both of the sprint's starts",
        "",
        "The sprint is scored from mid-stroke and from rest, and its ids start mid-stroke. The env's "
        "`stroke_or_rest` start draws one of the two at each reset (`env.kwargs.start` in a config; DAgger's "
        "`finetune_start`, below), so that training sees both. Each record: the committed runs, then the same "
        "config from both starts, seed for seed.",
        "",
        *records,
    ]


def distilled_lines() -> list[str]:
    """The planner distilled: DAgger's variants (docs/variants/*_dagger.json), e.g. PPO fine-tuning its network."""
    records = variant_lines("*_dagger.json")
    if not records:
        return []
    return [
        "## The planner distilled",
        "",
        "DAgger (agents/distill.py) fits PPO's network to MPPI's action at every state the network visits; PPO "
        "can then fine-tune it on the task's reward (`finetune_timesteps` in the DAgger config; "
        "`train.py distill --finetune-only` on a finished DAgger run): the actor starts from DAgger's, the critic "
        "from scratch; `critic_warmup` trains the critic alone for the first steps (the actor frozen), and "
        "`finetune_log_std` / `finetune_learning_rate` set the exploration and step size the fine-tune starts "
        "from (each record's labels name them); `second_finetune_timesteps` continues the fine-tuned run at "
        "`second_finetune_learning_rate` (`--finetune-only` runs a phase the run has not had). `planner_samples` labels with a stronger MPPI than the "
        "references' (more samples per step: a better teacher at the same student's cost) and `starts` gathers "
        "episodes from each start named (the sprint's network is scored from mid-stroke and from rest), "
        "`finetune_start` the env's start while PPO fine-tunes (`stroke_or_rest`: each episode mid-stroke or "
        "from rest, drawn at its reset). Each "
        "record: DAgger alone, then the variants (a wall clock counts every stage of its run; every committed "
        "family's training compute: Training compute, below).",
        "",
        *records,
    ]


TRAINED = Path(__file__).resolve().parents[2] / "trained" / "tasks"  # the committed task agents


def training_lines(trained: Path = TRAINED) -> list[str]:
    """What each committed learned family cost to train, per seed (train_time.txt; DAgger's distill.json also
    counts the states MPPI labelled and its planning time)."""
    lines = ["| family | seeds | wall clock per seed (s, median) | env steps per seed | MPPI labels per seed | MPPI's share of the time |",
             "|---|---|---|---|---|---|"]  # fmt: skip
    for family in sorted(p for p in trained.glob("*_*_*") if p.is_dir()):
        seeds = sorted(family.glob("seed*/train_time.txt"))
        if not seeds:
            continue
        costs = [training_compute(s.parent) for s in seeds]
        wall = float(np.median([float(c["wall_clock_s"]) for c in costs]))
        steps = float(np.median([float(c["timesteps"]) for c in costs]))
        distilled = [
            json.loads(s.with_name("distill.json").read_text()) for s in seeds if s.with_name("distill.json").exists()
        ]
        labels = f"{np.median([d['planner_steps'] for d in distilled]):.0f}" if distilled else "-"
        share = f"{np.median([d['planner_seconds'] / d['wall_clock_s'] for d in distilled]):.2f}" if distilled else "-"
        lines.append(f"| `{family.name}` | {len(seeds)} | {wall:.0f} | {steps:.0f} | {labels} | {share} |")
    return lines


def compute_lines() -> list[str]:
    """The compute section: per task id MPPI's time per control step and each learned family's, three ways."""
    rows = compute_rows()
    if not rows:
        return [
            "No compute record (`python benchmarks/control_compute.py --json "
            + "docs/performance_log/control_compute.json`)."
        ]
    record = json.loads(COMPUTE_RECORD.read_text())
    lines = [
        f"From `{record['command']}` at {record['commit']} ({record['cpus']} cores): seconds per control step for "
        "one vehicle, each a median over repeated blocks after a warm-up, in one process. MPPI plans at the "
        "references' options; a learned family acts through its first seed, normalisation included, three ways: "
        "the NumPy actor (`agents.inference`, the forward pass alone), the policy's own `_predict` under no_grad "
        "(`TrainedRun.deterministic_actions`, what the analyses call) and SB3's `predict`. The target: at most "
        f"{COMPUTE_SHARE:g} of MPPI's.",
        "",
        "| task id | MPPI (ms) | family | NumPy actor (us) | `_predict` (us) | SB3 `predict` (us) | NumPy actor / MPPI | `predict` / MPPI |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for env_id, row in rows.items():
        for family, s in row["families"].items():
            lines.append(
                f"| {env_id} | {1e3 * row['mppi_s']:.2f} | {family.upper()} | {1e6 * s['numpy_actor_s']:.1f} | "
                f"{1e6 * s['policy_predict_s']:.1f} | {1e6 * s['sb3_predict_s']:.1f} | "
                f"{s['numpy_actor_s'] / row['mppi_s']:.2g} | {s['sb3_predict_s'] / row['mppi_s']:.2g} |"
            )
    return lines


def _family_claims(env_id: str, start: str, family: Report, named: dict[str, Report]) -> list[tuple[Claim, float]]:
    tag, who = f"{_tag(env_id, start)}_{family.policy}", f"{_who(env_id, start)}, {family.policy.upper()}"
    out = []
    if "mppi" in named:
        margin = worst_normalized(family) - worst_normalized(named["mppi"])
        out.append((above(f"{tag}_vs_mppi", f"{who}: learned normalised score - MPPI's", f">= -{MPPI_MARGIN:g}",
                          margin, -MPPI_MARGIN - 1e-12), margin))  # fmt: skip
    for target in get_task(benchmark_id(env_id).task).targets:
        claim = _target_claim(target, family, named, env_id, start, tag, who)
        if claim is not None:
            out.append(claim)
    return out


def _target_claim(target: TaskTarget, family: Report, named: dict[str, Report], env_id: str, start: str,
                  tag: str, who: str) -> tuple[Claim, float] | None:  # fmt: skip
    if target.kind == "ratio":
        if target.reference == "best_known":
            base = float(np.mean(reference(env_id, start).one))
        elif target.reference in named:
            base = _worst(named[target.reference])
        else:
            return None
        value = _worst(family) / base
    else:  # the worst of the runs' values (a seed's success can be below the worst-scoring run's)
        values = [measures[target.reference] for measures in family.measures]
        value = min(values) if target.above else max(values)
    note = target.note_above_one if value > 1 else ""
    judge, margin = (above, -1e-12) if target.above else (below, 1e-12)
    words = f"{'>=' if target.above else '<='} {target.threshold:g}"
    claim = judge(f"{tag}_{target.key}", f"{who}: {target.statement}", words, value, target.threshold + margin,
                  note=note)  # fmt: skip
    return claim, value


def target_record(env_id: str, claim: Claim, ratio: float) -> dict[str, Any]:
    """A target as docs/tasks.json holds it: the claim (its value formatted) and the measured ratio."""
    return {"model": benchmark_id(env_id).model, "env_id": env_id, **claim.as_dict(), "ratio": ratio}


def normalized_records(env_id: str, start: str, reports: list[Report]) -> list[dict[str, Any]]:
    """Each report's normalised score (its worst run's mean), as docs/tasks.json holds them for the findings."""
    bench = benchmark_id(env_id)
    where = {"model": bench.model, "task": bench.task, "start": start, "env_id": env_id}
    out = []
    for r in reports:
        learned = r.policy in LEARNED
        kind = "learned" if learned else ("planner" if r.policy == "mppi" else "baseline")
        name = f"learned_{r.policy}" if learned else r.policy
        out.append({**where, "policy": name, "kind": kind, "normalized": worst_normalized(r), "iqm": r.iqm})
    return out


def _table(env_id: str, start: str, reports: list[Report]) -> list[str]:
    task = benchmark_id(env_id).task_class
    extra = task.score_detail_names
    better = "higher" if task.higher_is_better else "lower"
    lines = [
        f"| policy | runs | {task.score_name} ({better} is better), worst run | per run | normalised, worst run | "
        "normalised IQM [95 % CI] | mean abs(psi) / psi_max | share of steps at +-psi_max | "
        + "".join(f"{name.replace('_', ' ')} | " for name in extra) + "above the best known |",
        "|---|---|---|---|---|---|---|---|" + "---|" * len(extra) + "---|",
    ]  # fmt: skip
    for r in sorted(reports, key=lambda r: -r.iqm):
        worst = r.worst_run()
        per_run = ", ".join(cell(v) for v in r.run_means()) if len(r.runs) > 1 else ""
        iqm = r.aggregates["iqm"]
        measures = r.measures[worst]
        cells = [f"`{r.policy}`", str(len(r.runs)), cell(_worst(r)), per_run, cell(worst_normalized(r)),
                 f"{iqm['value']:.3f} [{iqm['low']:.3f}, {iqm['high']:.3f}]", cell(measures["mean_abs_action"]),
                 cell(measures["share_at_bounds"]), *(cell(measures[n]) for n in extra), str(r.beats_best_known)]  # fmt: skip
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def _references_lines(env_id: str, start: str) -> list[str]:
    """Where the two ends come from: the fixed cosine's amplitude, the best known's sources and search."""
    ends = reference(env_id, start)
    record = ends.record
    sources = Counter(record["best_known"]["sources"])
    candidates = record["candidates"]
    search = next(n for n, c in candidates.items() if c["kind"] == "search")  # every entry has one (its search)
    searched = ", ".join(f"{k} {v}" for k, v in candidates[search]["parameters"].items())
    reached = ", ".join(f"{name} on {count}" for name, count in sources.most_common())
    return [
        f"The ends: 0 is `{record['zero']['policy']}` at {record['zero']['parameters']} (mean {cell(np.mean(ends.zero))}); "
        f"1 is the best known (mean {cell(np.mean(ends.one))}), per episode the best of {len(candidates)} candidates, "
        f"reached by: {reached} of the {len(ends.one)} episodes. The search: {search} ({searched}), mean "
        f"{cell(np.mean(candidates[search]['episode_scores']))}.",
        "",
    ]


SWEEPS = Path(__file__).resolve().parents[2] / "docs" / "sweeps"
CONFIGS = Path(__file__).resolve().parents[2] / "configs" / "tasks"
SEARCH_MODEL = "consistent"  # the model each (task, algorithm) search ran on; its values serve both


def _applied(config: dict[str, Any], params: dict[str, Any]) -> bool:
    """Whether a config holds a study's best values (to the 4 digits the configs keep); a schedule set after
    the search holds the value it starts from (``lin_X``: X)."""
    for key, value in params.items():
        held: Any = config
        for part in key.split("."):
            held = held.get(part) if isinstance(held, dict) else None
        held = parse_schedule(held)
        if not _same(held(1.0) if callable(held) else held, value):
            return False
    return True


def _same(held: Any, value: Any) -> bool:
    """Equal, floats to the 4 digits the configs keep."""
    return held == value or (isinstance(value, float) and isinstance(held, float) and f"{held:.4g}" == f"{value:.4g}")


TRAINING_KEYS = ("n_timesteps", "n_envs", "hyperparams", "policy_kwargs", "env")  # what a search can set


def flat_config(config: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """A nested config as {"dotted.key": value} (the search comparison and scripts/score_variants.py)."""
    flat = {}
    for key, value in config.items():
        name = f"{prefix}{key}"
        flat.update(flat_config(value, name + ".") if isinstance(value, dict) else {name: value})
    return flat


def changed_after_search(
    config: dict[str, Any], best: dict[str, Any], params: dict[str, Any] | None = None
) -> list[str]:
    """The training settings where a config differs from its study's best trial (docs/sweeps/*/best_config.yaml),
    or from the trial of ``params`` (the best trial's config with that trial's values): what was set after the
    search, each as "key: trial -> now"."""
    now = flat_config({k: config[k] for k in TRAINING_KEYS if k in config})
    then = {**flat_config({k: best[k] for k in TRAINING_KEYS if k in best}), **(params or {})}
    now.pop("env.id", None)  # the model: one search serves both
    return [
        f"`{key}` {then.get(key)} -> {value}" for key, value in sorted(now.items()) if not _same(value, then.get(key))
    ]


IGNORED_CHANGES = {"seeds", "checkpoint_freq", "checkpoint_keep"}  # none changes the run of one seed


def _resolved(config: dict[str, Any]) -> dict[str, Any]:
    """The config with its env as the keywords it makes (its id's registered ones, then the file's), so that
    ``SizeChangingSwimmer-v1`` with ``task: station`` and ``SizeChangingSwimmerStation-v1`` read alike."""
    env = EnvConfig(**config["env"])  # a key the config predates reads as its default
    return {
        **EXPERIMENT_DEFAULTS,
        **config,
        "env": {"kwargs": env.env_kwargs, "max_episode_steps": env.max_episode_steps},
    }


def config_changes(config: dict[str, Any], reference: dict[str, Any]) -> dict[str, list]:
    """{key: [the reference's value, this one's]} where the two resolved configs differ (a variant record's
    "its config against the first", scripts/score_variants.py)."""
    a, b = flat_config(_resolved(reference)), flat_config(_resolved(config))
    keys = sorted((set(a) | set(b)) - IGNORED_CHANGES)
    return {k: [a.get(k), b.get(k)] for k in keys if a.get(k) != b.get(k)}


SEARCH_RECORD = "_search.json"  # docs/variants/<model>_<task>_<algo>_search.json: a best trial on more seeds


def _held_trials(summary: dict[str, Any], configs: dict[str, dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Per model, the best-ranked completed trial after the first (the config as given) whose values its config
    holds; models holding none are left out. A study reported before its trials' values were kept: the best."""
    ranked = summary.get("complete_params") or [
        {"trial": summary.get("best_trial"), "params": summary.get("best_params", {})}
    ]
    held = {}
    for model, config in configs.items():
        trial = next((t for t in ranked if t["trial"] != 0 and _applied(config, t["params"])), None)
        if trial is not None:
            held[model] = trial
    return held


def _applied_words(summary: dict[str, Any], held: dict[str, dict[str, Any]], seeded: bool = True) -> str:
    """Which trial's values each model's config took: "yes: ..." for the best, "trial N: ..." for another; where
    none took any and the best trial has not trained more seeds (``seeded``: a *_search.json record), not yet."""
    states = summary.get("states", {})
    if states.get("COMPLETE", 0) + states.get("PRUNED", 0) <= 1:
        return "none: only the config as given ran"
    if summary.get("best_trial") == 0:
        return "the config as given is the best"
    by_trial: dict[int, list[str]] = {}
    for model, trial in sorted(held.items()):
        by_trial.setdefault(trial["trial"], []).append(model)
    words = [("yes: " if n == summary.get("best_trial") else f"trial {n}: ") + ", ".join(models)
             for n, models in sorted(by_trial.items(), key=lambda item: item[0] != summary.get("best_trial"))]  # fmt: skip
    if not words and not seeded:
        return f"not yet: trial {summary.get('best_trial')} has trained one seed (the config as given kept)"
    return "; ".join(words) or "no: the config as given kept"


def _run_trials(summary: dict[str, Any]) -> str:
    """The trials a study ran (completed and pruned), and how many it was asked for where it stopped short."""
    states = summary.get("states", {})
    ran = states.get("COMPLETE", 0) + states.get("PRUNED", 0)
    asked = summary.get("trials", ran)
    return f"{ran}" + (f" of {asked} (stopped for time)" if asked > ran else "")


def config_search_lines(algos: tuple[str, ...] = ("ppo", "sac")) -> list[str]:
    """How each (task, algorithm)'s config was chosen, from its study's record (docs/sweeps/) and the config:
    the trials, the config as given (the first trial) against the best, and whether the best was applied."""
    lines = [
        "| task | algorithm | study | ran at commit | trials run | the config as given (trial 0) | best | applied to |",
        "|---|---|---|---|---|---|---|---|",
    ]
    after: list[str] = []
    undated = False
    for name, task in TASKS.items():
        for algo in algos if task.baselines else ():
            study = f"{SEARCH_MODEL}_{name}_{algo}-{algo}_task"
            record = SWEEPS / study / "study.json"
            if not record.is_file():
                lines.append(f"| {task.label} | {algo.upper()} | none (not searched) | | | | | |")
                continue
            summary = json.loads(record.read_text())
            configs = {
                p.stem.split("_")[0]: yaml.safe_load(p.read_text()) for p in CONFIGS.glob(f"*_{name}_{algo}.yaml")
            }
            held = _held_trials(summary, configs)
            seeded = any(VARIANTS.glob(f"*_{name}_{algo}{SEARCH_RECORD}"))
            applied = _applied_words(summary, held, seeded)
            undated = undated or "commit" not in summary
            lines.append(
                f"| {task.label} | {algo.upper()} | [{study}](sweeps/{study}/trials.md) | "
                f"{summary.get('commit', 'not kept')} | {_run_trials(summary)} | "
                f"{cell(summary.get('first_trial_value', float('nan')))} | {cell(summary['best_value'])} "
                f"(trial {summary['best_trial']}) | {applied} |"
            )
            best = yaml.safe_load((SWEEPS / study / "best_config.yaml").read_text())
            for model in sorted(held) if summary.get("best_trial") != 0 else sorted(configs):
                trial = held.get(model, {"params": {}})
                if changed := changed_after_search(configs[model], best, trial["params"]):
                    after.append(f"- {task.label}, {algo.upper()}, {model}: {'; '.join(changed)}")
    notes = ["", "Set after the search (the applied trial's values -> the config's; its comments say why):", *after]
    dates = ["", "The studies whose commit was not kept ran before the sprint's stroke start and the station's "
             "all-step score."]  # fmt: skip
    return lines + (notes if after else []) + (dates if undated else [])


def search_seed_lines() -> list[str]:
    """The searches' best trials trained on more of the config's seeds (docs/variants/*_search.json): a trial
    scores one seed, and a family is judged on its worst."""
    records = variant_lines(f"*{SEARCH_RECORD}")
    if not records:
        return []
    return [
        "A trial trains one seed, and a family is judged on its worst run, so before a search's values are "
        "applied its best trials train more of the config's seeds (`train.py --config ... --set KEY=VALUE "
        "--seed N`, the trial's values set). Each record: the runs committed before, then the trials' runs.",
        "",
        *records,
    ]


def protocol_lines() -> list[str]:
    """The protocol in words, from the code that runs it (swimmer_env.benchmark.protocol)."""
    data = load_references()
    revisions = ", ".join(f"{t.label} {t.revision}" for t in TASKS.values() if t.baselines)
    (a_low, a_high), (p_low, p_high) = STROKE_START["amplitude"], STROKE_START["periods"]
    return [
        "## Protocol",
        "",
        f"- **Episodes**: every policy is scored on the same {len(EVALUATION_SEEDS)} evaluation episodes, "
        f"`env.reset(seed=s)` for s = {EVALUATION_SEEDS[0]}..{EVALUATION_SEEDS[-1]}, each run for the id's registered "
        'number of steps from the id\'s own start (the sprint: `"stroke"`; `--start rest` reproduces the old sprint).',
        f"- **Tuning** of baselines and MPPI uses seeds {TUNING_SEEDS[0]}..{TUNING_SEEDS[-1]}; training draws its "
        f"episodes from its own seeds (seed + i for env i, moved 100,000 up where that would meet an evaluation seed), "
        f"studies from {STUDY_SEED_BASE} up: no training, tuning or search path draws an evaluation seed (a test "
        "watches every seed they draw).",
        "- **Policy**: deterministic actions (a stochastic policy's mean), the final checkpoint of a run, every "
        "committed training seed a run of one report; a learned family's targets judge its worst run.",
        f'- **Sprint start** (`"stroke"`): from rest, the cosine at omega_n of amplitude U({a_low:g}, {a_high:g}) psi_max for '
        f"U({p_low:g}, {p_high:g}) natural periods (whole control steps), then x and t set to 0; the policy observes "
        "the state it starts in.",
        "- **Station score**: the mean position error over every step of the episode (a slow arrival counts).",
        f"- **References**: version {data['references_version']}, `swimmer_env/benchmark/data/{references_file().name}` "
        f"(made at {data['made']['commit']} on {data['made']['date']}); task revisions {revisions}. Normalised per "
        "episode: 0 the best fixed-amplitude cosine at omega_n, 1 the best known on the episode. The best known is "
        "the best of the references' candidates on that episode (the baselines, MPPI, a search with preview or, for "
        "the sprint, the cross-entropy optimizer per episode, every committed learned run, and for the sprint the "
        "optimizer warm-started from the best of them); it is an estimate, not a bound. A score above 1 beats the "
        "best known: the references are then improved in a new version, never rewritten in place.",
        "- **Intervals**: the IQM and mean over every (run, episode) with 95 % stratified-bootstrap intervals "
        "(rliable, seeded: the interval repeats).",
        "",
        "## How to report a score",
        "",
        "```python",
        "import numpy as np",
        "from swimmer_env.benchmark import score",
        "",
        'report = score(lambda obs: np.clip(-obs[:, 2:3], -1, 1), "SizeChangingSwimmerStation-v1", name="mine")',
        "print(report.table())",
        'report.write("mine-station-v1.json")',
        "```",
        "",
        "A policy is any callable from a batch of observations (n, k) to a batch of actions (n, 1), an SB3 model (its "
        "`predict`), a run directory (`agents.runs.load_run`) or a list of them (one run each). From the shell: "
        "`python evaluate.py score mymodule:policy --env SizeChangingSwimmerStation-v1` (or a run directory, "
        "a model.zip or a checkpoint's `RUN/checkpoints/model_N_steps.zip`). Cite the env id, the references "
        "version and the normalised IQM with its interval; to add an "
        "entry to the [leaderboard](leaderboard.md), commit the report under `docs/leaderboard/<env id>/` and run "
        "`python evaluate.py leaderboard --out docs`.",
        "",
    ]


def _variant_ids(pattern: str) -> list[str]:
    """The task ids of the records of docs/variants/ matching ``pattern``, in the page's order."""
    ids = {json.loads(path.read_text())["env_id"] for path in VARIANTS.glob(pattern)}
    return [env_id for env_id in benchmark_ids() if env_id in ids]


def _mppi_bounds(reports: list[Report], env_ids: list[str]) -> str:
    """MPPI's share of steps at +-psi_max on ``env_ids``, from its reports (their own starts)."""
    mine = {r.env_id: r for r in reports if r.policy == "mppi" and r.start == benchmark_id(r.env_id).start}
    return ", ".join(f"{env_id} {mine[env_id].measures[0]['share_at_bounds']:.2f}" for env_id in env_ids)


def learning_lines(reports: list[Report]) -> list[str]:
    """What learning bought: which family wins, what let SAC act at the bounds, and the compute of each."""
    return [
        "## Which family wins",
        "",
        "Per task id and start, MPPI and each learned family ranked by the normalised score of its worst run "
        "(1: the best known), the winner's margin over the next, each family's compute per control step as a "
        "share of MPPI's (the section below) and the share of its worst run's steps at +-psi_max.",
        "",
        *winner_lines(reports),
        "",
        "Why the others lose, measured: whether a family's best run reaches the winner's worst (then its loss is "
        "the spread of its seeds) or every run lies below, on how many evaluation episodes its worst run is "
        f"{LOSS_MARGIN} or more below the winner's, and the task's own measures.",
        "",
        *loss_lines(reports),
        "",
        moonshot_line(reports),
        "",
        "## Letting SAC act at the bounds",
        "",
        "SAC's actor is a Gaussian squashed by tanh, which reaches +-psi_max only in the limit, and its automatic "
        "entropy coefficient (target entropy -1) keeps it spread; the sprint's best is bang-bang. The options, "
        "one seed each, scored by the benchmark's score function (`scripts/score_variants.py`): the entropy "
        "coefficient fixed low, and the action's scale inside the squashing (`ActionGain`, swimmer_env/sensing.py: "
        "the command times the gain, saturated at the bounds). gSDE was not trained: with gSDE SB3's SAC clips its "
        f"mean at +-2 by default (`clip_mean`), so its deterministic action is at most tanh(2) = {np.tanh(2.0):.3f} "
        "of psi_max and never at the bounds (a larger `clip_mean` was not tried). TQC and CrossQ (sb3-contrib, "
        "`algo: tqc` and `crossq`), whose actors are squashed as SAC's, are rows of the printed sprint's record, "
        "with the committed SAC's settings (CrossQ has no target network, so no `tau`). On station keeping and speed tracking the task does not ask for the bounds as the "
        "sprint does; there the low entropy coefficient was tried on the consistent model. MPPI's share of steps "
        f"at +-psi_max on each id below: {_mppi_bounds(reports, _variant_ids('*_sac.json'))}.",
        "",
        *variant_lines("*_sac.json"),
        *discount_lines(),
        *training_length_lines(),
        *training_reward_lines(),
        *both_starts_lines(),
        *observation_lines(),
        *distilled_lines(),
        "## Compute per control step",
        "",
        *compute_lines(),
        "",
        "### Training compute",
        "",
        "Each committed learned family's training cost on this project's 2-core machine (its runs' "
        "train_time.txt): PPO and SAC count env steps; DAgger's steps are the states MPPI labelled plus, where "
        "PPO fine-tuned it, PPO's env steps, and its time includes the planning. The runs shared the machine with "
        "other jobs (two to four at a time), so a wall clock is an upper bound.",
        "",
        *training_lines(),
        "",
    ]


def write(reports: list[Report], docs: Path, command: str) -> list[Claim]:
    all_claims: list[Claim] = []
    targets: list[dict[str, Any]] = []
    scores: list[dict[str, Any]] = []
    sections: list[str] = []
    for env_id in benchmark_ids():
        default = benchmark_id(env_id).start
        for start in sorted({r.start for r in reports if r.env_id == env_id}, key=lambda s: s != default):
            chosen = [r for r in reports if (r.env_id, r.start) == (env_id, start)]
            scores += normalized_records(env_id, start, chosen)
            found = claims(env_id, start, chosen)
            all_claims += [c for c, _ in found]
            targets += [target_record(env_id, c, v) for c, v in found]
            bench = benchmark_id(env_id)
            title = f"### {env_id}: {bench.task_class.label}, {get_model(bench.model).label}"
            sections += [title + ("" if start == default else f", from {start}"), "",
                         *_table(env_id, start, chosen), "", *_references_lines(env_id, start)]  # fmt: skip
    data = load_references()
    lines = [
        "# Tasks where feedback matters",
        "",
        f"Generated by `{command}` from the score reports of the committed policies "
        "([leaderboard/](leaderboard/), written by `python evaluate.py leaderboard --build docs/leaderboard`) and the "
        f"benchmark's references (version {data['references_version']}). The tasks, their observations and rewards "
        "are in [env.md](env.md) and `swimmer_env/tasks.py`; the ranking with intervals in [leaderboard.md](leaderboard.md).",
        "",
        *protocol_lines(),
        "## Targets",
        "",
        targets_table(all_claims) if all_claims else "No learned runs were found, so no target is judged.",
        "",
        "## How the learned configs were chosen",
        "",
        "One Optuna study per (task, algorithm) on the consistent model, its values applied to both models where "
        "they beat the config as given (`bash scripts/sweep_tasks.sh TASK ALGO`, `configs/search/*_task.yaml`): "
        "each trial trains the config's first seed and is scored by its mean return on its evaluation episodes "
        f"(seeds {STUDY_SEED_BASE} and up, never the evaluation episodes); the first trial is the config as given.",
        "",
        *config_search_lines(),
        "",
        *search_seed_lines(),
        *learning_lines(reports),
        "## Scores",
        "",
        *sections,
        *[f"![{t.plot.caption}]({plot_file(t.name)})\n" for t in TASKS.values() if t.plot is not None and t.baselines],
        *[t.page_note + "\n" for t in TASKS.values() if t.page_note and t.baselines],
    ]
    (docs / "tasks.md").write_text("\n".join(lines) + "\n")
    commits = sorted({r.protocol.get("commit", "unknown") for r in reports})
    record = {"command": command, "references_version": data["references_version"], "commit": commits[0],
              "commits": commits,
              "targets": targets, "normalized": scores}  # fmt: skip
    (docs / "tasks.json").write_text(json.dumps(record, indent=2) + "\n")
    return all_claims
