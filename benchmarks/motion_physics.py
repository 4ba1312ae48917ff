"""How the Jumper's physics settings change the quality of one fixed motion.

The motion: the hand-written hop of examples/hop_by_hand.py (square waves on the two leg
joints, then a servo back to the neutral pose near the target), the controller every 0.01 s
whatever the physics step. Each variant of the shipped jumper.xml (timestep, contact solref
and solimp, joint armature) is simulated with plain MuJoCo and judged by emot.quality: the
deepest sinking into the floor, chatter, where it ends. With `--controller RUN`, a run's
evolved controller (its best.json on its own model.xml) is replayed on the same variants.

Run: .venv/bin/python benchmarks/motion_physics.py [--controller RUN]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import mujoco
import numpy as np

from emot import quality
from emot.export import controller
from emot.sim.model import CHARACTERS

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))
from hop_by_hand import AMPLITUDE, BIAS, OMEGA, PHASE  # noqa: E402

VARIANTS = {  # name: (timestep, geom solref, geom solimp, armature of k0..k3[, geom margin])
    "dt 0.01, MuJoCo's contacts, no armature (before)": (0.01, None, None, None),
    "dt 0.01, stiffer impedance (solimp 0.99)": (0.01, None, "0.99 0.999 0.001 0.5 2",
                                                 None),
    "dt 0.01, underdamped contacts (solref 0.02 0.5)": (0.01, "0.02 0.5", None, None),
    "dt 0.005, solref 0.01, no armature": (0.005, "0.01 1", None, None),
    "dt 0.0025, solref 0.005, no armature": (0.0025, "0.005 1", None, None),
    "dt 0.005, solref 0.01, armature 0.05/0.05/0.2/0.05": (0.005, "0.01 1", None,
                                                            (0.05, 0.05, 0.2, 0.05)),
    "shipped: dt 0.005, solref 0.01, armature 0.05/0.2/0.2/0.05": (0.005, "0.01 1", None,
                                                                  (0.05, 0.2, 0.2, 0.05)),
    # contacts act from `margin` away (each geom's; a pair's is the sum): no late contact,
    # but the character rests that far above the floor
    "shipped + geom margin 2 mm": (0.005, "0.01 1", None, (0.05, 0.2, 0.2, 0.05), 0.002),
    "shipped + geom margin 4 mm": (0.005, "0.01 1", None, (0.05, 0.2, 0.2, 0.05), 0.004),
}


def variant(model: mujoco.MjModel, dt: float, solref: str | None, solimp: str | None,
            armature: tuple[float, ...] | None, margin: float = 0.0) -> mujoco.MjModel:
    """The model with these settings (all of them runtime fields: no recompiling)."""
    model.opt.timestep = dt
    model.geom_margin[:] = margin
    model.geom_solref[:] = [float(v) for v in (solref or "0.02 1").split()]
    model.geom_solimp[:] = [float(v) for v in (solimp or "0.9 0.95 0.001 0.5 2").split()]
    for k, a in enumerate(armature or (0.005,) * 4):  # 0.005: the joints' default before
        model.dof_armature[model.joint(f"k{k}").dofadr[0]] = a
    return model


def hand_hop(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    t, ahead = data.time, data.sensor("target").data[0]
    if ahead > 0.05:
        k1 = AMPLITUDE[0] * np.sign(np.sin(OMEGA * t) + BIAS[0])
        k2 = AMPLITUDE[1] * np.sign(np.sin(OMEGA * t + PHASE) + BIAS[1])
    else:
        k1, k2 = -3.0 * data.joint("k1").qpos[0], -3.0 * data.joint("k2").qpos[0]
    data.ctrl[:] = [0.0, k1, k2, 0.0]


def simulate(model: mujoco.MjModel, policy) -> tuple[dict[str, float], float, float]:
    """emot.quality of 20 s, frames every 0.01 s; distance to the target / start distance;
    the nearest contact at the end (m; above 0: resting above the floor)."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    every = max(1, round(0.01 / model.opt.timestep))
    frames = [(0.0, data.qpos.copy(), data.qvel.copy())]
    for step in range(round(20.0 / model.opt.timestep)):
        if step % every == 0:
            policy(model, data)
        mujoco.mj_step(model, data)
        mujoco.mj_forward(model, data)
        if (step + 1) % every == 0:
            frames.append((data.time, data.qpos.copy(), data.qvel.copy()))
    t, qpos, qvel = (np.array(x) for x in zip(*frames, strict=True))
    target = model.site("target").pos[:2]
    dist = np.hypot(*(qpos[-1, :2] - target)) / np.hypot(*(qpos[0, :2] - target))
    gap = min((float(c.dist) for c in data.contact[:data.ncon]), default=float("nan"))
    return quality.assess(model, t, qpos, qvel), float(dist), gap


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--controller", type=Path, help="a Jumper run folder to replay as well")
    a = p.parse_args()
    motions = {"hand-made hop": ((CHARACTERS / "jumper.xml").read_text(), hand_hop)}
    if a.controller:
        content = controller.read(a.controller / "best.json")

        def evolved(model, data, cache={}):  # noqa: B006 (one controller per model)
            ctl = cache.setdefault(id(model), controller.PortableController(content, model))
            ctl.control(data)

        motions[f"evolved ({a.controller})"] = ((a.controller / "model.xml").read_text(),
                                                evolved)
    print(f"MuJoCo {mujoco.__version__}")
    for name, (xml, policy) in motions.items():
        print(f"\n{name}\n| variant | sinking | chatter | final distance | tilt | "
              "nearest contact at the end |")
        print("|---|---|---|---|---|---|")
        for label, settings in VARIANTS.items():
            model = variant(mujoco.MjModel.from_xml_string(xml), *settings)
            q, dist, gap = simulate(model, policy)
            print(f"| {label} | {100 * q['penetration']:.2f} cm | {q['chatter']:.2f}/s | "
                  f"{100 * dist:.1f} % | {q['tilt']:.1f}° | {1000 * gap:+.1f} mm |")


if __name__ == "__main__":
    main()
