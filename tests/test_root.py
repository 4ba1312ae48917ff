"""One root-body rule (`emot.sim.root`) for every part that speaks of "the character's root":
a fixed prop listed first on the world is never taken for the character."""

from __future__ import annotations

from pathlib import Path

import mujoco
import pytest

from emot.errors import EmotError
from emot.quality import Anatomy
from emot.run import starts
from emot.sim.root import root_body, root_free_joint

CHARACTERS = Path(__file__).resolve().parents[1] / "src" / "emot" / "characters"
PROP = '<body name="step" pos="3 0 .1"><geom type="box" size=".2 .2 .1"/></body>'
ARM = """<mujoco><worldbody>{prop}
  <body name="shoulder" pos="0 0 1"><geom size=".1"/>
    <body name="upper"><joint name="j" type="hinge"/>
      <geom type="capsule" size=".05" fromto="0 0 0 .5 0 0"/></body></body>{after}
</worldbody></mujoco>"""


def model(xml: str) -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_string(xml)


def name(m: mujoco.MjModel, body: int) -> str:
    return m.body(body).name


@pytest.mark.parametrize("character", ["jumper", "madzia"])
def test_a_prop_before_the_character_is_not_its_root(character):
    xml = (CHARACTERS / f"{character}.xml").read_text()
    alone = model(xml)
    with_prop = model(xml.replace("<worldbody>", "<worldbody>" + PROP, 1))
    assert name(with_prop, 1) == "step"  # the prop is the first body on the world
    assert name(with_prop, root_body(with_prop)) == name(alone, root_body(alone)) != "step"
    assert with_prop.jnt_type[root_free_joint(with_prop)] == mujoco.mjtJoint.mjJNT_FREE
    assert name(with_prop, Anatomy.of(with_prop).root_body) == name(alone, root_body(alone))
    # the prop holds no joint: the character's state sits where it sat without it
    assert Anatomy.of(with_prop).root_qpos == Anatomy.of(alone).root_qpos >= 0
    assert (Anatomy.of(with_prop).hinge_dofs == Anatomy.of(alone).hinge_dofs).all()
    assert not Anatomy.of(with_prop).body_of_geom_in_character[0]  # the prop's geom is ground
    assert starts.root_joint(with_prop) == root_free_joint(with_prop)


def test_a_fixed_character_roots_at_its_first_body_on_the_world():
    """An arm bolted to the world has no free joint: its root is its first body there,
    whether or not a jointless prop comes first, and a prop after it changes nothing."""
    for prop, after in (("", ""), (PROP, ""), ("", PROP)):
        m = model(ARM.format(prop=prop, after=after))
        assert name(m, root_body(m)) == "shoulder" and root_free_joint(m) == -1
    m = model(ARM.format(prop=PROP, after=""))
    assert Anatomy.of(m).root_qpos == -1 and name(m, Anatomy.of(m).root_body) == "shoulder"
    with pytest.raises(EmotError, match="start_yaw needs a character whose root body is free"):
        starts.root_joint(m)


def test_props_alone_and_an_empty_world():
    props = model(f"<mujoco><worldbody>{PROP}</worldbody></mujoco>")
    assert name(props, root_body(props)) == "step"
    assert root_body(model("<mujoco><worldbody/></mujoco>")) == 0
