<!--
  The strike task's target (rl/strike_task.hpp): a free standing box, 0.4 x 0.4 x 1.8 m, density
  30 kg/m^3 (8.64 kg) as in the asset options ASE and PULSE load their strike target with; the
  proportions (about a person's height, easy to topple) are ours. Composed after the humanoid into
  one scene (engine/model_compose.hpp), so the humanoid's indices stay; the task places it at each
  episode start.
-->
<mujoco model="strike target">
  <worldbody>
    <body name="target" pos="0 0 0.9">
      <freejoint name="target"/>
      <geom name="target" type="box" size="0.2 0.2 0.9" density="30" contype="1" conaffinity="1"
            condim="3" rgba="0.85 0.25 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
