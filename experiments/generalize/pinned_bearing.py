"""A bearing that points, from the first generation: evolve the legs only (#15, a pilot).

Every steering controller the rows found scans: its bearing turns all run and the legs kick
when it points at the target (bearing_probe.py). A pointing bearing handed to those legs
stops them; a controller that points and then hops is a different program, and evolution
would have to find both halves together. Here the first half is given: every individual's
bearing gene is `gain * target[1]` (a velocity motor turning the bearing until the target
lies straight ahead, then, with the target's sideways coordinate near 0 and the gears'
friction, still) at the start and after every reproduction, so selection and the operators
work on the legs' and the head's genes alone. Their task is then the packaged one seen from
the bearing: hop straight ahead by as much as the target's distance says, and stop — the
single-target task, which 5 of 10 runs solve animator-grade, with the distance an input.

The runs are the rows' own (generalize.py's settings, seeds and training targets; the
packaged fitness, measures and success); only the bearing's gene is held. Judged on the 20
held-out targets as every row is (generalize.verdict).

    .venv/bin/python experiments/generalize/pinned_bearing.py --sizes 4 --seeds 101-104
        [--gain 2] [--law turn] [--gate 0.04] [--population 200] [--workers 2] [--report]
        [--first-task TASK [--first-root DIR]] [--attempts K]

With `--gate R` (a task that senses `distance`) the stop is given as well: every other gene
is held at `ifneg(distance - R, 0, command)` — each command 0, so each velocity motor holds
its joint, while the lamp is within R of the target — and only the commands evolve (Karva
position 3 on: at head 10, five of the ten head positions; `--head 15` gives them ten).
Runs in runs/pinned+GAIN-gateR-KEY/.

With `--first-task TASK` a run is a second stage (emot's `--start-from`): it begins from the
last population of the same run (flags, seed, so the same training targets) evolved with
TASK, its pin written again, and evolves with `--task` for its generations anew; the first
stage must have finished under `--first-root` (default `--root`).

With `--attempts K` each seed is a row's restarts (emot's `--stop-on-success --attempts K`):
attempts with seeds seed, seed + 1000, ... (other training targets each) until one passes
its training targets, at most K; the first that passes is delivered, else the fittest, and
a seed's CPU counts its attempts up to that one (RESULTS.md, "Restarts, counted": at one
run in sixteen passing, about 19 attempts a seed for a 0.7 chance).

Runs in runs/pinned+GAIN-KEY/ (not committed), summaries in results/pinned+GAIN-KEY.json,
verdicts in heldout/pinned+GAIN-KEY.json. A run cut short goes on from its last
checkpoint when the sweep is started again (the pin lives in this script's engine, which
`emot resume` does not know, so the script resumes it itself). emot itself now
holds genes (`emot evolve --fix 'k0=...'`, RunConfig.fixed: the whole gene written, exact
resume, constants within the run's range); this script keeps its own pin, which writes the
law's ORF only and allows a gain of 10, so that its runs stay the runs RESULTS.md reports.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import json
import shutil
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from contextlib import ExitStack
from pathlib import Path
from typing import Any

import generalize as driver  # this folder's driver: its runs and their flags
import numpy as np

from emot import api
from emot.errors import EmotError
from emot.gep.algorithm import Engine, GepState
from emot.gep.genome import Population
from emot.run import checkpoint, generalize, runner, start_from, sweep, trust
from emot.run import config as cfg
from emot.tasks.loader import PACKAGED


@dataclasses.dataclass(frozen=True)
class PinnedEngine:
    """An engine whose every population has gene 0 (the bearing) = `gain * target[1]`."""

    engine: Engine
    gain: float
    law: str = "proportional"
    gate: float = 0.0  # > 0: every other gene behind an arrival gate of this radius (m)

    @property
    def spec(self) -> Any:
        return self.engine.spec

    def pin(self, state: GepState) -> GepState:
        pop = pointing(self.spec, state.population, self.gain, self.law)
        return dataclasses.replace(state, population=gating(self.spec, pop, self.gate)
                                   if self.gate > 0 else pop)

    def init(self, rng: np.random.Generator) -> GepState:
        return self.pin(self.engine.init(rng))

    def ask(self, state: GepState) -> Population:
        return self.engine.ask(state)

    def tell(self, rng: np.random.Generator, state: GepState, fitness: np.ndarray,
             **kwargs: Any) -> GepState:
        return self.pin(self.engine.tell(rng, state, fitness, **kwargs))


LAWS = {  # the bearing's gene, as Karva symbols and the constants its `?`s read in turn
    "proportional": (("mul", "target[1]", "?"), ("gain",)),
    # a target more than BEHIND metres behind turns the bearing at TURN rad/s, then as
    # proportional; a target passed by less (a hop's overshoot on arrival) does not spin it
    "turn": (("ifneg", "add", "?", "mul", "target[0]", "?", "target[1]", "?"),
             ("turn", "behind", "gain")),
}
TURN = 6.0
BEHIND = 0.25


def pointing(spec: Any, pop: Population, gain: float, law: str = "proportional"
             ) -> Population:
    """`pop` with every bearing gene (the first) written by `law` (proportional: `gain *
    target[1]`, as bearing_probe.py)."""
    symbols, constants = LAWS[law]
    names, out = list(spec.symbol_names), pop.copy()
    out.genes[:, 0, :len(symbols)] = [spec.constant_symbol if s == "?" else names.index(s)
                                      for s in symbols]
    for i, c in enumerate(constants):  # the gene's i-th constant symbol reads constant i
        out.dc[:, 0, i] = i
        out.constants[:, 0, i] = {"gain": gain, "turn": TURN, "behind": BEHIND}[c]
    return out


# The arrival gate, `ifneg(distance - r, 0, command)`, as Karva positions 0-5: ifneg's
# arguments at 1-3, sub's at 4-5; position 3 (the command's root) is left to evolution. The
# `?`s read the gene's constants through Dc in ORF order: position 2's is always the first
# (it reads constant 0, held at 0), position 5's the second, or the third where the
# command's root is itself a `?` (it reads constant 1, held at r); the command's own `?`s
# read the other Dc entries, free.
GATE = {0: "ifneg", 1: "sub", 2: "?", 4: "distance", 5: "?"}


def gating(spec: Any, pop: Population, radius: float) -> Population:
    """`pop` with every gene but the bearing's behind the arrival gate: each leg's and the
    head's command is 0 (its velocity motor holds the joint) while the `distance` sense is
    under `radius`, and evolves freely otherwise (position 3 and everything it reads)."""
    names, out = list(spec.symbol_names), pop.copy()
    if "distance" not in names:
        raise EmotError("--gate needs a task that senses `distance` (e.g. "
                        "variants/jumper_round_head_distance.py)")
    if spec.head < 4:  # ifneg and sub in the head, and the command's root a function
        raise EmotError(f"--gate needs a head of at least 4 (this run's: {spec.head})")
    for position, symbol in GATE.items():
        out.genes[:, 1:, position] = (spec.constant_symbol if symbol == "?"
                                      else names.index(symbol))
    lone = out.genes[:, 1:, 3] == spec.constant_symbol  # the command is one constant
    out.dc[:, 1:, 0] = 0
    out.dc[:, 1:, 1] = np.where(lone, out.dc[:, 1:, 1], 1)
    out.dc[:, 1:, 2] = np.where(lone, 1, out.dc[:, 1:, 2])
    out.constants[:, 1:, 0] = 0.0
    out.constants[:, 1:, 1] = radius
    return out


def load(folder: Path) -> tuple[runner.Run, Population]:
    """A pinned run and its best, as generalize.load gives them, except that the bearing's
    constants (a gain of 10 lies outside Table 2's -6..6, from which the engine draws the
    other genes' constants) are accepted: the best is read against the run's genome with
    the constant range widened to hold them, and simulated as it was evolved."""
    run, content = generalize.finished(folder)
    pinned = [abs(c) for c in content["genes"][0]["constants"]]
    lo, hi = run.engine.spec.constant_range
    wide = dataclasses.replace(run.engine.spec, constant_range=(min(lo, -max(pinned)),
                                                                max(hi, max(pinned))))
    return run, generalize.best_individual(wide, content)


def load_any(folder: Path) -> tuple[runner.Run, Population]:
    """A finished run of this folder and its best: a pinned run's (its folder named
    pinned...) by `load`, whose gain lies outside Table 2's constant range, any other by
    generalize.load."""
    return (load if folder.name.startswith("pinned") else generalize.load)(folder)


def name(config: cfg.RunConfig, gain: float, law: str = "proportional", gate: float = 0.0
         ) -> str:
    gated = f"-gate{gate:g}" if gate > 0 else ""
    return (f"pinned{'' if law == 'proportional' else '-' + law}{gain:+g}{gated}-"
            f"{sweep.key(config)}")


def run_one(config: cfg.RunConfig, root: str, gain: float, law: str = "proportional",
            hooks: tuple[runner.Hook, ...] = (), gate: float = 0.0) -> dict:
    """Evolve one run with the pinned bearing and return its summary. A run a sweep cut
    short goes on from its last checkpoint, as if never stopped (sweep.run_one does so for
    emot's own runs; `emot resume` does not know the pin)."""
    folder = Path(root) / "runs" / name(config, gain, law, gate)
    if folder.exists() and runner.is_locked(folder):  # never touch a run another process writes
        raise EmotError(f"{folder} is being run by another process (the same sweep started "
                        "twice?); wait for it to end")
    if config.task not in PACKAGED:
        trust.remember(Path(config.task))  # as evolve() does: the user chose to run this file
    if (folder / "best.json").exists():
        result = runner.load_run(folder)
    else:
        engine = functools.partial(PinnedEngine, gain=gain, law=law, gate=gate)
        result = (_continued(folder, config, engine, hooks)
                  or _begun(folder, config, engine, hooks))
    # the key the run began under (the folder's name): a key depends on the task's code,
    # which an edit during a long sweep would change under a key computed again here
    return {**sweep.summarize(config, result), "key": folder.name, "gain": gain, "law": law,
            **({"gate": gate} if gate > 0 else {})}


def _begun(folder: Path, config: cfg.RunConfig, engine: Any,
           hooks: tuple[runner.Hook, ...]) -> runner.RunResult:
    """The run evolved from nothing in a fresh `folder`."""
    if folder.exists():
        shutil.rmtree(folder)  # cut short before its first checkpoint
    run = runner.build(folder, config)
    run.engine = engine(run.engine)
    first = None
    if config.start_from:
        config, first = second_stage(config, folder, run.engine)
        run.config = config
    lock = runner.prepare_folder(folder, force=False)
    try:
        (folder / "config.toml").write_text(cfg.dumps(config))
        (folder / "model.xml").write_text(run.character.xml)
        (folder / "log.jsonl").write_text("")
        rng = np.random.default_rng(config.seed)
        state = run.engine.init(rng)  # drawn either way, as evolve() does
        if first is not None:  # a second stage: the source's last population, pinned again
            state = run.engine.pin(dataclasses.replace(state, population=first))
        run.files = checkpoint.digests(folder)
        return runner._loop(run, state, rng, hooks)  # evolve()'s loop, with this engine
    finally:
        lock.release()


def second_stage(config: cfg.RunConfig, folder: Path, engine: PinnedEngine
                 ) -> tuple[cfg.RunConfig, Population]:
    """The population a run with `start_from` begins with (the source's last, a pinned
    run's), and its config as recorded, as runner.evolve takes them; the constants are
    checked against the range widened to the pin's (a gain of 10, a turn of 6 rad/s)."""
    source = Path(config.start_from).resolve()
    if source == folder.resolve():
        raise EmotError(f"--first-task: the first stage {source} is this run's own folder")
    lo, hi = engine.spec.constant_range
    bound = max(abs(lo), abs(hi), abs(engine.gain), TURN)
    wide = dataclasses.replace(engine.spec, constant_range=(-bound, bound))
    first = start_from.population(source, wide, config.gep.population_size)
    return (cfg.replace(config, start_from=str(source),
                        start_digest=start_from.digest(source)), first)


def _continued(folder: Path, config: cfg.RunConfig, engine: Any,
               hooks: tuple[runner.Hook, ...]) -> runner.RunResult | None:
    """The run carried on from its checkpoint (runner.resume's steps, with the pin and
    without its range check, which a gain of 10 fails); None where there is no complete
    checkpoint (never begun, or cut short before its first generation ended)."""
    try:
        ck = checkpoint.read(folder / "checkpoint")
    except EmotError:
        return None
    run = runner.build(folder, config, (folder / "model.xml").read_text())
    run.engine = engine(run.engine)
    checkpoint.check_unchanged(folder, ck)
    run.files = ck.files
    with runner.FolderLock(folder):
        runner._restore_log(folder, ck)
        rng = np.random.default_rng()
        rng.bit_generator.state = ck.rng_state
        return runner._loop(run, ck.state, rng, hooks, ck.keeper)


def summaries(a: argparse.Namespace, root: Path, configs: list[cfg.RunConfig]
              ) -> list[tuple[dict, int, float] | None]:
    """Each config's delivered run: its summary, the attempts it took and their CPU seconds
    in all; None for one neither cached nor run (--report). With `--attempts K` a config is
    run again with seeds seed + 1000 k (emot's restarts, api.ATTEMPT_STRIDE; other training
    targets each time) until an attempt passes its training targets, at most K times; the
    delivered run is the first that passes (in attempt order), else the fittest (the final
    adjusted fitness). What a seed costs counts its attempts up to the delivered one, as
    restarts one after another would; so that idle workers are used, the pool takes a
    seed's next attempt before its earlier ones end (the lowest attempt of any seed not yet
    passing first), and such an attempt past the first passing one is run and cached but
    neither delivered nor counted: what is reported does not depend on the order runs end
    in, nor on --workers."""
    attempts = max(1, getattr(a, "attempts", 1))
    ran: list[dict[int, dict]] = [{} for _ in configs]
    queued = [0] * len(configs)  # each seed's next attempt to submit
    pending: dict[Future, tuple[int, int, Path]] = {}
    with ExitStack() as stack:
        pool = None if a.report else stack.enter_context(ProcessPoolExecutor(a.workers))
        threads = max(1, 2 // max(1, a.workers))

        def submit(i: int) -> None:
            k, queued[i] = queued[i], queued[i] + 1
            c = cfg.replace(configs[i], seed=configs[i].seed + api.ATTEMPT_STRIDE * k)
            path = root / "results" / f"{name(c, a.gain, a.law, a.gate)}.json"
            if path.exists() or pool is None:
                job: Future = Future()
                job.set_result(json.loads(path.read_text()) if path.exists() else None)
            else:
                job = pool.submit(run_one, cfg.replace(c, threads=threads), str(root),
                                  a.gain, a.law, (), a.gate)
            pending[job] = (i, k, path)

        def fill() -> None:
            open_ = [i for i in range(len(configs)) if queued[i] < attempts
                     and not any(r["final"]["success"] for r in ran[i].values())]
            busy = sum(not job.done() for job in pending)
            for i in sorted(open_, key=lambda i: (queued[i], i)):
                if busy < max(1, a.workers):
                    busy += 1
                    submit(i)

        for i in range(len(configs)):
            submit(i)
        fill()  # idle workers take second attempts at once
        while pending:
            for job in wait(pending, return_when=FIRST_COMPLETED).done:
                i, k, path = pending.pop(job)
                summary = job.result()
                if summary is None:  # --report, not cached
                    continue
                if not path.exists():  # under the key the run began with
                    path.parent.mkdir(parents=True, exist_ok=True)  # a fresh --root has none
                    path.write_text(json.dumps(summary, indent=1) + "\n")
                ran[i][k] = summary
            fill()
    return [counted(r) for r in ran]


def counted(ran: dict[int, dict]) -> tuple[dict, int, float] | None:
    """A seed's delivered run, the attempts it took and their CPU seconds: its attempts in
    order up to the first that passes (all, when none does; a gap, --report's uncached
    attempt, ends them)."""
    order = []
    for k in range(len(ran)):
        if k not in ran:
            break
        order.append(ran[k])
        if ran[k]["final"]["success"]:
            break
    if not order:
        return None
    return delivered(order), len(order), sum(s["cpu_s"] for s in order)


def delivered(attempts: list[dict]) -> dict:
    """Of one config's attempts (in order), the first that passes its training targets,
    else the fittest (the highest final adjusted fitness; the first of equals)."""
    passing = [s for s in attempts if s["final"]["success"]]
    return passing[0] if passing else max(attempts, key=lambda s: s["final"]["adjusted"])


def add_pin_flags(p: argparse.ArgumentParser) -> None:
    """The flags that name a pinned row's runs, beside generalize.py's row flags."""
    p.add_argument("--gain", type=float, default=2.0, help="the bearing's gene: GAIN * "
                   "target[1]")
    p.add_argument("--law", choices=sorted(LAWS), default="proportional",
                   help=f"turn: at {TURN:g} rad/s while the target is more than {BEHIND:g} m "
                   "behind, then GAIN * target[1]")
    p.add_argument("--gate", type=float, default=0.0, help="every other gene written as "
                   "ifneg(distance - GATE, 0, command), the command evolved (metres; 0: none; "
                   "needs the `distance` sense)")
    p.add_argument("--first-task", default="", help="a second stage: each run starts from "
                   "the last population of the same run (flags, seed) evolved with this task, "
                   "under --first-root (default --root), its pin written again")
    p.add_argument("--first-root", type=Path, default=None, help="where the first stage's "
                   "runs/ are")
    p.add_argument("--attempts", type=int, default=1, help="restarts: run each seed again "
                   "(seed + 1000 k) until an attempt passes its training targets, at most "
                   "this many times; the first that passes is delivered, else the fittest")


def first_stage(a: argparse.Namespace, config: cfg.RunConfig) -> Path:
    """The folder of `config`'s first stage (--first-task): the same run evolved with that
    task, under --first-root (default --root)."""
    root = (a.first_root or a.root).resolve()
    return root / "runs" / name(cfg.replace(config, task=a.first_task), a.gain, a.law, a.gate)


def second_stages(a: argparse.Namespace, configs: list[cfg.RunConfig]
                  ) -> list[cfg.RunConfig]:
    """`configs`, each starting from its first stage (--first-task) where that has finished;
    those whose first stage has not are left out, with a line saying so."""
    out = []
    for c in configs:
        source = first_stage(a, c)
        if (source / "best.json").exists():
            out.append(cfg.replace(c, start_from=str(source)))
        else:
            print(f"seed {c.seed}: its first stage {source} has not finished (run it first)")
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    driver.add_row_flags(p)
    driver.add_sweep_flags(p)
    add_pin_flags(p)
    a = p.parse_args()
    if a.attempts < 1:
        p.error(f"--attempts must be 1 or more, not {a.attempts}")
    if a.attempts > 1 and a.first_task:
        p.error("--attempts with --first-task: an attempt's seed has no first stage of its "
                "own; run the first stage's restarts instead")
    root = a.root.resolve()
    print(driver.HEADER)
    for size in (int(s) for s in a.sizes.split(",")):
        configs = driver.row_configs(a, size)
        if a.first_task:
            configs = second_stages(a, configs)
        label = f"{driver.row_label(a, size)}, bearing {a.gain:g} target[1]" + (
            f" ({a.law})" if a.law != "proportional" else "") + (
            f", gate {a.gate:g} m" if a.gate > 0 else "") + (
            f", from {Path(a.first_task).stem}" if a.first_task else "")
        for c, got in zip(configs, summaries(a, root, configs), strict=True):
            if not got:
                continue
            s, ran, cpu_s = got
            h = driver.cached_verdict(root / "heldout" / f"{s['key']}.json",
                                      root / "runs" / s["key"],
                                      lambda run, best: driver.verdict(run, best), load)
            if h is None:
                continue
            seed = c.seed if ran == 1 and a.attempts <= 1 else (
                f"{c.seed} (seed {s['config']['seed']}, {ran} of {a.attempts} attempts)")
            print(f"| {label} | {seed} | {s['final']['success']} | {h['successes']} | "
                  f"{h['within_5']} | {h['paper_successes']} | "
                  f"{100 * h['distance_median']:.0f} % | {h['still_median']:.2g} rad/s | "
                  f"{cpu_s / 60:.1f} min |", flush=True)


if __name__ == "__main__":
    main()
