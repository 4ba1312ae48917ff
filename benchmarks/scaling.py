"""Scaling of the closed-loop evaluation: time vs population size and vs simulated duration.

Random GEP controllers (the paper's functions, head 10) on the Jumper through the native
closed loop (emot.run.program_loop, what runs use), all cores. Each row prints seconds and
microseconds per simulation-step; linear scaling means that figure stays flat.

Run: .venv/bin/python benchmarks/scaling.py [--populations 10,100,500,2000] [--durations 2,5,10,20]
"""

from __future__ import annotations

import argparse
import platform
import time

import mujoco
import numpy as np

from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population
from emot.run import program_loop
from emot.sim import model as sim_model
from emot.sim.rollout import Recording, default_threads


def timed(character, spec, population: int, steps: int) -> float:
    programs = compile_population(spec, random_population(np.random.default_rng(population),
                                                          spec, population))
    start = time.perf_counter()
    program_loop.rollout_programs(character, programs, steps, Recording(("sensordata",)))
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--populations", default="10,30,100,300,1000,2000")
    parser.add_argument("--durations", default="2,5,10,20")
    args = parser.parse_args()
    character = sim_model.load("jumper")
    spec = GenomeSpec(("add", "sub", "mul", "div", "ifneg"), character.terminals, head=10,
                      n_genes=character.model.nu, n_constants=10)
    dt = character.model.opt.timestep
    print(f"machine: {platform.machine()}, {default_threads()} cores, MuJoCo "
          f"{mujoco.__version__}")
    timed(character, spec, 10, 10)  # compile the kernels
    print("population (5 s simulated):")
    for p in (int(v) for v in args.populations.split(",")):
        s = timed(character, spec, p, round(5.0 / dt))
        print(f"  {p:5d}: {s:7.2f} s, {1e6 * s / (p * round(5.0 / dt)):6.2f} us/sim-step")
    print("duration (population 100):")
    for d in (float(v) for v in args.durations.split(",")):
        steps = round(d / dt)
        s = timed(character, spec, 100, steps)
        print(f"  {d:5.1f} s: {s:7.2f} s, {1e6 * s / (100 * steps):6.2f} us/sim-step")


if __name__ == "__main__":
    main()
