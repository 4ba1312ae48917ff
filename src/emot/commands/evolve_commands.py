"""`emot evolve` and `emot resume`: the product's main job."""

from __future__ import annotations

import argparse
import contextlib
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from emot.errors import EmotError
from emot.export.logfile import number
from emot.packaged import PACKAGED

# api, runner and config load MuJoCo and numba: imported in the handlers, so that the CLI's
# other commands (emot gep ...) start without them
if TYPE_CHECKING:
    from emot.run import config as cfg
    from emot.run import runner


def add_parsers(sub: argparse._SubParsersAction) -> None:
    ev = sub.add_parser("evolve", help="evolve a controller (default: the Jumper, with the "
                        "EMOT paper's parameters)")
    ev.add_argument("character", nargs="?", default=None,
                    help=f"a packaged task/character ({', '.join(PACKAGED)}) or an MJCF file "
                    "(then give --task)")
    ev.add_argument("--task", help="a packaged task or a Python file defining TASK")
    ev.add_argument("--config", type=Path, help="a config.toml (e.g. a run folder's)")
    ev.add_argument("--out", type=Path,
                    help="run folder (default: runs/NAME-seedS, NAME the task's name)")
    ev.add_argument("--force", action="store_true", help="replace an existing run folder")
    ev.add_argument("--resume", action="store_true", help="continue the run in --out")
    ev.add_argument("--trust", action="store_true", help="with --resume: run the task file "
                    "the run names even if you have not run it as it is now")
    ev.add_argument("--population", type=int)
    ev.add_argument("--generations", type=int)
    ev.add_argument("--head", type=int)
    ev.add_argument("--seed", type=int)
    ev.add_argument("--duration", type=float, help="simulated seconds per individual")
    ev.add_argument("--targets", type=int, help="evolve for N targets drawn (from the seed) "
                    "on a ring around the character's start: one controller for any goal")
    ev.add_argument("--target-site", help="the site --targets moves (default: target)")
    ev.add_argument("--target-radius", help="the ring, INNER,OUTER metres (default 1,2)")
    ev.add_argument("--start-yaw", type=float, metavar="DEG", help="start each scenario "
                    "with the character turned by a yaw drawn (from the seed) within +-DEG "
                    "degrees: a controller for any heading")
    ev.add_argument("--pose-noise", type=float, metavar="RAD", help="offset each joint's "
                    "start angle by a draw within +-RAD radians (at most 1)")
    ev.add_argument("--starts", type=int, metavar="N", help="with --start-yaw / "
                    "--pose-noise: train each scenario from N perturbed starts, each its "
                    "own draw (default 1)")
    # emot.run.config.AGGREGATES (tested), named here as SELECTIONS are
    ev.add_argument("--aggregate", choices=("mean", "worst", "mean+worst"), help="one "
                    "fitness from the scenarios' scores (many --targets or --starts): their "
                    "mean (default), the worst, or the average of the two (mean+worst)")
    # emot.gep.algorithm.SELECTIONS (tested), named here: the CLI starts without numba
    ev.add_argument("--selection", choices=("tournament", "roulette", "lexicase"),
                    help="how parents are chosen: a tournament on the fitness (default, the "
                    "paper's, of 6), roulette, or epsilon-lexicase on each scenario's own "
                    "score (many --targets or --starts: keeps controllers that do best on "
                    "some scenarios)")
    ev.add_argument("--stop-on-success", action="store_true", help="stop at the first "
                    "generation in which a controller passes the task's success and keep "
                    "the fittest of those (default: evolve every generation)")
    ev.add_argument("--keep-fittest", action="store_true", help="deliver the last "
                    "generation's fittest even when it fails the task's success (the "
                    "paper's rule; default: the fittest that passes, from the last "
                    "generation that had one)")
    ev.add_argument("--attempts", type=int, default=None, help="up to N independent runs "
                    "(seeds S, S+1000, ...; folders OUT, OUT-attempt2, ...) until one passes "
                    "the task's success; the artifacts are the passing one's (default 1)")
    ev.add_argument("--start-from", type=Path, metavar="RUN", help="the first generation is "
                    "the last population of the finished run RUN (two stages: evolve it on "
                    "under another task, fitness or setting; the genomes must fit)")
    ev.add_argument("--fix", action="append", metavar="ACTUATOR=FORMULA", help="hold this "
                    "actuator's program as written, e.g. 'k3=-5 * k3' (the functions and "
                    "terminals of the run, within its head), and evolve the others; repeat "
                    "for more (added to a --config file's [fixed] table)")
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
    rs.add_argument("--trust", action="store_true", help="run the task file the run names "
                    "even if you have not run it as it is now (e.g. a run folder from "
                    "someone else: read the file first)")
    rs.add_argument("--dask", metavar="ADDRESS")
    rs.add_argument("--workers", type=int)
    rs.add_argument("--quiet", action="store_true")
    rs.add_argument("--no-video", action="store_true")
    rs.add_argument("--no-glb", action="store_true")
    rs.add_argument("--no-report", action="store_true")
    rs.set_defaults(handler=resume)


