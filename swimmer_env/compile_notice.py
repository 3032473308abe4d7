"""The line a user reads while the physics kernel compiles: on stderr, once per process, what is compiling,
how long it took on this machine the last time (recorded beside numba's cache) and where numba caches it.
A numba event listener: it costs nothing on the step path (numba reports compilations, not calls) and says
nothing when the kernel comes from the cache."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Any

from numba.core import event

RECORD_NAME = "swimmer_env_compile_seconds.json"  # {kernel label: seconds of its last compile here}
FIRST_COMPILE_HINT = "about 10 s on 2 cores"  # benchmarks/cold_start.py measures it


def _cache_path(dispatcher: Any) -> Path | None:
    path = getattr(getattr(dispatcher, "_cache", None), "_cache_path", None)
    return None if path is None else Path(path)


def _recorded(path: Path | None) -> dict[str, float]:
    try:
        return json.loads((path / RECORD_NAME).read_text()) if path is not None else {}
    except (OSError, ValueError):
        return {}


class CompileNotice(event.Listener):
    """Listens to numba's compilations; ``kernels`` maps a kernel's dispatcher to its label."""

    def __init__(self) -> None:
        self.kernels: dict[Any, str] = {}
        self.said = False
        self.started: dict[int, float] = {}

    def on_start(self, ev: event.Event) -> None:
        dispatcher = ev.data.get("dispatcher")
        label = self.kernels.get(dispatcher)
        if label is None:
            return
        self.started[id(dispatcher)] = time.perf_counter()
        if self.said:
            return
        self.said = True
        path = _cache_path(dispatcher)
        last = _recorded(path).get(label)
        took = f"it took {last:.0f} s here last time" if last is not None else FIRST_COMPILE_HINT
        where = f"cached in {path}" if path is not None else "not cached"
        print(f"swimmer_env: compiling the physics kernel ({label}) for this machine, once ({took}); {where}",
              file=sys.stderr, flush=True)  # fmt: skip

    def on_end(self, ev: event.Event) -> None:
        dispatcher = ev.data.get("dispatcher")
        started = self.started.pop(id(dispatcher), None)
        path = _cache_path(dispatcher)
        if started is None or path is None:
            return
        record = {**_recorded(path), self.kernels[dispatcher]: round(time.perf_counter() - started, 1)}
        try:  # numba makes the folder when it saves, after this event
            path.mkdir(parents=True, exist_ok=True)
            (path / RECORD_NAME).write_text(json.dumps(record, indent=1) + "\n")
        except OSError:  # a read-only cache: numba then keeps nothing either
            pass


NOTICE = CompileNotice()
event.register("numba:compile", NOTICE)
