"""Controller overhead: closed-loop population rollout / open-loop `Batch.rollout`.

Same model, same number of simulations (P = 100) and steps (2000), same threads. The
closed loop evaluates random GEP controllers (the paper's function set, head 10, random
constants) every step through emot's rollout, recording sensordata every step (what a task
reads). The open loop replays the very controls the closed loop produced through
`mujoco.batch.Batch.rollout`, recording sensordata every step, so both simulate the same
motions. A third figure, a bare loop of `Batch.step` calls writing those controls and doing
nothing else, is the floor of any closed loop stepped from Python (a thread-pool barrier per
physics step instead of one per rollout). Runs alternate, 3 of each; the figures are ratios
of the medians.

The native closed loop (controllers inside MuJoCo's threads, `emot.run.program_loop`: what runs
use) is timed beside them and must record the same sensordata as the Python loop.

Run: .venv/bin/python benchmarks/rollout_overhead.py [--population 100] [--steps 2000]
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import mujoco
import numpy as np
from mujoco.batch import Batch

from emot.gep.evaluate import evaluate_each
from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population
from emot.run import program_loop
from emot.sim import model as sim_model
from emot.sim.rollout import Recording, default_threads, rollout


def closed_loop(character, programs, n, steps, threads):
    def policy(x, out):
        evaluate_each(programs, x, out)

    start = time.perf_counter()
    trace = rollout(character, policy, n, steps, Recording(("sensordata", "ctrl")),
                    nthread=threads)
    return time.perf_counter() - start, trace


def native_loop(character, programs, n, steps, threads):
    """The same closed loop with the controllers inside MuJoCo's threads (emot.run.program_loop),
    what every run uses."""
    start = time.perf_counter()
    trace = program_loop.rollout_programs(character, programs, steps, Recording(("sensordata",)),
                                    nthread=threads)
    return time.perf_counter() - start, trace


def open_loop(character, controls, n, steps, threads):
    batch = Batch(character.model, n, nthread=threads)
    batch.reset()
    start = time.perf_counter()
    batch.rollout(steps, control=controls, control_spec=int(mujoco.mjtState.mjSTATE_CTRL),
                  record=("sensordata",))
    return time.perf_counter() - start


def bare_step_loop(character, controls, n, steps, threads):
    """The floor of any closed loop driven from Python: one `Batch.step` per physics step
    with the controls written before it, nothing else."""
    batch = Batch(character.model, n, nthread=threads, persistent=True)
    batch.reset()
    ctrl = batch.bind("ctrl")
    start = time.perf_counter()
    for k in range(steps):
        ctrl[:] = controls[:, k]
        batch.step(stage=mujoco.mjtStage.mjSTAGE_VEL)
    return time.perf_counter() - start


def measure(name: str, n: int, steps: int, threads: int, repeats: int) -> dict:
    character = sim_model.load(name)
    spec = GenomeSpec(("add", "sub", "mul", "div", "ifneg"), character.terminals, head=10,
                      n_genes=character.model.nu, n_constants=10)
    programs = compile_population(spec, random_population(np.random.default_rng(1), spec, n))
    closed_loop(character, programs, n, 10, threads)  # compile the kernels
    native_loop(character, programs, n, 10, threads)
    closed, opened, bare, inside = [], [], [], []
    for _ in range(repeats):
        seconds, trace = closed_loop(character, programs, n, steps, threads)
        closed.append(seconds)
        seconds, fast = native_loop(character, programs, n, steps, threads)
        inside.append(seconds)
        assert np.array_equal(fast["sensordata"], trace["sensordata"])  # the same motions
        controls = np.ascontiguousarray(trace["ctrl"][:, 1:])  # ctrl applied before each step
        opened.append(open_loop(character, controls, n, steps, threads))
        bare.append(bare_step_loop(character, controls, n, steps, threads))
    c, o, b, i = (statistics.median(x) for x in (closed, opened, bare, inside))
    return {"model": name, "closed_s": c, "open_s": o, "ratio": c / o, "bare_ratio": b / o,
            "native_s": i, "native_ratio": i / o,
            "us_per_sim_step": 1e6 * c / (n * steps), "flagged": int((trace.status != 0).sum())}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=100)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--threads", type=int, default=default_threads())
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    print(f"machine: {platform.machine()}, {default_threads()} cores, threads {args.threads}, "
          f"MuJoCo {mujoco.__version__}")
    for name in ("jumper", "madzia"):
        r = measure(name, args.population, args.steps, args.threads, args.repeats)
        print(f"{r['model']:7s} open loop {r['open_s']:.2f} s; native closed loop "
              f"{r['native_s']:.2f} s, ratio {r['native_ratio']:.3f}; Python closed loop "
              f"{r['closed_s']:.2f} s, ratio {r['ratio']:.3f} ({r['flagged']} flagged); "
              f"bare Batch.step loop / open loop {r['bare_ratio']:.3f}")


if __name__ == "__main__":
    main()
