"""`emot play`: play.html, the evolved controller live in the browser on MuJoCo's own
WebAssembly build (#16). Drag the target, push the character, change a constant.

The page gets the run's model.xml and, per gene, its expression as the checked postfix
instructions of the controller grammar (`emot.gep.grammar`): the page evaluates them
with a stack and executes nothing else (no `eval`, no `new Function`). Everything is
inlined (three.js, the wasm loader, the wasm gzipped and base64-encoded): it opens offline
from `file://`. The npm build's MuJoCo version may differ from the Python one; the page says
which it runs, and the model is passed through `wasm_model` for it.
"""

from __future__ import annotations

import base64
import html
import json
import re
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from emot.errors import EmotError
from emot.export import controller, replay
from emot.export.files import replacing
from emot.export.geometry import shapes, sites
from emot.export.trajectory import Trajectory
from emot.gep import grammar
from emot.sim.root import root_body

HERE = Path(__file__).resolve().parent
VENDOR = HERE / "vendor"


def wasm_model(xml: str) -> str:
    """model.xml as the wasm build (MuJoCo 3.x) reads it. MuJoCo 4 writes velocity actuators
    as `<general ... input="vel">`, an attribute 3.x refuses; without it MuJoCo 4 simulates
    the same model bit for bit (tested), so the page drops it."""
    return re.sub(r'\s+input="vel"', "", xml)


def page_data(run: Path) -> dict[str, Any]:
    """What the page needs: the model text, terminals, genes as postfix programs, the
    shapes to draw, the target site, where the first scenario best.json lists puts the
    sites and the start pose (a run over several targets moves the target), and the
    recorded root path to compare with."""
    run = Path(run)
    best = controller.read(run / "best.json")
    xml = (run / best.get("model", "model.xml")).read_text()
    model = mujoco.MjModel.from_xml_string(xml)
    ctl = controller.PortableController(best, model)  # every field checked
    terminals = list(best["terminals"])
    slot = {name: i for i, name in enumerate(terminals)}
    genes = []
    for gene in best["genes"]:
        program = grammar.program(gene["expression"], set(best["functions"]), set(slot))
        genes.append({"actuator": gene["actuator"],
                      "index": int(ctl._actuator(model, gene["actuator"])),
                      "clip": ctl.clip[gene["actuator"]],
                      "program": [_instruction(ins, slot) for ins in program]})
    start = _first_scenario(run, best, model)  # moves model's sites: drawn where they are
    drawn = shapes(model) + sites(model)
    root = root_body(model)
    recorded = None
    if (run / "trajectory.npz").exists():
        traj = Trajectory.load(run)
        frames = traj.sample(10)
        recorded = {"time": np.round(traj.time[frames], 4).tolist(),
                    "root": np.round(traj.xpos[frames, root], 5).tolist()}
    site = "target" if _has_site(model, "target") else None
    return {
        "xml": wasm_model(xml),
        "timestep": best["timestep"], "control_interval": best["control_interval"],
        "duration": best["duration"],
        "terminals": [{"name": n, "kind": t["kind"],
                       "adr": ctl.addresses.get(n, -1)} for n, t in best["terminals"].items()],
        "genes": genes,
        "shapes": [{"body": s.body, "kind": s.kind, "size": s.size, "pos": s.pos,
                    "quat": s.quat, "rgba": s.rgba, "name": s.name} for s in drawn],
        "bodies": sorted({s.body for s in drawn if s.body != 0}),
        "root": root,
        "site": site,
        "site_id": -1 if site is None else int(model.site(site).id),
        "start": start,
        "recorded": recorded,  # the run's own root path at 10 frames/s, to compare with
        "python_mujoco": mujoco.__version__,
    }


def _first_scenario(run: Path, best: dict[str, Any], model: mujoco.MjModel
                    ) -> dict[str, Any]:
    """Put `model`'s sites where best.json's first scenario puts them, and return them with
    that scenario's start pose (None: the model's own): the page starts the motion the run
    recorded as its trajectory.npz, not one at the model's default target."""
    replay.place_sites(model, best, 0, run / "best.json")
    qpos = replay.start_qpos(best, 0, model.nq)
    return {"site_pos": model.site_pos.ravel().tolist(),
            "qpos": None if qpos is None else qpos.tolist()}


def _instruction(ins: tuple, slot: dict[str, int]) -> list:
    """Postfix as JSON: ["n", value] ["t", terminal] ["neg"] ["b", op] ["c", name, arity]."""
    kind = ins[0]
    if kind == "number":
        return ["n", float(ins[1])]
    if kind == "name":
        return ["t", slot[ins[1]]]
    if kind == "neg":
        return ["neg"]
    if kind == "binary":
        return ["b", ins[1]]
    return ["c", ins[1], int(ins[2])]


def _has_site(model: mujoco.MjModel, name: str) -> bool:
    try:
        model.site(name)
    except KeyError:
        return False
    return True


def render(run: Path) -> str:
    data = page_data(run)
    page = (HERE / "play_template.html").read_text()
    wasm = base64.b64encode((VENDOR / "mujoco-wasm.wasm.gz").read_bytes()).decode()
    version = (VENDOR / "mujoco-wasm.version").read_text().strip()
    replacements = {
        "@TITLE@": html.escape(f"play - {Path(run).resolve().name}"),
        "@WASM_VERSION@": html.escape(version),
        "@PY_VERSION@": html.escape(mujoco.__version__),
        "@DATA@": json.dumps(data, separators=(",", ":")).replace("</", "<\\/"),
        "@WASM@": wasm,
        "@THREE@": (VENDOR / "three.min.js").read_text(),
        "@SCENE@": (HERE / "scene.js").read_text(),
        "@LOADER@": (VENDOR / "mujoco-wasm.js").read_text(),
    }
    for key, value in replacements.items():
        page = page.replace(key, value)
    return page


def write(run: Path, path: Path | None = None) -> Path:
    run = Path(run)
    if not (run / "best.json").exists():
        raise EmotError(f"{run}: no best.json; play a finished run")
    path = Path(path or run / "play.html")
    page = render(run)
    with replacing(path) as tmp:
        tmp.write_text(page)
    return path
