"""The evolution loop: ask -> simulate -> measure -> score -> tell, with a run folder.

Run folder: config.toml (resolved; `emot evolve --config` reproduces the run), model.xml
(exactly what was simulated), log.jsonl (one line per generation), checkpoint/state.npz
(written atomically after every generation), best.json (the portable controller) and
trajectory.npz (the best individual's motion) at the end.

Generations are numbered from 1 in the log and in the phase sqrt(p / P); the checkpoint holds
the population still to be evaluated, so resuming continues exactly where the run stopped.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from emot import quality
from emot.errors import EmotError, EmotNote
from emot.export import controller, logfile
from emot.export.files import replacing
from emot.export.trajectory import trajectory_name
from emot.gep.algorithm import Engine, GepState
from emot.gep.encode import encode
from emot.gep.fitness import adjusted, normalized
from emot.gep.genome import GenomeSpec, Population, validate
from emot.gep.held import Gene, HeldEngine
from emot.run import checkpoint, start_from, starts, targets, trust
from emot.run import config as cfg
from emot.run.measure import Simulation, simulate
from emot.run.phenotypes import Evaluation, Evaluator
from emot.sim.model import Character, character_path, from_xml, load
from emot.sim.rollout import Trace
from emot.tasks.base import Context, Scenario, Task
from emot.tasks.loader import PACKAGED, load_task

Hook = Callable[[dict[str, Any]], None]
TRAJECTORY_FIELDS = ("qpos", "qvel", "xpos", "xquat", "sensordata")


@dataclass
class Run:
    """Everything a run needs, built from its config and model."""

    folder: Path
    config: cfg.RunConfig
    task: Task
    character: Character
    engine: Engine | HeldEngine
    sim: Simulation
    executor: Any = None  # a concurrent.futures.Executor for the simulations (e.g. Dask)
    workers: int = 0  # the executor's workers: chunks per generation (0: this machine's cores)
    task_given: bool = False  # the task came as an object, not as config.task
    evaluator: Evaluator = field(init=False)
    files: dict[str, str] | None = None  # digests of config.toml and model.xml at the start

    def __post_init__(self) -> None:
        self.evaluator = Evaluator(self.task, self.character, self.engine.spec, self.sim,
                                   self.config.cache, executor=self.executor,
                                   workers=self.workers, aggregate=self.config.aggregate,
                                   task_ref="" if self.task_given else self.config.task)

    @property
    def duration(self) -> float:
        return self.sim.n_steps * float(self.character.model.opt.timestep)


@dataclass
class RunResult:
    folder: Path
    best: dict[str, Any]
    log: list[dict[str, Any]]
    finished: bool = True

    @property
    def best_fitness(self) -> float:
        return logfile.number(self.best["fitness"]["standardized"])


def default_folder(config: cfg.RunConfig, task: Task | None = None) -> Path:
    """Where a run goes unless told: runs/NAME-seedS, NAME the task's name (as the report
    and the errors call it)."""
    name = (task or load_task(config.task)).name
    safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in name).strip("._") or "run"
    return Path("runs") / f"{safe}-seed{config.seed}"


def build(folder: Path, config: cfg.RunConfig, xml: str | None = None,
          task: Task | None = None, executor: Any = None, workers: int = 0) -> Run:
    given = task is not None
    task = task or load_task(config.task)
    if xml is None and config.character and _differs(config.character, task.character):
        warnings.warn(EmotNote(f"the character is {config.character} (as given), not the "
                               f"task's own {task.character}"), stacklevel=2)
    new_run = xml is None
    if new_run:
        xml = load(config.character or task.character, task.senses).xml
    # exactly what is simulated, and what the run folder's model.xml holds
    character = from_xml(xml, str(folder / "model.xml"), task.senses)
    if config.targets:  # #15: many goals, drawn from the seed (emot.run.targets)
        points = targets.training(character.model, config.seed, config.targets,
                                  config.target_site, config.target_radius)
        task = dataclasses.replace(task, scenarios=targets.scenarios(points, config.target_site))
    if config.start_yaw or config.pose_noise:  # #15's second axis: perturbed starts
        each = tuple(s for s in task.scenarios for _ in range(config.starts))
        drawn = starts.training(character.model, config.seed, len(each), config.start_yaw,
                                config.pose_noise)
        task = dataclasses.replace(task, scenarios=starts.perturb(each, drawn))
    if new_run:
        _note_integrator(character.model)
    if config.gep.selection == "lexicase" and len(task.scenarios) < 2:
        raise EmotError("lexicase selection chooses parents on each scenario's own score, and "
                        "this task has one scenario: add --targets N or --starts N, or use "
                        "--selection tournament")
    spec = GenomeSpec(config.functions, character.terminals, head=config.head,
                      n_genes=character.model.nu, n_constants=config.constants,
                      constant_range=config.constant_range,
                      function_probability=config.function_probability)
    duration = config.duration or task.duration
    n_steps = round(duration / character.model.opt.timestep)
    if n_steps < 1:
        raise EmotError(f"duration {duration} s is shorter than one timestep")
    sim = Simulation(n_steps, config.frame_every or task.frame_every,
                     config.control_interval or task.control_interval, config.threads)
    _check_memory(config, task, character, sim)
    engine = Engine(spec, config.gep)
    if config.fixed:
        engine = HeldEngine(engine, held_genes(spec, character, config.fixed))
    return Run(folder, config, task, character, engine, sim, executor, workers, given)


def held_genes(spec: GenomeSpec, character: Character, fixed: tuple[tuple[str, str], ...]
               ) -> dict[int, Gene]:
    """`config.fixed`'s formulas as genes, by the index of the actuator each drives."""
    out = {}
    for actuator, text in fixed:
        if actuator not in character.actuators:
            raise EmotError(f"fixed: {actuator[:40]!r} is not an actuator of this "
                            f"character ({', '.join(character.actuators)})")
        try:
            out[character.actuators.index(actuator)] = encode(spec, text)
        except EmotError as exc:
            raise EmotError(f"fixed {actuator}: {exc}") from None
    return out


