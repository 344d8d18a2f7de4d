<!-- Template for a new glider for the glider.hydro plugin. As shipped it is the paper's Slocum
     (Lopez-Segovia et al. 2017, Tables 1-2, as in ../slocum_paper/slocum_paper.xml), so it loads
     and flies as it is. Copy it to models/<name>/<name>.xml and change every place marked EDIT;
     ../README.md says what each number is and where to find it; build/bin/glider-check on the
     copy prints the derived ones and checks the result.
     Conventions: SI units, angles in radians. The hull body's frame is FLU (x forward, y left,
     z up) with its origin at the centre of buoyancy (CB); papers usually give body vectors in FRD
     (x forward, y starboard, z down): change the sign of y and z, e.g. FRD [-0.0753, 0, 0.0032]
     is pos="-0.0753 0 -0.0032". Diagonal inertias and added masses are the same in both frames. -->
<mujoco model="glider_template">  <!-- EDIT: the glider's name -->
  <compiler angle="radian" autolimits="true"/>
  <!-- MuJoCo's arena: a free-swimming glider needs under 1 KB; a hull rammed into the seabed with
       every contact geom touching (14 contacts) took 52 KB (arena plus stack, measured):
       256 KB is five times that, and far below MuJoCo's 13 MB default per copy of the data -->
  <size memory="256K"/>
  <!-- what MuJoCo's viewers frame when they open: the glider at its start (the compiler's own
       guess for this file alone), not a scene's 1 km seabed that includes it -->
  <statistic center="-0.06 0 0" extent="2"/>
  <!-- density and viscosity stay 0 (the plugin is the water); wind is the ocean current (ENU) -->
  <option timestep="0.01" integrator="implicitfast" gravity="0 0 -9.81"
          density="0" viscosity="0" wind="0 0 0"/>

  <extension>
    <plugin plugin="glider.hydro">
      <instance name="template_hydro">  <!-- EDIT: a name, used again below (2 places) -->
        <!-- EDIT: displaced volume at zero bladder = displaced mass m / water_density, neutral
             at zero bladder (m = m_s + m_r, the two masses below): glider-check prints it -->
        <config key="volume" value="0.057"/>
        <!-- EDIT: the density the source's numbers belong to (1000 in the paper, about 1025 at sea) -->
        <config key="water_density" value="1000"/>
        <config key="cb_site" value="cb"/>
        <config key="bladder_actuator" value="bladder"/>
        <config key="added_mass_body" value="added_mass"/>
        <!-- EDIT (optional, needed only in scenes with a sea surface): the hull cylinder, centred on
             the CB; leave both out for open water -->
        <config key="hull_length" value="1.45"/>
        <config key="hull_radius" value="0.107"/>
        <!-- EDIT (optional, with the hull cylinder): the wings' planform area (m^2), span (m) and
             centre of pressure (FRD, m), for the cross-flow law at high incidence -->
        <config key="wing_area" value="0.1"/>
        <config key="wing_span" value="0.8367"/>
        <config key="wing_position" value="-0.18 0 0"/>
        <!-- the lateral build-up below is linear: its sideslip drag is the cross-flow law's -->
        <config key="sideslip_drag" value="1"/>
        <!-- EDIT (optional, leave the four out for a glider without a rudder, and the rudder body
             and actuator below): the hinge, fin area A_r (m^2), fin lift slope C_La (1/rad), the
             fin's centre of pressure (FRD, m) -->
        <config key="rudder_joint" value="rudder_hinge"/>
        <config key="rudder_area" value="0.015"/>
        <config key="rudder_lift_slope" value="2.09"/>
        <config key="rudder_position" value="-0.72 0 -0.13"/>
        <!-- EDIT: added mass diag(M_A) surge sway heave (kg), added inertia diag(I_A) roll pitch
             yaw (kg m^2), the couplings C_A(3,2) = N_vdot and C_A(2,3) = Z_qdot (kg m) -->
        <config key="M_A" value="5 60 70"/>
        <config key="I_A" value="0.4 0.5 0.7"/>
        <config key="N_vdot" value="2.57"/>
        <config key="Z_qdot" value="3.61"/>
        <!-- EDIT: the Zhang 2013 K coefficients in FRD (flow frame):
             drag (K_D0 + K_D a^2) V^2, side force K_beta b V^2, lift (K_L0 + K_alpha a) V^2,
             roll (K_MR b + K_p p) V^2, pitch (K_M0 + K_M a + K_q q) V^2, yaw (K_MY b + K_r r) V^2.
             Lift/drag given as coefficients: K = C rho S / 2. Damping terms must be <= 0. -->
        <config key="K_D0" value="2"/>
        <config key="K_D" value="45"/>
        <!-- a side force against the sideslip is negative. The lateral set here is the Slocum's
             component build-up (models/slocum_paper/README.md, "Turning"): K_MY must beat the
             Munk moment (M_A sway - M_A surge) for the glider to turn toward its rudder -->
        <config key="K_beta" value="-43.2"/>
        <config key="K_L0" value="0"/>
        <config key="K_alpha" value="135"/>
        <config key="K_MR" value="-5.07"/>
        <config key="K_p" value="-33.8"/>
        <config key="K_M0" value="0.28"/>
        <config key="K_M" value="0"/>
        <config key="K_q" value="-60"/>
        <config key="K_MY" value="79"/>
        <config key="K_r" value="-24.6"/>
      </instance>
    </plugin>
  </extension>

  <default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1" mass="0"/>
    </default>
    <!-- what touches a seafloor or a dock; the masses are in the inertials, never in geoms -->
    <default class="contact">
      <geom contype="1" conaffinity="1" group="1" mass="0" condim="3"/>
    </default>
  </default>

  <asset>
    <material name="hull_paint" rgba="0.95 0.78 0.1 1"/>
    <material name="dark" rgba="0.15 0.15 0.15 1"/>
    <material name="battery" rgba="0.3 0.45 0.8 1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 50" dir="0 0 -1" directional="true"/>
    <!-- hull: a free body whose origin is the CB (keep the name of the site 'cb' at 0 0 0) -->
    <body name="hull" pos="0 0 0">
      <freejoint name="hull"/>
      <plugin instance="template_hydro"/>  <!-- EDIT: the instance name -->
      <!-- EDIT: static (hull) mass m_s (kg) at r_s (FLU: FRD y and z negated) with its inertia
           diag(I_s) about its own centre of mass (kg m^2; must satisfy I_a + I_b >= I_c) -->
      <inertial pos="-0.0753 0 -0.0032" mass="48" diaginertia="3.6 11.5 10.3"/>
      <site name="cb" pos="0 0 0" size="0.02" rgba="0 0.6 1 1"/>
      <!-- EDIT (appearance and contact only, no physics of the water): the hull, wings, fin -->
      <geom name="hull" class="contact" type="capsule" size="0.107" fromto="-0.62 0 0 0.62 0 0"
            material="hull_paint"/>
      <geom name="wing_left" class="contact" type="box" size="0.09 0.5 0.004" pos="-0.18 0.5 0"
            euler="0 0 -0.75" material="dark"/>
      <geom name="wing_right" class="contact" type="box" size="0.09 0.5 0.004" pos="-0.18 -0.5 0"
            euler="0 0 0.75" material="dark"/>
      <!-- EDIT (optional): the tail fin is the rudder, 10 g and weightless so the mass budget
           stays exact; a glider without a rudder makes it a plain geom (and drops the actuator,
           the rudder keys and the keyframe's rudder entries) -->
      <body name="rudder_fin" pos="-0.72 0 0.13" gravcomp="1">
        <joint name="rudder_hinge" type="hinge" axis="0 0 1" range="-0.45 0.45" damping="0.5"/>
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-4 1e-4 1e-4"/>
        <geom name="tail_fin" class="contact" type="box" size="0.08 0.004 0.09" euler="0 0.4 0"
              material="dark"/>
      </body>
      <!-- isotropic share of M_A carried as rigid inertia at the CB (no weight: gravcomp="1").
           EDIT: mass m_iso and inertia J as glider-check prints them (m_iso = (min + max of
           diag M_A) / 2, J = I_A within the triangle inequality; the plugin feeds the rest back);
           it also checks the lag spectral radius (README). -->
      <body name="added_mass" gravcomp="1">
        <inertial pos="0 0 0" mass="37.5" diaginertia="0.4 0.5 0.7"/>
      </body>
      <!-- movable mass m_r (battery): the body sits at the neutral position r_rx0 (centre of
           gravity under the CB), which glider-check prints.
           EDIT: pos x = r_rx0; the slide range = travel minus r_rx0 (may be asymmetric) -->
      <body name="movable_mass" pos="0.4016 0 0">
        <joint name="mass_slide" type="slide" axis="1 0 0" range="-0.05 0.05" damping="80000"/>
        <!-- EDIT: the roll range gamma (rad) -->
        <joint name="mass_hinge" type="hinge" axis="1 0 0" range="-1.5708 1.5708" damping="200"/>
        <!-- EDIT: m_r (kg), eccentric offset R_r below the axis (pos z = -R_r), inertia diag(I_r0)
             about its own centre (triangle inequality!) -->
        <inertial pos="0 0 -0.014" mass="9" diaginertia="0.02 0.17 0.17"/>
        <geom name="battery" class="visual" type="cylinder" size="0.08 0.12" pos="0 0 -0.014"
              euler="0 1.5708 0" material="battery"/>
      </body>
    </body>
  </worldbody>

  <!-- keep the actuator names: every tool (runner, schedules, autopilot, viewer) relies on them -->
  <actuator>
    <!-- EDIT: ctrlrange = the slide range above (m from the neutral); slewmax = the battery
         drive's rate (m/s). kp and the joint damping make a stiff, non-back-drivable drive -->
    <pid name="mass_x" joint="mass_slide" input="pos" kp="400000"
         slewmax="0.00254" ctrlrange="-0.05 0.05"/>
    <!-- EDIT: ctrlrange = the roll range (rad); slewmax = the roll rate (rad/s) -->
    <pid name="mass_roll" joint="mass_hinge" input="pos" kp="1000"
         slewmax="0.0873" ctrlrange="-1.5708 1.5708"/>
    <!-- EDIT: bladder volume change in litres (+ = lighter): ctrlrange = the pump's range,
         slewmax = its rate (L/s); net buoyancy m_b = -water_density * volume change -->
    <pid name="bladder" site="cb" input="pos" kp="0" kv="0"
         slewmax="0.0205" ctrlrange="-0.27 0.27"/>
    <!-- EDIT (optional): rudder (rad, + turns to starboard): ctrlrange = the hinge range, slewmax
         = its rate; here the Slocum fin's +-0.45 rad at 0.02 rad/s -->
    <pid name="rudder" joint="rudder_hinge" input="pos" kp="1" slewmax="0.02"
         ctrlrange="-0.45 0.45"/>
  </actuator>

  <sensor>
    <!-- EDIT: the instance name. speed through water (m/s), alpha (rad), beta (rad), net buoyancy m_b (kg), depth (m),
         submerged share, water density (kg/m^3); the cutoff only scales MuJoCo's sensor bar plot
         and clamps nothing: no value reaches it (depth stays above the crush depth, density
         below 1100) -->
    <plugin name="flow" instance="template_hydro" cutoff="12000"/>
    <!-- one readout each (plugin/README.md, "Sensors"), so the bar plot shows each on its own
         gauge: the cutoff is a range the readout never reaches, so it never clamps -->
    <plugin name="glider_depth" instance="template_hydro" cutoff="11000"/>  <!-- m; EDIT: your crush_depth (here the plugin's default, the deepest ocean) -->
    <plugin name="glider_speed" instance="template_hydro" cutoff="3"/>  <!-- m/s -->
    <plugin name="glider_mb" instance="template_hydro" cutoff="0.4"/>  <!-- kg; EDIT: a bit above the bladder's range times the density (here +-0.27 L: 0.27 kg) -->
    <plugin name="glider_pitch" instance="template_hydro" cutoff="1.5708"/>  <!-- rad, +-pi/2 -->
    <plugin name="glider_roll" instance="template_hydro" cutoff="3.1416"/>  <!-- rad, +-pi -->
    <plugin name="glider_heading" instance="template_hydro" cutoff="3.1416"/>  <!-- rad, +-pi -->
    <plugin name="glider_alpha" instance="template_hydro" cutoff="3.1416"/>  <!-- rad, +-pi -->
    <plugin name="glider_beta" instance="template_hydro" cutoff="3.1416"/>  <!-- rad, +-pi -->
  </sensor>

  <keyframe>
    <!-- at rest, level, neutral: free joint (7), slide, hinge, rudder; ctrl and act all zero -->
    <key name="surface_neutral" qpos="0 0 0 1 0 0 0 0 0 0" ctrl="0 0 0 0" act="0 0 0 0"/>
  </keyframe>
</mujoco>
