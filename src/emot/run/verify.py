"""Does the code as it is now reproduce a finished run? Its last generation is evaluated
again from the checkpoint (the population it held) and must give the same log line's
fitness figures and, for its best, the same best.json, bit for bit.

This is how cached results survive edits that change no result (a docstring, dead code):
`emot.run.sweep.rekey` files a run under its new key only when it is reproduced.
"""

from __future__ import annotations

import json
from pathlib import Path

from emot.export import controller, logfile
from emot.run import checkpoint, runner
from emot.run import config as cfg
from emot.sim.model import load
from emot.tasks.base import Context
from emot.tasks.loader import load_task

COMPARED = ("best", "mean", "median", "best_success")  # from the last log line


def reproduced(folder: Path) -> str | None:
    """None when the current code reproduces the finished run in `folder`; otherwise what
    differs (one line)."""
    folder = Path(folder)
    config = cfg.load_run(folder)
    xml = (folder / "model.xml").read_text()
    task = load_task(config.task)
    if load(config.character or task.character, task.senses).xml != xml:
        return "the character's model differs from the run's model.xml"
    run = runner.build(folder, config, xml)
    ck = checkpoint.read(folder / "checkpoint")
    population = run.engine.ask(ck.state)
    context = Context(ck.state.generation + 1, config.generations)
    ev = run.evaluator.evaluate(population, context)
    index, _ = runner.kept(run, ev)
    line = runner.log_line(run, context, ev, 0.0, index)
    last = logfile.read(folder / "log.jsonl")[-1]
    for name in COMPARED:
        if line.get(name) != last.get(name):
            return f"{name} of the last generation: {line.get(name)} now, {last.get(name)} then"
    keeper = runner.keep(run, population, ev, context, ck.keeper)
    content, _ = runner.final_content(run, runner.deliver(run, population, ev, index,
                                                          context, keeper))
    now, then = json.loads(json.dumps(content)), controller.read(folder / "best.json")
    # fields a later emot added (then has none of them) are not a difference in the result
    for name in then:
        if now.get(name) != then[name]:
            return f"best.json's {name} differs"
    return None
