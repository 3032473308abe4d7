"""The analyses of ``evaluate.py``: one entry each, in the order ``--help`` lists them. An entry's name is its
package ``evaluation/<name>/`` and its command; the package's ``command`` module gives its arguments
(``add_arguments(parser)``) and runs it (``run(args) -> int``). A new analysis is one folder and one line
here; a test checks that every package is listed and has the same shape."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Analysis:
    name: str  # the package under evaluation/ and the evaluate.py command
    help: str  # one line for evaluate.py --help


ANALYSES: tuple[Analysis, ...] = (
    Analysis("reproduce", "reproduce the paper's escape manoeuvre and pulsed-swimming sweep"),
    Analysis("energy", "the energy audit of both models and where the printed surplus comes from"),
    Analysis("consistent", "docs/consistent.md from the consistent model's compare, optimize, pareto"),
    Analysis("compare", "compare trained runs with the baselines, on each run's vehicle"),
    Analysis("sweep", "design-space sweep of a gait, run as one batch"),
    Analysis("optimize", "direct optimization of the excitation (no RL)"),
    Analysis("pareto", "speed against cost of transport of every gait family"),
    Analysis("optima", "the committed direct optima (docs/direct_optima.json) from docs/**/optimize.json"),
    Analysis("codesign", "choose the vehicle (exit_area, b0) and its gait together (Optuna CMA-ES)"),
    Analysis("designs", "trained runs on a grid of vehicles against each one's direct optimum"),
    Analysis("design", "docs/design.md: the design generalist and the co-design, from their records"),
    Analysis("robustness", "policies under sensor noise, actuator delay and a size sensor only"),
    Analysis("video", "runs and baselines swimming the same episode in stacked lanes (GIF or MP4)"),
    Analysis("tasks", "the feedback tasks (swimmer_env.tasks): baselines, tuned MPPI, hindsight bounds, learned runs"),
    Analysis("references", "the benchmark's references: per task id and episode, the fixed cosine and the best known"),
    Analysis("score", "score a policy (module:function, a run directory or model.zip) on a task id"),
    Analysis("leaderboard", "docs/leaderboard.md and its performance profile from the committed score reports"),
    Analysis("time_to_solve", "docs/time_to_solve.md from its committed records"),
    Analysis("performance", "docs/performance.md from what the benchmarks recorded"),
    Analysis("study", "report an Optuna study (train.py sweep / seeds)"),
    Analysis("findings", "docs/findings.md and findings.json: the answer, from the committed results"),
    Analysis("pages", "regenerate docs/design.md, robustness.md, time_to_solve.md, performance.md from their data"),
    Analysis("readme", "rewrite the README's generated tables and configs/zoo/ppo.yml from the registries and configs"),
)
ANALYSIS_NAMES = tuple(a.name for a in ANALYSES)
