"""The repository's structure, as CONTRIBUTING.md states it: every module listed once, the imports one way
(swimmer_env <- agents <- evaluation <- the CLIs), no two modules importing each other, no library module
reading sys.argv or running as a script, project imports at the top of library modules (except those that
say which optional dependency they guard)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("swimmer_env", "agents", "evaluation")
LAYER = {"swimmer_env": 0, "agents": 1, "evaluation": 2}


def _modules() -> dict[str, Path]:
    out = {}
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            parts = path.relative_to(ROOT).with_suffix("").parts
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            out[name] = path
    return out


def _imports(name: str, path: Path) -> list[tuple[str, int, bool]]:
    """(imported project module, line, inside a function) of one module."""
    tree = ast.parse(path.read_text())
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    inside = {
        id(n) for f in ast.walk(tree) if isinstance(f, ast.FunctionDef | ast.AsyncFunctionDef) for n in ast.walk(f)
    }
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*parts, base] if base else parts)
            targets = [base] if node.module else [f"{base}.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        else:
            continue
        for target in targets:
            if target.split(".")[0] in PACKAGES:
                found.append((target, node.lineno, id(node) in inside))
    return found


def _resolve(target: str, modules: dict[str, Path]) -> str:
    while target not in modules and "." in target:
        target = target.rsplit(".", 1)[0]
    return target


def test_the_contributing_layout_lists_every_module_once():
    text = (ROOT / "CONTRIBUTING.md").read_text()
    block = text.split("## Repository layout", 1)[1].split("```", 2)[1]
    listed = re.findall(r"^(\S+)", block, flags=re.M)
    if "evaluation/<name>/" in listed:  # one line for every analysis package of the registry
        from evaluation.registry import ANALYSIS_NAMES

        listed = [e for e in listed if e != "evaluation/<name>/"] + [f"evaluation/{n}/" for n in ANALYSIS_NAMES]
    for entry in listed:
        for item in entry.split():
            assert (ROOT / item).exists(), f"CONTRIBUTING.md's layout lists {item}, which does not exist"
    expected = set()
    for package in PACKAGES:
        for path in (ROOT / package).iterdir():
            if path.is_dir() and (path / "__init__.py").exists():
                expected.add(f"{package}/{path.name}/")
            elif path.suffix == ".py" and path.name != "__init__.py":
                expected.add(f"{package}/{path.name}")
    assert expected - set(listed) == set(), "modules missing from CONTRIBUTING.md's layout"


def test_imports_go_one_way_and_no_two_modules_import_each_other():
    modules = _modules()
    graph: dict[str, set[str]] = {name: set() for name in modules}
    for name, path in modules.items():
        for target, line, _ in _imports(name, path):
            target = _resolve(target, modules)
            assert LAYER[target.split(".")[0]] <= LAYER[name.split(".")[0]], f"{path}:{line} imports {target}"
            if target != name and not name.startswith(target + "."):
                graph[name].add(target)
    for name, targets in graph.items():  # no cycle through any chain of imports
        seen, stack = set(), list(targets)
        while stack:
            current = stack.pop()
            assert current != name, f"{name} imports itself through {sorted(targets)}"
            if current not in seen:
                seen.add(current)
                stack.extend(graph.get(current, ()))


def test_library_modules_import_at_the_top_and_never_read_argv():
    for name, path in _modules().items():
        source = path.read_text()
        assert "sys.argv" not in source, f"{path} reads sys.argv"
        assert '__name__ == "__main__"' not in source, f"{path} runs as a script"
        lines = source.splitlines()
        for _target, line, inside in _imports(name, path):
            if inside:
                assert "#" in lines[line - 1], (
                    f"{path}:{line}: a project import inside a function must say what it guards"
                )


def test_the_generated_sections_are_current():
    """The env ids, vehicle parameters, gaits, info keys, findings and performance tables of the README and
    docs/env.md are what `python evaluate.py sections` makes of the registries and records."""
    from evaluation.sections.page import GENERATED_FILES, SECTIONS, regenerated, sections_in

    found = set()
    for path in GENERATED_FILES:
        text = path.read_text()
        assert regenerated(text) == text, f"{path.name}: run python evaluate.py sections"
        found |= sections_in(text)
    assert found == set(SECTIONS)
    assert len((ROOT / "README.md").read_text().splitlines()) <= 250, "the README is the front door: 250 lines at most"


KERNEL_OWNERS = {"swimmer_env/batch.py", "swimmer_env/integrate.py"}
# a kernel column (state X, U, B, BDOT; parameter, mean, excitation, lane rows), a status code, or a
# private kernel or batch function, named through the kernel module or imported from it
KERNEL_INTERNAL = re.compile(
    r"\b(?:kernel|integrate)\.(?:X|U|B|BDOT|[PMEFL]_[A-Z_]+|STATUS_[A-Z_]+|_[a-z]\w*)\b"
    r"|from\s+(?:swimmer_env)?\.?integrate\s+import[^\n]*\b(?:X|U|B|BDOT|[PMEFL]_[A-Z_]+|STATUS_[A-Z_]+)\b"
    r"|\bbatch\._advance\b"
)


def test_no_kernel_column_is_named_outside_the_batch_and_the_kernel():
    """Planners, analyses and benchmarks read swimmers through SwimmerBatch's named methods (x, u, b, bdot,
    valid, snapshot, copy_swimmers, ...), never through the kernel's column indices or private functions.
    The kernel's own tests (tests/) inspect its layout and are the exception."""
    files = [*ROOT.glob("*.py"), *(p for d in (*PACKAGES, "benchmarks") for p in (ROOT / d).rglob("*.py"))]
    leaks = [
        f"{path.relative_to(ROOT)}:{text[: m.start()].count(chr(10)) + 1}: {m.group(0)}"
        for path in files
        if path.relative_to(ROOT).as_posix() not in KERNEL_OWNERS
        for text in [path.read_text()]
        for m in KERNEL_INTERNAL.finditer(text)
    ]
    assert not leaks, "kernel internals named outside swimmer_env/batch.py and integrate.py:\n" + "\n".join(leaks)


