"""Can any controller take this lamp to every target? A hand-written one, on the square base
and on a round one (#15, a probe of the physics, not of evolution).

The controller (a clock and one latch, so not a program of the paper's function set):
- the bearing points: the pinned law at gain 10 (`turn`), while the base lies flat (the
  target's height seen from the bearing within 3 cm of its resting value), else 0;
- the leg hops in cycles of 0.6 s. At the start of a cycle it decides, and keeps to it for
  the cycle: if the base is flat, the target is ahead (sideways under 5 % of its distance,
  or under 4 cm) and farther than 4 cm, the knee drives at +A for the first 30 % of the
  cycle and −A for the rest, A = 6 + distance / 0.045 rad/s clipped to [7.5, 11.5], a
  shorter hop for a nearer target (measured from rest, 0.6 s cycles: 0.09 m at A = 8, 0.27
  m at 12); otherwise the knee goes back to 0;
- the upper arm and the head are held at 0 (command −5 × angle), the knee too when not
  hopping; under 0.1 rad/s the gears' friction holds them still.

Its five numbers (cycle, share, amplitude law, cap) were chosen on the training targets of
tuning seeds 101–104 (16 targets: `--targets training`) and then judged once on the 20
held-out targets, on each base, with the packaged Jumper's measures and success.

    .venv/bin/python experiments/generalize/hand_hop.py [--targets held-out|training]
        [--bases square,round] [--highs 11.5[,...]] [--ramps 0[,...]]
        [--verbose]
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import tempfile
from collections import Counter
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np
from failures import failed_checks, line
from one_target import judged
from pointing_probe import command

from emot.run import config as cfg
from emot.run import runner, targets

HERE = Path(__file__).resolve().parent
TASKS = {"square": HERE / "variants" / "jumper_invariant.py",
         "round": HERE / "variants" / "jumper_round.py"}
RESTING_HEIGHT = -0.07  # the target's height seen from the bearing of a lamp lying flat


@dataclasses.dataclass(frozen=True)
class Hop:
    cycle: float = 0.6  # s
    push_share: float = 0.3  # of the cycle at +A, the rest at -A
    per_metre: float = 1 / 0.045  # A = 6 + distance * per_metre ...
    low: float = 7.5  # ... clipped to [low, high] rad/s
    high: float = 11.5
    stop: float = 0.04  # m: no hop nearer than this
    gain: float = 10.0  # the bearing: pinned_bearing's `turn` law
    flat: float = 0.03  # m around RESTING_HEIGHT
    ahead: float = 0.05  # sideways share of the distance ...
    side: float = 0.04  # ... or metres, that count as straight ahead
    ramp: float = 0.0  # s: the push's command rises from -A to +A over this long
    back: float = 1.0  # the rest of the cycle drives the knee at -back * A
    arm: float = 0.0  # rad: the upper arm (k2) is held here while the lamp hops, at 0 after

    def control(self, model: mujoco.MjModel) -> Callable[[mujoco.MjData], None]:
        """A control for plain_loop (it keeps the cycle's decision between calls)."""
        sensor = int(model.sensor("target").adr[0])
        joints = [int(model.joint(n).qposadr[0]) for n in ("k1", "k2", "k3")]
        decided = {"cycle": -1, "amplitude": 0.0}

        def control(data: mujoco.MjData) -> None:
            target = data.sensordata[sensor:sensor + 3]
            flat = abs(target[2] - RESTING_HEIGHT) < self.flat
            bearing = command("turn", self.gain, target)
            data.ctrl[0] = np.clip(bearing, -6, 6) if flat else 0.0
            cycle = int(data.time // self.cycle)
            if cycle != decided["cycle"]:
                go = (flat and target[0] > self.stop
                      and abs(target[1]) < max(self.ahead * target[0], self.side))
                amplitude = np.clip(6 + target[0] * self.per_metre, self.low, self.high)
                decided.update(cycle=cycle, amplitude=float(amplitude) if go else 0.0)
            hold = [-5.0 * data.qpos[j] for j in joints]
            a = decided["amplitude"]
            if a:
                into = data.time % self.cycle
                rise = min(1.0, into / self.ramp) if self.ramp else 1.0
                hold[0] = (a * (2 * rise - 1) if into < self.push_share * self.cycle
                           else -self.back * a)
                hold[1] = -5.0 * (data.qpos[joints[1]] - self.arm)
            data.ctrl[1:4] = hold
        return control


def judge(run: runner.Run, hop: Hop, point: np.ndarray) -> tuple[bool, dict[str, float]]:
    """The packaged success and measures of `hop` on one target (plain MuJoCo)."""
    model = mujoco.MjModel.from_xml_string(run.character.xml)
    return judged(run, model, hop.control, point, round(run.duration / model.opt.timestep),
                  run.sim.frame_every, run.sim.control_interval)


def built(base: str) -> runner.Run:
    with tempfile.TemporaryDirectory() as tmp:
        return runner.build(Path(tmp), cfg.replace(cfg.RunConfig(), task=str(TASKS[base])))


def points(run: runner.Run, which: str) -> np.ndarray:
    model, site, ring = run.character.model, run.config.target_site, run.config.target_radius
    if which == "held-out":
        return targets.held_out(model, site, ring)
    return np.concatenate([targets.training(model, s, 4, site, ring)
                           for s in (101, 102, 103, 104)])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--targets", choices=("held-out", "training"), default="held-out")
    p.add_argument("--bases", default="square,round")
    p.add_argument("--verbose", action="store_true", help="one line per target")
    p.add_argument("--highs", default=str(Hop.high),
                   help="the amplitude's caps to compare (rad/s, comma-separated)")
    p.add_argument("--ramps", default=str(Hop.ramp),
                   help="the push's rise times to compare (s, comma-separated; 0: a step)")
    a = p.parse_args()
    print("| base | cap | ramp | targets | animator-grade | within 5 % | median distance | "
          "fallen (tilt > 20°) | checks failed (targets) |\n" + "|---" * 9 + "|")
    runs = {base: built(base) for base in a.bases.split(",")}  # one build per base
    settings = itertools.product(runs, map(float, a.highs.split(",")),
                                 map(float, a.ramps.split(",")))
    for base, high, ramp in settings:
        run, hop = runs[base], Hop(high=high, ramp=ramp)
        results = []
        for point in points(run, a.targets):
            results.append(judge(run, hop, point))
            if a.verbose:
                print(f"  {base}: {'pass' if results[-1][0] else 'fail'} "
                      + line(point, results[-1][1]), flush=True)
        d = np.array([m["distance"] for _, m in results])
        failing = Counter(c for _, m in results for c in failed_checks(m))
        print(f"| {base} | {high:g} rad/s | {ramp:g} s | {a.targets} ({len(results)}) | "
              f"{sum(ok for ok, _ in results)} | "
              f"{int(np.sum(d <= 0.05))} | {100 * np.median(d):.1f} % | "
              f"{sum(m['tilt'] > 20 for _, m in results)} | "
              + (", ".join(f"{n} {c}" for n, c in failing.most_common()) or "none") + " |",
              flush=True)


if __name__ == "__main__":
    main()
