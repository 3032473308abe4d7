"""A trained policy's deterministic action as plain NumPy: the actor's layers read once from the SB3 model, then
each call is a few small matrix products (no torch, no SB3 per-call checks). The same actions as SB3's
``predict(obs, deterministic=True)`` to float32 rounding (tests/test_inference.py, PPO and SAC);
``benchmarks/control_compute.py`` times it against ``predict`` and MPPI, per task id.

* PPO (``ActorCriticPolicy``): ``mlp_extractor.policy_net`` then ``action_net`` (the Gaussian's mean), clipped to
  the action space.
* SAC (``Actor``): ``latent_pi`` then ``mu``, squashed by tanh and unscaled to the action space.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

ACTIVATIONS: dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "Tanh": np.tanh,
    "ReLU": lambda x: np.maximum(x, 0.0),
    "ELU": lambda x: np.where(x > 0, x, np.expm1(np.minimum(x, 0.0))),
    "LeakyReLU": lambda x: np.where(x > 0, x, 0.01 * x),
    "SiLU": lambda x: x / (1.0 + np.exp(-x)),
}


@dataclass(frozen=True)
class NumpyActor:
    """observations (n, k) float32 -> deterministic actions (n, d), as SB3's predict gives them."""

    layers: tuple[tuple[np.ndarray, np.ndarray, Callable | None], ...]  # (W^T, b, activation after it)
    squash: bool
    low: np.ndarray
    high: np.ndarray

    def __call__(self, observations: np.ndarray) -> np.ndarray:
        x = np.asarray(observations, dtype=np.float32).reshape(-1, self.layers[0][0].shape[0])
        for weight, bias, activation in self.layers:
            x = x @ weight + bias
            if activation is not None:
                x = activation(x)
        if self.squash:
            return self.low + 0.5 * (np.tanh(x) + 1.0) * (self.high - self.low)
        return np.clip(x, self.low, self.high)


def _layers(modules: list[Any]) -> list[tuple[np.ndarray, np.ndarray, Callable | None]]:
    """Linear layers with the activation that follows each (torch modules, in order)."""
    import torch

    out: list[list[Any]] = []
    for module in modules:
        if isinstance(module, torch.nn.Linear):
            weight = module.weight.detach().cpu().numpy().T.astype(np.float32)
            out.append([weight, module.bias.detach().cpu().numpy().astype(np.float32), None])
        elif type(module).__name__ in ACTIVATIONS:
            out[-1][2] = ACTIVATIONS[type(module).__name__]
        elif not isinstance(module, torch.nn.Flatten | torch.nn.Identity):
            raise ValueError(
                f"a NumPy actor takes Linear layers and {sorted(ACTIVATIONS)}, not {type(module).__name__}"
            )
    return [tuple(layer) for layer in out]


def numpy_actor(model: Any) -> NumpyActor:
    """The NumPy actor of an SB3 PPO or SAC model with an MLP policy (a one-line error for any other)."""
    policy = model.policy
    low = model.action_space.low.astype(np.float32)
    high = model.action_space.high.astype(np.float32)
    if hasattr(policy, "actor"):  # SAC
        actor = policy.actor
        if getattr(actor, "use_sde", False):
            raise ValueError("a NumPy actor of a gSDE SAC policy is not implemented")
        modules = [*actor.latent_pi, actor.mu]
        return NumpyActor(tuple(_layers(modules)), True, low, high)
    if hasattr(policy, "mlp_extractor") and hasattr(policy, "action_net"):  # PPO
        modules = [*policy.mlp_extractor.policy_net, policy.action_net]
        return NumpyActor(tuple(_layers(modules)), False, low, high)
    raise ValueError(f"a NumPy actor takes a PPO or SAC MLP policy, not {type(policy).__name__}")
