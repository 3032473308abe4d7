"""Small helpers shared by the tests: run the kernel for one swimmer; warnings as errors."""

from __future__ import annotations

import contextlib
import warnings

import numpy as np

from swimmer_env import integrate as kernel
from swimmer_env.params import SwimmerParams


def kernel_run(
    params: SwimmerParams,
    y0,
    duration: float,
    substeps: int,
    excitation=(0.0, 0.0, 0.0, 0.0),
    on_hull: bool = False,
    t0: float = 0.0,
    stiffness_limit: float = 0.0,
):
    """Advance one swimmer by ``duration`` (``substeps`` exactly, or at least that many under a
    ``stiffness_limit``); returns (state, on_hull, status, means, hull_contact)."""
    state = np.array([y0], dtype=float)
    contact_state = np.array([on_hull])
    time = np.array([t0])
    means = np.zeros((1, kernel.N_MEANS))
    hull_contact = np.zeros(1, dtype=bool)
    status = np.zeros(1, dtype=np.int64)
    kernel.advance(
        state,
        contact_state,
        time,
        kernel.params_row(params)[None],
        np.array([excitation], dtype=float),
        duration,
        substeps,
        means,
        hull_contact,
        status,
        stiffness_limit=stiffness_limit,
    )
    return state[0], bool(contact_state[0]), int(status[0]), means[0], bool(hull_contact[0])


@contextlib.contextmanager
def warnings_as_errors():
    """Every warning an error, except Gymnasium's "v0 is out of date": v0 and v1 are two physics models."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.filterwarnings(
            "ignore", message=r".*SizeChangingSwimmer-v0 is out of date", category=DeprecationWarning
        )
        yield
