"""Motion quality: whether a motion is one an animator would keep, measured the same way on
every run, whatever the task (DESIGN.md, "Motion quality").

The fitness is the animator's; these measures are the product's promise. Each one is a
plain function over recorded frames (arrays `[N, F, ...]` -> `[N]`, so a task's `measure`
can use it on a whole batch), and `assess` computes all of them for one recorded motion from
the run's own model. Each has a default threshold (`Thresholds`); a task may change them.

- upright (`tilt`, degrees): angle between the root body's z axis and the world's at the end;
- still (`still`, rad/s): the fastest joint over the last second (hinges and the root's
  rotation); `root_speed` (m/s): the root's fastest linear speed over the last second;
- chatter (`chatter`, 1/s): fast reversals per second of the worst joint: its velocity
  changes sign from one frame to the next while faster than 0.5 rad/s on both sides;
- penetration (`penetration`, m): the deepest contact of the character into the ground
  (the world's static geoms) over the recorded frames;
- airborne share (`airborne`): the share of frames in which nothing of the character
  touches the ground (judged for walkers only: a hop is airborne by design);
- jerk (`jerk`, m/s³): the root's RMS jerk (third derivative of its position).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import mujoco
import numpy as np

from emot.sim.root import root_body, root_free_joint

REVERSAL_SPEED = 0.5  # rad/s on both sides of a sign change: a visible jitter
WINDOW = 1.0  # seconds at the end over which a motion must be still


@dataclass(frozen=True)
class Thresholds:
    """Each measure passes below its threshold; None: not judged."""

    tilt: float | None = 20.0  # degrees
    still: float | None = 0.05  # rad/s
    root_speed: float | None = 0.05  # m/s
    chatter: float | None = 2.0  # fast reversals per second
    penetration: float | None = 0.01  # m
    airborne: float | None = None  # share of frames; walkers set it (e.g. 0.05)
    jerk: float | None = None  # m/s³; reported, judged only where a task asks

    def judge(self, quality: dict[str, Any]) -> dict[str, Any]:
        """Pass (True) / fail (False) per measure (per simulation for arrays); None where
        not judged."""
        out: dict[str, Any] = {}
        for k, limit in asdict(self).items():
            if k in quality:
                passed = None if limit is None else np.asarray(quality[k]) < limit
                out[k] = passed.item() if passed is not None and passed.ndim == 0 else passed
        return out


MEANING = {
    "tilt": "tilt of the root body at the end (0° upright)",
    "still": "fastest joint over the last second",
    "root_speed": "fastest speed of the root body over the last second",
    "chatter": "fast reversals per second of the worst joint (jitter)",
    "penetration": "deepest sinking into the ground",
    "airborne": "share of frames with nothing on the ground",
    "jerk": "RMS jerk of the root body",
}


def tilt(quat: np.ndarray) -> np.ndarray:
    """Degrees between a body's z axis and the world's, from its quaternion (w, x, y, z)."""
    q = np.asarray(quat, np.float64)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    cos = 1.0 - 2.0 * (q[..., 1] ** 2 + q[..., 2] ** 2)  # z of the rotated z axis
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


def last_window(time: np.ndarray, window: float = WINDOW) -> np.ndarray:
    """Frames within the last `window` seconds (a boolean mask over frames)."""
    time = np.asarray(time)
    return time >= time[-1] - window + 1e-9


def fastest(speeds: np.ndarray, time: np.ndarray, window: float = WINDOW) -> np.ndarray:
    """The largest |speed| of any channel `[N, F, J]` over the last `window` seconds: `[N]`."""
    s = np.abs(np.asarray(speeds)[:, last_window(time, window)])
    return s.reshape(s.shape[0], -1).max(axis=1, initial=0.0)


def reversals(speeds: np.ndarray, time: np.ndarray, speed: float = REVERSAL_SPEED
              ) -> np.ndarray:
    """Fast reversals per second of each joint `[N, F, J]` -> `[N, J]`: frames where the
    velocity changes sign while faster than `speed` on both sides."""
    v = np.asarray(speeds)
    a, b = v[:, :-1], v[:, 1:]
    fast = (a * b < 0) & (np.abs(a) > speed) & (np.abs(b) > speed)
    duration = max(float(time[-1] - time[0]), 1e-12)
    return fast.sum(axis=1) / duration


def chatter(speeds: np.ndarray, time: np.ndarray, speed: float = REVERSAL_SPEED
            ) -> np.ndarray:
    """Fast reversals per second of the worst joint: `[N]`."""
    return reversals(speeds, time, speed).max(axis=1, initial=0.0)


def penetration(dist: np.ndarray) -> np.ndarray:
    """The deepest penetration (m, >= 0) from contact distances `[N, F]` (negative inside)."""
    d = np.asarray(dist, np.float64)
    return np.maximum(0.0, -d.min(axis=1, initial=0.0))


def airborne(found: np.ndarray) -> np.ndarray:
    """Share of frames without ground contact, from contact counts `[N, F]`."""
    return np.mean(np.asarray(found) <= 0, axis=1)


def jerk(position: np.ndarray, time: np.ndarray) -> np.ndarray:
    """RMS jerk (m/s³) of a point `[N, F, 3]` sampled at uniform `time` steps: `[N]`."""
    p = np.asarray(position, np.float64)
    if p.shape[1] < 4:
        return np.zeros(p.shape[0])
    dt = float(time[1] - time[0])
    j = np.diff(p, n=3, axis=1) / dt**3
    return np.sqrt(np.mean(np.sum(j * j, axis=-1), axis=1))


@dataclass(frozen=True)
class Anatomy:
    """Where a character's measures live in its model: the root body (`emot.sim.root`), its
    hinges, and the ground (the world's geoms)."""

    root_body: int
    root_qpos: int  # qpos address of the root's free joint (-1: fixed root)
    root_dof: int
    hinge_dofs: np.ndarray
    body_of_geom_in_character: np.ndarray  # [ngeom] bool

    @staticmethod
    def of(model: mujoco.MjModel) -> Anatomy:
        root, free = root_body(model), root_free_joint(model)
        inside = _subtree(model, root)
        hinges = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE
                  and inside[model.jnt_bodyid[j]]]
        return Anatomy(root, int(model.jnt_qposadr[free]) if free >= 0 else -1,
                       int(model.jnt_dofadr[free]) if free >= 0 else -1,
                       np.array(model.jnt_dofadr[hinges], dtype=np.int64),
                       inside[model.geom_bodyid])


