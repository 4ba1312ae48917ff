"""`emot evaluate`: a finished run's best controller on targets it was not evolved for."""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path

from emot.errors import EmotError


def add_parsers(sub: argparse._SubParsersAction) -> None:
    ev = sub.add_parser("evaluate", help="re-simulate a run's best on the held-out targets "
                        "and/or your own: does the controller generalize?")
    ev.add_argument("run", type=Path)
    ev.add_argument("--target", action="append", default=[], metavar="X,Y",
                    help="a target of your own (repeatable); metres, at the site's height; "
                         "a negative X needs the = form: --target=-1.2,0.8")
    ev.add_argument("--no-held-out", action="store_true",
                    help="only the --target ones, not the 20 held-out targets")
    ev.add_argument("--start-yaw", type=float, metavar="DEG", help="turn each target's start "
                    "by a yaw drawn within +-DEG degrees (held-out draws, the same for every "
                    "run; default: the run's own start_yaw)")
    ev.add_argument("--pose-noise", type=float, metavar="RAD", help="offset each joint's start "
                    "angle within +-RAD radians (default: the run's own pose_noise)")
    ev.add_argument("--starts", type=int, default=1, metavar="N", help="judge every target "
                    "from N perturbed starts (held-out draws; needs a start yaw or pose noise)")
    ev.add_argument("--out", type=Path, help="evaluation JSON (default: RUN/evaluation.json; "
                    "a top view .svg is written beside it)")
    ev.add_argument("--force", action="store_true", help="replace an existing --out file")
    ev.add_argument("--trust", action="store_true", help="run the task file the run names "
                    "even if you have not run it as it is now")
    ev.set_defaults(handler=evaluate)


def _points(texts: list[str], z: float):
    import numpy as np

    out = []
    for text in texts:
        try:
            x, y = (float(v) for v in text.split(","))
        except ValueError:
            raise EmotError(f"--target wants X,Y in metres, e.g. 1.2,-0.8, not {text!r}") \
                from None
        if not (np.isfinite(x) and np.isfinite(y)):
            raise EmotError(f"--target {text!r}: both coordinates must be finite")
        out.append((x, y, z))
    return np.array(out, np.float64).reshape(-1, 3)


MAX_STARTS = 1000


def _perturbation(args: argparse.Namespace, config) -> tuple[float, float]:
    """The held-out starts' half-widths: the flags, else the run's own settings (checked as
    a config's are)."""
    from emot.run import config as cfg

    yaw = config.start_yaw if args.start_yaw is None else args.start_yaw
    noise = config.pose_noise if args.pose_noise is None else args.pose_noise
    # the same one-line errors (starts=1: the run's own starts are not what is judged here)
    cfg.replace(config, start_yaw=yaw, pose_noise=noise, starts=1)
    return yaw, noise


def evaluate(args: argparse.Namespace) -> int:
    import numpy as np

    from emot.quality import failing
    from emot.run import generalize, starts, targets

    if args.out is not None:
        if args.out.suffix.lower() == ".svg":
            raise EmotError(f"--out {args.out}: name the JSON (e.g. evaluation.json); the top "
                            "view .svg is written beside it")
        for path in (args.out, args.out.with_suffix(".svg")):
            if path.exists() and not args.force:
                raise EmotError(f"{path} exists; give --force to replace it, or another --out")
    if args.no_held_out and not args.target:
        raise EmotError("nothing to evaluate: --no-held-out needs at least one --target")
    run, best = generalize.load(args.run, args.trust)
    site = run.config.target_site
    start, z = targets.centre(run.character.model, site)
    held = (np.empty((0, 3)) if args.no_held_out else
            targets.held_out(run.character.model, site, run.config.target_radius))
    yaw, noise = _perturbation(args, run.config)
    if not 1 <= args.starts <= MAX_STARTS:
        raise EmotError(f"--starts must be 1 to {MAX_STARTS}, not {args.starts}")
    if args.starts > 1 and not (yaw or noise):
        raise EmotError("--starts N needs --start-yaw or --pose-noise (or a run evolved with "
                        "them): N unperturbed starts are N copies of one motion")
    # each target args.starts times in a row, each time from its own start: the held-out
    # targets' from the held-out draws, the user's from a stream of their own
    mine = _points(args.target, z)
    points = np.repeat(np.concatenate([held, mine]), args.starts, axis=0)
    begin = (starts.held_out(run.character.model, len(held) * args.starts, yaw, noise)
             + starts.yours(run.character.model, len(mine) * args.starts, yaw, noise)
             if yaw or noise else None)
    results = generalize.evaluate(run, best, points, begin)
    n_held = len(held) * args.starts
    for r in results:  # why a target failed, for the lines below and the report
        r["quality_failed"] = (failing(r["measures"], run.task.quality)
                               if r["success"] is False and run.task.quality is not None
                               else {})
    _print(results, n_held)
    paths = generalize.write(args.run, results, generalize.training_points(run),
                             np.array([*start, z]), n_held, args.out)
    print("wrote " + ", ".join(str(p) for p in paths))
    return 0


def _print(results: list[dict], n_held: int) -> None:
    """One line per target (success, distance, the quality measures that fail), then the
    totals."""
    from emot.quality import describe

    for i, r in enumerate(results):
        bad = r["quality_failed"]
        kind = "held-out" if i < n_held else "yours"
        verdict = {True: "success", False: "no", None: "no success test"}[r["success"]]
        dist = (f", distance {100 * r['measures']['distance']:.1f} %"
                if "distance" in r["measures"] else "")
        turned = f", start turned {r['start_yaw']:+.1f}°" if r.get("start_yaw") else ""
        fails = f"; motion quality fails: {describe(bad, {})}" if bad else ""
        print(f"{kind} target ({r['target'][0]:.2f}, {r['target'][1]:.2f}){turned}: "
              f"{verdict}{dist}{fails}")
    judged = [r for r in results if r["success"] is not None]
    if judged:
        for kind, held in (("held-out", True), ("yours", False)):
            part = [r for i, r in enumerate(results)
                    if (i < n_held) == held and r["success"] is not None]
            if part and len(part) < len(judged):
                print(f"successes, {kind}: {sum(r['success'] for r in part)}/{len(part)}")
        print(f"successes: {sum(r['success'] for r in judged)}/{len(judged)}")
        counts = Counter(k for r in results for k in r["quality_failed"])
        if counts:
            print(f"motion quality, how many of the {len(judged)} fail each measure: "
                  + ", ".join(f"{k} {n}" for k, n in counts.most_common()))
