"""Write a study's best trial into task configs, keeping their comments: python scripts/apply_sweep.py STUDY_DB
CONFIG [CONFIG ...]. The top comment gains the study it came from; normalize.gamma follows hyperparams.gamma."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import optuna
import yaml


def set_key(lines: list[str], dotted: str, value) -> None:
    parts = dotted.split(".")
    section, key = (parts[0], parts[1]) if len(parts) == 2 else (None, parts[0])
    inside = section is None
    for i, line in enumerate(lines):
        if section is not None and re.match(rf"^{section}:\s*$", line):
            inside = True
            continue
        if inside and section is not None and line and not line.startswith(" "):
            break
        pattern = rf"^(\s+){key}:" if section is not None else rf"^{key}:"
        if inside and re.match(pattern, line):
            indent = re.match(r"^(\s*)", line).group(1)
            text = yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()
            lines[i] = f"{indent}{key}: {text}"
            return
    raise KeyError(f"{dotted} not in the config")


def _without_untuned_note(lines: list[str]) -> list[str]:
    """The header less its "# Not tuned: ..." paragraph (up to the first line that is not a comment)."""
    if not any(ln.startswith("# Not tuned:") for ln in lines):
        return lines
    start = next(i for i, ln in enumerate(lines) if ln.startswith("# Not tuned:"))
    end = next(i for i in range(start, len(lines)) if not lines[i].startswith("#"))
    return lines[:start] + lines[end:]


def main(db: str, configs: list[str]) -> int:
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    name = Path(db).parent.name
    best = optuna.load_study(study_name=name, storage=f"sqlite:///{Path(db).resolve()}").best_trial
    for path in map(Path, configs):
        lines = path.read_text().splitlines()
        for key, value in best.params.items():
            value = float(f"{value:.4g}") if isinstance(value, float) else value
            set_key(lines, key, value)
            if key == "hyperparams.gamma":
                set_key(lines, "normalize.gamma", value)
        lines = _without_untuned_note([ln for ln in lines if not ln.startswith(("# Tuned:", "# Searched:"))])
        first_body = next(i for i, ln in enumerate(lines) if not ln.startswith("#"))
        if best.number == 0:  # the config as given won
            note = f"# Searched: study {name} (docs/sweeps/{name}/) found nothing better than these values (trial 0)"
        else:
            note = f"# Tuned: study {name} (docs/sweeps/{name}/), best trial {best.number}, on the consistent model"
        lines.insert(first_body, note + "; they serve both models")
        path.write_text("\n".join(lines) + "\n")
        print(f"{path}: trial {best.number} {best.params}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
