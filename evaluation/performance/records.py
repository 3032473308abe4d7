"""docs/performance.md from what the benchmarks measured: ``benchmarks/regression.py`` (the current tree
against a base commit, alternating in one run; docs/regression.json), ``benchmarks/scaling.py``
(docs/scaling.json), ``benchmarks/events.py`` (docs/events.json) and ``benchmarks/substeps.py``
(docs/substeps.json). The targets are claims with computed verdicts (``evaluation.claims``); the page's log
of kernel changes is data too (``KERNEL_LOG``: what each change did, with the commit and the ratios of
the regression run that measured it).

    python evaluate.py pages performance
"""

from __future__ import annotations

from typing import Any

from evaluation.claims import Claim, above, below

N = 4096
# what each kernel or step-path change did, as measured by benchmarks/regression.py against the commit
# before it (medians of the rounds its log names; ratios current / base, higher is faster except for ns); each run's whole
# output is in docs/performance_log/<commit>.md
KERNEL_LOG = (
    (
        "1d1affe",
        "info levels (the kernel compiled per level) and the hot helpers inlined by numba (_rhs, _rk4, _psi, "
        "_check_valid: no array-argument calls per RK4 stage)",
        "kernel 2462 -> 928 ns per swimmer-step serial (0.38), make_vec N = 4096 9.38x -> 22.64x Pendulum-v1, "
        "single env 0.61x -> 0.72x",
    ),
    (
        "2a24f8c",
        "the single env's lean path (step_single), the kernel bound once per batch, SB3 infos one conversion "
        "per column, Gymnasium vector infos in two array operations",
        "single env 0.67x -> 1.47x Pendulum-v1 (1.89), SB3 info_mode=full N = 4096 2.50x -> 7.29x (2.56); "
        "the batched rates unchanged within the run's noise",
    ),
    (
        "b1c6539",
        "32 swimmers integrated side by side (structure of arrays, one lane buffer, the event-free RK4 step "
        "vectorized across swimmers, the scalar path only for the lanes with an event), compiled without "
        "numba's runtime (no reference counts)",
        "make_vec N = 4096 20.41x -> 45.16x Pendulum-v1 (1.84), consistent 2.18, full audit 1.79; kernel at the "
        "minimal level 877 -> 347 ns per swimmer-step serial (0.40), 531 -> 216 parallel (0.41); single env "
        "unchanged within the run's noise",
    ),
    (
        "218f3eb",
        "64 swimmers per parallel task instead of 256 (reverted by 8b0c8e6)",
        "no rate improved beyond the run's noise (make_vec N = 4096 44.03x -> 40.63x, kernel serial 346 -> 373 ns "
        "at the minimal level, with the same serial code path): reverted",
    ),
    (
        "05935be",
        "the tasks (issue 22) on the step path: the task's reward, clock and horizon in every step (the kernel "
        "unchanged)",
        "single env 1.01, make_vec N = 4096 0.95, Gymnasium vector N = 1 0.85, SB3 minimal 0.89; the unchanged "
        "kernel itself moved by 0.97-1.20 in the same run, the size of this machine's noise",
    ),
    (
        "2acb6f4",
        "the consistent model's sub-steps follow the wall's stiffness (8 a control step, more where h lambda of the "
        "wall's damping would exceed 0.5: 13 at the inflated start) instead of 16 always; each lane of the kernel "
        "takes its own count",
        "model='consistent' make_vec N = 4096 1.32 (26.39x -> 35.24x Pendulum-v1), so 0.89 of the printed model's "
        "rate in that run; the printed model's rates 0.93-1.13, the kernel 0.97-1.10 (its code path gained the "
        "per-lane sub-step length)",
    ),
    (
        "363dc67, 2c31f34",
        "the parallel tasks split small N evenly over the threads (N = 256 on 2 threads: 2 tasks of 128, was one of "
        "256 and an idle core); the vector step path without per-step temporaries (actions clipped without "
        "np.clip's wrappers, the info arrays' layout worked out once)",
        "Gymnasium vector N = 1 1.57 (0.23x -> 0.35x Pendulum-v1), make_vec N = 4096 1.35, consistent 1.31, SB3 "
        "minimal 1.33, SB3 full 1.20, audit 1.11; the kernel 0.93-0.99 (ns); single env 0.82 in that run (its path "
        "gained one tuple comparison; its multiple went 1.32x -> 1.34x in the run of 652e19a against 65ffef0)",
    ),
    (
        "43d0116",
        "the vector action check's fast path takes float arrays only (a non-numeric array gets the one-line error)",
        "every rate 0.77-0.96 and the unchanged kernel 0.98-1.15 (ns) in that run: the machine's noise; the single "
        "env's path is not touched",
    ),
    (
        "f995991",
        "a continuous excitation's psi at the RK4 stage times in one loop over the lanes, vectorized, with a "
        "polynomial cosine (dynamics.cosine, within 2.3e-16 of libm's); held lanes copy the offset",
        "the cosine at omega_n 763 / 750 -> 518 / 503 ns per swimmer-step (serial kernel, benchmarks/events.py, "
        "two alternating pairs); held schedules 0.95-0.99; the held-action rates of regression.py 0.94-1.17 and "
        "the kernel 0.80-0.99 (ns) in that run",
    ),
    (
        "65f888f, 473658b",
        "the helpers inlined by LLVM (numba's forceinline) instead of numba's own IR inlining, no helper compiled "
        "twice for a literal argument, below 256 swimmers the chunk function is the kernel (performance_log/fast-compile.md)",
        "the first step with an empty compile cache 44.8 -> 9.6 s (v0 single env, benchmarks/cold_start.py); "
        "regression.py against 44191be, 4 rounds: rates 0.99-1.08, kernel 0.94-0.98 (ns)",
    ),
    (
        "ffad5e1",
        "nothing hand-kept: the functions compiled per level derived from the code's global names, the parameter "
        "row packed by name, the right-hand side reading a named tuple",
        "regression.py at 1ce94d7 against c5bd868, 3 rounds: rates 0.99-1.05, kernel 0.93-1.00 (ns) "
        "(performance_log/regression_issue30.json)",
    ),
    (
        "989e3f8",
        "the consistent model's start floor: at least 16 sub-steps for a jet from a standstill (|u| < 0.05, the "
        "wall beyond 1.1 b0), so one control step from rest stays within 1e-5 of solve_ivp in u",
        "regression.py against 0448aae, 4 rounds: rates 0.95-1.03 (consistent make_vec 1.01), kernel 1.02-1.03 "
        "(ns) (performance_log/regression_start_floor.json)",
    ),
)


