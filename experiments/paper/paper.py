"""The EMOT paper's experiments (§4): Fig. 7 (10 runs), Figs. 8-9 (head length), Fig. 10
(population size), the phase's P (maximal generations) and Madzia (10 runs).

    .venv/bin/python experiments/paper/paper.py [EXPERIMENT ...] [--quick] [--workers N]
        [--dask tcp://HOST:8786] [--root DIR]

EXPERIMENT is any of fig7 heads population phase madzia (default: all, in that order). Runs are
cached per (config, seed) in ROOT/results (summaries, committed) and ROOT/runs (run folders,
ignored), so an interrupted sweep continues; `report` redraws the figures and tables from
the cache without running anything. Every run uses the paper's Table 2 (emot's defaults)
except the swept parameter; seeds 1..10.

Fitness in the figures is the adjusted fitness 1 / (1 + standardized) of the best individual
at the last generation, where the phase is 1 whatever P is (1 is ideal, 0 the worst: the
paper's "normalized" scale). Success is the task's own definition (emot.tasks.jumper and
emot.tasks.madzia): today animator-grade (on the spot, upright, still; RESULTS.md's cached
runs used the earlier notion: Jumper within 10 % of the initial distance and no head
collision, Madzia over the box within 5 % of the start distance, the trunk never touching
the floor).
"""

from __future__ import annotations

import argparse
import itertools
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from significance import equal_rates_p, fisher_exact, wilson  # beside this script

from emot.run import config as cfg
from emot.run.sweep import run_sweep

HERE = Path(__file__).resolve().parent
SEEDS = tuple(range(1, 11))


@dataclass(frozen=True)
class Experiment:
    name: str
    title: str
    axis: str  # the swept RunConfig field ("" for repeats of one config)
    values: tuple[Any, ...] = (None,)
    task: str = "jumper"
    paper: dict[Any, str] = field(default_factory=dict)  # the paper's figure per value
    paper_successes: int | None = None  # of 10 runs, where the paper counts them


EXPERIMENTS = {e.name: e for e in (
    Experiment("fig7", "Fig. 7: Jumper, 10 runs with the paper's parameters", "",
               paper={None: "10/10 successful"}, paper_successes=10),
    Experiment("heads", "Figs. 8-9: head length", "head", (3, 5, 10, 15, 20, 30, 50),
               paper={3: "0.34", 10: "0.96", 15: "0.95", 50: "0.32"}),
    Experiment("population", "Fig. 10: population size", "gep_population_size",
               (10, 30, 50, 70, 100, 200, 300, 500),
               paper={10: "fails", 30: "fails", 50: "fails", 70: "meaningful",
                      100: "good", 200: "no better", 300: "no better", 500: "no better"}),
    Experiment("phase", "Phase: maximal generations P", "generations", (10, 20, 50, 100, 200),
               paper={10: "unsuitable", 20: "unsuitable", 50: "best", 100: "best",
                      200: "best"}),
    Experiment("madzia", "Madzia: 10 runs", "", task="madzia",
               paper={None: "succeeded (one run shown)"}),
)}

# --quick: the same experiments on tiny settings (a smoke test of the whole pipeline)
QUICK = dict(generations=3, duration=1.0, gep_population_size=10)
QUICK_VALUES = {"heads": (3, 10), "population": (10, 20), "phase": (2, 3)}
QUICK_SEEDS = (1, 2)


def configs(e: Experiment, quick: bool) -> list[tuple[Any, int, cfg.RunConfig]]:
    # the paper's rule: a run delivers its last generation's fittest (emot's default keeps a
    # passing one instead; these runs were cached with the paper's)
    base = cfg.replace(cfg.RunConfig(), task=e.task, keep_passing=False,
                       **(QUICK if quick else {}))
    out = []
    for v in values(e, quick):
        for s in QUICK_SEEDS if quick else SEEDS:
            c = cfg.replace(base, seed=s, **({e.axis: v} if e.axis else {}))
            out.append((v, s, c))
    return out


def cost(c: cfg.RunConfig) -> float:
    """Rough physics cost of a run (Madzia's steps cost about twice the Jumper's)."""
    return c.gep.population_size * c.generations * (2.0 if c.task == "madzia" else 1.0)


