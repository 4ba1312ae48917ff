"""Training and held-out targets: where a site (the Jumper's `target`) is put, so that one
controller is evolved for many goals and judged on goals it never saw (#15).

Targets lie on a ring around where the character's root body starts (default radius 1-2 m,
any direction, behind it too), at the site's own height. The training targets come from
the run's seed; the held-out set is one fixed set of 20 (its own seed, the same for every
run), and a training target is never drawn within `CLEARANCE` of a held-out one, so no run
trains on what it is judged on.
"""

from __future__ import annotations

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.sim.root import root_body
from emot.tasks.base import Scenario

RING = (1.0, 2.0)  # metres from the root body's start
HELD_OUT = 20
HELD_OUT_SEED = 151  # fixed: every run is judged on the same held-out targets
CLEARANCE = 0.1  # metres between a training target and every held-out one
MAX_ROUNDS = 1000  # rounds of n draws before a ring is judged too small to hold them
_TRAINING_STREAM = 0x7A26E7  # training targets draw from their own stream of the run's seed


def _ring(rng: np.random.Generator, n: int, centre: np.ndarray, z: float,
          radius: tuple[float, float]) -> np.ndarray:
    angle = rng.uniform(-np.pi, np.pi, n)
    r = np.sqrt(rng.uniform(radius[0] ** 2, radius[1] ** 2, n))  # uniform over the ring's area
    return np.column_stack([centre[0] + r * np.cos(angle), centre[1] + r * np.sin(angle),
                            np.full(n, z)])


def held_out(model: mujoco.MjModel, site: str = "target",
             radius: tuple[float, float] = RING) -> np.ndarray:
    """The 20 held-out targets `[20, 3]` (the same for every run on this character)."""
    middle, z = centre(model, site)
    return _ring(np.random.default_rng(HELD_OUT_SEED), HELD_OUT, middle, z, radius)


def training(model: mujoco.MjModel, seed: int, n: int, site: str = "target",
             radius: tuple[float, float] = RING) -> np.ndarray:
    """`n` training targets `[n, 3]` from the run's seed, none near a held-out target."""
    middle, z = centre(model, site)
    avoid = held_out(model, site, radius)
    rng = np.random.default_rng([seed, _TRAINING_STREAM])
    out: list[np.ndarray] = []
    for _ in range(MAX_ROUNDS):
        for p in _ring(rng, n, middle, z, radius):
            if len(out) < n and np.min(np.linalg.norm(avoid[:, :2] - p[:2], axis=1)) > CLEARANCE:
                out.append(p)
        if len(out) == n:
            return np.array(out)
    raise EmotError(f"target_radius {radius[0]:g}-{radius[1]:g} m leaves no room for {n} "
                    f"training targets {CLEARANCE:g} m from every held-out one; widen the "
                    "ring (--target-radius INNER,OUTER)")


def scenarios(points: np.ndarray, site: str = "target") -> tuple[Scenario, ...]:
    return tuple(Scenario({site: tuple(float(v) for v in p)}) for p in points)


def centre(model: mujoco.MjModel, site: str = "target") -> tuple[np.ndarray, float]:
    """The ring's centre (the root body's start, x y) and the site's height."""
    try:
        sid = model.site(site).id
    except KeyError:
        names = ", ".join(model.site(i).name for i in range(model.nsite)) or "none"
        raise EmotError(f"the character has no site {site!r} to move (its sites: {names})") \
            from None
    if model.site_bodyid[sid] != 0:  # site_pos is in its body's frame, and it may move
        raise EmotError(f"site {site!r} is on body {model.body(model.site_bodyid[sid]).name!r};"
                        " a target to move must be a site of <worldbody>")
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return np.array(data.xpos[root_body(model)][:2]), float(model.site_pos[sid][2])
