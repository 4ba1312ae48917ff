<!-- Madzia (EMOT §4.2): a spider with a trunk and four legs of two segments each; every leg
     has three hinge joints (hip yaw, hip pitch, knee), 12 in all, each driven by a velocity
     motor. Motors and masses are set so that she walks rather than jumps (the paper's fix), and
     the box is light enough for her to push it (the paper's surprise). She starts standing,
     feet on the floor (not dropped from 6 cm: a landing that sank 1.3 cm). The joints carry
     their motors' rotor inertia (armature 0.1), so a leg cannot reverse within one frame:
     without it evolution found spiders that slide by vibrating ("Motion quality"). Terminals are the
     <sensor> channels; outputs are the <velocity> actuators, in order. -->
<!-- VARIANT (experiments/quality/variants/madzia_friction.py): the packaged madzia.xml with dry friction in the twelve motors (frictionloss 1.5 N m: a command under 0.1 rad/s does not turn a joint against it, kv 15) -->
<mujoco model="madzia">
  <compiler angle="radian" autolimits="true"/>
  <!-- 0.005 s physics steps, the controller every 2 (the paper's 0.01 s): a foot stamping at
       0.01 s steps sank 1.1-1.9 cm in 6 of 10 runs (experiments/quality/RESULTS.md) -->
  <option timestep="0.005" integrator="implicitfast" cone="pyramidal" iterations="20"
          ls_iterations="10"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
  </visual>
  <statistic center="0.6 0 0.2" extent="2"/>

  <default>
    <joint damping="0.05" armature="0.1" frictionloss="1.5"/>
    <geom friction="1.0 0.005 0.0001" condim="3" contype="1" conaffinity="1" solref="0.01 1"/>
    <velocity kv="15" ctrlrange="-3 3" forcerange="-12 12"/>
    <default class="scene">
      <geom contype="2" conaffinity="1" rgba="0.55 0.6 0.65 1"/>
    </default>
  </default>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.72 0.82 0.93" rgb2="0.97 0.98 1"
             width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" width="256" height="256"
             rgb1="0.82 0.84 0.86" rgb2="0.7 0.73 0.76"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="body" rgba="0.45 0.25 0.55 1"/>
    <material name="leg" rgba="0.2 0.2 0.25 1"/>
    <material name="box" rgba="0.85 0.65 0.3 1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 -2 4" dir="0.2 0.4 -1" directional="true" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" class="scene" type="plane" size="6 6 0.1" material="grid"/>

    <body name="trunk" pos="0 0 0.28">
      <freejoint name="root"/>
      <geom name="trunk" type="box" size="0.2 0.2 0.05" mass="1.5" material="body"/>
      <body name="leg1_upper" pos="0.200 0.200 0">
        <joint name="leg1_yaw" axis="0 0 1" range="-0.7 0.7"/>
        <joint name="leg1_pitch" axis="-0.7071 0.7071 0" range="-1.0 1.0"/>
        <geom name="leg1_upper" type="capsule" fromto="0 0 0 0.1556 0.1556 0.08" size="0.025" mass="0.15" material="body"/>
        <body name="leg1_lower" pos="0.1556 0.1556 0.08">
          <joint name="leg1_knee" axis="-0.7071 0.7071 0" range="-1.2 1.2"/>
          <geom name="leg1_lower" type="capsule" fromto="0 0 0 0.0566 0.0566 -0.33" size="0.022" mass="0.12" material="leg"/>
          <geom name="leg1_foot" type="sphere" pos="0.0566 0.0566 -0.33" size="0.03" mass="0.02" material="leg"/>
        </body>
      </body>
      <body name="leg2_upper" pos="-0.200 0.200 0">
        <joint name="leg2_yaw" axis="0 0 1" range="-0.7 0.7"/>
        <joint name="leg2_pitch" axis="-0.7071 -0.7071 0" range="-1.0 1.0"/>
        <geom name="leg2_upper" type="capsule" fromto="0 0 0 -0.1556 0.1556 0.08" size="0.025" mass="0.15" material="body"/>
        <body name="leg2_lower" pos="-0.1556 0.1556 0.08">
          <joint name="leg2_knee" axis="-0.7071 -0.7071 0" range="-1.2 1.2"/>
          <geom name="leg2_lower" type="capsule" fromto="0 0 0 -0.0566 0.0566 -0.33" size="0.022" mass="0.12" material="leg"/>
          <geom name="leg2_foot" type="sphere" pos="-0.0566 0.0566 -0.33" size="0.03" mass="0.02" material="leg"/>
        </body>
      </body>
      <body name="leg3_upper" pos="-0.200 -0.200 0">
        <joint name="leg3_yaw" axis="0 0 1" range="-0.7 0.7"/>
        <joint name="leg3_pitch" axis="0.7071 -0.7071 0" range="-1.0 1.0"/>
        <geom name="leg3_upper" type="capsule" fromto="0 0 0 -0.1556 -0.1556 0.08" size="0.025" mass="0.15" material="body"/>
        <body name="leg3_lower" pos="-0.1556 -0.1556 0.08">
          <joint name="leg3_knee" axis="0.7071 -0.7071 0" range="-1.2 1.2"/>
          <geom name="leg3_lower" type="capsule" fromto="0 0 0 -0.0566 -0.0566 -0.33" size="0.022" mass="0.12" material="leg"/>
          <geom name="leg3_foot" type="sphere" pos="-0.0566 -0.0566 -0.33" size="0.03" mass="0.02" material="leg"/>
        </body>
      </body>
      <body name="leg4_upper" pos="0.200 -0.200 0">
        <joint name="leg4_yaw" axis="0 0 1" range="-0.7 0.7"/>
        <joint name="leg4_pitch" axis="0.7071 0.7071 0" range="-1.0 1.0"/>
        <geom name="leg4_upper" type="capsule" fromto="0 0 0 0.1556 -0.1556 0.08" size="0.025" mass="0.15" material="body"/>
        <body name="leg4_lower" pos="0.1556 -0.1556 0.08">
          <joint name="leg4_knee" axis="0.7071 0.7071 0" range="-1.2 1.2"/>
          <geom name="leg4_lower" type="capsule" fromto="0 0 0 0.0566 -0.0566 -0.33" size="0.022" mass="0.12" material="leg"/>
          <geom name="leg4_foot" type="sphere" pos="0.0566 -0.0566 -0.33" size="0.03" mass="0.02" material="leg"/>
        </body>
      </body>
    </body>

    <body name="box" pos="1.0 0 0.06">
      <freejoint name="box"/>
      <geom name="box" type="box" size="0.12 0.12 0.06" mass="0.3" material="box"/>
    </body>
  </worldbody>

  <actuator>
    <velocity name="leg1_yaw" joint="leg1_yaw"/>
    <velocity name="leg1_pitch" joint="leg1_pitch"/>
    <velocity name="leg1_knee" joint="leg1_knee"/>
    <velocity name="leg2_yaw" joint="leg2_yaw"/>
    <velocity name="leg2_pitch" joint="leg2_pitch"/>
    <velocity name="leg2_knee" joint="leg2_knee"/>
    <velocity name="leg3_yaw" joint="leg3_yaw"/>
    <velocity name="leg3_pitch" joint="leg3_pitch"/>
    <velocity name="leg3_knee" joint="leg3_knee"/>
    <velocity name="leg4_yaw" joint="leg4_yaw"/>
    <velocity name="leg4_pitch" joint="leg4_pitch"/>
    <velocity name="leg4_knee" joint="leg4_knee"/>
  </actuator>

  <sensor>
    <jointpos name="leg1_yaw" joint="leg1_yaw"/>
    <jointpos name="leg1_pitch" joint="leg1_pitch"/>
    <jointpos name="leg1_knee" joint="leg1_knee"/>
    <jointpos name="leg2_yaw" joint="leg2_yaw"/>
    <jointpos name="leg2_pitch" joint="leg2_pitch"/>
    <jointpos name="leg2_knee" joint="leg2_knee"/>
    <jointpos name="leg3_yaw" joint="leg3_yaw"/>
    <jointpos name="leg3_pitch" joint="leg3_pitch"/>
    <jointpos name="leg3_knee" joint="leg3_knee"/>
    <jointpos name="leg4_yaw" joint="leg4_yaw"/>
    <jointpos name="leg4_pitch" joint="leg4_pitch"/>
    <jointpos name="leg4_knee" joint="leg4_knee"/>
    <framepos name="trunk_pos" objtype="body" objname="trunk"/>
    <framelinvel name="trunk_vel" objtype="body" objname="trunk"/>
    <!-- where the box is, seen from the trunk -->
    <framepos name="box" objtype="body" objname="box" reftype="body" refname="trunk"/>
    <contact name="trunk_floor" geom1="trunk" geom2="floor" data="found" reduce="mindist"/>
    <!-- standing over the box, not lying on it (the fitness and success only) -->
    <contact name="trunk_box" geom1="trunk" geom2="box" data="found" reduce="mindist"/>
    <!-- the whole spider against the scene: contacts and the deepest one (emot.quality) -->
    <contact name="ground" subtree1="trunk" body2="world" data="found dist" reduce="mindist"/>
  </sensor>
</mujoco>
