"""`emot evolve` and `emot resume`: the product's main job."""

from __future__ import annotations

import argparse
import contextlib
import sys
from pathlib import Path
from typing import Any

from emot.errors import EmotError
from emot.run import config as cfg
from emot.run import runner
from emot.tasks.loader import PACKAGED


def add_parsers(sub: argparse._SubParsersAction) -> None:
    ev = sub.add_parser("evolve", help="evolve a controller (default: the Jumper, with the "
                        "EMOT paper's parameters)")
    ev.add_argument("character", nargs="?", default=None,
                    help=f"a packaged task/character ({', '.join(PACKAGED)}) or an MJCF file "
                    "(then give --task)")
    ev.add_argument("--task", help="a packaged task or a Python file defining TASK")
    ev.add_argument("--config", type=Path, help="a config.toml (e.g. a run folder's)")
    ev.add_argument("--out", type=Path, help="run folder (default: runs/TASK-seedS)")
    ev.add_argument("--force", action="store_true", help="replace an existing run folder")
    ev.add_argument("--resume", action="store_true", help="continue the run in --out")
    ev.add_argument("--population", type=int)
    ev.add_argument("--generations", type=int)
    ev.add_argument("--head", type=int)
    ev.add_argument("--seed", type=int)
    ev.add_argument("--duration", type=float, help="simulated seconds per individual")
    ev.add_argument("--threads", type=int, help="physics threads (default: all cores)")
    ev.add_argument("--no-cache", action="store_true", help="simulate every individual, "
                    "even one whose programs were already simulated")
    ev.add_argument("--dask", metavar="ADDRESS", help="simulate on a Dask cluster, e.g. "
                    "tcp://HOST:8786 (pip install distributed)")
    ev.add_argument("--workers", type=int, help="simulate in N local worker processes "
                    "(a Dask LocalCluster; default: one process, --threads threads)")
    ev.add_argument("--quiet", action="store_true", help="no progress output")
    ev.add_argument("--no-video", action="store_true", help="skip best.mp4 at the end")
    ev.add_argument("--no-glb", action="store_true", help="skip best.glb at the end")
    ev.add_argument("--no-report", action="store_true", help="skip report.html at the end")
    ev.set_defaults(handler=evolve)
    rs = sub.add_parser("resume", help="continue an interrupted run")
    rs.add_argument("run", type=Path)
    rs.add_argument("--dask", metavar="ADDRESS")
    rs.add_argument("--workers", type=int)
    rs.add_argument("--quiet", action="store_true")
    rs.add_argument("--no-video", action="store_true")
    rs.add_argument("--no-glb", action="store_true")
    rs.add_argument("--no-report", action="store_true")
    rs.set_defaults(handler=resume)


def resolve_config(args: argparse.Namespace) -> cfg.RunConfig:
    base = cfg.load(args.config) if args.config else cfg.RunConfig()
    task, character = args.task, None
    if args.character:
        if args.character in PACKAGED:
            task = task or args.character
        elif args.character.endswith(".xml"):
            if not args.task:
                raise EmotError(f"{args.character}: a character of your own needs a task: "
                                "--task my_task.py")
            character = str(Path(args.character).resolve())
        else:
            raise EmotError(f"no character {args.character!r}: give one of "
                            f"{', '.join(PACKAGED)} or an MJCF file (.xml)")
    if task and task not in PACKAGED:
        task = str(Path(task).resolve())
    return cfg.replace(base, task=task, character=character, seed=args.seed,
                       generations=args.generations, head=args.head, duration=args.duration,
                       threads=args.threads, cache=False if args.no_cache else None,
                       gep_population_size=args.population)


