"""The figure of RESULTS.md: every run of the full rows on the 20 held-out targets, drawn from
the cached verdicts (heldout/KEY.json; run generalize.py first).

Left: held-out targets reached per run, by the old notion (within 10 %) and animator-grade.
The last four rows are pinned_bearing.py's on the round base (its bearing pinned, gain 10):
the packaged prices, the head strike priced from the first generation, that price with the
distance to the target as a sense, and that setting with an arrival gate (0.04 m) on motors
that low-pass their command (eight targets, head 15).
Right: where each run's controller ends — its median held-out distance against the median
fastest joint over the last second — with the animator-grade corner shaded: a run there
arrives and stands still; steering runs sit top left (they arrive and keep moving), runs
that stand still bottom right.

    .venv/bin/python experiments/generalize/figure.py [--out figures/heldout.png]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import generalize as driver  # this folder's driver: its runs and their flags
import matplotlib.pyplot as plt
import numpy as np
import pinned_bearing

HERE = Path(__file__).resolve().parent
# as pinned_bearing.py was given it, from the repository's root: a run's key holds the text
ROUND = "experiments/generalize/variants/jumper_round.py"
HEAD = "experiments/generalize/variants/jumper_round_head.py"
DISTANCE = "experiments/generalize/variants/jumper_round_head_distance.py"
FILTER = "experiments/generalize/variants/jumper_round_head_distance_filter.py"
ROWS = (("--sizes", "0"), ("--sizes", "4"), ("--sizes", "4", "--population", "200"),
        ("--sizes", "8"), ("--sizes", "16"),
        # pinned_bearing.py's row: the bearing pinned (turn, gain 10) on the round base
        ("--sizes", "4", "--population", "200", "--task", ROUND),
        ("--sizes", "4", "--population", "200", "--task", HEAD),
        ("--sizes", "4", "--population", "200", "--task", DISTANCE),
        # and its arrival gate (0.04 m) on motors that low-pass their command, head 15
        ("--sizes", "8", "--population", "200", "--head", "15", "--task", FILTER),
        # the same without `div`, evolved and judged over 25 s
        ("--sizes", "8", "--population", "200", "--head", "15", "--functions",
         "add,sub,mul,ifneg", "--duration", "25", "--task", FILTER))
PINNED = {**{row: (10.0, "turn", 0.0) for row in ROWS[5:8]},
          **{row: (10.0, "turn", 0.04) for row in ROWS[8:]}}
COLOURS = ("#777777", "#1f77b4", "#2ca02c", "#d62728", "#9467bd", "#ff7f0e", "#8c564b",
           "#e377c2", "#17becf", "#bcbd22")


def verdicts(flags: tuple[str, ...], root: Path) -> tuple[str, list[dict]]:
    """The row's label and the cached held-out verdict of each of its finished seeds."""
    p = argparse.ArgumentParser()
    driver.add_row_flags(p)
    a = p.parse_args([*flags, "--seeds", "1-10", "--root", str(root)])
    size = int(a.sizes)
    configs = driver.row_configs(a, size)
    if flags in PINNED:
        paths = [root / "heldout" / f"{pinned_bearing.name(c, *PINNED[flags])}.json"
                 for c in configs]
        found = [json.loads(p.read_text()) if p.exists() else None for p in paths]
    else:
        found = [driver.held_out(root, c) for c in configs]
    label = "1 (packaged)" if size == 0 else str(size)
    if a.population:
        label += f", pop. {a.population}"
    if flags in PINNED:
        label += "\npinned, round"
        label += "\n+ head price" if {HEAD, DISTANCE, FILTER} & set(flags) else ""
        label += "\n+ distance" if {DISTANCE, FILTER} & set(flags) else ""
        label += "\n+ gate, filter" if FILTER in flags else ""
        label += "\nno div, 25 s" if "--duration" in flags else ""
    return label, [h for h in found if h is not None]


def draw(rows: list[tuple[str, list[dict]]], out: Path) -> None:
    fig, (left, right) = plt.subplots(1, 2, figsize=(17, 5),
                                      gridspec_kw={"width_ratios": [1.5, 1]})  # room for ten labels
    rng = np.random.default_rng(0)  # horizontal jitter only, so equal dots stay apart
    for x, ((label, hs), colour) in enumerate(zip(rows, COLOURS, strict=True)):
        jitter = rng.uniform(-0.12, 0.12, len(hs))
        old = np.array([h["paper_successes"] for h in hs])
        grade = np.array([h["successes"] for h in hs])
        left.scatter(x - 0.18 + jitter, old, color=colour, s=22)
        left.scatter(x + 0.18 + jitter, grade, color=colour, marker="x", s=22)
        left.hlines(old.mean(), x - 0.32, x - 0.04, color=colour, lw=2)
        right.scatter([100 * h["distance_median"] for h in hs],
                      [max(h["still_median"], 1e-4) for h in hs], color=colour, s=28,
                      label=f"{label} ({len(hs)} runs)")
    left.axhline(16, color="black", ls=":", lw=1)
    left.text(len(rows) - 0.5, 16.3, "goal: 16 of 20", ha="right", fontsize=8)
    left.set_xticks(range(len(rows)), [r[0] for r in rows], fontsize=6.5)
    left.set_xlabel("training targets")
    left.set_ylabel("held-out targets reached (of 20)")
    left.set_ylim(-1, 21)
    left.set_title("dots: within 10 % (old notion), line: mean; x: animator-grade",
                   fontsize=9)
    right.fill_between([0, 5], 1e-4, 0.05, color="#c7e9c0", label="animator-grade corner",
                       zorder=0)  # under the dots: a run in the corner must show
    right.set_yscale("log")
    right.set_xlim(0, 135)
    right.set_ylim(1e-4, 30)
    right.set_xlabel("median held-out distance (% of the start distance)")
    right.set_ylabel("median fastest joint, last second (rad/s)")
    right.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # outside: no dot hidden
    right.set_title("where the controllers end: steering runs keep moving", fontsize=9)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=90)
    plt.close(fig)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--root", type=Path, default=HERE)
    p.add_argument("--out", type=Path, default=HERE / "figures" / "heldout.png")
    a = p.parse_args()
    rows = [verdicts(flags, a.root.resolve()) for flags in ROWS]
    draw(rows, a.out)
    for label, hs in rows:
        print(f"{label}: {len(hs)} runs")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
