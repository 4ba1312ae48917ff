"""The figures of experiments/paper/RESULTS.md, drawn from the sweep's cached summaries."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from significance import wilson  # beside this script

Data = dict[Any, list[dict[str, Any]]]
# the paper's figures, read off its text (§4.1): best fitness per head length
PAPER_HEADS = {3: 0.34, 10: 0.96, 15: 0.95, 50: 0.32}


def _save(fig: plt.Figure, path: Path) -> None:
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def fig7(e: Any, data: Data, out: Path) -> None:
    """Left: best and mean adjusted fitness per generation, mean over the runs (min-max
    band). Right: the best individual's final distance (median, quartiles) and the share of
    runs whose best is a success, per generation."""
    runs = next(iter(data.values()))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.6))
    for name, colour in (("best_adjusted", "C0"), ("mean_adjusted", "C1")):
        curves = np.array([r["generations"][name] for r in runs])
        g = np.arange(1, curves.shape[1] + 1)
        a1.plot(g, curves.mean(axis=0), color=colour, label=name.replace("_", " "))
        a1.fill_between(g, curves.min(axis=0), curves.max(axis=0), color=colour, alpha=0.15)
    wins = sum(bool(r["final"]["success"]) for r in runs)
    a1.set(xlabel="generation", ylabel="adjusted fitness (1 best)", ylim=(0, 1),
           title=f"{e.task}: {len(runs)} runs, {wins} successful")
    a1.legend(loc="lower right")
    if all("best_measures" in r for r in runs):
        dist = np.array([r["best_measures"]["distance"] for r in runs])
        g = np.arange(1, dist.shape[1] + 1)
        q1, med, q3 = np.percentile(dist, [25, 50, 75], axis=0)
        a2.plot(g, med, color="C2", label="best's final distance (median)")
        a2.fill_between(g, q1, q3, color="C2", alpha=0.2)
        ok = np.array([[bool(x) for x in r["generations"]["best_success"]] for r in runs])
        a2.plot(g, ok.mean(axis=0), color="C3", label="share of runs whose best succeeds")
        a2.set(xlabel="generation", ylabel="normalized distance / share", ylim=(0, 1.05))
        a2.legend(loc="upper right")
    _save(fig, out / f"{e.name}.png")


def _sweep(e: Any, data: Data, out: Path, xlabel: str, log_x: bool = False) -> None:
    xs = sorted(data)
    adj = [np.array([r["final"]["adjusted"] for r in data[x]]) for x in xs]
    rate = [100 * np.mean([bool(r["final"]["success"]) for r in data[x]]) for x in xs]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.4))
    a1.errorbar(xs, [a.mean() for a in adj], yerr=[a.std() for a in adj], marker="o",
                capsize=3, label="emot (mean ± sd)")
    if e.name == "heads":
        a1.plot(list(PAPER_HEADS), list(PAPER_HEADS.values()), "s", color="C3",
                label="paper (Fig. 8)")
    a1.set(xlabel=xlabel, ylabel="best adjusted fitness", ylim=(0, 1))
    a1.legend(loc="lower right")
    wins = [sum(bool(r["final"]["success"]) for r in data[x]) for x in xs]
    ci = np.array([wilson(w, len(data[x])) for w, x in zip(wins, xs, strict=True)]) * 100
    bars = a2.bar([str(x) for x in xs], rate, color="C2", alpha=0.8,
                  yerr=[np.subtract(rate, ci[:, 0]), np.subtract(ci[:, 1], rate)],
                  error_kw={"capsize": 3, "ecolor": "0.3"})
    for bar, w, x in zip(bars, wins, xs, strict=True):  # the counts: rows may hold fewer runs
        a2.annotate(f"{w}/{len(data[x])}", (bar.get_x() + bar.get_width() / 2, 2),
                    ha="center", va="bottom", color="white", fontsize=8)
    a2.set(xlabel=xlabel, ylabel="successful runs (%, 95 % interval)", ylim=(0, 105))
    for a in (a1,) if log_x else ():
        a.set_xscale("log")
    _save(fig, out / f"{e.name}.png")


def heads(e: Any, data: Data, out: Path) -> None:
    _sweep(e, data, out, "head length")


def population(e: Any, data: Data, out: Path) -> None:
    _sweep(e, data, out, "population size", log_x=True)


def phase(e: Any, data: Data, out: Path) -> None:
    _sweep(e, data, out, "maximal generations P", log_x=True)


def budget(runs: list[dict[str, Any]], out: Path) -> None:
    """Each Jumper run as a point: distinct controllers simulated against final distance,
    marked by success (a failure below the dashed 10 % line hit its head)."""
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    sim = np.array([r["simulated"] for r in runs])
    dist = np.array([r["final"]["measures"]["distance"] for r in runs])
    ok = np.array([bool(r["final"]["success"]) for r in runs])
    ax.scatter(sim[ok], dist[ok], s=14, color="C2", label=f"successful ({ok.sum()})")
    ax.scatter(sim[~ok], dist[~ok], s=14, color="C3", marker="x",
               label=f"failed ({(~ok).sum()})")
    ax.axhline(0.1, color="0.5", lw=0.8, ls="--")
    ax.set(xscale="log", yscale="log", xlabel="distinct controllers simulated in the run",
           ylabel="final distance ÷ initial", title=f"Jumper: all {len(runs)} runs of the sweeps")
    ax.legend(loc="lower left")
    _save(fig, out / "budget.png")


FIGURES: dict[str, Callable[..., None]] = {
    "fig7": fig7, "heads": heads, "population": population, "phase": phase, "madzia": fig7,
    "budget": budget}
