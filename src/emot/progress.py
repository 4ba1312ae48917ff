"""Progress of a run on stderr: a bar on a terminal, one line per generation otherwise."""

from __future__ import annotations

import sys
from typing import Any


class Progress:
    """A progress bar on a terminal; one line per generation otherwise."""

    def __init__(self, total: int, quiet: bool = False):
        self.total, self.quiet = total, quiet
        self.bar: Any = None

    def __enter__(self) -> Progress:
        if not self.quiet and sys.stderr.isatty():
            from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeRemainingColumn
            from rich.progress import Progress as Bar
            self.bar = Bar(TextColumn("generation"), MofNCompleteColumn(), BarColumn(),
                           TextColumn("{task.fields[status]}"), TimeRemainingColumn(),
                           transient=False)
            self.bar.__enter__()
            self.task = self.bar.add_task("evolve", total=self.total, status="")
        return self

    def update(self, line: dict[str, Any]) -> None:
        evals = line["simulated"] / max(line["wall_s"], 1e-9)
        quality = line.get("best_quality", {}).get("all_passed")
        reasons = ", ".join(f"{n} {k}" for k, n in line.get("flagged_by", {}).items())
        flagged = f"flagged {line['flagged']}" + (f" ({reasons})" if reasons else "")
        success = ("" if line["best_success"] is None else
                   f" success {'yes' if line['best_success'] else 'no'}")
        if line.get("successes") is not None:  # how many of the population pass
            success += f" ({line['successes']} pass)"
        status = (f"best {line['best']:.4f} mean {line['mean'] or float('nan'):.4f} "
                  f"{evals:.0f} sims/s {flagged}{success} "
                  f"quality {'pass' if quality else 'fail'}")
        if self.bar is not None:
            self.bar.update(self.task, completed=line["generation"], status=status)
        elif not self.quiet:
            print(f"generation {line['generation']}/{self.total}: {status}", file=sys.stderr,
                  flush=True)

    def __exit__(self, *exc: object) -> None:
        if self.bar is not None:
            self.bar.__exit__(*exc)
