"""A hand-written (not evolved) Jumper controller: the physics supports the task.

The two leg joints follow a bang-bang rhythm (a square wave of period 1 s with a phase shift
between them), which hops the Jumper forward; once the target is less than 5 cm ahead of the
bearing, the legs return to the neutral pose and it stands. Run:

    .venv/bin/python examples/hop_by_hand.py
"""

from __future__ import annotations

import numpy as np

from emot.sim import model as sim_model
from emot.sim.rollout import Recording, Trace, rollout

OMEGA, PHASE = 6.2, 4.3  # rad/s of the rhythm, phase of the upper leg
AMPLITUDE = (-10.3, -9.6)  # target velocities of k1 and k2 (rad/s)
BIAS = (0.45, -0.38)  # offsets of the two square waves (duty cycle)


def hand_policy(character: sim_model.Character):
    """A batch policy (inputs [N, C] -> ctrl [N, nu]) for the Jumper."""
    col = {name: i for i, name in enumerate(character.terminals)}

    def policy(x: np.ndarray, out: np.ndarray) -> None:
        t, ahead = x[:, col["t"]], x[:, col["target[0]"]]
        hop = ahead > 0.05
        k1 = AMPLITUDE[0] * np.sign(np.sin(OMEGA * t) + BIAS[0])
        k2 = AMPLITUDE[1] * np.sign(np.sin(OMEGA * t + PHASE) + BIAS[1])
        out[:, 0] = 0.0
        out[:, 1] = np.where(hop, k1, -3.0 * x[:, col["k1"]])
        out[:, 2] = np.where(hop, k2, -3.0 * x[:, col["k2"]])
        out[:, 3] = 0.0

    return policy


def hop(duration: float = 20.0) -> tuple[sim_model.Character, Trace]:
    from emot.tasks.jumper import TASK

    character = sim_model.load("jumper")
    steps = round(duration / character.model.opt.timestep)
    # the controller every TASK.control_interval physics steps (the paper's 0.01 s)
    trace = rollout(character, hand_policy(character), 1, steps,
                    Recording(("sensordata",), 10), control_interval=TASK.control_interval)
    return character, trace


def main() -> None:
    character, trace = hop()
    base = trace["sensordata"][0][:, character.sensor_slice("base_pos")]
    target = character.model.site("target").pos
    start, end = (np.hypot(*(p[:2] - target[:2])) for p in (base[0], base[-1]))
    hits = int((trace["sensordata"][0][:, character.sensor_slice("head_hit")] > 0).sum())
    print(f"distance to the target: {start:.2f} m -> {end:.3f} m; frames with a head hit: {hits}")


if __name__ == "__main__":
    main()