def run(names: list[str], root: Path, quick: bool, workers: int, dask: str | None,
        cheap_first: bool = False) -> None:
    executor = None
    if dask:
        from distributed import Client

        executor = Client(dask).get_executor()
    batches = [(name, configs(EXPERIMENTS[name], quick)) for name in names]
    if cheap_first:  # one sweep of every run, cheapest first: the most points per hour
        jobs = sorted(((name, *j) for name, js in batches for j in js),
                      key=lambda j: cost(j[3]))
        batches = [(" / ".join(names), [j[1:] for j in jobs])]
        labels = [j[0] for j in jobs]
    for name, jobs in batches:
        start = time.perf_counter()

        def done(i: int, s: dict[str, Any], jobs: list = jobs, name: str = name) -> None:
            v, seed, _ = jobs[i]
            label = labels[i] if cheap_first else name
            print(f"{label} {v if v is not None else ''} seed {seed}: adjusted "
                  f"{s['final']['adjusted']:.3f} success {s['final']['success']} "
                  f"({s['wall_s']:.0f} s)", flush=True)

        run_sweep([c for _, _, c in jobs], root, workers=workers, executor=executor,
                  on_done=done)
        print(f"{name}: {len(jobs)} runs in {time.perf_counter() - start:.0f} s", flush=True)


def collect(e: Experiment, root: Path, quick: bool) -> dict[Any, list[dict[str, Any]]]:
    """Summaries per swept value (only the runs that are in the cache)."""
    from emot.run.sweep import cached

    out: dict[Any, list[dict[str, Any]]] = {}
    for v, _, c in configs(e, quick):
        s = cached(root, c)
        if s is not None:
            out.setdefault(v, []).append(s)
    return out


def row(v: Any, runs: list[dict[str, Any]]) -> dict[str, Any]:
    adj = np.array([r["final"]["adjusted"] for r in runs])
    ok = [bool(r["final"]["success"]) for r in runs]
    dist = np.array([r["final"]["measures"]["distance"] for r in runs])
    return {"value": v, "runs": len(runs), "adjusted": float(adj.mean()),
            "adjusted_sd": float(adj.std()), "successes": sum(ok),
            "distance": float(np.median(dist)), "wall": sum(r["wall_s"] for r in runs),
            "simulated": float(np.mean([r["simulated"] for r in runs]))}


def values(e: Experiment, quick: bool) -> tuple[Any, ...]:
    return QUICK_VALUES.get(e.name, e.values) if quick else e.values


def table(e: Experiment, data: dict[Any, list[dict[str, Any]]], quick: bool) -> str:
    label = e.axis.removeprefix("gep_").replace("_", " ") if e.axis else "config"
    lines = [f"| {label} | runs | best adjusted fitness, mean ± sd | successes (95 % interval) "
             "| median final distance | controllers simulated per run | paper | "
             "run time, summed |", "|---|---|---|---|---|---|---|---|"]
    for v in values(e, quick):
        if v not in data:
            lines.append(f"| {v if v is not None else 'paper'} | 0 | not run | | | | "
                         f"{e.paper.get(v, '')} | |")
            continue
        r = row(v, data[v])
        lo, hi = wilson(r["successes"], r["runs"])
        lines.append(f"| {v if v is not None else 'paper'} | {r['runs']} | {r['adjusted']:.3f} ± "
                     f"{r['adjusted_sd']:.3f} | {r['successes']}/{r['runs']} ({lo:.2f}–{hi:.2f}) "
                     f"| {100 * r['distance']:.1f} % | {r['simulated']:.0f} | "
                     f"{e.paper.get(v, '')} | {r['wall'] / 60:.0f} min |")
    return "\n".join(lines) + tests(e, data, quick)


