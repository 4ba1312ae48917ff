"""How good can a hand-written hop get on the round base? A random search over hand_hop.py's
gait (#15, a probe of the body's reach under DESIGN's bounds, not of evolution).

hand_hop.py's one controller points and hops to all 20 held-out targets, within 5 %, and is
animator-grade on 11: 8 of the other 9 sink 1.0–1.3 cm at take-off, over DESIGN's 1 cm.
Its cap and its push's rise, varied one at a time, never did better. Here every number of
the gait is drawn at once, around hand_hop's — the cycle, the push's share, the amplitude's
law and caps, the push's rise, the return's strength (`back`) and the upper arm's angle
while hopping (`arm`: a lever on the disc's rim at take-off) — `--settings` of them from a
seeded generator, each judged on the 16 training targets of tuning seeds 101–104 (hand_hop's
`--targets training`). The best on those (most animator-grade; then fewest sinking
failures; then the smallest median distance) is judged once on the 20 held-out targets.

    .venv/bin/python experiments/generalize/hop_search.py [--settings 300] [--seed 1]
        [--workers 2] [--around results/hop_search-1-300.json]

With `--around CACHE` the gaits are drawn nearer that search's best (a second stage, each
number within 15 % of it), which is judged on the training targets again as the centre.

Every setting's training result is cached in results/hop_search-SEED-N.json (the search
is not run again if it exists).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from collections import Counter
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from failures import failed_checks
from hand_hop import Hop, built, judge, points

HERE = Path(__file__).resolve().parent
HAND = Hop()  # hand_hop's gait (frozen)


def _scaled(rng: np.random.Generator, at: Hop, spread: float,
            **others: Callable[[], float]) -> Hop:
    """`at` with the cycle, the push's share, the amplitude's law and caps each scaled by a
    factor in [1 - spread, 1 + spread] (the high cap at most 12 rad/s and 0.5 above the low)
    and the numbers in `others` drawn by their functions, in this order."""
    def near(x: float) -> float:
        return x * rng.uniform(1 - spread, 1 + spread)
    low = near(at.low)
    return dataclasses.replace(
        at, cycle=near(at.cycle), push_share=near(at.push_share), per_metre=near(at.per_metre),
        low=low, high=min(12.0, max(low + 0.5, near(at.high))),
        **{name: draw() for name, draw in others.items()})


def drawn(rng: np.random.Generator, at: Hop = HAND) -> Hop:
    """One gait near `at` (hand_hop's, hand-tuned on the same training targets): each number
    that shapes the hop scaled by a factor in [0.7, 1.3], the push's rise 0–0.08 s, the
    return 0.5–1 of the push, the arm held at −0.3 to 0.3 rad."""
    return _scaled(rng, at, 0.3, ramp=lambda: rng.uniform(0.0, 0.08),
                   back=lambda: rng.uniform(0.5, 1.0), arm=lambda: rng.uniform(-0.3, 0.3))


def refined(rng: np.random.Generator, at: Hop) -> Hop:
    """One gait nearer `at` (a first search's best): each number scaled by 0.85–1.15, the
    push's rise moved by up to 20 ms, the return scaled by 0.9–1.1 (at most 1), the arm
    moved by up to 0.15 rad."""
    return _scaled(rng, at, 0.15, ramp=lambda: max(0.0, at.ramp + rng.uniform(-0.02, 0.02)),
                   back=lambda: min(1.0, at.back * rng.uniform(0.9, 1.1)),
                   arm=lambda: at.arm + rng.uniform(-0.15, 0.15))


def judged_on(hop: Hop, which: str) -> dict:
    """`hop` on the round base's training or held-out targets: its count and failures."""
    run = built("round")
    results = [judge(run, hop, p) for p in points(run, which)]
    distance = [m["distance"] for _, m in results]
    failing = Counter(c for _, m in results for c in failed_checks(m))
    return {"hop": dataclasses.asdict(hop), "targets": len(results),
            "animator_grade": sum(ok for ok, _ in results),
            "within_5": int(np.sum(np.asarray(distance) <= 0.05)),
            "median_distance": float(np.median(distance)),
            "deepest": max(m["penetration"] for _, m in results),
            "failing": dict(failing.most_common())}


def rank(result: dict) -> tuple:
    return (-result["animator_grade"], result["failing"].get("penetration", 0),
            result["median_distance"])


def best_of(results: list[dict]) -> dict:
    return sorted(results, key=rank)[0]


def row(name: str, r: dict) -> str:
    h = r["hop"]
    gait = (f"cycle {h['cycle']:.2f} s, push {h['push_share']:.2f}, A = 6 + d/"
            f"{1 / h['per_metre']:.3f} in [{h['low']:.1f}, {h['high']:.1f}], ramp "
            f"{h['ramp']:.3f} s, back {h['back']:.2f}, arm {h['arm']:+.2f}")
    failing = ", ".join(f"{n} {c}" for n, c in r["failing"].items()) or "none"
    return (f"| {name} | {gait} | {r['animator_grade']} of {r['targets']} | {r['within_5']} | "
            f"{100 * r['median_distance']:.1f} % | {100 * r['deepest']:.2f} cm | {failing} |")


def search(n: int, seed: int, workers: int, around: Path | None = None) -> list[dict]:
    """Every gait's training result: hand_hop's and `n` drawn around it, or with `around`
    (an earlier search's cache) that search's best and `n` drawn nearer it."""
    start = HAND if around is None else Hop(**best_of(json.loads(around.read_text()))["hop"])
    tail = "" if around is None else "-around-" + around.stem.removeprefix("hop_search-")
    cache = HERE / "results" / f"hop_search-{seed}-{n}{tail}.json"
    if cache.exists():
        return json.loads(cache.read_text())
    rng = np.random.default_rng(seed)
    draw = drawn if around is None else refined
    hops = [start] + [draw(rng, start) for _ in range(n)]  # the centre first
    with ProcessPoolExecutor(workers) as pool:
        results = list(pool.map(judged_on, hops, ["training"] * len(hops)))
    cache.write_text(json.dumps(results, indent=1) + "\n")
    return results


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--settings", type=int, default=300, help="gaits drawn")
    p.add_argument("--seed", type=int, default=1, help="the draw's seed")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--around", type=Path, default=None,
                   help="an earlier search's cache (results/hop_search-*.json): draw nearer "
                        "its best")
    a = p.parse_args()
    results = search(a.settings, a.seed, a.workers, a.around)
    ordered = sorted(results, key=rank)
    print("| gait | numbers | animator-grade | within 5 % | median distance | deepest sinking "
          "| checks failed (targets) |\n" + "|---" * 7 + "|")
    print(row("the centre (hand_hop's or --around's best), training", results[0]))
    for i, r in enumerate(ordered[:5]):
        print(row(f"drawn, training, rank {i + 1}", r))
    counts = Counter(r["animator_grade"] for r in results[1:])
    print("\nanimator-grade on the training targets, gaits drawn: "
          + ", ".join(f"{k}: {counts[k]}" for k in sorted(counts, reverse=True)))
    best = Hop(**ordered[0]["hop"])
    print(row("the best, held-out (judged once)", judged_on(best, "held-out")))


if __name__ == "__main__":
    main()
