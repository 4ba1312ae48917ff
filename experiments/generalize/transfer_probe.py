"""Does a one-target controller carry to every target once it reads the target from the
bearing? (#15, a probe: does a controller that steers and stops exist in this
representation, and what does it look like?)

A single-target run (the packaged Jumper, one target 1.6 m ahead) that is animator-grade
hops ahead and stops by reading where its base is (`base_pos[0]`: the distance made toward
x = 1.6) and how fast it goes. Seen from a bearing that points at the target, those senses
have an equivalent for any target: the distance made is `1.6 - target[0]`, the sideways
offset `-target[1]`, the base's velocity `base_vel_b` (the invariant variant's sensor), the
bearing's angle 0. This probe rewrites each leg and head formula of such a run in those
terms, gives it the pointing bearing of pinned_bearing.py, and judges the rewritten
controller on the 20 held-out targets with the packaged success, on the invariant model
(`variants/jumper_invariant.xml`), through the portable controller (as gate_probe.py).

Before the held-out targets it checks two things: the run's own formulas on its own model
reproduce the run's recorded success at its target, and the rewritten controller is judged
at that same target (1.6, 0) — where only the bearing's program differs.

    .venv/bin/python experiments/generalize/transfer_probe.py --runs RUN_FOLDER,...
        [--gain 10] [--law turn|proportional] [--sagittal]

The runs are ordinary `emot evolve jumper --seed S` folders (finished).
"""

from __future__ import annotations

import argparse
import re
import tempfile
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np
from failures import failed_checks
from gate_probe import judge
from pinned_bearing import BEHIND, TURN

from emot.export import controller
from emot.run import config as cfg
from emot.run import runner, targets
from emot.sim.model import Character

HERE = Path(__file__).resolve().parent
VARIANT = HERE / "variants" / "jumper_invariant.py"
LAW_TEXT = {"proportional": "{gain!r} * target[1]",  # pinned_bearing's LAWS as text
            "turn": f"ifneg(target[0] + {BEHIND!r}, {TURN!r}, {{gain!r}} * target[1])"}


def translation(target_x: float) -> dict[str, str]:
    """World-frame terminals of a run whose target lies `target_x` ahead -> their meaning
    seen from a bearing that points at the target."""
    return {"base_pos[0]": f"({target_x!r} - target[0])", "base_pos[1]": "(-target[1])",
            "base_vel[0]": "base_vel_b[0]", "base_vel[1]": "base_vel_b[1]",
            "base_vel[2]": "base_vel_b[2]", "k0": "0.0"}


# --sagittal: the legs and the head see only the plane the bearing points in (a pointing
# bearing keeps the target in it; sideways senses then read as they did for one target)
SAGITTAL = {"base_pos[1]": "0.0", "base_vel[1]": "0.0", "target[1]": "0.0"}


def translate(expression: str, table: dict[str, str]) -> str:
    """`expression` with every terminal of `table` replaced (whole names only)."""
    pattern = "|".join(rf"(?<![\w\]]){re.escape(k)}(?![\w\[])" for k in table)
    return re.sub(pattern, lambda m: table[m.group(0)], expression)


def terminals(character: Character) -> dict[str, Any]:
    """Every terminal the rewritten formulas may read on the invariant model: its senses
    plus the base's height (`base_pos[2]`, which does not depend on where the lamp stands
    or faces)."""
    height = {"kind": "sensor", "sensor": "base_pos", "index": 2}
    return {**controller.terminals(character), "base_pos[2]": height}


def rewritten(content: dict[str, Any], character: Character, target_x: float, gain: float,
              law: str, sagittal: bool = False) -> dict[str, Any]:
    """`content`'s controller seen from the bearing, with the pointing bearing."""
    table = {**translation(target_x), **(SAGITTAL if sagittal else {})}
    genes = [{**g, "expression": (LAW_TEXT[law].format(gain=gain) if i == 0 else
                                  translate(g["expression"], table))}
             for i, g in enumerate(content["genes"])]
    return {**content, "genes": genes, "terminals": terminals(character), "files": None}


def summary(label: str, results: list[dict[str, Any]]) -> str:
    d = np.array([x["measures"]["distance"] for x in results])
    still = np.median([x["measures"]["still"] for x in results])
    failing = Counter(c for x in results for c in failed_checks(x["measures"]))
    return (f"| {label} | {sum(x['success'] for x in results)} | {int(np.sum(d <= 0.05))} | "
            f"{int(np.sum(d <= 0.10))} | {100 * np.median(d):.0f} % | {still:.2g} rad/s | "
            + (", ".join(f"{n} {c}" for n, c in failing.most_common()) or "none") + " |")


def probe(folder: Path, gain: float, law: str, sagittal: bool) -> list[str]:
    content = controller.read(folder / "best.json")
    own = runner.build(folder, cfg.load_run(folder), (folder / "model.xml").read_text())
    start = own.task.scenarios[0].site_pos.get("target") if own.task.scenarios else None
    here = np.asarray(start if start is not None else
                      own.character.model.site("target").pos, np.float64)
    recorded = bool(content["fitness"]["success"])
    again = judge(own, folder, content, here)
    if again["success"] != recorded:
        raise SystemExit(f"{folder}: its own formulas give success {again['success']} at "
                         f"its target, the run recorded {recorded}: the probe does not replay it")
    config = cfg.replace(cfg.load_run(folder), task=str(VARIANT), character=None)
    with tempfile.TemporaryDirectory() as tmp:
        where = Path(tmp)
        run = runner.build(where, config)
        (where / "model.xml").write_text(run.character.xml)
        moved = rewritten(content, run.character, float(here[0]), gain, law, sagittal)
        rows = [summary(f"{folder.name}, own target, as evolved", [again]),
                summary(f"{folder.name}, own target, rewritten", [judge(run, where, moved, here)])]
        points = targets.held_out(run.character.model, run.config.target_site,
                                  run.config.target_radius)
        rows.append(summary(f"{folder.name}, held-out, rewritten",
                            [judge(run, where, moved, p) for p in points]))
    for g in moved["genes"]:
        print(f"  {g['actuator']} = {g['expression']}")
    return rows


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", required=True, help="finished single-target run folders, "
                   "comma-separated")
    p.add_argument("--gain", type=float, default=10.0)
    p.add_argument("--law", choices=sorted(LAW_TEXT), default="turn")
    p.add_argument("--sagittal", action="store_true", help="the legs read no sideways sense")
    a = p.parse_args()
    print("| run, targets, controller | animator-grade | within 5 % | within 10 % | median "
          "distance | median fastest joint, last s | checks failed (targets) |\n"
          + "|---" * 7 + "|")
    for folder in a.runs.split(","):
        for line in probe(Path(folder), a.gain, a.law, a.sagittal):
            print(line, flush=True)


if __name__ == "__main__":
    main()
