"""Does a clock make the hop a program? hand_hop.py's hop as one formula of the function set
with `sin` of the time terminal `t` (#15, a probe of the search space, not of evolution).

hand_hop.py's controller reaches every held-out target on the disc with a 0.6 s clock and a
latch; formula_hop.py found no reflex of the present senses alone that hops quickly and
safely. The time `t` is a terminal of every run (emot.sim.model), but under the runs'
function set (+ - * / IfNeg) a program of it is piecewise rational: it can switch at fixed
times, one node per switch, never periodically. With `sin` in the function set
(`--functions add,sub,mul,div,ifneg,sin`) a clock is one node. Here the hand hop is
rewritten without its latch:

    bearing = ifneg(FLAT, <pinned turn law, gain 10>, 0)         # turn only while flat
    knee    = ifneg(target[0] - STOP, -5 * k1,                    # arrived: back to 0
              ifneg(AHEAD, ifneg(sin(W * t + P) - C, -A,          # ahead: retract, or
                                 ifneg(FLAT, A, -A)),             #   push while flat
                    -5 * k1))                                     # else back to 0
    A       = 6 + target[0] / 0.045, clipped to [7.5, 11.5] by two ifneg

(W = 2 pi / CYCLE, P = pi (1/2 - SHARE), C = cos(pi SHARE): sin(W t + P) > C over the first
SHARE of each cycle, where hand_hop pushes; FLAT and AHEAD are hand_hop's tests written as
products, negative when true.) Where it departs from hand_hop, all for want of the latch:
arrival and "ahead" are judged at each instant, not once a cycle; the push waits for FLAT
at each instant, not at the cycle's start; and while the target lies ahead the knee is
always at +A or -A (hand_hop returns it by -5 k1 over a cycle it decides not to hop). The
upper arm and the head are held at 0 by `-5 * angle`. Judged through the portable
controller with the packaged Jumper's measures and success, on the 16 training targets of
tuning seeds 101-104, where `--grid` chooses among the settings of GRID (cycle, share, flat
band), or, once, with the chosen setting, on the 20 held-out targets.

    .venv/bin/python experiments/generalize/clock_hop.py --grid
    .venv/bin/python experiments/generalize/clock_hop.py [--targets training|held-out]
        [--cycle 0.6] [--share 0.3] [--flat 0.05] [--verbose]
"""

from __future__ import annotations

import argparse
import math
from typing import Any

import mujoco
import numpy as np
from failures import line
from formula_hop import cells, content
from hand_hop import RESTING_HEIGHT, Hop, built, points
from one_target import judged
from transfer_probe import LAW_TEXT

from emot.export import controller
from emot.run import runner

GRID = [(cycle, share, flat) for cycle, share in ((0.6, 0.3), (0.7, 0.3), (0.6, 0.35),
                                                  (0.8, 0.25)) for flat in (0.03, 0.05)]
HEADER = ("| targets | cycle, share, flat band | animator-grade | within 5 % | median distance "
          "| fallen (tilt > 20°) | checks failed (targets) |\n" + "|---" * 7 + "|")


def clipped(x: str, low: float, high: float) -> str:
    """`x` clipped to [low, high] with ifneg alone."""
    return f"ifneg({x} - {low!r}, {low!r}, ifneg({x} - {high!r}, {x}, {high!r}))"


def formulas(hop: Hop, share: float) -> tuple[str, str]:
    """(bearing, knee) of the docstring with hand_hop's numbers."""
    rise = f"(target[2] + {-RESTING_HEIGHT!r})"
    flat = f"{rise} * {rise} - {hop.flat ** 2!r}"
    bearing = f"ifneg({flat}, {LAW_TEXT['turn'].format(gain=hop.gain)}, 0)"
    # straight ahead: sideways^2 < max(ahead * distance, side)^2, as hand_hop's test
    ahead = (f"ifneg({hop.ahead!r} * target[0] - {hop.side!r}, "
             f"target[1] * target[1] - {hop.side ** 2!r}, "
             f"target[1] * target[1] - {hop.ahead ** 2!r} * target[0] * target[0])")
    amplitude = clipped(f"(6 + {hop.per_metre!r} * target[0])", hop.low, hop.high)
    w, phase = 2 * math.pi / hop.cycle, math.pi * (0.5 - share)
    window = f"sin({w!r} * t + {phase!r}) - {math.cos(math.pi * share)!r}"
    push = f"ifneg({window}, -{amplitude}, ifneg({flat}, {amplitude}, -{amplitude}))"
    knee = f"ifneg(target[0] - {hop.stop!r}, -5 * k1, ifneg({ahead}, {push}, -5 * k1))"
    return bearing, knee


def clock_content(run: runner.Run, hop: Hop, share: float) -> dict[str, Any]:
    """A controller file (best.json's content) of the docstring's formulas."""
    bearing, knee = formulas(hop, share)
    c = content(run, knee)
    c["functions"] = ["add", "sub", "mul", "ifneg", "sin"]
    c["genes"][0]["expression"] = bearing
    return c


def judge_all(run: runner.Run, hop: Hop, share: float, where: np.ndarray,
              verbose: bool) -> list[tuple[bool, dict[str, float]]]:
    c = clock_content(run, hop, share)
    results = []
    for point in where:
        results.append(judged(run, mujoco.MjModel.from_xml_string(run.character.xml),
                              lambda m: controller.PortableController(c, m).control, point,
                              round(c["duration"] / c["timestep"]), c["frame_every"],
                              c["control_interval"]))
        if verbose:
            print(f"  {'pass' if results[-1][0] else 'fail'} " + line(point, results[-1][1]),
                  flush=True)
    return results


def row(run: runner.Run, which: str, cycle: float, share: float, flat: float,
        verbose: bool = False) -> str:
    where = points(run, which)
    results = judge_all(run, Hop(cycle=cycle, flat=flat), share, where, verbose)
    return f"| {which} ({len(where)}) | {cycle} s, {share}, {100 * flat:g} cm | " + cells(
        results, 1)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grid", action="store_true",
                   help="every setting of GRID on the training targets")
    p.add_argument("--targets", choices=("held-out", "training"), default="training")
    p.add_argument("--cycle", type=float, default=Hop.cycle)
    p.add_argument("--share", type=float, default=Hop.push_share)
    p.add_argument("--flat", type=float, default=0.05,
                   help="m around the resting height that count as lying flat")
    p.add_argument("--verbose", action="store_true", help="one line per target")
    a = p.parse_args()
    run = built("round")
    print(HEADER, flush=True)
    if a.grid:
        for setting in GRID:
            print(row(run, "training", *setting), flush=True)
        return
    if a.verbose:
        bearing, knee = formulas(Hop(cycle=a.cycle, flat=a.flat), a.share)
        print(f"bearing = {bearing}\nknee = {knee}")
    print(row(run, a.targets, a.cycle, a.share, a.flat, a.verbose))


if __name__ == "__main__":
    main()
