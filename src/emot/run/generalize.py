"""A finished run's best controller on targets it was not evolved for (#15): the held-out
set (emot.run.targets), or any the user names. Each target is simulated through the run's
own machinery (the batch rollout, the task's measure and success), so on a training
target it reproduces the run's recorded motion exactly.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Any

import numpy as np

from emot.errors import EmotError
from emot.export import controller
from emot.export.files import replacing
from emot.export.topview import top_view
from emot.gep.genome import GenomeSpec, Population, validate
from emot.gep.karva import compile_population
from emot.packaged import PACKAGED
from emot.run import config as cfg
from emot.run import runner, starts, targets
from emot.run.measure import measure_programs, simulate
from emot.sim.rollout import Trace

FORMAT = "emot-evaluation/1"


def best_individual(spec: GenomeSpec, best: dict[str, Any]) -> Population:
    """The best individual back from best.json's genes (symbols, Dc, constants)."""
    index = {name: i for i, name in enumerate(spec.symbol_names)}
    genes = best["genes"]
    try:
        symbols = np.array([[index[s] for s in g["symbols"]] for g in genes], np.int16)
        dc = np.array([g["dc"] for g in genes], np.int16).reshape(len(genes), -1)
        constants = np.array([g["constants"] for g in genes], np.float64).reshape(len(genes), -1)
    except (KeyError, TypeError, ValueError) as exc:
        raise EmotError(f"best.json's genes do not fit the run's config ({exc})") from None
    pop = Population(symbols[None], dc[None], constants[None])
    validate(spec, pop)
    return pop


def finished(folder: Path, trust_task: bool = False) -> tuple[runner.Run, dict[str, Any]]:
    """The run as built for resuming it (its own config and model.xml) and its best.json."""
    folder = Path(folder)
    if not (folder / "best.json").exists():
        raise EmotError(f"{folder}: no best.json; evaluate a finished run")
    config = cfg.load_run(folder)
    if config.task not in PACKAGED:
        runner._check_trusted(folder, Path(config.task), trust_task)
    run = runner.build(folder, config, (folder / "model.xml").read_text())
    return run, controller.read(folder / "best.json")


def load(folder: Path, trust_task: bool = False) -> tuple[runner.Run, Population]:
    """The run as built for resuming it (its own config and model.xml) and its best."""
    run, content = finished(folder, trust_task)
    return run, best_individual(run.engine.spec, content)


Starts = list[tuple[float, dict[str, float]]]  # per target: (yaw degrees, joint offsets)


def _on(run: runner.Run, points: np.ndarray, begin: Starts | None = None) -> runner.Run:
    scenarios = targets.scenarios(points, run.config.target_site)
    if begin is not None:
        scenarios = starts.perturb(scenarios, begin)
    return dataclasses.replace(run, task=dataclasses.replace(run.task, scenarios=scenarios))


def motions(run: runner.Run, best: Population, points: np.ndarray,
            begin: Starts | None = None) -> Trace:
    """The best's motion on each target (from each start of `begin`, if given), with the
    fields trajectory.npz holds."""
    moved = _on(run, points, begin)
    return simulate(moved.character, moved.task, compile_population(run.engine.spec, best),
                    run.sim, fields=runner.TRAJECTORY_FIELDS)


def evaluate(run: runner.Run, best: Population, points: np.ndarray,
             begin: Starts | None = None) -> list[dict[str, Any]]:
    """Per target: where it is, its start (with `begin`: one perturbation per target), the
    task's measures and its success (None: no test)."""
    moved = _on(run, points, begin)
    programs = compile_population(run.engine.spec, best)
    measures, status, _ = measure_programs(moved.character, moved.task, programs, run.sim,
                                           run.config.generations)
    out = []
    for i, p in enumerate(points):
        one = {k: np.asarray(v[i:i + 1]) for k, v in measures.items()}
        ok = None if run.task.success is None else bool(np.all(run.task.success(one)))
        ok = None if ok is None else bool(ok and status[i] == 0)  # a failed simulation: no
        scenario = moved.task.scenarios[i]
        yaw, offsets = starts.of(scenario)
        start = ({"start_yaw": yaw, "joint_offsets": offsets}
                 if starts.is_perturbed(scenario) else {})
        out.append({"target": [float(v) for v in p], **start, "success": ok,
                    "measures": {k: float(v[0]) for k, v in one.items()}})
    return out


def training_starts(run: runner.Run) -> Starts:
    """The start perturbation of each scenario the run was evolved in."""
    return [starts.of(s) for s in run.task.scenarios]


def training_points(run: runner.Run) -> np.ndarray:
    """The targets the run was evolved for (its scenarios' moved site)."""
    site = run.config.target_site
    base = np.array(run.character.model.site(site).pos) if _has_site(run, site) else None
    pts = [s.site_pos.get(site, base) for s in run.task.scenarios]
    return np.array([p for p in pts if p is not None], np.float64).reshape(-1, 3)


def _has_site(run: runner.Run, site: str) -> bool:
    try:
        run.character.model.site(site)
    except KeyError:
        return False
    return True


def write(folder: Path, results: list[dict[str, Any]], trained: np.ndarray, start: np.ndarray,
          held_out: int, out: Path | None = None) -> tuple[Path, Path]:
    """evaluation.json and evaluation.svg (a top view) beside the run, or at `out`."""
    json_path = Path(out) if out else Path(folder) / "evaluation.json"
    svg_path = json_path.with_suffix(".svg")
    judged = [r for r in results if r["success"] is not None]
    content = {"format": FORMAT, "held_out": held_out, "targets": results,
               "training_targets": trained.tolist(), "start": start.tolist(),
               "successes": sum(r["success"] for r in judged), "judged": len(judged)}
    for path, text in ((json_path, json.dumps(content, indent=1) + "\n"),
                       (svg_path, top_view(results, trained, start))):
        with replacing(path) as tmp:
            tmp.write_text(text)
    return json_path, svg_path