def evolve(args: argparse.Namespace) -> int:
    config = resolve_config(args)
    if args.workers and args.threads is None:  # share the cores among local workers
        from emot.sim.rollout import default_threads

        config = cfg.replace(config, threads=max(1, default_threads() // args.workers))
    out = args.out or runner.default_folder(config)
    if args.resume:  # the very path of `emot resume`: the folder's own config decides
        return _resume(Path(out), args)
    with Progress(config.generations, args.quiet) as progress, \
            _executor(args) as (executor, workers):
        try:
            result = runner.evolve(config, out, force=args.force, hooks=(progress.update,),
                                   executor=executor, workers=workers)
        except KeyboardInterrupt:
            return _interrupted(out)
    summary(result)
    write_artifacts(result.folder, args)
    return 0


def resume(args: argparse.Namespace) -> int:
    return _resume(args.run, args)


def _resume(folder: Path, args: argparse.Namespace) -> int:
    config = cfg.load(folder / "config.toml") if (folder / "config.toml").exists() else None
    if (folder / "best.json").exists():
        raise EmotError(f"{folder} is finished (best.json exists); nothing to resume")
    with Progress(config.generations if config else 0, args.quiet) as progress, \
            _executor(args) as (executor, workers):
        try:
            result = runner.resume(folder, hooks=(progress.update,), executor=executor,
                                   workers=workers)
        except KeyboardInterrupt:
            return _interrupted(folder)
    summary(result)
    write_artifacts(result.folder, args)
    return 0


def write_artifacts(folder: Path, args: argparse.Namespace) -> None:
    """The default artifacts of a finished run, unless skipped."""
    from emot.export.artifacts import export

    skip = {"mp4": args.no_video, "glb": args.no_glb, "report": args.no_report}
    for fmt, skipped in skip.items():
        if not skipped:
            print(f"wrote {export(folder, fmt)}")


@contextlib.contextmanager
def _executor(args: argparse.Namespace):
    """(A Dask client's executor, its number of workers) for --dask ADDRESS or --workers N,
    else (None, 0): local."""
    if not args.dask and not args.workers:
        yield None, 0
        return
    if args.dask and args.workers:
        raise EmotError("give --dask ADDRESS or --workers N, not both")
    if args.workers is not None and args.workers < 1:
        raise EmotError(f"--workers must be at least 1, not {args.workers}")
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise EmotError("--dask and --workers need the distributed package: "
                        "pip install distributed") from None
    with contextlib.ExitStack() as stack:
        if args.workers:
            cluster = stack.enter_context(LocalCluster(
                n_workers=args.workers, threads_per_worker=1, processes=True,
                dashboard_address=None))
            address = cluster.scheduler_address
        else:
            address = args.dask
        try:
            client = stack.enter_context(Client(address, timeout="10s"))
        except (OSError, TimeoutError) as exc:
            raise EmotError(f"cannot reach the Dask scheduler at {address}: {exc}") from None
        # the workers there now: each generation is cut into that many chunks
        yield client.get_executor(), args.workers or max(1, len(client.nthreads()))


def _interrupted(folder: Path) -> int:
    print(f"emot: interrupted; the last checkpoint is intact: emot resume {folder}",
          file=sys.stderr)
    return 130


def summary(result: runner.RunResult) -> None:
    fit = result.best["fitness"]
    last = result.log[-1]
    print(f"run: {result.folder}")
    print(f"generations: {last['generation']}, wall time: "
          f"{sum(x['wall_s'] for x in result.log):.1f} s, simulated: "
          f"{sum(x['simulated'] for x in result.log)}, cache hits: "
          f"{sum(x['cache_hits'] for x in result.log)}")
    print(f"best fitness: {fit['standardized']:.4f} (adjusted {fit['adjusted']:.4f}), "
          f"success: {fit['success']}")
    print("measures: " + ", ".join(f"{k} {v:.4g}" for k, v in fit["measures"].items()))
    if "quality" in fit:
        from emot.quality import describe

        q = fit["quality"]
        print(f"motion quality: {'passes' if q['all_passed'] else 'fails'} "
              f"({describe(q['values'], q['passed'])})")
    for gene in result.best["genes"]:
        print(f"  {gene['actuator']} = {gene['expression']}")


class Progress:
    """A progress bar on a terminal; one line per generation otherwise."""

    def __init__(self, total: int, quiet: bool):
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
        status = (f"best {line['best']:.4f} mean {line['mean'] or float('nan'):.4f} "
                  f"{evals:.0f} sims/s flagged {line['flagged']} "
                  f"success {line['best_success']} quality {'pass' if quality else 'fail'}")
        if self.bar is not None:
            self.bar.update(self.task, completed=line["generation"], status=status)
        elif not self.quiet:
            print(f"generation {line['generation']}/{self.total}: {status}", file=sys.stderr,
                  flush=True)

    def __exit__(self, *exc: object) -> None:
        if self.bar is not None:
            self.bar.__exit__(*exc)
