"""A reported pinned run's folder rebuilt from its kept controller (#15, a tool).

The run folders (runs/KEY/) are not committed, and a machine's restart loses them; every
probe and reading here (gate_probe.py, duration_probe.py, the frames) reads one. From the
report seeds of the distance-terminal row on, each reported run's best.json is kept in
controllers/KEY.json. This script writes, for each run of a pinned row (pinned_bearing.py's
flags) that is kept but has no folder here, the folder a probe needs: config.toml (the row's
config, as the sweep wrote it), model.xml (built again from the task, and refused unless its
sha256 is the one best.json recorded) and best.json. With --check, each rebuilt run's
held-out verdict is simulated again and must equal heldout/KEY.json's.

    .venv/bin/python experiments/generalize/restore.py --sizes 8 --seeds 1-10 --population 200
        --head 15 --law turn --gain 10 --gate 0.04 --task
        experiments/generalize/variants/jumper_round_head_distance_filter.py [--check]

A second stage (pinned_bearing.py's `--first-task TASK [--first-root DIR]`) is rebuilt with
the same flags; its key holds the digest of the population it began with, read from its
first stage's checkpoint, so that first stage must be here as evolved (not itself rebuilt).

A rebuilt folder has no log, checkpoint or trajectory: it is for reading the controller,
not for resuming its evolution (pinned_bearing.py evolves a run again from nothing).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import shutil
from pathlib import Path

import generalize as driver  # this folder's driver: its runs and their flags
import pinned_bearing

from emot.errors import EmotError
from emot.run import config as cfg
from emot.run import runner, start_from, trust
from emot.tasks.loader import PACKAGED

HERE = Path(__file__).resolve().parent


def restore(config: cfg.RunConfig, kept: Path, folder: Path) -> bool:
    """Write `folder` for `config`'s run from its kept best.json; False when it is there
    already. The model is built again and must be the one the run was evolved in."""
    if (folder / "best.json").exists():
        return False
    content = json.loads(kept.read_text())
    if config.task not in PACKAGED:
        trust.remember(Path(config.task))  # as the sweep did: the user chose this file
    xml = runner.build(folder, config).character.xml
    digest = hashlib.sha256(xml.encode()).hexdigest()
    if digest != content["files"]["model.xml"]:
        raise EmotError(f"{kept.name}: the task builds another model.xml now ({digest[:12]}, "
                        f"not {content['files']['model.xml'][:12]}): its files changed since "
                        "the run; check out the commit that reported it")
    staging = folder.with_name(folder.name + ".restoring")
    shutil.rmtree(staging, ignore_errors=True)
    staging.mkdir(parents=True)
    (staging / "config.toml").write_text(cfg.dumps(config))
    (staging / "model.xml").write_text(xml)
    shutil.copyfile(kept, staging / "best.json")
    staging.rename(folder)  # whole or not at all: a probe never reads half a folder
    return True


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    driver.add_row_flags(p)
    pinned_bearing.add_pin_flags(p)
    p.add_argument("--check", action="store_true", help="simulate each rebuilt run's "
                   "held-out verdict again; it must equal heldout/KEY.json's")
    a = p.parse_args()
    root = a.root.resolve()
    for size in (int(s) for s in a.sizes.split(",")):
        for config in driver.row_configs(a, size):
            if a.first_task:  # a second stage: its key holds its start population's digest
                try:
                    config = second_stage(a, config)
                except EmotError as exc:
                    print(f"seed {config.seed}: {exc}")
                    continue
            key = pinned_bearing.name(config, a.gain, a.law, a.gate)
            kept, folder = root / "controllers" / f"{key}.json", root / "runs" / key
            if not kept.exists():
                print(f"seed {config.seed} ({key}): not kept (controllers/ has no {kept.name})")
                continue
            made = restore(config, kept, folder)
            print(f"seed {config.seed} ({key}): {'rebuilt' if made else 'already here'}",
                  end="", flush=True)
            if a.check:
                print(f"; {check(folder, root / 'heldout' / f'{key}.json')}", end="")
            print()


def second_stage(a: argparse.Namespace, config: cfg.RunConfig) -> cfg.RunConfig:
    """`config` as its second stage recorded it: its first stage's folder and the digest
    of the population it began with, which its key holds. That digest is read from the
    first stage's checkpoint, so the first stage must be here with it (pinned_bearing.py
    evolves it again, the same)."""
    source = pinned_bearing.first_stage(a, config)
    if not (source / "checkpoint").exists():
        raise EmotError(f"its first stage {source} has no checkpoint here, and a second "
                        "stage's key is the digest of the population it began with: evolve "
                        "the first stage again with pinned_bearing.py (same flags, --task "
                        "the first task), then restore")
    return cfg.replace(config, start_from=str(source),
                       start_digest=start_from.digest(source))


def check(folder: Path, cached: Path) -> str:
    """The rebuilt run's held-out verdict against the cached one: equal, or an error."""
    verdict = driver.verdict(*pinned_bearing.load(folder))
    if verdict != json.loads(cached.read_text()):
        raise EmotError(f"{folder.name}: the rebuilt run's held-out verdict differs from "
                        f"{cached}: {verdict}")
    return f"held-out verdict equal to {cached.name} ({verdict['successes']} of 20)"


if __name__ == "__main__":
    main()
