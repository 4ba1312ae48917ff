"""The long fuzz (the test suite runs a short one): many random genomes with extreme
constants and deep IfNeg chains, full 20 s simulations, both characters. Prints, per
character, how many were judged, how many were flagged and why, and the MuJoCo warnings.

Run: .venv/bin/python benchmarks/fuzz.py [--genomes 20000] [--duration 20]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from emot.gep.genome import GenomeSpec, random_population
from emot.run.measure import Simulation
from emot.run.phenotypes import Evaluator
from emot.sim.model import load
from emot.sim.rollout import STATUS_NAMES
from emot.tasks.base import Context
from emot.tasks.loader import load_task


def fuzz(name: str, genomes: int, duration: float, seed: int) -> None:
    task = load_task(name)
    character = load(task.character, task.senses)
    steps = round(duration / character.model.opt.timestep)
    rng = np.random.default_rng(seed)
    judged = flagged = 0
    kinds: dict[str, int] = {}
    warnings: dict[str, int] = {}
    start = time.perf_counter()
    for k in range(0, genomes, 1000):
        spec = GenomeSpec(("add", "sub", "mul", "div", "ifneg"), character.terminals,
                          head=int(rng.integers(3, 40)), n_genes=character.model.nu,
                          n_constants=10, constant_range=(-10.0 ** (k % 300), 10.0 ** (k % 300)),
                          function_probability=float(rng.uniform(0.3, 1.0)))
        evaluator = Evaluator(task, character, spec, Simulation(steps, 1), use_cache=False)
        ev = evaluator.evaluate(random_population(rng, spec, min(1000, genomes - k)),
                                Context(1, 50))
        bad = (ev.status != 0).any(axis=1)
        assert np.isfinite(ev.fitness[~bad]).all() and np.isinf(ev.fitness[bad]).all()
        judged += int((~bad).sum())
        flagged += int(bad.sum())
        for s in ev.status[bad][:, 0]:
            kinds[STATUS_NAMES[int(s)]] = kinds.get(STATUS_NAMES[int(s)], 0) + 1
        for w, n in ev.warnings.items():
            warnings[w] = warnings.get(w, 0) + n
    print(f"{name}: {judged + flagged} genomes, {duration:g} s each, "
          f"{time.perf_counter() - start:.0f} s: judged {judged}, flagged {flagged} {kinds}, "
          f"MuJoCo warnings {warnings}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--genomes", type=int, default=20000)
    parser.add_argument("--duration", type=float, default=20.0)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    for name in ("jumper", "madzia"):
        fuzz(name, args.genomes, args.duration, args.seed)


if __name__ == "__main__":
    main()
