<!-- Jumper with a round base, the distance sense and filtered motors, that hears a metronome
     (experiment for #15, not packaged): jumper_round_distance_filter.xml plus a clock, a sense
     `clock` = -cos(2 pi t / 0.5 s). The clock is a slider of its own on the world (a 0.1 kg
     mass on a frictionless, undamped slide joint, axis horizontal, a spring of stiffness
     0.1 (4 pi)^2 N/m, starting 1 m from the spring's rest: x(t) = -cos(4 pi t) within 0.09
     over 25 s, the integrator's phase drift); it has no
     geom, so nothing touches, draws or collides with it, and it is not in the lamp's subtree,
     so the motion measures (emot.quality: the root's subtree) and the joint angles (hinges
     only) do not see it. Why: every hand-written hop that reaches held-out targets keeps a
     cycle of 0.5-0.6 s (hand_hop.py, hop_search.py: the best at 0.50 s, 17 of 20 with a 10 ms
     filter), which a program of the runs' senses cannot keep (formula_hop.py), and `sin` in
     the function set gives no such clock in reach (sin(c t) with |c| <= 6, the constants'
     range, cycles in 1.05 s or more; no run used it as one). The lamp's physics is
     jumper_round_distance_filter.xml's (clock_check.py: the same trajectory,
     bit for bit, with and without the clock). -->
<!-- Jumper with a round base that senses its distance to the target, its motors' commands
     low-passed (experiment for #15, not packaged): jumper_round_distance.xml with every
     velocity motor's target velocity passed through a first-order filter of time constant
     20 ms before the motor follows it (MuJoCo's dyntype="filter", actearly: the force of a
     step uses that step's filtered command), as a servo's bandwidth does. Gains, ranges and
     force limits are jumper_round_distance.xml's. Why: the gated controllers that arrive fail
     most held-out targets on chatter, a command flipping sign every control step, which an
     unfiltered velocity motor follows within a frame (filter_probe.py: the nearest of them,
     given this filter without evolving on it, is animator-grade on 10 of 20, not 5). -->
<!-- Jumper with a round base that senses its distance to the target (experiment for #15, not
     packaged): jumper_round.xml plus what jumper_distance.xml adds to the packaged model, a
     site under the base's centre, a spatial tendon from it to the target site and a
     tendonpos sensor, `distance`: the straight-line distance from the base's underside to
     the target marker. The tendon has no stiffness, damping, limit or actuator, so it exerts
     no force (the physics is jumper_round.xml's), and it is invisible. -->
<!-- Jumper with a round base (experiment for #15, not packaged): jumper_invariant.xml (the
     invariant senses) with the base a disc, radius 0.2 m, 6 cm thick, 5 kg (the packaged
     base is a 0.4 m square of the same thickness and mass). Every hop tilts the base about
     the edge it lands on; a square base tips over a hop pushed along a diagonal, and the
     base yaws a few degrees at each landing, so a bearing that keeps pointing at the target
     soon pushes diagonally (hand_hop.py: a hand-written hop falls on the square base and
     reaches every held-out target on this one). A disc has the same edge in every
     direction, so a hop toward the target is the same hop whichever way the base faces.
     Everything else is the invariant model's. -->
<!-- Jumper whose senses do not depend on where it stands or which way it faces (experiment
     for #15, not packaged): the packaged model (src/emot/characters/jumper.xml) plus one
     site and one sensor, `base_vel_b`, the base's velocity seen from the bearing (forward, sideways, up;
     a velocimeter at an invisible site of the bearing on its axis, at the base's centre),
     which jumper_invariant.py senses in place of the world-frame `base_pos` and `base_vel`.
     The physics is the packaged model's. -->
<!-- Jumper (EMOT §4.1, Fig. 5): a base, a bearing that turns in the plane of the base, a leg in
     two parts moving vertically and a head that moves right and left; four hinge joints k0..k3,
     each driven by a velocity motor with a force limit (an ODE angular motor's equivalent).
     A Luxo-style hopping lamp: strong fast motors, a wide base (0.4 m, 5 kg) that
     resists tipping over (measured: benchmarks/RESULTS.md, "Jumper design"). The joints carry
     their motors' rotor inertia (armature): the knee's keeps it from reversing within one
     frame, which otherwise lets evolution slide the lamp by vibrating it ("Motion quality"),
     and their gears' dry friction (frictionloss 1 N m): a command under 0.1 rad/s (kv 10)
     leaves a joint still instead of creeping, so a controller that has arrived can stand
     (experiments/quality/RESULTS.md: 4/10 tuning seeds animator-grade with it, 0/10 without).
     Terminals are the <sensor> channels below; outputs are the <velocity> actuators, in order. -->
<mujoco model="jumper">
  <compiler angle="radian" autolimits="true"/>
  <!-- 0.005 s physics steps, the controller every 2 steps (the paper's 0.01 s): contacts stiffen
       with the step (solref >= 2 timesteps), and a landing base sinks half as deep
       (benchmarks/RESULTS.md, "Contacts and the timestep") -->
  <option timestep="0.005" integrator="implicitfast" cone="pyramidal" iterations="20"
          ls_iterations="10"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
  </visual>
  <statistic center="0.8 0 0.3" extent="2"/>

  <default>
    <joint damping="0.02" armature="0.005"/>
    <geom friction="1.0 0.005 0.0001" condim="3" contype="1" conaffinity="1" solref="0.01 1"/>
    <velocity kv="10" ctrlrange="-12 12" forcerange="-40 40"/>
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
    <material name="body" rgba="0.95 0.62 0.2 1"/>
    <material name="joint" rgba="0.25 0.3 0.35 1"/>
    <material name="head" rgba="0.9 0.9 0.95 1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 -2 4" dir="0.2 0.4 -1" directional="true" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" class="scene" type="plane" size="6 6 0.1" material="grid"/>
    <!-- static obstacles the head can hit: the walls of the arena -->
    <geom name="wall_north" class="scene" type="box" pos="0 4 0.25" size="4 0.05 0.25"/>
    <geom name="wall_south" class="scene" type="box" pos="0 -4 0.25" size="4 0.05 0.25"/>
    <geom name="wall_east" class="scene" type="box" pos="4 0 0.25" size="0.05 4 0.25"/>
    <geom name="wall_west" class="scene" type="box" pos="-4 0 0.25" size="0.05 4 0.25"/>
    <site name="target" pos="1.6 0 0.005" size="0.08 0.005" type="cylinder" rgba="0.9 0.1 0.1 1"/>

    <body name="base" pos="0 0 0.03">
      <freejoint name="root"/>
      <geom name="base" type="cylinder" size="0.2 0.03" mass="5" material="body"/>
      <site name="base_bottom" pos="0 0 -0.025" size="0.01" rgba="0 0 0 0"/>
      <body name="bearing" pos="0 0 0.045">
        <joint name="k0" axis="0 0 1" armature="0.05" frictionloss="1"/>
        <site name="base_centre" pos="0 0 -0.045" size="0.01" rgba="0 0 0 0"/>
        <geom name="bearing" type="cylinder" size="0.07 0.015" mass="0.2" material="joint"/>
        <body name="leg_lower" pos="0 0 0.015" euler="0 0.7 0">
          <joint name="k1" axis="0 1 0" range="-0.7 0.7" armature="0.2" frictionloss="1"/>
          <geom name="leg_lower" type="capsule" fromto="0 0 0.03 0 0 0.3" size="0.03"
                mass="0.5" material="body"/>
          <body name="leg_upper" pos="0 0 0.33" euler="0 -1.4 0">
            <joint name="k2" axis="0 1 0" range="-1.3 1.3" armature="0.2" frictionloss="1"/>
            <geom name="leg_upper" type="capsule" fromto="0 0 0.03 0 0 0.3" size="0.03"
                  mass="0.5" material="body"/>
            <body name="head" pos="0 0 0.33" euler="0 0.7 0">
              <joint name="k3" axis="1 0 0" range="-1.2 1.2" armature="0.05" frictionloss="1"/>
              <geom name="head" type="capsule" fromto="0 0 0.02 0.12 0 0.05" size="0.05"
                    mass="0.4" material="head"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <!-- the metronome: -cos(4 pi t), a period of 0.5 s (see the comment at the top) -->
    <body name="metronome" pos="0 0 -1">
      <joint name="clock" type="slide" axis="1 0 0" ref="-1" springref="0"
             stiffness="15.791367041742973" damping="0" armature="0" frictionloss="0"/>
      <inertial pos="0 0 0" mass="0.1" diaginertia="1e-4 1e-4 1e-4"/>
    </body>
  </worldbody>

  <contact>
    <exclude body1="base" body2="leg_lower"/>
  </contact>

  <tendon>
    <spatial name="to_target" width="0.002" rgba="0 0 0 0">
      <site site="base_bottom"/>
      <site site="target"/>
    </spatial>
  </tendon>

  <actuator>
    <general name="k0" joint="k0" dyntype="filter" dynprm="0.02" actearly="true"
             gainprm="3" biastype="affine" biasprm="0 0 -3" ctrlrange="-6 6"
             forcerange="-10 10"/>
    <general name="k1" joint="k1" dyntype="filter" dynprm="0.02" actearly="true"
             gainprm="10" biastype="affine" biasprm="0 0 -10" ctrlrange="-12 12"
             forcerange="-40 40"/>
    <general name="k2" joint="k2" dyntype="filter" dynprm="0.02" actearly="true"
             gainprm="10" biastype="affine" biasprm="0 0 -10" ctrlrange="-12 12"
             forcerange="-40 40"/>
    <general name="k3" joint="k3" dyntype="filter" dynprm="0.02" actearly="true"
             gainprm="3" biastype="affine" biasprm="0 0 -3" ctrlrange="-6 6"
             forcerange="-10 10"/>
  </actuator>

  <sensor>
    <jointpos name="k0" joint="k0"/>
    <jointpos name="k1" joint="k1"/>
    <jointpos name="k2" joint="k2"/>
    <jointpos name="k3" joint="k3"/>
    <jointvel name="v0" joint="k0"/>
    <jointvel name="v1" joint="k1"/>
    <jointvel name="v2" joint="k2"/>
    <jointvel name="v3" joint="k3"/>
    <framepos name="base_pos" objtype="body" objname="base"/>
    <framelinvel name="base_vel" objtype="body" objname="base"/>
    <!-- the base's velocity seen from the bearing: the same for every direction of travel (a
         velocimeter at a site of the bearing on its axis, at the base's centre; framelinvel
         with reftype="body" would give the base's velocity relative to the bearing, 0) -->
    <velocimeter name="base_vel_b" site="base_centre"/>
    <!-- which way is up for the base: (0, 0, 1) standing, tilted when it tips over -->
    <framezaxis name="base_up" objtype="body" objname="base"/>
    <!-- where the target is, seen from the bearing (which sets the direction of a jump) -->
    <framepos name="target" objtype="site" objname="target" reftype="body" refname="bearing"/>
    <!-- how far the target is: the length of the tendon from the base's underside to it -->
    <tendonpos name="distance" tendon="to_target"/>
    <!-- the metronome's phase: -cos(4 pi t) -->
    <jointpos name="clock" joint="clock"/>
    <contact name="head_hit" body1="head" body2="world" data="found" reduce="mindist"/>
    <!-- the whole lamp against the scene: contacts and the deepest one (emot.quality) -->
    <contact name="ground" subtree1="base" body2="world" data="found dist" reduce="mindist"/>
  </sensor>
</mujoco>
