"""Resident memory of a run, generation by generation, with and without `emot.run.memory`.

The same small run (the packaged Jumper, 8 training targets, 25 s, population 40 by
default) twice, each in a fresh process: as emot runs it (the freed pages of each
generation's simulations handed back, `memory.release`), and with `release` made a no-op.
Prints the resident set (MB, from /proc/self/statm) after each generation, the
generation's wall time, and how long the release calls took. The two runs must end with
the same best fitness: releasing memory changes no result.

Run: .venv/bin/python benchmarks/memory.py [--population 40] [--generations 8]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

CHILD = r"""
import json, os, sys, time, types
from emot import api
from emot.run import memory, measure

population, generations, release, out = (int(sys.argv[1]), int(sys.argv[2]),
                                         sys.argv[3] == "1", sys.argv[4])
spent = [0.0]
def timed_release():
    start = time.perf_counter()
    done = memory.release()
    spent[0] += time.perf_counter() - start
    return done
measure.memory = types.SimpleNamespace(release=timed_release if release else lambda: False)
rows, last = [], [time.perf_counter()]
def hook(record):
    now = time.perf_counter()
    rss = int(open(f"/proc/{os.getpid()}/statm").read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    rows.append((record["generation"], rss / 2**20, now - last[0]))
    last[0] = now
result = api.evolve("jumper", out=out, force=True, population=population,
                    generations=generations, duration=25.0, targets=8, seed=101, threads=1,
                    video=False, glb=False, report=False, hooks=(hook,))
print(json.dumps({"rows": rows, "release_s": spent[0],
                  "best": result.best["fitness"]}))
"""


def one(population: int, generations: int, release: bool) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        done = subprocess.run([sys.executable, "-c", CHILD, str(population),
                               str(generations), "1" if release else "0", f"{tmp}/run"],
                              capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--population", type=int, default=40)
    p.add_argument("--generations", type=int, default=8)
    a = p.parse_args()
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}")
    start = time.perf_counter()
    runs = {name: one(a.population, a.generations, release)
            for name, release in (("released", True), ("kept", False))}
    if runs["released"]["best"] != runs["kept"]["best"]:
        sys.exit(f"the two runs differ: best fitness {runs['released']['best']} vs "
                 f"{runs['kept']['best']}")
    print("| generation | resident MB, released | resident MB, kept | s, released | s, kept |")
    print("|---|---|---|---|---|")
    for (g, mb, s), (_, mb2, s2) in zip(runs["released"]["rows"], runs["kept"]["rows"],
                                        strict=True):
        print(f"| {g} | {mb:.0f} | {mb2:.0f} | {s:.1f} | {s2:.1f} |")
    best = runs["released"]["best"]["standardized"]
    print(f"release calls: {runs['released']['release_s'] * 1e3:.1f} ms in all; the same "
          f"best (standardized fitness {best:.6g}); {time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    main()