def _subtree(model: mujoco.MjModel, root: int) -> np.ndarray:
    inside = np.zeros(model.nbody, bool)
    inside[root] = True
    for b in range(root + 1, model.nbody):  # parents come before their children
        inside[b] = inside[model.body_parentid[b]]
    return inside


def ground_contacts(model: mujoco.MjModel, qpos: np.ndarray, anatomy: Anatomy
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Per frame: the smallest distance of a character-ground contact (0 when none) and the
    number of such contacts, by MuJoCo's collision detection at each recorded pose."""
    data = mujoco.MjData(model)
    world = model.geom_bodyid == 0
    dist = np.zeros(len(qpos))
    count = np.zeros(len(qpos), np.int64)
    for f, q in enumerate(qpos):
        data.qpos[:] = q
        mujoco.mj_fwdPosition(model, data)
        if data.ncon == 0:
            continue
        g = data.contact.geom[: data.ncon]
        mine = (anatomy.body_of_geom_in_character[g[:, 0]] & world[g[:, 1]]) | \
               (anatomy.body_of_geom_in_character[g[:, 1]] & world[g[:, 0]])
        if mine.any():
            dist[f] = min(0.0, float(data.contact.dist[: data.ncon][mine].min()))
            count[f] = int(mine.sum())
    return dist, count


def assess(model: mujoco.MjModel, time: np.ndarray, qpos: np.ndarray, qvel: np.ndarray,
           xpos: np.ndarray | None = None) -> dict[str, float]:
    """Every quality measure of one recorded motion (`qpos [F, nq]`, `qvel [F, nv]`)."""
    a = Anatomy.of(model)
    qvel = np.asarray(qvel)
    spin = [qvel[:, a.hinge_dofs]]
    out: dict[str, float] = {}
    if a.root_qpos >= 0:
        quat = qpos[-1, a.root_qpos + 3 : a.root_qpos + 7]
        out["tilt"] = float(tilt(quat))
        spin.append(qvel[:, a.root_dof + 3 : a.root_dof + 6])
        linear = qvel[None, :, a.root_dof : a.root_dof + 3]
        out["root_speed"] = float(fastest(np.linalg.norm(linear, axis=-1, keepdims=True),
                                          time)[0])
        root = qpos[None, :, a.root_qpos : a.root_qpos + 3]
    else:
        out["tilt"] = 0.0
        out["root_speed"] = 0.0
        root = np.asarray(xpos)[None, :, a.root_body] if xpos is not None else None
    out["still"] = float(fastest(np.concatenate(spin, axis=1)[None], time)[0])
    out["chatter"] = float(chatter(qvel[None, :, a.hinge_dofs], time)[0])
    dist, count = ground_contacts(model, np.asarray(qpos), a)
    out["penetration"] = float(penetration(dist[None])[0])
    out["airborne"] = float(airborne(count[None])[0])
    out["jerk"] = float(jerk(root, time)[0]) if root is not None else 0.0
    return out


FORMATS = {"tilt": "{:.1f}°", "still": "{:.3f} rad/s", "root_speed": "{:.3f} m/s",
           "chatter": "{:.2f}/s", "jerk": "{:.0f} m/s³"}


def format_value(name: str, value: float) -> str:
    if name == "penetration":
        return f"{value * 100:.2f} cm"
    if name == "airborne":
        return f"{value * 100:.1f} %"
    return FORMATS[name].format(value)


def describe(quality: dict[str, float], verdicts: dict[str, bool | None]) -> str:
    """One line: each measure with its unit and ✓ / ✗ (nothing where it is not judged)."""
    marks = {True: " ✓", False: " ✗", None: ""}
    return ", ".join(f"{k} {format_value(k, v)}{marks[verdicts.get(k)]}"
                     for k, v in quality.items())


def failing(measures: dict[str, float], thresholds: Thresholds) -> dict[str, float]:
    """The quality measures among `measures` that fail their threshold, with their values
    (the task's other measures, such as a distance, are not judged here)."""
    judged = thresholds.judge({k: v for k, v in measures.items()
                               if k in asdict(thresholds)})
    return {k: float(measures[k]) for k, ok in judged.items() if ok is False}


def verdict(quality: dict[str, float], thresholds: Thresholds) -> dict[str, Any]:
    """What a run folder and the log keep: values, pass/fail per measure, and whether every
    judged measure passes."""
    verdicts = thresholds.judge(quality)
    return {"values": quality, "passed": verdicts,
            "all_passed": all(v for v in verdicts.values() if v is not None)}
