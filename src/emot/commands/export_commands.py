"""`emot export`, `emot report`, `emot replay`: what the animator takes away."""

from __future__ import annotations

import argparse
from pathlib import Path

from emot.errors import EmotError
from emot.export.artifacts import DEFAULT, FORMATS, export  # light: exporters load lazily


def add_parsers(sub: argparse._SubParsersAction) -> None:
    ex = sub.add_parser("export", help="write a finished run's motion as mp4, gif, glb or bvh")
    ex.add_argument("run", type=Path)
    ex.add_argument("--format", required=True, choices=[f for f in FORMATS if f != "report"])
    ex.add_argument("--out", type=Path, help="output file (default: RUN/best.FORMAT)")
    ex.add_argument("--fps", type=float, help="frames per second (video 30, glb 50, bvh 30)")
    ex.add_argument("--size", help="video size WIDTHxHEIGHT (default 640x480)")
    ex.add_argument("--force", action="store_true", help="replace an existing --out file")
    ex.add_argument("--scenario", type=int, help="which scenario's motion (mp4, gif, bvh; "
                    "default 0; a glb holds every scenario as its own animation)")
    ex.set_defaults(handler=export_command)
    rp = sub.add_parser("report", help="write RUN/report.html (opens offline)")
    rp.add_argument("run", type=Path)
    rp.add_argument("--out", type=Path)
    rp.add_argument("--force", action="store_true", help="replace an existing --out file")
    rp.set_defaults(handler=report_command)
    pl = sub.add_parser("play", help="play.html: the controller live in the browser (MuJoCo "
                        "WebAssembly): drag the target, push, change constants")
    pl.add_argument("run", type=Path)
    pl.add_argument("--out", type=Path, help="output file (default: RUN/play.html)")
    pl.add_argument("--force", action="store_true", help="replace an existing --out file")
    pl.add_argument("--open", action="store_true", help="open it in the web browser")
    pl.set_defaults(handler=play_command)
    rl = sub.add_parser("replay", help="re-simulate RUN from model.xml and best.json alone "
                        "and check it against trajectory.npz")
    rl.add_argument("run", type=Path)
    rl.add_argument("--formats", default=",".join(DEFAULT),
                    help=f"artifacts to write when missing (default {','.join(DEFAULT)}; '' "
                    "for none)")
    rl.add_argument("--force", action="store_true", help="replace trajectory.npz by the "
                    "replay and regenerate the artifacts, even when they exist")
    rl.set_defaults(handler=replay_command)


def _options(args: argparse.Namespace) -> dict:
    options = {}
    if args.fps is not None:
        if not args.fps > 0:
            raise EmotError(f"--fps must be positive, not {args.fps}")
        options["fps"] = args.fps
    if args.size:
        if args.format not in ("mp4", "gif"):
            raise EmotError("--size applies to video formats (mp4, gif)")
        try:
            width, height = (int(v) for v in args.size.lower().split("x"))
        except ValueError:
            raise EmotError(f"--size wants WIDTHxHEIGHT, e.g. 640x480, not {args.size!r}") \
                from None
        options.update(width=width, height=height)
    if args.scenario is not None:
        if args.format == "glb":
            raise EmotError("--scenario applies to mp4, gif and bvh: a glb holds every "
                            "scenario as its own animation")
        from emot.export.trajectory import scenario_count

        count = scenario_count(args.run)
        if not 0 <= args.scenario < count:
            raise EmotError(f"--scenario must be 0 to {count - 1}: {args.run} holds {count} "
                            f"scenario{'s' if count > 1 else ''}")
        options["scenario"] = args.scenario
    return options


def _refuse_existing(path: Path | None, force: bool) -> None:
    if path is not None and path.exists() and not force:
        raise EmotError(f"{path} exists; give --force to replace it, or another --out")


def export_command(args: argparse.Namespace) -> int:
    _refuse_existing(args.out, args.force)
    print(export(args.run, args.format, args.out, **_options(args)))
    return 0


def play_command(args: argparse.Namespace) -> int:
    from emot.export import play

    _refuse_existing(args.out, args.force)
    path = play.write(args.run, args.out)
    print(path)
    if args.open:
        import webbrowser

        webbrowser.open(path.resolve().as_uri())
    return 0


def report_command(args: argparse.Namespace) -> int:
    _refuse_existing(args.out, args.force)
    print(export(args.run, "report", args.out))
    return 0


def replay_command(args: argparse.Namespace) -> int:
    """Exit 0 when the replay reproduces trajectory.npz, 1 when it does not (the replay is
    then kept beside it, in replay.npz, and nothing else changes unless --force)."""
    from emot.export.artifacts import default_path
    from emot.export.replay import replay

    formats = [f.strip() for f in args.formats.split(",") if f.strip()]
    for fmt in formats:
        default_path(args.run, fmt)  # an unknown format fails before the replay
    outcome = replay(args.run, replace=args.force)
    print(outcome.message)
    if not outcome.same and not args.force:
        return 1
    for fmt in formats:
        if args.force or not default_path(args.run, fmt).exists():
            print(export(args.run, fmt))
    return 0