def _check_memory(config: cfg.RunConfig, task: Task, character: Character,
                  sim: Simulation) -> None:
    """Refuse, before allocating anything, a run whose one generation of recorded frames
    would not fit in half this machine's memory."""
    m = character.model
    widths = {"sensordata": m.nsensordata, "qpos": m.nq, "qvel": m.nv, "xpos": 3 * m.nbody,
              "xquat": 4 * m.nbody, "ctrl": m.nu}
    width = sum(widths.get(f, m.nq) for f in task.record) + 1
    frames = sim.n_steps // sim.frame_every + 1
    sims = config.gep.population_size * len(task.scenarios)
    need = float(sims) * frames * width * 8
    limit = _memory_limit()
    if need > limit:
        raise EmotError(
            f"one generation would record {need / 2**30:.3g} GiB ({sims} simulations x "
            f"{frames} frames x {width} values); the limit is {limit / 2**30:.3g} GiB (half "
            "this machine's memory): lower the duration or the population")


def _memory_limit() -> float:
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2
    except (ValueError, OSError, AttributeError):
        return 8 * 2**30


MARKER = ".emot-run"  # written into every run folder: what --force may replace
_LAYOUT = ("config.toml", "model.xml", "log.jsonl", "checkpoint")  # runs before the marker


def is_run_folder(folder: Path) -> bool:
    return (folder / MARKER).exists() or all((folder / n).exists() for n in _LAYOUT)


def _note_integrator(model: mujoco.MjModel) -> None:
    """Velocity motors with a force range are stable with MuJoCo's implicit integrators
    (the README's contract); another one runs, with a note."""
    integrator = model.opt.integrator
    if integrator not in (mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
                          mujoco.mjtIntegrator.mjINT_IMPLICIT):
        name = mujoco.mjtIntegrator(integrator).name.removeprefix("mjINT_").lower()
        warnings.warn(EmotNote(f"the character's integrator is {name}; velocity actuators "
                               "are stable with integrator=\"implicitfast\" (<option>)"),
                      stacklevel=3)