SHARED_EVALUATION_MODULES = {"__init__", "arguments", "claims", "plots", "provenance", "registry"}
ANALYSIS_STEPS = {"compute", "records", "page"}  # what an analysis has beside its command, by step


def test_every_analysis_is_one_registered_package_of_the_same_shape():
    """evaluation/ holds the shared modules and one package per analysis; each package is one registry entry
    and has a command module exposing add_arguments(parser) and run(args), plus only the protocol's steps."""
    import importlib
    import inspect

    from evaluation.registry import ANALYSIS_NAMES

    root = ROOT / "evaluation"
    flat = {p.stem for p in root.glob("*.py")}
    assert flat == SHARED_EVALUATION_MODULES, f"modules outside an analysis package: {flat - SHARED_EVALUATION_MODULES}"
    packages = {p.parent.name for p in root.glob("*/__init__.py")}
    assert packages == set(ANALYSIS_NAMES), f"unregistered: {packages - set(ANALYSIS_NAMES)}"
    for name in ANALYSIS_NAMES:
        modules = {p.stem for p in (root / name).glob("*.py")} - {"__init__"}
        assert "command" in modules and modules - {"command"} <= ANALYSIS_STEPS, f"evaluation/{name}: {modules}"
        command = importlib.import_module(f"evaluation.{name}.command")
        assert list(inspect.signature(command.add_arguments).parameters) == ["parser"], name
        assert list(inspect.signature(command.run).parameters) == ["args"], name


def test_every_evaluation_package_says_what_it_computes():
    """Each package under evaluation/ opens with a docstring whose first line says what it computes, and no
    command module says only that it holds "its arguments and its run"."""
    for package in sorted(p for p in (ROOT / "evaluation").iterdir() if (p / "__init__.py").exists()):
        doc = ast.get_docstring(ast.parse((package / "__init__.py").read_text()))
        assert doc and len(doc.splitlines()[0]) > 20, f"evaluation/{package.name}/__init__.py has no docstring"
        command = package / "command.py"
        if command.exists():
            assert "its arguments and its run" not in command.read_text(), f"{command}: say what it answers"
