"""Whether the compiler vectorized the lane kernel: the packed-double instructions (``v...pd`` on 256-bit
``ymm`` or 512-bit ``zmm`` registers) in the machine code of each info level's chunk function, where the
event-free RK4 step of 32 swimmers side by side (the kernel's ``_rk4_lanes``) is inlined. A kernel whose lane
loop is not vectorized has next to none.

    python benchmarks/vectorized.py

numba keeps no machine code for functions it loads from its on-disk cache, so this compiles the kernel
afresh in a temporary cache folder (about a minute per level).
"""

from __future__ import annotations

import os
import re
import sys
import tempfile
from pathlib import Path

os.environ["NUMBA_CACHE_DIR"] = tempfile.mkdtemp(prefix="swimmer-numba-")  # before numba is imported
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from swimmer_env import integrate as kernel
from swimmer_env.params import SwimmerParams
from swimmer_env.quantities import INFO_LEVELS


def packed_double_instructions(level: int) -> dict[str, int]:
    n = 8
    state = np.tile([0.0, 0.0, 0.21, 0.0], (n, 1))
    table = np.tile(kernel.params_row(SwimmerParams()), (n, 1))
    means, touched, status = np.zeros((n, kernel.N_MEANS)), np.zeros(n, bool), np.zeros(n, np.int64)
    kernel.advance(
        state, np.zeros(n, bool), np.zeros(n), table, np.zeros((n, 4)), 0.39, 8, means, touched, status, level=level
    )
    chunk, _ = kernel.level_kernels(level)  # the level's own compilation of the chunk function
    asm = "".join(chunk.inspect_asm().values())
    return {width: len(re.findall(rf"\bv\w+pd\s+[^\n]*%{width}", asm)) for width in ("ymm", "zmm")}


def main() -> int:
    print("| info level | packed-double ymm instructions | zmm |")
    print("|---|---|---|")
    for level, name in enumerate(INFO_LEVELS):
        counts = packed_double_instructions(level)
        print(f"| {name} | {counts['ymm']} | {counts['zmm']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
