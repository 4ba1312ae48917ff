"""Is there a hop in the runs' own representation? A hand-structured knee formula of the
paper's function set (ifneg, +, -, *) and the invariant senses, on the round base with the
pinned bearing (#15, a probe of the search space, not of evolution).

hand_hop.py's hop reaches every held-out target on the disc, but it has a clock and a latch,
which a GEP program lacks: a program sees only the present senses. Here the hop is a reflex
on them, one knee formula (the bearing pinned_bearing.py's `turn` law at gain 10, the upper
arm and the head held at 0 by `-5 * angle`):

    knee = ifneg(target[0] - STOP, -5 * k1,                    # arrived: back to 0, stand
             ifneg(target[2] + PITCH,                          # the base not pitched forward:
                   ifneg(AHEAD,                                #   target straight ahead:
                         ifneg(k1 + 0.05, -RETURN * k1,        #     knee back toward 0 first,
                               A + B * target[0]),             #     then push (farther: harder)
                         -5 * k1),                             #   else wait for the bearing
                   -RETRACT))                                  # pitched forward: retract

(AHEAD: sideways within 5 % of the distance or 4 cm; the target's height seen from the
bearing, `target[2]`, is -0.07 m with the base flat and rises as the base pitches forward in
a hop, so it stands in for the hop's phase.) It has more nodes than a head of 10 holds, so a
yes would say a reflex hop exists, not that evolution can reach it; a no says this reflex
does not hop robustly.

The six numbers are drawn at random (`--samples`, `--seed`) and each setting is judged on the
16 training targets of tuning seeds 101-104 (hand_hop.points), through the portable
controller, with the packaged Jumper's measures and success (one_target.judged).

    .venv/bin/python experiments/generalize/formula_hop.py [--samples 40] [--seed 1]
"""

from __future__ import annotations

import argparse
from collections import Counter
from typing import Any

import mujoco
import numpy as np
from failures import failed_checks
from hand_hop import built, points
from one_target import judged
from transfer_probe import LAW_TEXT

from emot.export import controller
from emot.run import runner

AHEAD = "target[1] * target[1] - 0.0025 * target[0] * target[0] - 0.0016"
RANGES = {"A": (6.0, 9.5), "B": (0.0, 2.0), "PITCH": (0.02, 0.06), "RETURN": (3.0, 8.0),
          "RETRACT": (5.0, 12.0), "STOP": (0.03, 0.08)}  # rad/s, rad/s per m, m, 1/s, rad/s, m


def knee(p: dict[str, float]) -> str:
    """The knee formula above with the numbers of `p`."""
    hop = f"ifneg(k1 + 0.05, -{p['RETURN']!r} * k1, {p['A']!r} + {p['B']!r} * target[0])"
    return (f"ifneg(target[0] - {p['STOP']!r}, -5 * k1, ifneg(target[2] + {p['PITCH']!r}, "
            f"ifneg({AHEAD}, {hop}, -5 * k1), -{p['RETRACT']!r}))")


def content(run: runner.Run, knee_formula: str) -> dict[str, Any]:
    """A controller file (best.json's content) for the four formulas."""
    ch = run.character
    formulas = [LAW_TEXT["turn"].format(gain=10.0), knee_formula, "-5 * k2", "-5 * k3"]
    timestep = float(ch.model.opt.timestep)
    return {"format": controller.FORMAT, "timestep": timestep,
            "control_interval": run.sim.control_interval, "duration": run.duration,
            "frame_every": run.sim.frame_every, "semantics": controller.SEMANTICS,
            "terminals": controller.terminals(ch), "functions": ["add", "sub", "mul", "ifneg"],
            "output_clipping": {a: [float(v) for v in ch.ctrlrange[i]]
                                for i, a in enumerate(ch.actuators)},
            "genes": [{"actuator": a, "expression": f}
                      for a, f in zip(ch.actuators, formulas, strict=True)]}


def row(run: runner.Run, p: dict[str, float], where: np.ndarray) -> str:
    c = content(run, knee(p))
    results = [judged(run, mujoco.MjModel.from_xml_string(run.character.xml),
                      lambda m: controller.PortableController(c, m).control, point,
                      round(c["duration"] / c["timestep"]), c["frame_every"],
                      c["control_interval"]) for point in where]
    return f"| {', '.join(f'{v:.3g}' for v in p.values())} | " + cells(results, 0)


def cells(results: list[tuple[bool, dict[str, float]]], decimals: int) -> str:
    """A row's last five cells: animator-grade, within 5 %, median distance, fallen, and
    the checks failed with their counts."""
    d = np.array([m["distance"] for _, m in results])
    failing = Counter(x for _, m in results for x in failed_checks(m))
    return (f"{sum(ok for ok, _ in results)} | {int(np.sum(d <= 0.05))} | "
            f"{100 * np.median(d):.{decimals}f} % | {sum(m['tilt'] > 20 for _, m in results)} | "
            + (", ".join(f"{n} {k}" for n, k in failing.most_common()) or "none") + " |")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--samples", type=int, default=40)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    run = built("round")
    where = points(run, "training")
    rng = np.random.default_rng(a.seed)
    print(f"| {', '.join(RANGES)} | animator-grade (of {len(where)}) | within 5 % | median "
          "distance | fallen (tilt > 20°) | checks failed (targets) |\n" + "|---" * 6 + "|")
    for _ in range(a.samples):
        print(row(run, {k: float(rng.uniform(*r)) for k, r in RANGES.items()}, where),
              flush=True)


if __name__ == "__main__":
    main()