def _differs(given: str, own: str) -> bool:
    """Whether the character given differs from a task's own (a packaged name or a path;
    a task's own that does not exist differs too: the given one is what runs)."""
    try:
        own_path = character_path(own).resolve()
    except EmotError:
        return True
    return character_path(given).resolve() != own_path


def prepare_folder(folder: Path, force: bool) -> FolderLock:
    """An empty run folder, locked for this process (the lock is returned). `force`
    replaces an existing run folder, never any other folder, never one being written."""
    if folder.exists() and any(folder.iterdir()):
        if not force:
            raise EmotError(f"{folder} already holds a run; use `emot resume {folder}` to "
                            "continue it, --force to replace it, or --out for a new folder")
        if not is_run_folder(folder):
            raise EmotError(f"{folder} is not empty and is not an emot run folder (no "
                            f"{MARKER}); --force only replaces run folders")
        with FolderLock(folder):  # refuses a folder another process is writing
            shutil.rmtree(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        (folder / MARKER).write_text("an emot run folder: `emot evolve --force` may replace "
                                     "it\n")
    except OSError as exc:
        raise EmotError(f"cannot write to {folder}: {exc.strerror}") from None
    return FolderLock(folder).acquire()


def is_locked(folder: Path) -> bool:
    """Whether another process holds `folder`'s lock (is writing that run) right now."""
    if not (Path(folder) / ".lock").exists():
        return False
    try:
        FolderLock(folder).acquire().release()
    except EmotError:
        return True
    return False


class FolderLock:
    """An exclusive lock on a run folder (flock on `.lock` inside it) while a process
    writes the run; a second process is refused instead of interleaving the log."""

    def __init__(self, folder: Path):
        self.path = Path(folder) / ".lock"
        self.fd: int | None = None

    def acquire(self) -> FolderLock:
        import fcntl

        self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(self.fd)
            self.fd = None
            raise EmotError(f"{self.path.parent} is being written by another emot process; "
                            "wait for it to end, or use another --out") from None
        return self

    def release(self) -> None:
        if self.fd is not None:
            os.close(self.fd)  # closing the descriptor releases the flock
            self.fd = None

    def __enter__(self) -> FolderLock:
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


def evolve(config: cfg.RunConfig, folder: Path, force: bool = False,
           hooks: tuple[Hook, ...] = (), task: Task | None = None, executor: Any = None,
           workers: int = 0) -> RunResult:
    """Start a run in `folder` and evolve to the end (`task` overrides `config.task`;
    `executor` runs the simulations, e.g. on Dask workers, in `workers` chunks a
    generation)."""
    folder = Path(folder)
    # fail on bad input before touching the folder
    run = build(folder, config, task=task, executor=executor, workers=workers)
    first = None
    if config.start_from:
        config, first = _second_stage(config, folder, run.engine.spec)
        run.config = config
    if task is None and config.task not in PACKAGED:
        trust.remember(Path(config.task))  # the user chose to run this file
    lock = prepare_folder(folder, force)
    try:
        (folder / "config.toml").write_text(cfg.dumps(config))
        (folder / "model.xml").write_text(run.character.xml)
        (folder / "log.jsonl").write_text("")
        rng = np.random.default_rng(config.seed)
        state = run.engine.init(rng)  # drawn either way: a given start uses the same stream
        if first is not None:  # the source's genes, with this run's held ones
            held = run.engine.hold(first) if isinstance(run.engine, HeldEngine) else first
            state = dataclasses.replace(state, population=held)
        run.files = checkpoint.digests(folder)
        checkpoint.write(folder / "checkpoint", checkpoint.Checkpoint(
            state, rng.bit_generator.state, None, run.files))
        return _loop(run, state, rng, hooks)
    finally:
        lock.release()


def _second_stage(config: cfg.RunConfig, folder: Path, spec: GenomeSpec
                  ) -> tuple[cfg.RunConfig, Population]:
    """The population a run with `start_from` begins with, and its config as recorded: the
    source's absolute path and its population's digest (which the run is keyed by)."""
    source = Path(config.start_from).resolve()
    if source == folder.resolve():
        raise EmotError(f"--start-from {source} is the run's own folder; give another --out "
                        "(the source is read, never replaced)")
    first = start_from.population(source, spec, config.gep.population_size)
    now = start_from.digest(source)
    if config.start_digest and config.start_digest != now:
        raise EmotError(f"--start-from {source}: its population is not the one this config "
                        "started from (the folder was changed or replaced)")
    return cfg.replace(config, start_from=str(source), start_digest=now), first


def resume(folder: Path, hooks: tuple[Hook, ...] = (), task: Task | None = None,
           executor: Any = None, workers: int = 0, trust_task: bool = False) -> RunResult:
    """Continue a run from its last checkpoint (pass `task` if it was given as an object).
    A task file the run names is loaded only if this user ran that very file before, or
    with `trust_task` (emot.run.trust)."""
    folder = Path(folder)
    if not (folder / "config.toml").exists():
        raise EmotError(f"{folder} is not a run folder (no config.toml)")
    config = cfg.load_run(folder)
    if task is None and config.task not in PACKAGED:
        _check_trusted(folder, Path(config.task), trust_task)
    run = build(folder, config, (folder / "model.xml").read_text(), task, executor, workers)
    ck = checkpoint.read(folder / "checkpoint")
    checkpoint.check_unchanged(folder, ck)
    run.files = ck.files
    _check_fits(folder, run, ck)
    with FolderLock(folder):
        _restore_log(folder, ck)
        rng = np.random.default_rng()
        rng.bit_generator.state = ck.rng_state
        return _loop(run, ck.state, rng, hooks, ck.keeper)


def _check_trusted(folder: Path, path: Path, trust_task: bool) -> None:
    if not path.is_file():
        raise EmotError(f"{folder}: its task file {path} does not exist (config.toml names "
                        "it); put it back, or start a new run")
    if trust_task:
        trust.remember(path)
    elif not trust.trusted(path):
        raise EmotError(f"{folder} would run the task file {path}, which you have not run "
                        "as it is now; read it, then resume with --trust")


def _check_fits(folder: Path, run: Run, ck: checkpoint.Checkpoint) -> None:
    """The checkpoint's population must be one this run's engine can take: its size, its
    genome shapes and every symbol, Dc index and constant within the spec's ranges."""
    pop = ck.state.population
    where = f"{folder}: the checkpoint does not fit the run's config"
    if pop.size != run.config.gep.population_size:
        raise EmotError(f"{where} (population {pop.size}, config "
                        f"{run.config.gep.population_size})")
    try:
        validate(run.engine.spec, pop)
        if ck.keeper is not None:
            validate(run.engine.spec, ck.keeper.individual)
    except EmotError as exc:
        raise EmotError(f"{where}: {exc}") from None
    if ck.state.generation >= run.config.generations:
        raise EmotError(f"{where} (generation {ck.state.generation} of "
                        f"{run.config.generations}): nothing is left to evolve")


def _restore_log(folder: Path, ck: checkpoint.Checkpoint) -> None:
    """Keep the log lines the checkpoint covers (a kill may leave one more or one fewer)."""
    path = folder / "log.jsonl"
    lines = logfile.read(path, torn_tail=True)  # a kill may cut the last line short
    kept = [x for x in lines if x["generation"] < ck.state.generation]
    if ck.last_log is not None and (not kept or kept[-1]["generation"] < ck.state.generation):
        kept.append(ck.last_log)
    logfile.write(path, kept)


def _loop(run: Run, state: GepState, rng: np.random.Generator, hooks: tuple[Hook, ...],
          keeper: checkpoint.Keeper | None = None) -> RunResult:
    generations = run.config.generations
    judged: dict[bytes, dict[str, Any]] = {}  # the quality of each best so far, by phenotype
    while True:
        start, cpu = time.perf_counter(), time.process_time()
        context = Context(state.generation + 1, generations)
        pop = run.engine.ask(state)
        ev = run.evaluator.evaluate(pop, context)
        best, solved = kept(run, ev)
        keeper = keep(run, pop, ev, context, keeper)
        line = log_line(run, context, ev, time.perf_counter() - start, best)
        line["best_quality"] = _best_quality(run, pop.take(np.array([best])), judged)
        line["cpu_s"] = time.process_time() - cpu  # every thread of this process
        last = context.generation >= generations
        if last or solved or ev.fitness[best] <= run.config.stop_fitness:
            _append_log(run.folder, line)
            for hook in hooks:
                hook(line)
            return finish(run, deliver(run, pop, ev, best, context, keeper))
        state = run.engine.tell(rng, state, ev.fitness, cases=ev.cases)
        checkpoint.write(run.folder / "checkpoint", checkpoint.Checkpoint(
            state, rng.bit_generator.state, line, run.files, keeper))
        _append_log(run.folder, line)
        for hook in hooks:
            hook(line)


def _append_log(folder: Path, line: dict[str, Any]) -> None:
    logfile.append(folder / "log.jsonl", line)


def successes(run: Run, ev: Evaluation) -> np.ndarray | None:
    """Which individuals pass the task's success in every scenario (None: no success);
    judged once per evaluation (the log line, the stop and the keeper all ask)."""
    if run.task.success is None:
        return None
    if ev.passed is None:
        passed = np.ones(len(ev.fitness), bool)
        for s in range(len(run.task.scenarios)):
            verdict = run.task.success({k: v[:, s] for k, v in ev.measures.items()})
            passed &= np.asarray(verdict, bool).reshape(len(passed))
        ev.passed = passed
    return ev.passed


def fittest_passing(run: Run, ev: Evaluation) -> int | None:
    """The fittest individual that passes the task's success (None: none does, or the task
    has no success)."""
    passed = successes(run, ev)
    if passed is None or not passed.any():
        return None
    return int(np.flatnonzero(passed)[np.argmin(ev.fitness[passed])])


def kept(run: Run, ev: Evaluation) -> tuple[int, bool]:
    """The individual a generation keeps, and whether the run stops on it: the fittest, or
    with `stop_on_success` the fittest of those that pass the task's success, if any do."""
    passing = fittest_passing(run, ev) if run.config.stop_on_success else None
    if passing is None:
        return int(np.argmin(ev.fitness)), False
    return passing, True


def keep(run: Run, pop: Population, ev: Evaluation, context: Context,
         keeper: checkpoint.Keeper | None) -> checkpoint.Keeper | None:
    """With `keep_passing`, the keeper after this generation: its fittest that passes, if
    any does, else the keeper so far."""
    if not run.config.keep_passing:
        return None
    passing = fittest_passing(run, ev)
    if passing is None:
        return keeper
    return checkpoint.Keeper(pop.take(np.array([passing])), context.generation)


@dataclass(frozen=True)
class Delivery:
    """The individual a run delivers (best.json), the evaluation it was scored in, its row
    there, and how it was chosen (best.json's "kept")."""

    individual: Population
    ev: Evaluation
    index: int
    kept: dict[str, Any]


FITTEST = "the fittest of the last generation"
FIRST_PASSING = ("the fittest that passes the task's success, in the first generation with "
                 "one (stop on success)")
LAST_PASSING = ("the fittest that passes the task's success, in the last generation with "
                "one (keep passing)")


def deliver(run: Run, pop: Population, ev: Evaluation, best: int, context: Context,
            keeper: checkpoint.Keeper | None) -> Delivery:
    """What a run ends with: the generation's kept individual `best`, unless the keeper
    passes where `best` does not (then the keeper, re-scored in its own generation, whose
    phase its fitness depends on)."""
    passes = successes(run, ev)
    here = {"generation": context.generation,
            "passes": None if passes is None else bool(passes[best])}
    if keeper is None or passes is None or passes[best]:
        rule = FIRST_PASSING if run.config.stop_on_success and here["passes"] else FITTEST
        return Delivery(pop.take(np.array([best])), ev, best, {**here, "rule": rule})
    last = {**here, "standardized": float(ev.fitness[best])}
    kept_info = {"generation": keeper.generation, "passes": True, "rule": LAST_PASSING,
                 "last_fittest": last}
    if keeper.generation == context.generation:
        index = fittest_passing(run, ev)
        return Delivery(pop.take(np.array([index])), ev, index, kept_info)
    again = run.evaluator.evaluate(keeper.individual,
                                   Context(keeper.generation, run.config.generations))
    return Delivery(keeper.individual, again, 0, kept_info)


def log_line(run: Run, context: Context, ev: Evaluation, wall: float,
             best: int | None = None) -> dict[str, Any]:
    """One generation's log line; `best` is the individual it keeps (default: the fittest)."""
    std = ev.fitness
    finite = np.isfinite(std)
    adj = adjusted(std)
    norm = normalized(adj)
    best = int(np.argmin(std)) if best is None else best
    success = run.task.success(_mean_measures(ev, best)) if run.task.success else None
    return {
        "generation": context.generation,
        "best": float(std[best]),
        "mean": float(std[finite].mean()) if finite.any() else None,
        "median": float(np.median(std[finite])) if finite.any() else None,
        "best_adjusted": float(adj[best]),
        "mean_adjusted": float(adj.mean()),
        "best_normalized": float(norm[best]),
        "flagged": int((ev.status != 0).any(axis=1).sum()),
        "flagged_by": _flag_counts(ev.status),
        "mujoco_warnings": ev.warnings,
        "simulated": ev.simulated,
        "cache_hits": ev.cache_hits,
        "best_success": None if success is None else bool(np.all(success)),
        "successes": None if run.task.success is None else int(successes(run, ev).sum()),
        "best_measures": {k: float(v) for k, v in _mean_measures(ev, best).items()},
        "phase": context.phase,
        "wall_s": wall,
    }


def _best_quality(run: Run, best: Population, judged: dict[bytes, dict[str, Any]]
                  ) -> dict[str, Any]:
    """The motion quality of a generation's best (simulated again, once per phenotype)."""
    from emot.gep.karva import compile_population, expressed_key

    key = expressed_key(compile_population(run.engine.spec, best), 0)
    if key not in judged:
        judged[key] = judge_motion(run, best_motion(run, best))
    return judged[key]


def best_motion(run: Run, best: Population) -> Trace:
    """The motion of one individual with every field the artifacts need."""
    from emot.gep.karva import compile_population

    return simulate(run.character, run.task, compile_population(run.engine.spec, best),
                    run.sim, fields=TRAJECTORY_FIELDS)


def judge_motion(run: Run, trace: Trace) -> dict[str, Any]:
    """emot.quality of the first scenario's motion, judged by the task's thresholds."""
    values = quality.assess(run.character.model, trace.time, trace["qpos"][0],
                            trace["qvel"][0], trace["xpos"][0])
    return quality.verdict(values, run.task.quality)


def _flag_counts(status: np.ndarray) -> dict[str, int]:
    """Failed simulations by kind (see emot.sim.rollout.STATUS_NAMES)."""
    from emot.sim.rollout import STATUS_NAMES

    kinds, counts = np.unique(status[status != 0], return_counts=True)
    return {STATUS_NAMES[int(k)]: int(c) for k, c in zip(kinds, counts, strict=True)}


def _mean_measures(ev: Evaluation, i: int) -> dict[str, np.ndarray]:
    return {k: np.asarray(v[i].mean()) for k, v in ev.measures.items()}


def _per_scenario(run: Run, ev: Evaluation, i: int) -> list[dict[str, Any]]:
    """The best's measures and success in each scenario (what it was simulated in)."""
    out = []
    for s, scenario in enumerate(run.task.scenarios):
        measures = {k: np.asarray(v[i, s]) for k, v in ev.measures.items()}
        success = (None if run.task.success is None else
                   bool(np.all(run.task.success(measures))))
        out.append({"site_pos": {k: list(v) for k, v in scenario.site_pos.items()},
                    **_start(run, scenario),
                    "measures": {k: float(v) for k, v in measures.items()},
                    "success": success})
    return out


def _start(run: Run, scenario: Scenario) -> dict[str, Any]:
    """A perturbed start as best.json lists it: the drawn turn and offsets, and the start
    qpos a plain MuJoCo replay sets (emot.run.starts)."""
    if not starts.is_perturbed(scenario):
        return {}
    yaw, offsets = starts.of(scenario)
    return {"start_yaw": yaw, "joint_offsets": offsets,
            "start_qpos": starts.start_qpos(run.character.model, scenario).tolist()}


def fitness_block(run: Run, ev: Evaluation, index: int, trace: Trace) -> dict[str, Any]:
    """best.json's fitness: the score, the measures (mean over the scenarios), success (in
    every scenario), the motion quality of `trace` (the best's motion) and, with several
    scenarios, each one's measures and success."""
    measures = {k: float(v) for k, v in _mean_measures(ev, index).items()}
    per = _per_scenario(run, ev, index)
    if run.task.success is None:
        success = None
    elif len(per) > 1:  # a success in every scenario
        success = all(s["success"] for s in per)
    else:
        success = bool(np.all(run.task.success(_mean_measures(ev, index))))
    fitness = {"standardized": float(ev.fitness[index]),
               "adjusted": float(adjusted(ev.fitness[index:index + 1])[0]),
               "measures": measures,
               "success": success,
               "quality": judge_motion(run, trace)}
    if len(per) > 1 or per[0]["site_pos"] or "start_qpos" in per[0]:  # what replay needs
        fitness["scenarios"] = per
    return fitness


def controller_content(run: Run, best: Population, fitness: dict[str, Any]) -> dict[str, Any]:
    """best.json: the controller file of `best`, with the digest of the model.xml it was
    evolved on (readers refuse a model.xml that changed since). config.toml's is left out:
    it holds settings that change no result (threads), and best.json must not differ."""
    content = controller.controller_dict(
        run.engine.spec, run.character, best, float(run.character.model.opt.timestep),
        run.sim.control_interval, run.duration, fitness, run.sim.frame_every, run.task.name)
    model = (run.files or checkpoint.digests(run.folder))["model.xml"]
    content["files"] = {"model.xml": model}
    return content


def final_content(run: Run, d: Delivery) -> tuple[dict[str, Any], Trace]:
    """best.json's content for the delivered individual, and its motion."""
    trace = best_motion(run, d.individual)
    content = controller_content(run, d.individual, fitness_block(run, d.ev, d.index, trace))
    content["kept"] = d.kept
    return content, trace


def finish(run: Run, d: Delivery) -> RunResult:
    """Write trajectory.npz, then best.json (last: its presence means "finished", so a
    kill between the two leaves a run that resume continues); return the result."""
    content, trace = final_content(run, d)
    write_trajectory(run, trace)
    controller.write(run.folder / "best.json", content)
    log = logfile.read(run.folder / "log.jsonl")
    return RunResult(run.folder, content, log)


def write_trajectory(run: Run, trace: Trace) -> None:
    """trajectory.npz: the first scenario of the best's motion; trajectory-sK.npz: scenario
    K (K >= 1) of a task with several. Each holds the site positions it was simulated with
    (a scenario moves sites, e.g. the target)."""
    m = run.character.model
    names = np.array([m.body(i).name for i in range(m.nbody)])
    site_names = np.array([m.site(i).name for i in range(m.nsite)])
    for k, scenario in enumerate(run.task.scenarios):
        site_pos = np.array(m.site_pos, np.float64)
        for name, pos in scenario.site_pos.items():
            site_pos[m.site(name).id] = pos
        path = run.folder / trajectory_name(k)
        with replacing(path) as tmp, open(tmp, "wb") as fh:
            np.savez(fh, time=trace.time, **{f: v[k] for f, v in trace.data.items()},
                     body_names=names, site_names=site_names, site_pos=site_pos)


def load_run(folder: Path) -> RunResult:
    """A run's best controller and log; an unfinished run (no best.json yet: interrupted,
    or still running) has `finished=False`, its log so far and an empty `best`."""
    folder = Path(folder)
    if not (folder / "config.toml").exists():
        raise EmotError(f"{folder} is not a run folder (no config.toml)")
    log = logfile.read(folder / "log.jsonl")
    if not (folder / "best.json").exists():
        return RunResult(folder, {}, log, finished=False)
    return RunResult(folder, controller.read(folder / "best.json"), log)
