"""docs/leaderboard.md and its performance profile, from the committed score reports alone: every number on the
page is recomputed from each report's raw per-episode scores and the references (``check_report``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from evaluation.leaderboard.compute import profile_matrix
from evaluation.plots import plt, save
from evaluation.references.command import benchmark_ids
from swimmer_env.benchmark import Report, reference
from swimmer_env.benchmark.protocol import benchmark_id
from swimmer_env.benchmark.references import load_references, references_file
from swimmer_env.benchmark.report import BOOTSTRAP, aggregates, interval_estimates, seeded_bootstrap
from swimmer_env.models import get_model

PROFILE_FILE = "leaderboard_profile.png"
TAUS = np.linspace(-0.5, 1.1, 81)  # normalised-score thresholds of the profile


def check_report(report: Report) -> list[str]:
    """What in a report does not follow from its raw scores and the references (empty: all of it does)."""
    ends = reference(report.env_id, report.start)
    raw = np.array(report.raw_scores)
    problems = []
    if not np.allclose(ends.normalize(raw), report.normalized_scores, rtol=1e-12, atol=1e-12):
        problems.append("normalized_scores")
    if aggregates(report.normalized_scores, report.protocol.get("bootstrap", BOOTSTRAP)) != report.aggregates:
        problems.append("aggregates")
    if int(ends.beats_best_known(raw).sum()) != report.beats_best_known:
        problems.append("beats_best_known")
    return problems


def _interval(a: dict) -> str:
    return f"{a['value']:.3f} [{a['low']:.3f}, {a['high']:.3f}]"


def _row(rank: int, r: Report) -> str:
    worst = r.worst_run()
    success = r.measures[worst].get("success_rate")
    cells = [
        str(rank), f"`{r.policy}`", str(len(r.runs)), _interval(r.aggregates["iqm"]), _interval(r.aggregates["mean"]),
        f"{r.run_means()[worst]:.4g}", "" if success is None else f"{success:.3g}", str(r.beats_best_known),
        r.protocol.get("commit", "unknown"),
    ]  # fmt: skip
    return "| " + " | ".join(cells) + " |"


def section(env_id: str, start: str, reports: list[Report]) -> list[str]:
    bench = benchmark_id(env_id)
    task, model = bench.task_class, get_model(bench.model)
    chosen = sorted((r for r in reports if (r.env_id, r.start) == (env_id, start)), key=lambda r: -r.iqm)
    if not chosen:
        return []
    title = f"### {env_id}" + ("" if start == bench.start else f", from {start}")
    lines = [title, "", f"{task.label}, {model.label}; start `{start}`; raw score: {task.score_name} "
             f"({'higher' if task.higher_is_better else 'lower'} is better).", "",
             "| rank | policy | runs | normalised IQM [95 % CI] | normalised mean [95 % CI] | raw mean (worst run) | "
             "success (worst run) | (run, episode) above the best known | commit |",
             "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    lines += [_row(rank, r) for rank, r in enumerate(chosen, 1)]
    return [*lines, ""]


def everywhere(reports: list[Report]) -> dict[str, np.ndarray]:
    """The policies with a report on every task id (default starts): their (rows, ids) normalised scores."""
    ids = benchmark_ids()
    names = sorted({r.policy for r in reports})
    out = {}
    for name in names:
        mine = [r for r in reports if r.policy == name and r.start == benchmark_id(r.env_id).start]
        rows = {len(np.ravel(r.normalized_scores)) for r in mine}
        if {r.env_id for r in mine} == set(ids) and len(rows) == 1:
            out[name] = profile_matrix(mine, ids)
    return out


def overall(reports: list[Report]) -> list[str]:
    matrices = everywhere(reports)
    if not matrices:
        return []
    estimates = interval_estimates(matrices, BOOTSTRAP)
    lines = ["## Over every task id", "",
             f"The policies with a report on all {len(benchmark_ids())} task ids (their default starts): the IQM and "
             "mean over every (run, episode) of every id, the bootstrap stratified by task id.", "",
             "| policy | normalised IQM [95 % CI] | normalised mean [95 % CI] |", "|---|---|---|"]  # fmt: skip
    for name in sorted(matrices, key=lambda n: -estimates[n]["iqm"]["value"]):
        lines.append(f"| `{name}` | {_interval(estimates[name]['iqm'])} | {_interval(estimates[name]['mean'])} |")
    return [*lines, "", f"![performance profile]({PROFILE_FILE})", ""]


def plot_profile(reports: list[Report], out: Path) -> None:
    """rliable's performance profile: the share of (run, episode, id) scores above each normalised tau."""
    from rliable import library, plot_utils

    matrices = everywhere(reports)
    if not matrices:
        return
    with seeded_bootstrap(BOOTSTRAP["seed"]):
        profiles, intervals = library.create_performance_profile(matrices, TAUS, reps=BOOTSTRAP["reps"])
    fig, ax = plt.subplots(figsize=(6.5, 4.0))
    colors = dict(zip(matrices, plt.rcParams["axes.prop_cycle"].by_key()["color"], strict=False))
    plot_utils.plot_performance_profiles(profiles, TAUS, performance_profile_cis=intervals, colors=colors,
                                         xlabel=r"normalised score $\tau$ (0: best fixed cosine, 1: best known)",
                                         ylabel=r"share of episodes with score > $\tau$", ax=ax)  # fmt: skip
    ax.legend([plt.Line2D([], [], color=colors[n]) for n in matrices], list(matrices), fontsize=8, loc="lower left")
    ax.set_title("every task id, every (run, episode)")
    save(fig, out / PROFILE_FILE)


def write(reports: list[Report], out: Path, command: str) -> Path:
    data = load_references()
    lines = [
        "# Leaderboard", "",
        f"Generated by `{command}` from the score reports under [leaderboard/](leaderboard/), one JSON file per "
        "(policy, task id) as `python evaluate.py score` writes it, raw per-episode scores included; a test "
        "recomputes every number here from them. References version "
        f"{data['references_version']} (`swimmer_env/benchmark/data/{references_file().name}`, made at "
        f"{data['made']['commit']}); the protocol and how to add an entry: [tasks.md](tasks.md#how-to-report-a-score).",
        "",
        "Normalised per episode: 0 the best fixed-amplitude cosine at omega_n, 1 the best known on that episode. "
        f"IQM and mean over every (run, episode), with 95 % stratified-bootstrap intervals (rliable, {BOOTSTRAP['reps']} "
        f"resamples, seed {BOOTSTRAP['seed']}).", "",
        *overall(reports),
        "## Per task id", "",
    ]  # fmt: skip
    for env_id in benchmark_ids():
        default = benchmark_id(env_id).start
        for start in sorted({r.start for r in reports if r.env_id == env_id}, key=lambda s: s != default):
            lines += section(env_id, start, reports)
    page = out / "leaderboard.md"
    page.write_text("\n".join(lines).rstrip() + "\n")
    return page
