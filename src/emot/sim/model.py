"""Load a character (MJCF), list its actuators and sensors, name every terminal channel.

Contracts (DESIGN): terminals are the scalar channels of the `<sensor>` block, named `NAME` for
a one-dimensional sensor and `NAME[i]` otherwise, preceded by `t` (simulation time); outputs
are velocity actuators, in the order of the `<actuator>` block, clipped to their ctrlrange
(a velocity actuator may low-pass its command first: `dyntype="filter"` or "filterexact", a
servo's bandwidth; the command is still the target velocity).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from emot.errors import EmotError

TIME = "t"
CHARACTERS = Path(__file__).resolve().parent.parent / "characters"


@dataclass(frozen=True)
class Channel:
    """One terminal: a scalar the controller reads."""

    name: str
    kind: str  # "time" or "sensor"
    sensor: str = ""
    index: int = 0
    address: int = -1  # into sensordata


@dataclass(frozen=True)
class Character:
    """A compiled model with its named terminals and outputs."""

    model: mujoco.MjModel
    xml: str
    channels: tuple[Channel, ...]
    actuators: tuple[str, ...]
    ctrlrange: np.ndarray  # [nu, 2]

    @property
    def terminals(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.channels)

    @property
    def sensor_addresses(self) -> np.ndarray:
        return np.array([c.address for c in self.channels if c.kind == "sensor"], np.int64)

    def sensor_slice(self, name: str) -> slice:
        """The columns of sensor `name` in sensordata."""
        sid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SENSOR, name)
        if sid < 0:
            known = ", ".join(sensor_names(self.model))
            raise EmotError(f"the model has no sensor {name!r}; its sensors are {known}")
        adr = int(self.model.sensor_adr[sid])
        return slice(adr, adr + int(self.model.sensor_dim[sid]))

    def body_id(self, name: str) -> int:
        bid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, name)
        if bid < 0:
            raise EmotError(f"the model has no body {name!r}")
        return bid

    def site_id(self, name: str) -> int:
        sid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name)
        if sid < 0:
            raise EmotError(f"the model has no site {name!r}")
        return sid


def sensor_names(model: mujoco.MjModel) -> list[str]:
    return [model.sensor(i).name or f"sensor{i}" for i in range(model.nsensor)]


def character_path(name_or_path: str | Path) -> Path:
    """A packaged character by name (`jumper`, `madzia`) or a path to an MJCF file."""
    path = Path(name_or_path)
    if path.suffix == "" and (CHARACTERS / f"{path.name}.xml").exists():
        return CHARACTERS / f"{path.name}.xml"
    if not path.exists():
        known = ", ".join(sorted(p.stem for p in CHARACTERS.glob("*.xml")))
        raise EmotError(f"no character {str(name_or_path)!r}: not a file, and the packaged "
                        f"characters are {known}")
    return path


def load_spec(source: str | Path) -> mujoco.MjSpec:
    """Parse an MJCF file (or a packaged character's name) into an editable MjSpec."""
    path = character_path(source)
    try:
        return mujoco.MjSpec.from_file(str(path))
    except Exception as exc:  # MuJoCo's parser raises ValueError with its message
        raise EmotError(f"{path}: MuJoCo cannot read it: {_one_line(exc)}") from None


def low_pass(spec: mujoco.MjSpec, tau: float) -> mujoco.MjSpec:
    """`spec` with every actuator's command passed through MuJoCo's first-order filter of
    time constant `tau` s (dyntype filter, actearly: a step's force uses that step's filtered
    command), as a servo's bandwidth does; edited in place and returned."""
    for actuator in spec.actuators:
        actuator.dyntype = mujoco.mjtDyn.mjDYN_FILTER
        actuator.dynprm[0] = tau
        actuator.actearly = True
    return spec


Senses = tuple[str, ...] | None  # sensor names that are terminals; None: all of them


def compile_spec(spec: mujoco.MjSpec, origin: str = "model", senses: Senses = None
                 ) -> Character:
    """Compile a spec into a Character; checks the two contracts."""
    try:
        model = spec.compile()
    except Exception as exc:
        raise EmotError(f"{origin}: MuJoCo cannot compile it: {_one_line(exc)}") from None
    return from_model(model, spec.to_xml(), origin, senses)


def load(source: str | Path, senses: Senses = None) -> Character:
    """Load a character: a packaged name or an MJCF path."""
    return compile_spec(load_spec(source), str(character_path(source)), senses)


def from_xml(xml: str, origin: str = "model.xml", senses: Senses = None) -> Character:
    """A Character from MJCF text (e.g. a run folder's model.xml)."""
    try:
        spec = mujoco.MjSpec.from_string(xml)
    except Exception as exc:
        raise EmotError(f"{origin}: MuJoCo cannot read it: {_one_line(exc)}") from None
    return compile_spec(spec, origin, senses)


def _one_line(exc: Exception) -> str:
    return " ".join(str(exc).split())


def from_model(model: mujoco.MjModel, xml: str, origin: str, senses: Senses = None
               ) -> Character:
    """The terminals are `t` and every channel of the sensors in `senses` (default: all)."""
    _check_actuators(model, origin)
    channels = [Channel(TIME, "time")]
    if model.nsensor == 0:
        raise EmotError(f"{origin}: the model has no <sensor>; its sensors are the "
                        "controller's terminals (add e.g. <jointpos joint=.../>)")
    names = sensor_names(model)
    unknown = sorted(set(senses or ()) - set(names))
    if unknown:
        raise EmotError(f"{origin}: the task senses {unknown[0]!r}, but the model has no such "
                        f"sensor; its sensors are {', '.join(names)}")
    for i, name in enumerate(names):
        if senses is not None and name not in senses:
            continue
        dim, adr = int(model.sensor_dim[i]), int(model.sensor_adr[i])
        if name == TIME:
            raise EmotError(f"{origin}: a sensor is named 't', the name of the time terminal")
        for k in range(dim):
            channels.append(Channel(name if dim == 1 else f"{name}[{k}]", "sensor", name, k,
                                    adr + k))
    actuators = tuple(model.actuator(i).name or f"actuator{i}" for i in range(model.nu))
    return Character(model, xml, tuple(channels), actuators, model.actuator_ctrlrange.copy())


# a target velocity as given, or through a first-order filter (MuJoCo's `dynprm[0]`: its time
# constant); other dynamics (integrator, muscle, user) would make the output something else
VELOCITY_DYNAMICS = {int(mujoco.mjtDyn.mjDYN_NONE): "none", int(mujoco.mjtDyn.mjDYN_FILTER):
                     "filter", int(mujoco.mjtDyn.mjDYN_FILTEREXACT): "filterexact"}


def _velocity_servo(model: mujoco.MjModel, i: int) -> bool:
    """A fixed gain kv and the affine bias -kv * velocity: force = kv * (command - velocity)."""
    gain, bias = model.actuator_gainprm[i], model.actuator_biasprm[i]
    return bool(model.actuator_gaintype[i] == mujoco.mjtGain.mjGAIN_FIXED
                and model.actuator_biastype[i] == mujoco.mjtBias.mjBIAS_AFFINE
                and bias[0] == 0 and bias[1] == 0 and bias[2] == -gain[0] and gain[0] > 0)


def _dynamics_error(model: mujoco.MjModel, i: int) -> str | None:
    """Why actuator i's command dynamics would not leave its output a target velocity (None:
    they do)."""
    kind = VELOCITY_DYNAMICS.get(int(model.actuator_dyntype[i]))
    if kind is None:
        dyn = mujoco.mjtDyn(int(model.actuator_dyntype[i])).name.removeprefix("mjDYN_").lower()
        return (f"its dyntype is {dyn}; emot's outputs are target velocities: give it none, "
                "filter or filterexact")
    tau, dt = float(model.actuator_dynprm[i][0]), float(model.opt.timestep)
    # MuJoCo's filter is an Euler step: past tau < timestep it overshoots, past tau < timestep
    # / 2 it diverges; filterexact is exact for any tau > 0
    if kind == "filter" and tau < dt:
        return (f"its filter's time constant dynprm={tau:g} s is below the timestep {dt:g} s "
                "(MuJoCo's Euler filter overshoots there); raise it or use dyntype=\"filterexact\"")
    if kind == "filterexact" and tau <= 0:
        return f"its filter's time constant dynprm={tau:g} s must be above 0"
    if kind != "none" and model.actuator_actlimited[i]:
        lo, hi = model.actuator_actrange[i]
        clo, chi = model.actuator_ctrlrange[i]
        if lo > clo or hi < chi:
            return (f"its actrange [{lo:g}, {hi:g}] clips the filtered command inside its "
                    f"ctrlrange [{clo:g}, {chi:g}]; widen actrange or drop actlimited")
    return None


def _check_actuators(model: mujoco.MjModel, origin: str) -> None:
    if model.nu == 0:
        raise EmotError(f"{origin}: the model has no actuators; emot drives each joint with a "
                        "<velocity> actuator (one gene per actuator)")
    for i in range(model.nu):
        name = model.actuator(i).name or f"actuator{i}"
        if not _velocity_servo(model, i):
            raise EmotError(f"{origin}: actuator {name!r} is not a velocity actuator; emot's "
                            "outputs are target velocities: use <velocity joint=... kv=...> (or "
                            "<general dyntype=\"filterexact\" dynprm=\"TAU\" ...> with a "
                            "velocity servo's gain and bias, to low-pass the command)")
        why = _dynamics_error(model, i)
        if why is not None:
            raise EmotError(f"{origin}: actuator {name!r}: {why}")
        if not model.actuator_ctrllimited[i]:
            raise EmotError(f"{origin}: actuator {name!r} has no ctrlrange; give it one "
                            "(the largest angular velocity the motor may demand)")
