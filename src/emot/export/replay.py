"""Re-simulate a run's best controller from `model.xml` and `best.json` alone.

The portable controller drives plain MuJoCo (`mj_step`, `mj_forward`), as anyone could
without emot's batch machinery; the frames it records must equal `trajectory.npz`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.export import controller
from emot.export.files import replacing
from emot.export.trajectory import trajectory_name
from emot.sim.plain_loop import plain_loop

MAX_BYTES = 4 * 2**30  # a replay's recorded frames (a 20 s run records about 20 MB)


def simulate(run: Path, scenario: int = 0) -> dict[str, np.ndarray]:
    """time, qpos, qvel, xpos, xquat, sensordata `[F, ...]`, one frame every `frame_every`
    physics steps (as the run's trajectory files), in one of the scenarios best.json lists
    (the sites it moves put where it says)."""
    run = Path(run)
    content = controller.read(run / "best.json")
    path = run / content.get("model", "model.xml")
    try:
        model = mujoco.MjModel.from_xml_path(str(path))
    except ValueError as exc:
        raise EmotError(f"{path}: {' '.join(str(exc).split())}") from None
    place_sites(model, content, scenario, run / "best.json")
    ctl = controller.PortableController(content, model)
    steps = round(content["duration"] / content["timestep"])
    frames = steps // int(content.get("frame_every", 1)) + 1
    size = frames * (model.nq + model.nv + 7 * model.nbody + model.nsensordata) * 8
    if size > MAX_BYTES:
        raise EmotError(f"{run / 'best.json'}: duration {content['duration']:g} s would record "
                        f"{size / 2**30:.3g} GiB of frames; the limit is "
                        f"{MAX_BYTES / 2**30:g} GiB")
    return plain_loop(model, ctl.control, steps,
                      ("qpos", "qvel", "xpos", "xquat", "sensordata"),
                      int(content.get("frame_every", 1)), int(content["control_interval"]),
                      start_qpos(content, scenario, model.nq))


def place_sites(model: mujoco.MjModel, content: dict, scenario: int, origin: Path) -> None:
    """Move `model`'s sites where best.json's `scenario` puts them (`origin`: the file, for
    the error)."""
    for name, pos in scenarios(content)[scenario].items():
        try:
            model.site_pos[model.site(name).id] = pos
        except KeyError:
            raise EmotError(f"{origin}: scenario {scenario} moves site {name!r}, which the "
                            "model does not have") from None


def _listed(content: dict) -> list | None:
    """best.json's fitness.scenarios (None: one scenario, as the model is)."""
    fitness = content.get("fitness")
    return fitness.get("scenarios") if isinstance(fitness, dict) else None


def scenarios(content: dict) -> list[dict[str, list[float]]]:
    """The site positions of each scenario the controller was evolved in ([{}]: one, as
    the model is)."""
    listed = _listed(content)
    if not listed:
        return [{}]
    out = []
    for s in listed:
        moved = s.get("site_pos", {}) if isinstance(s, dict) else None
        if not isinstance(moved, dict) or not all(
                isinstance(p, list) and len(p) == 3 and all(isinstance(v, int | float)
                                                            for v in p)
                for p in moved.values()):
            raise EmotError("best.json: fitness.scenarios must list {site_pos: {site: [x, y, "
                            "z]}} objects")
        out.append(moved)
    return out


def start_qpos(content: dict, scenario: int, nq: int) -> np.ndarray | None:
    """The start qpos best.json lists for a scenario with a perturbed start (None: the
    model's own, after mj_resetData)."""
    listed = _listed(content)
    if not listed or "start_qpos" not in listed[scenario]:
        return None
    qpos = listed[scenario]["start_qpos"]
    if (not isinstance(qpos, list) or len(qpos) != nq or not all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in qpos)):
        raise EmotError(f"best.json: scenario {scenario}'s start_qpos must be {nq} numbers "
                        "(the model's qpos)")
    return np.array(qpos, np.float64)


@dataclass(frozen=True)
class Outcome:
    same: bool  # the replay equals the trajectory files, bit for bit
    message: str


def replay(run: Path, replace: bool = False) -> Outcome:
    """Re-simulate the controller file in each of its scenarios and compare with the
    trajectory files (trajectory.npz, trajectory-sK.npz). A difference is written beside
    (replay.npz, replay-sK.npz), never over it, unless `replace`."""
    run = Path(run)
    count = len(scenarios(controller.read(run / "best.json")))
    results = [_replay_one(run, k, replace) for k in range(count)]
    if all(same for same, _ in results):
        files = "trajectory.npz" if count == 1 else f"the {count} scenarios' trajectory files"
        return Outcome(True, f"{files} reproduced exactly")
    return Outcome(False, "; ".join(message for same, message in results if not same))


def _replay_one(run: Path, scenario: int, replace: bool) -> tuple[bool, str]:
    frames = simulate(run, scenario)
    name = trajectory_name(scenario)
    old = run / name
    same, names, worst, kept = False, None, None, {}
    if old.exists():
        with np.load(old, allow_pickle=False) as prev:
            same = all(k in prev and prev[k].shape == v.shape and np.array_equal(prev[k], v)
                       for k, v in frames.items())
            names = prev.get("body_names")
            kept = {k: prev[k] for k in ("site_names", "site_pos") if k in prev}
            if "qpos" in prev and prev["qpos"].shape == frames["qpos"].shape:
                worst = float(np.max(np.abs(prev["qpos"] - frames["qpos"])))
    if names is None:
        model = mujoco.MjModel.from_xml_path(str(run / "model.xml"))
        names = np.array([model.body(i).name for i in range(model.nbody)])
    if same:
        return True, f"{name} reproduced exactly"
    target = old if replace or not old.exists() else run / name.replace("trajectory", "replay")
    with replacing(target) as tmp, open(tmp, "wb") as fh:
        np.savez(fh, **frames, body_names=names, **kept)
    how = ("" if worst is None else f" (largest qpos difference {worst:.3g})")
    if target == old:
        return False, f"{name} rewritten from the replay{how}"
    return False, (f"the replay differs from {name}{how}; it is in {target}; --force replaces "
                   f"{name} and the artifacts with it")
