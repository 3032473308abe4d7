"""What SAC's training costs on this machine, per gradient step: SB3's SAC on the track task (native vector
env, 4 swimmers) with the task configs' network ([64, 64]) against SB3's default ([256, 256]) and a larger
batch, and SBX (the JAX port) where it is installed. Each row: gradient steps per second over the same
number of updates after the same warm-up, and its ratio to the first row (measured in the same run).

    python benchmarks/sac_updates.py [--updates 1500]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import torch  # noqa: E402

from swimmer_env.vector import SwimmerVecEnv  # noqa: E402

VARIANTS = (  # (label, net_arch, batch_size)
    ("SB3 SAC, [64, 64], batch 256 (the task configs)", [64, 64], 256),
    ("SB3 SAC, [64, 64], batch 512", [64, 64], 512),
    ("SB3 SAC, [256, 256], batch 256 (SB3's default)", [256, 256], 256),
)


def updates_per_second(algo, net_arch: list[int], batch: int, updates: int) -> float:
    env = SwimmerVecEnv(4, task="track", info_mode="minimal")
    warm = 1000
    model = algo("MlpPolicy", env, batch_size=batch, learning_starts=warm, policy_kwargs={"net_arch": net_arch},
                 seed=0, verbose=0)  # fmt: skip
    model.learn(warm + 4 * 50)  # the warm-up and the first updates (torch's first calls are slow)
    started = time.perf_counter()
    model.learn(4 * updates, reset_num_timesteps=False)  # one update per env step of 4 swimmers
    return updates / (time.perf_counter() - started)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--updates", type=int, default=1500)
    args = parser.parse_args()
    torch.set_num_threads(1)
    from stable_baselines3 import SAC

    rows = [(label, updates_per_second(SAC, net, batch, args.updates)) for label, net, batch in VARIANTS]
    try:
        from sbx import SAC as SBXSAC
    except ImportError:
        print("SBX: not installed (it needs JAX, which is not a project dependency); not measured")
    else:
        rows.append(("SBX SAC, [64, 64], batch 256", updates_per_second(SBXSAC, [64, 64], 256, args.updates)))
    print("| variant | gradient steps / s | ratio to the first |")
    print("|---|---|---|")
    for label, rate in rows:
        print(f"| {label} | {rate:.0f} | {rate / rows[0][1]:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
