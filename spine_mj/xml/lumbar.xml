<mujoco model="spine_mj_lumbar">
  <compiler angle="radian" meshdir="../../assets/meshes"/>

  <option timestep="0.0001" integrator="RK4"/>

  <asset>
    <mesh name="L1" content_type="model/stl" file="lumbar_L1.stl"/>
    <mesh name="L2" content_type="model/stl" file="lumbar_L2.stl"/>
    <mesh name="L3" content_type="model/stl" file="lumbar_L3.stl"/>
    <mesh name="L4" content_type="model/stl" file="lumbar_L4.stl"/>
    <mesh name="L5" content_type="model/stl" file="lumbar_L5.stl"/>
    <mesh name="S1" content_type="model/stl" file="lumbar_S1.stl"/>
  </asset>

  <worldbody>
    <body name="S1" pos="-0.0212706 0 -0.00154064" quat="0.950244 0 0.311506 0">
      <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="7.486" diaginertia="0.08 0.0634883 0.0184883"/>
      <geom name="S1_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="S1"/>
      <site name="L5_S1_inf" size="0.0015" pos="0.01465 0 0.0137899" quat="0.999048 0 -0.0436194 0" group="3" rgba="0.9 0.2 0.2 1"/>
      <body name="L5" pos="-0.00505712 0 0.034737" quat="0.979114 0 -0.203313 0">
        <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.824" diaginertia="0.01765 0.0124308 0.0057008"/>
        <joint name="L5_tx" type="slide" axis="1 0 0"/>
        <joint name="L5_ty" type="slide" axis="0 1 0"/>
        <joint name="L5_tz" type="slide"/>
        <joint name="L5_rot" type="ball"/>
        <geom name="L5_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="L5"/>
        <site name="L4_L5_inf" size="0.0015" pos="0.0172944 0 0.0117888" quat="0.999648 0 -0.0265122 0" group="3" rgba="0.9 0.2 0.2 1"/>
        <site name="L5_S1_sup" size="0.0015" pos="0.0141016 0 -0.0156055" quat="0.98705 0 0.160412 0" group="3" rgba="0.9 0.2 0.2 1"/>
        <body name="L4" pos="-0.00575118 0 0.0360813" quat="0.991402 0 -0.130851 0">
          <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.799" diaginertia="0.01643 0.0114876 0.00545759"/>
          <joint name="L4_tx" type="slide" axis="1 0 0"/>
          <joint name="L4_ty" type="slide" axis="0 1 0"/>
          <joint name="L4_tz" type="slide"/>
          <joint name="L4_rot" type="ball"/>
          <geom name="L4_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="L4"/>
          <site name="L3_L4_inf" size="0.0015" pos="0.0184646 0 0.0124947" quat="0.999807 0 0.0196262 0" group="3" rgba="0.9 0.2 0.2 1"/>
          <site name="L4_L5_sup" size="0.0015" pos="0.0176478 0 -0.0165954" quat="0.994523 0 0.104521 0" group="3" rgba="0.9 0.2 0.2 1"/>
          <body name="L3" pos="-0.00144796 0 0.0383483" quat="0.999542 0 -0.0302687 0">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.67" diaginertia="0.01608 0.0108503 0.00570031"/>
            <joint name="L3_tx" type="slide" axis="1 0 0"/>
            <joint name="L3_ty" type="slide" axis="0 1 0"/>
            <joint name="L3_tz" type="slide"/>
            <joint name="L3_rot" type="ball"/>
            <geom name="L3_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="L3"/>
            <site name="L2_L3_inf" size="0.0015" pos="0.0185 0 0.0143725" quat="0.999858 0 -0.0168572 0" group="3" rgba="0.9 0.2 0.2 1"/>
            <site name="L3_L4_sup" size="0.0015" pos="0.018283 0 -0.0151504" quat="0.998755 0 0.0498802 0" group="3" rgba="0.9 0.2 0.2 1"/>
            <body name="L2" pos="-0.00236476 0 0.0385441" quat="0.997927 0 -0.0643532 0">
              <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.689" diaginertia="0.01682 0.0111374 0.00613735"/>
              <joint name="L2_tx" type="slide" axis="1 0 0"/>
              <joint name="L2_ty" type="slide" axis="0 1 0"/>
              <joint name="L2_tz" type="slide"/>
              <joint name="L2_rot" type="ball"/>
              <geom name="L2_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="L2"/>
              <site name="L1_L2_inf" size="0.0015" pos="0.0182469 0 0.0138454" quat="0.999958 0 -0.00918332 0" group="3" rgba="0.9 0.2 0.2 1"/>
              <site name="L2_L3_sup" size="0.0015" pos="0.0182649 0 -0.0153114" quat="0.99887 0 0.0475218 0" group="3" rgba="0.9 0.2 0.2 1"/>
              <body name="L1" pos="-0.00122897 0 0.038374" quat="0.999682 0 -0.0252174 0">
                <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.677" diaginertia="0.01753 0.0113525 0.00662246"/>
                <joint name="L1_tx" type="slide" axis="1 0 0"/>
                <joint name="L1_ty" type="slide" axis="0 1 0"/>
                <joint name="L1_tz" type="slide"/>
                <joint name="L1_rot" type="ball"/>
                <geom name="L1_bone" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="2" rgba="0.89 0.85 0.79 1" mesh="L1"/>
                <site name="L1_L2_sup" size="0.0015" pos="0.0176498 0 -0.0147104" quat="0.999871 0 0.0160359 0" group="3" rgba="0.9 0.2 0.2 1"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
