"""Run configuration: frozen dataclasses that round-trip through TOML.

Defaults are the EMOT paper's Table 2 (what it leaves unstated, e.g. the share of functions
in random heads, was measured): population 100, 50 generations, head 10, tournament 6,
mutation 0.01, IS and RIS 0.1 with lengths 1-4, gene transposition 0.05, one-point 0.2,
two-point 0.5, gene recombination 0.1, constant mutation 0.05, constant tuning 0.9,
constants -6..6, functions + - * / IfNeg; the simulation (the Jumper's: 20 s of 0.005 s
physics steps, the programs every 0.01 s) comes from the task and the character's model.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import tomli_w

from emot.errors import EmotError
from emot.gep.algorithm import GepConfig

EMOT_FUNCTIONS = ("add", "sub", "mul", "div", "ifneg")
MAX_TARGETS = 1000  # each target is one more simulation per individual
# settings added after runs were cached, with the value that gives the behaviour from before
# they existed: a run's identity (emot.run.sweep.key) counts one only when it differs, so
# results cached before it existed are still found (and a new default is a new identity)
ADDED_LATER = {"targets": 0, "target_site": "target", "target_radius": [1.0, 2.0],
               "stop_on_success": False, "keep_passing": False, "start_yaw": 0.0,
               "pose_noise": 0.0, "starts": 1, "aggregate": "mean", "start_from": "",
               "start_digest": "", "fixed": {}}
MAX_POSE_NOISE = 1.0  # radians: a "small start-pose noise", not a new pose
AGGREGATES = ("mean", "worst", "mean+worst")  # how an individual's scenarios make one
# fitness (emot.run.phenotypes.aggregate)


@dataclass(frozen=True)
class RunConfig:
    task: str = "jumper"  # a packaged task or a path to a task file
    character: str = ""  # "" means the task's own character
    seed: int = 1
    generations: int = 50
    head: int = 10
    functions: tuple[str, ...] = EMOT_FUNCTIONS
    constants: int = 10  # random numerical constants per gene (GEP-RNC)
    constant_range: tuple[float, float] = (-6.0, 6.0)
    # Chance that a head symbol is a function (initial population and head mutation); the
    # paper leaves it unstated. Measured on the Jumper, seeds 1-6: 0.25 -> 1, 0.5 -> 3,
    # 0.75 -> 5 successes (benchmarks/RESULTS.md).
    function_probability: float = 0.75
    duration: float = 0.0  # seconds; 0 means the task's
    frame_every: int = 0  # physics steps per recorded frame; 0 means the task's
    control_interval: int = 0  # physics steps per control step; 0 means the task's
    stop_fitness: float = 0.0  # stop when the best standardized fitness is at or below it
    # stop at the first generation in which an individual passes the task's success, and
    # keep the fittest of those (Ferreira's "a run succeeds when a solution is found"):
    # every run still ends by `generations`, none is judged on a looser notion
    stop_on_success: bool = False
    # deliver the fittest individual that passes the task's success, from the last generation
    # that had one, when the last generation's fittest does not pass (false: the fittest of
    # the last generation, the paper's rule). Evolution itself is the same either way.
    keep_passing: bool = True
    threads: int = 0  # physics threads; 0 means all cores
    cache: bool = True  # reuse the simulation of an already simulated phenotype
    # #15: evolve for this many targets drawn on a ring around the character's start (the
    # site `target_site` moved; 0: the task's own scenarios), one score over them (aggregate)
    targets: int = 0
    target_site: str = "target"
    target_radius: tuple[float, float] = (1.0, 2.0)
    # #15's second axis (emot.run.starts): each scenario starts with the root body turned by
    # a yaw drawn uniformly within +-start_yaw degrees and each 1-DOF joint moved by an
    # offset within +-pose_noise radians, drawn from the seed (0: the model's start pose)
    start_yaw: float = 0.0
    pose_noise: float = 0.0
    # each scenario is trained from this many perturbed starts (each its own draw): a
    # controller for a spread of starts, not for one
    starts: int = 1
    # one fitness from an individual's scenarios: "mean" (the default), or "worst" (the
    # highest standardized fitness: a controller is as good as its worst target or start)
    aggregate: str = "mean"
    # a finished run's folder: the first generation is its last population instead of a
    # random one (two stages: evolve a population on under another task, fitness or setting;
    # the genomes must fit: the same functions, terminals, head, constants and size)
    start_from: str = ""
    start_digest: str = ""  # what start_from held when the run began (emot.run.start_from)
    # genes held as written: actuator -> formula (emot.gep.encode), in every individual of
    # every generation; evolution works on the other actuators' genes (a TOML table)
    fixed: tuple[tuple[str, str], ...] = ()
    gep: GepConfig = field(default_factory=GepConfig)

    def __post_init__(self) -> None:
        if isinstance(self.functions, str) or not isinstance(self.functions, list | tuple):
            raise EmotError(f"functions must be a list of names, not {self.functions!r}")
        object.__setattr__(self, "functions", tuple(self.functions))
        lohi = self.constant_range
        if (not isinstance(lohi, list | tuple) or len(lohi) != 2 or not all(
                isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
                for v in lohi)):
            raise EmotError(f"constant_range must be [low, high], two finite numbers, not "
                            f"{str(lohi)[:40]}")
        object.__setattr__(self, "constant_range", tuple(float(v) for v in lohi))
        ring = self.target_radius
        if (not isinstance(ring, list | tuple) or len(ring) != 2 or not all(
                isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
                for v in ring) or not 0 <= ring[0] <= ring[1]):
            raise EmotError(f"target_radius must be [inner, outer] metres, 0 <= inner <= "
                            f"outer, not {str(ring)[:40]}")
        object.__setattr__(self, "target_radius", tuple(float(v) for v in ring))
        object.__setattr__(self, "fixed", _fixed(self.fixed))
        for name in ("start_yaw", "pose_noise"):  # 30 and 30.0: one setting, one run key
            value = getattr(self, name)
            if isinstance(value, int) and not isinstance(value, bool):
                object.__setattr__(self, name, float(value))
        check(self)


def _fixed(given: Any) -> tuple[tuple[str, str], ...]:
    """`fixed` as sorted (actuator, formula) pairs, from a table or from pairs."""
    pairs = list(given.items()) if isinstance(given, dict) else given
    if not isinstance(pairs, list | tuple) or not all(
            isinstance(p, list | tuple) and len(p) == 2
            and all(isinstance(v, str) for v in p) for p in pairs):
        raise EmotError(f"fixed must be a table of actuator = \"formula\", e.g. [fixed] k3 = "
                        f"\"-5 * k3\", not {str(given)[:60]}")
    names = [a for a, _ in pairs]
    if len(set(names)) != len(names):
        raise EmotError(f"fixed names an actuator twice: {sorted(names)}")
    return tuple(sorted((a, f) for a, f in pairs))


def check(c: RunConfig) -> None:
    for name in ("task", "character", "target_site", "aggregate", "start_from",
                 "start_digest"):
        if not isinstance(getattr(c, name), str):
            raise EmotError(f"{name} must be a string, not {str(getattr(c, name))[:40]!r}")
    if not c.functions or not all(isinstance(f, str) for f in c.functions):
        raise EmotError(f"functions must be a list of names, e.g. [\"add\", \"mul\"], not "
                        f"{str(list(c.functions))[:60]}")
    for name in ("cache", "stop_on_success", "keep_passing"):
        if not isinstance(getattr(c, name), bool):
            raise EmotError(f"{name} must be true or false, not {getattr(c, name)!r}")
    for name in ("seed", "generations", "head", "constants", "frame_every", "control_interval",
                 "threads", "targets", "starts"):
        value = getattr(c, name)
        if not isinstance(value, int) or isinstance(value, bool):
            raise EmotError(f"{name} must be a whole number, not {value!r}")
    for name in ("duration", "function_probability", "stop_fitness", "start_yaw",
                 "pose_noise"):
        value = getattr(c, name)
        if not isinstance(value, int | float) or isinstance(value, bool) or not math.isfinite(
                value):
            raise EmotError(f"{name} must be a finite number, not {value!r}")
    if c.aggregate not in AGGREGATES:
        raise EmotError(f"aggregate must be one of {', '.join(AGGREGATES)} (how the "
                        f"scenarios' scores make one fitness), not {c.aggregate!r}")
    if c.seed < 0:
        raise EmotError(f"seed must be >= 0, not {c.seed}")
    if c.generations < 1:
        raise EmotError(f"generations must be at least 1, not {c.generations}")
    if c.duration < 0:
        raise EmotError(f"duration must be positive (seconds), not {c.duration}")
    if c.frame_every < 0 or c.control_interval < 0:
        raise EmotError("frame_every and control_interval must be >= 0 (0: the task's)")
    if c.threads < 0:
        raise EmotError(f"threads must be >= 0 (0: all cores), not {c.threads}")
    if not 0 <= c.targets <= MAX_TARGETS:
        raise EmotError(f"targets must be 0 (the task's scenarios) to {MAX_TARGETS}, not "
                        f"{c.targets}")
    if not 1 <= c.starts <= MAX_TARGETS:
        raise EmotError(f"starts must be 1 to {MAX_TARGETS} (perturbed starts per scenario), "
                        f"not {c.starts}")
    if max(c.targets, 1) * c.starts > MAX_TARGETS:
        raise EmotError(f"targets x starts must be at most {MAX_TARGETS} simulations per "
                        f"individual, not {c.targets} x {c.starts}")
    if c.starts > 1 and not (c.start_yaw or c.pose_noise):
        raise EmotError(f"starts = {c.starts} needs start_yaw or pose_noise (--start-yaw, "
                        "--pose-noise): unperturbed starts are all the same start")
    if not 0.0 <= c.start_yaw <= 180.0:
        raise EmotError(f"start_yaw must be 0 to 180 degrees (the half-width of the turns "
                        f"drawn), not {c.start_yaw}")
    if not 0.0 <= c.pose_noise <= MAX_POSE_NOISE:
        raise EmotError(f"pose_noise must be 0 to {MAX_POSE_NOISE} radians (the half-width of "
                        f"the joint offsets drawn), not {c.pose_noise}")
    if c.constants < 0:
        raise EmotError(f"constants must be >= 0, not {c.constants}")
    if not 0.0 <= c.function_probability <= 1.0:
        raise EmotError(f"function_probability must be within [0, 1], not "
                        f"{c.function_probability}")


def to_dict(c: RunConfig) -> dict[str, Any]:
    def plain(v: Any) -> Any:
        return list(v) if isinstance(v, tuple) else v

    out = {k: plain(v) for k, v in dataclasses.asdict(c).items() if k != "gep"}
    out["fixed"] = dict(c.fixed)
    out["gep"] = {k: plain(v) for k, v in dataclasses.asdict(c.gep).items()}
    return out


def _fields(cls: type) -> set[str]:
    return {f.name for f in dataclasses.fields(cls)}


def from_dict(data: dict[str, Any], origin: str = "config") -> RunConfig:
    data = dict(data)
    gep = data.pop("gep", {})
    if not isinstance(gep, dict):
        raise EmotError(f"{origin}: gep must be a table ([gep] with its settings), not "
                        f"{str(gep)[:40]!r}")
    gep = dict(gep)
    for name, keys, cls in (("", data, RunConfig), ("gep.", gep, GepConfig)):
        unknown = sorted(set(keys) - _fields(cls))
        if unknown:
            raise EmotError(f"{origin}: unknown setting {name}{unknown[0]}; known: "
                            f"{', '.join(sorted(_fields(cls) - {'gep'}))}")
    try:
        return RunConfig(**data, gep=GepConfig(**gep))
    except (TypeError, ValueError) as exc:
        raise EmotError(f"{origin}: {exc}") from None


def dumps(c: RunConfig) -> str:
    return tomli_w.dumps(to_dict(c))


def loads(text: str, origin: str = "config") -> RunConfig:
    try:
        data = tomllib.loads(text)
    except RecursionError:
        raise EmotError(f"{origin}: nests too deep to be a config") from None
    except tomllib.TOMLDecodeError as exc:
        raise EmotError(f"{origin}: not valid TOML: {exc}") from None
    return from_dict(data, origin)


def load(path: Path) -> RunConfig:
    try:
        text = Path(path).read_text()
    except OSError as exc:
        raise EmotError(f"{path}: cannot read it ({exc.strerror})") from None
    return loads(text, str(path))


def load_run(folder: Path) -> RunConfig:
    """A run folder's config.toml. emot writes every setting there, so one it lacks was added
    after the run: it reads as its value from before (ADDED_LATER), as the run was made."""
    path = Path(folder) / "config.toml"
    try:
        text = path.read_text()
    except OSError as exc:
        raise EmotError(f"{path}: cannot read it ({exc.strerror})") from None
    try:
        data = tomllib.loads(text)
    except (RecursionError, tomllib.TOMLDecodeError):
        return loads(text, str(path))  # the same clear error as any config
    before = {k: v for k, v in ADDED_LATER.items() if k not in data}
    return from_dict({**data, **before}, str(path))


def replace(c: RunConfig, **changes: Any) -> RunConfig:
    """A copy with top-level or `gep_`-prefixed changes (None values are ignored)."""
    top = {k: v for k, v in changes.items() if v is not None and not k.startswith("gep_")}
    gep = {k[4:]: v for k, v in changes.items() if v is not None and k.startswith("gep_")}
    try:
        return dataclasses.replace(c, **top, gep=dataclasses.replace(c.gep, **gep))
    except ValueError as exc:
        raise EmotError(str(exc)) from None