def tests(e: Experiment, data: dict[Any, list[dict[str, Any]]], quick: bool) -> str:
    """Significance tests under the table: is there one success rate along a sweep (its
    complete settings only: a partial one may hold chosen seeds); is a repeated config's
    count the paper's?"""
    seeds = len(QUICK_SEEDS if quick else SEEDS)
    rows = [row(v, runs) for v, runs in data.items() if len(runs) == seeds]
    k, n = [r["successes"] for r in rows], [r["runs"] for r in rows]
    out = []
    if e.axis and len(rows) > 1:
        shown = ", ".join(str(r["value"]) for r in rows)
        p = equal_rates_p(k, n)
        out.append(f"one success rate along the row ({shown}): permutation test "
                   f"p {f'= {p:.2f}' if p >= 0.005 else '< 0.005'} (chi-square of the counts, "
                   "100 000 shuffles of the runs' outcomes, seed 0)")
    if e.paper_successes is not None and rows:
        out.append(f"{k[0]}/{n[0]} against the paper's {e.paper_successes}/10: Fisher's exact "
                   f"p = {fisher_exact(k[0], n[0], e.paper_successes, 10):.2f} (two-sided)")
    return "".join(f"\n\nTest: {line}." for line in out)


def report(names: list[str], root: Path, quick: bool) -> None:
    import matplotlib

    matplotlib.use("Agg")
    from plots import FIGURES

    from emot.run.sweep import refresh

    refresh(root)
    figures = root / "figures"
    figures.mkdir(parents=True, exist_ok=True)
    jumper: dict[str, dict[str, Any]] = {}  # every Jumper run shown, once (fig7 = head 10)
    for name in names:
        e = EXPERIMENTS[name]
        data = collect(e, root, quick)
        print(f"\n### {e.title}\n\n{table(e, data, quick)}")
        if data:
            FIGURES[name](e, data, figures)
        if e.task == "jumper":
            jumper.update((r["key"], r) for runs in data.values() for r in runs)
    if jumper:
        runs = list(jumper.values())
        print(f"\n### Search budget: the Jumper's success against the controllers a run "
              f"simulates\n\n{budget_table(runs)}")
        FIGURES["budget"](runs, figures)


BUDGET_EDGES = (0, 1000, 2000, 3000, 4000, 5000, 7000, 1_000_000)


def budget_table(runs: list[dict[str, Any]]) -> str:
    """Success rate of all Jumper runs of the sweeps, binned by the number of distinct
    controllers each simulated (cache hits excluded): how much search a success takes."""
    lines = ["| controllers simulated per run | runs | successes (95 % interval) | "
             "best adjusted fitness, mean |", "|---|---|---|---|"]
    for lo, hi in itertools.pairwise(BUDGET_EDGES):
        inside = [r for r in runs if lo <= r["simulated"] < hi]
        if not inside:
            continue
        k = sum(bool(r["final"]["success"]) for r in inside)
        a, b = wilson(k, len(inside))
        span = f"{lo}–{hi - 1}" if hi < BUDGET_EDGES[-1] else f"≥ {lo}"
        mean = np.mean([r["final"]["adjusted"] for r in inside])
        lines.append(f"| {span} | {len(inside)} | {k}/{len(inside)} ({a:.2f}–{b:.2f}) | "
                     f"{mean:.3f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("experiments", nargs="*", help="fig7 heads population phase madzia, or "
                   "report (redraw from the cache only); default: all")
    p.add_argument("--quick", action="store_true", help="tiny settings: minutes, not hours")
    p.add_argument("--workers", type=int, default=0, help="local processes (0: one per core)")
    p.add_argument("--dask", metavar="ADDRESS", help="send runs to a Dask scheduler")
    p.add_argument("--cheap-first", action="store_true", help="run every experiment's runs "
                   "in one sweep, cheapest first (the most points in a limited time)")
    p.add_argument("--root", type=Path, help="cache and figures folder (default: beside "
                   "this script; with --quick, ./paper-quick)")
    a = p.parse_args(argv)
    only_report = "report" in a.experiments
    names = [n for n in a.experiments if n != "report"] or list(EXPERIMENTS)
    unknown = [n for n in names if n not in EXPERIMENTS]
    if unknown:
        sys.exit(f"unknown experiment {unknown[0]!r}; known: {', '.join(EXPERIMENTS)}, report")
    root = a.root or (Path("paper-quick") if a.quick else HERE)
    if not only_report:
        run(names, root, a.quick, a.workers, a.dask, a.cheap_first)
    report(names, root, a.quick)


if __name__ == "__main__":
    main()
