"""A whole paper-config Jumper run ÷ the naive cost of its physics, measured in one script.

The run: `emot evolve jumper` with the EMOT paper's parameters (population 100, 50
generations, 20 s), no artifacts. The naive cost: 5000 individuals x the run's steps
simulated open-loop with `mujoco.batch.Batch.rollout`, 100 at a time, same threads (zero
controls: the physics of a standing character, the cheapest motion; a real population hops
and collides more, so this understates the naive cost). The ratio is below 1 when the
phenotype cache skips more simulations than the controller loop costs.

Run: .venv/bin/python benchmarks/run_vs_physics.py [--seed 1]
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
from pathlib import Path

import mujoco
import numpy as np
from mujoco.batch import Batch

from emot.run import config as cfg
from emot.run import runner
from emot.sim import model as sim_model
from emot.sim.rollout import default_threads


def naive_physics(population: int, generations: int, steps: int, threads: int) -> float:
    character = sim_model.load("jumper")
    batch = Batch(character.model, population, nthread=threads)
    controls = np.zeros((population, steps, character.model.nu))
    start = time.perf_counter()
    for _ in range(generations):
        batch.reset()
        batch.rollout(steps, control=controls, control_spec=int(mujoco.mjtState.mjSTATE_CTRL),
                      record=("sensordata",))
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--function-probability", type=float, default=None,
                        help="share of functions in random heads (default: emot's)")
    args = parser.parse_args()
    threads = default_threads()
    print(f"machine: {platform.machine()}, {threads} cores, MuJoCo {mujoco.__version__}")
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        config = cfg.replace(cfg.RunConfig(), seed=args.seed,
                             function_probability=args.function_probability)
        result = runner.evolve(config, Path(tmp) / "run")
        run_s = time.perf_counter() - start
    simulated = sum(x["simulated"] for x in result.log)
    steps = round(20.0 / sim_model.load("jumper").model.opt.timestep)
    naive_s = naive_physics(100, 50, steps, threads)
    print(f"run: {run_s:.1f} s (simulated {simulated} of 5000 individuals, the rest from the "
          "phenotype cache)")
    print(f"naive physics, 5000 x {steps} steps open loop: {naive_s:.1f} s")
    print(f"ratio run / naive physics: {run_s / naive_s:.2f}")


if __name__ == "__main__":
    main()
