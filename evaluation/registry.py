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
    answers: str  # the question it answers (the README's command table)
    page: str | None  # the page its results appear on, relative to the repository root (None: many)


ANALYSES: tuple[Analysis, ...] = (
    Analysis(
        "reproduce",
        "reproduce the paper's escape manoeuvre and pulsed-swimming sweep",
        "does the model reproduce the paper's figures?",
        "docs/reproduction/reproduction.md",
    ),
    Analysis(
        "energy",
        "the energy audit of both models and where the printed surplus comes from",
        "does every joule add up, and where does the printed model create energy?",
        "docs/energy.md",
    ),
    Analysis(
        "consistent",
        "docs/consistent.md from the consistent model's compare, optimize, pareto",
        "do the learned gaits still win under energy-consistent physics?",
        "docs/consistent.md",
    ),
    Analysis(
        "compare",
        "compare trained runs with the baselines, on each run's vehicle",
        "how fast and how efficient is a trained run against the cosine and bang-bang?",
        "docs/benchmark.md",
    ),
    Analysis(
        "sweep",
        "design-space sweep of a gait, run as one batch",
        "how does a gait's speed change over the vehicle's parameters?",
        "docs/sweep.md",
    ),
    Analysis(
        "optimize",
        "direct optimization of the excitation (no RL)",
        "what is the fastest open-loop gait of each family?",
        "docs/optimality.md",
    ),
    Analysis(
        "pareto",
        "speed against cost of transport of every gait family",
        "which gaits are both fast and cheap?",
        "docs/optimality.md",
    ),
    Analysis(
        "direct_optima",
        "the fastest open-loop gait per vehicle (docs/direct_optima.json) from docs/**/optimize.json",
        "what is the best known open-loop speed of each vehicle?",
        "docs/training.md",
    ),
    Analysis(
        "codesign",
        "choose the vehicle (exit_area, b0) and its gait together (Optuna CMA-ES)",
        "which vehicle and gait, chosen together, swim best?",
        "docs/design.md",
    ),
    Analysis(
        "generalist",
        "how close one policy trained over many vehicles comes to each vehicle's direct optimum",
        "does one policy serve many vehicles?",
        "docs/design.md",
    ),
    Analysis(
        "design",
        "docs/design.md: the design generalist and the co-design, from their records",
        "(the design page from the two above)",
        "docs/design.md",
    ),
    Analysis(
        "robustness",
        "policies under sensor noise, actuator delay and a size sensor only",
        "does a policy survive noisy, late or missing sensors?",
        "docs/robustness.md",
    ),
    Analysis(
        "video",
        "runs and baselines swimming the same episode in stacked lanes (GIF or MP4)",
        "what does a gait look like?",
        "docs/media/swim.gif",
    ),
    Analysis(
        "tasks",
        "the feedback tasks (swimmer_env.tasks): baselines, tuned MPPI, hindsight bounds, learned runs",
        "where does feedback pay, and how far are PPO and SAC from the planner?",
        "docs/tasks.md",
    ),
    Analysis(
        "references",
        "the benchmark's references: per task id and episode, the fixed cosine and the best known",
        "what do 0 and 1 of the normalised score mean on each episode?",
        "docs/tasks.md",
    ),
    Analysis(
        "score",
        "score a policy (module:function, a run directory or model.zip) on a task id",
        "how does my policy score, with a confidence interval?",
        "docs/tasks.md",
    ),
    Analysis(
        "leaderboard",
        "docs/leaderboard.md and its performance profile from the committed score reports",
        "which policy ranks first on each task id?",
        "docs/leaderboard.md",
    ),
    Analysis(
        "time_to_solve",
        "docs/time_to_solve.md from its committed records",
        "how long does training take to reach 0.98 of the optimum?",
        "docs/time_to_solve.md",
    ),
    Analysis(
        "performance",
        "docs/performance.md from what the benchmarks recorded",
        "how fast is the engine against Gymnasium's own envs?",
        "docs/performance.md",
    ),
    Analysis(
        "study",
        "report an Optuna study (train.py sweep / seeds)",
        "which hyperparameters won a study, and which mattered?",
        "docs/sweeps.md",
    ),
    Analysis(
        "findings",
        "docs/findings.md and findings.json: the answer, from the committed results",
        "what is the answer, with every verdict computed?",
        "docs/findings.md",
    ),
    Analysis(
        "pages",
        "regenerate every page made from committed data alone (design, robustness, ..., the sections)",
        "(every page above that needs no new measurement)",
        None,
    ),
    Analysis(
        "sections",
        "the generated sections of README.md, docs/env.md, CONTRIBUTING.md and configs/zoo/ppo.yml",
        "(the tables of this page and docs/env.md, from the registries)",
        "docs/env.md",
    ),
)
ANALYSIS_NAMES = tuple(a.name for a in ANALYSES)
