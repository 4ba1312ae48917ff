"""Model tuning: physics cost and behaviour of the characters under other solver settings.

For each character, the controls of 100 random GEP controllers (closed loop on the shipped
model, 2000 steps) are replayed open-loop through `Batch.rollout` on variants of the model's
<option> and contacts, side by side in one process (3 alternating repeats, medians). Cost is
µs per simulation-step; behaviour is the share of simulations with a forbidden contact (the
Jumper's head, Madzia's trunk), the median distance the body travelled, and the median
distance between where it ends in the variant and in the shipped model.

"MuJoCo defaults" is where the models started (Euler, 100 solver iterations, 50 line-search
iterations); the shipped models use implicitfast, 20 and 10, pyramidal cones.

Run: .venv/bin/python benchmarks/model_tuning.py [--repeats 3]
"""

from __future__ import annotations

import argparse
import platform
import re
import statistics
import time

import mujoco
import numpy as np
from mujoco.batch import Batch

from emot.gep.evaluate import evaluate_each
from emot.gep.genome import GenomeSpec, random_population
from emot.gep.karva import compile_population
from emot.sim import model as sim_model
from emot.sim.rollout import Recording, default_threads, rollout

OPTION = re.compile(r"<option [^>]*/>", re.S)
SHIPPED = 'timestep="0.01" integrator="implicitfast" cone="pyramidal" iterations="20" ' \
          'ls_iterations="10"'
VARIANTS = {
    "shipped": SHIPPED,
    "MuJoCo defaults": 'timestep="0.01" integrator="Euler" iterations="100" ls_iterations="50"',
    "elliptic cone": SHIPPED.replace("pyramidal", "elliptic"),
    "5 iterations": SHIPPED.replace('"20"', '"5"').replace('"10"', '"5"'),
    "CG solver": SHIPPED + ' solver="CG"',
}
WATCH = {"jumper": ("head_hit", "base_pos"), "madzia": ("trunk_floor", "trunk_pos")}


def variant(xml: str, option: str) -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_string(OPTION.sub(f"<option {option}/>", xml, count=1))


def feet_only(xml: str) -> str:
    """Madzia: only the feet, the trunk and the box collide (not the leg capsules)."""
    return re.sub(r'(<geom name="leg\d_(upper|lower)")', r'\1 contype="0" conaffinity="0"', xml)


def controls_of(name: str, n: int, steps: int, threads: int) -> np.ndarray:
    character = sim_model.load(name)
    spec = GenomeSpec(("add", "sub", "mul", "div", "ifneg"), character.terminals, head=10,
                      n_genes=character.model.nu, n_constants=10)
    programs = compile_population(spec, random_population(np.random.default_rng(7), spec, n))
    trace = rollout(character, lambda x, out: evaluate_each(programs, x, out), n, steps,
                    Recording(("ctrl",)), nthread=threads)
    return np.ascontiguousarray(trace["ctrl"][:, 1:])


def replay(model: mujoco.MjModel, controls: np.ndarray, threads: int) -> tuple[float, np.ndarray]:
    batch = Batch(model, controls.shape[0], nthread=threads)
    batch.reset()
    start = time.perf_counter()
    out = batch.rollout(controls.shape[1], control=controls,
                        control_spec=int(mujoco.mjtState.mjSTATE_CTRL), record=("sensordata",))
    return time.perf_counter() - start, out["sensordata"]


def behaviour(model: mujoco.MjModel, sensors: np.ndarray, name: str) -> dict[str, np.ndarray]:
    contact, pos = WATCH[name]

    def cols(sensor: str) -> slice:
        s = model.sensor(sensor)
        return slice(s.adr[0], s.adr[0] + s.dim[0])

    hit = (sensors[:, :, cols(contact)][..., 0] > 0).any(axis=1)
    p = sensors[:, :, cols(pos)]
    travel = np.linalg.norm(p[:, -1, :2] - p[:, 0, :2], axis=1)
    return {"hit": hit, "end": p[:, -1, :2], "travel": travel}


def measure(name: str, n: int, steps: int, threads: int, repeats: int) -> list[dict]:
    xml = sim_model.load(name).xml
    models = {k: variant(xml, v) for k, v in VARIANTS.items()}
    if name == "madzia":
        models["feet-only contacts"] = variant(feet_only(xml), SHIPPED)
    controls = controls_of(name, n, steps, threads)
    times: dict[str, list[float]] = {k: [] for k in models}
    sensors: dict[str, np.ndarray] = {}
    for _ in range(repeats):
        for k, m in models.items():
            seconds, sensors[k] = replay(m, controls, threads)
            times[k].append(seconds)
    base = behaviour(models["shipped"], sensors["shipped"], name)
    shipped_s = statistics.median(times["shipped"])
    rows = []
    for k, m in models.items():
        b = behaviour(m, sensors[k], name)
        s = statistics.median(times[k])
        rows.append({"variant": k, "us": 1e6 * s / (n * steps), "vs_shipped": s / shipped_s,
                     "hit": float(b["hit"].mean()), "travel": float(np.median(b["travel"])),
                     "moved": float(np.median(np.linalg.norm(b["end"] - base["end"], axis=1)))})
    return rows


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--population", type=int, default=100)
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--threads", type=int, default=default_threads())
    p.add_argument("--repeats", type=int, default=3)
    a = p.parse_args()
    print(f"machine: {platform.machine()}, {default_threads()} cores, threads {a.threads}, "
          f"MuJoCo {mujoco.__version__}")
    for name in ("jumper", "madzia"):
        print(f"\n{name}: | variant | µs per sim-step | time ÷ shipped | forbidden contact | "
              "median travel | median end moved vs shipped |")
        for r in measure(name, a.population, a.steps, a.threads, a.repeats):
            print(f"| {r['variant']} | {r['us']:.1f} | {r['vs_shipped']:.2f} | "
                  f"{100 * r['hit']:.0f} % | {r['travel']:.2f} m | {r['moved']:.2f} m |")


if __name__ == "__main__":
    main()
