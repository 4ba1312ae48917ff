"""Unstable physics is data: 10,000 random genomes with extreme constants and deep IfNeg
chains on both characters never crash a run; each gets a finite standardized fitness or is
flagged with the worst (inf). A longer version: `benchmarks/fuzz.py`-style runs via
`emot evolve` with a wide --duration."""

import numpy as np
import pytest

from emot.gep.genome import GenomeSpec, random_population
from emot.run.measure import Simulation
from emot.run.phenotypes import Evaluator
from emot.sim.model import load
from emot.tasks.base import Context
from emot.tasks.loader import load_task


@pytest.mark.parametrize("name", ["jumper", "madzia"])
def test_ten_thousand_wild_genomes(name):
    task = load_task(name)
    character = load(task.character, task.senses)
    spec = GenomeSpec(("add", "sub", "mul", "div", "ifneg"), character.terminals, head=20,
                      n_genes=character.model.nu, n_constants=10,
                      constant_range=(-1e200, 1e200), function_probability=0.8)
    evaluator = Evaluator(task, character, spec, Simulation(n_steps=60, frame_every=1),
                          use_cache=False)
    rng = np.random.default_rng(2024)
    fitness, flagged = [], 0
    for _ in range(5):  # 5 x 1000 = 5000 genomes per character
        pop = random_population(rng, spec, 1000)
        ev = evaluator.evaluate(pop, Context(1, 50))
        fitness.append(ev.fitness)
        flagged += int((ev.status != 0).any(axis=1).sum())
        ok = (ev.status == 0).all(axis=1)
        assert np.isfinite(ev.fitness[ok]).all() and (ev.fitness[ok] >= 0).all()
        assert np.isinf(ev.fitness[~ok]).all()
    fitness = np.concatenate(fitness)
    assert fitness.shape == (5000,)
    assert 0 < flagged < 5000  # overflowing programs are flagged; the rest are judged
