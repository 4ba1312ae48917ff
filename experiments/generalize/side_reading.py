"""How the distance-terminal setting's report seed 6 stops: a latch on the target's side (it
holds once the lamp has hopped just past the target), traced on the 20 held-out targets.

Its legs' formulas (controllers/pinned-turn+10-6235195705530cf1.json; k1..k3 the joints'
angles on the right, d the `distance` sense, (tx, ty, tz) the target and (vx, vy, vz) the
base's velocity seen from the bearing, t the time, `div` protected) are

    k1 = ifneg(d - vx - ifneg(tx, t, vx), div(div(k2, tz), d * d), div(k2 * t, ifneg(k1, k1, vz)))
    k2 = vx * ifneg(0.0954 d + vx + tx, vz, (tx - vy) * ifneg(tx, vy, vx))
    k3 = vx * vz * (vx + vz)        (its ifneg(tx - tx, ...) and ifneg(-2.62, ...) are constant)

and the bearing is pinned: it turns at 6 rad/s while the target lies more than 0.25 m behind
(tx < -0.25), else points at 10 ty. The elbow and the head are driven only while the base
moves (both are products with vx). The knee's test is mostly the target's side: with the
target behind (tx < 0) it reads d - vx - t, negative once t > d - vx (after the first two
seconds, whatever the distance), and the knee's command is (k2 / tz) / d^2, positive (the elbow bent
back, k2 < 0, the target below the bearing, tz < 0) and large near the target: clipped at
+12 rad/s, it presses the knee into its +0.7 rad limit, the base stops and nothing moves
again. With the target ahead (tx >= 0) the test is d - 2 vx, positive unless the base
moves forward faster than d / 2, and the command is k2 t / vz (k2 t / k1 while the knee is
bent back): its sign follows the base's vertical velocity, and the lamp hops on. So it
stops where a hop carries it just past the target (less than 0.25 m, or the bearing turns
it back), and hops on while the target stays ahead: the distance mostly sets the command's
scale, not where it stops.

This probe runs the portable controller (plain MuJoCo, the run's own measures and success,
one simulation per target) and at every control step checks that the three leg commands
are the transcribed formulas (it stops if not). Per target: the verdict, the measured
distance, the target's side at the end (tx), the latch (from when to the end, at least the
last second, the knee at its limit with the command +12), and the share of the last
second's control steps in the knee's behind-branch.

    .venv/bin/python experiments/generalize/side_reading.py [--run KEY] [--root DIR]

(the run folder runs/KEY comes from the report seeds' command in RESULTS.md, `--seeds 6`;
the evolution is deterministic, so a fresh machine recreates it exactly.)
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from radius_reading import control_step, div, held_from, traced

HERE = Path(__file__).resolve().parent
SEED_6 = "pinned-turn+10-6235195705530cf1"
ELBOW_SLOPE = 0.09542224044579778  # 0.0954 above
KNEE_LIMIT = 0.69  # the latch: the knee within 0.01 rad of its +0.7 limit


def behind(s: dict[str, float]) -> bool:
    """The knee's test takes its first branch (the target's side decides, past t > d)."""
    tx = s["target[0]"]
    return s["distance"] - s["base_vel_b[0]"] - (s["t"] if tx < 0 else s["base_vel_b[0]"]) < 0


def expected(s: dict[str, float]) -> np.ndarray:
    """The transcribed legs' commands (k1, k2, k3), clipped as the controller clips them."""
    d, t, k1, k2 = s["distance"], s["t"], s["k1"], s["k2"]
    tx, ty, tz = s["target[0]"], s["target[1]"], s["target[2]"]
    vx, vy, vz = s["base_vel_b[0]"], s["base_vel_b[1]"], s["base_vel_b[2]"]
    del ty  # read by the bearing only
    knee = div(div(k2, tz), d * d) if behind(s) else div(k2 * t, k1 if k1 < 0 else vz)
    inner = vz if ELBOW_SLOPE * d + vx + tx < 0 else (tx - vy) * (vy if tx < 0 else vx)
    elbow = vx * inner
    head = vx * vz * (vx + vz)
    return np.clip([knee, elbow, head], [-12, -12, -6], [12, 12, 6])


def latched_from(rows: list[dict[str, float]], knee: np.ndarray, last: int) -> int | None:
    """The first control step from which the knee stays at its limit, pressed at +12, for
    the whole of at least the last `last` control steps (a knee that merely touches its
    limit at the end is no latch)."""
    at = (np.array([r["k1"] for r in rows]) >= KNEE_LIMIT) & (knee >= 12.0)
    return held_from(at) if at[-last:].all() else None


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", default=SEED_6, help="a run folder under ROOT/runs/ whose legs "
                   "are these formulas")
    p.add_argument("--root", type=Path, default=HERE)
    a = p.parse_args()
    folder = a.root / "runs" / a.run
    dt = control_step(folder)
    last = round(1.0 / dt)
    print("| held-out target | animator-grade | distance | target's side at the end (tx) "
          "| latched at | last second in the behind-branch |")
    print("|---|---|---|---|---|---|")
    for point, ok, m, rows in traced(folder, expected):
        knee = np.array([expected(r)[0] for r in rows])
        i = latched_from(rows, knee, last)
        side = rows[-1]["target[0]"]
        share = np.mean([behind(r) for r in rows[-last:]])
        print(f"| ({point[0]:.2f}, {point[1]:.2f}) | {ok} | {100 * m['distance']:.1f} % | "
              f"{'behind' if side < 0 else 'ahead'}, {side:+.3f} m | "
              + (f"{i * dt:.1f} s" if i is not None else "never")
              + f" | {100 * share:.0f} % |", flush=True)


if __name__ == "__main__":
    main()
