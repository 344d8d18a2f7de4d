<!-- A seabed 30 m down below the origin, falling away towards the north by 10 deg; same sediment
     contact as the flat one. -->
<mujoco>
  <!-- the largest timestep the sim library's front ends fly this scene at: as on the flat seabed -->
  <custom>
    <numeric name="scene_max_timestep" data="0.1"/>
  </custom>
  <worldbody>
    <geom name="seabed" type="plane" size="500 500 0.1" pos="0 0 -30" euler="-0.174533 0 0"
          rgba="0.45 0.38 0.26 1" friction="0.8 0.02 0.03" solref="0.05 1"
          solimp="0.95 0.99 0.002" condim="6"/>
  </worldbody>
</mujoco>
