<mujoco model="jumper">
  <compiler angle="radian"/>

  <option timestep="0.005" integrator="implicitfast" iterations="20" ls_iterations="10"/>

  <statistic extent="2" center="0.8 0 0.3"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
  </visual>

  <default>
    <joint armature="0.005" damping="0.02"/>
    <geom solref="0.01"/>
    <general ctrlrange="-12 12" forcerange="-40 40" input="vel" biastype="affine" gainprm="10" biasprm="0 0 -10"/>
    <default class="scene">
      <geom contype="2" rgba="0.55 0.6 0.65 1"/>
    </default>
  </default>

  <asset>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.72 0.82 0.93" rgb2="0.97 0.98 1" width="256" height="1536"/>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" rgb1="0.82 0.84 0.86" rgb2="0.7 0.73 0.76" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="body" rgba="0.95 0.62 0.2 1"/>
    <material name="joint" rgba="0.25 0.3 0.35 1"/>
    <material name="head" rgba="0.9 0.9 0.95 1"/>
  </asset>

  <worldbody>
    <geom name="floor" class="scene" size="6 6 0.1" type="plane" material="grid"/>
    <geom name="wall_north" class="scene" size="4 0.05 0.25" pos="0 4 0.25" type="box"/>
    <geom name="wall_south" class="scene" size="4 0.05 0.25" pos="0 -4 0.25" type="box"/>
    <geom name="wall_east" class="scene" size="0.05 4 0.25" pos="4 0 0.25" type="box"/>
    <geom name="wall_west" class="scene" size="0.05 4 0.25" pos="-4 0 0.25" type="box"/>
    <site name="target" size="0.08 0.005" pos="1.6 0 0.005" type="cylinder" rgba="0.9 0.1 0.1 1"/>
    <light name="sun" pos="0 -2 4" dir="0.182574 0.365148 -0.912871" diffuse="0.6 0.6 0.6" type="directional"/>
    <body name="base" pos="0 0 0.03">
      <joint name="root" type="free" armature="0" damping="0"/>
      <geom name="base" size="0.2 0.2 0.03" type="box" mass="5" material="body"/>
      <body name="bearing" pos="0 0 0.045">
        <joint name="k0" armature="0.05"/>
        <geom name="bearing" size="0.07 0.015" type="cylinder" mass="0.2" material="joint"/>
        <body name="leg_lower" pos="0 0 0.015" quat="0.939373 0 0.342898 0">
          <joint name="k1" range="-0.7 0.7" armature="0.2" axis="0 1 0"/>
          <geom name="leg_lower" size="0.03 0.135" pos="0 0 0.165" quat="0 1 0 0" type="capsule" mass="0.5" material="body"/>
          <body name="leg_upper" pos="0 0 0.33" quat="0.764842 0 -0.644218 0">
            <joint name="k2" range="-1.3 1.3" armature="0.2" axis="0 1 0"/>
            <geom name="leg_upper" size="0.03 0.135" pos="0 0 0.165" quat="0 1 0 0" type="capsule" mass="0.5" material="body"/>
            <body name="head" pos="0 0 0.33" quat="0.939373 0 0.342898 0">
              <joint name="k3" range="-1.2 1.2" armature="0.05" axis="1 0 0"/>
              <geom name="head" size="0.05 0.0618466" pos="0.06 0 0.035" quat="0.615412 0 -0.788205 0" type="capsule" mass="0.4" material="head"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="base" body2="leg_lower"/>
  </contact>

  <actuator>
    <general name="k0" joint="k0" ctrlrange="-6 6" forcerange="-10 10" gainprm="3" biasprm="0 0 -3"/>
    <general name="k1" joint="k1"/>
    <general name="k2" joint="k2"/>
    <general name="k3" joint="k3" ctrlrange="-6 6" forcerange="-10 10" gainprm="3" biasprm="0 0 -3"/>
  </actuator>

  <sensor>
    <jointpos joint="k0" name="k0"/>
    <jointpos joint="k1" name="k1"/>
    <jointpos joint="k2" name="k2"/>
    <jointpos joint="k3" name="k3"/>
    <jointvel joint="k0" name="v0"/>
    <jointvel joint="k1" name="v1"/>
    <jointvel joint="k2" name="v2"/>
    <jointvel joint="k3" name="v3"/>
    <framepos objtype="body" objname="base" name="base_pos"/>
    <framelinvel objtype="body" objname="base" name="base_vel"/>
    <framezaxis objtype="body" objname="base" name="base_up"/>
    <framepos objtype="site" objname="target" reftype="body" refname="bearing" name="target"/>
    <contact body1="head" body2="world" reduce="mindist" name="head_hit"/>
    <contact subtree1="base" body2="world" data="found dist" reduce="mindist" name="ground"/>
  </sensor>
</mujoco>
