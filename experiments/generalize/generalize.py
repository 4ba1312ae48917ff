"""Does one Jumper controller work for targets it was not evolved for? (#15)

For each training-set size (targets drawn from the run's seed on the 1-2 m ring) and seed,
evolve with the paper's parameters (Table 2) and judge the best on the 20 held-out targets
(emot.run.targets: a fixed set no run trains on) with the packaged Jumper's success
(animator-grade). `--sizes 0` is the single fixed target of the packaged task (the baseline).

    .venv/bin/python experiments/generalize/generalize.py [--sizes 0,1,4,8,16] [--seeds 1-10]
        [--population N] [--functions add,sub,mul,div,ifneg,abs,sqrt] [--start-yaw DEG]
        [--pose-noise RAD] [--starts N] [--aggregate worst|mean+worst] [--selection lexicase]
        [--task FILE] [--workers 2]
        [--report]

`--functions` evolves with another function set (default: the paper's + - * / IfNeg; rows
labelled with it).

`--aggregate worst` scores a controller by its worst training target instead of the mean,
`mean+worst` by the average of the two (`emot evolve --aggregate`; rows labelled with
it). `--selection lexicase` chooses parents by epsilon-lexicase on the training targets' own
scores (`emot evolve --selection`).

`--task` evolves with a fitness variant (a task file with the Jumper's measures and success,
e.g. `variants/jumper_still.py`; rows labelled with its name).

`--start-yaw` / `--pose-noise` train from perturbed starts too (`--starts N` draws per
training target, `emot evolve --start-yaw --pose-noise --starts`); the held-out targets are
judged from the unperturbed start, as for every other row.

Runs are cached by emot.run.sweep (results/KEY.json committed, runs/KEY/ ignored); the
held-out verdicts are cached beside them (heldout/KEY.json).
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from emot.gep.algorithm import SELECTIONS
from emot.gep.genome import Population
from emot.run import config as cfg
from emot.run import generalize, runner, targets
from emot.run.sweep import cached, key, run_sweep
from emot.tasks import jumper

HERE = Path(__file__).resolve().parent
HEADER = ("| training targets | seed | trained-on success | held-out, animator-grade (of 20) | "
          "held-out, within 5 % | held-out, old notion | median held-out distance | median "
          "fastest joint, last s | CPU |\n" + "|---" * 9 + "|")  # a row's table (RESULTS.md)


def seeds(text: str) -> list[int]:
    """Seeds from "1-10", "3", "3,10" or "1-3,7"."""
    out = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        out += range(int(lo), int(hi or lo) + 1)
    return out


def add_start_flags(p: argparse.ArgumentParser) -> None:
    """The runs' training starts (this script's and starts.py's)."""
    p.add_argument("--start-yaw", type=float, default=0.0, help="runs trained from starts "
                   "turned within +-DEG degrees")
    p.add_argument("--pose-noise", type=float, default=0.0, help="runs trained from start "
                   "poses offset within +-RAD per joint")
    p.add_argument("--starts", type=int, default=1, help="perturbed starts per target")


def add_row_flags(p: argparse.ArgumentParser) -> None:
    """The flags that name a row's runs (this script's, failures.py's, population.py's)."""
    p.add_argument("--sizes", default="0,1,4,8,16")
    p.add_argument("--seeds", default="1-10")
    p.add_argument("--population", type=int, default=None)
    p.add_argument("--head", type=int, default=None, help="each gene's head length "
                   "(Table 2: 10)")
    p.add_argument("--duration", type=float, default=0.0, help="seconds simulated, in "
                   "evolution and on the held-out targets (0: the task's; the Jumper's 20)")
    p.add_argument("--functions", default=",".join(cfg.EMOT_FUNCTIONS),
                   help="the function set, comma-separated (emot gep functions)")
    p.add_argument("--aggregate", choices=cfg.AGGREGATES, default="mean",
                   help="one fitness from the training targets' scores")
    p.add_argument("--selection", choices=SELECTIONS, default="tournament",
                   help="how parents are chosen (lexicase: on each target's own score)")
    p.add_argument("--task", default="jumper", help="the task: jumper or a variant's file "
                   "(its measures and success must be the Jumper's)")
    add_start_flags(p)
    p.add_argument("--root", type=Path, default=HERE)


def row_configs(a: argparse.Namespace, size: int) -> list[cfg.RunConfig]:
    """The runs of one row: `size` training targets, one per seed. The defaults' delivered
    controller (keep_passing: the fittest that passed every training target, if one did),
    as `emot evolve jumper --targets N` gives it."""
    return [cfg.replace(cfg.RunConfig(), task=a.task, seed=s, targets=size,
                        gep_population_size=a.population, head=a.head, start_yaw=a.start_yaw,
                        pose_noise=a.pose_noise, starts=a.starts,
                        functions=tuple(a.functions.split(",")), aggregate=a.aggregate,
                        gep_selection=a.selection, duration=a.duration)
            for s in seeds(a.seeds)]


def row_label(a: argparse.Namespace, size: int) -> str:
    return str(size or "1 (the fixed target)") + (
        f", {a.starts} starts (yaw ±{a.start_yaw:g}°, pose ±{a.pose_noise:g} rad)"
        if a.start_yaw or a.pose_noise else "") + (
        f", functions {a.functions}" if a.functions != ",".join(cfg.EMOT_FUNCTIONS)
        else "") + (f", population {a.population}" if a.population else "") + (
        f", head {a.head}" if a.head else "") + (
        f", {a.aggregate} target" if a.aggregate != "mean" else "") + (
        f", {a.selection}" if a.selection != "tournament" else "") + (
        f", {a.duration:g} s" if a.duration else "") + (
        f", {Path(a.task).stem}" if a.task != "jumper" else "")


