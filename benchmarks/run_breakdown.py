"""Where a paper-config Jumper run's time goes, phase by phase, against its own physics.

The run: `emot evolve jumper` with the paper's parameters (population 100, 50 generations),
no artifacts, in this process. Each phase is timed by wrapping the function that does it
with two `perf_counter` calls (per generation or per rollout, never per physics step, so the
timing does not distort what it measures, as a sampling or tracing profiler would):
the closed loop's `Batch.rollout` (probe included), its buffers and Python fallback, the
tasks' `measure`, the motion-quality re-simulation of each new best, GEP `tell`, checkpoints,
the final best's motion and files, and whatever is left (compiling programs, the phenotype
cache's keys, logging).

Then the physics itself, measured two ways on the same machine in the same process:
- open loop, the same motions: for generations 1, 10, 25 and 50, the controls the closed
  loop produced (recorded by the Python loop, bit-identical) replayed with
  `Batch.rollout` — the cost of those motions' physics without any controller;
- open loop, standing: `Batch.rollout` of the same number of simulations with zero controls
  (what benchmarks/run_vs_physics.py calls the naive cost).

Run: .venv/bin/python benchmarks/run_breakdown.py [--seed 1]
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np
from mujoco.batch import Batch

from emot.gep.algorithm import Engine
from emot.gep.karva import Programs
from emot.run import checkpoint, measure, phenotypes, program_loop, runner
from emot.run import config as cfg
from emot.sim import closed_loop
from emot.sim.rollout import Recording, default_threads

SAMPLED = (1, 10, 25, 50)


def timed(owner: object, name: str, totals: dict[str, float], label: str,
          inside: list[bool] | None = None, marks: list[bool] | None = None) -> None:
    """Replace `owner.name` by a wrapper adding its wall time to totals[label] (only while
    `inside[0]`, if given); it sets `marks[0]` while it runs, if given."""
    inner = getattr(owner, name)

    def wrapper(*args, **kwargs):
        if inside is not None and not inside[0]:
            return inner(*args, **kwargs)
        start = time.perf_counter()
        if marks is not None:
            marks[0] = True
        try:
            return inner(*args, **kwargs)
        finally:
            if marks is not None:
                marks[0] = False
            totals[label] += time.perf_counter() - start
    setattr(owner, name, wrapper)


def instrumented_run(seed: int, sampled: dict[int, Programs]) -> tuple[float, dict, int]:
    totals: dict[str, float] = defaultdict(float)
    generation = [False]  # inside a generation's simulate + measure
    timed(closed_loop, "_run", totals, "Batch.rollout with the compiled callback", generation)
    timed(closed_loop, "python_loop", totals, "Python loop (failed simulations again)",
          generation)
    timed(measure, "simulate", totals, "simulate (all of the closed loop)", generation)
    timed(runner, "_best_quality", totals, "motion quality of each new best")
    timed(Engine, "tell", totals, "GEP tell")
    timed(checkpoint, "write", totals, "checkpoints")
    timed(runner, "finish", totals, "final best: motion, best.json, trajectory")
    calls = {"n": 0}
    inner = phenotypes.measure_programs

    def keep(character, task, programs, *args, **kwargs):
        calls["n"] += 1  # once per generation: its new phenotypes
        if calls["n"] in SAMPLED:
            sampled[calls["n"]] = programs
        return inner(character, task, programs, *args, **kwargs)
    phenotypes.measure_programs = keep
    timed(phenotypes, "measure_programs", totals, "simulate + measure", marks=generation)
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        result = runner.evolve(cfg.replace(cfg.RunConfig(), seed=seed), Path(tmp) / "run")
        wall = time.perf_counter() - start
    return wall, dict(totals), sum(x["simulated"] for x in result.log)


def open_loop_same_motions(character, programs: Programs, steps: int, interval: int,
                           threads: int) -> tuple[float, float]:
    """(closed loop s, open loop s) for these programs, each timed on its own."""
    start = time.perf_counter()
    program_loop.rollout_programs(character, programs, steps, Recording(("sensordata",)),
                                  interval, threads)
    closed = time.perf_counter() - start
    ctrl = program_loop.rollout_python(character, programs, steps, Recording(("ctrl",)),
                                       interval, threads)["ctrl"]
    # frame k+1 holds the ctrl applied during step k
    controls = np.ascontiguousarray(ctrl[:, 1:, :])
    batch = Batch(character.model, programs.shape[0], nthread=threads)
    batch.reset()
    start = time.perf_counter()
    batch.rollout(steps, control=controls, control_spec=int(mujoco.mjtState.mjSTATE_CTRL),
                  record=("sensordata",))
    return closed, time.perf_counter() - start


def standing(character, n: int, steps: int, threads: int) -> float:
    batch = Batch(character.model, n, nthread=threads)
    batch.reset()
    start = time.perf_counter()
    batch.rollout(steps, control=np.zeros((n, steps, character.model.nu)),
                  control_spec=int(mujoco.mjtState.mjSTATE_CTRL), record=("sensordata",))
    return time.perf_counter() - start


def report(wall: float, totals: dict[str, float], simulated: int,
           row: Callable[[str, float], None]) -> None:
    inside = totals.get("simulate + measure", 0.0)
    sim = totals.get("simulate (all of the closed loop)", 0.0)
    rollout = totals.get("Batch.rollout with the compiled callback", 0.0)
    fallback = totals.get("Python loop (failed simulations again)", 0.0)
    row("Batch.rollout with the compiled callback", rollout)
    row("closed loop: buffers, batch, probe, reshape", sim - rollout - fallback)
    row("Python loop (failed simulations again)", fallback)
    row("task measure()", inside - sim)
    for label in ("motion quality of each new best", "GEP tell", "checkpoints",
                  "final best: motion, best.json, trajectory"):
        row(label, totals.get(label, 0.0))
    named = inside + sum(totals.get(k, 0.0) for k in (
        "motion quality of each new best", "GEP tell", "checkpoints",
        "final best: motion, best.json, trajectory"))
    row("the rest (compile programs, cache keys, log, score)", wall - named)
    row("whole run", wall)
    print(f"simulated individuals: {simulated} of 5000")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    threads = default_threads()
    print(f"machine: {platform.machine()}, {threads} cores, MuJoCo {mujoco.__version__}")
    sampled: dict[int, Programs] = {}
    wall, totals, simulated = instrumented_run(args.seed, sampled)

    def row(label: str, seconds: float) -> None:
        print(f"  {label:55s} {seconds:7.2f} s  {100 * seconds / wall:5.1f} %")
    report(wall, totals, simulated, row)

    from emot.sim.model import load
    from emot.tasks.loader import load_task

    task = load_task("jumper")
    character = load(task.character, task.senses)
    steps = round(task.duration / character.model.opt.timestep)
    closed = opened = stand = 0.0
    n = 0
    for g in SAMPLED:
        c, o = open_loop_same_motions(character, sampled[g], steps, task.control_interval,
                                      threads)
        s = standing(character, sampled[g].shape[0], steps, threads)
        print(f"generation {g:2d}: {sampled[g].shape[0]:3d} new phenotypes, closed loop "
              f"{c:.2f} s, open loop of the same motions {o:.2f} s ({c / o:.3f}x), "
              f"standing {s:.2f} s (motions / standing {o / s:.3f}x)")
        closed, opened, stand, n = closed + c, opened + o, stand + s, n + sampled[g].shape[0]
    print(f"sampled generations together: closed / open loop of the same motions "
          f"{closed / opened:.3f}; the motions' physics / standing {opened / stand:.3f}")
    per = wall / simulated / (stand / n)
    print(f"whole run per simulated individual / standing physics per individual: {per:.3f}")


if __name__ == "__main__":
    main()
