<!-- The sea surface at z = 0. The glider.hydro plugin finds the geom by its name, sea_surface,
     and from then on cuts the hull by it: buoyancy and flow forces follow the submerged part.
     The geom is only drawn; nothing collides with it. -->
<mujoco>
  <!-- the largest timestep the sim library's front ends fly this scene at: the hull's heave on the waterplane has a period of about 1.3 s: floating gliders diverged at 0.25 s, and a calibrated Slocum's surfacing yos needed 0.05 s (docs/benchmarks.md, "Soak") -->
  <custom>
    <numeric name="scene_max_timestep" data="0.05"/>
  </custom>
  <worldbody>
    <geom name="sea_surface" type="plane" size="500 500 0.1" pos="0 0 0" contype="0"
          conaffinity="0" rgba="0.2 0.45 0.7 0.35"/>
  </worldbody>
</mujoco>