def resolve_config(args: argparse.Namespace) -> cfg.RunConfig:
    from emot import api

    return api.run_config(args.config, args.character, args.task, seed=args.seed,
                          generations=args.generations, head=args.head,
                          duration=args.duration, threads=args.threads,
                          cache=False if args.no_cache else None, population=args.population,
                          targets=args.targets, target_site=args.target_site,
                          target_radius=_pair(args.target_radius),
                          start_yaw=args.start_yaw, pose_noise=args.pose_noise,
                          starts=args.starts, aggregate=args.aggregate,
                          selection=args.selection,
                          stop_on_success=True if args.stop_on_success else None,
                          keep_passing=False if args.keep_fittest else None,
                          start_from=str(args.start_from) if args.start_from else None,
                          fixed=_fixed(args.fix, args.config),
                          # a config copied from a second stage names its own start
                          start_digest="" if args.start_from else None)


def _fixed(given: list[str] | None, config: Path | None) -> dict[str, str] | None:
    """--fix's formulas, added to the --config file's [fixed] table (a joint both name:
    --fix's)."""
    if not given:
        return None
    from emot.run import config as cfg

    out = dict(cfg.load(config).fixed) if config else {}
    named = set()
    for item in given:
        actuator, sep, formula = item.partition("=")
        if not sep or not actuator.strip() or not formula.strip():
            raise EmotError(f"--fix wants ACTUATOR=FORMULA, e.g. 'k3=-5 * k3', not {item!r}")
        if actuator.strip() in named:
            raise EmotError(f"--fix names {actuator.strip()} twice")
        named.add(actuator.strip())
        out[actuator.strip()] = formula.strip()
    return out


def _pair(text: str | None) -> tuple[float, float] | None:
    if text is None:
        return None
    try:
        lo, hi = (float(v) for v in text.split(","))
    except ValueError:
        raise EmotError(f"--target-radius wants INNER,OUTER metres, e.g. 1,2, not {text!r}") \
            from None
    return lo, hi


