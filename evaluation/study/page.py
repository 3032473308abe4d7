"""``evaluate.py study``: the best trials of an Optuna study as a table, the optimization history and
parameter importances as PNGs, and the best trial's resolved config, ready for ``train.py --config``."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import yaml

from evaluation.plots import plt, save


def _objective_label(study) -> str:
    return study.user_attrs.get("objective_label", "mean eval return")


def _minimizes(study) -> bool:
    return study.direction.name == "MINIMIZE"


def _trials_table(study, name: str, trials, complete, states: dict[str, int], top: int) -> str:
    better = "lower" if _minimizes(study) else "higher"
    lines = [
        f"# Study `{name}`",
        "",
        f"Trials: {len(trials)} ({', '.join(f'{k.lower()} {v}' for k, v in sorted(states.items()))}); "
        f"requested: {study.user_attrs.get('requested_trials', '?')}. Objective: {_objective_label(study)} "
        f"({better} is better).",
        "",
        f"| rank | trial | {_objective_label(study)} | parameters | run directory |",
        "|---|---|---|---|---|",
    ]
    for rank, t in enumerate(complete[:top], 1):
        params = ", ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}" for k, v in t.params.items())
        value = f"{t.value:.2f}"
        if "reached" in t.user_attrs:  # time-to-solve trials
            value += f" ({'reached' if t.user_attrs['reached'] else 'not reached'}, {t.user_attrs['timesteps']} steps)"
        lines.append(f"| {rank} | {t.number} | {value} | {params} | {t.user_attrs.get('run_dir', '')} |")
    return "\n".join(lines) + "\n"


def _plot_history(path: Path, name: str, study, trials) -> None:
    fig, ax = plt.subplots(figsize=(7, 4))
    numbers = [t.number for t in trials if t.state.name == "COMPLETE"]
    values = [t.value for t in trials if t.state.name == "COMPLETE"]
    ax.plot(numbers, values, "o", label="completed trial")
    pick = min if _minimizes(study) else max
    best, running = [], None
    for v in values:
        running = v if running is None else pick(running, v)
        best.append(running)
    ax.plot(numbers, best, "-", label="best so far")
    ax.set(xlabel="trial number", ylabel=_objective_label(study), title=f"Optimization history: {name}")
    ax.legend()
    save(fig, path)


def _plot_importances(path: Path, name: str, study, complete) -> dict:
    import optuna

    fig, ax = plt.subplots(figsize=(7, 4))
    importances, note = {}, "importances need >= 2 completed trials with varied parameters"
    if len(complete) >= 2 and complete[0].params:
        try:
            importances = optuna.importance.get_param_importances(study)
        except (RuntimeError, ValueError) as error:  # e.g. parameters that never varied
            note = f"importances unavailable: {error}"
    if importances:
        names = list(importances)[::-1]
        ax.barh(names, [importances[n] for n in names])
    else:
        ax.text(0.5, 0.5, note, ha="center", transform=ax.transAxes, fontsize=8)
    ax.set(xlabel="importance (fANOVA)", title=f"Parameter importances: {name}")
    save(fig, path)
    return importances


def _best_config(out: Path, best) -> None:
    run_dir = best.user_attrs.get("run_dir")
    # one run directory per trial, or one per seed of a multi-seed (time-to-solve) trial
    candidates = [Path(run_dir) / "config.yaml", *sorted(Path(run_dir).glob("seed*/config.yaml"))] if run_dir else []
    config_path = next((c for c in candidates if c.is_file()), None)
    if config_path:
        (out / "best_config.yaml").write_text(config_path.read_text())
    else:
        (out / "best_config.yaml").write_text(yaml.safe_dump({"params": best.params}))


def report_study(storage: str, name: str, out: Path, top: int = 10) -> dict:
    import optuna

    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    study = optuna.load_study(study_name=name, storage=storage)
    out.mkdir(parents=True, exist_ok=True)
    trials = study.get_trials(deepcopy=False)
    states: dict[str, int] = {}
    for t in trials:
        states[t.state.name] = states.get(t.state.name, 0) + 1
    complete = sorted(
        (t for t in trials if t.state.name == "COMPLETE"), key=lambda t: t.value, reverse=not _minimizes(study)
    )
    (out / "trials.md").write_text(_trials_table(study, name, trials, complete, states, top))
    _plot_history(out / "history.png", name, study, trials)
    importances = _plot_importances(out / "importances.png", name, study, complete)
    summary = {
        "study": name,
        "states": states,
        "objective": study.user_attrs.get("objective", "return"),
        "direction": study.direction.name.lower(),
        "best_value": complete[0].value if complete else None,
        "importances": importances,
    }
    if "commit" in study.user_attrs:  # studies before the attribute was kept have none
        summary["commit"] = study.user_attrs["commit"]
    first = trials[0] if trials else None  # a sweep's first trial is the config as given (train.py sweep)
    if first is not None and first.state.name == "COMPLETE":
        summary["first_trial_value"] = first.value
    summary["trials"] = len(trials)
    if complete:
        _best_config(out, complete[0])
        summary["best_trial"] = complete[0].number
        summary["best_params"] = complete[0].params
        summary["complete_params"] = [{"trial": t.number, "value": t.value, "params": t.params} for t in complete]
    (out / "study.json").write_text(json.dumps(summary, indent=2, default=str))
    return summary
