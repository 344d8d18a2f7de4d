<!-- A flat seabed 30 m down: soft, sediment-like contact (high friction, a compliant, well
     damped contact so a landing glider neither bounces nor sinks in). Include it next to a glider. -->
<mujoco>
  <!-- the largest timestep the sim library's front ends fly this scene at: landings diverge at 0.25 s; the paper Slocum holds 30 days of them at 0.1 s (docs/benchmarks.md, "Soak") -->
  <custom>
    <numeric name="scene_max_timestep" data="0.1"/>
  </custom>
  <worldbody>
    <geom name="seabed" type="plane" size="500 500 0.1" pos="0 0 -30" rgba="0.45 0.38 0.26 1"
          friction="0.8 0.02 0.03" solref="0.05 1" solimp="0.95 0.99 0.002" condim="6"/>
  </worldbody>
</mujoco>
