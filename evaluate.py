#!/usr/bin/env python
"""Evaluation entry point (works from any working directory).

python evaluate.py reproduce --out docs/reproduction [--coarse]
python evaluate.py energy --out docs/energy
python evaluate.py compare RUN_DIR... [--episodes N] [--out DIR]
python evaluate.py sweep --grid NAME=START:STOP:COUNT ... [--gait cosine|bangbang|RUN_DIR]
python evaluate.py optimize | pareto | optima | pages | readme | study ...
python evaluate.py designs RUN_DIR... [--points 5] [--out DIR]
python evaluate.py codesign [--objective speed|cot] [--model printed|consistent] [--storage URL]
python evaluate.py robustness RUN_DIR... [--episodes 3] [--out DIR]
python evaluate.py video RUN_DIR... [--baselines cosine,bangbang] --out FILE.gif|.mp4
python evaluate.py tasks [--trained trained/tasks] [--out docs] [--model printed|consistent]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the evaluation package beside this file

from agents.gaits import DIRECT_FAMILIES
from swimmer_env.core import DEFAULT_EPISODE_PERIODS
from swimmer_env.models import model_names, models

# Each handler imports its own analysis inside the function: most need the train extra (SB3, torch, Optuna)
# and take seconds to import, while --help and the environment-only commands need neither.


def _error(message: str) -> int:
    print(f"error: {message}", file=sys.stderr)
    return 2


def reproduce(args: argparse.Namespace) -> int:
    from evaluation.reproduce.compute import COARSE_RATIOS, DEFAULT_RATIOS, run_reproduction

    ratios, periods = (COARSE_RATIOS, 20) if args.coarse else (DEFAULT_RATIOS, 40)
    result = run_reproduction(args.out, ratios, periods, plots=not args.no_plots)
    for model, record in result["models"].items():
        for claim in record["claims"]:
            print(
                f"- [{model}] {claim['statement']}: paper {claim['reference']} | {claim['value']} | {claim['verdict']}"
            )
    print(f"wrote {args.out}/reproduction.md, reproduction.json and plots")
    return 0


def energy(args: argparse.Namespace) -> int:
    from evaluation.energy.compute import run_energy

    result = run_energy(args.out)
    for row in result["audit_closure"]:
        print(
            f"- audit, {row['model']}, {row['substeps']} sub-steps: residual / int |psi bdot| = {row['relative_to_input']:.3g}"
        )
    print(f"wrote {args.out}/energy.json, power_channels.png and {args.out.with_suffix('.md')}")
    return 0


def consistent(args: argparse.Namespace) -> int:
    from evaluation.consistent.page import write_consistent_page

    try:
        claims = write_consistent_page(args.out, args.printed_benchmark, args.printed_pareto)
    except FileNotFoundError as error:
        return _error(f"{error.filename}: missing; run the commands listed in evaluation/consistent_page.py first")
    for claim in claims:
        print(f"- {claim.statement}: {claim.value} ({claim.comparison}): {claim.verdict}")
    print(f"wrote {args.out.with_suffix('.md')} and {args.out}/targets.json")
    return 0


def sweep(args: argparse.Namespace) -> int:
    from evaluation.sweep import parse_grid, run_sweep

    try:
        grids = [parse_grid(g) for g in args.grid]
        if args.periods < 2:
            raise ValueError("--periods must be >= 2")
        result = run_sweep(grids, args.gait, args.periods, out=args.out, hull=not args.hull_off, model=args.model)
    except (ValueError, FileNotFoundError) as error:
        return _error(str(error))
    rows = [r for r in result["rows"] if r["mean_speed"] is not None]
    best = max(rows, key=lambda r: r["mean_speed"], default=None)
    print(f"{result['points']} points in {result['wall_clock_s']:.1f} s ({result['points_per_s']:.0f} points/s)")
    if best:
        print("fastest point:", {k: v for k, v in best.items() if k != "valid"})
    print(f"wrote {args.out}/sweep.csv, sweep.json and plots")
    return 0


def optimize(args: argparse.Namespace) -> int:
    from evaluation.optimize.command import run_optimize_command

    return run_optimize_command(args)


def pareto(args: argparse.Namespace) -> int:
    from evaluation.pareto.command import run_pareto_command

    try:
        return run_pareto_command(args)
    except (ValueError, FileNotFoundError) as error:
        return _error(str(error))


def study(args: argparse.Namespace) -> int:
    from evaluation.study import report_study

    out = args.out or Path("runs/studies") / args.study / "report"
    try:
        summary = report_study(args.storage, args.study, out, args.top)
    except KeyError:
        return _error(f"no study {args.study!r} in {args.storage}")
    print((out / "trials.md").read_text())
    print(f"best trial {summary.get('best_trial')}: {summary.get('best_params')}")
    print(f"wrote {out}/trials.md, history.png, importances.png, best_config.yaml")
    return 0


def compare(args: argparse.Namespace) -> int:
    from evaluation.compare.compute import run_compare

    if args.episodes < 1:
        return _error("--episodes must be >= 1")
    try:
        return run_compare(args.runs, args.episodes, args.out, args.seed, args.model_file, args.periods)
    except (ValueError, FileNotFoundError) as error:
        return _error(str(error))


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    rep = sub.add_parser("reproduce", help="reproduce the paper's escape manoeuvre and pulsed-swimming sweep")
    rep.add_argument("--out", required=True, type=Path)
    rep.add_argument("--coarse", action="store_true", help="4 frequency ratios, 20 periods (a quick check)")
    rep.add_argument("--no-plots", action="store_true")
    rep.set_defaults(handler=reproduce)

    ene = sub.add_parser("energy", help="the energy audit of both models and where the printed surplus comes from")
    ene.add_argument("--out", type=Path, default=Path("docs/energy"), help="folder; the page goes to <out>.md")
    ene.set_defaults(handler=energy)

    con = sub.add_parser("consistent", help="docs/consistent.md from the consistent model's compare, optimize, pareto")
    con.add_argument(
        "--out", type=Path, default=Path("docs/consistent"), help="their folder; the page goes to <out>.md"
    )
    con.add_argument("--printed-benchmark", type=Path, default=Path("docs/benchmark"))
    con.add_argument("--printed-pareto", type=Path, default=Path("docs/optimality/pareto"))
    con.set_defaults(handler=consistent)

    cmp_ = sub.add_parser("compare", help="compare trained runs with the baselines, on each run's vehicle")
    cmp_.add_argument("runs", nargs="*", type=Path, help="run directories (model.zip, config.yaml, vecnormalize.pkl)")
    cmp_.add_argument("--episodes", type=int, default=5, help="episodes (seeds) per policy")
    cmp_.add_argument("--out", type=Path, default=Path("runs/compare"))
    cmp_.add_argument("--seed", type=int, default=1000, help="first evaluation seed")
    cmp_.add_argument("--model-file", default="model.zip", help="the SB3 model file inside each run directory")
    _periods_argument(cmp_, per_run=True)
    cmp_.set_defaults(handler=compare)

    swp = sub.add_parser("sweep", help="design-space sweep of a gait, run as one batch")
    swp.add_argument(
        "--grid", action="append", required=True, metavar="NAME=START:STOP:COUNT", help="a swept parameter"
    )
    swp.add_argument("--gait", default="cosine", help="cosine | bangbang | RUN_DIR (a trained policy)")
    swp.add_argument(
        "--periods",
        type=int,
        default=DEFAULT_EPISODE_PERIODS,
        help="natural periods per run (measured over the second half)",
    )
    swp.add_argument("--hull-off", action="store_true", help="the paper's free reading (no hull)")
    _model_argument(swp)
    swp.add_argument("--out", type=Path, default=Path("runs/sweep"))
    swp.set_defaults(handler=sweep)

    _optimize_parsers(sub)
    _design_parsers(sub)
    _tasks_parser(sub)

    stu = sub.add_parser("study", help="report an Optuna study (train.py sweep / seeds)")
    stu.add_argument("--storage", required=True, help="SQLAlchemy URL, e.g. sqlite:///runs/studies/NAME/study.db")
    stu.add_argument("--study", required=True)
    stu.add_argument("--out", type=Path, default=None)
    stu.add_argument("--top", type=int, default=10)
    stu.set_defaults(handler=study)
    return parser


def designs(args: argparse.Namespace) -> int:
    from evaluation.designs.command import run_designs_command

    return run_designs_command(args)


def codesign(args: argparse.Namespace) -> int:
    from evaluation.codesign.command import run_codesign_command

    return run_codesign_command(args)


def _codesign_parser(sub) -> None:
    cod = sub.add_parser("codesign", help="choose the vehicle (exit_area, b0) and its gait together (Optuna CMA-ES)")
    cod.add_argument("--objective", choices=["speed", "cot"], default="speed", help="maximise speed, or minimise COT")
    cod.add_argument("--speed-floor", type=float, help="cot: the least mean u (default: the paper vehicle's cosine)")
    cod.add_argument("--trials", type=int, default=480, help="trials per search (co-design; the paper's vehicle)")
    cod.add_argument("--popsize", type=int, default=16, help="CMA-ES population, run as one batch")
    cod.add_argument("--harmonics", type=int, default=2, help="Fourier harmonics of the gait")
    cod.add_argument("--seed", type=int, default=0)
    cod.add_argument(
        "--storage", help="SQLAlchemy URL (default: sqlite:///<out>/codesign.db); PostgreSQL for many machines"
    )
    cod.add_argument("--study", help="study name (default: codesign-<model>-<objective>)")
    cod.add_argument("--out", type=Path, default=Path("runs/codesign"))
    _model_argument(cod)
    _periods_argument(cod)
    cod.set_defaults(handler=codesign)


def robustness(args: argparse.Namespace) -> int:
    from evaluation.robustness import run_robustness, write_report

    if args.episodes < 1:
        return _error("--episodes must be >= 1")
    try:
        report = run_robustness(args.runs, list(range(args.seed, args.seed + args.episodes)))
    except (ValueError, FileNotFoundError) as error:
        return _error(str(error))
    write_report(args.out, report, args.command_line)
    print((args.out / "robustness.md").read_text())
    return 0


def video(args: argparse.Namespace) -> int:
    from evaluation.video import frames, lanes, write

    baselines = [b for b in args.baselines.split(",") if b]
    try:
        recorded = lanes(args.runs, baselines, args.periods)
        write(args.out, frames(recorded), args.fps)
    except (ValueError, FileNotFoundError, ImportError) as error:
        return _error(str(error))
    print(f"wrote {args.out} ({args.out.stat().st_size / 1e6:.2f} MB, {len(recorded)} lanes)")
    return 0


def _design_parsers(sub) -> None:
    _codesign_parser(sub)
    vid = sub.add_parser("video", help="runs and baselines swimming the same episode in stacked lanes (GIF or MP4)")
    vid.add_argument("runs", nargs="*", type=Path, help="run directories")
    vid.add_argument("--baselines", default="cosine,bangbang", help="comma-separated: cosine, bangbang (or empty)")
    vid.add_argument("--periods", type=_periods, default=8, help="natural periods to film (default 8)")
    vid.add_argument("--fps", type=int, default=16, help="frames per second (16: one natural period per second)")
    vid.add_argument(
        "--out", type=Path, default=Path("runs/video.gif"), help="FILE.gif (Pillow) or FILE.mp4 ([video] extra)"
    )
    vid.set_defaults(handler=video)
    rob = sub.add_parser("robustness", help="policies under sensor noise, actuator delay and a size sensor only")
    rob.add_argument("runs", nargs="*", type=Path, help="run directories (the baselines are always included)")
    rob.add_argument("--episodes", type=int, default=3, help="evaluation seeds per policy and condition")
    rob.add_argument("--seed", type=int, default=1000)
    rob.add_argument("--out", type=Path, default=Path("runs/robustness"))
    rob.set_defaults(handler=robustness)
    des = sub.add_parser("designs", help="trained runs on a grid of vehicles against each one's direct optimum")
    des.add_argument("runs", nargs="+", type=Path, help="run directories (one design-randomised run at least)")
    des.add_argument("--points", type=int, default=5, help="grid points per randomised field (two fields)")
    des.add_argument("--off-grid", type=int, default=5, help="vehicles drawn inside the ranges, off the grid")
    des.add_argument("--episodes", type=int, default=3, help="evaluation seeds per run and design")
    des.add_argument("--seed", type=int, default=1000, help="first evaluation seed")
    des.add_argument("--harmonics", type=int, default=3, help="Fourier harmonics of the direct optimum")
    des.add_argument("--size", type=int, default=24, help="differential-evolution population per design")
    des.add_argument("--generations", type=int, default=40)
    des.add_argument("--generalist", help="the group judged against the targets (default: the first observing one)")
    des.add_argument("--model-file", default="model.zip", help="the SB3 model file inside each run directory")
    des.add_argument("--out", type=Path, default=Path("runs/designs"))
    _periods_argument(des)
    des.set_defaults(handler=designs)


def _model_argument(parser: argparse.ArgumentParser) -> None:
    choices = ", ".join(f"{m.name}: {m.description}" for m in models())
    parser.add_argument("--model", choices=model_names(), default="printed", help=f"the physics model ({choices})")


def _periods(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer; allowed: an integer >= 2") from None
    if value < 2:
        raise argparse.ArgumentTypeError(f"{value} is too few; allowed: an integer >= 2")
    return value


def _periods_argument(parser: argparse.ArgumentParser, per_run: bool = False) -> None:
    """--periods; with ``per_run`` its default is each run's env id's episode (32 periods for v0, 64 for v1)."""
    default = "each run's env id's episode: 32 for v0, 64 for v1" if per_run else DEFAULT_EPISODE_PERIODS
    parser.add_argument(
        "--periods",
        type=_periods,
        default=None if per_run else DEFAULT_EPISODE_PERIODS,
        help=f"natural periods per run, measured over the second half (default {default})",
    )


def optima(args: argparse.Namespace) -> int:
    from evaluation.direct_optima import write_optima

    document = write_optima(args.out)
    for entry in document["optima"]:
        o = entry["optimum"]
        print(f"- {entry['vehicle']['params']['model']}: {o['speed']:.4f} ({o['family']}, {o['source']})")
    print(f"wrote {args.out}")
    return 0


def pages(args: argparse.Namespace) -> int:
    """Regenerate pages from the committed results beside them (no simulation)."""
    from evaluation.design_page import write_design_page
    from evaluation.performance import write_page as write_performance_page
    from evaluation.robustness import write_page as write_robustness_page
    from evaluation.time_to_solve import write_page as write_time_to_solve_page

    docs = Path(__file__).resolve().parent / "docs"
    writers = {
        "design": lambda: write_design_page(docs / "design", docs / "design.md"),
        "robustness": lambda: write_robustness_page(docs / "robustness", docs / "robustness.md"),
        "time_to_solve": lambda: write_time_to_solve_page(docs / "time_to_solve", docs / "time_to_solve.md"),
        "performance": lambda: write_performance_page(docs, docs / "performance.md"),
    }
    for name in writers if args.page == "all" else [args.page]:
        writers[name]()
        print(f"wrote docs/{name}.md")
    return 0


PAGES = ("design", "robustness", "time_to_solve", "performance")


def findings(args: argparse.Namespace) -> int:
    from evaluation.findings import summary_lines, write_findings

    records = write_findings()
    print("\n".join(summary_lines(records)))
    print(f"wrote docs/findings.md and docs/findings.json ({len(records)} records)")
    return 0


def readme(args: argparse.Namespace) -> int:
    from agents.zoo import write_zoo_file
    from evaluation.readme import write_readme

    changed = write_readme()
    print("README.md, docs/env.md: generated sections " + ("rewritten" if changed else "already current"))
    print("configs/zoo/ppo.yml: " + ("rewritten" if write_zoo_file() else "already current"))
    return 0


def _optimize_parsers(sub) -> None:
    from agents.optima import OPTIMA_FILE

    opt = sub.add_parser("optimize", help="direct optimization of the excitation (no RL)")
    opt.add_argument("--family", choices=[*DIRECT_FAMILIES, "all"], default="all", help="a direct gait family")
    opt.add_argument("--objective", choices=["speed", "weighted"], default="speed")
    opt.add_argument(
        "--energy-cost-weight", type=float, default=None, help="energy_cost_weight of 'weighted' (default: the model's)"
    )
    opt.add_argument("--harmonics", type=int, default=3)
    opt.add_argument("--restarts", type=int, default=3)
    opt.add_argument("--maxiter", type=int, default=60, help="differential-evolution generations per restart")
    opt.add_argument("--popsize", type=int, default=10)
    opt.add_argument("--phases", type=int, default=144, help="bang-bang phase grid points")
    opt.add_argument("--coarse", action="store_true", help="a quick preview (1 restart, few generations, coarse grid)")
    opt.add_argument("--out", type=Path, default=Path("runs/optimize"))
    _model_argument(opt)
    _periods_argument(opt)
    opt.set_defaults(handler=optimize)

    par = sub.add_parser("pareto", help="speed against cost of transport of every gait family")
    par.add_argument("runs", nargs="*", type=Path, help="trained run directories (learned agents)")
    par.add_argument(
        "--energy-cost-weights",
        default="0,100,200,300,450,700",
        help="energy_cost_weight values for the direct optimizer",
    )
    par.add_argument("--coarse", action="store_true")
    par.add_argument("--out", type=Path, default=Path("runs/pareto"))
    _model_argument(par)
    _periods_argument(par)
    par.set_defaults(handler=pareto)

    fnd = sub.add_parser("findings", help="docs/findings.md and findings.json: the answer, from the committed results")
    fnd.set_defaults(handler=findings)

    rdm = sub.add_parser(
        "readme", help="rewrite the README's generated tables and configs/zoo/ppo.yml from the registries and configs"
    )
    rdm.set_defaults(handler=readme)

    pag = sub.add_parser(
        "pages", help="regenerate docs/design.md, robustness.md, time_to_solve.md, performance.md from their data"
    )
    pag.add_argument("page", choices=[*PAGES, "all"], nargs="?", default="all")
    pag.set_defaults(handler=pages)

    opa = sub.add_parser(
        "optima", help="the committed direct optima (docs/direct_optima.json) from docs/**/optimize.json"
    )
    opa.add_argument("--out", type=Path, default=OPTIMA_FILE)
    opa.set_defaults(handler=optima)


def tasks(args: argparse.Namespace) -> int:
    from evaluation.tasks.command import run_tasks_command

    return run_tasks_command(args)


def _tasks_parser(sub) -> None:
    tsk = sub.add_parser("tasks", help="track, sprint and stop: baselines, MPPI, the open-loop bound, learned runs")
    tsk.add_argument(
        "--trained", type=Path, default=Path("trained/tasks"), help="folder of <model>_<task>_<algo>/seed*"
    )
    tsk.add_argument("--out", type=Path, default=Path("docs"))
    tsk.add_argument("--model", choices=model_names(), help="one physics model (default: every one)")
    tsk.add_argument("--quick", action="store_true", help="a small MPPI and open-loop optimizer, for tests")
    tsk.add_argument("--no-plots", action="store_true")
    tsk.set_defaults(handler=tasks)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = _parser().parse_args(argv)
    args.command_line = " ".join(["python evaluate.py", *argv])  # recorded in the reports that say how they were made
    return args.handler(args)


if __name__ == "__main__":
    sys.exit(main())