# The kernel's cost against this CPU's limits. Counted from swimmer_env/integrate.py and dynamics.py for one
# control step at the default 8 sub-steps (no event): the right-hand side is about 45 floating-point
# operations with 2 divisions; an RK4 sub-step is 4 of them, 3 stage updates of the 4 state components
# (2 operations each) and the final combination of the integrated vector (7 components at the minimal
# level, 6 operations each).
RHS_FLOPS, RHS_EVALUATIONS_PER_STEP = 45, 8 * 4
FLOPS_PER_STEP = 8 * (4 * RHS_FLOPS + 3 * 4 * 2 + 7 * 6)
# the right-hand side's longest chain of dependent operations: its 2 divisions (about 14 cycles each on
# this core) and about 10 dependent multiplications and additions (4 cycles each)
RHS_CHAIN_CYCLES = 2 * 14 + 10 * 4
PEAK_FLOPS_PER_CYCLE = 32  # AVX-512: two FMA units x 8 doubles x 2 operations
VECTOR_DOUBLES = 4  # the compiler vectorizes the lane loop 4 doubles wide (256-bit; its remark says so)


def cost_lines(regression: dict[str, Any]) -> list[str]:
    """ns per swimmer-step against the operation count, the peak and the latency of one swimmer's chain."""
    r = regression["results"]
    mhz = _value(r, "cpu_mhz")
    serial = _value(r, "kernel_serial_n200_minimal_ns")
    parallel = _value(r, f"kernel_parallel_n{N}_minimal_ns")
    achieved = FLOPS_PER_STEP / serial  # GFLOP/s on one core
    peak = PEAK_FLOPS_PER_CYCLE * mhz / 1000
    chain_ns = RHS_EVALUATIONS_PER_STEP * RHS_CHAIN_CYCLES / (mhz / 1000)
    return [
        "## The kernel's cost against the limit",
        "",
        f"At the minimal level the kernel takes {serial:.0f} ns per swimmer-step on one core (serial, 200 swimmers)",
        f"and {parallel:.0f} ns on both (N = {N}), random actions (events included). One control step is about",
        f"{FLOPS_PER_STEP} floating-point operations (counted from the source: {RHS_EVALUATIONS_PER_STEP} right-hand",
        f"sides of about {RHS_FLOPS} operations, RK4's stage updates and combination), so one core does",
        f"{achieved:.2f} GFLOP/s against a peak of {peak:.0f} ({PEAK_FLOPS_PER_CYCLE} per cycle at {mhz:.0f} MHz),",
        f"{achieved / peak:.1%} of it. One swimmer alone is bound by latency: the right-hand side's dependent chain",
        f"(two divisions and about ten multiply-adds, about {RHS_CHAIN_CYCLES} cycles) taken",
        f"{RHS_EVALUATIONS_PER_STEP} times in sequence is about {chain_ns:.0f} ns per step; the kernel now takes",
        f"{serial / chain_ns:.2f} x that per swimmer because it integrates 32 swimmers side by side, the event-free",
        f"RK4 step {VECTOR_DOUBLES} doubles per instruction. What is left: the sub-steps with an event (a jet switch,",
        "a hull contact or lift-off) redo the step on the scalar path with the event located by Newton iterations,",
        "each a scalar RK4 step (measured below); the lanes' bookkeeping (which lanes can take the vector path, psi",
        "at the stage times) is scalar too. The vectors are 4 doubles wide where the core has 8; compiled for 8",
        "the kernel ran slower ([performance_log/512-bit-vectors.md](performance_log/512-bit-vectors.md)).",
    ]