def finished_runs(a: argparse.Namespace) -> Iterator[Path]:
    """The folder of each run the row flags name that has finished here, after a heading
    line for it (failures.py's and population.py's loop)."""
    for size in (int(s) for s in a.sizes.split(",")):
        for config in row_configs(a, size):
            folder = a.root.resolve() / "runs" / key(config)
            print(f"{row_label(a, size)}, seed {config.seed} ({folder.name}):")
            if (folder / "best.json").exists():
                yield folder
            else:
                print("  not run here (generalize.py runs it)")


def cached_verdict(path: Path, folder: Path,
                   judge: Callable[[runner.Run, Population], dict],
                   load: Callable[[Path], tuple[runner.Run, Population]] = generalize.load
                   ) -> dict | None:
    """The verdict cached at `path`, else `judge` of the run in `folder` (its best, as
    `load` reads it), cached there; None when neither is here (the run folders are not
    committed)."""
    if path.exists():
        return json.loads(path.read_text())
    if not (folder / "best.json").exists():
        return None
    out = judge(*load(folder))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(out, indent=1) + "\n")
    return out


def held_out(root: Path, config: cfg.RunConfig) -> dict | None:
    """The best's verdict on the 20 held-out targets (cached in heldout/KEY.json)."""
    def judge(run: runner.Run, best: Population) -> dict:
        return _held_out(config, run, best)

    return cached_verdict(root / "heldout" / f"{key(config)}.json",
                          root / "runs" / key(config), judge)


def _held_out(config: cfg.RunConfig, run: runner.Run, best: Population) -> dict:
    return {"key": key(config), "seed": config.seed, "targets": config.targets,
            **verdict(run, best)}


def verdict(run: runner.Run, individual: Population) -> dict:
    """One individual on the 20 held-out targets: successes by both notions, within 5 %,
    median distance and median fastest joint over the last second."""
    points = targets.held_out(run.character.model, run.config.target_site,
                              run.config.target_radius)
    return summarized(generalize.evaluate(run, individual, points))


def summarized(results: list[dict]) -> dict:
    """`verdict`'s numbers from generalize.evaluate's per-target results."""
    ms = [{k: np.asarray([v]) for k, v in r["measures"].items()} for r in results]
    return {"successes": int(sum(bool(r["success"]) for r in results)), "of": len(results),
            "distance_median": float(np.median([r["measures"]["distance"] for r in results])),
            # the old notion and the two numbers that tell why a target failed
            "paper_successes": int(sum(bool(jumper.paper_success(m)[0]) for m in ms)),
            "within_5": int(sum(r["measures"]["distance"] <= 0.05 for r in results)),
            "still_median": float(np.median([r["measures"]["still"] for r in results]))}


def _get(h: dict, name: str, spec: str = "") -> str:
    """A held-out number, or a dash for a verdict cached before it was recorded."""
    return format(h[name], spec) if name in h else "–"


def _interval(values: list[int]) -> str:
    """Mean held-out successes and a 95 % bootstrap interval of the mean (10,000 draws)."""
    v = np.asarray(values, np.float64)
    draws = np.random.default_rng(0).choice(v, (10_000, len(v))).mean(axis=1)
    lo, hi = np.percentile(draws, [2.5, 97.5])
    return f"mean {v.mean():.1f} of 20 (95 % interval {lo:.1f}–{hi:.1f})"


def add_sweep_flags(p: argparse.ArgumentParser) -> None:
    """How the runs are got: run (in --workers processes) or only read from the cache."""
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--report", action="store_true", help="only report what is cached")


def summaries(a: argparse.Namespace, root: Path, configs: list[cfg.RunConfig]
              ) -> list[dict | None]:
    """Each run's summary: the cached one (--report: None where there is none), else run."""
    if a.report:
        return [cached(root, c) for c in configs]
    return run_sweep(configs, root, workers=a.workers)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_row_flags(p)
    add_sweep_flags(p)
    a = p.parse_args()
    root = a.root.resolve()
    print(HEADER)
    for size in (int(s) for s in a.sizes.split(",")):
        configs = row_configs(a, size)
        counts, old = [], []
        label = row_label(a, size)
        for c, s in zip(configs, summaries(a, root, configs), strict=True):
            h = held_out(root, c) if s else None
            if not s or not h:
                continue
            counts.append(h["successes"])
            old.append(h.get("paper_successes"))
            print(f"| {label} | {c.seed} | {s['final']['success']} | "
                  f"{h['successes']} | {_get(h, 'within_5')} | {_get(h, 'paper_successes')} | "
                  f"{100 * h['distance_median']:.0f} % | {_get(h, 'still_median', '.2g')} "
                  f"rad/s | {s.get('cpu_s', 0) / 60:.1f} min |", flush=True)
        for name, values in (("animator-grade", counts), ("old notion", old)):
            if values and None not in values:
                print(f"| {label} | all | {name}: {_interval(values)}, runs with >= 16: "
                      f"{sum(v >= 16 for v in values)}/{len(values)} |" + " |" * 6)


if __name__ == "__main__":
    main()