def evolve(args: argparse.Namespace) -> int:
    from emot import api
    from emot.run import config as cfg
    from emot.run import runner

    config = resolve_config(args)
    if args.workers and args.threads is None:  # share the cores among local workers
        from emot.threads import default_threads

        config = cfg.replace(config, threads=max(1, default_threads() // args.workers))
    out = Path(args.out or runner.default_folder(config))
    if args.trust and not args.resume:
        raise EmotError("--trust applies to --resume (a new run runs the task you name)")
    if args.resume:  # the very path of `emot resume`: the folder's own config decides
        _refuse_settings_with_resume(args)
        return _resume(out, args)
    with _executor(args) as (executor, workers):
        try:
            result = api.run_attempts(config, out, _attempts(args), args.force,
                                      progress=not args.quiet, executor=executor,
                                      workers=workers, say=print)
        except KeyboardInterrupt:  # the attempt that was running: the last one begun
            begun = [f for k in range(_attempts(args))
                     if (f := api.attempt_folder(out, k)).exists()]
            return _interrupted(begun[-1] if begun else out)
    return _finish(result, args)


def _attempts(args: argparse.Namespace) -> int:
    return 1 if args.attempts is None else args.attempts


def _refuse_settings_with_resume(args: argparse.Namespace) -> None:
    """--resume continues the run as configured: a setting beside it would be ignored."""
    names = ("population", "generations", "head", "seed", "duration", "threads", "config",
             "task", "no_cache", "force", "targets", "target_site", "target_radius",
             "start_yaw", "pose_noise", "starts", "aggregate", "selection", "stop_on_success",
             "keep_fittest", "attempts", "start_from", "fix")
    given = [f"--{n.replace('_', '-')}" for n in names if getattr(args, n) not in (None, False)]
    if given:
        raise EmotError(f"--resume continues the run as its config.toml says; drop "
                        f"{', '.join(given)} (or start a new run with --out)")


def resume(args: argparse.Namespace) -> int:
    return _resume(args.run, args)


def _resume(folder: Path, args: argparse.Namespace) -> int:
    from emot import api

    if api.finished(folder):
        written = _artifacts(folder, args, missing_only=True)
        if not written:
            print(f"{folder} is finished and has its artifacts; nothing to resume (see it: "
                  f"emot report {folder}, emot replay {folder})")
        return 0
    with _executor(args) as (executor, workers):
        try:
            result = api.continue_run(folder, progress=not args.quiet, executor=executor,
                                      workers=workers, trust=args.trust)
        except KeyboardInterrupt:
            return _interrupted(folder)
    return _finish(result, args)


def _finish(result: runner.RunResult, args: argparse.Namespace) -> int:
    summary(result)
    try:
        _artifacts(result.folder, args)
    except KeyboardInterrupt:
        print(f"emot: interrupted while writing the artifacts; the run is finished: "
              f"emot resume {result.folder} writes the missing ones", file=sys.stderr)
        return 130
    return 0


def _artifacts(folder: Path, args: argparse.Namespace, missing_only: bool = False) -> list:
    from emot import api

    return api.write_artifacts(folder, video=not args.no_video, glb=not args.no_glb,
                               report=not args.no_report, missing_only=missing_only,
                               announce=lambda path: print(f"wrote {path}"))


@contextlib.contextmanager
def _executor(args: argparse.Namespace):
    """(A Dask client's executor, its number of workers) for --dask ADDRESS or --workers N,
    else (None, 0): local."""
    if args.workers is not None and args.workers < 1:
        raise EmotError(f"--workers must be at least 1, not {args.workers}")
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
    if (folder / "checkpoint").exists():
        print(f"emot: interrupted; the last checkpoint is intact: emot resume {folder}",
              file=sys.stderr)
    else:
        print("emot: interrupted before the run started; nothing was written",
              file=sys.stderr)
    return 130


def _stops_on_success(folder: Path) -> bool:
    from emot.run import config as cfg

    return cfg.load_run(folder).stop_on_success


def summary(result: runner.RunResult) -> None:
    fit = result.best["fitness"]
    last = result.log[-1]
    print(f"run: {result.folder}")
    stopped = (" (stopped at the first success)" if last.get("successes") and
               _stops_on_success(result.folder) else "")
    print(f"generations: {last['generation']}{stopped}, wall time: "
          f"{sum(x['wall_s'] for x in result.log):.1f} s, simulated: "
          f"{sum(x['simulated'] for x in result.log)}, cache hits: "
          f"{sum(x['cache_hits'] for x in result.log)}")
    verdict = ("" if fit["success"] is None else
               f", success: {'yes' if fit['success'] else 'no'}")
    print(f"best fitness: {number(fit['standardized']):.4f} (adjusted {fit['adjusted']:.4f})"
          f"{verdict}")
    kept = result.best.get("kept", {})
    if "last_fittest" in kept:  # keep passing: the last generation's fittest failed
        print(f"kept from generation {kept['generation']}: the fittest that passes the "
              f"task's success in the last generation with one (generation "
              f"{kept['last_fittest']['generation']}'s fittest, fitness "
              f"{number(kept['last_fittest']['standardized']):.4f}, does not pass; "
              "--keep-fittest delivers it)")
    scenarios = fit.get("scenarios", [])
    label = f"measures (mean of {len(scenarios)} scenarios)" if scenarios else "measures"
    print(f"{label}: " + ", ".join(f"{k} {v:.4g}" for k, v in fit["measures"].items()))
    for k, s in enumerate(scenarios):
        where = ", ".join(f"{n} at {tuple(round(x, 3) for x in p)}"
                          for n, p in s["site_pos"].items()) or "as in the model"
        verdict = "" if s["success"] is None else f" ({'success' if s['success'] else 'no'})"
        print(f"  scenario {k} ({where}){verdict}: " + ", ".join(
            f"{n} {v:.4g}" for n, v in s["measures"].items()))
    if "quality" in fit:
        from emot.quality import describe

        q = fit["quality"]
        which = (" (scenario 0; the report, best.glb and `emot export --scenario K` show "
                 "each)") if len(scenarios) > 1 else ""
        print(f"motion quality{which}: {'passes' if q['all_passed'] else 'fails'} "
              f"({describe(q['values'], q['passed'])})")
    from emot.run import config as cfg

    held = {a for a, _ in cfg.load_run(result.folder).fixed}
    for gene in result.best["genes"]:
        mark = "  (held as written: fixed)" if gene["actuator"] in held else ""
        print(f"  {gene['actuator']} = {gene['expression']}{mark}")