def _value(results: dict[str, Any], key: str, which: str = "current") -> float:
    entry = results.get(key)
    return float("nan") if entry is None or entry.get(which) is None else float(entry[which])


def performance_claims(regression: dict[str, Any], scaling: dict[str, Any]) -> list[Claim]:
    r = regression["results"]
    printed = _value(r, f"gymnasium_vector_n{N}_steps_per_s")
    consistent = _value(r, f"gymnasium_vector_n{N}_consistent_steps_per_s")
    flat = [row["ns_per_swimmer_step"] for row in scaling["rows"] if row["n"] >= 256]
    claims = [
        above(
            "single",
            "single env through gymnasium.make",
            ">= 1.2x Pendulum-v1",
            _value(r, "single_env_x_pendulum"),
            1.2 - 1e-12,
            "x",
        ),
        above(
            "batched",
            f"make_vec, N = {N}, default quantities",
            ">= 25x Pendulum-v1",
            _value(r, f"gymnasium_vector_n{N}_x_pendulum"),
            25 - 1e-12,
            "x",
        ),
        above(
            "moonshot",
            f"make_vec, N = {N} (moonshot)",
            ">= 50x Pendulum-v1",
            _value(r, f"gymnasium_vector_n{N}_x_pendulum"),
            50 - 1e-12,
            "x",
        ),
        above(
            "audit",
            f"make_vec, N = {N}, the full audit",
            ">= 15x Pendulum-v1",
            _value(r, f"gymnasium_vector_n{N}_audit_x_pendulum"),
            15 - 1e-12,
            "x",
        ),
        above(
            "consistent",
            f"model='consistent', make_vec N = {N}",
            ">= 0.8 x the printed model's rate",
            consistent / printed,
            0.8 - 1e-12,
            "x",
            note="its default sub-steps follow the wall's stiffness (8 a step, 13 at the inflated start; 16 a step before "
            "2acb6f4), and its right-hand side has three more terms",
        ),
        below(
            "flat",
            "time per swimmer-step from N = 256 on",
            "flat (max / min <= 1.25)",
            max(flat) / min(flat),
            1.25 + 1e-12,
            "x",
            note="at a few hundred swimmers the step's fixed cost in Python (checking the actions, the info arrays, "
            "the observations) is about as large as the kernel's",
        ),
    ]
    return claims


COLD_STARTS = {"printed": "SizeChangingSwimmer-v0", "consistent": "SizeChangingSwimmer-v1"}


def first_step_seconds(cold: dict[str, Any], key: str, cache: str, tree: str = "current") -> float:
    entry = cold["results"].get(tree, {}).get(key)
    return float("nan") if entry is None else float(entry[cache]["first_step_s"])


def cold_start_claims(cold: dict[str, Any]) -> list[Claim]:
    """The first-step targets of each model, from benchmarks/cold_start.py's record (docs/cold_start.json)."""
    claims = []
    for model, env_id in COLD_STARTS.items():
        single = first_step_seconds(cold, f"{model}/single", "cold")
        claims += [
            below(
                f"cold_single_{model}",
                f"{env_id}: import, make, reset and first step, empty compile cache",
                "<= 10 s",
                single,
                10 + 1e-12,
                "s",
                note=f"{first_step_seconds(cold, f'{model}/single', 'cold', 'base'):.1f} s at {cold['trees'].get('base')}"
                if "base" in cold["results"]
                else "",
            ),
            below(
                f"cold_single_moonshot_{model}",
                f"{env_id}: the same, empty cache (moonshot: as fast as a classic-control env)",
                "<= 2 s",
                single,
                2 + 1e-12,
                "s",
            ),
            below(
                f"cold_vector_{model}",
                f"{env_id}: make_vec (512 swimmers, the parallel kernel), first step beyond the single env's, empty cache",
                "<= 10 s more",
                first_step_seconds(cold, f"{model}/make_vec", "cold") - single,
                10 + 1e-12,
                "s",
            ),
            below(
                f"warm_single_{model}",
                f"{env_id}: import, make, reset and first step, warm compile cache",
                "<= 0.5 s",
                first_step_seconds(cold, f"{model}/single", "warm"),
                0.5 + 1e-12,
                "s",
            ),
        ]
    return claims
